"""Tabulated distributions: piecewise-constant and piecewise-linear 1-D, 2-D (with
lat-long and equal-area octahedral environment maps) and Walker-Vose alias tables.

Each class owns one numpy buffer holding the C table of ``mcwarp/tabulated.h`` (a
header, then the cdf or alias arrays), built by the C builder and read by the compiled
batch functions; nothing is recomputed in Python.  Tables pickle as their bytes (and
are checked again on loading).  ``dtype`` (float32 or float64) is the table's precision:
inputs are converted to it and outputs have it.  Sums are built in float64 in both
precisions, and each table's pdf is the density its sampler actually draws from (a
bin's probability is its *stored* cdf step), so float32 tables of 10^6 bins stay
consistent.

>>> import numpy as np, mcwarp
>>> d = mcwarp.Distribution1D([1.0, 3.0])
>>> d.sample(np.array([0.0, 0.25, 0.625]))
array([0.  , 0.5 , 0.75])
>>> d.pdf(np.array([0.25, 0.75]))
array([0.5, 1.5])
"""
from __future__ import annotations

import math

import numpy as np

from ._core import _TAGS, as_real_array, check_out
from ._mcwarp import ffi, lib

__all__ = ["Distribution1D", "Distribution1DLinear", "Distribution2D", "AliasTable"]

_HEADER_WORDS = 12  # 96 bytes: tag, n, m, bytes (uint64); a, b, scale, width, integral, 3 reserved


def _dtype(dtype, fname):
    dt = np.dtype(dtype)
    if dt not in _TAGS:
        raise TypeError(f"{fname}: dtype must be float32 or float64, got {dt}")
    return dt


def _weights(weights, fname, dtype, ndim, name="weights"):
    arr = np.asarray(weights)
    if arr.dtype.kind not in "biuf":
        raise TypeError(f"{fname}: {name} must be real numbers, got dtype {arr.dtype}")
    if arr.ndim != ndim:
        shape = "a 1-D array" if ndim == 1 else "a 2-D array (rows, columns)"
        raise ValueError(f"{fname}: {name} must be {shape}, got shape {arr.shape}")
    with np.errstate(over="ignore"):
        return np.ascontiguousarray(arr, dtype=dtype)


def _weights_error(fname, status, w, name="weights", minimum=1):
    """The ValueError for a builder's status, naming what is wrong with the weights."""
    dt = w.dtype.name
    if status == lib.MCW_ERR_SIZE:
        if w.size < minimum:
            return ValueError(f"{fname}: {name} must have at least {minimum} value(s), got {w.size}"
                              + (" (an empty table)" if w.size == 0 else ""))
        return ValueError(f"{fname}: {name} has too many values ({w.size}; at most 2**32 - 1 "
                          "per axis)")
    if status == lib.MCW_ERR_WEIGHTS:
        nan = int(np.isnan(w).sum())
        inf = int(np.isinf(w).sum())
        neg = int((w < 0).sum())
        return ValueError(f"{fname}: {name} must be finite and >= 0 (as {dt}); "
                          f"{neg} negative, {nan} NaN, {inf} infinite of {w.size}")
    if status == lib.MCW_ERR_ZERO_SUM:
        return ValueError(f"{fname}: {name} sum to zero (all {w.size} are 0 as {dt}): "
                          "nothing to sample")
    if status == lib.MCW_ERR_RANGE:
        return ValueError(f"{fname}: interval must be (a, b) with finite a < b whose width "
                          f"and bin width are representable in {dt}, each bin at least 4 "
                          f"spacings of {dt} at max(|a|, |b|) wide")
    return RuntimeError(f"{fname}: C builder returned status {status}")


