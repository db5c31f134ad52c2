"""The lobe warps: von Mises-Fisher, Henyey-Greenstein, the equal-area sphere, cones about an axis.

Each warp, in float32 and float64: the traps of /work/shared/PEER-TRAPS.md and the stiff
parameters of its brief as inputs (finite samples with a finite pdf > 0 at u in {0, 0.5,
1 - ulp, 1}); accuracy against the mpmath references of mcwarp._accuracy_lobes, in ulps, at
the stiff rows; chi-square goodness of fit (10^6 samples, fixed seeds) and its power (the
same test with a parameter 2 % off, or the pdf 2 % off where there is no parameter, must
reject); pdf integrals (float64 to 1e-6); pdf x |det J| == 1 (float64, 2e-5); round trips.

Statistical level: every chi-square test here runs at test_warps.ALPHA_TEST, the per-test
Sidak share of the suite's family-wise 0.01.  Until tests/cases.py has sweeps for kappa and
g (the lead generalises it in main), importing test_warps fails in this branch; the tests
then use the stricter sidak(0.01, 300) (a smaller level makes a false rejection rarer and the
power tests harder to pass).  Seeds are fixed, so every result is deterministic.
"""
import math
import zlib

import mpmath
import numpy as np
import pytest

import mcwarp
from mcwarp import _accuracy_lobes as L
from mcwarp import accuracy as A
from mcwarp import validate

from test_warps import ALPHA_TEST  # noqa: E402

N_CHI2 = 1_000_000
DTYPES = [np.float32, np.float64]
IDS = {np.float32: "f32", np.float64: "f64"}
W = {w.stem: w for w in mcwarp.registry()}
STEMS = ["square_to_von_mises_fisher", "square_to_von_mises_fisher_axis",
         "square_to_henyey_greenstein", "square_to_henyey_greenstein_axis",
         "square_to_uniform_sphere_equal_area", "square_to_uniform_cone_axis",
         "square_to_uniform_cap_axis"]

TRAP_AXIS = (0.3, 0.2, 0.9)  # the axis (normalised by the batch API)
AXES = {"+z": (0.0, 0.0, 1.0), "-z": (0.0, 0.0, -1.0), "near -z": (1e-8, 0.0, -1.0),
        # 1 + z = 5e-7: where Frisvad's basis loses all precision in float32
        "1+z=5e-7": (math.sqrt(1e-6 - 2.5e-13), 0.0, -(1 - 5e-7)),
        "oblique": (0.36, 0.48, 0.8), "trap": TRAP_AXIS, "equator": (0.6, 0.8, 0.0)}
KAPPAS = [0.0, 1e-8, 1e-6, 1e-3, 10.0, 1e3, 1e5, 1e7]
GS = [-0.9999, -0.999, -0.5, -1e-4, -1e-6, 0.0, 1e-6, 1e-4, 0.5, 0.999, 0.9999]
EDGE_U = [0.0, 0.5, 1.0 - 2.0**-24, 1.0 - 2.0**-53, 1.0]


def seed_of(*parts):
    return zlib.crc32("/".join(map(str, parts)).encode())


def unit(a):
    a = np.asarray(a, dtype=np.float64)
    return a / np.linalg.norm(a)


def edge_grid(dtype):
    e = np.array(EDGE_U, dtype=dtype)
    return np.stack(np.meshgrid(e, e, indexing="ij"), -1).reshape(-1, 2)


def one_minus_cos(w, axis):
    """t = 1 - cos about the axis, in float64, from the cross product (no cancellation)."""
    w = np.asarray(w, dtype=np.float64)
    a = unit(axis)
    c = w @ a
    s2 = np.sum(np.cross(w - a, a) ** 2, axis=-1)
    return np.where(c > 0, s2 / np.maximum(1 + c, 1e-300), 1 - c)


def check_samples(x, p, dtype):
    """Finite unit directions with a finite, positive pdf."""
    eps = float(np.finfo(dtype).eps)
    assert x.dtype == dtype and p.dtype == dtype
    assert np.all(np.isfinite(x)), "forward map gave NaN/Inf"
    assert np.max(np.abs(np.linalg.norm(x.astype(np.float64), axis=1) - 1)) <= 4 * eps
    assert np.all(np.isfinite(p)) and np.all(p > 0), "a produced sample has pdf 0 or not finite"


def vmf_t_quantile(kappa, q):
    """t below which a fraction q of the vMF mass lies (exact inverse cdf)."""
    if kappa == 0:
        return 2 * q
    return min(2.0, -math.log1p(q * math.expm1(-2 * kappa)) / kappa)


def hg_t_quantile(g, q):
    """t below which a fraction q of the HG mass lies, about the lobe's own axis
    (+axis for g >= 0, -axis for g < 0: the HG density of -g about the opposite pole)."""
    h = abs(g)
    c = 1 + h - 2 * h * q
    return min(2.0, 2 * q * (1 - h) ** 2 * (1 + h - h * q) / c**2)


def cone_t(alpha):
    return 2 * math.sin(alpha / 2) ** 2


# --------------------------------------------------------------------------- registry

def test_the_registry_lists_every_lobe_warp_with_pdf_and_inverse():
    for stem in STEMS:
        w = W[stem]
        assert (w.dim_in, w.dim_out, w.measure, w.domain) == (2, 3, "solid_angle", "sphere")
        assert w.inverse is not None and w.pdf is not None
    assert set(L.REFERENCES) == set(STEMS)
    assert {s for s, _, _ in L.SWEEPS} == set(STEMS)


