"""Fuzz of the Python API with hypothesis (issue 11; docs/robustness.md, "Fuzzing").

Every registry warp's forward map, pdf and inverse, and every registry function, is
called with arbitrary arrays (dtypes float32 / float64 / int / bool / object / complex /
str, shapes with 0 points, a wrong last dimension, 1-D, 3-D, non-contiguous, Fortran
order, read-only, values NaN / Inf / huge / anywhere) and arbitrary parameters (valid
values, NaN, negative, huge, lists of the wrong length, strings, None).  Each call either
raises a ValueError / TypeError whose message names one of the arguments, or returns an
array of the right shape and dtype whose values are finite and of their documented kind
(forward: in the domain; pdf: >= 0; inverse: u in [0, 1)).  Nothing else is allowed:
no other exception, no crash.  Deterministic (derandomize=True) and bounded (max_examples).
"""
import inspect
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mcwarp
from cases import PARAM_VALUES

WARPS = mcwarp.registry()
FUNCTIONS = mcwarp.functions()
# (label, callable, dim_in, dim_out, params, kind, domain) for every batch entry
ENTRIES = []
for w in WARPS:
    ENTRIES.append((w.stem, w.forward, w.dim_in, w.dim_out, w.params, "forward", w.domain))
    ENTRIES.append((w.pdf_name, w.pdf, w.dim_out, 0, w.params, "pdf", w.domain))
    if w.has_inverse:
        ENTRIES.append((w.inverse_name, w.inverse, w.dim_out, w.dim_in, w.params, "inverse", w.domain))
for f in FUNCTIONS:
    ENTRIES.append((f.name, f.function, f.dim_in, 0, f.params, "function", None))

EDGE = [0.0, -0.0, 1.0, -1.0, 0.5, 1 - 2.0**-53, 1 + 2.0**-52, 5e-324, -5e-324, 1e-300,
        1e300, -1e300, math.inf, -math.inf, math.nan, 2.0, 1e-8, 3.4e38, 1e39]
values = st.one_of(st.floats(0, 1), st.sampled_from(EDGE), st.floats(allow_nan=True, allow_infinity=True))


def _param_strategy(p):
    """A parameter value: one of the valid test values, or something arbitrary."""
    valid = [v for _, v in PARAM_VALUES.get(p.name, [])]
    size = p.size
    bad = st.one_of(
        st.sampled_from(EDGE),
        st.lists(st.sampled_from(EDGE + [0.3]), min_size=0, max_size=size + 2),
        st.sampled_from([None, "x", [[1.0, 2.0]], np.full(size, np.nan), complex(1, 1)]),
        st.lists(values, min_size=size, max_size=size).map(lambda v: np.array(v).reshape(p.shape or ())),
    )
    return st.one_of(st.sampled_from(valid), bad) if valid else bad


@st.composite
def _point_array(draw, dim):
    """An array of points: a dtype, a shape (often (n, dim), sometimes wrong) and a layout."""
    n = draw(st.integers(0, 5))
    shape = draw(st.sampled_from([(n, dim), (n, dim), (n, dim), (dim,), (2, n, dim), (n, dim + 1),
                                  (n, max(dim - 1, 0)), (), (n,)]))
    size = int(np.prod(shape)) if shape else 1
    vals = draw(st.lists(values, min_size=size, max_size=size))
    dtype = draw(st.sampled_from(["float64", "float32", "float64", "float32", "int64", "bool",
                                  "object", "complex128", "float16", ">f8", "U3"]))
    base = np.array(vals, dtype=np.float64).reshape(shape)
    if dtype == "int64":
        arr = np.nan_to_num(base, nan=0, posinf=2, neginf=-2).clip(-5, 5).astype(np.int64)
    elif dtype == "U3":
        arr = base.astype("U3")
    else:
        with np.errstate(all="ignore"):
            arr = base.astype(dtype)
    layout = draw(st.sampled_from(["c", "c", "fortran", "strided", "readonly"]))
    if layout == "fortran":
        arr = np.asfortranarray(arr)
    elif layout == "strided" and arr.ndim >= 1:
        arr = np.repeat(arr, 2, axis=0)[::2]
    elif layout == "readonly":
        arr = arr.copy()
        arr.setflags(write=False)
    return arr


def _names(fn):
    """The argument names a message may name: the function's own, and dtype / out."""
    return [p for p in inspect.signature(fn).parameters] + ["dtype", "out"]