class _Table:
    """A C table in an owned numpy buffer (see the module docstring)."""

    _kind = ""  # C stem: mcw_<kind>_<op>_<tag>_n
    _minimum = 1

    def _c(self, op):
        return getattr(lib, f"mcw_{self._kind}_{op}_{_TAGS[self.dtype][0]}_n")

    def _alloc(self, nbytes):
        # 8-byte aligned; a size of 0 (empty or too large a table) leaves room for the
        # header only, and the builder then reports the count
        self._buffer = np.zeros(max(int(nbytes), 8 * _HEADER_WORDS) // 8, dtype=np.uint64)

    @property
    def _mem(self):
        return ffi.cast("void *", ffi.from_buffer(self._buffer, require_writable=True))

    @property
    def _cmem(self):
        return ffi.cast("const void *", ffi.from_buffer(self._buffer))

    @property
    def _ctype(self):
        return _TAGS[self.dtype][1]

    def _header(self):
        ints = self._buffer[:4]
        reals = self._buffer[4:_HEADER_WORDS].view(np.float64)
        return ints, reals

    def _reals(self):
        """The arrays after the header, as the table's real type."""
        return self._buffer[_HEADER_WORDS:].view(self.dtype)

    def _ptr(self, arr):
        return ffi.cast(self._ctype + " *", ffi.from_buffer(arr, require_writable=True))

    def _cptr(self, arr):
        return ffi.cast("const " + self._ctype + " *", ffi.from_buffer(arr))

    def _status(self, status, fname, what, values):
        if status == lib.MCW_OK:
            return
        if status == lib.MCW_ERR_INPUT:
            if what == "u":
                bad = ~((values >= 0) & (values <= 1))
                raise ValueError(f"{fname}: u must lie in [0, 1] (and not be NaN); "
                                 f"{int(np.count_nonzero(bad))} of {values.size} values do not")
            if what == "index":
                raise ValueError(f"{fname}: index must be >= 0; "
                                 f"{int(np.count_nonzero(values < 0))} of {values.size} are not")
            raise ValueError(f"{fname}: {what} must not be NaN; "
                             f"{int(np.count_nonzero(np.isnan(values)))} of {values.size} are")
        if status == lib.MCW_ERR_TABLE:
            raise ValueError(f"{fname}: the table's memory is not a valid {type(self).__name__}")
        raise RuntimeError(f"{fname}: C kernel returned status {status}")

    def _map(self, op, x, what, dim_in, dim_out, out, fname):
        """out[...] = C batch op over the points of x (last axis dim_in when > 1)."""
        x = as_real_array(x, what, fname, dtype=self.dtype)
        if dim_in > 1 and (x.ndim == 0 or x.shape[-1] != dim_in):
            raise ValueError(f"{fname}: {what} must have shape (..., {dim_in}), got {x.shape}")
        lead = x.shape[:-1] if dim_in > 1 else x.shape
        shape = lead + ((dim_out,) if dim_out > 1 else ())
        out = check_out(out, shape, self.dtype, fname)
        n = int(np.prod(lead, dtype=np.int64))
        status = self._c(op)(self._cmem, self._buffer.nbytes, n, self._cptr(x), self._ptr(out))
        self._status(status, fname, what, x)
        return out

    # -- common properties and protocols --------------------------------------------
    @property
    def n(self):
        """Number of bins (nodes for the linear table, columns for 2-D, entries for alias)."""
        return int(self._header()[0][1])

    @property
    def integral(self):
        """Integral of the tabulated function (see the class docstring)."""
        return float(self._header()[1][4])

    @property
    def nbytes(self):
        """Size of the C table in bytes."""
        return int(self._buffer.nbytes)

    def tobytes(self):
        """The C table's bytes (what ``mcw_<kind>_build`` wrote), e.g. to hand to C code."""
        return self._buffer.tobytes()

    def _state(self):
        return {}

    def _check_loaded(self):
        # a zero-length batch call validates the table (tag, size) without touching points
        status = self._c("pdf")(self._cmem, self._buffer.nbytes, 0, ffi.NULL, ffi.NULL)
        if status != lib.MCW_OK:
            raise ValueError(f"{type(self).__name__}: the pickled bytes are not a valid "
                             f"{self.dtype.name} table of this kind")

    def __reduce__(self):
        return (_restore, (type(self), self.dtype.str, self._buffer.tobytes(), self._state()))

    def __eq__(self, other):
        return (type(other) is type(self) and other.dtype == self.dtype
                and other._state() == self._state()
                and np.array_equal(other._buffer, self._buffer))

    def __hash__(self):
        return hash((type(self).__name__, self.dtype.str, self._buffer.tobytes()))


def _restore(cls, dtype, data, state):
    obj = cls.__new__(cls)
    obj.dtype = _dtype(dtype, cls.__name__)
    buf = np.frombuffer(data, dtype=np.uint64).copy()
    obj._buffer = buf
    for k, v in state.items():
        setattr(obj, "_" + k, v)
    obj._check_loaded()
    return obj


class _Interval(_Table):
    """A 1-D table on an interval [a, b] (shared by the piecewise kinds)."""

    def __init__(self, weights, *, interval=(0.0, 1.0), dtype=np.float64):
        fname = type(self).__name__
        self.dtype = _dtype(dtype, fname)
        w = _weights(weights, fname, self.dtype, 1)
        try:
            a, b = (float(v) for v in interval)
        except (TypeError, ValueError):
            raise TypeError(f"{fname}: interval must be two real numbers (a, b), "
                            f"got {interval!r}") from None
        n = w.size
        self._alloc(self._c("size")(n))
        status = self._c("build")(self._mem, self._buffer.nbytes, self._cptr(w), n, a, b)
        if status != lib.MCW_OK:
            raise _weights_error(fname, status, w, minimum=self._minimum)

    @property
    def interval(self):
        """The support (a, b)."""
        r = self._header()[1]
        return float(r[0]), float(r[1])

    def sample(self, u, *, out=None):
        """Points x in [a, b] for uniforms u in [0, 1] (any shape; same shape out)."""
        return self._map("sample", u, "u", 1, 1, out, f"{type(self).__name__}.sample")

    def pdf(self, x, *, out=None):
        """Density of :meth:`sample` at x (length measure); 0 outside [a, b]."""
        return self._map("pdf", x, "x", 1, 1, out, f"{type(self).__name__}.pdf")

    def invert(self, x, *, out=None):
        """The u in [0, 1 - ulp] that :meth:`sample` maps to x (x clamped to [a, b])."""
        return self._map("invert", x, "x", 1, 1, out, f"{type(self).__name__}.invert")

    def __repr__(self):
        a, b = self.interval
        return (f"{type(self).__name__}(n={self.n}, interval=({a!r}, {b!r}), "
                f"integral={self.integral!r}, dtype={self.dtype.name})")


class Distribution1D(_Interval):
    """Piecewise-constant distribution on ``interval`` (default [0, 1]) with density
    proportional to ``weights`` on equal-width bins.

    ``weights`` : 1-D array of n >= 1 finite values >= 0, not all 0 (else ValueError
    naming what is wrong).  ``integral`` is ``sum(weights) * (b - a) / n``.

    Sampling (C ``mcw_distribution1d_sample_f32/_f64``): the bin is the largest i with
    ``cdf[i] <= u`` (u = 1 taken as 1 - ulp, so never a zero-weight bin), the position in
    it the remapped offset ``(u - cdf[i]) / (cdf[i+1] - cdf[i])``; the map is monotone
    and :meth:`invert` undoes it.  The cdf is built in float64 (compensated sums of the
    weights over their maximum: 1e-30 next to 1e30 is fine) and rounded once; the pdf
    of a bin is its stored cdf step times n / (b - a), exactly the sampling density.

    References: M. Pharr, W. Jakob, G. Humphreys, *Physically Based Rendering*, 4th ed.,
    sec. A.4.2 (PiecewiseConstant1D).
    """

    _kind = "distribution1d"

    @property
    def cdf(self):
        """The stored cdf, ``(n + 1,)``: cdf[0] = 0, cdf[n] = 1 (a copy)."""
        return self._reals()[: self.n + 1].copy()

    def sample_discrete(self, u):
        """Bin indices for uniforms u: ``(index, probability, u_remapped)``.

        ``index`` (int64) is the bin :meth:`sample` picks, ``probability`` its stored
        probability and ``u_remapped`` in [0, 1 - ulp] the uniform left over for reuse.
        """
        fname = f"{type(self).__name__}.sample_discrete"
        u = as_real_array(u, "u", fname, dtype=self.dtype)
        index = np.empty(u.shape, dtype=np.int64)
        prob = np.empty(u.shape, dtype=self.dtype)
        rem = np.empty(u.shape, dtype=self.dtype)
        status = self._c("sample_discrete")(
            self._cmem, self._buffer.nbytes, u.size, self._cptr(u),
            ffi.cast("int64_t *", ffi.from_buffer(index, require_writable=True)),
            self._ptr(prob), self._ptr(rem))
        self._status(status, fname, "u", u)
        return index, prob, rem

    def pmf(self, index):
        """Probability of bin ``index`` (int array; 0 for index >= n)."""
        fname = f"{type(self).__name__}.pmf"
        idx = np.ascontiguousarray(index, dtype=np.int64)
        out = np.empty(idx.shape, dtype=self.dtype)
        status = self._c("pmf")(self._cmem, self._buffer.nbytes, idx.size,
                                ffi.cast("const int64_t *", ffi.from_buffer(idx)), self._ptr(out))
        self._status(status, fname, "index", idx)
        return out


class Distribution1DLinear(_Interval):
    """Piecewise-linear distribution on ``interval`` (default [0, 1]) whose density is
    proportional to the linear interpolation of ``values`` at n >= 2 equally spaced
    nodes ``a + k (b - a) / (n - 1)``.

    ``integral`` is the trapezoid sum.  A segment is chosen from the cdf of the
    trapezoid masses (float64 compensated sums), and the offset in it by the linear-density
    formula ``s = t (l + r) / (l + sqrt((1 - t) l^2 + t r^2))`` (no cancellation for
    l ~ r, no branch); each segment stores its end densities scaled to its stored
    probability, so pdf and sampler agree in float32 too.  C:
    ``mcw_distribution1d_linear_{sample,pdf,invert}_f32/_f64``.
    """

    _kind = "distribution1d_linear"
    _minimum = 2

    @property
    def cdf(self):
        """The stored cdf over the n - 1 segments, ``(n,)`` (a copy)."""
        return self._reals()[: self.n].copy()


_MAPPINGS = (None, "latlong", "octahedral")


class Distribution2D(_Table):
    """2-D distribution on the unit square proportional to an ``(ny, nx)`` image.

    ``image[j, i]`` is the cell x in [i/nx, (i+1)/nx), y in [j/ny, (j+1)/ny): points
    are ``(x, y)`` with x along columns.  Sampling takes the row from u[..., 1] by the
    marginal cdf and the column from u[..., 0] by that row's conditional cdf, each with
    the remapped offset (pbrt-v4 PiecewiseConstant2D); :meth:`pdf` is in the area
    measure of the unit square.  ``integral`` is the image's mean.

    Environment maps: :meth:`latlong` and :meth:`octahedral` build the table for a
    radiance image and give :meth:`sample_direction`, :meth:`pdf_direction` and
    :meth:`invert_direction` in solid angle.
    """

    _kind = "distribution2d"

    def __init__(self, image, *, dtype=np.float64, mapping=None):
        fname = type(self).__name__
        if mapping not in _MAPPINGS:
            raise ValueError(f"{fname}: mapping must be one of {_MAPPINGS}, got {mapping!r}")
        self.dtype = _dtype(dtype, fname)
        self._mapping = mapping
        w = _weights(image, fname, self.dtype, 2, "image")
        if mapping == "latlong" and w.size:
            w = np.ascontiguousarray(w * _latlong_row_weights(w.shape[0])[:, None].astype(self.dtype))
        ny, nx = w.shape
        self._alloc(self._c("size")(nx, ny))
        status = self._c("build")(self._mem, self._buffer.nbytes, self._cptr(w), nx, ny)
        if status != lib.MCW_OK:
            raise _weights_error(fname, status, w, "image")

    @classmethod
    def latlong(cls, image, *, dtype=np.float64):
        """Environment map in latitude-longitude: row j of ``image`` (ny, nx) spans
        theta in [j pi/ny, (j+1) pi/ny) from +z, column i phi in [i 2pi/nx, (i+1) 2pi/nx)
        from +x towards +y; direction (sin th cos ph, sin th sin ph, cos th).

        The weights are the image times each row's mean sin(theta) (its solid angle over
        its angular height, ``2 sin(th_c) sin(dth/2) / dth``), so directions are drawn
        proportionally to radiance times solid angle; ``pdf_w = pdf_xy / (2 pi^2 sin th)``.
        """
        return cls(image, dtype=dtype, mapping="latlong")

    @classmethod
    def octahedral(cls, image, *, dtype=np.float64):
        """Environment map in the equal-area octahedral parameterisation
        (:func:`mcwarp.square_to_uniform_sphere_equal_area`; x along columns): no sin
        factor, ``pdf_w = pdf_xy / (4 pi)``."""
        return cls(image, dtype=dtype, mapping="octahedral")

    @property
    def shape(self):
        """(ny, nx) of the image."""
        ints = self._header()[0]
        return int(ints[2]), int(ints[1])

    @property
    def mapping(self):
        """None, "latlong" or "octahedral"."""
        return self._mapping

    def _state(self):
        return {"mapping": self._mapping}

    def sample(self, u, *, out=None):
        """Points (x, y) in [0, 1]^2 for u of shape (..., 2)."""
        return self._map("sample", u, "u", 2, 2, out, f"{type(self).__name__}.sample")

    def pdf(self, p, *, out=None):
        """Density of :meth:`sample` at p (..., 2), area measure of the unit square."""
        return self._map("pdf", p, "p", 2, 1, out, f"{type(self).__name__}.pdf")

    def invert(self, p, *, out=None):
        """The u in [0, 1 - ulp]^2 that :meth:`sample` maps to p (p clamped to [0, 1]^2)."""
        return self._map("invert", p, "p", 2, 2, out, f"{type(self).__name__}.invert")

    # -- environment-map directions ---------------------------------------------------
    def _need_mapping(self, fname):
        if self._mapping is None:
            raise ValueError(f"{type(self).__name__}.{fname}: this table has no direction "
                             "mapping; build it with Distribution2D.latlong or .octahedral")

    def _eps(self):
        return float(np.finfo(self.dtype).eps)

    def sample_direction(self, u):
        """Directions for u (..., 2): ``(w, pdf_w)``, w (..., 3) unit vectors, pdf_w in
        solid angle.  Lat-long: y is clamped to [eps, 1 - eps] so sin(theta) > 0 and
        pdf_w stays finite (a change of measure eps)."""
        self._need_mapping("sample_direction")
        p = self.sample(u)
        if self._mapping == "octahedral":
            w = _sphere_equal_area(p)
            return w, (self.pdf(p) / (4 * math.pi)).astype(self.dtype)
        return _latlong_to_dir(p, self._eps(), self.dtype), self._latlong_pdf(p)

    def _latlong_pdf(self, p):
        eps = self._eps()
        y = np.clip(p[..., 1].astype(np.float64), eps, 1 - eps)
        return (self.pdf(p).astype(np.float64) / (2 * math.pi**2 * np.sin(math.pi * y))).astype(self.dtype)

    def _dir_to_p(self, w, fname):
        w = as_real_array(w, "w", fname, dtype=np.float64)
        if w.ndim == 0 or w.shape[-1] != 3:
            raise ValueError(f"{fname}: w must have shape (..., 3), got {w.shape}")
        if self._mapping == "octahedral":
            return _sphere_equal_area_inverse(w.astype(self.dtype))
        r = np.hypot(w[..., 0], w[..., 1])
        theta = np.arctan2(r, w[..., 2])
        phi = np.arctan2(w[..., 1], w[..., 0])
        x = np.where(phi < 0, phi + 2 * math.pi, phi) / (2 * math.pi)
        x = np.minimum(x, 1.0)
        y = theta / math.pi
        return np.stack([x, y], axis=-1).astype(self.dtype)

    def pdf_direction(self, w):
        """Solid-angle density of :meth:`sample_direction` at directions w (..., 3)."""
        fname = f"{type(self).__name__}.pdf_direction"
        self._need_mapping("pdf_direction")
        p = self._dir_to_p(w, fname)
        if self._mapping == "octahedral":
            return (self.pdf(p) / (4 * math.pi)).astype(self.dtype)
        return self._latlong_pdf(p)

    def invert_direction(self, w):
        """The u in [0, 1 - ulp]^2 that :meth:`sample_direction` maps to w (..., 3)."""
        self._need_mapping("invert_direction")
        return self.invert(self._dir_to_p(w, f"{type(self).__name__}.invert_direction"))

    def __repr__(self):
        ny, nx = self.shape
        m = f", mapping={self._mapping!r}" if self._mapping else ""
        return (f"{type(self).__name__}(shape=({ny}, {nx}){m}, integral={self.integral!r}, "
                f"dtype={self.dtype.name})")


def _latlong_row_weights(ny):
    """Mean sin(theta) over each of ny rows: 2 sin(th_c) sin(dth / 2) / dth."""
    dth = math.pi / ny
    centre = (np.arange(ny, dtype=np.float64) + 0.5) * dth
    return 2 * np.sin(centre) * math.sin(dth / 2) / dth


def _latlong_to_dir(p, eps, dtype):
    p = p.astype(np.float64)
    y = np.clip(p[..., 1], eps, 1 - eps)
    theta, phi = math.pi * y, 2 * math.pi * p[..., 0]
    s = np.sin(theta)
    return np.stack([s * np.cos(phi), s * np.sin(phi), np.cos(theta)], axis=-1).astype(dtype)


def _sphere_equal_area(p):
    from . import square_to_uniform_sphere_equal_area
    return square_to_uniform_sphere_equal_area(p)


def _sphere_equal_area_inverse(w):
    from . import uniform_sphere_equal_area_to_square
    n = np.linalg.norm(w, axis=-1, keepdims=True)
    return uniform_sphere_equal_area_to_square(w / n)


class AliasTable(_Table):
    """Walker-Vose alias table over n >= 1 weights: O(1) draws of index i with
    probability ``weights[i] / sum(weights)``.

    Built in C without work memory (the SWEEP of Huebschle-Schneider & Sanders 2019),
    with float64 scaled weights and residual; entries rounding leaves over get
    probability 1 (zero weights alias to a positive entry, so are never drawn).
    ``integral`` is ``sum(weights)``.  :meth:`sample` uses one uniform (its fraction after
    the entry picks the alias; in float32 with large n that fraction is coarse),
    :meth:`sample2` two.  C: ``mcw_alias_table_{sample,sample2,pmf}_f32/_f64``.

    References: A. J. Walker, ACM TOMS 3(3), 1977; M. D. Vose, IEEE TSE 17(9), 1991;
    L. Huebschle-Schneider, P. Sanders, "Parallel weighted random sampling", 2019.
    """

    _kind = "alias_table"

    def __init__(self, weights, *, dtype=np.float64):
        fname = type(self).__name__
        self.dtype = _dtype(dtype, fname)
        w = _weights(weights, fname, self.dtype, 1)
        n = w.size
        self._alloc(self._c("size")(n))
        status = self._c("build")(self._mem, self._buffer.nbytes, self._cptr(w), n)
        if status != lib.MCW_OK:
            raise _weights_error(fname, status, w)

    def _check_loaded(self):
        status = self._c("pmf")(self._cmem, self._buffer.nbytes, 0, ffi.NULL, ffi.NULL)
        if status != lib.MCW_OK:
            raise ValueError(f"{type(self).__name__}: the pickled bytes are not a valid "
                             f"{self.dtype.name} table of this kind")

    def _draw(self, op, u, dim, fname):
        u = as_real_array(u, "u", fname, dtype=self.dtype)
        if dim == 2 and (u.ndim == 0 or u.shape[-1] != 2):
            raise ValueError(f"{fname}: u must have shape (..., 2), got {u.shape}")
        shape = u.shape[:-1] if dim == 2 else u.shape
        out = np.empty(shape, dtype=np.int64)
        status = self._c(op)(self._cmem, self._buffer.nbytes, int(np.prod(shape, dtype=np.int64)),
                             self._cptr(u), ffi.cast("int64_t *", ffi.from_buffer(out, require_writable=True)))
        self._status(status, fname, "u", u)
        return out

    def sample(self, u):
        """Indices (int64, shape of u) for one uniform each."""
        return self._draw("sample", u, 1, f"{type(self).__name__}.sample")

    def sample2(self, u):
        """Indices (int64, shape u.shape[:-1]) for two uniforms each, u (..., 2)."""
        return self._draw("sample2", u, 2, f"{type(self).__name__}.sample2")

    def pmf(self, index):
        """Probability of each index (0 for index >= n)."""
        fname = f"{type(self).__name__}.pmf"
        idx = np.ascontiguousarray(index, dtype=np.int64)
        out = np.empty(idx.shape, dtype=self.dtype)
        status = self._c("pmf")(self._cmem, self._buffer.nbytes, idx.size,
                                ffi.cast("const int64_t *", ffi.from_buffer(idx)), self._ptr(out))
        self._status(status, fname, "index", idx)
        return out

    pdf = pmf

    @property
    def probabilities(self):
        """pmf of every index, ``(n,)`` (a copy)."""
        return self._reals()[self.n: 2 * self.n].copy()

    def __repr__(self):
        return f"{type(self).__name__}(n={self.n}, integral={self.integral!r}, dtype={self.dtype.name})"
