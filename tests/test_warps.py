"""Every registry warp, both precisions: samples, pdf, normalisation, chi-square, inverse.

Statistical tests: Pearson chi-square with fixed seeds; the family-wise significance
level of this file's chi-square tests is ALPHA = 0.01, split over the CHI2_CASES tests
by the Sidak correction (each test at 1 - (1 - 0.01)^(1/m)).  A correct warp fails a
run with probability < 1 %, and as the seeds are fixed the result is deterministic.
The power tests (tests/test_power.py) use the same per-test level.
"""
import math
import zlib

import numpy as np
import pytest

import mcwarp
from cases import CASES, DTYPES
from mcwarp import validate

ALPHA = 0.01
N_CHI2 = 1_000_000
N_SAMPLES = 2**18
IDS = {np.float32: "f32", np.float64: "f64"}


def seed_of(*parts):
    """A fixed seed per test case, stable across runs and Python versions."""
    return zlib.crc32("/".join(map(str, parts)).encode())


def domain_of(case, narrow=True):
    """Where to bin: planar for disks; a cap about the lobe axis for directions, sized to
    the support (cones) or to all but 1e-3 of the mass (Phong lobes)."""
    if case.warp.domain == "disk":
        return validate.Domain.disk()
    t = case.lobe_t() if narrow else case.support_t
    return validate.Domain.cap(axis=tuple(case.axis), t_max=min(2.0, t))


def sampler_of(case, dtype):
    return lambda n, rng: case.forward(rng.random((n, 2), dtype=dtype))


def pdf_of(case, dtype):
    return lambda x: case.pdf(x.astype(dtype)).astype(np.float64)


# Chi-square expected counts come from the float64 pdf for both precisions: the float32
# sampler is tested against the exact density (and its own float32 pdf, whose rounding
# jitters support edges by an ulp and would stall the adaptive cubature, is checked by
# test_pdf_integrates_to_one and the C float32-vs-float64 tests).


CHI2_CASES = [(c, dt) for c in CASES for dt in DTYPES] + [("rejection", dt) for dt in DTYPES]
ALPHA_TEST = validate.sidak(ALPHA, len(CHI2_CASES))


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_samples_are_finite_on_the_domain_with_positive_pdf(case, dtype):
    rng = np.random.default_rng(seed_of(case.id, dtype.__name__))
    edges = np.array([0.0, 2.0**-24, 0.5, 1 - 2.0**-24, 1.0])
    u = np.concatenate([rng.random((N_SAMPLES, 2), dtype=dtype),
                        np.stack(np.meshgrid(edges, edges), -1).reshape(-1, 2).astype(dtype)])
    x = case.forward(u)
    assert x.dtype == dtype and x.shape == (len(u), case.warp.dim_out)
    assert np.all(np.isfinite(x))
    eps = np.finfo(dtype).eps
    x64 = x.astype(np.float64)
    if case.warp.dim_out == 2:
        assert np.max(np.sum(x64**2, axis=1)) <= 1 + 8 * eps
    else:
        assert np.max(np.abs(np.linalg.norm(x64, axis=1) - 1)) <= 4 * eps
        c = x64 @ case.axis
        s2 = np.sum(np.cross(x64 - case.axis, case.axis) ** 2, axis=1)
        t = np.where(c > 0, s2 / np.maximum(1 + c, 1), 1 - c)
        assert np.max(t) <= case.support_t * (1 + 16 * eps)
    p = case.pdf(x)
    assert p.dtype == dtype
    assert np.all(np.isfinite(p)) and np.all(p > 0), "a produced sample has pdf 0 or not finite"


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_pdf_integrates_to_one(case, dtype):
    """To 1e-6 in float64; in float32 to 1e-4.  A float32 direction about an oblique axis
    holds its angle to the axis only to about eps (an ulp of 1 per world component), so
    the float32 pdf of a lobe of exponent n about such an axis carries a relative
    rounding noise of about n theta eps = sqrt(2 n) eps (2.7e-3 at n = 1e9); that also
    limits what the cubature can resolve, and the bound is widened to it there."""
    domain = domain_of(case)
    rtol, bound = (1e-7, 1e-6) if dtype is np.float64 else (1e-5, 1e-4)
    if dtype is np.float32 and "axis" in case.kw and "exponent" in case.kw:
        bound = max(bound, math.sqrt(2 * case.kw["exponent"]) * float(np.finfo(np.float32).eps))
        rtol = bound / 10
    kw = {"breaks": [case.support_t]} if domain.kind == "cap" and case.support_t < 1 else {}
    value, err = validate.pdf_integral(pdf_of(case, dtype), domain, rtol=rtol, **kw)
    assert np.isfinite(value) and np.isfinite(err)
    assert err <= bound
    assert abs(value - 1) <= bound, f"integral {value} +- {err}"


