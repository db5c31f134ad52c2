"""Power of the chi-square suite: deliberately wrong pdfs must be rejected.

Each test runs the same chi-square test as tests/test_warps.py, at the same per-test
level (the Sidak share of 0.01), with a pdf that does not belong to the samples, and
asserts rejection.  Without these a suite that always passed would look the same.
"""
import numpy as np
import pytest

import mcwarp
from cases import Case
from mcwarp import validate
from test_warps import ALPHA_TEST, N_CHI2, seed_of

PHONG = next(w for w in mcwarp.registry() if w.stem == "square_to_phong_lobe")


@pytest.mark.parametrize("dtype", [np.float32, np.float64], ids=["f32", "f64"])
def test_cosine_samples_fail_against_the_uniform_hemisphere_pdf(dtype):
    res = validate.chi2_test(
        lambda n, rng: mcwarp.square_to_cosine_hemisphere(rng.random((n, 2), dtype=dtype)),
        mcwarp.square_to_uniform_hemisphere_pdf,
        validate.Domain.hemisphere(), n_samples=N_CHI2, seed=seed_of("power cosine", dtype.__name__),
        alpha=ALPHA_TEST)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


@pytest.mark.parametrize("dtype", [np.float32, np.float64], ids=["f32", "f64"])
@pytest.mark.parametrize("n", [10.0, 1e3, 1e6])
def test_phong_samples_fail_against_the_pdf_of_a_5_percent_larger_exponent(n, dtype):
    case = Case(PHONG, [f"n={n:g}"], [n])
    res = validate.chi2_test(
        lambda m, rng: mcwarp.square_to_phong_lobe(rng.random((m, 2), dtype=dtype), n),
        lambda x: mcwarp.square_to_phong_lobe_pdf(x, 1.05 * n),
        validate.Domain.cap(axis=(0.0, 0.0, 1.0), t_max=case.lobe_t()),
        n_samples=N_CHI2, seed=seed_of("power phong", n, dtype.__name__), alpha=ALPHA_TEST)
    assert not res.passed and res.pvalue < ALPHA_TEST, str(res)


def test_the_same_phong_test_passes_with_the_right_exponent():
    """The control: the rejection above is due to the exponent, not the binning."""
    case = Case(PHONG, ["n=1e6"], [1e6])
    res = validate.chi2_test(
        lambda m, rng: mcwarp.square_to_phong_lobe(rng.random((m, 2)), 1e6),
        lambda x: mcwarp.square_to_phong_lobe_pdf(x, 1e6),
        validate.Domain.cap(axis=(0.0, 0.0, 1.0), t_max=case.lobe_t()),
        n_samples=N_CHI2, seed=seed_of("power phong", 1e6, "float64"), alpha=ALPHA_TEST)
    assert res.passed, str(res)


def test_polar_disk_samples_fail_against_a_pdf_one_percent_high():
    res = validate.chi2_test(
        lambda n, rng: mcwarp.square_to_uniform_disk(rng.random((n, 2))),
        lambda x: 1.01 * mcwarp.square_to_uniform_disk_pdf(x),
        validate.Domain.disk(), n_samples=4 * N_CHI2, seed=seed_of("power disk"), alpha=ALPHA_TEST)
    assert not res.passed, str(res)


def test_a_cone_sampler_one_percent_too_wide_is_rejected():
    alpha = 1e-3
    res = validate.chi2_test(
        lambda n, rng: mcwarp.square_to_uniform_cone(rng.random((n, 2)), 1.01 * alpha),
        lambda x: mcwarp.square_to_uniform_cone_pdf(x, alpha),
        validate.Domain.cap(axis=(0.0, 0.0, 1.0), t_max=2 * np.sin(alpha / 2) ** 2),
        n_samples=N_CHI2, seed=seed_of("power cone"), alpha=ALPHA_TEST)
    assert not res.passed and res.observed_outside > 0, str(res)


def test_the_jacobian_check_rejects_a_wrong_pdf():
    """pdf * |det J| == 1 is no tautology: the pdf of 1.05 n, or of the polar disk for the
    cosine map, is off by far more than the check's 2e-5 tolerance."""
    u = 0.05 + 0.9 * np.random.default_rng(1).random((2000, 2))
    r = validate.jacobian_ratio(lambda v: mcwarp.square_to_phong_lobe(v, 100.0),
                                lambda w: mcwarp.square_to_phong_lobe_pdf(w, 105.0), u)
    assert np.max(np.abs(r - 1)) > 0.01
    r = validate.jacobian_ratio(mcwarp.square_to_cosine_hemisphere, mcwarp.square_to_uniform_hemisphere_pdf, u)
    assert np.max(np.abs(r - 1)) > 0.3


def test_the_jacobian_check_validates_its_arguments():
    with pytest.raises(ValueError, match="shape"):
        validate.jacobian_ratio(mcwarp.square_to_uniform_disk, mcwarp.square_to_uniform_disk_pdf, np.zeros((3, 3)))
    with pytest.raises(ValueError, match="inside"):
        validate.jacobian_ratio(mcwarp.square_to_uniform_disk, mcwarp.square_to_uniform_disk_pdf, np.zeros((3, 2)))
