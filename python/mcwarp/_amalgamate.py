"""The C modules of mcwarp: their dependencies, one stb-style header of a subset, their size.

Run with the system python3 (standard library only), from the repository root or anywhere:

    python3 python/mcwarp/_amalgamate.py --out build/amalgamate/mcwarp.h cosine cone
    python3 python/mcwarp/_amalgamate.py --list      # module, inline dependencies
    python3 python/mcwarp/_amalgamate.py --sizes     # README's table of object sizes

`make amalgamate MODULES="cosine cone" [OUT=path]` and `make module-sizes` call it.

A module is a compiled source csrc/<module>.c (registry.c excepted) with its public header
csrc/mcwarp/<module>.h.  Its *inline dependencies* are the other modules whose headers its
header includes (cone.h includes frame.h): their inline functions come along, never their
compiled kernels.  No compiled module calls another's compiled code (every one needs only
registry.c), so the kernels of a build are exactly those of the modules named.

The amalgamated header is the real files with their `#include "mcwarp/..."` lines expanded
(a file with an include guard once, the per-precision bodies each time they are included):
    part 1, always: the public headers of the named modules and of their inline dependencies,
            and mcwarp/batch.h, whose prototypes list only the named modules' kernels;
    part 2, under MCWARP_IMPLEMENTATION: csrc/<module>.c of the named modules and
            csrc/registry.c (the runtime table of just those warps, the ISA dispatch).
The registry (mcwarp/registry.h) is cut down to the named modules' lines, and the declaration
lists of the modules that are not named are dropped, so the file names no other module.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSRC = os.path.join(ROOT, "csrc")
INC = os.path.join(CSRC, "mcwarp")
# The project's pinned flags (Makefile CWARN and CFLAGS_FP).
CWARN = "-std=c99 -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror".split()
CFLAGS_FP = "-O3 -ffp-contract=off -fno-math-errno -fno-trapping-math".split()


def modules() -> list[str]:
    """Every module: csrc/<name>.c except registry.c, sorted."""
    return sorted(f[:-2] for f in os.listdir(CSRC) if f.endswith(".c") and f != "registry.c")


def _includes(path: str) -> list[str]:
    with open(path) as f:
        return re.findall(r'^\s*#\s*include\s+"([^"]+)"', f.read(), re.M)


def inline_deps(module: str) -> list[str]:
    """The modules whose headers mcwarp/<module>.h includes, directly or not (sorted)."""
    mods, seen, todo = set(modules()), set(), [f"mcwarp/{module}.h"]
    while todo:
        inc = todo.pop()
        for sub in _includes(os.path.join(CSRC, inc)):
            if sub not in seen:
                seen.add(sub)
                todo.append(sub)
    return sorted(m for m in mods if m != module and f"mcwarp/{m}.h" in seen)


def closure(selected: list[str]) -> list[str]:
    """The named modules and their inline dependencies."""
    out = set(selected)
    for m in selected:
        out.update(inline_deps(m))
    return sorted(out)


# ---- text filters: the registry and the declaration lists cut down to the named modules ----

def _macro_blocks(text: str):
    """(start, end, name, body) of every `#define NAME...` with its continuation lines."""
    for m in re.finditer(r"^#define (\w+)(?:\([^)]*\))?(?:[^\n]*\\\n)*[^\n]*\n", text, re.M):
        yield m.start(), m.end(), m.group(1), m.group(0)


def _filter_registry(text: str, compiled: list[str]) -> str:
    """registry.h with only the compiled modules' MCW_REGISTRY_* / MCW_FUNCTIONS_* lists, and
    MCW_REGISTRY / MCW_FUNCTIONS the union of just those."""
    out, pos, kept = [], 0, {"MCW_REGISTRY": [], "MCW_FUNCTIONS": []}
    for start, end, name, body in _macro_blocks(text):
        m = re.match(r"(MCW_REGISTRY|MCW_FUNCTIONS)(?:_(\w+))?$", name)
        if not m:
            continue
        kind, part = m.group(1), m.group(2)
        out.append(text[pos:start])
        pos = end
        if part is None:  # the union: rewritten from the modules kept
            arg = "X" if kind == "MCW_REGISTRY" else "F"
            parts = [p for p in kept[kind] if p.lower() in compiled]
            out.append(f"#define {kind}({arg})" + "".join(f" {kind}_{p}({arg})" for p in parts)
                       + "\n")
            continue
        owners = set(re.findall(r"\b[XF]\(\s*\w+,\s*(\w+),", body)) or {part.lower()}
        if owners & set(compiled):
            out.append(body)
            kept[kind].append(part)
    out.append(text[pos:])
    return re.sub(r"\n{3,}", "\n\n", "".join(out))  # the gaps the dropped lists leave


def _owner_of(name: str) -> str | None:
    """The module whose csrc/<module>.c defines the batch function `name`."""
    owners = [m for m in modules()
              if re.search(r"\b%s\b" % re.escape(name), open(os.path.join(CSRC, m + ".c")).read())]
    return owners[0] if len(owners) == 1 else None


def _filter_protos(text: str, compiled: list[str]) -> str:
    """protos.h without the declaration lists of the modules not compiled."""
    def keep(line: str) -> bool:
        m = (re.match(r'\s*#\s*include\s+"mcwarp/impl/(\w+)_protos\.h"', line)
             or re.match(r"\s*MCW__(\w+)_PROTOS(?:_ONCE)?\s*$", line))
        return not m or m.group(1).lower() not in modules() or m.group(1).lower() in compiled
    return "".join(l for l in text.splitlines(True) if keep(l))


def _filter_extra_protos(text: str, compiled: list[str]) -> str:
    """batch_macros.h's MCW__EXTRA_PROTOS with only the compiled modules' declarations."""
    for start, end, name, body in _macro_blocks(text):
        if name != "MCW__EXTRA_PROTOS":
            continue
        decls = [d for d in body.split("\n", 1)[1].replace("\\\n", "\n").split(";") if d.strip()]
        kept = []
        for d in decls:
            fn = re.search(r"MCW_FN_N\((\w+)\)", d)
            owner = _owner_of(fn.group(1)) if fn else None
            if owner is None:
                raise SystemExit(f"_amalgamate: no owner module for declaration {d.strip()!r}")
            if owner in compiled:
                kept.append(" ".join(d.split()) + ";")
        new = "#define MCW__EXTRA_PROTOS" + "".join(" \\\n    " + k for k in kept) + "\n"
        return text[:start] + new + text[end:]
    raise SystemExit("_amalgamate: MCW__EXTRA_PROTOS not found in impl/batch_macros.h")


def _filter_registry_c(text: str, compiled: list[str]) -> str:
    """registry.c without its default list of every module and the table rows of the others."""
    text = re.sub(r"#ifndef MCW_SELECT_MODULES\n(?:#define MCW_HAVE_\w+ 1\n)+#endif\n", "", text)

    def row(m: re.Match) -> str:
        return m.group(0) if m.group(1).lower() in compiled else ""
    return re.sub(r"#if defined\(MCW_HAVE_(\w+)\) && MCW_HAVE_\1\n(?:(?!#endif).*\n)*?#endif\n",
                  row, text)


def _guard(text: str) -> str | None:
    """The include guard of a file: `#ifndef G` / `#define G` as its first directives, and the
    `#endif` closing that `#ifndef` its last one (a guard around the whole file)."""
    code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    d = re.findall(r"^\s*#\s*(\w+)[ \t]*(\w*)", code, re.M)
    if len(d) < 3 or d[0][0] != "ifndef" or d[1] != ("define", d[0][1]):
        return None
    depth = 0
    for i, (kw, _) in enumerate(d):
        depth += kw in ("if", "ifdef", "ifndef")
        depth -= kw == "endif"
        if depth == 0:
            return d[0][1] if i == len(d) - 1 else None
    return None


class _Expander:
    def __init__(self, compiled: list[str]):
        self.compiled, self.done = compiled, set()

    def text(self, rel: str, path: str) -> str:
        with open(path) as f:
            text = f.read()
        if rel == "mcwarp/registry.h":
            text = _filter_registry(text, self.compiled)
        elif rel == "mcwarp/impl/protos.h":
            text = _filter_protos(text, self.compiled)
        elif rel == "mcwarp/impl/batch_macros.h":
            text = _filter_extra_protos(text, self.compiled)
        elif rel == "registry.c":
            text = _filter_registry_c(text, self.compiled)
        return text

    def expand(self, rel: str, path: str) -> str:
        if _guard(open(path).read()):
            if rel in self.done:
                return ""
            self.done.add(rel)
        out = [f"/* ---- {rel} ---- */\n"]
        for line in self.text(rel, path).splitlines(True):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m:
                out.append(line)
                continue
            sub = os.path.join(CSRC, m.group(1))
            if not os.path.exists(sub):
                raise SystemExit(f"_amalgamate: {rel} includes {m.group(1)}, not found in csrc/")
            out.append(self.expand(m.group(1), sub))
        return "".join(out)


def amalgamate(selected: list[str]) -> str:
    """The text of the amalgamated header of the modules `selected`."""
    unknown = sorted(set(selected) - set(modules()))
    if unknown or not selected:
        raise SystemExit(f"_amalgamate: unknown module(s) {' '.join(unknown) or '(none given)'}; "
                         f"valid names: {' '.join(modules())}")
    compiled = sorted(set(selected))
    inline = [m for m in closure(compiled) if m not in compiled]
    ex = _Expander(compiled)
    head = "".join(ex.expand(f"mcwarp/{m}.h", os.path.join(INC, m + ".h")) for m in compiled)
    head += ex.expand("mcwarp/batch.h", os.path.join(INC, "batch.h"))
    impl = "".join(ex.expand(f"{m}.c", os.path.join(CSRC, m + ".c")) for m in compiled)
    impl += ex.expand("registry.c", os.path.join(CSRC, "registry.c"))
    have = "".join(f"#define MCW_HAVE_{m.upper()} 1\n" for m in compiled)
    return f"""/* mcwarp.h -- mcwarp amalgamated: modules {' '.join(compiled)}{
        ' (and the inline functions of ' + ' '.join(inline) + ')' if inline else ''}.
 * Generated by python/mcwarp/_amalgamate.py from the csrc/ tree (`make amalgamate
 * MODULES="{' '.join(compiled)}"`); edit those files, not this one.
 *
 * Include it anywhere for the inline (header-only) functions and the batch prototypes.  In
 * exactly one C file, define MCWARP_IMPLEMENTATION before including it: that file compiles
 * the batch kernels of these modules (mcw_<warp>_<f32|f64>_n), the registry of their warps
 * and the ISA dispatch.  Define MCW_NO_F32 or MCW_NO_F64 (in every file) to leave that
 * precision's kernels out.  Link with -lm only.  For the same bits as libmcwarp, compile
 * with the project's flags: -O3 -ffp-contract=off -fno-math-errno -fno-trapping-math. */