def _on_support(x, dim_in, kind, domain):
    """Rows of x on the support of a pdf / inverse / function (unit directions, points of
    the disk ...); off it the values are the edge table's business (docs/robustness.md):
    this test then only asks for no crash and the right shape and dtype."""
    xd = np.asarray(x, dtype=np.float64).reshape(-1, dim_in)
    with np.errstate(all="ignore"):
        if kind == "function" or domain in ("sphere", "hemisphere"):
            ok = np.abs(np.sum(xd**2, axis=-1) - 1) <= 1e-6
            return ok & (xd[:, 2] > 0) if domain == "hemisphere" else ok
        if domain == "disk":
            return np.sum(xd**2, axis=-1) <= 1
        if domain in ("interval", "square"):
            return np.all((xd >= 0) & (xd <= 1), axis=-1)
        if domain in ("symmetric_interval", "symmetric_square"):
            return np.all((xd >= -1) & (xd <= 1), axis=-1)
        if domain == "triangle":
            return (xd[:, 0] >= 0) & (xd[:, 1] >= 0) & (xd[:, 0] + xd[:, 1] <= 1)
        return np.isfinite(xd).all(axis=-1) & (np.abs(xd) < 1e10).all(axis=-1)


def _check_output(label, out, x, dim_in, dim_out, kind, domain):
    # a 1-D warp takes an array of any shape as its points; others (..., dim_in)
    lead = (x.shape or (1,)) if dim_in == 1 else x.shape[:-1]  # 0-d: one point, shape (1,)
    want_shape = lead + (dim_out,) if dim_out > 1 else lead
    assert out.shape == want_shape, (label, out.shape, x.shape)
    want = np.float32 if x.dtype == np.float32 or x.dtype == np.float16 else np.float64
    assert out.dtype == want, (label, out.dtype, x.dtype)
    if out.size == 0:
        return
    if kind != "forward":  # keep the rows on the support
        keep = _on_support(x, dim_in, kind, domain)
        out = out.reshape(keep.size, -1)[keep]
        x = np.asarray(x).reshape(keep.size, -1)[keep]
    assert np.all(np.isfinite(out)), (label, x, out)
    tol = 1e-5 if want == np.float32 else 1e-12
    if kind in ("pdf", "function"):
        assert np.all(out >= 0), (label, x, out)
    elif kind == "inverse":
        assert np.all((out >= 0) & (out < 1)), (label, x, out)
    elif domain in ("sphere", "hemisphere"):
        assert np.all(np.abs(np.sum(out.astype(np.float64) ** 2, axis=-1) - 1) <= tol), (label, out)
        if domain == "hemisphere":
            assert np.all(out[..., 2] > 0), (label, out)
    elif domain in ("interval", "square"):
        assert np.all((out >= 0) & (out <= 1)), (label, out)
    elif domain in ("symmetric_interval", "symmetric_square"):
        assert np.all((out >= -1) & (out <= 1)), (label, out)
    elif domain == "disk":
        assert np.all(np.sum(out.astype(np.float64) ** 2, axis=-1) <= 1 + tol), (label, out)


@pytest.mark.parametrize("entry", ENTRIES, ids=[e[0] for e in ENTRIES])
@settings(max_examples=10, derandomize=True, deadline=None, database=None,
          suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_fuzz_api(entry, data):
    label, fn, dim_in, dim_out, params, kind, domain = entry
    x = data.draw(_point_array(dim_in), label="x")
    args = [data.draw(_param_strategy(p), label=p.name) for p in params]
    kw = {}
    if data.draw(st.integers(0, 5), label="dtype?") == 0:
        kw["dtype"] = data.draw(st.sampled_from(["float32", "float64", "int32", "bogus"]), label="dtype")
    try:
        out = fn(x, *args, **kw)
    except (ValueError, TypeError) as exc:
        msg = str(exc)
        assert any(name in msg for name in _names(fn)), f"{label}: message names no argument: {msg}"
        return
    # success: the input was converted as documented and the output is of its kind
    xa = np.asarray(x)
    if "dtype" in kw:
        xa = xa.astype(kw["dtype"])
    elif xa.dtype.kind in "biu":
        xa = xa.astype(np.float64)
    _check_output(label, out, xa, dim_in, dim_out, kind, domain)


def test_dtype_not_a_dtype_names_the_argument():
    """Found by this fuzz: dtype='bogus' raised numpy's own TypeError ("data type 'bogus'
    not understood"), which names no argument of mcwarp's."""
    for w in WARPS:
        with pytest.raises(TypeError, match="dtype must be float32 or float64"):
            w.pdf(np.zeros((1, w.dim_out)), *[PARAM_VALUES[p.name][0][1] for p in w.params],
                  dtype="bogus")
