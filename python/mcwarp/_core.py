"""The wrapper factory: one numpy function per batch entry of the C registry.

Nothing here lists warps.  The compiled library describes itself
(``mcw_registry_get``), and :func:`_make_warp` turns each entry into three Python
functions (forward map, pdf, inverse) with generated docstrings.  All array work
happens in the C batch kernels; this layer only checks arguments, allocates the
output and maps status codes to exceptions.
"""
from __future__ import annotations

import concurrent.futures
import contextlib
import dataclasses
import inspect
import math
import numbers
import operator
import os
import textwrap
import threading
import types
from time import perf_counter as _perf_counter

import numpy as np

from ._mcwarp import ffi, lib

_TAGS = {np.dtype(np.float32): ("f32", "float"), np.dtype(np.float64): ("f64", "double")}
_MEASURES = {"length": "per unit length", "area": "per unit area", "solid_angle": "per unit solid angle"}
_DOMAINS = {
    "interval": "the unit interval [0, 1]",
    "symmetric_interval": "the interval [-1, 1]",
    "half_line": "[0, x_max] (the half-line [0, inf) when untruncated)",
    "line": "the real line",
    "square": "the unit square [0, 1]^2",
    "symmetric_square": "the square [-1, 1]^2",
    "plane": "the plane",
    "disk": "the unit disk",
    "triangle": "the reference triangle b0, b1 >= 0, b0 + b1 <= 1 (barycentric coordinates)",
    "triangle_3d": "the triangle with the given vertices",
    "sphere": "the unit sphere",
    "hemisphere": "the upper unit hemisphere z > 0",
}


def _string(p):
    return ffi.string(p).decode() if p != ffi.NULL else None


_NO_DEFAULT = inspect.Parameter.empty


@dataclasses.dataclass(frozen=True)
class Param:
    """A shape parameter as the C registry describes it (``MCW_PARAMS``).

    ``shape`` is what Python takes: ``()`` for a scalar, ``(3,)`` for a vector, ``(3, 3)``
    for three points; ``scalar_ok`` says one number may stand for every component (a
    roughness ``alpha`` of 0.3 is ``(0.3, 0.3)``); ``default`` the value used when a caller
    omits it (or ``inspect.Parameter.empty`` when it is required)."""

    id: int
    name: str
    size: int
    range: str
    shape: tuple = ()
    default: object = _NO_DEFAULT
    scalar_ok: bool = False


def _read_params():
    out = {}
    for i in range(lib.mcw_param_count()):
        p = lib.mcw_param_get(i)
        text = _string(p.shape) or ""
        scalar_ok = text.endswith("*")
        text = text.rstrip("*")
        shape = tuple(int(k) for k in text.split("x")) if text else ()
        dflt = _string(p.default_value) or ""
        default = float(dflt) if dflt else _NO_DEFAULT
        assert math.prod(shape) == p.size, "registry parameter shape and size disagree"
        out[_string(p.name)] = Param(p.id, _string(p.name), p.size, _string(p.range), shape, default,
                                     scalar_ok)
    return out


PARAMS = _read_params()


@dataclasses.dataclass(frozen=True)
class Warp:
    """One registry entry: the warp's names, dimensions, parameters and functions.

    ``forward``, ``pdf`` and ``inverse`` are the numpy functions exported as
    ``mcwarp.<stem>``, ``mcwarp.<stem>_pdf`` and ``mcwarp.<inverse_name>``.
    """

    stem: str
    pdf_name: str
    inverse_name: str | None
    module: str
    measure: str
    domain: str
    doc: str
    ref: str
    dim_in: int
    dim_out: int
    params: tuple
    forward: object = None
    pdf: object = None
    inverse: object = None

    @property
    def has_inverse(self):
        return self.inverse_name is not None


def as_real_array(x, name, fname, dtype=None):
    """``x`` as a C-contiguous float32/float64 array (float32 stays float32).

    Integers and bools become float64, float16 becomes float32 and byte-swapped
    float32/float64 (``'>f8'`` on a little-endian machine) the native type; anything else
    (complex, object, strings, long double) is refused with a TypeError naming the
    argument, rather than converted with a silent loss.
    """
    arr, dt = real_dtype(x, name, fname, dtype)
    return np.ascontiguousarray(arr, dtype=dt)


def real_dtype(x, name, fname, dtype=None):
    """``np.asarray(x)`` (no copy of an ndarray) and the dtype as_real_array converts it
    to, so that shapes can be checked before a copy is made."""
    if dtype is not None:
        try:
            dt = np.dtype(dtype)
        except TypeError:  # not a dtype at all ('bogus'): name the argument (found by fuzzing)
            raise TypeError(f"{fname}: dtype must be float32 or float64, got {dtype!r}") from None
        if dt not in _TAGS:
            raise TypeError(f"{fname}: dtype must be float32 or float64, got {dt}")
    arr = np.asarray(x)
    if dtype is None:
        kind = arr.dtype.kind
        native = arr.dtype.newbyteorder("=") if kind == "f" else arr.dtype
        if native in _TAGS:
            dt = native  # float32/float64 of either byte order: converted without loss
        elif kind in "biu":
            dt = np.dtype(np.float64)
        elif arr.dtype == np.float16:
            dt = np.dtype(np.float32)
        else:
            raise TypeError(
                f"{fname}: {name} must be a float32 or float64 array (or integers), "
                f"got dtype {arr.dtype}"
            )
    elif arr.dtype.kind not in "biuf":
        raise TypeError(f"{fname}: {name} must be real numbers, got dtype {arr.dtype}")
    return arr, dt


