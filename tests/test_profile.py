"""The profile warps (mcwarp/profile.h): tent, linear, exponential, normal (1-D); tent,
bilinear, Box-Muller normal (planar).

Accuracy against the 50-digit references of mcwarp._accuracy_profile at the stiff
parameters (linear ends v0 ~ v1 and zeros, exponential rate x_max from 1e-8 to 1e3 and
rates 1e-8 / 1e8, normal tails to |x| = 8 in float64 and 5 in float32, bilinear corners
with zeros); the PEER-TRAPS inputs for 1-D profiles; the edge set of u; chi-square
goodness of fit per warp and a power test per warp (a 2 % parameter error, or the pdf
times 1.02 where there is no parameter, must be rejected); pdf integrals; pdf * dx/du == 1;
round trips; float32 and float64.

Statistical tests: Pearson chi-square (mcwarp.validate.chi2_test) with fixed seeds, at
the per-test level ALPHA_TEST of tests/test_warps.py (the Sidak share of a family-wise
0.01), so every result is deterministic.
"""
import math

import mpmath
import numpy as np
import pytest
from scipy import special

import mcwarp
from mcwarp import _accuracy_profile as ref
from mcwarp import validate
from mcwarp.accuracy import _Prec

from test_warps import ALPHA_TEST, N_CHI2, seed_of  # noqa: E402

W = {w.stem: w for w in mcwarp.registry() if w.module == "profile"}
DTYPES = [np.float32, np.float64]
IDS = {np.float32: "f32", np.float64: "f64"}
TAG = {np.float32: "f32", np.float64: "f64"}
EPS = {np.float32: 2.0**-23, np.float64: 2.0**-52}
EDGE_U = (0.0, 2.0**-24, 2.0**-53, 0.5, 1 - 2.0**-24, 1 - 2.0**-53, 1.0)
BOUND_REL, BOUND_PDF, BOUND_INV = 8.0, 16.0, 8.0

mpmath.mp.dps = ref.DIGITS


def _mpf(x):
    return mpmath.mpf(float(x))


def _params_in(dtype, params):
    """The parameters as the working precision holds them (what the C code receives)."""
    return tuple(float(dtype(q)) if np.ndim(q) == 0 else tuple(float(c) for c in np.asarray(q, dtype))
                 for q in params)


def _rows():
    return [(s, lab, q) for s, lab, q in ref.SWEEPS]


ROW_IDS = [f"{s}[{lab}]" if lab else s for s, lab, _ in ref.SWEEPS]


def test_every_profile_warp_has_a_reference_and_a_sweep():
    assert set(W) == set(ref.REFERENCES) == {s for s, _, _ in ref.SWEEPS}
    assert len(W) == 7
    for w in W.values():
        assert w.has_inverse and w.measure == ("length" if w.dim_in == 1 else "area")
        assert ref.lobe_axis(w.stem, ()) is None


# --------------------------------------------------------------------------- accuracy

def _errors(stem, params, dtype, u):
    """Largest relative error of the point, relative error of the pdf and absolute
    error of the inverse, in ulps of the precision, against the reference; plus hard
    failures (non-finite, pdf <= 0 or not normal, inverse outside [0, 1))."""
    w = W[stem]
    P = _Prec(TAG[dtype])
    fwd, pdf_ref, inv_ref = ref.REFERENCES[stem]
    u = np.asarray(u, dtype)
    x = w.forward(u, *params)
    p = w.pdf(x, *params)
    v = w.inverse(x, *params)
    q = _params_in(dtype, params)
    bad = []
    if not np.all(np.isfinite(x)):
        bad.append("forward not finite")
    if not np.all(np.isfinite(p) & (p >= np.finfo(dtype).tiny)):
        bad.append("pdf not a positive normal number at a sample")
    if not np.all(np.isfinite(v) & (v >= 0) & (v < 1)):
        bad.append("inverse outside [0, 1)")
    X = x.reshape(len(u), -1)
    V = v.reshape(len(u), -1)
    U = u.reshape(len(u), -1)
    e_rel, e_pdf, e_inv = [0.0], [0.0], [0.0]
    for i in range(len(u)):
        r = fwd([_mpf(c) for c in U[i]], q, P)
        r = r if isinstance(r, list) else [r]
        ours = [_mpf(c) for c in X[i]]
        if stem == "square_to_std_normal":  # a point of the plane: relative distance
            n = mpmath.sqrt(r[0] ** 2 + r[1] ** 2)
            d = mpmath.sqrt((ours[0] - r[0]) ** 2 + (ours[1] - r[1]) ** 2)
            e_rel.append(float(d / n / P.eps) if n > 0 else float(d / P.eps))
        else:  # per coordinate, relative where the reference is a normal number
            e_rel += [float(abs(a - b) / abs(b) / P.eps) for a, b in zip(ours, r) if abs(b) >= P.tiny]
            e_rel += [float(abs(a - b) / P.eps) for a, b in zip(ours, r) if abs(b) < P.tiny]
        pr = pdf_ref(ours, q, P)
        if pr > 0:
            e_pdf.append(float(abs(_mpf(p.flat[i]) - pr) / pr / P.eps))
        else:
            bad.append(f"sample outside the reference's support at u = {U[i].tolist()}")
        vr = inv_ref(ours, q, P)
        vr = vr if isinstance(vr, list) else [vr]
        d = [abs(_mpf(a) - b) for a, b in zip(V[i], vr)]
        if stem == "square_to_std_normal":  # the azimuth: on the circle, away from seam / centre
            d[1] = min(d[1], 1 - d[1])
            if min(vr[1], 1 - vr[1]) < 1e-3 or mpmath.sqrt(r[0] ** 2 + r[1] ** 2) < 1e-3:
                d[1] = 0
        e_inv.append(float(max(d) / P.eps))
    return max(e_rel), max(e_pdf), max(e_inv), bad


