"""Stratified point sets and the rejection sampler."""
import numpy as np
import pytest
from scipy import stats

import mcwarp

DTYPES = [np.float32, np.float64]


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("jitter", [True, False])
def test_stratified_1d_one_point_per_stratum(dtype, jitter):
    n = 1001
    x = mcwarp.stratified_1d(n, jitter=jitter, rng=1, dtype=dtype)
    assert x.shape == (n, 1) and x.dtype == dtype
    assert np.all(np.isfinite(x)) and x.min() >= 0 and x.max() < 1
    cells = np.floor(x[:, 0].astype(np.float64) * n).astype(int)
    np.testing.assert_array_equal(cells, np.arange(n))
    if not jitter:
        np.testing.assert_allclose(x[:, 0], (np.arange(n) + 0.5) / n, rtol=1e-6)


def test_stratified_last_stratum_never_reaches_one():
    # 3 strata in float32: (2 + (1 - 2^-53)) / 3 rounds to 1.0 unless clamped
    for seed in range(50):
        assert mcwarp.stratified_1d(3, rng=seed, dtype=np.float32).max() < 1


@pytest.mark.parametrize("dtype", DTYPES)
def test_jittered_2d_one_point_per_cell(dtype):
    nx, ny = 13, 7
    p = mcwarp.jittered_2d(nx, ny, rng=np.random.default_rng(5), dtype=dtype)
    assert p.shape == (nx * ny, 2) and p.dtype == dtype
    assert np.all(np.isfinite(p)) and p.min() >= 0 and p.max() < 1
    cx = np.floor(p[:, 0].astype(np.float64) * nx).astype(int)
    cy = np.floor(p[:, 1].astype(np.float64) * ny).astype(int)
    i = np.arange(nx * ny)
    np.testing.assert_array_equal(cx, i % nx)
    np.testing.assert_array_equal(cy, i // nx)
    centres = mcwarp.jittered_2d(nx, ny, jitter=False)
    np.testing.assert_allclose(centres[:, 0], ((i % nx) + 0.5) / nx)


@pytest.mark.parametrize("dtype", DTYPES)
def test_latin_hypercube_projections_are_stratified(dtype):
    n, d = 257, 5
    x = mcwarp.latin_hypercube(n, d, rng=3, dtype=dtype)
    assert x.shape == (n, d) and x.dtype == dtype
    assert np.all(np.isfinite(x)) and x.min() >= 0 and x.max() < 1
    for j in range(d):
        cells = np.sort(np.floor(x[:, j].astype(np.float64) * n).astype(int))
        np.testing.assert_array_equal(cells, np.arange(n))
    # the columns are permuted independently, not all in stratum order
    assert not np.array_equal(np.argsort(x[:, 0]), np.argsort(x[:, 1]))


def test_point_sets_are_deterministic_and_precisions_agree():
    a = mcwarp.latin_hypercube(100, 3, rng=42)
    b = mcwarp.latin_hypercube(100, 3, rng=np.random.default_rng(42))
    np.testing.assert_array_equal(a, b)
    c = mcwarp.latin_hypercube(100, 3, rng=42, dtype=np.float32)
    np.testing.assert_allclose(c, a, rtol=0, atol=6e-8)
    assert not np.array_equal(a, mcwarp.latin_hypercube(100, 3, rng=43))


def test_latin_hypercube_is_uniform_in_each_coordinate():
    # alpha = 0.01 (one test): KS of one coordinate of a large LHS against U(0, 1)
    x = mcwarp.latin_hypercube(20000, 2, rng=7)
    assert stats.kstest(x[:, 1], "uniform").pvalue > 0.01
    # and the two coordinates are not correlated
    assert abs(np.corrcoef(x[:, 0], x[:, 1])[0, 1]) < 4 / np.sqrt(20000)


def test_point_set_argument_errors():
    with pytest.raises(TypeError, match="n must be an integer"):
        mcwarp.stratified_1d(2.5)
    with pytest.raises(ValueError, match="n must be >= 0"):
        mcwarp.stratified_1d(-1)
    with pytest.raises(ValueError, match="d must be >= 1"):
        mcwarp.latin_hypercube(10, 0)
    with pytest.raises(TypeError, match="dtype must be float32 or float64"):
        mcwarp.jittered_2d(2, 2, dtype=np.int64)
    assert mcwarp.jittered_2d(0, 5).shape == (0, 2)


@pytest.mark.parametrize("dtype", DTYPES)
def test_rejection_sampler_counts_candidates(dtype):
    n = 200000
    p, candidates = mcwarp.sample_uniform_disk_rejection(n, rng=11, dtype=dtype)
    assert p.shape == (n, 2) and p.dtype == dtype and np.all(np.isfinite(p))
    assert np.all(np.sum(p.astype(np.float64) ** 2, axis=1) < 1)
    # candidates ~ n * geometric(pi/4): mean 4/pi, sd sqrt((1 - q)/q^2 / n)
    q = np.pi / 4
    sd = np.sqrt((1 - q) / q**2 / n)
    assert abs(candidates / n - 1 / q) < 5 * sd
    p2, c2 = mcwarp.sample_uniform_disk_rejection(n, rng=11, dtype=dtype)
    np.testing.assert_array_equal(p, p2)
    assert c2 == candidates
