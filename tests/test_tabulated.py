"""Tabulated distributions (mcwarp.tabulated, C mcwarp/tabulated.h): chi-square against
the piecewise densities computed here from the weights (not from the table), power
against 2 % perturbed tables, pdf integrals, round trips both ways, the bad-weight table,
a single non-zero bin, 1e-30 next to 1e30, u in {0, 1 - ulp, 1}, float32 tables of 10^6
bins, pickling; float32 and float64.  The C side has its own tests
(tests/c/test_tabulated.c, run by `make test-c`).
"""
import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import mcwarp
from mcwarp import validate
from test_warps import ALPHA_TEST, N_CHI2, seed_of  # noqa: E402

DTYPES = [np.float32, np.float64]
IDS = {np.float32: "f32", np.float64: "f64"}

#: Chi-square tests of correct samplers in this file (the lead's Sidak correction counts
#: them): test_chi2_distribution1d (2 dtypes), test_chi2_linear (2), test_chi2_2d (2),
#: test_chi2_alias (2 dtypes x 2 samplers), test_chi2_environment_maps (2 mappings).
N_CHI2_TABULATED = 12

W1 = np.array([3.0, 0.0, 1.0, 7.0, 0.5, 0.0, 0.0, 2.0, 4.0, 0.25, 1.0, 6.0, 0.0, 3.0, 1.5,
               5.0, 0.0, 2.5, 1.0, 0.75])
