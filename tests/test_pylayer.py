"""The Python layer over the batch kernels: its fast path, ``threads=`` and the GIL.

Every generated function (forward, pdf, inverse of each registry warp, and each
``MCW_FUNCTIONS`` function) has a fast path for the common call (a C-contiguous native
float32/float64 ndarray, no ``dtype``, ``threads`` None or 1) and a slow path for everything
else.  These tests check that both give the same bits and the same errors, that the fast
path is the one taken when it should be (a spy on the slow path), that ``threads=`` splits
give the same bits as one thread and the same errors, and that the C calls release the GIL.
Nothing here measures speed (``make bench`` does).
"""
import contextlib
import math
import os
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import mcwarp
from cases import CASES, DEFAULTS
from mcwarp import _core

DTYPES = [np.float32, np.float64]
LEADS = [(0,), (1,), (7,), (), (2, 3)]


def _first_case(warp):
    return next(c for c in CASES if c.warp is warp)


def _entries():
    """(id, function, dim of its points, params, maker of valid points)."""
    out = []
    for w in mcwarp.registry():
        case = _first_case(w)
        fns = [("forward", w.forward), ("pdf", w.pdf)] + ([("inverse", w.inverse)] if w.has_inverse else [])
        for kind, fn in fns:
            dim = w.dim_in if kind == "forward" else w.dim_out
            out.append((fn.__name__, fn, dim, case.params, kind, case))
    for f in mcwarp.functions():
        params = tuple(DEFAULTS[p.name][1] for p in f.params)
        out.append((f.name, f.function, f.dim_in, params, "function", None))
    return out


ENTRIES = _entries()
IDS = [e[0] for e in ENTRIES]


def _points(entry, lead, dtype, seed=0):
    """Valid points of shape lead (+ (dim,)) for an entry, in dtype."""
    name, fn, dim, params, kind, case = entry
    rng = np.random.default_rng(seed)
    if kind == "function":
        u = 0.05 + 0.9 * rng.random(lead + (2,))
        x = mcwarp.square_to_cosine_hemisphere(u) if dim == 3 else rng.random(lead + (dim,))
        return np.asarray(x, dtype)
    w = case.warp
    u = 0.05 + 0.9 * rng.random(lead if w.dim_in == 1 else lead + (w.dim_in,))
    u = np.asarray(u, dtype)  # a 0-d array for lead (), not a numpy scalar
    return u if kind == "forward" else case.forward(u)


def _as_arrays(params, dtype):
    """Vector parameters as ndarrays of dtype (the fast path takes them as they are)."""
    return tuple(v if np.ndim(v) == 0 else np.asarray(v, dtype) for v in params)


@contextlib.contextmanager
def slow_calls(fn):
    """Count the calls of fn's slow path while the block runs."""
    g = fn.__globals__
    real, calls = g["_slow"], []

    def spy(*args):
        calls.append(args)
        return real(*args)

    g["_slow"] = spy
    try:
        yield calls
    finally:
        g["_slow"] = real


def outcome(call):
    """('ok', array) or (exception type, message): two paths must agree on it."""
    try:
        return "ok", call()
    except (ValueError, TypeError) as e:
        return type(e), str(e)


def assert_same_outcome(a, b):
    assert a[0] == b[0], (a, b)
    if a[0] == "ok":
        assert a[1].dtype == b[1].dtype and a[1].shape == b[1].shape
        np.testing.assert_array_equal(a[1], b[1])
    else:
        assert a[1] == b[1]


def test_every_generated_function_is_covered():
    names = set(IDS)
    assert names == set(_core.exported_functions())
    assert all(hasattr(fn, "_source") and "_slow(" in fn._source for _, fn, *_ in ENTRIES)


@pytest.mark.parametrize("entry", ENTRIES, ids=IDS)
def test_fast_and_slow_paths_give_the_same_bits(entry):
    name, fn, dim, params, kind, case = entry
    for dtype in DTYPES:
        for lead in LEADS:
            x = _points(entry, lead, dtype)
            assert x.flags.c_contiguous and x.dtype == np.dtype(dtype)
            ref = fn(x, *params, threads=2)  # threads > 1 given: the slow path
            assert ref.dtype == np.dtype(dtype) and np.all(np.isfinite(ref))
            fn(x, *params)  # remembers tuple/float vector parameters (by identity)
            with slow_calls(fn) as calls:
                fast = fn(x, *params)
                fast_arrays = fn(x, *_as_arrays(params, dtype))
                # what users write for a vector: a list, or a float64 array with float32 points
                fast_lists = fn(x, *(np.asarray(v).tolist() if np.ndim(v) else v for v in params))
                fast_f64 = fn(x, *(np.asarray(v, np.float64) if np.ndim(v) else v for v in params))
            if x.ndim == 0:  # a 0-d array: the slow path, which returns shape (1,)
                assert len(calls) == 4 and ref.shape == (1,)
            else:
                assert not calls, f"{name}: the common call did not take the fast path"
                with slow_calls(fn) as calls:
                    one = fn(x, *params, threads=1)  # one thread asked for: still the fast path
                assert not calls, f"{name}: threads=1 did not take the fast path"
                np.testing.assert_array_equal(one, ref)
            for got in (fast, fast_arrays, fast_lists, fast_f64):
                assert got.dtype == ref.dtype and got.shape == ref.shape
                np.testing.assert_array_equal(got, ref)