def _accuracy_inputs(dim, dtype, n=96, seed=0):
    e = np.array(EDGE_U + (0.5 - 2.0**-53, 0.5 + 2.0**-52), dtype)
    if dim == 1:
        grid = e
        rnd = np.random.default_rng(seed).random(n).astype(dtype)
    else:
        grid = np.stack(np.meshgrid(e, e, indexing="ij"), -1).reshape(-1, 2)
        rnd = np.random.default_rng(seed).random((n, 2)).astype(dtype)
    return np.concatenate([rnd, grid])


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, label, params", _rows(), ids=ROW_IDS)
def test_accuracy_against_mpmath(stem, label, params, dtype):
    """Point <= 8 ulps relative (plane: relative distance), pdf <= 16 ulps relative,
    inverse <= 8 ulps absolute, on random u and the edge set, at every row of the
    accuracy table; no hard failure (the pdf at every sample a normal number > 0)."""
    rel, pdf, inv, bad = _errors(stem, params, dtype, _accuracy_inputs(W[stem].dim_in, dtype))
    assert not bad, bad
    for metric, value, bound in (("point", rel, BOUND_REL), ("pdf", pdf, BOUND_PDF), ("inverse", inv, BOUND_INV)):
        why = ref.limit(stem, label, TAG[dtype], {"point": "sin"}.get(metric, metric))
        assert why is not None or value <= bound, f"{metric} error {value:.3g} ulps > {bound}"


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_normal_tails_against_mpmath(dtype):
    """The quantile at u = Phi(x) for x out to -8 / +8 (float64) and -5 / +5 (float32)
    (and u from 2^-122 to 1 - ulp), relative error <= 8 ulps; pdf and cdf likewise."""
    x_max = 8.0 if dtype is np.float64 else 5.0
    xs = np.linspace(-x_max, x_max, 81)
    us = np.array([float(mpmath.ncdf(x)) for x in xs] + [2.0**-122, 1e-30, 1e-20, 1e-9, 1e-5])
    us = us.astype(dtype)
    us = us[(us > 0) & (us < 1)]
    rel, pdf, inv, bad = _errors("interval_to_std_normal", (), dtype, us)
    assert not bad and rel <= 4 and pdf <= 4 and inv <= 2, (rel, pdf, inv, bad)
    # Box-Muller: radii out to sqrt(-2 log 2^-53) = 8.6 and, at u.x = 0, 13.0
    ux = np.array([2.0**-122, 2.0**-53, 2.0**-24, 1e-9, 1e-3, 0.3, 0.9, 1 - 2.0**-24, 1.0])
    uu = np.stack(np.meshgrid(ux, [0.0, 0.1, 0.25, 0.37, 0.5, 0.8]), -1).reshape(-1, 2)
    rel, pdf, inv, bad = _errors("square_to_std_normal", (), dtype, uu)
    assert not bad and rel <= 4 and pdf <= 4 and inv <= 4, (rel, pdf, inv, bad)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_exponential_stiff_sweep(dtype):
    """rate x_max from 1e-8 to 1e3 (every decade) at rates 1e-8, 1 and 1e8, and the
    untruncated rates 1e-8 and 1e8, against mpmath; on u near 0, near 1, and where the
    two forms of the forward map meet (u E = -1/2)."""
    worst = [0.0, 0.0, 0.0]
    for rate in (1e-8, 1.0, 1e8):
        for ax in [10.0**k for k in range(-8, 4)] + [math.log(2) * 2, math.inf]:
            x_max = ax / rate
            E = -math.expm1(-ax)
            meet = [0.5 / E * (1 + d) for d in (-1e-6, 0.0, 1e-6)] if E > 0.5 else []
            u = np.array([0.0, 2.0**-60, 1e-12, 1e-3, 0.25, 0.5, 0.75, 0.999, 1 - 2.0**-24, 1.0] + meet, dtype)
            rel, pdf, inv, bad = _errors("interval_to_exponential", (rate, x_max), dtype, u)
            assert not bad, (rate, x_max, bad)
            worst = [max(a, b) for a, b in zip(worst, (rel, pdf, inv))]
    assert worst[0] <= BOUND_REL and worst[1] <= BOUND_PDF and worst[2] <= BOUND_INV, worst


