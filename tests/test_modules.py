"""Only what a scene needs (issue 10, item 2): `make lib MODULES=... PRECISIONS=...` builds
those modules and precisions and nothing else, rebuilds when the list changes, refuses
unknown names; `make amalgamate MODULES=...` writes one header of just those modules that
compiles alone and gives the library's bits; README lists the real modules.

The symbols a module should bring are those its object defines in the all-modules build
(build/all/<module>.o, the same sources without selection), so the check does not depend on
a hand-kept list; the registry (mcwarp.registry()) is checked against them too.
"""
import os
import re
import shutil
import subprocess
import sys

import pytest

import mcwarp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python", "mcwarp"))
import _amalgamate  # noqa: E402  (the script, standard library only)

CC = os.environ.get("CC", "cc")
CWARN = "-std=c99 -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror".split()
CFLAGS_FP = "-O3 -ffp-contract=off -fno-math-errno -fno-trapping-math".split()
MODULES = _amalgamate.modules()


def _make(*args, check=True):
    r = subprocess.run(["make", "--no-print-directory", f"CC={CC}", *args], cwd=ROOT,
                       capture_output=True, text=True)
    if check and r.returncode:
        raise AssertionError(f"make {' '.join(args)} failed:\n{r.stdout}\n{r.stderr}")
    return r


def _defined(path):
    """Global symbols defined in an object or archive."""
    out = subprocess.run(["nm", "-g", "--defined-only", path], check=True, capture_output=True,
                         text=True).stdout
    return {l.split()[-1] for l in out.splitlines() if len(l.split()) == 3}


def _undefined(path):
    out = subprocess.run(["nm", "-u", path], check=True, capture_output=True, text=True).stdout
    return {l.split()[-1] for l in out.splitlines() if l.strip() and ":" not in l}


@pytest.fixture(scope="module")
def all_objects():
    """module -> the global symbols of build/all/<module>.o (registry included)."""
    _make("build/all/libmcwarp.a")
    return {m: _defined(os.path.join(ROOT, "build", "all", m + ".o")) for m in MODULES + ["registry"]}


def _expected(all_objects, mods, precisions=("f32", "f64")):
    want = set(all_objects["registry"])
    for m in mods:
        want |= all_objects[m]
    drop = {"f32", "f64"} - set(precisions)
    return {s for s in want if not any(re.search(rf"_{p}(_n)?$", s) for p in drop)}


def test_module_list_is_the_sources():
    assert MODULES == sorted(set(MODULES)) and "registry" not in MODULES
    for m in MODULES:
        assert os.path.exists(os.path.join(ROOT, "csrc", "mcwarp", m + ".h")), m
    assert {w.module for w in mcwarp.registry()} <= set(MODULES)
    assert _amalgamate.inline_deps("cone") == ["frame"]
    assert _amalgamate.inline_deps("cosine") == ["disk"]


def test_every_registry_kernel_is_in_its_module(all_objects):
    for w in mcwarp.registry():
        names = [w.stem, w.pdf_name] + ([w.inverse_name] if w.inverse_name else [])
        for n in names:
            for p in ("f32", "f64"):
                assert f"mcw_{n}_{p}_n" in all_objects[w.module], (n, p, w.module)


@pytest.mark.parametrize("bad, message", [
    (["MODULES=cosine nosuch"], "unknown module(s) in MODULES: nosuch"),
    (["MODULES="], "MODULES is empty"),
    (["PRECISIONS=f16"], "unknown precision(s) in PRECISIONS: f16"),
])
def test_unknown_names_are_a_make_error(tmp_path, bad, message):
    r = _make("lib", f"BUILD={tmp_path}", *bad, check=False)
    assert r.returncode != 0
    assert message in r.stderr
    if "MODULES" in bad[0]:
        assert "valid names: " + " ".join(MODULES) in r.stderr
    assert not os.path.exists(tmp_path / "libmcwarp.a")