INTERVAL = (-1.5, 2.5)
V_LIN = np.array([0.0, 2.0, 1.0, 1.0, 3.0, 0.0, 0.0, 0.5, 4.0])
IMAGE = np.array([[1.0, 0.0, 2.0, 3.0, 0.5, 1.0, 0.0],
                  [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                  [4.0, 1.0, 0.25, 2.0, 2.0, 1.0, 3.0],
                  [0.5, 6.0, 1.0, 0.0, 1.0, 2.0, 1.0],
                  [2.0, 2.0, 2.0, 0.0, 5.0, 0.0, 1.0]])
EDGE_U = [0.0, 2.0**-24, 0.5, 1 - 2.0**-24, 1 - 2.0**-53, 1.0]


def const_density(w, interval=(0.0, 1.0)):
    """The piecewise-constant density of weights w on interval, in numpy."""
    a, b = interval
    w = np.asarray(w, dtype=np.float64)
    dens = w / w.sum() * len(w) / (b - a)

    def pdf(x):
        x = np.asarray(x, dtype=np.float64).reshape(-1)
        i = np.clip(np.floor((x - a) / (b - a) * len(w)).astype(np.int64), 0, len(w) - 1)
        return np.where((x >= a) & (x <= b), dens[i], 0.0)

    return pdf


def linear_density(v, interval=(0.0, 1.0)):
    a, b = interval
    v = np.asarray(v, dtype=np.float64)
    h = (b - a) / (len(v) - 1)
    total = ((v[:-1] + v[1:]) / 2).sum() * h

    def pdf(x):
        x = np.asarray(x, dtype=np.float64).reshape(-1)
        s = (x - a) / h
        k = np.clip(np.floor(s).astype(np.int64), 0, len(v) - 2)
        t = s - k
        return np.where((x >= a) & (x <= b), ((1 - t) * v[k] + t * v[k + 1]) / total, 0.0)

    return pdf


def image_density(img):
    img = np.asarray(img, dtype=np.float64)
    ny, nx = img.shape
    dens = img / img.mean()

    def pdf(p):
        p = np.asarray(p, dtype=np.float64).reshape(-1, 2)
        i = np.clip(np.floor(p[:, 0] * nx).astype(np.int64), 0, nx - 1)
        j = np.clip(np.floor(p[:, 1] * ny).astype(np.int64), 0, ny - 1)
        inside = (p >= 0).all(axis=1) & (p <= 1).all(axis=1)
        return np.where(inside, dens[j, i], 0.0)

    return pdf


def perturbed(w, eps=0.02):
    """w with every other positive entry raised by eps and the others lowered by eps."""
    w = np.array(w, dtype=np.float64)
    sign = np.where(np.arange(w.size) % 2 == 0, 1 + eps, 1 - eps).reshape(w.shape)
    return w * sign


def chi2(sampler, pdf, domain, name, **kw):
    return validate.chi2_test(sampler, pdf, domain, n_samples=N_CHI2, seed=seed_of("tabulated", *name),
                              alpha=ALPHA_TEST, **kw)


# --------------------------------------------------------------------------- chi-square

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_chi2_distribution1d(dtype):
    d = mcwarp.Distribution1D(W1, interval=INTERVAL, dtype=dtype)
    res = chi2(lambda n, rng: d.sample(rng.random(n).astype(dtype)), const_density(W1, INTERVAL),
               validate.Domain.interval(*INTERVAL), ("1d", IDS[dtype]), bins="uniform", res=3 * len(W1))
    assert res.passed, str(res)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_chi2_linear(dtype):
    d = mcwarp.Distribution1DLinear(V_LIN, interval=INTERVAL, dtype=dtype)
    res = chi2(lambda n, rng: d.sample(rng.random(n).astype(dtype)), linear_density(V_LIN, INTERVAL),
               validate.Domain.interval(*INTERVAL), ("linear", IDS[dtype]), bins="uniform",
               res=8 * (len(V_LIN) - 1))
    assert res.passed, str(res)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_chi2_2d(dtype):
    d = mcwarp.Distribution2D(IMAGE, dtype=dtype)
    ny, nx = IMAGE.shape
    res = chi2(lambda n, rng: d.sample(rng.random((n, 2)).astype(dtype)), image_density(IMAGE),
               validate.Domain.square(), ("2d", IDS[dtype]), bins="uniform", res=(3 * nx, 3 * ny))
    assert res.passed, str(res)


def _alias_as_points(idx, n, rng):
    """Indices as points of [0, 1): index i -> (i + uniform) / n, density n pmf(i)."""
    return (idx + rng.random(idx.shape)) / n


@pytest.mark.parametrize("two", [False, True], ids=["one_u", "two_u"])
@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_chi2_alias(dtype, two):
    t = mcwarp.AliasTable(W1, dtype=dtype)
    n = len(W1)

    def sampler(m, rng):
        u = rng.random((m, 2) if two else m).astype(dtype)
        idx = t.sample2(u) if two else t.sample(u)
        return _alias_as_points(idx, n, rng)

    res = chi2(sampler, const_density(W1), validate.Domain.interval(), ("alias", IDS[dtype], two),
               bins="uniform", res=3 * n)
    assert res.passed, str(res)


def _latlong_xy(w):
    """Directions -> lat-long (x, y), by the convention documented in Distribution2D.latlong."""
    theta = np.arctan2(np.hypot(w[:, 0], w[:, 1]), w[:, 2])
    phi = np.mod(np.arctan2(w[:, 1], w[:, 0]), 2 * math.pi)
    return np.stack([phi / (2 * math.pi), theta / math.pi], axis=1)


@pytest.mark.parametrize("mapping", ["latlong", "octahedral"])
def test_chi2_environment_maps(mapping):
    """Directions mapped back to the image's square by independent formulas follow the
    weights (image times the rows' mean sin(theta) for lat-long)."""
    d = getattr(mcwarp.Distribution2D, mapping)(IMAGE)
    ny, nx = IMAGE.shape
    if mapping == "latlong":
        th = np.linspace(0, math.pi, ny + 1)
        weights = IMAGE * ((np.cos(th[:-1]) - np.cos(th[1:])) / (math.pi / ny))[:, None]
        back = _latlong_xy
    else:
        weights = IMAGE
        back = mcwarp.uniform_sphere_equal_area_to_square

    def sampler(n, rng):
        w, _ = d.sample_direction(rng.random((n, 2)))
        return np.clip(back(w), 0.0, 1.0)

    res = chi2(sampler, image_density(weights), validate.Domain.square(), ("env", mapping),
               bins="uniform", res=(3 * nx, 3 * ny))
    assert res.passed, str(res)


# ------------------------------------------------------------------------------- power

def test_power_perturbed_tables():
    """The same tests against 2 % perturbed densities are rejected."""
    d = mcwarp.Distribution1D(W1, interval=INTERVAL)
    res = chi2(lambda n, rng: d.sample(rng.random(n)), const_density(perturbed(W1), INTERVAL),
               validate.Domain.interval(*INTERVAL), ("power 1d",), bins="uniform", res=3 * len(W1))
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)
    lin = mcwarp.Distribution1DLinear(V_LIN, interval=INTERVAL)
    res = chi2(lambda n, rng: lin.sample(rng.random(n)), linear_density(perturbed(V_LIN), INTERVAL),
               validate.Domain.interval(*INTERVAL), ("power linear",), bins="uniform",
               res=8 * (len(V_LIN) - 1))
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)
    d2 = mcwarp.Distribution2D(IMAGE)
    ny, nx = IMAGE.shape
    res = chi2(lambda n, rng: d2.sample(rng.random((n, 2))), image_density(perturbed(IMAGE)),
               validate.Domain.square(), ("power 2d",), bins="uniform", res=(3 * nx, 3 * ny))
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)
    t = mcwarp.AliasTable(W1)
    res = chi2(lambda n, rng: _alias_as_points(t.sample2(rng.random((n, 2))), len(W1), rng),
               const_density(perturbed(W1)), validate.Domain.interval(), ("power alias",),
               bins="uniform", res=3 * len(W1))
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