# --------------------------------------------------------------------------- von Mises-Fisher

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("axis", ["+z", "trap", "near -z"])
@pytest.mark.parametrize("kappa", KAPPAS + [1e30, 3e38])
def test_vmf_stiff_kappas_at_the_edges_of_u(kappa, axis, dtype):
    """No exp(2 kappa) overflow, no sinh, no 0/0 at kappa = 0: finite unit samples with a
    finite pdf > 0 at u in {0, 0.5, 1 - ulp, 1}^2 and 4096 random u, inverse in [0, 1)."""
    if kappa > np.finfo(dtype).max:
        pytest.skip("not a finite float of this precision")
    rng = np.random.default_rng(seed_of("vmf edges", kappa, axis, dtype.__name__))
    u = np.concatenate([edge_grid(dtype), rng.random((4096, 2)).astype(dtype)])
    if axis == "+z":
        x = mcwarp.square_to_von_mises_fisher(u, kappa)
        p = mcwarp.square_to_von_mises_fisher_pdf(x, kappa)
        v = mcwarp.von_mises_fisher_to_square(x, kappa)
    else:
        x = mcwarp.square_to_von_mises_fisher_axis(u, kappa, AXES[axis])
        p = mcwarp.square_to_von_mises_fisher_axis_pdf(x, kappa, AXES[axis])
        v = mcwarp.von_mises_fisher_axis_to_square(x, kappa, AXES[axis])
    check_samples(x, p, dtype)
    assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
    # u.x = 0 is the pole, with the lobe's peak density kappa / (2 pi (1 - exp(-2 kappa)))
    peak = 1 / (4 * math.pi) if kappa == 0 else kappa / (2 * math.pi * -math.expm1(-2 * kappa))
    assert np.allclose(p[0], peak, rtol=32 * np.finfo(dtype).eps, atol=0)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_vmf_small_kappa_keeps_t_over_2u_without_cancellation(dtype):
    """For kappa -> 0, t = -log1p(u expm1(-2 kappa)) / kappa -> 2 u: the t of the sample
    (from x^2 + y^2, exact near the pole) matches mpmath to 8 ulps relative, for tiny u
    too; and the PEER-TRAPS case kappa = 1e-6, u = 0.5 in float32 gives cos(theta) ~ 5e-7
    (the '1 + log(u' + (1 - u') e^-2k) / k' form gave -0.0133)."""
    mpmath.mp.dps = 50
    eps = float(np.finfo(dtype).eps)
    us = [1e-30, 1e-12, 2.0**-24, 1e-3, 0.25, 0.5]
    for kappa in (1e-12, 1e-8, 1e-6, 1e-4, 1e-3):
        u = np.array([[a, 0.125] for a in us], dtype=dtype)
        x = mcwarp.square_to_von_mises_fisher(u, dtype(kappa)).astype(np.float64)
        t = (x[:, 0] ** 2 + x[:, 1] ** 2) / (1 + x[:, 2])
        k = mpmath.mpf(float(dtype(kappa)))
        for i, a in enumerate(u[:, 0]):
            exact = -mpmath.log1p(mpmath.mpf(float(a)) * mpmath.expm1(-2 * k)) / k
            assert abs(t[i] / float(exact) - 1) <= 8 * eps, (kappa, a, t[i], exact)
    x = mcwarp.square_to_von_mises_fisher(np.array([[0.5, 0.0]], dtype=np.float32), 1e-6)
    k = mpmath.mpf(float(np.float32(1e-6)))
    cos_exact = 1 + mpmath.log1p(mpmath.mpf(0.5) * mpmath.expm1(-2 * k)) / k
    assert abs(float(x[0, 2]) - float(cos_exact)) <= 4 * 2.0**-23
    assert 4e-7 < float(x[0, 2]) < 6e-7


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_vmf_kappa_zero_is_the_uniform_sphere(dtype):
    u = np.random.default_rng(3).random((10_000, 2)).astype(dtype)
    x = mcwarp.square_to_von_mises_fisher(u, 0.0)
    y = mcwarp.square_to_uniform_sphere(u)
    eps = float(np.finfo(dtype).eps)
    assert np.max(np.abs(x.astype(np.float64) - y)) <= 2 * eps
    p = mcwarp.square_to_von_mises_fisher_pdf(x, 0.0)
    assert np.allclose(p, 1 / (4 * math.pi), rtol=eps, atol=0)


@pytest.mark.parametrize("bad", [-1.0, -1e-30, math.nan, math.inf])
def test_vmf_refuses_an_invalid_kappa(bad):
    u = np.full((1, 2), 0.5)
    for call in (lambda: mcwarp.square_to_von_mises_fisher(u, bad),
                 lambda: mcwarp.square_to_von_mises_fisher_pdf(np.array([[0.0, 0.0, 1.0]]), bad),
                 lambda: mcwarp.square_to_von_mises_fisher_axis(u, bad, TRAP_AXIS)):
        with pytest.raises(ValueError, match="kappa"):
            call()


