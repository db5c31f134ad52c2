"""The fast point-set generators against straightforward reference implementations, bit for bit.

The references are written here in numpy / plain Python from the documented definitions
(mcwarp/halton.h's nested digit scramble, mcwarp/sobol.h's natural-order Sobol' with hashed
Owen scrambling, mcwarp/pcg32.h's PCG32 and the one-draw-at-a-time jitter and Fisher-Yates
loops of the stratified sets), so they pin the whole Python + C path -- seeding from
``rng``, the chunked, table-driven and vectorised C loops, the Latin hypercube's
column-by-column path for large sets -- for several n, d, skip and seeds.
(tests/c/test_pointsets.c does the same in C at every instruction-set level.)
"""
import numpy as np
import pytest

import mcwarp
from mcwarp import pointsets as _ps

M32 = np.uint32(0xFFFFFFFF)


def _u32(x):
    return np.asarray(x, dtype=np.uint64).astype(np.uint32)


def _hash(x):
    x = np.asarray(x, dtype=np.uint32).copy()
    with np.errstate(over="ignore"):
        x ^= x >> np.uint32(16)
        x *= np.uint32(0x7FEB352D)
        x ^= x >> np.uint32(15)
        x *= np.uint32(0x846CA68B)
        x ^= x >> np.uint32(16)
    return x


def _combine(seed, v):
    seed = np.asarray(seed, dtype=np.uint32)
    v = np.asarray(v, dtype=np.uint32)
    with np.errstate(over="ignore"):
        return _hash(seed ^ (v + np.uint32(0x9E3779B9) + (seed << np.uint32(6)) + (seed >> np.uint32(2))))


PRIMES = [p for p in range(2, 312) if all(p % q for q in range(2, int(p**0.5) + 1))]


def _to_dtype(v, dtype):
    """mcw__clamp_open((T) v): round once, keep below 1."""
    x = v.astype(dtype)
    return np.minimum(x, np.nextafter(dtype(1), dtype(0)))


def ref_halton(n, d, skip, seed, scramble, dtype):
    """mcw_halton_value for each coordinate, vectorised over the points (mcwarp/halton.h)."""
    out = np.empty((n, d), dtype=dtype)
    for j in range(d):
        b = PRIMES[j]
        inv = 1.0 / b
        idx = (np.arange(n, dtype=np.uint64) + np.uint64(skip)) if n else np.zeros(0, np.uint64)
        weight, total = inv, np.zeros(n)
        prefix = np.full(n, _combine(_hash(np.uint32(seed)), np.uint32(j)), dtype=np.uint32)
        while (weight * b > 2.0**-54) if scramble else np.any(idx != 0):
            digit = idx % np.uint64(b)
            idx = idx // np.uint64(b)
            if scramble:
                shifted = (digit + (_hash(prefix) % np.uint32(b)).astype(np.uint64)) % np.uint64(b)
                prefix = _combine(prefix, _u32(digit))
                digit = shifted
            total = total + digit.astype(np.float64) * weight
            weight *= inv
        total = np.where(total < 1.0, total, np.nextafter(1.0, 0.0))
        out[:, j] = _to_dtype(total, dtype)
    return out


def _reverse_bits(x):
    x = np.asarray(x, dtype=np.uint32)
    for s, m in ((1, 0x55555555), (2, 0x33333333), (4, 0x0F0F0F0F), (8, 0x00FF00FF)):
        s, m = np.uint32(s), np.uint32(m)
        x = ((x >> s) & m) | ((x & m) << s)
    return (x >> np.uint32(16)) | (x << np.uint32(16))


def _owen(x, seed):
    """mcw_owen_scramble_u32 (mcwarp/hash.h)."""
    seed = np.uint32(seed)
    with np.errstate(over="ignore"):
        x = _reverse_bits(x)
        x ^= x * np.uint32(0x3D20ADEA)
        x += seed
        x *= (seed >> np.uint32(16)) | np.uint32(1)
        x ^= x * np.uint32(0x05526C56)
        x ^= x * np.uint32(0x53A22864)
    return _reverse_bits(x)


def _direction_numbers(d):
    """V_k of each dimension: the unscrambled point 2^k (checked against scipy's Joe-Kuo
    table in test_lowdiscrepancy.py)."""
    v = np.empty((32, d), dtype=np.uint32)
    for k in range(32):
        v[k] = (mcwarp.sobol(1, d, scramble=False, skip=2**k) * 2.0**32).astype(np.uint64).astype(np.uint32)
    return v


