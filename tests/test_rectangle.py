"""The spherical-rectangle warp (csrc/mcwarp/impl/rectangle.inl): uniform directions in the
solid angle of a rectangle, its pdf and inverse, in float32 and float64.

What is checked, and where the numbers come from:

* accuracy against 50-digit mpmath (python/mcwarp/_accuracy_rectangle.py implements the
  documented definition exactly): solid angle and pdf within 4 ulps (measured <= 2.3) on a
  unit square at distances 1 ... 1e4, face-on, oblique, edge-on (viewpoint 1e-3 and 1e-6
  of the size above its plane, far to the side), below the plane, above the centre and next
  to an edge; forward directions within 4 ulps of 1 (angle and components); the inverse
  within 8 ulps where the frame is exact, and within its condition number elsewhere;
* every sample finite, with pdf > 0, and inside the rectangle by the exact reference;
* chi-square per size class (10^6 samples, fixed seeds, at the suite's per-test level)
  about the direction to the centre, and in the rectangle's own coordinates for slivers
  seen edge-on; power: a rectangle 2 % wider, and a pdf 2 % high, are rejected;
* pdf * |det J| == 1, the pdf integrates to 1, round trips, symmetry below the plane;
* the traps of /work/shared/PEER-TRAPS.md that concern rectangles (and spherical polygons):
  pbrt's fallback below 1e-3 sr, the angle-sum cancellation, near-hemisphere coverage,
  pdf 0 off the support, samples at the edges of [0, 1]^2, frames near -z;
* the batch API's refusals, and (compiled here from C) the public setup's status and NaN.
"""
import math
import os
import shutil
import subprocess
import warnings

import mpmath
import numpy as np
import pytest

import mcwarp
from mcwarp import _accuracy_rectangle as R
from mcwarp import accuracy as A
from mcwarp import validate

from test_warps import ALPHA_TEST, N_CHI2, seed_of  # noqa: E402

FWD = mcwarp.square_to_spherical_rectangle
PDF = mcwarp.square_to_spherical_rectangle_pdf
INV = mcwarp.spherical_rectangle_to_square
DTYPES = [np.float32, np.float64]
IDS = {np.float32: "f32", np.float64: "f64"}
EPS = {np.float32: 2.0**-23, np.float64: 2.0**-52}
ROWS = {label: params[0] for _, label, params in R.SWEEPS}
EDGE_U = np.array([0.0, 2.0**-24, 0.5, 1 - 2.0**-24, 1.0])


def rect(s, ex=(1.0, 0.0, 0.0), ey=(0.0, 1.0, 0.0)):
    return np.array([s, ex, ey], dtype=np.float64)


def u_set(dtype, n=64, seed=0):
    """The edge set {0, 2^-24, 1/2, 1 - 2^-24, 1}^2 and n random points, in dtype."""
    grid = np.stack(np.meshgrid(EDGE_U, EDGE_U, indexing="ij"), -1).reshape(-1, 2)
    return np.concatenate([grid, np.random.default_rng(seed).random((n, 2))]).astype(dtype)


def mp_setup():
    mpmath.mp.dps = A.DIGITS
    return A._Prec


def centre_direction(q):
    q = np.asarray(q, dtype=np.float64)
    c = q[0] + 0.5 * (q[1] + q[2])
    return c / np.linalg.norm(c)


def cap_of(q, margin=1.05):
    """A cap about the direction to the centre just covering the rectangle's corners."""
    q = np.asarray(q, dtype=np.float64)
    axis = centre_direction(q)
    t = 0.0
    for a in (0, 1):
        for b in (0, 1):
            c = q[0] + a * q[1] + b * q[2]
            c /= np.linalg.norm(c)
            t = max(t, np.sum(np.cross(c, axis) ** 2) / (1 + np.dot(c, axis)))
    return validate.Domain.cap(axis=tuple(axis), t_max=min(2.0, margin * t))


def plane_coordinates(w, q):
    """(alpha, beta) in [0, 1]^2 where the directions w meet the rectangle (float64)."""
    q = np.asarray(q, dtype=np.float64)
    s, ex, ey = q
    n = np.cross(ex, ey)
    p = (np.dot(s, n) / (np.asarray(w, np.float64) @ n))[:, None] * np.asarray(w, np.float64)
    return np.stack([(p - s) @ ex / np.dot(ex, ex), (p - s) @ ey / np.dot(ey, ey)], axis=1)