# --------------------------------------------------------------------------- Henyey-Greenstein

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("axis", ["+z", "trap", "-z"])
@pytest.mark.parametrize("g", GS)
def test_hg_stiff_g_at_the_edges_of_u(g, axis, dtype):
    """Finite unit samples with a finite pdf > 0 at u in {0, 0.5, 1 - ulp, 1}^2 and 4096
    random u; u.x = 0 is the axis (forward) for every g, u.x = 1 - ulp the far side."""
    rng = np.random.default_rng(seed_of("hg edges", g, axis, dtype.__name__))
    u = np.concatenate([edge_grid(dtype), rng.random((4096, 2)).astype(dtype)])
    a = AXES[axis]
    x = mcwarp.square_to_henyey_greenstein_axis(u, g, a)
    p = mcwarp.square_to_henyey_greenstein_axis_pdf(x, g, a)
    v = mcwarp.henyey_greenstein_axis_to_square(x, g, a)
    check_samples(x, p, dtype)
    assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
    c = x.astype(np.float64) @ unit(a)
    assert np.all(c[u[:, 0] == 0] >= 1 - 4 * np.finfo(dtype).eps)
    far = u[:, 0] >= 1 - 2.0**-24
    assert np.all(c[far] < 0) or g > 0.999  # g = 0.9999: u = 1 - 2^-24 is still t < 1


@pytest.mark.parametrize("g", GS)
def test_hg_mean_cosine_is_g_and_g_positive_is_forward(g):
    """The convention: the axis is the direction of propagation, theta the scattering
    angle.  Random u: mean cos(theta) = g within 4 standard errors, and g >= 0.5 puts most
    samples near +z (g <= -0.5 near -z).  Stratified u.x (2^18 midpoints, a quadrature of
    E[cos] with error < 5e-8): mean cos = g to 1e-7, which tells g = -1e-6 from 0 and from
    +1e-6 (an isotropic shortcut testing g < eps, or a flipped sign, fails here)."""
    rng = np.random.default_rng(seed_of("hg mean", g))
    c = mcwarp.square_to_henyey_greenstein(rng.random((N_CHI2, 2)), g)[:, 2]
    se = math.sqrt((1 + 2 * g * g) / 3 - g * g) / math.sqrt(N_CHI2)  # sd of cos(theta): E[cos^2] = (1 + 2 g^2) / 3
    assert abs(np.mean(c) - g) <= 4 * se
    if abs(g) >= 0.5:
        assert (np.mean(c > 0) > 0.5) == (g > 0)
    n = 2**18
    u = np.stack([(np.arange(n) + 0.5) / n, np.full(n, 0.3)], 1)
    for w in (mcwarp.square_to_henyey_greenstein(u, g)[:, 2],
              mcwarp.square_to_henyey_greenstein_axis(u, g, TRAP_AXIS) @ unit(TRAP_AXIS)):
        assert abs(np.mean(w) - g) <= 1e-7, np.mean(w) - g


@pytest.mark.parametrize("g", [-0.5, -1e-4, 1e-4, 0.5])
def test_hg_matches_the_exact_inverse_cdf_for_either_sign(g):
    """Both signs of g against the textbook inverse cdf in mpmath (sign bugs show here)."""
    mpmath.mp.dps = 50
    us = [0.1, 0.25, 0.5, 0.75, 0.9]
    x = mcwarp.square_to_henyey_greenstein(np.array([[a, 0.0] for a in us]), g)
    gm = mpmath.mpf(g)
    for a, z in zip(us, x[:, 2]):
        mu = (1 + gm**2 - ((1 - gm**2) / (1 + gm - 2 * gm * a)) ** 2) / (2 * gm)
        assert abs(z - float(mu)) <= 4 * 2.0**-52
        assert abs(z - (1 - 2 * a)) > 1e-6  # not the isotropic map


@pytest.mark.parametrize("bad", [1.0, -1.0, 1.5, math.nan, -math.inf])
def test_hg_refuses_g_outside_the_open_interval(bad):
    """|g| = 1 is a delta, not a density (pbrt-v4 #333 produced NaN there)."""
    u = np.full((1, 2), 0.5)
    for call in (lambda: mcwarp.square_to_henyey_greenstein(u, bad),
                 lambda: mcwarp.henyey_greenstein_to_square(np.array([[0.0, 0.0, 1.0]]), bad),
                 lambda: mcwarp.square_to_henyey_greenstein_axis(u, bad, TRAP_AXIS)):
        with pytest.raises(ValueError, match="g"):
            call()