# --------------------------------------------------------------------------- traps

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_edges_give_finite_samples_with_normal_positive_pdf(dtype):
    """Every edge u in {0, 2^-24, 2^-53, 0.5, 1 - 2^-24, 1 - 2^-53, 1} (in every
    combination for the planar warps) at every parameter row: finite output, a pdf that
    is a finite normal number > 0 (flush-to-zero safe), an inverse in [0, 1)."""
    e = np.array(EDGE_U, dtype)
    for stem, label, params in ref.SWEEPS:
        w = W[stem]
        u = e if w.dim_in == 1 else np.stack(np.meshgrid(e, e), -1).reshape(-1, 2)
        x = w.forward(u, *params)
        p = w.pdf(x, *params)
        v = w.inverse(x, *params)
        assert x.dtype == dtype and np.all(np.isfinite(x)), (stem, label)
        assert np.all(np.isfinite(p) & (p >= np.finfo(dtype).tiny)), (stem, label, p)
        assert np.all((v >= 0) & (v < 1)), (stem, label)


def test_linear_density_has_no_branch_trap():
    """PEER-TRAPS: Mitsuba switches formulas at |a - b| > 1e-4 (a + b); the branch-free
    form is exact to a few ulps on both sides of that line and at a = b, where x = u."""
    u = np.random.default_rng(3).random(2000)
    assert np.max(np.abs(mcwarp.interval_to_linear(u, (1.0, 1.0)) - u) / u) <= 2**-52
    for d in (1e-12, 1e-9, 0.99e-4, 1e-4, 1.01e-4, 1e-3):
        rel, pdf, inv, bad = _errors("interval_to_linear", ((1.0, 1.0 + d),), np.float64, u[:64])
        assert not bad and rel <= 4 and pdf <= 4 and inv <= 4, (d, rel, pdf, inv)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_linear_zero_ends_and_scale(dtype):
    """v0 = 0: x = sqrt(u); v1 = 0: x = 1 - sqrt(1 - u); u = 0 with v0 = 0 is no 0/0 and
    gives x = 2^-63 / 2^-511 (pdf > 0); ends of any scale give the same samples
    (1e-30 v1 and 1e30 in float32, whose squares would under- and overflow)."""
    u = np.random.default_rng(4).random(1000).astype(dtype)
    eps = EPS[dtype]
    x = mcwarp.interval_to_linear(u, (0.0, 1.0))
    assert np.max(np.abs(x - np.sqrt(u)) / np.sqrt(u)) <= 2 * eps
    x = mcwarp.interval_to_linear(u, (1.0, 0.0))
    y = u.astype(np.float64) / (1 + np.sqrt(1 - u.astype(np.float64)))  # 1 - sqrt(1 - u)
    assert np.max(np.abs(x - y) / y) <= 4 * eps
    tiny = 2.0**-63 if dtype is np.float32 else 2.0**-511
    z = mcwarp.interval_to_linear(np.array([0.0], dtype), (0.0, 1.0))
    assert z[0] == dtype(tiny) and mcwarp.interval_to_linear_pdf(z, (0.0, 1.0))[0] > 0
    assert mcwarp.interval_to_linear_pdf(np.array([0.0], dtype), (0.0, 1.0))[0] == 0
    for scale in (1e-30, 1e30):
        a = mcwarp.interval_to_linear(u, (0.25 * scale, 1.5 * scale))
        assert np.array_equal(a, mcwarp.interval_to_linear(u, (0.25, 1.5))) or \
            np.max(np.abs(a - mcwarp.interval_to_linear(u, (0.25, 1.5))) / a) <= 2 * eps
    assert np.array_equal(mcwarp.interval_to_linear(u, (1e-30, 1e-30)), u)
    rel, pdf, inv, bad = _errors("interval_to_linear", ((1e-30, 1.0),), dtype, u[:64])
    assert not bad and rel <= 4 and pdf <= 4 and inv <= 4


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_exponential_traps(dtype):
    """-log1p(-u), not -log(1 - u): u = 2^-60 gives x = 2^-60 / rate (1 - u would round
    to 1 and give 0); u = 1 stays finite (the tail ends at 16.6 / rate or 36.7 / rate);
    truncated samples stay <= x_max with pdf > 0 even when rate x_max = 1e3."""
    for rate in (1e-8, 1.0, 1e8):
        x = mcwarp.interval_to_exponential(np.array([2.0**-60, 1.0], dtype), rate)
        assert abs(x[0] / (2.0**-60 / rate) - 1) <= 2 * EPS[dtype]
        top = -math.log(2.0**-24 if dtype is np.float32 else 2.0**-53) / rate
        assert np.isfinite(x[1]) and abs(x[1] / top - 1) <= 4 * EPS[dtype]
    for rate, x_max in ((1.0, 1e-8), (1.0, 3.0), (1.0, 1e3), (1e8, 1e-5)):
        u = np.linspace(0, 1, 1001).astype(dtype)
        x = mcwarp.interval_to_exponential(u, rate, x_max)
        assert np.all((x >= 0) & (x <= dtype(x_max)))
        assert np.all(np.diff(x.astype(np.float64)) >= 0), "not monotone"
        assert np.all(mcwarp.interval_to_exponential_pdf(x, rate, x_max) > 0)
    # outside the support the pdf is 0, and the untruncated default is x_max = inf
    xo = np.array([-1e-30, -1.0, 3.0 + 1e-6], dtype)
    assert np.all(mcwarp.interval_to_exponential_pdf(xo, 2.0, 3.0) == 0)
    assert mcwarp.interval_to_exponential_pdf(np.array([1e6], dtype), 1e-8)[0] > 0


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_normal_traps(dtype):
    """PEER-TRAPS: by erfinv(2u - 1), float32 u = 1e-9 gives -Inf; here it gives the
    quantile -5.9978 to a few ulps.  u = 0 and 1 are clamped (2^-122 and 1 - ulp): u = 0
    gives -12.7353 in both precisions, u = 1 gives 5.2947 (float32) / 8.2095 (float64);
    Box-Muller at u.x = 0 gives the radius 13.0049 with pdf 2^-124.65, a normal float32."""
    x = mcwarp.interval_to_std_normal(np.array([1e-9, 0.0, 1.0, 0.5], dtype))
    assert np.all(np.isfinite(x))
    assert abs(x[0] / -5.997807015007686 - 1) <= 4 * EPS[dtype]
    assert abs(x[1] / -12.735349431770648 - 1) <= 4 * EPS[dtype]
    assert abs(x[2] / (5.294704084854598 if dtype is np.float32 else 8.209536151601387) - 1) <= 4 * EPS[dtype]
    assert x[3] == 0
    p = mcwarp.square_to_std_normal(np.array([[0.0, 0.3], [1.0, 0.7]], dtype))
    r = np.hypot(p[:, 0].astype(np.float64), p[:, 1].astype(np.float64))
    assert abs(r[0] / 13.004918763937999 - 1) <= 4 * EPS[dtype] and r[1] == 0
    # the pdf there is u.x / (2 pi) = 2^-124.65 up to the point's own rounding, which
    # moves the exponent r^2 / 2 = 84.6 by about an ulp of it
    pdf = mcwarp.square_to_std_normal_pdf(p)
    assert pdf[0] >= 2 * np.finfo(np.float32).tiny
    assert abs(pdf[0] / (2.0**-122 / (2 * math.pi)) - 1) <= 84.6 * 2 * EPS[dtype]
    # the cdf is the inverse and stays in [0, 1 - ulp] far out
    v = mcwarp.std_normal_to_interval(np.array([-40.0, -8.0, 0.0, 8.0, 40.0], dtype))
    assert v[0] == 0 and v[2] == 0.5 and v[4] == dtype(1 - EPS[dtype] / 2) and 0 < v[1] < 1e-14


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_tent_without_cancellation(dtype):
    """Near x = 0 (u = 1/2 +- ulp) and near -1 / +1 (u -> 0, 1) x keeps its relative
    precision; |x| <= 1 - ulp so the pdf 1 - |x| > 0 at u = 0 and 1."""
    eps = EPS[dtype]
    u = np.array([0.5 - eps / 4, 0.5 + eps / 2, 0.5 + 4 * eps, 1e-30, 2.0**-53, 1e-7, 1 - eps / 2], dtype)
    rel, pdf, inv, bad = _errors("interval_to_tent", (), dtype, u)
    assert not bad and rel <= 2 and pdf <= 2 and inv <= 2, (rel, pdf, inv)
    x = mcwarp.interval_to_tent(np.array([0.0, 2.0**-120, 1.0], dtype))
    assert x[0] == -dtype(1 - eps / 2) and x[1] == x[0]  # |x| clamped to 1 - ulp: pdf = ulp
    assert np.all(mcwarp.interval_to_tent_pdf(x[:2]) == dtype(eps / 2))
    # u = 1 is the sample of 1 - ulp: 1 - x = sqrt(2 ulp)
    assert abs((1 - float(x[2])) / math.sqrt(eps) - 1) <= 4 * eps / math.sqrt(eps)
    assert np.all(mcwarp.interval_to_tent_pdf(np.array([-1.0, 1.0, 1.5, -2.0], dtype)) == 0)
    assert np.all(mcwarp.square_to_tent_pdf(np.array([[0.5, 1.0 + eps], [-1.5, 0.0]], dtype)) == 0)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_bilinear_zero_and_equal_corners(dtype):
    """Equal corners are the uniform square (x == u to an ulp); corners with zeros
    (a vertex only, a zero row, a zero column) give samples in the open square with
    pdf > 0, matching the reference; the pdf is 0 outside [0, 1]^2."""
    u = np.random.default_rng(7).random((500, 2)).astype(dtype)
    p = mcwarp.square_to_bilinear(u, (2.0, 2.0, 2.0, 2.0))
    assert np.max(np.abs(p - u)) <= EPS[dtype]
    for corners in ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 2.0), (3.0, 0.0, 1.0, 0.0),
                    (0.0, 5.0, 0.0, 0.0), (0.0, 1.0, 1.0, 0.0), (1e-30, 0.0, 0.0, 1e-30)):
        rel, pdf, inv, bad = _errors("square_to_bilinear", (corners,), dtype, u[:48])
        assert not bad and rel <= 8 and pdf <= 16 and inv <= 8, (corners, rel, pdf, inv)
    out = np.array([[-0.1, 0.5], [0.5, 1.1], [1.0 + EPS[dtype], 0.2]], dtype)
    assert np.all(mcwarp.square_to_bilinear_pdf(out, (1.0, 2.0, 3.0, 4.0)) == 0)