@pytest.mark.parametrize("entry", ENTRIES, ids=IDS)
def test_unusual_inputs_take_the_slow_path_and_give_the_same_bits(entry):
    name, fn, dim, params, kind, case = entry
    for dtype in DTYPES:
        x = _points(entry, (7,), dtype, seed=1)
        ref = fn(x, *params, threads=2)
        assert np.all(np.isfinite(ref))
        strided = np.stack([x, x], axis=-1)[..., 0]
        swapped = x.astype(x.dtype.newbyteorder())
        assert not strided.flags.c_contiguous and swapped.dtype != x.dtype
        # parameters: 0-d arrays and non-contiguous vectors go to the slow path; lists and
        # vectors of another real dtype (float64 for float32 points) the fast path converts
        as_lists = [np.asarray(v).tolist() if np.ndim(v) else np.asarray(v) for v in params]
        def other_form(v):
            if np.ndim(v) == 0:
                return np.float64(v)  # a numpy float: the fast path takes it
            if dtype == np.float32:
                return np.asarray(v, np.float64)
            return np.repeat(np.asarray(v, np.float64), 2)[::2].reshape(np.shape(v))

        other = [other_form(v) for v in params]
        with slow_calls(fn) as calls:
            for y, kw in ((strided, {}), (swapped, {}), (x.tolist(), {"dtype": dtype})):
                got = fn(y, *params, **kw)
                assert got.dtype == ref.dtype
                np.testing.assert_array_equal(got, ref)
            expected = 3
            if params:
                np.testing.assert_array_equal(fn(x, *as_lists), ref)
                np.testing.assert_array_equal(fn(x, *other), ref)
                scalars = any(np.ndim(v) == 0 for v in params)
                vectors = any(np.ndim(v) for v in params)
                expected += scalars + (vectors and dtype == np.float64)
        assert len(calls) == expected
    # integer points become float64 on either path
    xi = np.random.default_rng(2).integers(0, 2, _points(entry, (7,), np.float64).shape)
    with slow_calls(fn) as calls:
        got = outcome(lambda: fn(xi, *params))
    assert calls
    assert_same_outcome(got, outcome(lambda: fn(xi.astype(np.float64), *params)))
    if kind == "forward":
        assert got[0] == "ok" and got[1].dtype == np.float64 and np.all(np.isfinite(got[1]))


@pytest.mark.parametrize("entry", ENTRIES, ids=IDS)
def test_fast_path_errors_are_the_slow_paths(entry):
    """Bad points and bad parameters found by C on the fast path give the slow path's
    messages (the fast path only reports the C status)."""
    name, fn, dim, params, kind, case = entry
    for dtype in DTYPES:
        x = _points(entry, (5,), dtype)
        bad = x.copy()
        flat = bad.reshape(-1)
        flat[-1] = 1.5 if kind == "forward" else np.nan
        fast, slow = outcome(lambda: fn(bad, *params)), outcome(lambda: fn(bad, *params, threads=2))
        assert fast[0] is ValueError, fast
        assert_same_outcome(fast, slow)
        for i, v in enumerate(params):
            ps = list(params)
            ps[i] = math.nan if np.ndim(v) == 0 else np.full(np.shape(v), np.nan, dtype)
            assert_same_outcome(outcome(lambda: fn(x, *ps)), outcome(lambda: fn(x, *ps, threads=2)))
            assert outcome(lambda: fn(x, *ps))[0] is ValueError, (name, i)