# ---------------------------------------------------------------------- pdf integrals

def test_pdf_integrals():
    a, b = INTERVAL
    d = mcwarp.Distribution1D(W1, interval=INTERVAL)
    edges = np.linspace(a, b, len(W1) + 1)[1:-1]
    val, _ = validate.pdf_integral(lambda x: d.pdf(x[:, 0]), validate.Domain.interval(a, b), breaks=edges)
    assert abs(val - 1) < 1e-6
    lin = mcwarp.Distribution1DLinear(V_LIN, interval=INTERVAL)
    nodes = np.linspace(a, b, len(V_LIN))[1:-1]
    val, _ = validate.pdf_integral(lambda x: lin.pdf(x[:, 0]), validate.Domain.interval(a, b), breaks=nodes)
    assert abs(val - 1) < 1e-6
    d2 = mcwarp.Distribution2D(IMAGE)
    ny, nx = IMAGE.shape
    br = sorted(set(np.arange(1, nx) / nx) | set(np.arange(1, ny) / ny))
    val, _ = validate.pdf_integral(d2.pdf, validate.Domain.square(), breaks=br)
    assert abs(val - 1) < 1e-6
    # the discrete pmfs sum to 1; integrals are the tabulated functions' integrals
    assert abs(mcwarp.AliasTable(W1).probabilities.sum() - 1) < 1e-12
    assert abs(d.pmf(np.arange(len(W1))).sum() - 1) < 1e-12
    assert math.isclose(d.integral, W1.sum() * (b - a) / len(W1), rel_tol=1e-14)
    assert math.isclose(lin.integral, ((V_LIN[:-1] + V_LIN[1:]) / 2).sum() * (b - a) / (len(V_LIN) - 1), rel_tol=1e-14)
    assert math.isclose(d2.integral, IMAGE.mean(), rel_tol=1e-14)
    assert math.isclose(mcwarp.AliasTable(W1).integral, W1.sum(), rel_tol=1e-14)


@pytest.mark.parametrize("mapping", ["latlong", "octahedral"])
def test_direction_pdfs(mapping):
    """pdf_direction integrates to 1 over the sphere and equals the returned pdf; the
    solid-angle pdf is pdf_xy / (2 pi^2 sin theta) (lat-long) or pdf_xy / (4 pi)."""
    d = getattr(mcwarp.Distribution2D, mapping)(IMAGE)
    rng = np.random.default_rng(seed_of("env pdf", mapping))
    u = rng.random((20000, 2))
    w, pw = d.sample_direction(u)
    assert np.isfinite(w).all() and np.isfinite(pw).all() and (pw > 0).all()
    assert np.allclose(np.linalg.norm(w, axis=1), 1, atol=1e-12)
    assert np.allclose(d.pdf_direction(w), pw, rtol=1e-9)
    p = d.sample(u)
    if mapping == "latlong":
        want = d.pdf(p) / (2 * math.pi**2 * np.sin(math.pi * p[:, 1]))
    else:
        want = d.pdf(p) / (4 * math.pi)
    assert np.allclose(pw, want, rtol=1e-9)
    v = d.invert_direction(w)
    assert np.isfinite(v).all()
    assert np.max(np.abs(v - u)) < 1e-6
    # Monte Carlo integral of pdf_direction over the sphere (uniform directions)
    z = rng.random((400000, 2))
    dirs = mcwarp.square_to_uniform_sphere(z)
    est = 4 * math.pi * d.pdf_direction(dirs).mean()
    assert abs(est - 1) < 0.02
    # edges: u at 0 and 1 give finite directions with finite positive pdf
    e = np.array([[a, b] for a in EDGE_U for b in EDGE_U])
    w, pw = d.sample_direction(e)
    assert np.isfinite(w).all() and np.isfinite(pw).all() and (pw > 0).all()