def test_parameters_are_validated():
    u = np.array([0.5])
    for ends in ((-1.0, 1.0), (0.0, 0.0), (math.nan, 1.0), (math.inf, 1.0), (1.0, -1e-300)):
        with pytest.raises(ValueError, match="ends"):
            mcwarp.interval_to_linear(u, ends)
        with pytest.raises(ValueError, match="ends"):
            mcwarp.interval_to_linear_pdf(u, ends)
    for corners in ((0.0, 0.0, 0.0, 0.0), (1.0, -1.0, 1.0, 1.0), (1.0, 1.0, math.nan, 1.0), (1.0, 1.0, 1.0, math.inf)):
        with pytest.raises(ValueError, match="corners"):
            mcwarp.square_to_bilinear(np.array([[0.5, 0.5]]), corners)
    for rate in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="rate"):
            mcwarp.interval_to_exponential(u, rate)
    for x_max in (0.0, -1.0, math.nan):
        with pytest.raises(ValueError, match="x_max"):
            mcwarp.exponential_to_interval(u, 1.0, x_max)
    with pytest.raises(ValueError, match="shape"):
        mcwarp.interval_to_linear(u, (1.0, 2.0, 3.0))
    # x_max defaults to inf (untruncated); the scalar API's NaN for the same values is
    # checked by tests/c/test_profile_scalar.c (test_scalar_api_contract)
    assert mcwarp.interval_to_exponential(u, 1.0)[0] == mcwarp.interval_to_exponential(u, 1.0, math.inf)[0]
    assert mcwarp.interval_to_exponential(u, 1.0)[0] == -math.log1p(-0.5)


