"""Semantics at the edges, through the Python API, for every registry warp (issue 11, item 4).

docs/robustness.md tables each case with what mcwarp does in C and in Python; the C side is
tests/c/test_edges.c.  Related tests elsewhere (not repeated here): wrong shapes, dtypes
and out= (tests/test_api.py), parameter range errors by name (test_api.py,
tests/test_pylayer.py), the fast and slow paths giving the same outcome for bad input
(test_pylayer.py).
"""
import math
import re

import numpy as np
import pytest
from numpy.lib.stride_tricks import as_strided

import mcwarp
from mcwarp._core import ffi, lib
from cases import CASES, DIRECTION_DOMAINS

DTYPES = [np.float32, np.float64]
WARPS = mcwarp.registry()
WIDS = [w.stem for w in WARPS]
DIRS = [w for w in WARPS if w.domain in DIRECTION_DOMAINS]


def _case(w):
    return next(c for c in CASES if c.warp is w)


def _u(w, values, dtype):
    """u of shape (len(values), dim_in) with values in every coordinate in turn (the others
    0.5)."""
    rows = []
    for v in values:
        for k in range(w.dim_in):
            row = [0.5] * w.dim_in
            row[k] = v
            rows.append(row)
    u = np.array(rows, dtype=dtype)
    return u[:, 0] if w.dim_in == 1 else u


@pytest.mark.parametrize("w", WARPS, ids=WIDS)
@pytest.mark.parametrize("dtype", DTYPES)
def test_u_edges(w, dtype):
    case = _case(w)
    # -0.0, 0, the smallest subnormal, 1 - ulp and 1.0 itself are valid: finite points, pdf > 0
    tiny = np.finfo(dtype).smallest_subnormal
    good = _u(w, [-0.0, 0.0, tiny, 1 - np.finfo(dtype).epsneg, 1.0], dtype)
    x = case.forward(good)
    assert x.dtype == dtype and np.all(np.isfinite(x))
    p = case.pdf(x)
    assert np.all(np.isfinite(p)) and np.all(p > 0), (w.stem, p)
    # -0.0 gives the point of +0.0 (up to the sign of a zero coordinate)
    np.testing.assert_array_equal(x[0], case.forward(_u(w, [0.0], dtype))[0])
    # one ulp outside [0, 1], NaN and infinities are refused, whichever coordinate
    for bad in (-tiny, np.nextafter(dtype(1), dtype(2)), math.nan, math.inf, -math.inf):
        with pytest.raises(ValueError, match=rf"{w.stem}: u must lie in \[0, 1\]"):
            case.forward(_u(w, [bad], dtype)[:1])
        if w.dim_in == 2:
            with pytest.raises(ValueError, match=r"u must lie in \[0, 1\]"):
                case.forward(_u(w, [bad], dtype)[1:])


@pytest.mark.parametrize("w", WARPS, ids=WIDS)
def test_non_finite_points_of_pdf_and_inverse(w):
    case = _case(w)
    name = "w" if w.measure == "solid_angle" else "p" if w.measure == "area" else "x"
    x = case.forward(np.full((w.dim_in,) if w.dim_in > 1 else (), 0.5)[None])
    for bad in (math.nan, math.inf, -math.inf):
        y = x.copy()
        y.flat[-1] = bad
        for fn in (case.pdf, case.inverse):
            with pytest.raises(ValueError, match=rf"{name} must be finite; 1 of {y.size} values"):
                fn(y)


@pytest.mark.parametrize("w", [w for w in WARPS if w.params], ids=[w.stem for w in WARPS if w.params])
def test_non_finite_parameters_are_refused_by_name(w):
    case = _case(w)
    u = np.full((3, w.dim_in) if w.dim_in > 1 else (3,), 0.5)
    x = case.forward(u)
    for i, p in enumerate(w.params):
        for bad in (math.nan, math.inf, -math.inf):
            value = bad if p.size == 1 else np.where(np.arange(p.size) == 0, bad, 1.0).reshape(
                np.shape(case.params[i]))
            args = list(case.params)
            args[i] = value
            for fn, pts in ((w.forward, u), (w.pdf, x), (w.inverse, x)):
                if p.name == "x_max" and bad == math.inf:  # the documented "no truncation"
                    assert np.all(np.isfinite(fn(pts, *args)))
                    continue
                with pytest.raises(ValueError, match=rf"{fn.__name__}: {p.name} must be"):
                    fn(pts, *args)


