"""Reentrancy and determinism of the Python API (issue 11, item 3).

* Many concurrent calls (a ``concurrent.futures.ThreadPoolExecutor``) of every registry
  warp's forward map, pdf and inverse and of every non-warp function, in both precisions,
  mixing ``threads=`` values (the calls then also share mcwarp's own pool), give the same
  bits as a serial run.
* The point sets: the same seed gives the same points in one process (repeated, and from
  several threads at once), in a fresh process (a subprocess), and whatever ``threads=``
  the warps applied to them use.

Related tests elsewhere: ``threads=`` of one call == one thread for every entry
(tests/test_pylayer.py::test_threads_give_the_same_bits_as_one_thread); concurrent C calls
(tests/c/test_threads.c); scalar inline == batch kernel, bit for bit (tests/c/test_core.c).
"""
import concurrent.futures
import hashlib
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import mcwarp
from cases import CASES, DEFAULTS

DTYPES = [np.float32, np.float64]
N = 3001  # not a multiple of the kernels' block of 128 points


def _calls():
    """(name, function, points, params) for every registry entry and function, both dtypes."""
    out = []
    rng = np.random.default_rng(20261215)
    for w in mcwarp.registry():
        case = next(c for c in CASES if c.warp is w)
        for dtype in DTYPES:
            u = rng.random((N,) if w.dim_in == 1 else (N, w.dim_in)).astype(dtype)
            x = case.forward(u)
            out.append((w.stem, w.forward, u, case.params))
            out.append((w.pdf.__name__, w.pdf, x, case.params))
            if w.has_inverse:
                out.append((w.inverse.__name__, w.inverse, x, case.params))
    for f in mcwarp.functions():
        params = tuple(DEFAULTS[p.name][1] for p in f.params)
        for dtype in DTYPES:
            u = 0.05 + 0.9 * rng.random((N, 2))
            x = mcwarp.square_to_cosine_hemisphere(u) if f.dim_in == 3 else rng.random((N, f.dim_in))
            out.append((f.name, f.function, x.astype(dtype), params))
    return out


CALLS = _calls()


def test_concurrent_calls_of_every_entry_equal_a_serial_run():
    ref = [fn(x, *params) for _, fn, x, params in CALLS]
    for r in ref:
        assert np.all(np.isfinite(r))
    # each task: one entry with one of several threads= values, in a shuffled order
    thread_values = (None, 1, 2, 3)
    tasks = [(i, t) for i in range(len(CALLS)) for t in thread_values]
    order = np.random.default_rng(1).permutation(len(tasks))

    def run(k):
        i, t = tasks[k]
        _, fn, x, params = CALLS[i]
        return i, t, fn(x, *params, threads=t)

    with concurrent.futures.ThreadPoolExecutor(max_workers=6) as pool:
        results = list(pool.map(run, order))
    assert len(results) == len(tasks)
    for i, t, got in results:
        name = CALLS[i][0]
        assert got.dtype == ref[i].dtype, name
        assert np.array_equal(got, ref[i]) and got.tobytes() == ref[i].tobytes(), \
            f"{name} ({ref[i].dtype}, threads={t}) differs from the serial run"


def _point_sets(seed):
    """Every point-set generator of mcwarp with one seed, as a dict name -> array."""
    return {
        "stratified_1d": mcwarp.stratified_1d(1000, rng=seed),
        "jittered_2d": mcwarp.jittered_2d(30, 17, rng=seed),
        "latin_hypercube": mcwarp.latin_hypercube(500, 5, rng=seed),
        # (points, candidates drawn)
        "sample_uniform_disk_rejection": mcwarp.sample_uniform_disk_rejection(700, rng=seed)[0],
        "rejection_candidates": np.array(mcwarp.sample_uniform_disk_rejection(700, rng=seed)[1]),
        "sobol": mcwarp.sobol(1024, 4, rng=seed),
        "halton": mcwarp.halton(1000, 3, rng=seed, dtype=np.float32),
        "cmj": mcwarp.cmj(400, rng=seed),
        "pmj02": mcwarp.pmj02(512, rng=seed),
    }


def _digest(sets):
    h = hashlib.sha256()
    for name in sorted(sets):
        a = np.ascontiguousarray(sets[name])
        assert a.size and np.all(np.isfinite(a)), name
        h.update(name.encode() + str(a.dtype).encode() + str(a.shape).encode() + a.tobytes())
    return h.hexdigest()


SEEDS = [0, 12345, 2**40 + 7]

# Run in a fresh interpreter: the digests of the point sets, and of a warp applied to them.
_CHILD = textwrap.dedent("""
    import sys
    sys.path.insert(0, {tests!r})
    import test_threads as t
    for seed in t.SEEDS:
        print(t._digest(t._point_sets(seed)), t._digest(t._warped(seed, threads={threads!r})))
""")


def _warped(seed, threads):
    """A few warps applied to a seeded Sobol set, with the given threads=."""
    u = mcwarp.sobol(65536, 2, rng=seed)  # > auto_min: threads=None may split
    return {"cos": mcwarp.square_to_cosine_hemisphere(u, threads=threads),
            "ggx": mcwarp.square_to_ggx_visible(u, 0.3, (0.6, 0.0, 0.8), threads=threads),
            "tri": mcwarp.square_to_spherical_triangle(u.astype(np.float32),
                                                       ((0.2, -0.1, 1.0), (1.5, 0.3, 0.7), (-0.4, 1.1, 0.9)),
                                                       threads=threads)}


def test_same_seed_same_point_sets_across_runs_threads_and_processes():
    here = {seed: _digest(_point_sets(seed)) for seed in SEEDS}
    assert len(set(here.values())) == len(SEEDS)  # different seeds do differ
    for seed in SEEDS:  # a second run in this process
        assert _digest(_point_sets(seed)) == here[seed]
    # from several threads at once
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        got = list(pool.map(lambda s: (s, _digest(_point_sets(s))), SEEDS * 4))
    for seed, d in got:
        assert d == here[seed]
    # the warps over them: the same bits for every threads=
    warped = {seed: _digest(_warped(seed, threads=1)) for seed in SEEDS}
    for threads in (2, 3, 0):
        for seed in SEEDS:
            assert _digest(_warped(seed, threads=threads)) == warped[seed], (seed, threads)
    # in fresh processes (with another threads=)
    tests = os.path.dirname(os.path.abspath(__file__))
    for threads in (1, 2):
        out = subprocess.run([sys.executable, "-c", _CHILD.format(tests=tests, threads=threads)],
                             capture_output=True, text=True, timeout=120, check=True).stdout.split()
        assert out == [d for seed in SEEDS for d in (here[seed], warped[seed])]


@pytest.mark.parametrize("dtype", DTYPES)
def test_generators_and_rng_objects_reproduce(dtype):
    # a numpy Generator with the same seed gives the same set as the integer seed
    a = mcwarp.sobol(256, 2, rng=np.random.default_rng(99), dtype=dtype)
    b = mcwarp.sobol(256, 2, rng=np.random.default_rng(99), dtype=dtype)
    c = mcwarp.sobol(256, 2, rng=np.random.default_rng(100), dtype=dtype)
    assert a.dtype == dtype and np.array_equal(a, b) and not np.array_equal(a, c)