def test_directions_need_a_mapping():
    with pytest.raises(ValueError, match="latlong"):
        mcwarp.Distribution2D(IMAGE).sample_direction(np.zeros((1, 2)))


# ------------------------------------------------------------------------ round trips

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("kind", ["1d", "linear", "2d"])
def test_round_trips(kind, dtype):
    rng = np.random.default_rng(seed_of("round trip", kind, IDS[dtype]))
    eps = np.finfo(dtype).eps
    if kind == "1d":
        d, dim, pdf = mcwarp.Distribution1D(W1, interval=INTERVAL, dtype=dtype), 1, None
    elif kind == "linear":
        d, dim = mcwarp.Distribution1DLinear(V_LIN, interval=INTERVAL, dtype=dtype), 1
    else:
        d, dim = mcwarp.Distribution2D(IMAGE, dtype=dtype), 2
    u = rng.random((20000, dim) if dim == 2 else 20000).astype(dtype)
    x = d.sample(u)
    assert np.isfinite(x).all()
    p = d.pdf(x)
    assert np.isfinite(p).all() and (p > 0).all()
    v = d.invert(x)
    assert np.isfinite(v).all() and (v >= 0).all() and (v < 1).all()
    # the map is flat where the density is small: measure the error in u relative to it
    dens = p if dim == 1 else p[..., None]
    err = np.abs(v - u) * np.minimum(1.0, dens.astype(np.float64))
    assert np.max(err) < 300 * eps
    # x -> u -> x on the support (points of positive pdf)
    if dim == 1:
        a, b = INTERVAL
        y = (a + (b - a) * rng.random(20000)).astype(dtype)
    else:
        y = rng.random((20000, 2)).astype(dtype)
    keep = d.pdf(y) > 1e-2
    y = y[keep]
    y2 = d.sample(d.invert(y))
    assert np.isfinite(y2).all()
    assert np.max(np.abs(y2 - y)) < 2000 * eps


# --------------------------------------------------------------------- bad weights

BAD = [("empty", [], "empty"), ("zeros", [0.0, 0.0, 0.0], "sum to zero"),
       ("negative", [1.0, -1e-20, 2.0], "1 negative"), ("nan", [1.0, np.nan, 2.0], "1 NaN"),
       ("inf", [1.0, np.inf, 2.0], "1 infinite"), ("neg_inf", [-np.inf, 1.0, 2.0], "1 negative")]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("kind", ["Distribution1D", "Distribution1DLinear", "AliasTable", "Distribution2D"])
@pytest.mark.parametrize("name,weights,message", BAD, ids=[b[0] for b in BAD])
def test_bad_weights(kind, name, weights, message, dtype):
    cls = getattr(mcwarp, kind)
    arg = np.array(weights, dtype=np.float64)
    what = "weights"
    if kind == "Distribution2D":
        arg, what = arg.reshape(1, -1), "image"
    with pytest.raises(ValueError, match=what) as info:
        cls(arg, dtype=dtype)
    text = str(info.value)
    if name == "empty" and kind == "Distribution1DLinear":
        assert "at least 2" in text
    else:
        assert message in text, text


