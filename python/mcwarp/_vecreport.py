"""The compiler's own vectorisation report of every batch kernel (``make vecreport``).

Each module source of ``csrc/`` is compiled with the project's flags and GCC's
``-fdump-tree-vect-optimized-missed`` dump, which names every function.  A kernel's block
function (``mcw_<name>_<f32|f64>_n_blk_<level>``, one per instruction-set level) is
*vectorised* when none of its loops was left scalar ("couldn't vectorize loop"), apart
from the loops of the streaming-store helper, which are intrinsics already.  The table
goes to ``docs/vectorisation.md``; a kernel that the checked-in table lists as vectorised
and that no longer is fails the run (a regression), so a change that stops the compiler
from vectorising a warp is seen before it lands.

Run: ``python -m mcwarp._vecreport [--check-only] [--cc gcc]``.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import os
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSRC = os.path.join(ROOT, "csrc")
DOC = os.path.join(ROOT, "docs", "vectorisation.md")
FLAGS = ["-std=c99", "-O3", "-ffp-contract=off", "-fno-math-errno", "-fno-trapping-math"]
LEVELS = ("portable", "avx2", "avx512")
_FUNC = re.compile(r"^;; Function (\S+)")
_BLOCK = re.compile(r"^(mcw_\w+)_(f32|f64)_n_blk_(portable|avx2|avx512)$")
_SOA = re.compile(r"^(mcw__(?:deal|join)\d)_(portable|avx2|avx512)_(f32|f64)$")
_HELPER = "impl/kernels.h"  # the streaming helper's loops (mcw__stream_*) live there


def _helper_lines():
    """The lines of impl/kernels.h that define the streaming helpers."""
    with open(os.path.join(CSRC, "mcwarp", "impl", "kernels.h")) as f:
        text = f.read().splitlines()
    first = next(i for i, t in enumerate(text, 1) if "MCW__STREAM_DEFINED" in t)
    last = next(i for i, t in enumerate(text, 1) if i > first and t.startswith("#endif"))
    return range(first, last + 1)


_HELPER_LINES = _helper_lines()


def _compile(cc, module, tmp):
    dump = os.path.join(tmp, module + ".vect")
    cmd = shlex.split(cc) + FLAGS + ["-I", CSRC, "-c", os.path.join(CSRC, module + ".c"),
                                     "-o", os.path.join(tmp, module + ".o"),
                                     f"-fdump-tree-vect-optimized-missed={dump}"]
    subprocess.run(cmd, check=True)
    return module, dump


def _in_helper(text):
    loc = re.match(r"(\S+?):(\d+):", text)
    return bool(loc and loc.group(1).endswith(_HELPER) and int(loc.group(2)) in _HELPER_LINES)


def _reason(lines):
    for text in lines:
        if _in_helper(text):
            continue
        m = re.search(r"not vectorized: (.*)", text)
        if m and "no vectype" not in text and "bad data ref" not in text:
            return m.group(1).strip().rstrip(".")
    return "a loop left scalar"


def parse(dump):
    """{(kernel, precision): {level: None if vectorised else reason}} of one dump."""
    out = {}
    name, lines = None, []

    def finish():
        m = _BLOCK.match(name or "")
        h = _SOA.match(name or "")
        if h:  # a deinterleave/interleave helper: (name, precision, level)
            key = ("(" + h.group(1)[len("mcw__"):] + " helper)", h.group(3))
            bad = [t for t in lines if "couldn't vectorize loop" in t]
            out.setdefault(key, {})[h.group(2)] = _reason(lines) if bad else None
            return
        if not m:
            return
        failed = []
        for text in lines:
            if "couldn't vectorize loop" not in text:
                continue
            if not _in_helper(text):
                failed.append(text)
        key = (m.group(1)[len("mcw_"):], m.group(2))
        out.setdefault(key, {})[m.group(3)] = _reason(lines) if failed else None

    with open(dump, errors="replace") as f:
        for text in f:
            m = _FUNC.match(text)
            if m:
                finish()
                name, lines = m.group(1), []
            elif "missed" in text or "optimized" in text:
                lines.append(text)
    finish()
    return out


def collect(cc="gcc", jobs=2):
    modules = sorted(n[:-2] for n in os.listdir(CSRC) if n.endswith(".c") and n != "registry.c")
    table = {}
    with tempfile.TemporaryDirectory() as tmp:
        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            for module, dump in pool.map(lambda m: _compile(cc, m, tmp), modules):
                for key, levels in parse(dump).items():
                    if key[0].startswith("("):  # the same helper in every module
                        merged = table.setdefault(key + ("(shared)",), {})
                        for lv, reason in levels.items():
                            merged[lv] = merged.get(lv) or reason
                    else:
                        table[key + (module,)] = levels
    return table


def to_markdown(table, cc_version):
    rows = sorted(table.items(), key=lambda kv: (kv[0][2], kv[0][0], kv[0][1]))
    count = {lv: sum(1 for _, v in rows if lv in v and v[lv] is None) for lv in LEVELS}
    lines = [
        "# Vectorisation of the batch kernels",
        "",
        "Generated by `make vecreport` (python/mcwarp/_vecreport.py) from the compiler's own",
        f"report (`-fdump-tree-vect-optimized-missed`, {cc_version}, project flags "
        f"`{' '.join(FLAGS)}`).",
        "A kernel is `yes` at a level when every loop of its block function was vectorised",
        "there; otherwise the compiler's first reason is given.  `make vecreport` fails when",
        "a kernel listed `yes` here stops vectorising.",
        "",
        "Vectorised: " + ", ".join(f"{lv} {count[lv]} of {len(rows)}" for lv in LEVELS) + ".",
        "",
        "| module | kernel | precision | " + " | ".join(LEVELS) + " |",
        "|---|---|---|" + "---|" * len(LEVELS),
    ]
    for (kernel, prec, module), levels in rows:
        cells = []
        for lv in LEVELS:
            if lv not in levels:
                cells.append("-")
            else:
                cells.append("yes" if levels[lv] is None else "no: " + levels[lv].replace("|", "/")[:70])
        lines.append(f"| {module} | {kernel} | {prec} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def read_baseline(path=DOC):
    """{(kernel, precision): {level: True if 'yes'}} of a checked-in table."""
    if not os.path.exists(path):
        return {}
    base = {}
    for text in open(path):
        cells = [c.strip() for c in text.strip().strip("|").split("|")]
        if len(cells) == 3 + len(LEVELS) and cells[0] not in ("module", "---"):
            base[(cells[1], cells[2])] = {lv: c == "yes" for lv, c in zip(LEVELS, cells[3:])}
    return base


def regressions(table, base):
    out = []
    for (kernel, prec, _module), levels in table.items():
        old = base.get((kernel, prec), {})
        for lv, reason in levels.items():
            if old.get(lv) and reason is not None:
                out.append(f"{kernel} {prec} {lv}: no longer vectorised ({reason})")
    return sorted(out)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m mcwarp._vecreport", description=__doc__.split("\n\n")[0])
    parser.add_argument("--cc", default=os.environ.get("CC", "gcc"))
    parser.add_argument("--check-only", action="store_true",
                        help="compare with docs/vectorisation.md without rewriting it")
    args = parser.parse_args(argv)
    version = subprocess.run(shlex.split(args.cc) + ["--version"], capture_output=True,
                             text=True).stdout.splitlines()
    if not version or "clang" in version[0].lower():
        print("vecreport: needs GCC (its -fdump-tree-vect report); CC is", args.cc)
        return 2
    table = collect(args.cc)
    bad = regressions(table, read_baseline())
    if not args.check_only:
        os.makedirs(os.path.dirname(DOC), exist_ok=True)
        with open(DOC, "w") as f:
            f.write(to_markdown(table, version[0].strip()))
    n = len(table)
    for lv in LEVELS:
        yes = sum(1 for v in table.values() if v.get(lv, "x") is None)
        print(f"vecreport: {lv:<8} {yes} of {n} kernels vectorised")
    for line in bad:
        print("REGRESSION:", line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