# --------------------------------------------------------------------------- equal-area sphere

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_equal_area_is_exact_at_the_poles_and_seams(dtype):
    f = mcwarp.square_to_uniform_sphere_equal_area
    pole = f(np.array([[0.5, 0.5]], dtype=dtype))[0]
    assert pole.tolist() == [0.0, 0.0, 1.0]
    corners = f(np.array([[0, 0], [0, 1], [1, 0], [1, 1]], dtype=dtype))
    assert np.all(corners[:, :2] == 0) and np.all(corners[:, 2] == -1)
    rng = np.random.default_rng(5)
    v = rng.random(1000).astype(dtype)
    half = np.full(1000, 0.5, dtype=dtype)
    assert np.all(f(np.stack([half, v], 1))[:, 0] == 0)  # the meridian x = 0
    assert np.all(f(np.stack([v, half], 1))[:, 1] == 0)  # y = 0
    # the equator |2u - 1| + |2v - 1| = 1, at points where that holds exactly
    a = (rng.integers(0, 2**20, 1000) / 2.0**21).astype(dtype)  # |2u - 1| in [0, 1/2)
    eq = np.stack([0.5 + a, 1 - a], 1).astype(dtype)  # |2u-1| = 2a, |2v-1| = 1 - 2a
    z = f(eq)[:, 2]
    assert np.all(z == 0)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_equal_area_is_continuous_across_its_seams(dtype):
    """The octahedral folds (u = 1/2, v = 1/2, the equator's diamond) and the square's
    edges, which fold onto the lower half's meridians: (u, d) and (1 - u, d) are
    neighbours on the sphere.  Points 2^-20 apart across a seam map to directions less
    than 8 * 2^-20 apart (the map is Lipschitz with a constant below 2 sqrt 2 * 2)."""
    f = mcwarp.square_to_uniform_sphere_equal_area
    rng = np.random.default_rng(6)
    s = rng.random(2000)
    d = 2.0**-21
    pairs = [
        (np.stack([0.5 - d + 0 * s, s], 1), np.stack([0.5 + d + 0 * s, s], 1)),
        (np.stack([s, 0.5 - d + 0 * s], 1), np.stack([s, 0.5 + d + 0 * s], 1)),
        (np.stack([0.5 + s / 2, 1 - s / 2 - d], 1), np.stack([0.5 + s / 2, 1 - s / 2 + d], 1)),
        (np.stack([s, d + 0 * s], 1), np.stack([1 - s, d + 0 * s], 1)),
        (np.stack([d + 0 * s, s], 1), np.stack([d + 0 * s, 1 - s], 1)),
    ]
    for p, q in pairs:
        wp = f(p.astype(dtype)).astype(np.float64)
        wq = f(q.astype(dtype)).astype(np.float64)
        assert np.max(np.linalg.norm(wp - wq, axis=1)) <= 8 * 2 * d + 8 * np.finfo(dtype).eps


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_equal_area_round_trips_to_an_ulp_everywhere(dtype):
    """inverse(forward(u)) == u to 1 ulp of 1 (measured: 0.63 ulp), for random u and u
    within 1e-12 ... 0.1 of the north pole, the corners (south pole), the fold lines and
    the equator -- the map is a diffeomorphism near both poles, so no pole loses u."""
    eps = float(np.finfo(dtype).eps)
    rng = np.random.default_rng(seed_of("ea rt", dtype.__name__))
    n = 100_000
    lo = -7 if dtype is np.float32 else -12
    d = 10.0 ** rng.uniform(lo, -1, (n, 2))
    sgn = rng.choice([-1.0, 1.0], (n, 2))
    sets = {
        "random": rng.random((n, 2)),
        "north pole": 0.5 + sgn * d / 2,
        "corners": np.where(sgn > 0, 1 - d, d),
        "fold u = 1/2": np.stack([0.5 + sgn[:, 0] * d[:, 0], rng.random(n)], 1),
        "equator": np.stack([0.5 + d[:, 0] * 0 + rng.random(n) / 2, np.zeros(n)], 1),
    }
    sets["equator"][:, 1] = 1 - (sets["equator"][:, 0] - 0.5) + sgn[:, 1] * d[:, 1] / 4
    for name, u in sets.items():
        u = np.clip(u, 0, 1 - eps).astype(dtype)
        x = mcwarp.square_to_uniform_sphere_equal_area(u)
        assert np.all(np.isfinite(x))
        v = mcwarp.uniform_sphere_equal_area_to_square(x)
        assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
        err = np.max(np.abs(v.astype(np.float64) - u))
        assert err <= eps, f"{name}: round trip error {err / eps:.3g} ulps"


def test_equal_area_float32_matches_float64():
    u = np.random.default_rng(8).random((100_000, 2)).astype(np.float32)
    x32 = mcwarp.square_to_uniform_sphere_equal_area(u).astype(np.float64)
    x64 = mcwarp.square_to_uniform_sphere_equal_area(u.astype(np.float64))
    assert np.max(np.abs(x32 - x64)) <= 4 * 2.0**-23


# --------------------------------------------------------------------------- cones about an axis

def _cone_axis(dtype, alpha, axis, n, seed, which="cone"):
    rng = np.random.default_rng(seed)
    u = rng.random((n, 2), dtype=dtype) if dtype is np.float32 else rng.random((n, 2))
    if which == "cone":
        x = mcwarp.square_to_uniform_cone_axis(u, alpha, axis)
        return x, mcwarp.square_to_uniform_cone_axis_pdf(x, alpha, axis)
    x = mcwarp.square_to_uniform_cap_axis(u, cone_t(alpha), axis)
    return x, mcwarp.square_to_uniform_cap_axis_pdf(x, cone_t(alpha), axis)