def test_bad_arguments():
    with pytest.raises(ValueError, match="at least 2"):
        mcwarp.Distribution1DLinear([1.0])
    with pytest.raises(ValueError, match="infinite"):
        mcwarp.Distribution1D([1.0, 1e300], dtype=np.float32)  # Inf once converted
    for interval in [(1.0, 1.0), (2.0, 1.0), (0.0, np.inf), (np.nan, 1.0), (-np.inf, 0.0)]:
        with pytest.raises(ValueError, match="interval"):
            mcwarp.Distribution1D([1.0, 2.0], interval=interval)
    with pytest.raises(ValueError, match="interval"):
        mcwarp.Distribution1D([1.0, 2.0], interval=(0.0, 1e-45), dtype=np.float32)
    # bins narrower than 4 float spacings (a fuzz finding: 31 bins over 7 floats) are refused
    for cls, k in [(mcwarp.Distribution1D, 31), (mcwarp.Distribution1DLinear, 32)]:
        with pytest.raises(ValueError, match="at least 4 spacings of float32"):
            cls(np.ones(k), interval=(0.99999982, 1.00000036), dtype=np.float32)
    d = mcwarp.Distribution1D(np.eye(31)[30], interval=(1.0, 1.0 + 124 * 2.0**-23), dtype=np.float32)
    p = d.pdf(d.sample(np.array([0.0, 0.5, 1.0], dtype=np.float32)))
    assert np.all(np.isfinite(p)) and np.all(p > 0), p
    with pytest.raises(TypeError, match="interval"):
        mcwarp.Distribution1D([1.0], interval=3.0)
    with pytest.raises(ValueError, match="1-D"):
        mcwarp.Distribution1D([[1.0, 2.0]])
    with pytest.raises(ValueError, match="2-D"):
        mcwarp.Distribution2D([1.0, 2.0])
    with pytest.raises(TypeError, match="weights"):
        mcwarp.AliasTable(["a", "b"])
    with pytest.raises(TypeError, match="dtype"):
        mcwarp.AliasTable([1.0], dtype=np.int32)
    d = mcwarp.Distribution1D([1.0, 2.0])
    with pytest.raises(ValueError, match="u must lie in"):
        d.sample(np.array([0.5, 1.5]))
    with pytest.raises(ValueError, match="NaN"):
        d.pdf(np.array([np.nan]))
    with pytest.raises(ValueError, match=r"\(\.\.\., 2\)"):
        mcwarp.Distribution2D(IMAGE).sample(np.zeros(3))
    with pytest.raises(ValueError, match="index"):
        mcwarp.AliasTable([1.0, 2.0]).pmf([-1])