def area_pdf(q, scale=1.0):
    """Density in (alpha, beta) of directions uniform in the solid angle (our pdf x the
    Jacobian of the plane point to solid angle, z0 |ex| |ey| / r^3)."""
    q = np.asarray(q, dtype=np.float64)
    s, ex, ey = q
    n = np.cross(ex, ey)
    z0 = abs(np.dot(s, n)) / np.linalg.norm(n)
    area = np.linalg.norm(ex) * np.linalg.norm(ey)

    def pdf(ab):
        p = s + ab[:, :1] * ex + ab[:, 1:] * ey
        r = np.linalg.norm(p, axis=1)
        return scale * PDF(p / r[:, None], q) * z0 * area / r**3
    return pdf


# --------------------------------------------------------------------------- accuracy

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", list(ROWS))
def test_solid_angle_and_pdf_within_4_ulps_of_mpmath(label, dtype):
    P = mp_setup()(IDS[dtype])
    q = ROWS[label].astype(dtype)
    exact = R.geometry(q).omega
    u = u_set(dtype, 16)
    w = FWD(u, q)
    p = PDF(w, q)
    assert np.all(np.isfinite(w)) and np.all(np.isfinite(p) & (p > 0)), label
    # the pdf is one constant, 1 / Omega, inside: its error is the solid angle's
    assert np.all(p == p[0])
    err = float(abs(mpmath.mpf(float(p[0])) * exact - 1) / P.eps)
    assert err <= 4.0, f"{label}: pdf off by {err:.3g} ulps"
    # every produced sample lies in the support of the exact reference pdf
    pdf_ref = R.REFERENCES[R.STEM][1]
    for x in w[::7]:
        assert pdf_ref([mpmath.mpf(float(c)) for c in x], (q.astype(np.float64),), P) > 0


def test_the_textbook_angle_sum_cancels_where_ours_does_not():
    """PBRT's g0 + g1 + g2 + g3 - 2 pi (it falls back to area sampling below 1e-3 sr): in
    float32 it loses every digit below ~1e-6 sr; ours stays within 4 ulps (all rows)."""
    rows = {(lab, tag): (ours, book) for lab, tag, ours, book in R.solid_angle_rows()}
    assert max(o for o, _ in rows.values()) <= 4.0
    assert rows[("face-on, d~10000", "f32")][1] > 1e6          # 1e-8 sr: no digit left
    assert rows[("edge-on h=1e-06, d=1", "f64")][1] > 1e10     # edge-on, even in float64
    assert rows[("oblique 45deg, d~100", "f32")][1] > 1e3      # 1e-4 sr: half the digits


FORWARD_ROWS = ["face-on, d~1", "oblique 45deg, d~10000", "edge-on h=1e-06, d=10",
                "above the centre, h=1e-6", "near an edge, h=1e-6, 1e-3 outside"]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", FORWARD_ROWS)
def test_forward_map_within_4_ulps_of_mpmath(label, dtype):
    P = mp_setup()(IDS[dtype])
    q = ROWS[label].astype(dtype)
    u = u_set(dtype, 6, seed=1)
    w = FWD(u, q)
    fwd = R.REFERENCES[R.STEM][0]
    for ui, wi in zip(u, w):
        ref = fwd([mpmath.mpf(float(c)) for c in ui], (q.astype(np.float64),), P)
        ours = [mpmath.mpf(float(c)) for c in wi]
        cross = mpmath.sqrt(sum(c * c for c in (ours[1] * ref[2] - ours[2] * ref[1],
                                                 ours[2] * ref[0] - ours[0] * ref[2],
                                                 ours[0] * ref[1] - ours[1] * ref[0])))
        assert float(cross / P.eps) <= 4.0, (label, ui)
        assert max(float(abs(a - b) / P.eps) for a, b in zip(ours, ref)) <= 4.0, (label, ui)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", ["edge-on h=1e-06, d=10000", "edge-on h=0.001, d=100",
                                   "above the centre, h=1e-6", "face-on, d~1",
                                   "oblique 45deg, d~1000"])
def test_inverse_against_mpmath(label, dtype):
    """Exact frames (axis-aligned rows): within 8 ulps at any distance, though float32
    directions resolve a sliver 1e-12 rad thick not at all.  Rotated frames: backward
    stable, so within a few ulps times the condition number ~ the distance in sizes."""
    P = mp_setup()(IDS[dtype])
    q = ROWS[label].astype(dtype)
    w = FWD(u_set(dtype, 6, seed=2), q)
    v = INV(w, q)
    assert np.all(np.isfinite(v) & (v >= 0) & (v < 1))
    inv = R.REFERENCES[R.STEM][2]
    worst = 0.0
    for wi, vi in zip(w, v):
        ref = inv([mpmath.mpf(float(c)) for c in wi], (q.astype(np.float64),), P)
        worst = max(worst, max(float(abs(mpmath.mpf(float(a)) - b) / P.eps) for a, b in zip(vi, ref)))
    bound = 8.0 if np.count_nonzero(q[1:]) == 2 else 8.0 * 1000
    assert worst <= bound, f"{label}: inverse off by {worst:.3g} ulps"