def test_cone_axis_the_reported_float32_sample_has_a_positive_pdf():
    """The issue's sample: u = (0x1.fffeep-1, 0x1.422b9p-4), half-angle 1e-3, axis from
    (0.3, 0.2, 0.9), float32.  Rotated to the world and back to the cone's frame, its t
    exceeds t_max (1 + 8 eps), so the +z pdf (which keeps its 8-ulp relative slack) gives 0;
    the axis form's pdf, with the angular slack, accepts it (and every sample below)."""
    u = np.array([[float.fromhex("0x1.fffeep-1"), float.fromhex("0x1.422b9p-4")]], dtype=np.float32)
    w = mcwarp.square_to_uniform_cone_axis(u, 1e-3, TRAP_AXIS)
    p = mcwarp.square_to_uniform_cone_axis_pdf(w, 1e-3, TRAP_AXIS)
    t_max = float(2 * np.sin(np.float32(0.5e-3)) ** 2)
    assert np.isfinite(p[0]) and abs(p[0] * 2 * math.pi * t_max - 1) <= 1e-6
    local = mcwarp.frame_to_local(w, TRAP_AXIS)
    assert mcwarp.square_to_uniform_cone_pdf(local, 1e-3)[0] == 0  # the trap, via the +z pdf
    assert mcwarp.uniform_cone_axis_to_square(w, 1e-3, TRAP_AXIS)[0, 0] > 0.999


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("alpha", [1e-3, 1e-5])
def test_cone_axis_no_sample_has_pdf_zero_in_1e7(alpha, dtype):
    """10^7 samples about the trap axis (the issue: 120 and 11,262 pdf-0 samples per 1e7 in
    float32 at 1e-3 and 1e-5 rad): none has pdf 0, for the cone and the cap form."""
    for which in ("cone", "cap"):
        for k in range(2):
            x, p = _cone_axis(dtype, alpha, TRAP_AXIS, 5_000_000, seed_of("1e7", alpha, dtype.__name__, which, k),
                              which)
            assert np.all(np.isfinite(x))
            assert np.count_nonzero(~(p > 0)) == 0


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("axis", list(AXES))
@pytest.mark.parametrize("alpha", [1e-7, 1e-5, 1e-3, 0.3, math.pi / 2, math.pi - 1e-6, math.pi])
def test_cone_axis_samples_have_positive_pdf_about_every_axis(alpha, axis, dtype):
    """Edges of u and 1e5 samples per axis (including -z, within 1e-8 of -z, and
    1 + z = 5e-7) and per size; u.x near 1 is oversampled, where the edge is."""
    rng = np.random.default_rng(seed_of("cone axes", alpha, axis, dtype.__name__))
    u = rng.random((100_000, 2))
    u[:50_000, 0] = 1 - rng.random(50_000) * min(1.0, 1e3 * np.finfo(dtype).eps / alpha)
    u = np.concatenate([edge_grid(dtype), np.clip(u, 0, 1).astype(dtype)])
    for fwd, pdf, inv, size in (
            (mcwarp.square_to_uniform_cone_axis, mcwarp.square_to_uniform_cone_axis_pdf,
             mcwarp.uniform_cone_axis_to_square, alpha),
            (mcwarp.square_to_uniform_cap_axis, mcwarp.square_to_uniform_cap_axis_pdf,
             mcwarp.uniform_cap_axis_to_square, cone_t(alpha))):
        x = fwd(u, size, AXES[axis])
        check_samples(x, pdf(x, size, AXES[axis]), dtype)
        v = inv(x, size, AXES[axis])
        assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("alpha", [1e-5, 1e-3, 0.3, 2.0])
def test_cone_axis_pdf_is_zero_outside_its_slack(alpha, dtype):
    """The slack is angular, 4 eps (plus 8 eps relative): directions 16 eps (and 1e-5
    relative) beyond the edge get pdf 0, directions as far inside get 1 / (2 pi t_max)."""
    eps = float(np.finfo(dtype).eps)
    a = unit(TRAP_AXIS)
    f = np.linalg.svd(np.stack([a, a, a]))[2]  # f[1], f[2] span the plane normal to a
    phi = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    for sign, positive in ((1, False), (-1, True)):
        theta = alpha * (1 + sign * 1e-5) + sign * 16 * eps
        w = (np.cos(theta) * a[None, :] + np.sin(theta) * (np.cos(phi)[:, None] * f[1] + np.sin(phi)[:, None] * f[2]))
        p = mcwarp.square_to_uniform_cone_axis_pdf(w.astype(dtype), alpha, TRAP_AXIS)
        assert np.all(p > 0) if positive else np.all(p == 0)


def test_plus_z_cone_keeps_its_relative_slack():
    """The +z cone's pdf keeps the 8-ulp relative slack (t from x, y exact near the pole):
    t = t_max (1 + 32 eps) is outside for it, inside for the axis form (angular slack)."""
    eps = 2.0**-23
    t_max = float(2 * np.sin(np.float32(0.5e-3)) ** 2)
    for scale, inside in ((1 + 32 * eps, False), (1 + 2 * eps, True)):
        t = t_max * scale
        w = np.array([[math.sqrt(t * (2 - t)), 0.0, 1 - t]], dtype=np.float32)
        assert (mcwarp.square_to_uniform_cone_pdf(w, 1e-3)[0] > 0) == inside
        assert mcwarp.square_to_uniform_cone_axis_pdf(w, 1e-3, (0.0, 0.0, 1.0))[0] > 0


# --------------------------------------------------------------------------- float32 against float64

F32_F64 = (
    [("square_to_von_mises_fisher", (k,)) for k in (0.0, 1e-8, 1e-6, 1e-3, 10.0, 1e3, 1e5, 1e7)]
    + [("square_to_von_mises_fisher_axis", (k, AXES["near -z"])) for k in (1e-6, 1e7)]
    + [("square_to_henyey_greenstein", (float(np.float32(g)),)) for g in GS]
    + [("square_to_henyey_greenstein_axis", (float(np.float32(g)), TRAP_AXIS)) for g in (-0.9999, 0.5)]
    + [("square_to_uniform_sphere_equal_area", ())]
    + [("square_to_uniform_cone_axis", (a, AXES["-z"])) for a in (1e-7, 1e-3, math.pi - 1e-6)]
    + [("square_to_uniform_cap_axis", (float(np.float32(t)), AXES["-z"])) for t in (5e-15, 1.0, 2.0)]
)