def test_one_d_warps_are_elementwise():
    u = np.random.default_rng(0).random((3, 4, 5))
    for stem, _, params in ref.SWEEPS:
        w = W[stem]
        if w.dim_in == 1:
            x = w.forward(u, *params)
            assert x.shape == u.shape and w.pdf(x, *params).shape == u.shape
            assert np.array_equal(w.forward(u.ravel(), *params).reshape(u.shape), x)


# --------------------------------------------------------------------------- consistency

def _one_d_u(n=4000, seed=11):
    return 0.02 + 0.96 * np.random.default_rng(seed).random(n)


@pytest.mark.parametrize("stem, label, params", [r for r in _rows() if W[r[0]].dim_in == 1],
                         ids=[i for i, r in zip(ROW_IDS, _rows()) if W[r[0]].dim_in == 1])
def test_one_d_pdf_times_dx_du_is_one(stem, label, params):
    """pdf(x(u)) * dx/du == 1 within 2e-5 (float64, central differences, h = 1e-6)."""
    w = W[stem]
    u, h = _one_d_u(), 1e-6
    dxdu = (w.forward(u + h, *params) - w.forward(u - h, *params)) / (2 * h)
    x = w.forward(u, *params)
    inside = np.ones_like(u, bool)
    if stem == "interval_to_exponential" and math.isfinite(params[1]):
        inside = x < 0.999 * params[1]  # the clamp to x_max flattens the map right at the top
    r = w.pdf(x, *params)[inside] * dxdu[inside]
    assert np.all(np.isfinite(r)) and np.max(np.abs(r - 1)) <= 2e-5, np.max(np.abs(r - 1))


@pytest.mark.parametrize("stem, params", [("square_to_tent", ()), ("square_to_bilinear", ((0.5, 2.0, 1.0, 0.25),)),
                                          ("square_to_bilinear", ((0.0, 0.0, 1.0, 2.0),)),
                                          ("square_to_std_normal", ())])
def test_planar_jacobian(stem, params):
    w = W[stem]
    u = 0.02 + 0.96 * np.random.default_rng(12).random((4000, 2))
    if stem == "square_to_tent":  # the tent's kink at u = 1/2 is not differentiable
        u = u[np.all(np.abs(u - 0.5) > 1e-4, axis=1)]
    r = validate.jacobian_ratio(lambda v: w.forward(v, *params), lambda p: w.pdf(p, *params), u)
    assert np.all(np.isfinite(r)) and np.max(np.abs(r - 1)) <= 2e-5, np.max(np.abs(r - 1))


def _logit_integrand(pdf):
    """pdf on the line as a density on [0, 1]: x = logit(t), dx/dt = 1 / (t (1 - t))."""
    def f(t):
        t = np.clip(t[:, 0], 1e-300, 1 - 1e-16)
        return pdf(np.log(t) - np.log1p(-t)) / (t * (1 - t))
    return f