def _unit_rows(w, dtype, n=64):
    case = _case(w)
    u = np.random.default_rng(7).random((n, 2)).astype(dtype)
    return case, case.forward(u)


@pytest.mark.parametrize("w", DIRS, ids=[w.stem for w in DIRS])
def test_direction_arguments_must_be_unit_vectors(w):
    tol = mcwarp.UNIT_TOLERANCE
    assert tol == 2.0 ** -10
    for dtype in DTYPES:
        case, x = _unit_rows(w, dtype)
        ref_p, ref_u = case.pdf(x), case.inverse(x)
        assert np.all(np.isfinite(ref_p)) and np.all(np.isfinite(ref_u))
        # every output of the forward maps is accepted, and so is float32 given to float64
        if dtype == np.float32:
            wide = x.astype(np.float64)
            assert np.all(np.isfinite(case.pdf(wide))) and np.all(np.isfinite(case.inverse(wide)))
        # within the tolerance: accepted (|w|^2 - 1 = 2^-11)
        near = (x.astype(np.float64) * math.sqrt(1 + 2.0 ** -11)).astype(dtype)
        assert np.all(np.isfinite(case.pdf(near))) and np.all(np.isfinite(case.inverse(near)))
        # beyond: a forgotten normalisation, a zero vector, |w|^2 - 1 = 2^-9, Inf-free huge
        for scale in (2.0, 0.0, math.sqrt(1 + 2.0 ** -9), math.sqrt(1 - 2.0 ** -9), 1e30):
            bad = x.copy()
            bad[5] = (x[5].astype(np.float64) * scale).astype(dtype)
            norm = float(np.linalg.norm(bad[5].astype(np.float64)))
            for fn in (w.pdf, w.inverse):
                with pytest.raises(ValueError, match=rf"{fn.__name__}: w must be unit vectors "
                                   rf".*w\[5\] = .* has norm (\S+); 1 of 64 points") as err:
                    fn(bad, *case.params)
                said = float(re.search(r"has norm (\S+);", str(err.value)).group(1))
                assert said == pytest.approx(norm, rel=1e-6, abs=1e-30), (said, norm)


FUNCS = [f for f in mcwarp.functions() if f.dim_in == 3]


@pytest.mark.parametrize("f", FUNCS, ids=[f.name for f in FUNCS])
def test_function_directions_must_be_unit_vectors(f):
    """The non-warp functions of a 3-D point (MCW_FUNCTIONS) take it as a direction, with the
    warps' rule: beyond 2^-10 Python raises naming the row, C returns 0 and MCW_ERR_INPUT."""
    from cases import DEFAULTS
    args = [DEFAULTS[p.name][1] for p in f.params]
    fn = f.function
    for dtype in DTYPES:
        w = np.random.default_rng(11).normal(size=(16, 3))
        w[:, 2] = np.abs(w[:, 2])
        x = (w / np.linalg.norm(w, axis=1)[:, None]).astype(dtype)
        ref = fn(x, *args)
        assert np.all(np.isfinite(ref)) and np.all(ref >= 0)
        near = (x.astype(np.float64) * math.sqrt(1 + 2.0 ** -11)).astype(dtype)
        assert np.all(np.isfinite(fn(near, *args)))
        for scale in (2.0, 0.0, math.sqrt(1 + 2.0 ** -9), 1e30):
            bad = x.copy()
            bad[5] = (x[5].astype(np.float64) * scale).astype(dtype)
            with pytest.raises(ValueError, match=rf"{f.name}: w must be unit vectors "
                               rf".*w\[5\] = .* has norm \S+; 1 of 16 points"):
                fn(bad, *args)
            # C: value 0 at the bad row, the others the bits of the valid call
            tag, ct = ("f32", "float") if dtype == np.float32 else ("f64", "double")
            out = np.full(16, 7.0, dtype=dtype)
            keep = [np.array(a, dtype=dtype) for a in args]  # alive during the call
            cargs = [float(a) if a.ndim == 0 else ffi.cast(f"{ct} *", ffi.from_buffer(a)) for a in keep]
            status = getattr(lib, f"mcw_{f.name}_{tag}_n")(
                16, ffi.cast(f"{ct} *", ffi.from_buffer(bad)), *cargs,
                ffi.cast(f"{ct} *", ffi.from_buffer(out)))
            assert status == lib.MCW_ERR_INPUT
            assert out[5] == 0 and np.array_equal(np.delete(out, 5), np.delete(ref, 5))


