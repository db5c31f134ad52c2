"""Python functions that read like Python: real signatures, keywords, the type stub, byte order.

Every generated registry function is checked: its ``inspect.signature`` names the point and
the shape parameters in registry order, then the keyword-only ``out``, ``dtype`` and
``threads``;
positional and keyword calls give identical bits; byte-swapped input (``'>f8'`` on a
little-endian machine, as read from some files) gives the same bits as native input; and the
stub file that type checkers read (``mcwarp/__init__.pyi``) is the generated one and declares
every function with the same parameters.
"""
import ast
import inspect
import os

import numpy as np
import pytest

import mcwarp
from cases import CASES
from mcwarp import _docs

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FUNCTIONS = [(w, f) for w in mcwarp.registry() for f in (w.forward, w.pdf, w.inverse) if f is not None]


def _input(case, fn, dtype=np.float64):
    """Points a function accepts: u for the forward map, warped points for pdf and inverse."""
    w = case.warp
    u = np.random.default_rng(3).random((16,) if w.dim_in == 1 else (16, w.dim_in))
    u = (0.05 + 0.9 * u).astype(dtype)
    return u if fn is w.forward else case.forward(u)


@pytest.mark.parametrize("warp, fn", FUNCTIONS, ids=[f.__name__ for _, f in FUNCTIONS])
def test_signature_names_the_parameters_in_registry_order(warp, fn):
    sig = inspect.signature(fn)
    names = list(sig.parameters)
    assert names[1:-3] == [p.name for p in warp.params]
    assert names[-3:] == ["out", "dtype", "threads"]
    kinds = [p.kind for p in sig.parameters.values()]
    assert kinds[:-3] == [inspect.Parameter.POSITIONAL_OR_KEYWORD] * (len(names) - 3)
    assert kinds[-3:] == [inspect.Parameter.KEYWORD_ONLY] * 3
    for p in warp.params:
        assert sig.parameters[p.name].default is p.default
    assert fn.__name__ in mcwarp.__all__ and getattr(mcwarp, fn.__name__) is fn


@pytest.mark.parametrize("case", [c for c in CASES if c.warp.params], ids=lambda c: c.id)
def test_keyword_and_positional_calls_give_identical_bits(case):
    w = case.warp
    for fn in (w.forward, w.pdf, w.inverse):
        x = _input(case, fn)
        positional = fn(x, *case.params)
        keyword = fn(x, **case.kw)
        mixed = fn(x, case.params[0], **dict(list(case.kw.items())[1:]))
        assert np.all(np.isfinite(positional))
        np.testing.assert_array_equal(positional, keyword)
        np.testing.assert_array_equal(positional, mixed)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_byte_swapped_input_gives_the_same_bits(case, dtype):
    w = case.warp
    for fn in (w.forward, w.pdf, w.inverse):
        x = _input(case, fn, dtype)
        swapped = x.astype(x.dtype.newbyteorder())
        assert swapped.dtype != x.dtype
        native = fn(x, *case.params)
        got = fn(swapped, *case.params)
        assert got.dtype == np.dtype(dtype) and np.all(np.isfinite(native))
        np.testing.assert_array_equal(got, native)


def test_defaults_are_used_when_a_parameter_is_omitted():
    """A parameter with a registry default (x_max = inf) may be left out."""
    with_default = [(w, p) for w in mcwarp.registry() for p in w.params
                    if p.default is not inspect.Parameter.empty]
    for w, p in with_default:
        case = next(c for c in CASES if c.warp is w)
        u = np.random.default_rng(0).random(8 if w.dim_in == 1 else (8, w.dim_in))
        given = {k: v for k, v in case.kw.items() if k != p.name}
        np.testing.assert_array_equal(w.forward(u, **given), w.forward(u, **given, **{p.name: p.default}))


def test_the_stub_is_the_generated_one():
    with open(_docs.STUB) as fh:
        assert fh.read() == _docs.stub(), "mcwarp/__init__.pyi is stale: run `make docs`"
    assert os.path.exists(os.path.join(os.path.dirname(_docs.STUB), "py.typed"))


def test_the_stub_declares_every_function_with_its_parameters():
    tree = ast.parse(open(_docs.STUB).read())
    defs = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    for name in mcwarp.__all__:
        obj = getattr(mcwarp, name)
        if not callable(obj) or isinstance(obj, type):
            continue
        assert name in defs, f"{name} missing from the stub"
        args = defs[name].args
        stub_names = [a.arg for a in args.args] + [a.arg for a in args.kwonlyargs]
        assert stub_names == list(inspect.signature(obj).parameters), name
