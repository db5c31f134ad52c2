"""Generate README.md's warp table from the registry (``make docs``).

The table sits between the markers ``<!-- registry-table:begin -->`` and
``<!-- registry-table:end -->``; ``tests/test_registry.py`` checks that README.md
holds exactly what this module generates, so the docs cannot drift from the code.
"""
from __future__ import annotations

import pathlib
import sys

from ._core import REGISTRY

BEGIN = "<!-- registry-table:begin -->"
END = "<!-- registry-table:end -->"
_MEASURE = {"area": "area", "solid_angle": "solid angle"}


def table():
    """The Markdown table of every registry warp."""
    lines = [
        "| forward map (`mcwarp.<stem>`, C `mcw_<stem>_f32/_f64[_n]`) | samples | pdf measure "
        "| parameters | inverse | C header |",
        "|---|---|---|---|---|---|",
    ]
    for w in REGISTRY:
        params = ", ".join(f"`{p.name}`: {p.range}" for p in w.params) or "none"
        inverse = f"`{w.inverse_name}`" if w.has_inverse else "none"
        lines.append(
            f"| `{w.stem}` | {w.doc} | {_MEASURE[w.measure]} (`{w.pdf_name}`) | {params} "
            f"| {inverse} | `mcwarp/{w.module}.h` |"
        )
    return "\n".join(lines)


def block():
    return f"{BEGIN}\n{table()}\n{END}"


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