def _integral_cases():
    e = W["interval_to_exponential"]
    out = [
        ("tent", lambda t: 2 * mcwarp.interval_to_tent_pdf(2 * t[:, 0] - 1), validate.Domain.interval(), [0.5]),
        ("linear", lambda t: mcwarp.interval_to_linear_pdf(t[:, 0], (0.25, 1.5)), validate.Domain.interval(), []),
        ("linear v0=0", lambda t: mcwarp.interval_to_linear_pdf(t[:, 0], (0.0, 1.0)), validate.Domain.interval(), []),
        ("exponential truncated", lambda t: 3.0 * e.pdf(3.0 * t[:, 0], 2.0, 3.0), validate.Domain.interval(), []),
        ("exponential rate x_max 1e-8", lambda t: 1e-8 * e.pdf(1e-8 * t[:, 0], 1.0, 1e-8),
         validate.Domain.interval(), []),
        ("exponential untruncated", lambda t: (lambda s: e.pdf(s / (1 - s) / 1e8, 1e8) / (1 - s) ** 2 / 1e8)(
            np.clip(t[:, 0], 0, 1 - 1e-16)), validate.Domain.interval(), []),
        ("normal", _logit_integrand(mcwarp.interval_to_std_normal_pdf), validate.Domain.interval(), []),
        ("square tent", lambda t: 4 * mcwarp.square_to_tent_pdf(2 * t - 1), validate.Domain.square(), [0.5]),
        ("bilinear", lambda t: mcwarp.square_to_bilinear_pdf(t, (0.5, 2.0, 1.0, 0.25)), validate.Domain.square(), []),
        ("bilinear zero row", lambda t: mcwarp.square_to_bilinear_pdf(t, (0.0, 0.0, 1.0, 2.0)),
         validate.Domain.square(), []),
        ("box-muller", lambda t: (lambda a, b: mcwarp.square_to_std_normal_pdf(
            np.stack([np.log(a) - np.log1p(-a), np.log(b) - np.log1p(-b)], 1)) / (a * (1 - a) * b * (1 - b)))(
            np.clip(t[:, 0], 1e-300, 1 - 1e-16), np.clip(t[:, 1], 1e-300, 1 - 1e-16)), validate.Domain.square(), []),
    ]
    return out


@pytest.mark.parametrize("name, f, domain, breaks", _integral_cases(), ids=[c[0] for c in _integral_cases()])
def test_pdf_integrates_to_one(name, f, domain, breaks):
    value, err = validate.pdf_integral(f, domain, rtol=1e-8, breaks=breaks)
    assert np.isfinite(value) and err <= 1e-6 and abs(value - 1) <= 1e-6, (value, err)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, label, params", _rows(), ids=ROW_IDS)
def test_round_trip(stem, label, params, dtype):
    """inverse(forward(u)) == u for u in [1e-3, 1 - 1e-3], the Box-Muller azimuth on the
    circle: within 4 ulps of 1 (f64) / 4 ulps (f32), finite first."""
    w = W[stem]
    u = (1e-3 + (1 - 2e-3) * np.random.default_rng(5).random((4000, w.dim_in))).astype(dtype)
    uu = u[:, 0] if w.dim_in == 1 else u
    back = w.inverse(w.forward(uu, *params), *params).reshape(u.shape).astype(np.float64)
    assert np.all(np.isfinite(back))
    d = np.abs(back - u)
    if stem == "square_to_std_normal":
        d[:, 1] = np.minimum(d[:, 1], 1 - d[:, 1])
    assert np.max(d) <= 4 * EPS[dtype], np.max(d)


@pytest.mark.parametrize("stem, label, params", _rows(), ids=ROW_IDS)
def test_float32_matches_float64(stem, label, params):
    w = W[stem]
    u = np.random.default_rng(6).random((2000, w.dim_in)).astype(np.float32)
    uu = u[:, 0] if w.dim_in == 1 else u
    x32 = w.forward(uu, *params).astype(np.float64)
    x64 = w.forward(uu.astype(np.float64), *params)
    if w.dim_out == 1:
        scale = np.maximum(np.abs(x64), 1e-30)
    else:
        scale = np.maximum(np.linalg.norm(x64, axis=-1, keepdims=True), 1e-30)
    if stem in ("interval_to_linear", "square_to_bilinear", "interval_to_tent", "square_to_tent"):
        scale = 1.0  # points of [0, 1] or [-1, 1]: absolute
    assert np.max(np.abs(x32 - x64) / scale) <= 64 * EPS[np.float32]
    p32 = w.pdf(x32.astype(np.float32), *params).astype(np.float64)
    p64 = w.pdf(x32, *params)
    assert np.max(np.abs(p32 - p64) / p64) <= 16 * EPS[np.float32]


# --------------------------------------------------------------------------- chi-square