def test_fast_path_sees_a_parameter_array_changed_in_place():
    """Arrays are mutable: the fast path converts them on every call (only floats and tuples,
    which cannot change, are remembered)."""
    u = np.random.default_rng(0).random((6, 2))
    axis = np.array([0.0, 0.0, 1.0])
    a = mcwarp.square_to_phong_lobe_axis(u, 10.0, axis)
    axis[:] = (1.0, 0.0, 0.0)
    b = mcwarp.square_to_phong_lobe_axis(u, 10.0, axis)
    np.testing.assert_array_equal(a, mcwarp.square_to_phong_lobe_axis(u, 10.0, (0.0, 0.0, 1.0)))
    np.testing.assert_array_equal(b, mcwarp.square_to_phong_lobe_axis(u, 10.0, (1.0, 0.0, 0.0)))
    assert not np.array_equal(a, b)
    # equal tuples with different bits (-0.0) are different keys: each is converted itself
    for t in ((-0.0, 0.0, -1.0), (0.0, 0.0, -1.0)):
        np.testing.assert_array_equal(mcwarp.square_to_phong_lobe_axis(u, 10.0, t),
                                      mcwarp.square_to_phong_lobe_axis(u, 10.0, list(t), threads=2))


@pytest.mark.parametrize("entry", ENTRIES, ids=IDS)
def test_threads_give_the_same_bits_as_one_thread(entry):
    name, fn, dim, params, kind, case = entry
    with _core._chunking(min_chunk=1, auto_min=4, auto_seconds=0.0):
        for dtype in DTYPES:
            for lead in [(1000,), (37,), (2,), (1,), (0,), (3, 5)]:  # chunks across blocks of 128
                x = _points(entry, lead, dtype, seed=3)
                ref = fn(x, *params, threads=1)
                assert np.all(np.isfinite(ref))
                for threads in (2, 3, 5, 0, "auto", 64, None):
                    np.testing.assert_array_equal(fn(x, *params, threads=threads), ref)
                out = np.empty_like(ref)
                assert fn(x, *params, threads=4, out=out) is out
                np.testing.assert_array_equal(out, ref)


def test_threads_split_the_batch_into_contiguous_pieces(monkeypatch):
    seen = []
    real = _core._run_pieces

    def spy(kernel, threads, n, *rest):
        seen.append((threads, n))
        return real(kernel, threads, n, *rest)

    monkeypatch.setattr(_core, "_run_pieces", spy)
    u = np.random.default_rng(4).random((40, 2))
    cores = _core._cpu_count()
    with _core._chunking(min_chunk=1, auto_min=8, auto_seconds=0.0):
        mcwarp.square_to_cosine_hemisphere(u, threads=3)
        assert seen == [(3, 40)]
        mcwarp.square_to_cosine_hemisphere(u[:7])  # None, below auto_min: one thread
        mcwarp.square_to_cosine_hemisphere(u, threads=1)
        assert seen == [(3, 40)]
        # None from auto_min: the first point times the kernel, the rest goes to every core
        mcwarp.square_to_cosine_hemisphere(u)
        mcwarp.square_to_cosine_hemisphere(u, out=np.empty((40, 3)))  # the slow path too
        assert seen[1:] == ([(cores, 39)] * 2 if cores > 1 else [])
    with _core._chunking(min_chunk=1, auto_min=8, auto_seconds=1e9):
        seen.clear()  # the rest would not take auto_seconds: one thread
        np.testing.assert_array_equal(mcwarp.square_to_cosine_hemisphere(u),
                                      mcwarp.square_to_cosine_hemisphere(u, threads=1))
        assert seen == []
    with _core._chunking(min_chunk=16):  # no piece below min_chunk points
        mcwarp.square_to_cosine_hemisphere(u, threads=8)
        assert seen == [(2, 40)]


@pytest.mark.parametrize("n, threads, per", [(40, 3, 4), (7, 5, 4), (1000, 2, 1), (10, 2, 8), (5, 5, 2)])
def test_pieces_are_contiguous_and_cover_the_batch(n, threads, per):
    with _core._chunking(min_chunk=1, pieces_per_thread=per):
        b = _core._pieces(n, threads)
    assert b[0] == 0 and b[-1] == n and all(lo < hi for lo, hi in zip(b, b[1:]))
    assert len(b) - 1 == max(threads, min(threads * per, n))
    with _core._chunking(min_chunk=300):
        assert _core._pieces(1000, 2) == [0, 333, 666, 1000]


