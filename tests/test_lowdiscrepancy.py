"""Sobol (Owen-scrambled) and Halton (scrambled) sequences."""
import numpy as np
import pytest
from scipy import stats
from scipy.stats import qmc

import mcwarp

DTYPES = [np.float32, np.float64]
GEN = {"sobol": mcwarp.sobol, "halton": mcwarp.halton}


@pytest.mark.parametrize("dtype", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("kind", ["sobol", "halton"])
@pytest.mark.parametrize("scramble", [True, False])
def test_points_are_in_the_unit_cube(kind, scramble, dtype):
    x = GEN[kind](4096, 64, scramble=scramble, rng=3, dtype=dtype)
    assert x.shape == (4096, 64) and x.dtype == dtype
    assert np.all(np.isfinite(x)) and x.min() >= 0 and x.max() < 1


def test_unscrambled_sobol_matches_joe_kuo_table_via_scipy():
    """scipy.stats.qmc.Sobol uses the same Joe-Kuo direction numbers in Gray-code order:
    its point i is our point i ^ (i >> 1)."""
    n, d = 4096, 64
    ours = mcwarp.sobol(n, d, scramble=False)
    ref = qmc.Sobol(d, scramble=False).random(n)
    i = np.arange(n)
    np.testing.assert_array_equal(ours[i ^ (i >> 1)], ref)
    # and the first points of dimension 0 are the van der Corput sequence
    np.testing.assert_array_equal(ours[:8, 0], [0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875])


def test_unscrambled_halton_matches_scipy():
    ours = mcwarp.halton(2000, 16, scramble=False)
    ref = qmc.Halton(16, scramble=False).random(2000)
    assert np.max(np.abs(ours - ref)) <= 4e-16


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_scrambled_sobol_is_a_0_m_2_net_at_powers_of_two(seed):
    """Dims 0 and 1 of Sobol form a (0, 2)-sequence; Owen scrambling keeps it: every
    elementary box of volume 2^-m holds exactly one of the first 2^m points, and every
    block [k 2^m, (k + 1) 2^m) too."""
    m = 10
    x = mcwarp.sobol(2 * 2**m, 2, rng=seed)
    for block in (x[: 2**m], x[2**m:]):
        for a in range(m + 1):
            ix = np.floor(block[:, 0] * 2**a).astype(np.int64)
            iy = np.floor(block[:, 1] * 2 ** (m - a)).astype(np.int64)
            counts = np.bincount(ix * 2 ** (m - a) + iy, minlength=2**m)
            assert np.all(counts == 1), f"box shape 2^-{a} x 2^-{m - a}"
    # every 1-D projection of the first 2^m points is stratified, in all 64 dims
    y = mcwarp.sobol(2**m, 64, rng=seed)
    cells = np.sort(np.floor(y * 2**m).astype(np.int64), axis=0)
    assert np.all(cells == np.arange(2**m)[:, None])


def test_scrambled_halton_is_stratified_at_powers_of_its_bases():
    x = mcwarp.halton(3**6, 2, rng=5)
    np.testing.assert_array_equal(np.sort(np.floor(x[:, 1] * 3**6)), np.arange(3**6))
    y = mcwarp.halton(2**10, 1, rng=5)
    np.testing.assert_array_equal(np.sort(np.floor(y[:, 0] * 2**10)), np.arange(2**10))


@pytest.mark.filterwarnings("ignore:sobol. n = .* is not a power of 2")  # on purpose
@pytest.mark.parametrize("kind", ["sobol", "halton"])
def test_counter_based_and_deterministic(kind):
    gen = GEN[kind]
    a = gen(300, 5, rng=42)
    np.testing.assert_array_equal(a, gen(300, 5, rng=np.random.default_rng(42)))
    np.testing.assert_array_equal(gen(100, 5, rng=42, skip=200), a[200:])
    assert not np.array_equal(a, gen(300, 5, rng=43))
    f32 = gen(300, 5, rng=42, dtype=np.float32)
    np.testing.assert_allclose(f32, a, rtol=0, atol=2**-23)


@pytest.mark.filterwarnings("ignore:sobol. n = .* is not a power of 2")  # on purpose
@pytest.mark.parametrize("kind", ["sobol", "halton"])
def test_each_scrambled_point_is_uniform_over_seeds(kind):
    """Owen-type scrambling makes every single point uniform on [0,1)^d: point 5 over
    1000 seeds, one KS test per coordinate; alpha 0.01 with Sidak over the 2 x 3 tests."""
    alpha = 1 - (1 - 0.01) ** (1 / 6)
    pts = np.array([GEN[kind](6, 3, rng=s)[5] for s in range(1000)])
    for j in range(3):
        assert stats.kstest(pts[:, j], "uniform").pvalue > alpha


@pytest.mark.parametrize("kind", ["sobol", "halton"])
def test_discrepancy_is_as_low_as_scipys(kind):
    """Centred L2 discrepancy of 256 points in 4-D, averaged over 8 scrambles: within 25 %
    of scipy's own scrambled sequence, and far below random points."""
    ref_gen = {"sobol": qmc.Sobol, "halton": qmc.Halton}[kind]
    ours = np.mean([qmc.discrepancy(GEN[kind](256, 4, rng=s)) for s in range(8)])
    ref = np.mean([qmc.discrepancy(ref_gen(4, rng=np.random.default_rng(s)).random(256)) for s in range(8)])
    rnd = np.mean([qmc.discrepancy(np.random.default_rng(s).random((256, 4))) for s in range(8)])
    assert ours <= 1.25 * ref, (ours, ref)
    assert ours < 0.3 * rnd, (ours, rnd)


def test_argument_errors():
    with pytest.raises(ValueError, match="d must be <= 64"):
        mcwarp.sobol(8, 65)
    with pytest.raises(ValueError, match="skip \\+ n must be <= 2\\*\\*32"):
        mcwarp.sobol(8, 2, skip=2**32 - 4)
    with pytest.raises(ValueError, match="d must be >= 1"):
        mcwarp.halton(8, 0)
    with pytest.raises(TypeError, match="n must be an integer"):
        mcwarp.halton(2.0, 2)


def test_sobol_warns_when_n_is_not_a_power_of_two():
    """As scipy.stats.qmc.Sobol does: the net property needs n = 2^m."""
    with pytest.warns(UserWarning, match="not a power of 2"):
        mcwarp.sobol(100, 2, rng=0)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mcwarp.sobol(128, 2, rng=0)
        mcwarp.sobol(0, 2, rng=0)