@pytest.mark.parametrize("stem, params", F32_F64, ids=[f"{s[10:]}{list(p)[:1]}" for s, p in F32_F64])
def test_float32_matches_float64(stem, params):
    """The same (float32-exact) u and parameters in both precisions: directions within
    8 float32 ulps of 1 (u.x = 1 is left out: it clamps to 1 - 2^-24 and 1 - 2^-53, a
    different sample by design); pdfs within 1e-4 relative away from lobe tails."""
    rng = np.random.default_rng(seed_of("f32 f64", stem, params))
    u = np.concatenate([edge_grid(np.float32), rng.random((20_000, 2), dtype=np.float32)])
    u = u[u[:, 0] < 1]
    fwd, pdf = W[stem].forward, W[stem].pdf
    x32, x64 = fwd(u, *params), fwd(u.astype(np.float64), *params)
    assert np.all(np.isfinite(x32)) and np.all(np.isfinite(x64))
    assert np.max(np.abs(x32.astype(np.float64) - x64)) <= 8 * 2.0**-23
    p32, p64 = pdf(x32, *params).astype(np.float64), pdf(x64, *params)
    body = u[:, 0] < 0.99
    # (about an oblique axis a sharp lobe's pdf follows the float32 point's angle, known
    # to ~eps: 3 g sin(theta) eps / D or kappa sin(theta) eps relative, see limit())
    sharp = stem.endswith("_axis") and (abs(params[0]) >= 0.99 if "henyey" in stem else params[0] > 1e3)
    if "cone" not in stem and "cap" not in stem and not sharp:
        assert np.max(np.abs(p32[body] / p64[body] - 1)) <= 1e-4


# --------------------------------------------------------------------------- chi-square and power

def _case(stem, params, dtype, pdf_params=None, pdf_scale=1.0, sample_params=None):
    fwd, pdf = W[stem].forward, W[stem].pdf
    sp = params if sample_params is None else sample_params
    pp = params if pdf_params is None else pdf_params
    return (lambda n, rng: fwd(rng.random((n, 2), dtype=dtype), *sp),
            lambda x: pdf_scale * pdf(x, *pp).astype(np.float64))


def _domain(stem, params, tail=1e-3):
    axis = params[-1] if stem.endswith("_axis") else (0.0, 0.0, 1.0)
    if "von_mises" in stem:
        return validate.Domain.cap(axis, vmf_t_quantile(params[0], 1 - tail))
    if "henyey" in stem:
        # HG has power-law tails: the whole sphere about the lobe, whose rows the validator's
        # default (adaptive) binning places at the pdf's own quantiles
        g = params[0]
        lobe = axis if g >= 0 else tuple(-c for c in axis)
        return validate.Domain.sphere(lobe)
    if "cone" in stem:
        return validate.Domain.cap(axis, cone_t(params[0]))
    if "cap" in stem:
        return validate.Domain.cap(axis, params[0])
    return validate.Domain.sphere()


CHI2 = [
    ("square_to_von_mises_fisher", (10.0,)),
    ("square_to_von_mises_fisher", (1e7,)),
    ("square_to_von_mises_fisher_axis", (10.0, TRAP_AXIS)),
    ("square_to_von_mises_fisher_axis", (1e5, AXES["near -z"])),
    ("square_to_henyey_greenstein", (0.5,)),
    ("square_to_henyey_greenstein", (-0.9,)),
    ("square_to_henyey_greenstein", (0.9999,)),
    ("square_to_henyey_greenstein_axis", (-0.9, TRAP_AXIS)),
    ("square_to_henyey_greenstein_axis", (0.999, AXES["oblique"])),
    ("square_to_uniform_sphere_equal_area", ()),
    ("square_to_uniform_cone_axis", (0.1, TRAP_AXIS)),
    ("square_to_uniform_cone_axis", (1e-3, AXES["near -z"])),
    ("square_to_uniform_cap_axis", (0.05, AXES["oblique"])),
    ("square_to_uniform_cap_axis", (1.7, TRAP_AXIS)),
]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, params", CHI2, ids=[f"{s[10:]}{list(p)[:1]}" for s, p in CHI2])
def test_chi2_goodness_of_fit(stem, params, dtype):
    sampler, pdf = _case(stem, params, dtype)
    res = validate.chi2_test(sampler, pdf, _domain(stem, params), n_samples=N_CHI2,
                             seed=seed_of("chi2", stem, params, dtype.__name__), alpha=ALPHA_TEST)
    assert res.dof >= 20, str(res)
    assert res.passed, str(res)


POWER = [  # (stem, params, the pdf's wrong parameters or scale, or the sampler's)
    ("square_to_von_mises_fisher", (10.0,), {"pdf_params": (10.2,)}),
    ("square_to_von_mises_fisher_axis", (1e5, TRAP_AXIS), {"pdf_params": (1.02e5, TRAP_AXIS)}),
    ("square_to_henyey_greenstein", (0.5,), {"pdf_params": (0.51,)}),
    ("square_to_henyey_greenstein_axis", (-0.9, TRAP_AXIS), {"pdf_params": (-0.918, TRAP_AXIS)}),
    # 1 - g 2 % off: a sharp lobe whose mass barely moves (4e6 samples, see below)
    ("square_to_henyey_greenstein", (0.99,), {"pdf_params": (0.99 * 1.0002,)}),
    ("square_to_uniform_sphere_equal_area", (), {"pdf_scale": 1.02}),
    ("square_to_uniform_cone_axis", (0.1, TRAP_AXIS), {"sample_params": (0.102, TRAP_AXIS)}),
    ("square_to_uniform_cone_axis", (1e-3, TRAP_AXIS), {"sample_params": (1.02e-3, TRAP_AXIS)}),
    ("square_to_uniform_cap_axis", (0.05, AXES["oblique"]), {"sample_params": (0.05 * 1.02**2, AXES["oblique"])}),
]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, params, wrong", POWER, ids=[f"{s[10:]}{list(p)[:1]}" for s, p, _ in POWER])
def test_chi2_power_rejects_a_2_percent_error(stem, params, wrong, dtype):
    """The same chi-square test with kappa, g (or 1 - g) 2 % off in the pdf, the pdf 2 %
    high, or samples from a cone 2 % wider, must reject."""
    sampler, pdf = _case(stem, params, dtype, **wrong)
    # g = 0.99 vs 0.9902 shifts cell probabilities by under 1 %: the statistic's excess
    # grows as n eps^2, so that case takes 4e6 samples (the control at 1e6 passes above)
    n = 4 * N_CHI2 if params == (0.99,) else N_CHI2
    res = validate.chi2_test(sampler, pdf, _domain(stem, params), n_samples=n,
                             seed=seed_of("chi2", stem, params, dtype.__name__), alpha=ALPHA_TEST)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