def test_thread_errors_are_one_threads():
    """Pieces' statuses combine into the error one call gives: bad points in the first
    and the last piece, a bad parameter (every piece reports it), counts over the batch."""
    u = np.random.default_rng(5).random((50, 2))
    u[-1, 1] = 2.0
    u[3, 0] = -1.0
    u[0, 1] = 1.5  # in the first point, which threads=None times alone
    with _core._chunking(min_chunk=1):
        msgs = set()
        for threads in (1, 2, 7, "auto", None):
            with _core._chunking(min_chunk=1, auto_min=8, auto_seconds=0.0):
                with pytest.raises(ValueError) as e:
                    mcwarp.square_to_phong_lobe(u, 10.0, threads=threads)
            msgs.add(str(e.value))
        assert msgs == {"square_to_phong_lobe: u must lie in [0, 1] (and not be NaN); 3 of 100 values do not"}
        for threads in (1, 4, None):
            with _core._chunking(min_chunk=1, auto_min=8, auto_seconds=0.0):
                with pytest.raises(ValueError, match=r"exponent must be finite and >= 0.*got -1.0"):
                    mcwarp.square_to_phong_lobe(u[:10], -1.0, threads=threads)


@pytest.mark.parametrize("bad", [-1, -5, 1.5, 2.0, "all", "", True, False, np.bool_(True), [2], 2 + 0j])
def test_bad_threads_is_a_value_error_naming_threads(bad):
    u = np.random.default_rng(6).random((4, 2))
    for call in (lambda: mcwarp.square_to_cosine_hemisphere(u, threads=bad),
                 lambda: mcwarp.ggx_d(mcwarp.square_to_cosine_hemisphere(u), 0.3, threads=bad),
                 lambda: mcwarp.square_to_phong_lobe_pdf(np.zeros((0, 3)), 1.0, threads=bad)):
        with pytest.raises(ValueError, match=r"threads must be None, 'auto' or an integer >= 0"):
            call()


def test_threads_accepts_numpy_integers():
    u = np.random.default_rng(7).random((9, 2))
    with _core._chunking(min_chunk=1):
        np.testing.assert_array_equal(mcwarp.square_to_uniform_sphere(u, threads=np.int64(2)),
                                      mcwarp.square_to_uniform_sphere(u))


def _partial(out):
    """Is out partly written: one end holds a result and the other end still NaN?"""
    first, last = out.flat[0], out.flat[-1]
    return math.isnan(first) != math.isnan(last)


def _gil_attempt(n, workers):
    """Start each worker's C call on n points in a thread of its own and poll, from this
    thread in Python code, until every call is seen in progress at once (its output partly
    written: the C call started writing and has not finished).  With the GIL held during
    a C call this thread could run no bytecode between a call's first and last store, so
    a partly written output could never be observed; two calls seen in progress together
    means two threads were inside C at the same time.  Returns (seen, outputs)."""
    outs, started, finished, threads = [], [], [], []
    for make in workers:
        u, call = make(n)
        out = call(u, None)
        out[...] = np.nan
        outs.append(out)
        ev, done = threading.Event(), threading.Event()
        started.append(ev)
        finished.append(done)

        def run(call=call, u=u, out=out, ev=ev, done=done):
            ev.set()
            call(u, out)
            done.set()

        threads.append(threading.Thread(target=run))
    for t in threads:
        t.start()
    for ev in started:
        ev.wait()
    seen = False
    while not all(d.is_set() for d in finished):
        if all(_partial(o) for o in outs) and not any(d.is_set() for d in finished):
            seen = True
            break
    for t in threads:
        t.join()
    return seen, outs


def _worker_phong(n):
    u = np.random.default_rng(8).random((n, 2)).astype(np.float32)
    return u, lambda u, out: (mcwarp.square_to_phong_lobe(u, 100.0, out=out, threads=1)
                              if out is not None else np.empty((len(u), 3), np.float32))


def _worker_phong_pdf(n):
    """As slow per point as the Phong map (both calls must last long enough to overlap)."""
    w = mcwarp.square_to_phong_lobe(np.random.default_rng(9).random((n, 2)).astype(np.float32), 1e3)
    return w, lambda w, out: (mcwarp.square_to_phong_lobe_pdf(w, 1e3, out=out, threads=1)
                              if out is not None else np.empty(len(w), np.float32))


@pytest.mark.parametrize("workers", [[_worker_phong], [_worker_phong, _worker_phong_pdf]],
                         ids=["main-thread-runs-during-C", "two-threads-inside-C"])
def test_the_gil_is_released_during_the_c_call(workers):
    """Deterministic in what it proves: it cannot pass with the GIL held.  On a busy
    machine a call may end before this thread is scheduled; then it retries with more
    points (up to 2^24), which only makes the window longer."""
    seen = False
    for n in [1 << 21, 1 << 22, 1 << 23, 1 << 24, 1 << 24, 1 << 24]:
        seen, outs = _gil_attempt(n, workers)
        # and the results are a serial run's, bit for bit
        for make, out in zip(workers, outs):
            u, call = make(n)
            ref = call(u, call(u, None))
            assert np.all(np.isfinite(ref))
            np.testing.assert_array_equal(out, ref)
        if seen:
            break
    assert seen, "no C call was ever seen in progress from Python: is the GIL held?"