# ------------------------------------------------------------------------ stiff cases

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_single_non_zero_bin(dtype):
    w = np.zeros(9)
    w[4] = 2.5
    u = np.concatenate([EDGE_U, np.random.default_rng(1).random(5000)]).astype(dtype)
    d = mcwarp.Distribution1D(w, dtype=dtype)
    x = d.sample(u)
    assert np.isfinite(x).all() and (x >= 4 / 9 * (1 - 1e-6)).all() and (x <= 5 / 9 * (1 + 1e-6)).all()
    assert np.allclose(d.pdf(x), 9.0, rtol=1e-6)
    idx, prob, rem = d.sample_discrete(u)
    assert (idx == 4).all() and np.allclose(prob, 1.0) and (rem >= 0).all() and (rem < 1).all()
    assert np.allclose(d.invert(x), u.clip(0, 1 - np.finfo(dtype).eps / 2), atol=64 * np.finfo(dtype).eps)
    t = mcwarp.AliasTable(w, dtype=dtype)
    assert (t.sample(u) == 4).all()
    assert (t.sample2(np.stack([u, u[::-1]], axis=1)) == 4).all()
    lin = mcwarp.Distribution1DLinear(np.array([0, 0, 0, 1.0, 0, 0]), dtype=dtype)
    x = lin.sample(u)
    assert np.isfinite(x).all() and (x > 0.4 * (1 - 1e-6)).all() and (x < 0.8 * (1 + 1e-6)).all()
    assert (lin.pdf(x) > 0).all()
    img = np.zeros((3, 4))
    img[1, 2] = 1.0
    d2 = mcwarp.Distribution2D(img, dtype=dtype)
    p = d2.sample(np.stack([u, u[::-1]], axis=1))
    assert (np.floor(p[:, 0] * 4) == 2).all() and (np.floor(p[:, 1] * 3) == 1).all()
    assert np.allclose(d2.pdf(p), 12.0, rtol=1e-6)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_tiny_next_to_huge(dtype):
    """1e-30 next to 1e30: each bin gets its probability (the tiny one 1e-60: below
    float32's range, so unreachable there; reachable at u < 1e-60 in float64), samples
    land only where the pdf is > 0."""
    u = np.concatenate([EDGE_U, np.random.default_rng(2).random(5000)]).astype(dtype)
    for w in ([1e-30, 1e30], [1e30, 1e-30], [1e-30, 1e30, 1e-30]):
        for cls in (mcwarp.Distribution1D, mcwarp.Distribution1DLinear):
            d = cls(w, dtype=dtype)
            x = d.sample(u)
            assert np.isfinite(x).all() and (d.pdf(x) > 0).all(), (cls, w)
        t = mcwarp.AliasTable(w, dtype=dtype)
        assert np.allclose(t.probabilities.astype(np.float64), np.array(w) / np.sum(w), rtol=1e-6,
                           atol=np.finfo(dtype).tiny)
        assert (t.pmf(t.sample(u)) > 0).all() and (t.pmf(t.sample2(np.stack([u, u], 1))) > 0).all()
    d = mcwarp.Distribution1D([1e-30, 1e30], dtype=dtype)
    assert (d.sample(np.array([0.5, 1 - 1e-7], dtype=dtype)) >= 0.5).all()
    if dtype == np.float64:
        x = d.sample(np.array([1e-61, 0.0]))
        assert (x < 0.5).all() and (d.pdf(x) > 0).all()
        assert math.isclose(float(d.pmf([0])[0]), 1e-60, rel_tol=1e-12)
        t = mcwarp.AliasTable([1e-30, 1e30])
        assert t.sample2(np.array([[0.1, 1e-61]]))[0] == 0
        assert t.sample2(np.array([[0.1, 1e-59]]))[0] == 1


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_edges_of_u(dtype):
    u = np.array(EDGE_U, dtype=dtype)
    for d in (mcwarp.Distribution1D(W1, interval=INTERVAL, dtype=dtype),
              mcwarp.Distribution1DLinear(V_LIN, interval=INTERVAL, dtype=dtype)):
        x = d.sample(u)
        assert np.isfinite(x).all() and (x >= INTERVAL[0]).all() and (x <= INTERVAL[1]).all()
        assert (d.pdf(x) > 0).all()
        assert (d.invert(x) < 1).all()
    u2 = np.array([[a, b] for a in EDGE_U for b in EDGE_U], dtype=dtype)
    d2 = mcwarp.Distribution2D(IMAGE, dtype=dtype)
    p = d2.sample(u2)
    assert np.isfinite(p).all() and (d2.pdf(p) > 0).all()
    t = mcwarp.AliasTable(W1, dtype=dtype)
    assert (W1[t.sample(u)] > 0).all() and (W1[t.sample2(u2)] > 0).all()


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_million_bins(dtype):
    """A table of 10^6 bins: its pdf at each sample is the sampled bin's stored cdf step
    times n (consistent with the sampler), and sums to 1; bins match the weights."""
    n = 10**6
    k = np.arange(n)
    w = 1 + 0.5 * np.sin(k * 1e-3) + np.where(k % 7 == 0, 1e3, 0.0)
    d = mcwarp.Distribution1D(w, dtype=dtype)
    u = np.random.default_rng(3).random(200000).astype(dtype)
    x = d.sample(u)
    idx, prob, _ = d.sample_discrete(u)
    assert np.isfinite(x).all()
    # the bin of x as the table's own precision computes it (C: (x - a) * scale)
    assert (np.floor(x * dtype(n)).clip(0, n - 1) == idx).all()
    assert np.allclose(d.pdf(x).astype(np.float64), prob.astype(np.float64) * n, rtol=1e-5)
    centres = ((k + 0.5) / n).astype(dtype)
    assert abs(d.pdf(centres).astype(np.float64).sum() / n - 1) < 1e-6
    # the stored probabilities follow the weights to the cdf's resolution (float32: ~6e-8 absolute)
    want = w / w.sum()
    got = d.pmf(k).astype(np.float64)
    assert np.max(np.abs(got - want)) < (2e-7 if dtype == np.float32 else 1e-15)
    t = mcwarp.AliasTable(w, dtype=dtype)
    assert np.allclose(t.probabilities, want, rtol=1e-6)


# --------------------------------------------------------------------------- pickling