def _chi2_setups(dtype):
    """(name, sampler(n, rng), pdf on the test domain, domain) per warp, and its power
    variant (the sampler with a 2 % parameter error, or the pdf x 1.02)."""
    def u1(n, rng):
        return rng.random(n, dtype=dtype)

    def u2(n, rng):
        return rng.random((n, 2), dtype=dtype)

    def f64(x):
        return np.asarray(x, np.float64)

    tent = W["interval_to_tent"]
    lin = W["interval_to_linear"]
    ex = W["interval_to_exponential"]
    nrm = W["interval_to_std_normal"]
    tent2, bil, bm = W["square_to_tent"], W["square_to_bilinear"], W["square_to_std_normal"]
    rate, x_max = 2.0, 3.0
    ends, corners = (0.25, 1.5), (0.5, 2.0, 1.0, 0.25)
    norm_e = -math.expm1(-rate * x_max)

    def exp_cdf(x, r=rate):
        return -np.expm1(-r * x) / norm_e

    def exp_q(t):
        return -np.log1p(-t * norm_e) / rate

    def exp_density(t):  # the C pdf in the coordinate t = exact cdf (1 for a right pdf)
        x = exp_q(t[:, 0])
        return ex.pdf(x, rate, x_max) / (rate * np.exp(-rate * x) / norm_e)

    def normal_density(t):
        x = special.ndtri(np.clip(t[:, 0], 1e-300, 1 - 1e-16))
        return nrm.pdf(x) / (np.exp(-0.5 * x * x) / math.sqrt(2 * math.pi))

    def plane_density(t):
        x = special.ndtri(np.clip(t, 1e-300, 1 - 1e-16))
        return bm.pdf(x) / (np.exp(-0.5 * np.sum(x * x, 1)) / (2 * math.pi))

    setups = {
        "interval_to_tent": (
            lambda n, rng: (f64(tent.forward(u1(n, rng))) + 1) / 2,
            lambda t: 2 * tent.pdf(2 * t[:, 0] - 1), validate.Domain.interval()),
        "interval_to_linear": (
            lambda n, rng: f64(lin.forward(u1(n, rng), ends)),
            lambda t: lin.pdf(t[:, 0], ends), validate.Domain.interval()),
        "interval_to_exponential": (
            lambda n, rng: exp_cdf(f64(ex.forward(u1(n, rng), rate, x_max))),
            exp_density, validate.Domain.interval()),
        "interval_to_std_normal": (
            lambda n, rng: special.ndtr(f64(nrm.forward(u1(n, rng)))),
            normal_density, validate.Domain.interval()),
        "square_to_tent": (
            lambda n, rng: (f64(tent2.forward(u2(n, rng))) + 1) / 2,
            lambda t: 4 * tent2.pdf(2 * t - 1), validate.Domain.square()),
        "square_to_bilinear": (
            lambda n, rng: f64(bil.forward(u2(n, rng), corners)),
            lambda t: bil.pdf(t, corners), validate.Domain.square()),
        "square_to_std_normal": (
            lambda n, rng: special.ndtr(f64(bm.forward(u2(n, rng)))),
            plane_density, validate.Domain.square()),
    }
    # power: (sampler, pdf, domain, n_samples, res) -- a 2 % error in a parameter, or
    # the pdf x 1.02 for the parameter-free tents.  The statistic grows by about n times
    # the mean squared relative error of the cell probabilities, against a null spread
    # of sqrt(2 dof): for a pdf 2 % high that is 0.0004 n = 392 at 10^6 samples, not
    # enough against 2601 square cells (sd 72), so the square tent takes 4e6 samples; a
    # 2 % change of one end of a linear density (or of the corners, by +-2 %) moves the
    # cell probabilities by < 1 %, so those take 4e6 samples on 11 (x 11) cells
    # (noncentrality ~ 130 / 180 against dof 10 / 120).
    power = {
        "interval_to_tent": (setups["interval_to_tent"][0], lambda t: 1.02 * setups["interval_to_tent"][1](t),
                             validate.Domain.interval(), N_CHI2, None),
        "interval_to_linear": (lambda n, rng: f64(lin.forward(u1(n, rng), (1.0, 1.02))),
                               lambda t: lin.pdf(t[:, 0], (1.0, 1.0)), validate.Domain.interval(), 4 * N_CHI2, 11),
        "interval_to_exponential": (lambda n, rng: exp_cdf(f64(ex.forward(u1(n, rng), 1.02 * rate, x_max))),
                                    exp_density, validate.Domain.interval(), N_CHI2, None),
        "interval_to_std_normal": (lambda n, rng: special.ndtr(1.02 * f64(nrm.forward(u1(n, rng)))),
                                   normal_density, validate.Domain.interval(), N_CHI2, None),
        "square_to_tent": (setups["square_to_tent"][0], lambda t: 1.02 * setups["square_to_tent"][1](t),
                           validate.Domain.square(), 4 * N_CHI2, None),
        "square_to_bilinear": (lambda n, rng: f64(bil.forward(u2(n, rng), (1.02, 0.98, 0.98, 1.02))),
                               lambda t: bil.pdf(t, (1.0, 1.0, 1.0, 1.0)), validate.Domain.square(), 4 * N_CHI2, 11),
        "square_to_std_normal": (lambda n, rng: special.ndtr(1.02 * f64(bm.forward(u2(n, rng)))),
                                 plane_density, validate.Domain.square(), N_CHI2, None),
    }
    return setups, power


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem", sorted(W))
def test_chi2_goodness_of_fit(stem, dtype):
    """10^6 samples against the C pdf (float64), on the interval or the unit square
    (the unbounded warps seen through the exact cdf, so the bins are equiprobable)."""
    setups, _ = _chi2_setups(dtype)
    sampler, pdf, domain = setups[stem]
    res = validate.chi2_test(sampler, pdf, domain, n_samples=N_CHI2, seed=seed_of("profile", stem, dtype.__name__),
                             alpha=ALPHA_TEST)
    assert res.dof >= 20, str(res)
    assert res.passed, str(res)