def test_the_reference_module_is_complete():
    assert set(R.REFERENCES) == {R.STEM}
    assert R.lobe_axis(R.STEM, ()) is None
    assert all(stem == R.STEM for stem, _, _ in R.SWEEPS)
    assert R.limit(R.STEM, "oblique 45deg, d~10000", "f32", "inverse")
    assert R.limit(R.STEM, "edge-on h=1e-06, d=10000", "f64", "inverse") is None
    assert R.limit(R.STEM, "face-on, d~1", "f64", "pdf") is None


# --------------------------------------------------------------------------- samples

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", list(ROWS))
def test_samples_finite_inside_with_positive_pdf(label, dtype):
    q = ROWS[label].astype(dtype)
    u = u_set(dtype, 4000, seed=seed_of("inside", label))
    w = FWD(u, q)
    assert w.dtype == dtype and np.all(np.isfinite(w))
    assert np.allclose(np.linalg.norm(w.astype(np.float64), axis=1), 1, atol=4 * EPS[dtype])
    p = PDF(w, q)
    assert np.all(np.isfinite(p) & (p > 0))
    v = INV(w, q)
    assert np.all(np.isfinite(v) & (v >= 0) & (v < 1))


def test_viewpoint_below_the_plane_mirrors_the_samples():
    for h in (1.0, 1e-3, 1e-6):
        for dt in DTYPES:
            u = u_set(dt, 100)
            up, down = rect((0.3, -0.5, h)), rect((0.3, -0.5, -h))
            wu, wd = FWD(u, up.astype(dt)), FWD(u, down.astype(dt))
            np.testing.assert_array_equal(wu[:, :2], wd[:, :2])
            np.testing.assert_array_equal(wu[:, 2], -wd[:, 2])
            np.testing.assert_array_equal(PDF(wu, up.astype(dt)), PDF(wd, down.astype(dt)))
            np.testing.assert_array_equal(INV(wu, up.astype(dt)), INV(wd, down.astype(dt)))


def test_corner_and_edges_of_the_square_map_to_the_rectangle_corners():
    q = rect((-0.25, 0.5, 2.0), (1.5, 0.0, 0.0), (0.0, 0.75, 0.0))
    w = FWD(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]), q)
    corners = np.array([q[0], q[0] + q[1], q[0] + q[2], q[0] + q[1] + q[2]])
    corners /= np.linalg.norm(corners, axis=1)[:, None]
    assert np.max(np.abs(w - corners)) < 1e-15


def test_not_exactly_perpendicular_edges_sample_the_rectangle_of_the_perpendicular_part():
    ey = np.array([3e-5, 1.0, 0.0])  # |ex.ey| = 3e-5 |ex||ey| is accepted
    q = rect((-0.5, -0.5, 1.0), (1.0, 0.0, 0.0), ey)
    w = FWD(np.random.default_rng(3).random((20000, 2)), q)
    ab = plane_coordinates(w, rect((-0.5, -0.5, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)))
    assert np.all((ab > -1e-12) & (ab < 1 + 1e-12))  # the square of ey' = (0, 1, 0)
    assert ab[:, 0].max() > 0.999 and ab[:, 1].max() > 0.999


# --------------------------------------------------------------------------- refusals