#ifndef MCWARP_AMALGAMATED_H
#define MCWARP_AMALGAMATED_H
{head}
#endif /* MCWARP_AMALGAMATED_H */

#if defined(MCWARP_IMPLEMENTATION) && !defined(MCWARP_AMALGAMATED_IMPLEMENTATION_DONE)
#define MCWARP_AMALGAMATED_IMPLEMENTATION_DONE
#define MCW_SELECT_MODULES
{have}{impl}
#endif /* MCWARP_IMPLEMENTATION */
"""


def sizes(cc: str) -> list[tuple[str, list[str], int, int, int]]:
    """(module, inline deps, text+data bytes of its .o with f32+f64, f32 only, f64 only)."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        def size(mod: str, extra: list[str]) -> int:
            obj = os.path.join(tmp, mod + ".o")
            subprocess.run(cc.split() + CWARN + CFLAGS_FP + extra + ["-I", CSRC, "-c",
                           os.path.join(CSRC, mod + ".c"), "-o", obj], check=True)
            out = subprocess.run(["size", obj], check=True, capture_output=True, text=True).stdout
            text, data, bss = (int(x) for x in out.splitlines()[1].split()[:3])
            return text + data + bss
        for m in modules() + ["registry"]:
            rows.append((m, inline_deps(m) if m != "registry" else [], size(m, []),
                         size(m, ["-DMCW_NO_F64"]), size(m, ["-DMCW_NO_F32"])))
    return rows


def sizes_table(cc: str) -> str:
    rows = sizes(cc)
    ver = subprocess.run(cc.split() + ["--version"], capture_output=True, text=True).stdout
    lines = ["| module | inline headers it includes | f32 + f64 | f32 only | f64 only |",
             "|---|---|---:|---:|---:|"]
    for m, deps, both, f32, f64 in rows:
        name = f"`{m}` (always linked)" if m == "registry" else f"`{m}`"
        lines.append(f"| {name} | {' '.join(deps) or '-'} | {both / 1024:.1f} KiB | "
                     f"{f32 / 1024:.1f} KiB | {f64 / 1024:.1f} KiB |")
    total = sum(r[2] for r in rows)
    lines.append(f"| all | | {total / 1024:.1f} KiB | {sum(r[3] for r in rows) / 1024:.1f} KiB"
                 f" | {sum(r[4] for r in rows) / 1024:.1f} KiB |")
    lines.append("")
    lines.append(f"(text + data + bss of each object, `size`; {ver.splitlines()[0]}, x86-64, "
                 "the project's flags)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("modules", nargs="*")
    ap.add_argument("--out", help="write the amalgamated header here (default: stdout)")
    ap.add_argument("--list", action="store_true", help="print each module and its inline deps")
    ap.add_argument("--sizes", action="store_true", help="print the table of object sizes")
    ap.add_argument("--cc", default=os.environ.get("CC", "cc"))
    a = ap.parse_args(argv)
    if a.list:
        for m in modules():
            print(m, *inline_deps(m))
        return 0
    if a.sizes:
        print(sizes_table(a.cc))
        return 0
    text = amalgamate(a.modules)
    if a.out:
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        with open(a.out, "w") as f:
            f.write(text)
        print(f"{a.out}: {' '.join(sorted(set(a.modules)))} ({len(text) // 1024} KiB)")
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