def test_the_issue_example_raises_and_c_returns_zero():
    with pytest.raises(ValueError, match=r"w\[0\] = \[0.0, 0.0, 2.0\] has norm 2\b"):
        mcwarp.square_to_cosine_hemisphere_pdf([[0, 0, 2.0]])
    with pytest.raises(ValueError, match="w must be unit vectors"):
        mcwarp.square_to_phong_lobe_pdf([[0, 0, 2.0]], 10.0)
    assert mcwarp.square_to_phong_lobe_pdf([[0, 0, 1.0]], 10.0)[0] == pytest.approx(11 / (2 * math.pi))
    # the C batch kernel under Python: status MCW_ERR_INPUT, pdf 0 and inverse NaN written
    w = np.array([[0.0, 0.0, 2.0], [0.0, 0.0, 1.0]])
    p, u = np.full(2, 7.0), np.full((2, 2), 7.0)
    pw = ffi.cast("double *", ffi.from_buffer(w))
    assert lib.mcw_square_to_cosine_hemisphere_pdf_f64_n(2, pw, ffi.cast("double *", ffi.from_buffer(p))) == lib.MCW_ERR_INPUT
    assert lib.mcw_cosine_hemisphere_to_square_f64_n(2, pw, ffi.cast("double *", ffi.from_buffer(u))) == lib.MCW_ERR_INPUT
    assert p[0] == 0 and p[1] == pytest.approx(1 / math.pi) and np.all(np.isnan(u[0])) and np.all(np.isfinite(u[1]))


OFF_SUPPORT = {"disk": [[1.5, 0.3], [0.0, -2.0]], "square": [[1.5, 0.5], [-0.5, 0.5]],
               "symmetric_square": [[1.5, 0.0], [0.0, -3.0]], "triangle": [[0.8, 0.8], [-0.1, 0.5]],
               "interval": [1.5, -0.5], "symmetric_interval": [2.0, -1.5], "half_line": [-1.0],
               "hemisphere": [[0.0, 0.6, -0.8], [0.0, 0.0, -1.0]]}
# (sphere, line, plane, triangle_3d: no point of the ambient space is off a lobe's support
# by its domain alone; cones and lobes off their support: tests/test_api.py, test_warps.py)
BOUNDED = [w for w in WARPS if w.domain in OFF_SUPPORT]


@pytest.mark.parametrize("w", BOUNDED, ids=[w.stem for w in BOUNDED])
def test_pdf_is_zero_off_the_support_and_inverse_stays_in_the_square(w):
    """Points off the support: the pdf is 0 (bounded domains), the inverse a finite u in
    [0, 1 - ulp] (points are clamped onto the support's parametrisation)."""
    off = OFF_SUPPORT[w.domain]
    case = _case(w)
    for dtype in DTYPES:
        x = np.array(off, dtype=dtype)
        assert np.all(case.pdf(x) == 0), w.stem
        u = case.inverse(x)
        assert np.all(np.isfinite(u)) and np.all(u >= 0) and np.all(u < 1), (w.stem, u)