def check_out(out, shape, dtype, fname):
    """Validate a caller-supplied ``out=`` array, or allocate one."""
    if out is None:
        return np.empty(shape, dtype=dtype)
    if not isinstance(out, np.ndarray):
        raise TypeError(f"{fname}: out must be a numpy array, got {type(out).__name__}")
    if out.dtype != dtype:
        raise TypeError(f"{fname}: out must have dtype {dtype}, got {out.dtype}")
    if out.shape != tuple(shape):
        raise ValueError(f"{fname}: out must have shape {tuple(shape)}, got {out.shape}")
    if not (out.flags.c_contiguous and out.flags.writeable):
        raise ValueError(f"{fname}: out must be C-contiguous and writeable")
    return out


def _check_overlap(res, a, out, fname):
    """out= may be the input array itself (in place: the kernels read each block of points
    before they write its results), but no other array that shares memory with it."""
    if out is None or not np.may_share_memory(res, a):
        return
    same = (res.shape == a.shape and res.strides == a.strides
            and res.__array_interface__["data"][0] == a.__array_interface__["data"][0])
    if not same:
        raise ValueError(f"{fname}: out overlaps the input; it may be the input itself "
                         f"(same shape, in place) or memory of its own")


def _param_value(param, value, fname, dtype, ctype):
    """A C argument for one shape parameter, plus the object that keeps it alive."""
    if param.size == 1:
        real = isinstance(value, numbers.Real) or (
            isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf")
        if not real or isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{fname}: {param.name} must be a real number ({param.range}), "
                            f"got {type(value).__name__}")
        return float(value), None
    try:
        arr = np.asarray(value)
    except ValueError:  # a ragged list
        raise ValueError(f"{fname}: {param.name} must have shape {param.shape}, "
                         f"got a ragged sequence") from None
    if arr.dtype.kind not in "iuf" or isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{fname}: {param.name} must be {param.size} real numbers, got dtype {arr.dtype}")
    if param.scalar_ok and arr.shape == ():
        arr = np.full(param.shape, arr)
    if arr.shape != param.shape:
        what = f"one number or shape {param.shape}" if param.scalar_ok else f"shape {param.shape}"
        raise ValueError(f"{fname}: {param.name} must have {what}, got {arr.shape}")
    arr = np.ascontiguousarray(arr, dtype=dtype).ravel()
    return ffi.cast(ctype + " *", ffi.from_buffer(arr)), arr


def raise_status(status, fname, params=(), values=(), bad_input=None):
    """Map an mcw_status to the Python exception a user should see."""
    if status == lib.MCW_OK:
        return
    if status <= lib.MCW_ERR_PARAM:
        pid = lib.MCW_ERR_PARAM - status
        for p, v in zip(params, values):
            if p.id == pid:
                raise ValueError(f"{fname}: {p.name} must be {p.range}, got {v!r}")
        raise ValueError(f"{fname}: parameter #{pid} out of range")
    if status == lib.MCW_ERR_INPUT and bad_input is not None:
        raise ValueError(f"{fname}: {bad_input()}")
    if status == lib.MCW_ERR_SIZE:
        raise ValueError(f"{fname}: array too large")
    raise RuntimeError(f"{fname}: C kernel returned status {status}")


def _bad_u(u):
    bad = ~((u >= 0) & (u <= 1))
    n = int(np.count_nonzero(bad))
    return f"u must lie in [0, 1] (and not be NaN); {n} of {u.size} values do not"


def _bad_x(name):
    def message(x):
        n = int(np.count_nonzero(~np.isfinite(x)))
        return f"{name} must be finite; {n} of {x.size} values are not"

    return message


#: The tolerance on | |w|^2 - 1 | of the direction arguments of pdfs and inverses (2^-10,
#: from the C library: mcw_unit_tolerance).
UNIT_TOLERANCE = float(lib.mcw_unit_tolerance())

#: Domains whose points are directions (unit vectors): their pdfs and inverses check |w|.
DIRECTION_DOMAINS = ("sphere", "hemisphere")