# --------------------------------------------------------------------------- integrals, Jacobian, round trips

INTEGRALS = (
    [("square_to_von_mises_fisher", (k,)) for k in (0.0, 1e-6, 10.0, 1e3, 1e7)]
    + [("square_to_von_mises_fisher_axis", (k, TRAP_AXIS)) for k in (1e-3, 1e5)]
    + [("square_to_henyey_greenstein", (g,)) for g in (-0.9999, -0.5, 0.0, 1e-6, 0.5, 0.9999)]
    + [("square_to_henyey_greenstein_axis", (g, AXES["near -z"])) for g in (-0.99, 0.9)]
    + [("square_to_uniform_sphere_equal_area", ())]
    + [("square_to_uniform_cone_axis", (a, ax)) for a in (1e-5, 1e-3, 0.3, math.pi - 1e-6)
       for ax in (TRAP_AXIS, AXES["-z"])]
    + [("square_to_uniform_cap_axis", (t, TRAP_AXIS)) for t in (5e-11, 0.05, 2.0)]
)


@pytest.mark.parametrize("stem, params", INTEGRALS, ids=[f"{s[10:]}{list(p)[:1]}" for s, p in INTEGRALS])
def test_pdf_integrates_to_one(stem, params):
    """Over the whole sphere, float64, to 1e-6 (the cubature in t = exp(v) about the lobe's
    own axis resolves lobes of any width; cone edges are given as breaks)."""
    dom = _domain(stem, params)
    whole = validate.Domain.sphere(tuple(dom.axis))
    kw = {"breaks": [dom.t_max]} if ("cone" in stem or "cap" in stem) and dom.t_max < 2 else {}
    pdf = W[stem].pdf
    value, err = validate.pdf_integral(lambda x: pdf(x, *params), whole, rtol=1e-8, **kw)
    assert np.isfinite(value) and err <= 1e-6
    assert abs(value - 1) <= 1e-6, f"integral {value} +- {err}"


def test_float32_cone_axis_pdf_integral_within_its_angular_slack():
    """In float32 the axis forms' support is widened by the angular slack, 2 * 4 eps / alpha
    relative in t (1e-3 at alpha = 1e-3; 10 % at 1e-5 rad, where float32 cannot place a
    direction about an oblique axis to better than that anyway): the float32 pdf at rounded
    points integrates to 1 within that, and to 1e-4 for cones of 0.3 rad and more."""
    eps = 2.0**-23
    for alpha in (1e-3, 0.3):
        pdf = lambda x, a=alpha: mcwarp.square_to_uniform_cone_axis_pdf(x.astype(np.float32), a, TRAP_AXIS)  # noqa: E731
        t = float(2 * np.sin(np.float32(alpha / 2)) ** 2)
        value, err = validate.pdf_integral(lambda x: pdf(x).astype(np.float64),
                                           validate.Domain.sphere(TRAP_AXIS), rtol=1e-5, breaks=[t])
        bound = max(1e-4, 3 * 2 * 4 * eps / alpha)
        assert abs(value - 1) <= bound, (alpha, value, err)


JACOBIAN = (
    [("square_to_von_mises_fisher", (k,)) for k in (0.0, 1e-3, 10.0, 1e3)]
    + [("square_to_von_mises_fisher_axis", (k, ax)) for k in (1.0, 100.0) for ax in (TRAP_AXIS, AXES["near -z"])]
    + [("square_to_henyey_greenstein", (g,)) for g in (-0.9, -1e-4, 0.0, 0.5, 0.99)]
    + [("square_to_henyey_greenstein_axis", (g, TRAP_AXIS)) for g in (-0.5, 0.9)]
    + [("square_to_uniform_sphere_equal_area", ())]
    + [("square_to_uniform_cone_axis", (a, TRAP_AXIS)) for a in (1e-3, 0.3, 2.5)]
    + [("square_to_uniform_cap_axis", (t, AXES["-z"])) for t in (0.05, 1.9)]
)


@pytest.mark.parametrize("stem, params", JACOBIAN, ids=[f"{s[10:]}{list(p)[:1]}" for s, p in JACOBIAN])
def test_pdf_times_jacobian_is_one(stem, params):
    """pdf(forward(u)) |det J(u)| == 1 within 2e-5 (float64 central differences); for the
    equal-area map away from its fold lines, where it is not differentiable."""
    rng = np.random.default_rng(seed_of("jacobian", stem, params))
    u = 1e-3 + (1 - 2e-3) * rng.random((4000, 2))
    if "equal_area" in stem:
        a, b = np.abs(2 * u[:, 0] - 1), np.abs(2 * u[:, 1] - 1)
        u = u[(a > 1e-4) & (b > 1e-4) & (np.abs(a + b - 1) > 1e-4)]
    fwd, pdf = W[stem].forward, W[stem].pdf
    ratio = validate.jacobian_ratio(lambda v: fwd(v, *params), lambda w: pdf(w, *params), u)
    assert np.all(np.isfinite(ratio))
    assert np.max(np.abs(ratio - 1)) <= 2e-5, f"worst {np.max(np.abs(ratio - 1)):.3g}"


