"""The registry is the one list of warps: check that everything it drives exists."""
import os
import re

import numpy as np
import pytest

import mcwarp
from mcwarp._mcwarp import lib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WARPS = mcwarp.registry()


def test_registry_is_not_empty_and_unique():
    stems = [w.stem for w in WARPS]
    assert len(stems) >= 8
    assert len(set(stems)) == len(stems)


@pytest.mark.parametrize("warp", WARPS, ids=lambda w: w.stem)
def test_every_entry_has_both_precisions_batch_python_pdf_and_inverse(warp):
    names = [warp.stem, warp.pdf_name] + ([warp.inverse_name] if warp.has_inverse else [])
    assert warp.pdf_name == warp.stem + "_pdf"
    assert warp.has_inverse, f"{warp.stem} has no inverse"  # every warp so far has one
    for name in names:
        for tag in ("f32", "f64"):
            assert hasattr(lib, f"mcw_{name}_{tag}_n"), f"mcw_{name}_{tag}_n missing"
        assert callable(getattr(mcwarp, name)), f"mcwarp.{name} missing"
        assert name in mcwarp.__all__
    assert warp.forward is getattr(mcwarp, warp.stem)
    assert warp.pdf is getattr(mcwarp, warp.pdf_name)
    assert warp.inverse is getattr(mcwarp, warp.inverse_name)


@pytest.mark.parametrize("warp", WARPS, ids=lambda w: w.stem)
def test_scalar_inline_functions_exist_in_the_module_header(warp):
    """The scalar forms are static inline in mcwarp/<module>.h's body, one source for
    both precisions (MCW_FN), so the C name of each is mcw_<name>_f32 / _f64."""
    header = open(os.path.join(ROOT, "csrc", "mcwarp", warp.module + ".h")).read()
    bodies = sorted(set(re.findall(r'#include "mcwarp/impl/(\w+\.inl)"', header)))
    assert bodies, f"mcwarp/{warp.module}.h includes no body"
    body = "".join(open(os.path.join(ROOT, "csrc", "mcwarp", "impl", b)).read() for b in bodies)
    names = [warp.stem, warp.pdf_name, warp.inverse_name]
    for name in names:
        assert re.search(rf"MCW_FN\(mcw_{name}\)\(", body), f"{name} not in {bodies}"


@pytest.mark.parametrize("warp", WARPS, ids=lambda w: w.stem)
def test_docstrings_name_the_measure_and_siblings(warp):
    measure = {"length": "per unit length", "area": "per unit area", "solid_angle": "per unit solid angle"}[warp.measure]
    for f in (warp.forward, warp.pdf, warp.inverse):
        assert measure in f.__doc__ or f is warp.inverse
        others = {warp.stem, warp.pdf_name, warp.inverse_name} - {f.__name__}
        for o in others:
            assert f"mcwarp.{o}" in f.__doc__
        for p in warp.params:
            assert p.name in f.__doc__


def test_readme_api_table_is_the_generated_one():
    from mcwarp import _docs
    readme = open(os.path.join(ROOT, "README.md")).read()
    assert _docs.block() in readme, "README.md's warp table is stale: run `make docs`"
    for w in WARPS:
        assert f"`{w.stem}`" in readme, f"README API table lacks {w.stem}"


def test_parameters_have_ranges_and_ids():
    assert set(mcwarp.PARAMS) >= {"exponent", "axis", "half_angle"}
    ids = [p.id for p in mcwarp.PARAMS.values()]
    assert len(set(ids)) == len(ids)
    for p in mcwarp.PARAMS.values():
        assert p.size in (1, 2, 3, 4, 9) and p.range


def test_version_matches_c_header():
    common = open(os.path.join(ROOT, "csrc", "mcwarp", "common.h")).read()
    parts = [re.search(rf"#define MCW_VERSION_{k} (\d+)", common).group(1) for k in ("MAJOR", "MINOR", "PATCH")]
    assert mcwarp.__version__ == ".".join(parts)