def _bad_dir(name):
    """The message for direction points that are not finite or not unit vectors."""
    finite_message = _bad_x(name)

    def message(x):
        x = np.asarray(x)
        if not np.all(np.isfinite(x)):
            return finite_message(x)
        # |w|^2 in the points' own precision, summed as the C check sums it
        with np.errstate(over="ignore", invalid="ignore"):  # |w|^2 may overflow: not unit
            sq = (x[..., 0] * x[..., 0] + x[..., 1] * x[..., 1]) + x[..., 2] * x[..., 2]
        off = ~(np.abs(sq - 1) <= UNIT_TOLERANCE)
        count = int(np.count_nonzero(off))
        head = (f"{name} must be unit vectors (| |{name}|^2 - 1 | <= 2^-10, "
                f"mcwarp.UNIT_TOLERANCE); normalise it first")
        if count == 0:  # (rounding at the boundary): only the C check saw it
            return head
        where = tuple(int(i) for i in np.argwhere(off)[0])
        row = x[where]
        with np.errstate(over="ignore"):  # a huge row's norm is inf
            norm = float(np.sqrt(np.sum(row.astype(np.float64) ** 2)))
        return (f"{head}: {name}[{', '.join(map(str, where))}] = {row.tolist()} has norm "
                f"{norm:.9g}; "
                f"{count} of {sq.size} points are not unit")

    return message


def _make_function(warp, kind):
    """The numpy function for one of a warp's three batch entries.

    The function is generated as Python source with the warp's own parameter list
    (``def square_to_phong_lobe(u, exponent, *, out=None, dtype=None)``), so that
    ``inspect.signature``, ``help()`` and editors see the parameters, keywords work, and
    Python's own argument handling reports a missing or unexpected one."""
    if kind == "forward":
        cname, pyname, dim_a, dim_b = warp.stem, warp.stem, warp.dim_in, warp.dim_out
        argname, bad = "u", _bad_u
    elif kind == "pdf":
        cname, pyname, dim_a, dim_b = warp.pdf_name, warp.pdf_name, warp.dim_out, 1
        argname, bad = _point_name(warp), None
    else:
        cname, pyname, dim_a, dim_b = warp.inverse_name, warp.inverse_name, warp.dim_out, warp.dim_in
        argname, bad = _point_name(warp), None
    if kind != "forward" and warp.domain in DIRECTION_DOMAINS:
        bad = _bad_dir(argname)
    function = _numpy_function(cname, argname, dim_a, dim_b, warp.params, bad)
    function.__doc__ = _docstring(warp, kind, pyname, argname, dim_a, dim_b)
    function.warp = warp
    return function


def _count_cpus():
    count = getattr(os, "process_cpu_count", None)
    if count is not None:
        n = count()
    elif hasattr(os, "sched_getaffinity"):
        n = len(os.sched_getaffinity(0))
    else:
        n = os.cpu_count()
    return max(1, n or 1)


_CPUS = None


def _cpu_count():
    """The CPUs this process may run on (its affinity mask where the OS has one), read
    once (a system call: not on every batch)."""
    global _CPUS
    if _CPUS is None:
        _CPUS = _count_cpus()
    return _CPUS


#: Private knobs of ``threads=``: ``min_chunk``, the fewest points one piece gets (a split
#: into smaller pieces costs more than it saves); ``pieces_per_thread``, how many pieces a
#: batch is cut into per thread (1: one static piece each); for ``threads=None``:
#: ``auto_min``, the fewest points for which threads are considered at all, and
#: ``auto_seconds``, the one-thread time of the rest of the batch (estimated from the first
#: ``min_chunk`` points) from which it is split over every core.  Tests lower them
#: (``_chunking``) so that splits of a few points are exercised; the values are measured
#: (README, "Python": on the 2-core VM of the measurements a split pays from ~1 ms of work:
#: handing a piece to a sleeping pool worker costs ~0.05-0.1 ms there).
_TUNING = types.SimpleNamespace(min_chunk=16384, pieces_per_thread=4, auto_min=65536,
                                auto_seconds=1e-3)


@contextlib.contextmanager
def _chunking(**knobs):
    """Temporarily change the knobs of ``_TUNING`` (tests and benchmarks):
    ``with _chunking(min_chunk=1): ...``."""
    old = vars(_TUNING).copy()
    unknown = set(knobs) - set(old)
    if unknown:
        raise TypeError(f"_chunking: no knob {sorted(unknown)}")
    vars(_TUNING).update(knobs)
    try:
        yield _TUNING
    finally:
        vars(_TUNING).update(old)


_POOL = None
_POOL_LOCK = threading.Lock()


def _pool():
    """The module's thread pool, created at first use with one worker per CPU."""
    global _POOL
    pool = _POOL
    if pool is None:
        with _POOL_LOCK:
            if _POOL is None:
                _POOL = concurrent.futures.ThreadPoolExecutor(max_workers=_cpu_count(),
                                                              thread_name_prefix="mcwarp")
            pool = _POOL
    return pool


def _forget_pool():
    # a forked child has none of its parent's threads: it makes a pool of its own
    global _POOL, _POOL_LOCK, _CPUS
    _POOL, _POOL_LOCK, _CPUS = None, threading.Lock(), None


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pool)


def _threads_arg(threads, fname):
    """``threads=`` as a count of threads wanted: 0 = every core, -1 = by size (None)."""
    if threads is None:
        return -1
    if isinstance(threads, str):
        if threads == "auto":
            return 0
    elif not isinstance(threads, (bool, np.bool_)):
        try:
            k = operator.index(threads)
        except TypeError:
            pass
        else:
            if k >= 0:
                return k
    raise ValueError(f"{fname}: threads must be None, 'auto' or an integer >= 0 (0: every core), "
                     f"got {threads!r}")