@pytest.mark.parametrize("w", WARPS, ids=WIDS)
def test_zero_points(w):
    case = _case(w)
    for dtype in DTYPES:
        u = np.empty((0, w.dim_in) if w.dim_in > 1 else (0,), dtype)
        x = case.forward(u)
        assert x.shape == ((0, w.dim_out) if w.dim_out > 1 else (0,)) and x.dtype == dtype
        assert case.pdf(x).shape == (0,)
        assert case.inverse(x).shape == u.shape


@pytest.mark.parametrize("w", WARPS, ids=WIDS)
def test_out_may_be_the_input_itself_but_no_other_overlap(w):
    case = _case(w)
    rng = np.random.default_rng(11)
    u = rng.random((300, w.dim_in) if w.dim_in > 1 else (300,))
    x = case.forward(u)
    for fn, a in ((case.forward, u), (case.pdf, x), (case.inverse, x)):
        ref = fn(a)
        if ref.shape == a.shape:  # same dims: in place is supported, bit for bit
            b = a.copy()
            assert fn(b, out=b) is b
            np.testing.assert_array_equal(b, ref)
            if len(a) > 2:  # a shifted view of the same memory is refused
                buf = np.concatenate([a[:1], a])
                with pytest.raises(ValueError, match="out overlaps the input"):
                    fn(buf[1:], out=buf[:-1])
        # an out= that is a view of the input's memory with another shape: refused
        flat = a.reshape(-1)
        if flat.size >= ref.size:
            view = flat[:ref.size].reshape(ref.shape)
            if view.shape != a.shape:
                with pytest.raises(ValueError, match="out overlaps the input"):
                    fn(a, out=view)


def test_more_than_2_31_points():
    """n > 2^31 without 2^31 points of memory: a zero-stride view of 2^31 + 3 points is
    refused for a wrong out= before any copy is made; the C entry points take n as size_t
    (n = 2^32 with NULL pointers is MCW_ERR_NULL, not n = 0 truncated to MCW_OK; n * dim
    beyond size_t is MCW_ERR_SIZE), and the pieces of threads= cover such an n exactly.
    A kernel call over 2^31 + 2^20 + 77 real points (aliased memory) is in
    tests/c/test_edges.c."""
    n = 2**31 + 3
    big = as_strided(np.zeros(2), shape=(n, 2), strides=(0, 8))
    with pytest.raises(ValueError, match=rf"out must have shape \({n}, 3\)"):
        mcwarp.square_to_uniform_sphere(big, out=np.empty((4, 3)))
    with pytest.raises(ValueError, match=rf"out must have shape \({n},\)"):
        mcwarp.square_to_uniform_disk_pdf(big, out=np.empty(4))
    for f in (lib.mcw_square_to_uniform_disk_f64_n, lib.mcw_square_to_cosine_hemisphere_pdf_f32_n,
              lib.mcw_interval_to_tent_f32_n):
        assert f(2**32, ffi.NULL, ffi.NULL) == lib.MCW_ERR_NULL
        assert f(2**31, ffi.NULL, ffi.NULL) == lib.MCW_ERR_NULL
        assert f(0, ffi.NULL, ffi.NULL) == lib.MCW_OK
    one = np.zeros(3)
    pa = ffi.cast("double *", ffi.from_buffer(one))
    for n_bad in (2**64 - 1, 2**63, (2**64 - 1) // 3 + 1, (2**64 - 1) // 24 + 1):
        assert lib.mcw_square_to_uniform_sphere_f64_n(n_bad, pa, pa) == lib.MCW_ERR_SIZE
    from mcwarp import _core
    for threads in (1, 2, 3, 7):
        bounds = _core._pieces(2**33 + 5, threads)
        assert bounds[0] == 0 and bounds[-1] == 2**33 + 5
        assert all(b > a for a, b in zip(bounds, bounds[1:]))
