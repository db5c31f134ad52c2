"""Stratified point sets and the rejection disk sampler, over the C generators.

They follow ``scipy.stats.qmc`` habits: ``rng`` is a ``numpy.random.Generator``, a
seed, or None (fresh entropy), passed through ``numpy.random.default_rng``; results
are ``(n, d)`` arrays in [0, 1).  The jitter itself is drawn in C from a PCG32 stream
seeded by two 63-bit integers taken from ``rng``, so the same ``rng`` state gives the
same points in every precision (float32 and float64 sets agree to rounding).
"""
from __future__ import annotations

import functools
import warnings

import numpy as np

from ._core import _TAGS, index
from ._mcwarp import ffi, lib


#: Up to this size the Latin hypercube is shuffled in place in the (n, d) array (it stays
#: in cache); above it, column by column (see latin_hypercube).
_LHS_STRIDED_BYTES = 1 << 21


def _dtype(dtype, fname):
    dt = np.dtype(dtype)
    if dt not in _TAGS:
        raise TypeError(f"{fname}: dtype must be float32 or float64, got {dt}")
    return dt, _TAGS[dt][0], _TAGS[dt][1]


def _generator(rng):
    return rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)


def _two_u63(gen):
    """``gen.integers(0, 2**63, size=2, dtype=np.uint64)`` as two ints.  For numpy's default
    bit generator, PCG64, that is the top 63 bits of two raw 64-bit draws (Lemire's bounded
    method with a power-of-two range never rejects), which ``random_raw`` gives 4 us faster;
    tests/test_pointsets_reference.py checks that both agree, generator state included."""
    bg = gen.bit_generator
    if type(bg) is np.random.PCG64:
        return (bg.random_raw(2) >> np.uint64(1)).tolist()
    return gen.integers(0, 2**63, size=2, dtype=np.uint64).tolist()


@functools.lru_cache(maxsize=256)
def _seed_pair(seed):
    """The two draws of ``default_rng(seed)`` for an int seed: a pure function of the seed,
    remembered (building a Generator costs some 13 us, more than a 1,000-point set)."""
    return tuple(_two_u63(np.random.default_rng(seed)))


def pcg32_from_rng(rng):
    """A C ``mcw_pcg32`` state seeded from ``rng`` (Generator, seed or None)."""
    if type(rng) is int and rng >= 0:
        seed, stream = _seed_pair(rng)
    else:
        seed, stream = _two_u63(_generator(rng))
    state = ffi.new("mcw_pcg32 *")
    lib.mcw_pcg32_init(state, seed, stream)
    return state


def _call(fname, c, ctype, out, *args):
    status = c(*args, ffi.from_buffer(ctype + "[]", out, require_writable=True))
    if status != lib.MCW_OK:
        raise ValueError(f"{fname}: C generator returned status {status}")
    return out


def stratified_1d(n, *, jitter=True, rng=None, dtype=np.float64):
    """Stratified samples of [0, 1): one point in each of ``n`` equal strata.

    Point i is ``(i + xi_i) / n`` with ``xi_i`` uniform in [0, 1) (``jitter=True``) or
    0.5 (the stratum centres).  Returns an ``(n, 1)`` array in [0, 1 - ulp], in stratum
    order.  C: ``mcw_stratified_1d_f32`` / ``_f64`` (per point, ``mcwarp/pointsets.h``)
    and ``mcw_stratified_1d_f32_n`` / ``_f64_n``.
    """
    n = index(n, "n", "stratified_1d")
    dt, tag, ctype = _dtype(dtype, "stratified_1d")
    out = np.empty((n, 1), dtype=dt)
    return _call("stratified_1d", getattr(lib, f"mcw_stratified_1d_{tag}_n"), ctype, out,
                 n, pcg32_from_rng(rng), int(bool(jitter)))


def jittered_2d(nx, ny, *, jitter=True, rng=None, dtype=np.float64):
    """Jittered grid on [0, 1)^2: one point in each cell of an ``nx`` x ``ny`` grid.

    Row-major: point i is in cell column ``i % nx``, row ``i // nx``.  With
    ``jitter=False`` the points are the cell centres.  Returns ``(nx * ny, 2)``.
    C: ``mcw_jittered_2d_f32`` / ``_f64`` and ``mcw_jittered_2d_f32_n`` / ``_f64_n``.
    Feed it to a warp: ``mcwarp.square_to_cosine_hemisphere(mcwarp.jittered_2d(16, 16))``.
    """
    nx = index(nx, "nx", "jittered_2d")
    ny = index(ny, "ny", "jittered_2d")
    dt, tag, ctype = _dtype(dtype, "jittered_2d")
    out = np.empty((nx * ny, 2), dtype=dt)
    return _call("jittered_2d", getattr(lib, f"mcw_jittered_2d_{tag}_n"), ctype, out,
                 nx, ny, pcg32_from_rng(rng), int(bool(jitter)))