def _thread_count(wanted, n):
    """How many threads an explicit ``threads=`` runs n points on (each thread gets at
    least min_chunk points)."""
    if wanted == 1 or n < 2:
        return 1
    if wanted == 0:
        wanted = _cpu_count()
    return max(1, min(wanted, n // max(1, _TUNING.min_chunk)))


def _join(futures):
    """Wait for every pool task, whatever happens (they write into arrays this call owns)."""
    for f in futures:
        f.cancel()  # not started: it never will be
        while not f.done():
            try:
                concurrent.futures.wait([f])
            except BaseException:  # e.g. a second KeyboardInterrupt: keep waiting
                pass


def _pieces(n, threads):
    """Bounds of the contiguous pieces a batch of n points is cut into for ``threads``
    threads: ``pieces_per_thread`` each, none below ``min_chunk`` points (and at least one
    per thread)."""
    count = min(threads * _TUNING.pieces_per_thread, n // max(1, _TUNING.min_chunk))
    count = max(threads, count)
    return [n * i // count for i in range(count + 1)]


def _run_pieces(kernel, threads, n, pa, cargs, po, dim_a, dim_b):
    """Run ``kernel`` over n points (``pa`` in, ``po`` out: cdata pointers) on ``threads``
    threads: the calling one and threads - 1 of the pool.  The points are cut into a few
    contiguous pieces per thread, which every thread takes in turn until none is left, so
    a thread that starts late (a pool worker waking up, a core busy with another process)
    takes fewer of them, and a task that has not started when the pieces are done is
    cancelled: the call is never much slower than one thread.  The status is the first
    piece's (in point order) that is not MCW_OK: parameters are checked by every piece
    alike, so this is the status of one call over all the points."""
    bounds = _pieces(n, threads)
    status = [lib.MCW_OK] * (len(bounds) - 1)
    order = iter(range(len(bounds) - 1))  # next() on it is atomic under the GIL

    def work():
        for i in order:
            lo = bounds[i]
            status[i] = kernel(bounds[i + 1] - lo, pa + lo * dim_a, *cargs, po + lo * dim_b)

    pool = _pool()
    futures = []
    try:
        for _ in range(threads - 1):
            try:
                futures.append(pool.submit(work))
            except RuntimeError:  # the interpreter is shutting down: this thread does it all
                break
        work()
        for f in futures:
            if not f.cancel():  # a task no worker has started yet has nothing left to do
                f.result()
    finally:
        _join(futures)
    return next((s for s in status if s != lib.MCW_OK), lib.MCW_OK)


def _run_auto(kernel, n, pa, cargs, po, dim_a, dim_b):
    """``threads=None`` for n >= auto_min points: time the kernel on the first min_chunk
    points (at most n / 16), and split the rest over every core only if it would take
    at least auto_seconds on one thread; otherwise finish in this thread.  Kernels differ
    some 20x in cost per point, so the time, not the size, says whether threads pay."""
    cores = _cpu_count()
    probe = max(1, min(_TUNING.min_chunk, n // 16))
    t0 = _perf_counter()
    first = kernel(probe, pa, *cargs, po)
    elapsed = _perf_counter() - t0
    rest = n - probe
    if first not in (lib.MCW_OK, lib.MCW_ERR_INPUT) or rest == 0:
        return first  # a bad parameter: every piece would say the same
    pa, po = pa + probe * dim_a, po + probe * dim_b
    if cores > 1 and elapsed * rest >= _TUNING.auto_seconds * probe:
        status = _run_pieces(kernel, min(cores, max(1, rest // max(1, _TUNING.min_chunk))),
                             rest, pa, cargs, po, dim_a, dim_b)
    else:
        status = kernel(rest, pa, *cargs, po)
    return first if first != lib.MCW_OK else status


def _frozen(value):
    """True for values that cannot change after the call (floats, ints, tuples of them):
    their C conversion can be remembered by identity."""
    t = type(value)
    if t is float or t is int:
        return True
    return t is tuple and all(_frozen(v) for v in value)


def _remember(cache, value, cvalue, keep):
    if len(cache) >= 64:
        cache.clear()
    cache[id(value)] = (value, cvalue, keep)  # holding value keeps its id unique


_ARRAY_CTYPES = {dt: ctype + "[]" for dt, (_, ctype) in _TAGS.items()}


def _numpy_function(pyname, argname, dim_a, dim_b, params, bad=None):
    """A generated numpy function over the batch kernels ``mcw_<pyname>_<f32|f64>_n``:
    points of shape (..., dim_a) in, (..., dim_b) out (dim 1: no trailing axis).

    The function has two paths.  The fast one is generated code for the common call: a
    C-contiguous float32/float64 ndarray of native byte order (decided by dtype identity),
    no ``dtype``, ``threads`` None or 1, ``out`` absent or an ndarray, scalar parameters
    given as Python or numpy floats or ints, vector parameters as real ndarrays or lists of
    the exact shape (another dtype is converted to the input's), or as a tuple already
    converted once (remembered by identity: such values are immutable).
    It does no numpy pass over the data (C checks the points and the parameters) and
    allocates only the result.  Everything else, and every error message, is the slow
    path's (``implementation``); a non-OK status of the fast path is reported with the same
    messages."""
    if bad is None:
        bad = _bad_x(argname)
    kernels = {dt: getattr(lib, f"mcw_{pyname}_{tag}_n") for dt, (tag, _) in _TAGS.items()}
    caches = {dt: tuple({} for _ in params) for dt in _TAGS}

    def fail(status, x, args):
        raise_status(status, pyname, params, args, lambda: bad(x))

    def implementation(x, args, out, dtype, threads):
        wanted = _threads_arg(threads, pyname)
        # shapes and out= are checked before the points are copied (a strided view of
        # many points, even a zero-stride one, is refused without a copy)
        a, dt = real_dtype(x, argname, pyname, dtype)
        if dim_a == 1:  # 1-D points: every element is one point, like a ufunc
            lead = a.shape if a.ndim else (1,)  # (a 0-d input is one point, shape (1,))
        elif a.ndim == 0 or a.shape[-1] != dim_a:
            raise ValueError(f"{pyname}: {argname} must have shape (..., {dim_a}), got {a.shape}")
        else:
            lead = a.shape[:-1]
        shape = lead if dim_b == 1 else lead + (dim_b,)
        res = check_out(out, shape, dt, pyname)
        a = np.ascontiguousarray(a, dtype=dt)
        _check_overlap(res, a, out, pyname)
        ctype = _TAGS[a.dtype][1]
        cache = caches[a.dtype]
        cargs, keep = [], []
        for i, (p, v) in enumerate(zip(params, args)):
            c, k = _param_value(p, v, pyname, a.dtype, ctype)
            if k is not None and _frozen(v):
                _remember(cache[i], v, c, k)
            cargs.append(c)
            keep.append(k)
        n = a.size // dim_a
        actype = _ARRAY_CTYPES[a.dtype]
        kernel = kernels[a.dtype]
        pa = ffi.from_buffer(actype, a)
        po = ffi.from_buffer(actype, res, require_writable=True)
        if wanted < 0:
            status = (kernel(n, pa, *cargs, po) if n < _TUNING.auto_min else
                      _run_auto(kernel, n, pa, cargs, po, dim_a, dim_b))
        else:
            nthreads = _thread_count(wanted, n)
            status = (kernel(n, pa, *cargs, po) if nthreads == 1 else
                      _run_pieces(kernel, nthreads, n, pa, cargs, po, dim_a, dim_b))
        raise_status(status, pyname, params, args, lambda: bad(a))
        return res

    f32, f64 = np.dtype(np.float32), np.dtype(np.float64)
    namespace = {"_slow": implementation, "_fail": fail, "_ndarray": np.ndarray,
                 "_empty": np.empty, "_fb": ffi.from_buffer, "_id": id, "_npf64": np.float64,
                 "_F32": f32, "_F64": f64, "_K32": kernels[f32], "_K64": kernels[f64],
                 "_C32": caches[f32], "_C64": caches[f64], "_TUNING": _TUNING,
                 "_T32": ffi.typeof("float[]"), "_T64": ffi.typeof("double[]"),
                 "_auto": _run_auto, "_asarray": np.asarray,
                 "_frozen": _frozen, "_remember": _remember, "_msm": np.may_share_memory}
    assert lib.MCW_OK == 0
    plist = []
    for i, p in enumerate(params):
        if p.default is _NO_DEFAULT:
            plist.append(p.name)
        else:
            namespace[f"_default_{i}"] = p.default
            plist.append(f"{p.name}=_default_{i}")
    names = "".join(f"{p.name}, " for p in params)
    x = argname
    conds = ["_k is not None"]
    for p in params:
        if p.size == 1:
            conds.append(f"(type({p.name}) is float or type({p.name}) is int "
                         f"or type({p.name}) is _npf64)")
    # the points: the usual rank (a list of points) first, then any leading shape; a 0-d
    # input goes to the slow path (its as_real_array makes it shape (1,), as it always did)
    if dim_a == 1:
        usual = ("len(_s) == 1", "_s[0]", "_s" if dim_b == 1 else f"(_n, {dim_b})")
        other = ("_s", f"{x}.size", "_s" if dim_b == 1 else f"_s + ({dim_b},)")
    else:
        usual = (f"len(_s) == 2 and _s[1] == {dim_a}", "_s[0]",
                 "(_n,)" if dim_b == 1 else "_s" if dim_b == dim_a else f"(_n, {dim_b})")
        other = (f"_s and _s[-1] == {dim_a}", f"{x}.size // {dim_a}",
                 "_s[:-1]" if dim_b == 1 else "_s" if dim_b == dim_a else f"_s[:-1] + ({dim_b},)")
    lines = [
        f"def {pyname}({x}, {''.join(q + ', ' for q in plist)}*, out=None, dtype=None, threads=None):",
        f"    if type({x}) is _ndarray and (out is None or type(out) is _ndarray) and dtype is None "
        "and (threads is None or (type(threads) is int and threads == 1)):",
        f"        _dt = {x}.dtype",
        "        if _dt is _F64:",
        "            _k = _K64; _ct = _T64; _cs = _C64",
        "        elif _dt is _F32:",
        "            _k = _K32; _ct = _T32; _cs = _C32",
        # an equal but distinct dtype object (e.g. '<f4' from ctypes or frombuffer)
        "        elif _dt == _F64:",
        "            _dt = _F64; _k = _K64; _ct = _T64; _cs = _C64",
        "        elif _dt == _F32:",
        "            _dt = _F32; _k = _K32; _ct = _T32; _cs = _C32",
        "        else:",
        "            _k = None",
        f"        _s = {x}.shape",
        f"        if {usual[0]}:",
        f"            _n = {usual[1]}; _os = {usual[2]}",
        f"        elif {other[0]}:",
        f"            _n = {other[1]}; _os = {other[2]}",
        "        else:",
        "            _k = None",
        f"        if {' and '.join(conds)}:",
        "            try:",
    ]
    cargs = []
    for i, p in enumerate(params):
        if p.size == 1:
            cargs.append(p.name)
            continue
        cargs.append(f"_v{i}")
        lines += [
            f"                _q = {p.name}",
            "                if type(_q) is not _ndarray:",
            f"                    _e = _cs[{i}].get(_id(_q))",
            "                    if _e is not None and _e[0] is _q:",
            "                        _q = None",
            f"                        _v{i} = _e[1]",
            "                    elif type(_q) is list or type(_q) is tuple:",
            "                        _q = _asarray(_q)  # the slow path's rules below",
            "                    else:",
            "                        _q = None; _k = None",
            "                if _q is not None:",
            f"                    if _q.shape == {p.shape!r} and _q.dtype.kind in 'iuf':",
            "                        if _q.dtype is _dt:",
            f"                            _v{i} = _fb(_ct, _q)",
            "                        else:",
            # another real dtype (a float64 axis with float32 points): converted as the
            # slow path converts it, the conversion remembered by content (dtype and
            # bytes: a later change of the array is a new key)
            "                            _ck = (_q.dtype, _q.tobytes())",
            f"                            _e = _cs[{i}].get(_ck)",
            "                            if _e is None:",
            "                                _c = _q.astype(_dt)",
            f"                                _e = _cs[{i}][_ck] = (_fb(_ct, _c), _c)",
            f"                                if len(_cs[{i}]) > 64:",
            f"                                    _cs[{i}].clear()",
            f"                            _v{i} = _e[0]",
            f"                        if type({p.name}) is tuple and _frozen({p.name}):",
            f"                            _remember(_cs[{i}], {p.name}, _v{i}, _q)",
            "                    else:",
            "                        _k = None",
        ]
    pad = "    " if len(cargs) > sum(p.size == 1 for p in params) else ""
    if pad:  # a vector parameter may have sent the call to the slow path
        lines.append("                if _k is not None:")
    lines += [
        f"                {pad}_a = _fb(_ct, {x})",
        f"                {pad}if out is None:",
        f"                {pad}    _r = _empty(_os, _dt)",
        f"                {pad}elif (out.dtype is _dt or out.dtype == _dt) and out.shape == _os and out.flags.writeable "
        f"and (out is {x} or not _msm(out, {x})):",
        f"                {pad}    _r = out  # (a non-contiguous out makes from_buffer raise)",
        f"                {pad}else:",
        f"                {pad}    raise ValueError  # the slow path says what is wrong",
        f"                {pad}_o = _fb(_ct, _r)",
        "            except ValueError:  # not C-contiguous, or an out= the slow path refuses",
        "                _k = None",
        "            if _k is not None:",
        "                if _n < _TUNING.auto_min or threads is not None:",
        f"                    _st = _k(_n, _a, {''.join(c + ', ' for c in cargs)}_o)",
        "                else:",
        f"                    _st = _auto(_k, _n, _a, ({''.join(c + ', ' for c in cargs)}), _o, {dim_a}, {dim_b})",
        "                if _st == 0:",
        "                    return _r",
        f"                _fail(_st, {x}, ({names}))",
        f"    return _slow({x}, ({names}), out, dtype, threads)",
    ]
    source = "\n".join(lines) + "\n"
    exec(compile(source, f"<mcwarp generated {pyname}>", "exec"), namespace)
    function = namespace[pyname]
    function.__qualname__ = pyname
    function.__module__ = "mcwarp"
    function._source = source
    function.c_names = tuple(f"mcw_{pyname}_{tag}{suf}" for tag in ("f32", "f64") for suf in ("", "_n"))
    return function


def _threads_doc():
    text = (f"Run on this many threads (0 or 'auto': one per core; at most one per "
            f"{_TUNING.min_chunk:,} points): the calling one and a module pool take contiguous "
            f"pieces of the points in turn.  None: one thread, unless the batch has at least "
            f"{_TUNING.auto_min:,} points and its first {_TUNING.min_chunk:,} took long enough "
            f"that the rest would take {_TUNING.auto_seconds * 1e3:g} ms or more; then one per "
            f"core.  The C kernels release the GIL; the result is the same bits for any number "
            f"of threads.")
    return ("threads : None, 'auto' or int, optional",
            *textwrap.wrap(text, 88, initial_indent="    ", subsequent_indent="    "))


_THREADS_DOC = _threads_doc()


def _point_name(warp):
    """The name of a warped point: x (1-D), p (area), w (directions)."""
    return {"length": "x", "area": "p", "solid_angle": "w"}[warp.measure]


def _shape_text(dim):
    return "(...)" if dim == 1 else f"(..., {dim})"


def _docstring(warp, kind, pyname, argname, dim_a, dim_b):
    measure = _MEASURES[warp.measure]
    where = _DOMAINS[warp.domain]
    sibs = [warp.stem, warp.pdf_name] + ([warp.inverse_name] if warp.has_inverse else [])
    sibs = ", ".join(f"mcwarp.{s}" for s in sibs if s != pyname)
    if kind == "forward":
        head = f"{warp.doc[0].upper()}{warp.doc[1:]}; density {measure}."
        body = (
            f"Maps uniform samples u of shape {_shape_text(dim_a)} in [0, 1] to points of shape "
            f"{_shape_text(dim_b)} on {where}.  The density of the result is "
            f"``{warp.pdf_name}`` ({measure})."
        )
        ret = f"ndarray, shape {_shape_text(dim_b)}, the dtype of u"
        raises = "ValueError if u is outside [0, 1] or NaN, or a parameter is out of range."
    elif kind == "pdf":
        head = f"Density {measure} of ``{warp.stem}``: {warp.doc}."
        body = (
            f"Evaluates the density at points of shape {_shape_text(dim_a)} (any points: it is 0 "
            f"outside the support, {where}).  Separate from the forward map so that "
            f"multiple importance sampling can evaluate it at other strategies' samples."
        )
        ret = "ndarray, shape (...), the dtype of the input"
        raises = "ValueError if a point is not finite or a parameter is out of range."
        if warp.domain in DIRECTION_DOMAINS:
            body += (f"  {argname} must be unit vectors: where | |{argname}|^2 - 1 | > 2^-10 "
                     f"(``mcwarp.UNIT_TOLERANCE``: a forgotten normalisation) it raises "
                     f"ValueError, and the C function returns 0 (the batch kernel "
                     f"MCW_ERR_INPUT).")
            raises = ("ValueError if a point is not finite or not a unit vector, or a "
                      "parameter is out of range.")
    else:
        head = f"Inverse of ``{warp.stem}``: points back to the unit {'interval' if dim_b == 1 else 'square'}."
        body = (
            f"Maps points of shape {_shape_text(dim_a)} on {where} to u of shape {_shape_text(dim_b)} "
            f"in [0, 1 - ulp] (never 1.0), so that ``{pyname}({warp.stem}(u)) == u`` up to "
            f"rounding, away from seams."
        )
        ret = f"ndarray, shape {_shape_text(dim_b)}, the dtype of the input"
        raises = "ValueError if a point is not finite or a parameter is out of range."
        if warp.domain in DIRECTION_DOMAINS:
            body += (f"  {argname} must be unit vectors (| |{argname}|^2 - 1 | <= 2^-10, "
                     f"``mcwarp.UNIT_TOLERANCE``; else ValueError, and NaN from C).")
            raises = ("ValueError if a point is not finite or not a unit vector, or a "
                      "parameter is out of range.")
    lines = [
        head,
        "",
        body,
        "",
        "Parameters",
        "----------",
        f"{argname} : array_like, shape {_shape_text(dim_a)}",
        "    float32 stays float32, float64 stays float64; integers become float64.",
    ]
    for p in warp.params:
        kind_s = "float" if p.size == 1 else f"array_like, shape {p.shape}"
        if p.scalar_ok:
            kind_s = f"float or {kind_s}"
        if p.default is not _NO_DEFAULT:
            kind_s += f", default {p.default!r}"
        lines += [f"{p.name} : {kind_s}", f"    {p.range[0].upper()}{p.range[1:]}."]
    lines += [
        "out : ndarray, optional",
        "    Output array of the right shape and dtype, C-contiguous; returned.",
        "dtype : {float32, float64}, optional",
        "    Compute in this precision instead of the input's.",
        *_THREADS_DOC,
        "",
        "Returns",
        "-------",
        ret,
        "",
        "Raises",
        "------",
        raises,
        "",
        "See Also",
        "--------",
        sibs,
        "",
        "Notes",
        "-----",
        f"Source: {warp.ref}.",
        "",
        f"C: ``mcw_{pyname}_f32`` / ``_f64`` (scalar, static inline, ``mcwarp/{warp.module}.h``) "
        f"and ``mcw_{pyname}_f32_n`` / ``_f64_n`` (batch, ``mcwarp/batch.h``).",
    ]
    return "\n".join(lines)


def _make_warp(entry):
    names = (_string(entry.param_names) or "").split()
    sizes = [int(s) for s in (_string(entry.param_sizes) or "").split()]
    params = tuple(PARAMS[n] for n in names)
    assert [p.size for p in params] == sizes, "registry parameter sizes disagree"
    warp = Warp(
        stem=_string(entry.stem),
        pdf_name=_string(entry.pdf),
        inverse_name=_string(entry.inverse),
        module=_string(entry.module),
        measure=_string(entry.measure),
        domain=_string(entry.domain),
        doc=_string(entry.doc),
        ref=_string(entry.ref),
        dim_in=entry.dim_in,
        dim_out=entry.dim_out,
        params=params,
    )
    fns = {"forward": _make_function(warp, "forward"), "pdf": _make_function(warp, "pdf")}
    if warp.has_inverse:
        fns["inverse"] = _make_function(warp, "inverse")
    warp = dataclasses.replace(warp, **fns)
    for f in fns.values():
        f.warp = warp
    return warp


REGISTRY = tuple(_make_warp(lib.mcw_registry_get(i)) for i in range(lib.mcw_registry_size()))


@dataclasses.dataclass(frozen=True)
class Function:
    """A function that is not a warp (``MCW_FUNCTIONS``): a real value per point, e.g. a
    microfacet distribution D(m) or Smith's G1; ``function`` is ``mcwarp.<name>``."""

    name: str
    module: str
    doc: str
    ref: str
    dim_in: int
    params: tuple
    function: object = None


def _function_docstring(f):
    shape = _shape_text(f.dim_in)
    lines = [f"{f.doc[0].upper()}{f.doc[1:]}.", "",
             "Parameters", "----------",
             f"{_function_argname(f)} : array_like, shape {shape}",
             "    float32 stays float32, float64 stays float64; integers become float64."]
    for p in f.params:
        kind_s = "float" if p.size == 1 else f"array_like, shape {p.shape}"
        if p.scalar_ok:
            kind_s = f"float or {kind_s}"
        lines += [f"{p.name} : {kind_s}", f"    {p.range[0].upper()}{p.range[1:]}."]
    lines += ["out : ndarray, optional",
              "    Output array of shape (...) and the input's dtype, C-contiguous; returned.",
              "dtype : {float32, float64}, optional",
              "    Compute in this precision instead of the input's.",
              *_THREADS_DOC,
              "", "Returns", "-------", "ndarray, shape (...), the dtype of the input",
              "", "Raises", "------",
              ("ValueError if a point is not finite or not a unit vector (| |w|^2 - 1 | > "
               "2^-10, ``mcwarp.UNIT_TOLERANCE``; C returns 0 there), or a parameter is out "
               "of range." if f.dim_in == 3 else
               "ValueError if a point is not finite or a parameter is out of range."),
              "", "Notes", "-----", f"Source: {f.ref}.", "",
              f"C: ``mcw_{f.name}_f32`` / ``_f64`` (scalar, static inline, ``mcwarp/{f.module}.h``) "
              f"and ``mcw_{f.name}_f32_n`` / ``_f64_n`` (batch, ``mcwarp/batch.h``)."]
    return "\n".join(lines)


def _function_argname(f):
    return "w" if f.dim_in == 3 else "x"


def _make_plain(entry):
    names = (_string(entry.param_names) or "").split()
    f = Function(name=_string(entry.name), module=_string(entry.module), doc=_string(entry.doc),
                 ref=_string(entry.ref), dim_in=entry.dim_in,
                 params=tuple(PARAMS[n] for n in names))
    # a 3-D point is a direction: the warps' unit rule (C: 0 and MCW_ERR_INPUT beyond 2^-10)
    bad = _bad_dir(_function_argname(f)) if f.dim_in == 3 else None
    fn = _numpy_function(f.name, _function_argname(f), f.dim_in, 1, f.params, bad)
    fn.__doc__ = _function_docstring(f)
    f = dataclasses.replace(f, function=fn)
    fn.function = f
    return f


FUNCTIONS = tuple(_make_plain(lib.mcw_function_get(i)) for i in range(lib.mcw_function_count()))


def exported_functions():
    """{python name: function} for every registry entry and every function of
    ``MCW_FUNCTIONS``."""
    out = {f.name: f.function for f in FUNCTIONS}
    for w in REGISTRY:
        out[w.stem] = w.forward
        out[w.pdf_name] = w.pdf
        if w.has_inverse:
            out[w.inverse_name] = w.inverse
    return out


def index(value, name, fname, minimum=0):
    """``value`` as a Python int >= minimum, or a clear TypeError / ValueError."""
    try:
        i = operator.index(value)
    except TypeError:
        raise TypeError(f"{fname}: {name} must be an integer, got {type(value).__name__}") from None
    if i < minimum:
        raise ValueError(f"{fname}: {name} must be >= {minimum}, got {i}")
    return i