def _worker_phong_gil_held(n):
    """The same kernel as _worker_phong, called through ctypes.PyDLL, which keeps the GIL."""
    import ctypes
    from mcwarp import _mcwarp
    kernel = ctypes.PyDLL(_mcwarp.__file__).mcw_square_to_phong_lobe_f32_n
    kernel.argtypes = [ctypes.c_size_t, ctypes.c_void_p, ctypes.c_float, ctypes.c_void_p]
    kernel.restype = ctypes.c_int
    u = np.random.default_rng(8).random((n, 2)).astype(np.float32)

    def call(u, out):
        if out is None:
            return np.empty((len(u), 3), np.float32)
        assert kernel(len(u), u.ctypes.data, 100.0, out.ctypes.data) == 0
        return out

    return u, call


def test_the_gil_test_fails_when_the_gil_is_held():
    """The control: the same kernel called with the GIL held is never seen in progress."""
    for n in [1 << 21, 1 << 22]:
        seen, (out,) = _gil_attempt(n, [_worker_phong_gil_held])
        assert not seen
        u, call = _worker_phong(n)
        np.testing.assert_array_equal(out, call(u, call(u, None)))


def test_concurrent_threaded_calls_match_serial_runs():
    """Several Python threads, each splitting its own batch over the shared pool."""
    from concurrent.futures import ThreadPoolExecutor
    rng = np.random.default_rng(10)
    inputs = [rng.random((5000 + 17 * i, 2)) for i in range(6)]
    serial = [mcwarp.square_to_phong_lobe(u, 50.0, threads=1) for u in inputs]
    with _core._chunking(min_chunk=64):
        with ThreadPoolExecutor(3) as ex:
            got = list(ex.map(lambda u: mcwarp.square_to_phong_lobe(u, 50.0, threads=4), inputs))
    for a, b in zip(got, serial):
        np.testing.assert_array_equal(a, b)


@pytest.mark.skipif(not hasattr(os, "fork"), reason="no fork")
def test_a_forked_child_makes_its_own_pool():
    """The parent's pool threads do not exist in a fork child: it must not wait on them."""
    code = textwrap.dedent("""
        import os, sys, numpy as np, mcwarp
        from mcwarp import _core
        u = np.random.default_rng(0).random((1000, 2))
        with _core._chunking(min_chunk=1):
            ref = mcwarp.square_to_uniform_sphere(u, threads=2)   # the parent's pool
            pid = os.fork()
            if pid == 0:
                ok = np.array_equal(mcwarp.square_to_uniform_sphere(u, threads=2), ref)
                os._exit(0 if ok else 3)
        _, status = os.waitpid(pid, 0)
        sys.exit(os.waitstatus_to_exitcode(status))
    """)
    proc = subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_equal_but_distinct_dtype_objects():
    """Arrays whose dtype equals float32/float64 without being numpy's canonical object
    (ctypes buffers, '<f4' on a little-endian machine) give the same result, typed with the
    canonical dtype (they take the fast path since the bench found them on the slow one)."""
    import ctypes
    for ctype, dt in ((ctypes.c_float, np.float32), (ctypes.c_double, np.float64)):
        buf = (ctype * 14)()
        x = np.ctypeslib.as_array(buf).reshape(7, 2)
        x[...] = np.random.default_rng(5).random((7, 2))
        got = mcwarp.square_to_cosine_hemisphere(x)
        want = mcwarp.square_to_cosine_hemisphere(np.array(x, dtype=dt))
        assert got.dtype is np.dtype(dt)
        assert np.isfinite(got).all() and got.tobytes() == want.tobytes()


def test_out_takes_the_fast_path_and_is_checked():
    """out= of the right dtype and shape is written in place on the fast path; a wrong,
    read-only or non-contiguous out goes to the slow path and its error."""
    fn = mcwarp.square_to_cosine_hemisphere
    u = np.random.default_rng(2).random((5, 2))
    out = np.empty((5, 3))
    with slow_calls(fn) as calls:
        got = fn(u, out=out)
    assert got is out and not calls and out.tobytes() == fn(u).tobytes()
    ro = np.empty((5, 3))
    ro.flags.writeable = False
    for bad, err in ((np.empty((5, 3), np.float32), TypeError), (np.empty((4, 3)), ValueError),
                     (ro, ValueError), (np.empty((5, 6))[:, ::2], ValueError)):
        with pytest.raises(err, match="out must"):
            fn(u, out=bad)