ROUND = (
    [("square_to_von_mises_fisher", (k,)) for k in (0.0, 1e-6, 10.0, 1e7)]
    + [("square_to_von_mises_fisher_axis", (k, ax)) for k in (1e-3, 1e3) for ax in (TRAP_AXIS, AXES["-z"])]
    + [("square_to_henyey_greenstein", (g,)) for g in (-0.9999, -1e-4, 0.0, 0.5, 0.9999)]
    + [("square_to_henyey_greenstein_axis", (g, ax)) for g in (-0.5, 0.9) for ax in (TRAP_AXIS, AXES["near -z"])]
    + [("square_to_uniform_sphere_equal_area", ())]
    + [("square_to_uniform_cone_axis", (a, ax)) for a in (1e-5, 0.3, math.pi - 1e-6) for ax in (TRAP_AXIS, AXES["-z"])]
    + [("square_to_uniform_cap_axis", (t, TRAP_AXIS)) for t in (5e-11, 1.0)]
)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, params", ROUND, ids=[f"{s[10:]}{list(p)[:1]}" for s, p in ROUND])
def test_inverse_round_trip(stem, params, dtype):
    """inverse(forward(u)) == u for u in [1e-3, 1 - 1e-3]^2 (azimuth on the circle), to
    64 ulps plus the conditioning of world coordinates (as tests/test_warps.py states it:
    u.x may move by eps sin(theta) 2 pi pdf, u.y by eps / (2 pi sin(theta)), and by the
    second-order (4 eps)^2 pdf 4 pi for the narrowest cones); about +z to 8 ulps plus
    that; the equal-area map to 8 ulps."""
    rng = np.random.default_rng(seed_of("round trip", stem, params, dtype.__name__))
    u = (1e-3 + (1 - 2e-3) * rng.random((50_000, 2))).astype(dtype)
    fwd, pdf, inv = W[stem].forward, W[stem].pdf, W[stem].inverse
    x = fwd(u, *params)
    v = inv(x, *params)
    assert v.dtype == dtype and np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
    d = np.abs(v.astype(np.float64) - u)
    eps = float(np.finfo(dtype).eps)
    if "equal_area" in stem:
        assert np.max(d) <= 8 * eps
        return
    d[:, 1] = np.minimum(d[:, 1], 1 - d[:, 1])
    axis = unit(params[-1]) if stem.endswith("_axis") else np.array([0.0, 0.0, 1.0])
    x64 = x.astype(np.float64)
    sin_theta = np.linalg.norm(np.cross(x64, axis), axis=1)
    dudt = 2 * np.pi * pdf(x, *params).astype(np.float64)
    k = 64 if stem.endswith("_axis") else 8
    # an angle error a moves t by sin(theta) a + a^2 / 2: the second term matters for cones
    # narrower than a few ulps of a radian (1e-5 rad in float32: a ~ eps is 1 % of it)
    tol_x = k * eps * (1 + sin_theta * dudt) + 2 * (4 * eps) ** 2 * dudt
    assert np.all(d[:, 0] <= tol_x), np.max(d[:, 0] / tol_x)
    assert np.all(d[:, 1] <= k * eps * (1 + 1 / (2 * np.pi * np.maximum(sin_theta, 1e-300))))


# --------------------------------------------------------------------------- accuracy in ulps

# Every row of _accuracy_lobes.SWEEPS (the stiff ones included: vMF kappa 0 ... 1e7, HG
# g = +-0.9999 and 1e-6, cones of 1e-7 rad about the trap axis ...) is checked against its
# bounds by tests/test_accuracy.py, which mcwarp.accuracy wires to these references.


@pytest.mark.parametrize("tag", ["f32", "f64"])
@pytest.mark.parametrize("stem, params", [
    ("square_to_henyey_greenstein_axis", (0.9999, TRAP_AXIS)),
    ("square_to_henyey_greenstein_axis", (-0.9999, TRAP_AXIS)),
    ("square_to_von_mises_fisher_axis", (1e5, TRAP_AXIS))])
def test_axis_pdf_is_accurate_about_the_axis_the_code_uses(monkeypatch, stem, params, tag):
    """The pdf notes for sharp lobes about an arbitrary axis are the axis' rounding, not
    the pdf: with the reference about the axis as mcw__param_axis normalises it in the
    working precision, the HG pdf is within 16 ulps at g = +-0.9999 and the vMF pdf
    within its exp(-kappa t) conditioning (kappa t <= 36.7, a few ulps of t: 128 ulps)."""
    dt = np.float32 if tag == "f32" else np.float64

    def axis_wp(q):
        a = np.asarray(q[-1], dtype=dt)
        n = np.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
        return L._unit([mpmath.mpf(float(c)) for c in a / n])

    monkeypatch.setattr(L, "_axis_of", axis_wp)
    r = A.measure(stem, "", params, tag, n_random=32)
    assert r.bad == []
    assert r.pdf.max() <= (16 if "henyey" in stem else 128), r.pdf.max()