def latin_hypercube(n, d, *, jitter=True, rng=None, dtype=np.float64):
    """Latin hypercube sample of ``n`` points in [0, 1)^d (McKay, Beckman & Conover 1979).

    Each coordinate, projected on its axis, has exactly one point in each of ``n`` equal
    strata; the strata are matched across dimensions by independent random
    permutations.  ``jitter=False`` puts points at stratum centres (scipy's
    ``LatinHypercube(scramble=False)``).  Returns ``(n, d)``.  ``n`` < 2^32.
    C: ``mcw_latin_hypercube_f32_n`` / ``_f64_n``.
    """
    n = index(n, "n", "latin_hypercube")
    d = index(d, "d", "latin_hypercube", minimum=1)
    if n >= 2**32:
        raise ValueError(f"latin_hypercube: n must be < 2**32, got {n}")
    dt, tag, ctype = _dtype(dtype, "latin_hypercube")
    c = getattr(lib, f"mcw_latin_hypercube_{tag}_n")
    state, jit = pcg32_from_rng(rng), int(bool(jitter))
    if d == 1 or n * d * dt.itemsize <= _LHS_STRIDED_BYTES:
        return _call("latin_hypercube", c, ctype, np.empty((n, d), dtype=dt), n, d, state, jit)
    # A large set column by column: the C generator draws and shuffles one column after
    # the other from one generator, so d calls with d = 1 on the same state give the same
    # columns, each shuffled in contiguous memory (a shuffle of a column strided across a
    # large array misses the cache on nearly every swap); then one transposing copy.
    cols = np.empty((d, n), dtype=dt)
    for j in range(d):
        _call("latin_hypercube", c, ctype, cols[j], n, 1, state, jit)
    return np.ascontiguousarray(cols.T)


def sample_uniform_disk_rejection(n, *, rng=None, dtype=np.float64):
    """Uniform points on the unit disk by rejection from [-1, 1]^2 (the lecture's first method).

    The baseline the warps beat: it needs on average 4/pi = 1.27 candidates (2.55 random
    numbers) per point, a variable count, so it cannot be stratified or inverted.  The
    density is ``square_to_uniform_disk_pdf`` (1/pi per unit area).  Returns
    ``(points, candidates)``: an ``(n, 2)`` array and the total number of candidates
    drawn.  C: ``mcw_sample_uniform_disk_rejection_f32`` / ``_f64`` (``mcwarp/disk.h``)
    and ``_f32_n`` / ``_f64_n``.
    """
    n = index(n, "n", "sample_uniform_disk_rejection")
    dt, tag, ctype = _dtype(dtype, "sample_uniform_disk_rejection")
    out = np.empty((n, 2), dtype=dt)
    count = ffi.new("uint64_t *")
    c = getattr(lib, f"mcw_sample_uniform_disk_rejection_{tag}_n")
    status = c(n, pcg32_from_rng(rng),
               ffi.cast(ctype + " *", ffi.from_buffer(out, require_writable=True)), count)
    if status != lib.MCW_OK:
        raise ValueError(f"sample_uniform_disk_rejection: C generator returned status {status}")
    return out, int(count[0])


def _qmc(kind, n, d, scramble, rng, skip, dtype, max_dims):
    fname = kind
    n = index(n, "n", fname)
    d = index(d, "d", fname, minimum=1)
    skip = index(skip, "skip", fname)
    if d > max_dims:
        raise ValueError(f"{fname}: d must be <= {max_dims}, got {d}")
    if kind == "sobol" and skip + n > 2**32:
        raise ValueError(f"{fname}: skip + n must be <= 2**32, got {skip + n}")
    dt, tag, ctype = _dtype(dtype, fname)
    seed = int(_generator(rng).integers(0, 2**32, dtype=np.uint64)) if scramble else 0
    out = np.empty((n, d), dtype=dt)
    return _call(fname, getattr(lib, f"mcw_{kind}_{tag}_n"), ctype, out, n, d, skip, seed,
                 int(bool(scramble)))


def sobol(n, d, *, scramble=True, rng=None, skip=0, dtype=np.float64):
    """Points ``skip .. skip + n - 1`` of the d-dimensional Sobol sequence, ``(n, d)`` in [0, 1).

    Joe & Kuo's direction numbers (``new-joe-kuo-6.21201``), natural order (point i is
    the XOR of the direction numbers of i's set bits; scipy's ``qmc.Sobol`` uses Gray-code
    order, so its point i is this point ``i ^ (i >> 1)``), d <= 64.  With
    ``scramble=True`` (the default) the points are Owen-scrambled by hashing (Burley
    2020): the scramble seed is drawn from ``rng`` (a Generator, a seed, or None), and
    point i of a seed is a pure function of (i, seed), so ``sobol(n, d, rng=s, skip=k)``
    equals rows ``k:`` of ``sobol(n + k, d, rng=s)``.  Use n a power of two, and skip a
    multiple of it, to keep the net property; other n warn (a ``UserWarning``, as
    ``scipy.stats.qmc.Sobol`` does).  C: ``mcw_sobol_f32`` / ``_f64``
    (``mcwarp/sobol.h``) and ``mcw_sobol_f32_n`` / ``_f64_n``.
    """
    count = index(n, "n", "sobol")
    if count & (count - 1):
        warnings.warn(f"sobol: n = {count} is not a power of 2, so the points lose the balance "
                      "(net) properties that make Sobol' points better than random ones",
                      UserWarning, stacklevel=2)
    return _qmc("sobol", n, d, scramble, rng, skip, dtype, int(lib.MCW_SOBOL_DIMENSIONS))


def halton(n, d, *, scramble=True, rng=None, skip=0, dtype=np.float64):
    """Points ``skip .. skip + n - 1`` of the d-dimensional Halton sequence, ``(n, d)`` in [0, 1).

    Coordinate j is the radical inverse of i in the j-th prime (2, 3, 5, ...), d <= 64;
    point 0 is the origin unless scrambled.  ``scramble=True`` applies a nested random
    digit scramble (each digit shifted by a hash of the seed, the dimension and the
    lower digits, down to double precision), seeded from ``rng``; counter-based like
    :func:`sobol`.  C: ``mcw_halton_f32`` / ``_f64`` (``mcwarp/halton.h``) and
    ``mcw_halton_f32_n`` / ``_f64_n``.
    """
    return _qmc("halton", n, d, scramble, rng, skip, dtype, int(lib.MCW_HALTON_DIMENSIONS))