@pytest.mark.parametrize("mods, precisions", [  # modules quick to compile
    (["cosine"], ["f32", "f64"]),
    (["frame", "mis", "tabulated"], ["f64"]),
    (["cosine", "estimator", "sobol"], ["f32"]),
])
def test_lib_holds_the_selected_modules_only(tmp_path, all_objects, mods, precisions):
    _make("lib", f"BUILD={tmp_path}", "MODULES=" + " ".join(reversed(mods)),
          "PRECISIONS=" + " ".join(precisions))
    lib = str(tmp_path / "libmcwarp.a")
    have = _defined(lib)
    want = _expected(all_objects, mods, precisions)
    assert have == want, (sorted(have - want)[:10], sorted(want - have)[:10])
    for m in set(MODULES) - set(mods):
        assert not have & all_objects[m], m
    for p in {"f32", "f64"} - set(precisions):
        assert not [s for s in have if re.search(rf"_{p}(_n)?$", s)]
    # self-contained: nothing of mcwarp is left for another module to define
    assert not {s for s in _undefined(lib) if s.startswith("mcw")} - have
    # the runtime registry lists just these modules' warps
    exe = str(tmp_path / "test_select")
    subprocess.run([CC, *CWARN, "-I", "csrc", "tests/c/test_select.c", lib, "-lm", "-o", exe],
                   cwd=ROOT, check=True)
    count = sum(w.module in mods for w in mcwarp.registry())
    subprocess.run([exe, f"--count={count}", *mods], check=True, capture_output=True)


def test_lib_follows_the_module_list(tmp_path, all_objects):
    """The issue's case (a second `make lib` with another list kept the first one's modules),
    with modules quick to compile."""
    lib = str(tmp_path / "libmcwarp.a")
    _make("lib", f"BUILD={tmp_path}", "MODULES=cosine frame multijitter")
    assert _defined(lib) == _expected(all_objects, ["cosine", "frame", "multijitter"])
    r = _make("lib", f"BUILD={tmp_path}", "MODULES=mis cosine")
    assert _defined(lib) == _expected(all_objects, ["mis", "cosine"])
    assert "csrc/mis.c" in r.stdout and "csrc/registry.c" in r.stdout
    assert "csrc/cosine.c" not in r.stdout  # a module's object does not depend on the list
    r = _make("lib", f"BUILD={tmp_path}", "MODULES=cosine mis")  # the same set: nothing to do
    assert " -c csrc/" not in r.stdout and "ar rcs" not in r.stdout
    r = _make("lib", f"BUILD={tmp_path}", "MODULES=cosine mis", "PRECISIONS=f32")
    assert "csrc/cosine.c" in r.stdout
    assert _defined(lib) == _expected(all_objects, ["mis", "cosine"], ["f32"])


@pytest.fixture(scope="module")
def amalgamation(tmp_path_factory):
    d = tmp_path_factory.mktemp("amalgamate")
    _make("amalgamate", "MODULES=cosine cone", f"OUT={d / 'mcwarp.h'}")
    return d


def _compilers():
    return [CC] + (["clang"] if shutil.which("clang") and CC != "clang" else [])


def _tree_compiles(cc):
    """Whether the source tree's headers of these modules compile with cc under CWARN."""
    src = '#include "mcwarp/cosine.h"\n#include "mcwarp/cone.h"\n#include "mcwarp/batch.h"\n'
    return subprocess.run([cc, *CWARN, "-I", os.path.join(ROOT, "csrc"), "-x", "c", "-fsyntax-only",
                           "-"], input=src, capture_output=True, text=True).returncode == 0


@pytest.mark.parametrize("impl", [False, True])
def test_amalgamation_compiles_alone(amalgamation, impl):
    """C99 and every warning an error, included twice in one TU, with and without the
    implementation; with clang too where installed (the tree's headers compile under both,
    tests/test_install.py and `make test-c CC=clang`, so both must accept it)."""
    src = '#include "mcwarp.h"\n#include "mcwarp.h"\nint main(void) { return 0; }\n'
    for cc in _compilers():
        assert _tree_compiles(cc), f"{cc} rejects the source tree's headers"
        r = subprocess.run([cc, *CWARN, "-O0", *(["-DMCWARP_IMPLEMENTATION"] if impl else []),
                            "-I", str(amalgamation), "-x", "c", "-", "-lm",
                            "-o", str(amalgamation / "alone")],
                           input=src, capture_output=True, text=True)
        assert r.returncode == 0, (cc, r.stderr[:2000])
        syms = _defined(str(amalgamation / "alone"))
        kernels = {s for s in syms if s.startswith("mcw_") and s.endswith("_n")}
        if impl:
            assert "mcw_square_to_uniform_cone_axis_f32_n" in kernels
            assert "mcw_cosine_hemisphere_to_square_f64_n" in kernels
        else:
            assert not kernels