def _tables(dtype):
    return [mcwarp.Distribution1D(W1, interval=INTERVAL, dtype=dtype),
            mcwarp.Distribution1DLinear(V_LIN, dtype=dtype),
            mcwarp.Distribution2D(IMAGE, dtype=dtype), mcwarp.Distribution2D.latlong(IMAGE, dtype=dtype),
            mcwarp.Distribution2D.octahedral(IMAGE, dtype=dtype), mcwarp.AliasTable(W1, dtype=dtype)]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_pickling(dtype):
    u = np.random.default_rng(4).random((100, 2)).astype(dtype)
    for t in _tables(dtype):
        s = pickle.loads(pickle.dumps(t))
        assert s == t and type(s) is type(t) and s.dtype == t.dtype and repr(s) == repr(t)
        assert s.tobytes() == t.tobytes()
        uu = u if isinstance(t, mcwarp.Distribution2D) else u[:, 0]
        assert np.array_equal(s.sample(uu), t.sample(uu))
        if isinstance(t, mcwarp.Distribution2D) and t.mapping:
            assert s.mapping == t.mapping
            assert np.array_equal(s.sample_direction(u)[0], t.sample_direction(u)[0])
    assert _tables(np.float64)[0] != _tables(np.float32)[0]
    # corrupted bytes are refused on loading
    t = mcwarp.Distribution1D(W1)
    cls, args = t.__reduce__()
    bad = bytearray(args[2])
    bad[0] ^= 1
    with pytest.raises(ValueError, match="not a valid"):
        cls(*(args[:2] + (bytes(bad), args[3])))
    with pytest.raises(ValueError, match="not a valid"):
        cls(*(args[:2] + (args[2][:-8], args[3])))
    with pytest.raises(ValueError, match="not a valid"):
        cls(mcwarp.AliasTable, *args[1:])


def test_repr_and_properties():
    d = mcwarp.Distribution1D(W1, interval=INTERVAL)
    assert "Distribution1D(n=20" in repr(d) and d.n == 20 and d.interval == INTERVAL
    assert d.cdf[0] == 0 and d.cdf[-1] == 1 and len(d.cdf) == 21
    assert mcwarp.Distribution1DLinear(V_LIN).cdf.shape == (len(V_LIN),)
    assert mcwarp.Distribution2D(IMAGE).shape == IMAGE.shape
    assert "mapping='latlong'" in repr(mcwarp.Distribution2D.latlong(IMAGE))
    assert mcwarp.AliasTable(W1).nbytes == mcwarp.AliasTable(W1).tobytes().__len__()
    assert set(mcwarp.tabulated.__all__) <= set(mcwarp.__all__)


# ------------------------------------------------------------------------- hypothesis

weights_st = st.lists(st.one_of(st.just(0.0), st.floats(1e-30, 1e30)), min_size=1, max_size=40).filter(
    lambda w: max(w) > 0)


@settings(max_examples=60, deadline=None)
@given(weights_st, st.sampled_from(DTYPES))
def test_hypothesis_samples_land_on_positive_pdf(w, dtype):
    u = np.array(EDGE_U + [0.25, 0.75, 1e-9], dtype=dtype)
    w = np.array(w)
    d = mcwarp.Distribution1D(w, dtype=dtype)
    x = d.sample(u)
    assert np.isfinite(x).all() and (x >= 0).all() and (x <= 1).all()
    assert (d.pdf(x) > 0).all()
    idx, prob, rem = d.sample_discrete(u)
    assert (w[idx] > 0).all() and (prob > 0).all() and (rem >= 0).all() and (rem < 1).all()
    v = d.invert(x)
    assert np.isfinite(v).all() and (v >= 0).all() and (v < 1).all()
    t = mcwarp.AliasTable(w, dtype=dtype)
    assert (w[t.sample(u)] > 0).all()
    assert (w[t.sample2(np.stack([u, u[::-1]], axis=1))] > 0).all()
    if len(w) >= 2:
        lin = mcwarp.Distribution1DLinear(w, dtype=dtype)
        x = lin.sample(u)
        assert np.isfinite(x).all() and (lin.pdf(x) > 0).all()
    d2 = mcwarp.Distribution2D(w.reshape(1, -1), dtype=dtype)
    p = d2.sample(np.stack([u, u[::-1]], axis=1))
    assert np.isfinite(p).all() and (d2.pdf(p) > 0).all()