@pytest.mark.parametrize("stem", sorted(W))
def test_chi2_power(stem):
    """The same test rejects a sampler with a 2 % parameter error (rate, sigma, an end,
    the corners) or, for the parameter-free tents, a pdf 2 % too high."""
    _, power = _chi2_setups(np.float64)
    sampler, pdf, domain, n, res_ = power[stem]
    res = validate.chi2_test(sampler, pdf, domain, n_samples=n, res=res_,
                             seed=seed_of("profile power", stem), alpha=ALPHA_TEST)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


def test_chi2_controls_with_the_power_binning():
    """The controls of the 4e6-sample, 11-cell power tests: the right parameters pass."""
    lin, bil = W["interval_to_linear"], W["square_to_bilinear"]
    res = validate.chi2_test(lambda n, rng: lin.forward(rng.random(n), (1.0, 1.0)),
                             lambda t: lin.pdf(t[:, 0], (1.0, 1.0)), validate.Domain.interval(),
                             n_samples=4 * N_CHI2, res=11, seed=seed_of("profile power", "interval_to_linear"),
                             alpha=ALPHA_TEST)
    assert res.passed, str(res)
    res = validate.chi2_test(lambda n, rng: bil.forward(rng.random((n, 2)), (1.0, 1.0, 1.0, 1.0)),
                             lambda t: bil.pdf(t, (1.0, 1.0, 1.0, 1.0)), validate.Domain.square(),
                             n_samples=4 * N_CHI2, res=11, seed=seed_of("profile power", "square_to_bilinear"),
                             alpha=ALPHA_TEST)
    assert res.passed, str(res)


# --------------------------------------------------------------------------- scalar C API

def test_scalar_api_contract(tmp_path):
    """tests/c/test_profile_scalar.c, compiled with the project's warning flags (float32
    instances included, -Wdouble-promotion -Werror): NaN for parameters out of range
    from every scalar function, NaN inputs propagate, edge samples have a normal pdf."""
    import os
    import shutil
    import subprocess

    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        pytest.skip(f"no C compiler {cc!r}")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    exe = tmp_path / "test_profile_scalar"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wdouble-promotion", "-Werror", "-O2",
             "-ffp-contract=off", "-fno-math-errno", "-fno-trapping-math"]
    source = os.path.join(root, "tests", "c", "test_profile_scalar.c")
    subprocess.run([cc, *flags, "-I", os.path.join(root, "csrc"), source, "-lm", "-o", str(exe)],
                   check=True, capture_output=True, text=True)
    run = subprocess.run([str(exe)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout
    assert run.stdout.strip().endswith("0 failed"), run.stdout


STIFF_CHI2 = [
    ("interval_to_linear", (0.0, 1.0)),
    ("interval_to_linear", (1.0, 1.0 + 1e-9)),
    ("interval_to_linear", (1e-30, 1.0)),
    ("interval_to_exponential", (1e8, math.inf)),
    ("interval_to_exponential", (1e-8, math.inf)),
    ("interval_to_exponential", (1.0, 1e-8)),
    ("interval_to_exponential", (1.0, 1e3)),
    ("square_to_bilinear", (0.0, 0.0, 1.0, 2.0)),
    ("square_to_bilinear", (0.0, 0.0, 0.0, 1.0)),
    ("square_to_bilinear", (3.0, 0.0, 1.0, 0.0)),
]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("stem, params", STIFF_CHI2, ids=[f"{s}{p}" for s, p in STIFF_CHI2])
def test_chi2_at_stiff_parameters(stem, params, dtype):
    """The chi-square test at the stiff rows: a zero end, ends 1e-9 apart or 1e30 in
    ratio, rates 1e-8 / 1e8, rate x_max = 1e-8 and 1e3, corners with zeros (the
    exponential seen through its exact cdf, as above)."""
    w = W[stem]
    if stem == "interval_to_exponential":
        rate, x_max = params
        norm = -math.expm1(-rate * x_max) if math.isfinite(x_max) else 1.0

        def sampler(n, rng):
            x = np.asarray(w.forward(rng.random(n, dtype=dtype), rate, x_max), np.float64)
            return -np.expm1(-rate * x) / norm

        def pdf(t):
            x = -np.log1p(-t[:, 0] * norm) / rate
            return w.pdf(x, rate, x_max) / (rate * np.exp(-rate * x) / norm)

        domain = validate.Domain.interval()
    elif w.dim_in == 1:
        def sampler(n, rng):
            return np.asarray(w.forward(rng.random(n, dtype=dtype), params), np.float64)

        def pdf(t):
            return w.pdf(t[:, 0], params)

        domain = validate.Domain.interval()
    else:
        def sampler(n, rng):
            return np.asarray(w.forward(rng.random((n, 2), dtype=dtype), params), np.float64)

        def pdf(t):
            return w.pdf(t, params)

        domain = validate.Domain.square()
    res = validate.chi2_test(sampler, pdf, domain, n_samples=N_CHI2,
                             seed=seed_of("profile stiff", stem, params, dtype.__name__), alpha=ALPHA_TEST)
    assert res.dof >= 20, str(res)
    assert res.passed, str(res)