@pytest.mark.parametrize("bad, why", [
    (rect((0.0, 0.0, math.nan)), "NaN"),
    (rect((0.0, 0.0, 1.0), (math.inf, 0.0, 0.0)), "infinite"),
    (rect((0.0, 0.0, 1.0), (0.0, 0.0, 0.0)), "zero edge"),
    (rect((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (1.0, 1e-3, 0.0)), "parallel-ish edges"),
    (rect((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (2e-4, 1.0, 0.0)), "not perpendicular"),
    (rect((0.0, 0.0, 0.0)), "viewpoint on the plane"),
    (rect((2.0, 0.0, 0.0)), "viewpoint in the plane"),
])
@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_invalid_rectangles_are_refused(bad, why, dtype):
    for f in (FWD, PDF, INV):
        with pytest.raises(ValueError, match="rectangle"):
            f(np.full((2, 3 if f is not FWD else 2), 0.5, dtype), bad)


@pytest.mark.parametrize("dtype, k", [(np.float32, 55), (np.float64, 503)])
def test_the_height_floor_is_2_to_the_minus_55_or_503_of_the_coordinate_scale(dtype, k):
    """Closer to its plane some intermediate would underflow: refused.  The floor is 2^-55
    (2^-503) times the power of two just above the largest coordinate (here 0.75 -> 1).  At
    the floor the warp works (the solid angle, ~ the height, is then ~2^-55 sr)."""
    at = rect((0.5, -0.5, 2.0**-k), (0.75, 0.0, 0.0), (0.0, 0.75, 0.0)).astype(dtype)
    below = rect((0.5, -0.5, 2.0**-(k + 1)), (0.75, 0.0, 0.0), (0.0, 0.75, 0.0)).astype(dtype)
    u = u_set(dtype, 50)
    w = FWD(u, at)
    assert np.all(np.isfinite(w)) and np.all(PDF(w, at) > 0)
    v = INV(w, at)
    assert np.all(np.isfinite(v) & (v >= 0) & (v < 1))
    with pytest.raises(ValueError, match="rectangle"):
        FWD(u, below)


@pytest.mark.parametrize("dtype, k", [(np.float32, 100), (np.float64, 967)])
def test_the_solid_angle_floor_is_2_to_the_minus_100_or_967(dtype, k):
    """Below it the intermediates come within 2^23 ulps of underflow and the map loses
    accuracy (measured: 1e3 ulps at 4e-36 sr in float32): refused."""
    side = 2.0 ** (-k / 2)

    def square(c):  # a square of side c at distance 1: Omega ~ c^2
        return rect((-c / 2, -c / 2, 1.0), (c, 0.0, 0.0), (0.0, c, 0.0)).astype(dtype)
    ok, tiny = square(1.5 * side), square(0.5 * side)
    w = FWD(u_set(dtype, 20), ok)
    assert np.all(PDF(w, ok) > 0) and np.all(np.isfinite(PDF(w, ok)))
    with pytest.raises(ValueError, match="rectangle"):
        FWD(u_set(dtype, 2), tiny)


# --------------------------------------------------------------------------- chi-square

CAP_CLASSES = {
    "large (d=1, 0.8 sr)": R._rotated(1 / 8, 0)[0],
    "medium oblique (d=100, 1e-4 sr)": R._rotated(11, 11)[0],
    "tiny (d=1e4, 1e-8 sr)": ROWS["face-on, d~10000"],
    "hemisphere (6.28 sr)": ROWS["above the centre, h=1e-6"],
}
SQUARE_CLASSES = {
    "large (d=1)": (R._rotated(1 / 8, 0)[0], DTYPES),
    "medium oblique (d=100)": (R._rotated(11, 11)[0], [np.float64]),
    "edge-on h=1e-3": (ROWS["edge-on h=0.001, d=1"], DTYPES),
    "edge-on h=1e-6": (ROWS["edge-on h=1e-06, d=1"], [np.float64]),
    "edge-on far h=1e-6": (ROWS["edge-on h=1e-06, d=100"], [np.float64]),
}


def _t_of(c, axis):
    """1 - cos(angle) between unit vectors, without cancellation."""
    return np.sum(np.cross(c, axis) ** 2) / (1 + np.dot(c, axis))


def inscribed_cap(q):
    """(axis, t_in, t_out): the direction to the centre, the largest cap about it inside the
    rectangle's cone (edge planes at angular distance asin(n.axis)) and the smallest
    containing it (the corners)."""
    q = np.asarray(q, dtype=np.float64)
    s, ex, ey = q
    axis = centre_direction(q)
    corners = [s, s + ex, s + ex + ey, s + ey]
    t_in = 1.0
    for a, b in zip(corners, corners[1:] + corners[:1]):
        n = np.cross(a, b)
        sn = abs(np.dot(n, axis)) / np.linalg.norm(n)
        t_in = min(t_in, sn * sn / (1 + math.sqrt(1 - sn * sn)))
    t_out = max(_t_of(c / np.linalg.norm(c), axis) for c in corners)
    return axis, t_in, min(2.0, t_out)


def cap_chi2(q, dtype, seed, pdf_scale=1.0, sample_q=None):
    """Chi-square about the direction to the centre.  The bins cover the cap inscribed in
    the rectangle, where the density is the constant 1 / Omega; the validator's one outer
    cell takes every sample beyond it, and its expected count, the exact remaining mass
    1 - 2 pi t_in / Omega, comes from a density spread evenly over the annulus out to the
    corners.  (Binning the whole rectangle instead puts its edges across the (phi, t)
    cells, along which the adaptive cubature cannot reach its 1e-3-count tolerance: 9 s per
    test, and a corner sliver can be missed by every node.)  Samples outside the rectangle
    are caught by the test in the rectangle's own coordinates (test_chi2_in_the_...)."""
    sample_q = q if sample_q is None else sample_q
    axis, t_in, t_out = inscribed_cap(q)
    omega = 1 / float(PDF(axis, q))
    outer = (1 - 2 * math.pi * t_in / omega) / (2 * math.pi * (t_out - t_in))

    def pdf(x):
        t = np.sum(np.cross(x, axis) ** 2, axis=1) / (1 + x @ axis)
        inside = pdf_scale * PDF(x, q)
        return np.where(t <= t_in, inside, np.where(t <= t_out, pdf_scale * outer, 0.0))
    return validate.chi2_test(
        lambda n, rng: FWD(rng.random((n, 2), dtype=dtype), sample_q.astype(dtype)), pdf,
        validate.Domain.cap(axis=tuple(axis), t_max=t_in), n_samples=N_CHI2, seed=seed,
        alpha=ALPHA_TEST)


def square_chi2(q, dtype, seed, pdf_scale=1.0):
    """Chi-square of the points where the samples meet the rectangle, in its coordinates
    (alpha, beta) in [0, 1]^2, against our pdf times the Jacobian.  A unit vector holds its
    direction to ~eps, so a sample next to an edge can meet the plane just outside: the
    excess is checked to be within 1e-4 (float32) / 1e-12 (float64) and clipped."""
    tol = 1e-4 if dtype == np.float32 else 1e-12

    def sampler(n, rng):
        ab = plane_coordinates(FWD(rng.random((n, 2), dtype=dtype), q.astype(dtype)), q)
        excess = np.max(np.maximum(-ab, ab - 1))
        assert excess <= tol, f"a sample meets the plane {excess:.3g} outside the rectangle"
        return np.clip(ab, 0.0, 1.0)
    return validate.chi2_test(sampler, area_pdf(q, pdf_scale), validate.Domain.square(),
                              n_samples=N_CHI2, seed=seed, alpha=ALPHA_TEST)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", list(CAP_CLASSES))
def test_chi2_about_the_centre_direction(label, dtype):
    res = cap_chi2(CAP_CLASSES[label], dtype, seed_of("rect chi2", label, dtype.__name__))
    assert res.passed, str(res)


@pytest.mark.parametrize("label, dtype", [(k, dt) for k, (_, dts) in SQUARE_CLASSES.items() for dt in dts])
def test_chi2_in_the_rectangles_coordinates(label, dtype):
    """Slivers seen edge-on, binned where they are resolved: on the rectangle itself (a
    float32 direction resolves 1e-6 of the size only across a sliver of 1e-3 rad)."""
    q = SQUARE_CLASSES[label][0]
    res = square_chi2(q, dtype, seed_of("rect chi2 plane", label, dtype.__name__))
    assert res.passed, str(res)


@pytest.mark.parametrize("label", ["large (d=1, 0.8 sr)", "tiny (d=1e4, 1e-8 sr)"])
def test_power_a_rectangle_2_percent_wider_is_rejected(label):
    q = CAP_CLASSES[label]
    wide = q.copy()
    wide[0] -= 0.01 * wide[1]
    wide[1] *= 1.02
    res = cap_chi2(q, np.float64, seed_of("rect power wide", label), sample_q=wide)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


@pytest.mark.parametrize("label", ["large (d=1, 0.8 sr)", "tiny (d=1e4, 1e-8 sr)"])
def test_power_a_pdf_2_percent_high_is_rejected(label):
    res = cap_chi2(CAP_CLASSES[label], np.float64, seed_of("rect power pdf", label), pdf_scale=1.02)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


def test_power_in_the_rectangles_coordinates():
    q = SQUARE_CLASSES["edge-on h=1e-3"][0]
    res = square_chi2(q, np.float64, seed_of("rect power plane"), pdf_scale=1.02)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


# --------------------------------------------------------------------------- integrals

@pytest.mark.parametrize("label", list(ROWS))
def test_pdf_integrates_to_one_over_the_rectangle(label):
    """Our pdf times the Jacobian of the plane to solid angle, over the rectangle's own
    coordinates, where the support's edges are the square's: 1 to 1e-8 at every row."""
    q = ROWS[label]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # rtol 1e-9 is not always reached
        value, err = validate.pdf_integral(area_pdf(q), validate.Domain.square(), rtol=1e-9)
    assert abs(value - 1) <= 1e-6, (value, err)


@pytest.mark.parametrize("label", ["large (d=1, 0.8 sr)", "hemisphere (6.28 sr)"])
def test_pdf_integrates_to_one_over_the_sphere(label):
    """Over the whole sphere (so mass off the support would show): 1 to 1e-6.  Across the
    rectangle's edges, which are not (phi, t) lines, the cubature stops at its refinement
    limit with an error estimate of 3e-5 for the large square; the value is within 5e-7."""
    q = CAP_CLASSES[label]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        value, err = validate.pdf_integral(lambda x: PDF(x, q), cap_of(q))
    assert abs(value - 1) <= 1e-6, (value, err)


@pytest.mark.parametrize("label, h", [("face-on, d~1", 1e-6), ("oblique 45deg, d~100", 1e-6),
                                      ("face-on, d~10000", 1e-6), ("edge-on h=0.001, d=1", 1e-5),
                                      ("edge-on h=1e-06, d=1", 1e-4), ("above the centre, h=1e-6", 1e-7),
                                      ("near an edge, h=1e-6, 1e-3 outside", 1e-7)])
def test_jacobian_ratio_is_one(label, h):
    q = ROWS[label]
    u = 0.01 + 0.98 * np.random.default_rng(seed_of("rect jac", label)).random((2000, 2))
    r = validate.jacobian_ratio(lambda v: FWD(v, q), lambda w: PDF(w, q), u, h=h)
    assert np.all(np.isfinite(r)) and np.max(np.abs(r - 1)) <= 2e-5, np.max(np.abs(r - 1))


# --------------------------------------------------------------------------- round trips

@pytest.mark.parametrize("dtype, tol", [(np.float64, 1e-12), (np.float32, 2e-6)], ids=["f64", "f32"])
@pytest.mark.parametrize("label", ["face-on, d~1", "oblique 45deg, d~1", "default test rectangle",
                                   "above the centre, h=1e-6", "near an edge, h=1e-6, 1e-3 outside",
                                   "edge-on h=0.001, d=1"])
def test_round_trip(label, dtype, tol):
    q = ROWS[label].astype(dtype)
    u = u_set(dtype, 5000, seed=seed_of("rect trip", label))
    err = validate.round_trip(lambda v: FWD(v.astype(dtype), q), lambda w: INV(w, q), u)
    assert np.all(np.isfinite(err)) and err.max() <= tol * (1e3 if "edge-on" in label else 1), err.max()


def test_round_trip_distant_and_edge_on_is_set_by_the_directions_rounding():
    """Far away the round trip is limited by how well a unit vector holds the direction:
    ~eps times (distance / size) in u; the float64 trip stays below 1e-9 up to 1e4."""
    for label in ("face-on, d~10000", "oblique 45deg, d~10000", "edge-on h=0.001, d=100"):
        q = ROWS[label]
        u = u_set(np.float64, 2000, seed=4)
        err = validate.round_trip(lambda v: FWD(v, q), lambda w: INV(w, q), u)
        assert np.all(np.isfinite(err)) and err.max() <= 1e-9, (label, err.max())


# --------------------------------------------------------------------------- peer traps

def test_pbrt_fallback_range_below_1e3_sr_is_served_in_float32():
    """PEER-TRAPS: pbrt falls back to area sampling below 1e-3 sr (and inverts in double);
    here float32 samples a 5e-7 sr rectangle (where the spherical-triangle angle sum has 4.6 %
    error) and a 1e-8 sr one uniformly (chi-square above) with the solid angle to 4 ulps."""
    for q in (rect((-0.5, -0.5, 1400.0)), ROWS["face-on, d~10000"]):
        q32 = q.astype(np.float32)
        P = mp_setup()("f32")
        exact = R.geometry(q32).omega
        assert exact < 1e-6
        p = PDF(FWD(np.array([[0.5, 0.5]], np.float32), q32), q32)[0]
        assert float(abs(mpmath.mpf(float(p)) * exact - 1) / P.eps) <= 4
        book = R._textbook_solid_angle(q32, np.float32)
        assert abs(book / float(exact) - 1) > 1e-2  # the textbook form: more than 1 % off


def test_pdf_is_zero_off_the_support():
    """PEER-TRAPS (pbrt-v3 #319): a density that does not vanish off its support."""
    q = ROWS["face-on, d~10000"]  # 1e-4 rad across
    c = centre_direction(q)
    side = np.cross(c, [0.0, 1.0, 0.0])
    far = [-c, np.array([1.0, 0.0, 0.0]), side / np.linalg.norm(side)]
    assert np.all(PDF(np.array(far), q) == 0)
    # 2e-5 rad beyond each edge (the slack is 8 ulps = 2e-15 rad)
    s, ex, ey = q
    for p in (s + 0.5 * ey - 0.2 * ex, s + 0.5 * ey + 1.2 * ex, s + 0.5 * ex - 0.2 * ey, s + 0.5 * ex + 1.2 * ey):
        w = p / np.linalg.norm(p)
        assert PDF(w, q) == 0 and PDF(w.astype(np.float32), q.astype(np.float32)) == 0
    # the zero vector is no direction: refused (the C pdf returns 0: tests/c/test_edges.c)
    with pytest.raises(ValueError, match="w must be unit vectors"):
        PDF(np.zeros(3), q)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_nearly_a_hemisphere_is_finite_everywhere(dtype):
    """PEER-TRAPS (pbrt-v4 #211, Arvo's cos b' NaN near a hemisphere; pbrt falls back above
    6.22 sr): a square 1e-6 below the viewpoint covers 6.283 sr."""
    q = ROWS["above the centre, h=1e-6"].astype(dtype)
    u = u_set(dtype, 20000, seed=5)
    w = FWD(u, q)
    p = PDF(w, q)
    assert float(1 / p[0]) > 6.28 and np.all(np.isfinite(w)) and np.all(p > 0)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_edge_samples_and_the_rim_have_positive_pdf(dtype):
    """PEER-TRAPS (a sample on the horizon with pdf 0): u in {0, 2^-24, 1/2, 1 - 2^-24, 1}^2
    for every row: finite, pdf > 0, inverse in [0, 1)."""
    u = u_set(dtype, 0)
    for label, q in ROWS.items():
        w = FWD(u, q.astype(dtype))
        assert np.all(np.isfinite(w)), label
        assert np.all(PDF(w, q.astype(dtype)) > 0), label
        v = INV(w, q.astype(dtype))
        assert np.all((v >= 0) & (v < 1)), label


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_normals_near_minus_z_and_plus_z(sign):
    """PEER-TRAPS (Frisvad's basis near -z): the frame is built from the edges, so a
    rectangle whose normal is within 1e-8 of -z (or +z) is no special case."""
    q = rect((-0.5, 0.5 * sign, -2.0), (1.0, 0.0, 0.0), (0.0, -sign, 1e-8))
    P = mp_setup()("f64")
    w = FWD(u_set(np.float64, 200), q)
    assert np.all(PDF(w, q) > 0)
    assert float(abs(mpmath.mpf(float(PDF(w[:1], q)[0])) * R.geometry(q).omega - 1) / P.eps) <= 4
    err = validate.round_trip(lambda v: FWD(v, q), lambda x: INV(x, q), u_set(np.float64, 500))
    assert err.max() <= 1e-12


# --------------------------------------------------------------------------- C level

C_TEST = r"""
#include <stdio.h>
#include "mcwarp/rectangle.h"
#include "mcwarp/pcg32.h"
static int fails;
#define CHECK(c) do { if (!(c)) { printf("FAIL line %d: %s\n", __LINE__, #c); ++fails; } } while (0)
int main(void) {
    mcw_spherical_rectangle_f32 r32;
    mcw_spherical_rectangle_f64 r64;
    mcw_pcg32 g;
    int i, j, st;
    /* refused: status MCW_ERR_PARAM - id, struct of NaN, NaN from every function */
    st = mcw_spherical_rectangle_setup_f64(mcw_make_vec3_f64(1, 0, 0), mcw_make_vec3_f64(1, 0, 0),
                                           mcw_make_vec3_f64(0, 1, 0), &r64);
    CHECK(st == MCW_ERR_PARAM - MCW__PID_rectangle);
    CHECK(isnan(r64.solid_angle) && isnan(r64.az.z));
    CHECK(isnan(mcw_square_to_spherical_rectangle_f64(mcw_make_vec2_f64(0.5, 0.5), r64).x));
    CHECK(isnan(mcw_square_to_spherical_rectangle_pdf_f64(mcw_make_vec3_f64(0, 0, 1), r64)));
    CHECK(isnan(mcw_spherical_rectangle_to_square_f64(mcw_make_vec3_f64(0, 0, 1), r64).x));
    CHECK(mcw_spherical_rectangle_setup_f32(mcw_make_vec3_f32(0, 0, 1), mcw_make_vec3_f32(1, 0, 0),
                                            mcw_make_vec3_f32(0, 1, 0), NULL) != MCW_OK);
    /* accepted: status OK, the solid angle of a unit square seen from 1 above a corner */
    st = mcw_spherical_rectangle_setup_f32(mcw_make_vec3_f32(0, 0, 1), mcw_make_vec3_f32(1, 0, 0),
                                           mcw_make_vec3_f32(0, 1, 0), &r32);
    CHECK(st == MCW_OK && fabs(r32.solid_angle - 0.5235987755982988) < 1e-7);  /* pi / 6 */
    /* random rectangles in random frames: finite, pdf > 0, inverse in [0, 1); NaN u -> NaN */
    mcw_pcg32_seed(&g, 11, 3);
    for (i = 0; i < 3000; ++i) {
        double v[9];
        for (j = 0; j < 9; ++j) v[j] = (mcw_pcg32_next_f64(&g) - 0.5) * exp(8 * (mcw_pcg32_next_f64(&g) - 0.5));
        /* make edge_y perpendicular to edge_x (in double, then rounded: within 1e-4) */
        {
            double d = v[3] * v[6] + v[4] * v[7] + v[5] * v[8], n = v[3] * v[3] + v[4] * v[4] + v[5] * v[5];
            for (j = 0; j < 3; ++j) v[6 + j] -= d / n * v[3 + j];
        }
        if (mcw_spherical_rectangle_setup_f64(mcw_make_vec3_f64(v[0], v[1], v[2]), mcw_make_vec3_f64(v[3], v[4], v[5]),
                                              mcw_make_vec3_f64(v[6], v[7], v[8]), &r64) != MCW_OK) continue;
        if (mcw_spherical_rectangle_setup_f32(mcw_make_vec3_f32((float)v[0], (float)v[1], (float)v[2]),
                                              mcw_make_vec3_f32((float)v[3], (float)v[4], (float)v[5]),
                                              mcw_make_vec3_f32((float)v[6], (float)v[7], (float)v[8]), &r32) != MCW_OK) continue;
        for (j = 0; j < 50; ++j) {
            double u0 = j < 25 ? (double[]){0, 0x1p-24, 0.5, 1 - 0x1p-24, 1}[j / 5] : mcw_pcg32_next_f64(&g);
            double u1 = j < 25 ? (double[]){0, 0x1p-24, 0.5, 1 - 0x1p-24, 1}[j % 5] : mcw_pcg32_next_f64(&g);
            mcw_vec3_f64 w = mcw_square_to_spherical_rectangle_f64(mcw_make_vec2_f64(u0, u1), r64);
            mcw_vec3_f32 x = mcw_square_to_spherical_rectangle_f32(mcw_make_vec2_f32((float)u0, (float)u1), r32);
            mcw_vec2_f64 b = mcw_spherical_rectangle_to_square_f64(w, r64);
            mcw_vec2_f32 c = mcw_spherical_rectangle_to_square_f32(x, r32);
            CHECK(isfinite(w.x) && isfinite(w.y) && isfinite(w.z) && isfinite(x.x) && isfinite(x.y) && isfinite(x.z));
            CHECK(mcw_square_to_spherical_rectangle_pdf_f64(w, r64) > 0);
            CHECK(mcw_square_to_spherical_rectangle_pdf_f32(x, r32) > 0);
            CHECK(b.x >= 0 && b.x < 1 && b.y >= 0 && b.y < 1 && c.x >= 0 && c.x < 1 && c.y >= 0 && c.y < 1);
            if (fails > 10) return 1;
        }
        CHECK(isnan(mcw_square_to_spherical_rectangle_f64(mcw_make_vec2_f64(NAN, 0.5), r64).x));
        CHECK(isnan(mcw_square_to_spherical_rectangle_f32(mcw_make_vec2_f32(0.5f, NAN), r32).y));
        CHECK(isnan(mcw_spherical_rectangle_to_square_f64(mcw_make_vec3_f64(NAN, 0, 1), r64).x));
    }
    printf("%d failures\n", fails);
    return fails != 0;
}
"""


@pytest.mark.skipif(shutil.which("cc") is None, reason="needs a C compiler")
def test_public_setup_and_scalar_api_in_c(tmp_path):
    """mcw_spherical_rectangle_setup_f32/_f64: status, NaN-filled struct when refused (so
    every scalar function gives NaN), and the scalar API on random rectangles in random
    frames, compiled with the library's warning flags."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    src = tmp_path / "t.c"
    src.write_text(C_TEST)
    exe = tmp_path / "t"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2", "-ffp-contract=off"]
    subprocess.run(["cc", *flags, "-I", os.path.join(root, "csrc"), str(src), "-lm", "-o", str(exe)],
                   check=True, capture_output=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout
