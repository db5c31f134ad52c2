"""Property tests over arbitrary u, edges included (hypothesis, derandomized).

For every registry warp (with its parameter sweep) and both precisions, any u in
[0, 1]^2 -- including 0, 2^-53, 0.5 and its neighbours, 1 - ulp and 1 -- gives a finite
point on the warp's domain whose pdf is finite and positive, an inverse in [0, 1) and
a point-space round trip forward(inverse(x)) == x.  The round trip is checked in point
space because it is well conditioned everywhere, also at poles and seams, where u's
azimuth is not (it is undefined at a pole).
"""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cases import CASES, DTYPES

EDGES = [0.0, 2.0**-53, 2.0**-24, 0.5 - 2.0**-53, 0.5 - 2.0**-24, 0.5, 0.5 + 2.0**-53,
         0.5 + 2.0**-24, 1.0 - 2.0**-24, 1.0 - 2.0**-53, 1.0]
coordinate = st.sampled_from(EDGES) | st.floats(0.0, 1.0)

# Tolerances in point space: a few ulps of 1 (sin and cos of the azimuth, the frame
# rotation and the square root each contribute one).
POINT_TOL = {np.float32: 8e-7, np.float64: 2e-15}


@pytest.mark.parametrize("dtype", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
@given(u0=coordinate, u1=coordinate)
def test_any_u_gives_a_valid_sample(case, dtype, u0, u1):
    u = np.array([u0] if case.warp.dim_in == 1 else [[u0, u1]], dtype=dtype)
    x = case.forward(u)
    assert np.all(np.isfinite(x)), f"forward({u}) = {x}"
    assert np.all(case.contains(x, dtype)), f"forward({u}) = {x} is off the domain"
    p = case.pdf(x)
    assert np.isfinite(p[0]) and p[0] > 0, f"pdf at forward({u}) = {p}"
    v = case.inverse(x)
    assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1), f"inverse = {v}"
    y = case.forward(v)
    assert np.all(np.isfinite(y))
    err = np.max(np.abs(y.astype(np.float64) - x.astype(np.float64)))
    # Near an edge of the square the maps behave like a square root (the sphere's and
    # the polar disk's poles, the cosine lift's rim): an error e in u (the inverse's
    # rounding, or u = 1 coming back as 1 - ulp) moves the point by about
    # e / sqrt(d + e) at distance d from the edge.  Points far from the origin (tails of
    # unbounded warps) hold their coordinates to eps |x|, and where the map stretches u
    # (density p small) an error e in u moves the point by about e / p (1-D), e / sqrt(p)
    # (planar), or e / (2 pi p sin(theta)) along theta (directions about an axis).
    eps = float(np.finfo(dtype).eps)
    d = float(np.min(np.minimum(u, 1 - u)))
    tol = POINT_TOL[dtype] + 4 * eps / np.sqrt(d + eps)
    scale = 1.0
    if not case.is_direction and case.warp.domain != "disk":
        scale = max(1.0, float(np.max(np.abs(x.astype(np.float64)))))
    stretch = 1 / float(p[0]) if case.warp.dim_in == 1 else 1 / math.sqrt(float(p[0]))
    if case.is_direction:  # a polar map about the axis: d theta / d u.x = 1 / (2 pi p sin theta)
        sin_theta = float(np.linalg.norm(np.cross(x[0].astype(np.float64), case.axis)))
        stretch = max(stretch, 1 / (2 * math.pi * float(p[0]) * max(sin_theta, math.sqrt(eps))))
    tol = tol * scale + 4 * eps * max(float(np.max(u)), 2.0**-60) * stretch
    assert err <= tol, f"forward(inverse(x)) - x = {err:.3g} at u = {u}"