def test_amalgamation_has_no_other_module(amalgamation, all_objects):
    text = (amalgamation / "mcwarp.h").read_text()
    deps = set(_amalgamate.closure(["cosine", "cone"]))
    assert deps == {"cosine", "cone", "disk", "frame"}
    for m in MODULES:
        for s in all_objects[m]:
            base = re.sub(r"(_pdf)?_f(32|64)(_n)?$", "", s)
            if m in ("cosine", "cone"):  # kernel names are pasted (MCW_FN_N): their stems
                assert re.search(rf"\b{base[len('mcw_'):]}\b", text), s
            elif m in deps:  # inline functions only: no compiled kernel
                assert s not in text, (m, s)
            else:  # nothing at all: no function, inline or compiled, no registry line
                assert not re.search(rf"\b{base}\b", text), (m, base)
    for w in mcwarp.registry():
        if w.module not in ("cosine", "cone"):
            assert not re.search(rf"\bX\({w.stem},", text), w.stem
    assert "mcw_sobol" not in text and "MCW_REGISTRY_MICROFACET" not in text


def test_amalgamation_gives_the_library_bits(tmp_path, amalgamation, all_objects):
    """The same calls through a one-TU program (linked with -lm only) and through the library
    (the all-modules one, already built): the same statuses and output bits."""
    outs = []
    for args in (["-DUSE_AMALGAMATION", "-I", str(amalgamation), "tests/c/amalgamate_bits.c"],
                 ["-I", "csrc", "tests/c/amalgamate_bits.c", "build/all/libmcwarp.a"]):
        exe = str(tmp_path / f"bits{len(outs)}")
        subprocess.run([CC, *CWARN, *CFLAGS_FP, *args, "-lm", "-o", exe], cwd=ROOT, check=True)
        outs.append(subprocess.run([exe], check=True, capture_output=True, text=True).stdout)
    amalg, lib = ([l for l in o.splitlines() if not l.startswith("registry")] for o in outs)
    assert amalg == lib
    assert "".join(amalg).count("status 0 hash") == 12
    assert "cone_bad_half_angle f32 status -" in outs[0]
    count = sum(w.module in ("cosine", "cone") for w in mcwarp.registry())
    assert f"registry {count} warps" in outs[0] and f"registry {len(mcwarp.registry())} warps" in outs[1]


def test_amalgamation_of_every_module_compiles(tmp_path):
    out = tmp_path / "mcwarp.h"
    assert _amalgamate.main(["--out", str(out), *MODULES]) == 0
    r = subprocess.run([CC, *CWARN, "-DMCWARP_IMPLEMENTATION", "-DMCW_NO_F64", "-I", str(tmp_path),
                        "-x", "c", "-fsyntax-only", "-"], input='#include "mcwarp.h"\n',
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[:2000]
    with pytest.raises(SystemExit, match="valid names"):
        _amalgamate.amalgamate(["cosine", "nosuch"])


def test_readme_lists_the_modules():
    text = open(os.path.join(ROOT, "README.md")).read()
    sec = text[text.index("<!-- modules-table -->"):text.index("<!-- /modules-table -->")]
    rows = re.findall(r"^\| `(\w+)`[^|]*\| ([^|]*) \|", sec, re.M)
    assert [m for m, _ in rows] == MODULES + ["registry"]
    for m, deps in rows:
        if m != "registry":
            assert deps.strip() == (" ".join(_amalgamate.inline_deps(m)) or "-"), m
    assert "make module-sizes" in sec and "make amalgamate" in text