@pytest.mark.parametrize("case, dtype", CHI2_CASES,
                         ids=[f"{c if isinstance(c, str) else c.id}-{IDS[d]}" for c, d in CHI2_CASES])
def test_chi2_goodness_of_fit(case, dtype):
    if case == "rejection":
        sampler = lambda n, rng: mcwarp.sample_uniform_disk_rejection(n, rng=rng, dtype=dtype)[0]  # noqa: E731
        pdf = mcwarp.square_to_uniform_disk_pdf
        domain, name = validate.Domain.disk(), "rejection"
    else:
        sampler, pdf, domain, name = sampler_of(case, dtype), pdf_of(case, np.float64), domain_of(case), case.id
    res = validate.chi2_test(sampler, pdf, domain, n_samples=N_CHI2, seed=seed_of(name, dtype.__name__),
                             alpha=ALPHA_TEST)
    assert res.dof >= 20, f"too few bins for a meaningful test: {res}"
    assert res.passed, str(res)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_inverse_round_trip(case, dtype):
    """inverse(forward(u)) == u for u in [1e-3, 1 - 1e-3]^2, the azimuth compared on the
    circle.  The tolerance follows the conditioning: a direction in world coordinates
    holds each component to about an ulp of 1, which moves t = 1 - cos(theta) by
    ~eps sin(theta) and the azimuth by ~eps / sin(theta); so u.x may move by
    eps sin(theta) |du.x/dt| = eps sin(theta) 2 pi pdf, and u.y by eps / (2 pi sin(theta)).
    Both get 64 such units (plus 64 ulps)."""
    rng = np.random.default_rng(seed_of("round trip", case.id, dtype.__name__))
    u = (1e-3 + (1 - 2e-3) * rng.random((50_000, 2))).astype(dtype)
    x = case.forward(u)
    v = case.inverse(x)
    assert v.dtype == dtype
    assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
    d = np.abs(v.astype(np.float64) - u)
    d[:, 1] = np.minimum(d[:, 1], 1 - d[:, 1])
    eps = float(np.finfo(dtype).eps)
    x64 = x.astype(np.float64)
    if case.warp.dim_out == 3:
        sin_theta = np.linalg.norm(np.cross(x64, case.axis), axis=1)
        dudt = 2 * np.pi * case.pdf(x64)
    else:
        sin_theta, dudt = np.linalg.norm(x64, axis=1), 0.0
    tol_x = 64 * eps * (1 + sin_theta * dudt)
    tol_az = 64 * eps * (1 + 1 / (2 * np.pi * np.maximum(sin_theta, 1e-300)))
    assert np.all(d[:, 0] <= tol_x), f"u.x error {np.max(d[:, 0] / tol_x):.3g} x tolerance"
    assert np.all(d[:, 1] <= tol_az), f"u.y error {np.max(d[:, 1] / tol_az):.3g} x tolerance"
    # the generic tool agrees
    if dtype is np.float64:
        err = validate.round_trip(lambda w: case.forward(w), lambda w: case.inverse(w), u, periodic=(1,))
        assert np.max(err) <= 1e-9


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_pdf_times_jacobian_is_one(case):
    """pdf(forward(u)) |det J(u)| == 1 (float64, central differences of step 1e-6, so
    truncation ~1e-10 and rounding ~1e-16 / 1e-6 relative): the pdf is the density of the
    map, checked without a histogram.  u stays 1e-3 inside the square and away from the
    concentric map's diagonals, where it is not differentiable."""
    rng = np.random.default_rng(seed_of("jacobian", case.id))
    u = 1e-3 + (1 - 2e-3) * rng.random((4000, 2))
    if "concentric" in case.warp.stem or "cosine" in case.warp.stem:
        a, b = np.abs(2 * u[:, 0] - 1), np.abs(2 * u[:, 1] - 1)
        u = u[np.abs(a - b) > 1e-3]
    ratio = validate.jacobian_ratio(case.forward, case.pdf, u)
    assert np.all(np.isfinite(ratio))
    assert np.max(np.abs(ratio - 1)) <= 2e-5, f"worst {np.max(np.abs(ratio - 1)):.3g}"


def test_chi2_suite_size_and_level():
    """The Sidak level is what the docstring says, over every chi-square test above."""
    m = len(CHI2_CASES)
    assert m >= 40
    assert math.isclose(1 - (1 - ALPHA_TEST) ** m, ALPHA, rel_tol=1e-9)
