"""Generate README.md's warp table and the type stub from the registry (``make docs``).

The table sits between the markers ``<!-- registry-table:begin -->`` and
``<!-- registry-table:end -->``; the stub is ``python/mcwarp/__init__.pyi`` (with the
``py.typed`` marker beside it), so that type checkers and editors see every generated
function with its parameters.  ``tests/test_registry.py`` checks that README.md and the
stub hold exactly what this module generates, so neither can drift from the code.
"""
from __future__ import annotations

import inspect
import pathlib
import sys

from ._core import _NO_DEFAULT, DIRECTION_DOMAINS, FUNCTIONS, REGISTRY

STUB = pathlib.Path(__file__).with_name("__init__.pyi")

BEGIN = "<!-- registry-table:begin -->"
END = "<!-- registry-table:end -->"
_MEASURE = {"length": "length", "area": "area", "solid_angle": "solid angle"}


def table():
    """The Markdown table of every registry warp."""
    lines = [
        "| forward map (`mcwarp.<stem>`, C `mcw_<stem>_f32/_f64[_n]`) | samples | pdf measure "
        "| parameters | inverse | C header |",
        "|---|---|---|---|---|---|",
    ]
    for w in REGISTRY:
        params = ", ".join(f"`{p.name}`: {p.range}"
                           + ("" if p.default is _NO_DEFAULT else f" (default {p.default})")
                           for p in w.params) or "none"
        inverse = f"`{w.inverse_name}`" if w.has_inverse else "none"
        # directions: the pdf and inverse take unit vectors only (| |w|^2 - 1 | <= 2^-10)
        unit = "; unit `w`" if w.domain in DIRECTION_DOMAINS else ""
        lines.append(
            f"| `{w.stem}` | {w.doc} | {_MEASURE[w.measure]} (`{w.pdf_name}`{unit}) | {params} "
            f"| {inverse} | `mcwarp/{w.module}.h` |"
        )
    if FUNCTIONS:
        lines += ["", "| function (`mcwarp.<name>`, C `mcw_<name>_f32/_f64[_n]`) | computes "
                  "| point | parameters | C header |", "|---|---|---|---|---|"]
        for f in FUNCTIONS:
            params = ", ".join(f"`{p.name}`" for p in f.params) or "none"
            lines.append(f"| `{f.name}` | {f.doc} | ({'..., ' if f.dim_in > 1 else ''}{f.dim_in}) "
                         f"| {params} | `mcwarp/{f.module}.h` |")
    return "\n".join(lines)


def block():
    return f"{BEGIN}\n{table()}\n{END}"


def _stub_function(fn, params, point):
    """One stub line for a generated registry function."""
    args = [f"{point}: npt.ArrayLike"]
    for p in params:
        kind = "float" if p.size == 1 else ("float | npt.ArrayLike" if p.scalar_ok else "npt.ArrayLike")
        args.append(f"{p.name}: {kind}" + ("" if p.default is _NO_DEFAULT else " = ..."))
    args += ["*", "out: np.ndarray | None = ...", "dtype: npt.DTypeLike = ...",
             "threads: int | str | None = ..."]
    return f"def {fn.__name__}({', '.join(args)}) -> np.ndarray: ..."


def _stub_plain(name, fn, indent="", method=False):
    """A stub line for a hand-written function, from its signature (arguments untyped)."""
    parts, star = [], False
    params = list(inspect.signature(fn).parameters.values())
    for k, p in enumerate(params):
        if method and k == 0:
            parts.append(p.name)
            continue
        if p.kind is p.VAR_POSITIONAL:
            parts.append("*" + p.name + ": Any")
            star = True
            continue
        if p.kind is p.VAR_KEYWORD:
            parts.append("**" + p.name + ": Any")
            continue
        if p.kind is p.KEYWORD_ONLY and not star:
            parts.append("*")
            star = True
        text = p.name + ": Any"
        if p.default is not p.empty:
            text += " = ..."
        parts.append(text)
    ret = "None" if name == "__init__" else "Any"
    return f"{indent}def {name}({', '.join(parts)}) -> {ret}: ..."


def _stub_class(name, cls):
    """A stub of a hand-written class: its public methods (untyped) and properties."""
    lines = [f"class {name}:"]
    members = {}
    for base in reversed([b for b in cls.__mro__ if b is not object]):
        members.update(vars(base))
    for attr, value in sorted(members.items()):
        if attr.startswith("_") and attr not in ("__init__", "__len__", "__add__", "__iadd__",
                                                 "__getitem__"):
            continue
        if isinstance(value, property):
            lines.append(f"    @property\n    def {attr}(self) -> Any: ...")
        elif isinstance(value, (staticmethod, classmethod)):
            deco = "staticmethod" if isinstance(value, staticmethod) else "classmethod"
            lines.append(f"    @{deco}\n" + _stub_plain(attr, value.__func__, "    ",
                                                         method=deco == "classmethod"))
        elif inspect.isfunction(value):
            lines.append(_stub_plain(attr, value, "    ", method=True))
    if len(lines) == 1:
        lines.append("    ...")
    return "\n".join(lines)


def stub():
    """The text of ``mcwarp/__init__.pyi``."""
    import mcwarp

    lines = ['"""Type stub of mcwarp, generated by `make docs` (python -m mcwarp._docs) from the',
             'registry: do not edit."""', "from typing import Any", "",
             "import numpy as np", "import numpy.typing as npt", "",
             "from ._core import FUNCTIONS as FUNCTIONS, PARAMS as PARAMS, Function as Function, "
             "Param as Param, Warp as Warp", "",
             "__version__: str",
             "#: Tolerance on | |w|^2 - 1 | of the direction arguments of pdfs and inverses (2^-10).",
             "UNIT_TOLERANCE: float", "", "def registry() -> tuple[Warp, ...]: ...",
             "def functions() -> tuple[Function, ...]: ...", ""]
    skip = ("registry", "functions", "Warp", "Function", "Param", "PARAMS", "FUNCTIONS", "__version__",
            "UNIT_TOLERANCE")
    hand = sorted(n for n in mcwarp.__all__ if n not in mcwarp._core.exported_functions()
                  and n not in skip)
    for name in hand:
        obj = getattr(mcwarp, name)
        if inspect.isclass(obj):
            lines.append(_stub_class(name, obj))
        else:
            lines.append(_stub_plain(name, obj))
    lines.append("")
    for w in REGISTRY:
        for fn in (w.forward, w.pdf, w.inverse):
            if fn is None:
                continue
            point = next(iter(inspect.signature(fn).parameters))
            lines.append(_stub_function(fn, w.params, point))
    for f in FUNCTIONS:
        point = next(iter(inspect.signature(f.function).parameters))
        lines.append(_stub_function(f.function, f.params, point))
    return "\n".join(lines) + "\n"


def update_stub(path=STUB):
    """Rewrite the stub; return True if it changed."""
    p = pathlib.Path(path)
    new = stub()
    old = p.read_text() if p.exists() else None
    if new != old:
        p.write_text(new)
    return new != old


def update(path):
    """Rewrite the table in the file at ``path``; return True if it changed."""
    p = pathlib.Path(path)
    text = p.read_text()
    start, stop = text.index(BEGIN), text.index(END) + len(END)
    new = text[:start] + block() + text[stop:]
    if new != text:
        p.write_text(new)
    return new != text


if __name__ == "__main__":
    changed = update(sys.argv[1] if len(sys.argv) > 1 else "README.md")
    print("README.md table " + ("updated" if changed else "already up to date"))
    print(f"{STUB.name} " + ("updated" if update_stub() else "already up to date"))