def ref_sobol(n, d, skip, seed, scramble, dtype):
    """mcw_sobol for each coordinate: the xor of V_k over the set bits of i, then Owen."""
    v = _direction_numbers(d)
    idx = np.arange(n, dtype=np.uint64) + np.uint64(skip)
    x = np.zeros((n, d), dtype=np.uint32)
    for k in range(32):
        bit = ((idx >> np.uint64(k)) & np.uint64(1)).astype(bool)
        x[bit] ^= v[k]
    if scramble:
        for j in range(d):
            x[:, j] = _owen(x[:, j], _combine(_hash(np.uint32(seed)), np.uint32(j)))
    if dtype == np.float32:
        return ((x >> np.uint32(8)).astype(np.float32) * np.float32(2.0**-24))
    return x.astype(np.float64) * 2.0**-32


def _seed(rng):
    return int(np.random.default_rng(rng).integers(0, 2**32, dtype=np.uint64))


HALTON_CASES = [(1, 1, 0), (7, 64, 0), (100, 3, 1), (513, 8, 12345), (2049, 5, 2**40 + 7),
                (3000, 2, 2**64 - 1500), (700, 33, 0), (4100, 1, 977)]


@pytest.mark.parametrize("scramble", [True, False])
@pytest.mark.parametrize("n,d,skip", HALTON_CASES)
def test_halton_matches_the_reference_recurrence(n, d, skip, scramble):
    for rng in (0, 11):
        seed = _seed(rng) if scramble else 0
        for dtype in (np.float64, np.float32):
            ours = mcwarp.halton(n, d, scramble=scramble, rng=rng, skip=skip, dtype=dtype)
            ref = ref_halton(n, d, skip, seed, scramble, dtype)
            assert np.all(np.isfinite(ours))
            np.testing.assert_array_equal(ours, ref)


SOBOL_CASES = [(1, 1, 0), (8, 64, 0), (128, 3, 1), (129, 8, 12345), (1000, 5, 2**31 + 3),
               (4096, 2, 2**32 - 4096), (300, 33, 7)]


@pytest.mark.filterwarnings("ignore:sobol. n = .* is not a power of 2")
@pytest.mark.parametrize("scramble", [True, False])
@pytest.mark.parametrize("n,d,skip", SOBOL_CASES)
def test_sobol_matches_the_reference_xor_of_direction_numbers(n, d, skip, scramble):
    for rng in (0, 11):
        seed = _seed(rng) if scramble else 0
        for dtype in (np.float64, np.float32):
            ours = mcwarp.sobol(n, d, scramble=scramble, rng=rng, skip=skip, dtype=dtype)
            ref = ref_sobol(n, d, skip, seed, scramble, dtype)
            assert np.all(np.isfinite(ours))
            np.testing.assert_array_equal(ours, ref)


class PCG32:
    """The reference PCG32 (mcwarp/pcg32.h), one draw at a time, seeded as pcg32_from_rng."""

    MULT = 6364136223846793005
    MASK = 2**64 - 1

    def __init__(self, rng):
        gen = np.random.default_rng(rng)
        seed, stream = (int(v) for v in gen.integers(0, 2**63, size=2, dtype=np.uint64))
        self.state, self.inc = 0, ((stream << 1) | 1) & self.MASK
        self.u32()
        self.state = (self.state + seed) & self.MASK
        self.u32()

    def u32(self):
        old = self.state
        self.state = (old * self.MULT + self.inc) & self.MASK
        xs = (((old >> 18) ^ old) >> 27) & 0xFFFFFFFF
        rot = old >> 59
        return ((xs >> rot) | (xs << ((-rot) & 31))) & 0xFFFFFFFF

    def f64(self):
        hi, lo = self.u32() >> 5, self.u32() >> 6
        return ((hi << 26) | lo) * 2.0**-53

    def bounded(self, bound):
        threshold = (2**32 - bound) % bound
        while True:
            r = self.u32()
            if r >= threshold:
                return r % bound


def _strat(i, n, xi, dtype):
    return _to_dtype(np.array([(i + xi) / n]), dtype)[0]


def ref_latin_hypercube(n, d, rng, jitter, dtype):
    g = PCG32(rng)
    out = np.empty((n, d), dtype=dtype)
    for j in range(d):
        col = [_strat(i, n, g.f64() if jitter else 0.5, dtype) for i in range(n)]
        for i in range(n - 1, 0, -1):
            k = g.bounded(i + 1)
            col[i], col[k] = col[k], col[i]
        out[:, j] = col
    return out


@pytest.mark.parametrize("jitter", [True, False])
@pytest.mark.parametrize("n,d", [(1, 1), (2, 3), (257, 2), (600, 5)])
def test_latin_hypercube_matches_the_one_draw_at_a_time_reference(n, d, jitter):
    for dtype in (np.float64, np.float32):
        ours = mcwarp.latin_hypercube(n, d, jitter=jitter, rng=5, dtype=dtype)
        np.testing.assert_array_equal(ours, ref_latin_hypercube(n, d, 5, jitter, dtype))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_latin_hypercube_column_path_equals_the_strided_path(dtype, monkeypatch):
    """Large sets go column by column (d calls of the C generator on one state); the
    result is the same array, C-contiguous, as one strided call."""
    n, d = 3001, 7
    monkeypatch.setattr(_ps, "_LHS_STRIDED_BYTES", 0)
    cols = mcwarp.latin_hypercube(n, d, rng=9, dtype=dtype)
    monkeypatch.setattr(_ps, "_LHS_STRIDED_BYTES", 1 << 62)
    strided = mcwarp.latin_hypercube(n, d, rng=9, dtype=dtype)
    assert cols.flags["C_CONTIGUOUS"] and cols.shape == (n, d) and cols.dtype == dtype
    np.testing.assert_array_equal(cols, strided)
    np.testing.assert_array_equal(cols[:40], ref_latin_hypercube(n, d, 9, True, dtype)[:40])


@pytest.mark.parametrize("jitter", [True, False])
def test_stratified_and_jittered_match_the_reference(jitter):
    for dtype in (np.float64, np.float32):
        for n in (1, 255, 256, 257, 700):
            g = PCG32(3)
            ref = [_strat(i, n, g.f64() if jitter else 0.5, dtype) for i in range(n)]
            np.testing.assert_array_equal(mcwarp.stratified_1d(n, jitter=jitter, rng=3, dtype=dtype)[:, 0], ref)
        for nx, ny in ((1, 1), (3, 5), (300, 2)):
            g = PCG32(4)
            ref = []
            for i in range(nx * ny):
                xi0 = g.f64() if jitter else 0.5
                xi1 = g.f64() if jitter else 0.5
                ref.append((_strat(i % nx, nx, xi0, dtype), _strat(i // nx, ny, xi1, dtype)))
            ours = mcwarp.jittered_2d(nx, ny, jitter=jitter, rng=4, dtype=dtype)
            np.testing.assert_array_equal(ours, np.array(ref, dtype=dtype).reshape(-1, 2))


@pytest.mark.parametrize("bitgen", [np.random.PCG64, np.random.MT19937, np.random.Philox])
def test_seeding_shortcut_equals_generator_integers(bitgen):
    """pcg32_from_rng takes two 63-bit integers from rng; its PCG64 shortcut gives what
    Generator.integers gives, and leaves the generator in the same state."""
    for s in range(200):
        a, b = np.random.Generator(bitgen(s)), np.random.Generator(bitgen(s))
        assert _ps._two_u63(a) == b.integers(0, 2**63, size=2, dtype=np.uint64).tolist()
        assert a.integers(0, 2**64, dtype=np.uint64) == b.integers(0, 2**64, dtype=np.uint64)


def test_every_instruction_set_level_gives_the_same_bits():
    """The point-set kernels follow the library's level (mcwarp.set_isa); every level this
    CPU has returns the same arrays."""
    def sets():
        return [mcwarp.halton(3000, 9, rng=1, skip=5), mcwarp.halton(700, 4, scramble=False),
                mcwarp.sobol(4096, 9, rng=1), mcwarp.sobol(1024, 3, scramble=False, skip=7),
                mcwarp.latin_hypercube(3000, 3, rng=1), mcwarp.stratified_1d(5000, rng=1),
                mcwarp.jittered_2d(70, 30, rng=1), mcwarp.halton(999, 5, rng=2, dtype=np.float32)]
    levels = mcwarp.isa_levels()
    previous = mcwarp.isa()
    try:
        results = {}
        for level in levels:
            mcwarp.set_isa(level)
            results[level] = sets()
    finally:
        mcwarp.set_isa(previous)
    for level in levels[1:]:
        for a, b in zip(results[levels[0]], results[level]):
            assert np.all(np.isfinite(a))
            np.testing.assert_array_equal(a, b)
