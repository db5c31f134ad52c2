"""docs/performance.md and docs/performance.png from a ``make bench`` run
(bench/results.json, and bench/peers.json from ``make bench-peers``).

Every line of issue 9's "Done when" list that a benchmark can decide is a PASS / FAIL row
computed here from the run's own numbers; a line the run did not measure says so
("not measured") rather than passing."""
from __future__ import annotations

import math
import os
from collections import defaultdict

import numpy as np

from .bench import TARGETS, TARGETS_FAST, TARGETS_LOBE

KINDS = ("forward", "pdf", "inverse")


class Table:
    """Medians by (case, dtype, n, variant, isa, threads)."""

    def __init__(self, res):
        self.res = res
        self.rows = res.get("rows", [])
        self.by = {}
        for r in self.rows:
            self.by[(r["case"], r["dtype"], r["n"], r["variant"], r["isa"], r["threads"])] = r
        self.cases = res.get("cases", [])
        self.default_isa = res.get("isa_default", "")
        self.threads = res.get("threads", 1)
        self.stat = "ns_" + res.get("stat", "min")  # the statistic ratios and verdicts use

    def get(self, case, dtype, n, variant, threads=1, isa=None):
        if variant == "batch" and isa is None:
            isa = self.default_isa
        return self.by.get((case, dtype, n, variant, isa or "", threads))

    def ns(self, *a, **k):
        r = self.get(*a, **k)
        return None if r is None else r[self.stat]

    def ratio(self, num, den, case, dtype, n, threads=1):
        a, b = self.ns(case, dtype, n, num, threads), self.ns(case, dtype, n, den, threads)
        return None if a is None or b is None or b <= 0 else a / b

    def case_names(self, stem, kind):
        return list(dict.fromkeys(c["name"] for c in self.cases if c["stem"] == stem and c["kind"] == kind))


def _f(x, digits=2):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        return str(x)
    if x != 0 and (abs(x) >= 1000 or abs(x) < 0.01):
        return f"{x:.3g}"
    return f"{x:.{digits}f}"


def _verdict(ok):
    return "not measured" if ok is None else ("**PASS**" if ok else "**FAIL**")


def _table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(_f(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def _spread(r):
    return "-" if r is None else f"{_f(r['ns_min'])}-{_f(r['ns_max'])}"


# ------------------------------------------------------------------ the checks
def target_rows(t):
    """f32, N = 1e7, one thread, kernel / same-run 20 B copy, for the target warps."""
    out = []
    for stem in TARGETS:
        for kind in KINDS:
            for name in t.case_names(stem, kind):
                limit = {"forward": 1.0 if stem in TARGETS_FAST else 2.0, "pdf": 1.5, "inverse": 2.5}[kind]
                ns = t.ns(name, "float32", 10**7, "batch")
                ref = t.ns(name, "float32", 10**7, "copy_ref")
                ratio = None if ns is None or ref is None else ns / ref
                out.append((name, kind, ns, ref, ratio, limit, None if ratio is None else ratio <= limit))
    return out


def f64_rows(t):
    out = []
    for stem in TARGETS:
        for name in t.case_names(stem, "forward"):
            ns, ref = t.ns(name, "float64", 10**7, "batch"), t.ns(name, "float64", 10**7, "copy_ref")
            ratio = None if ns is None or ref is None else ns / ref
            out.append((name, ns, ref, ratio, 2.0, None if ratio is None else ratio <= 2.0))
    return out


def transcendental_names(t):
    """{(C name, dtype): transcendental functions}: the cases that call one (libm's, or
    mcwarp's own) for every point.  A case with a naive textbook loop is judged by what
    that loop calls inside its loop (a cone's pdf takes cos of its half-angle once per
    call, not per point); one without, by everything its inline loop reaches."""
    calls = t.res.get("transcendental") or {}
    per_point = calls.get("naive_per_point")
    naive = calls.get("naive") or {}
    out = {}
    for kind in ("inline", "naive"):
        for key, fns in (calls.get(kind) or {}).items():
            if per_point is not None and key in naive:
                if not per_point.get(key):
                    continue  # its textbook loop calls none per point
                if kind == "naive":
                    fns = per_point[key]
            name, tag = key.split("|")
            if fns:
                out.setdefault((name, "float32" if tag == "f32" else "float64"), set()).update(fns)
    return {k: sorted(v) for k, v in out.items()}


def naive_rows(t, n=100_000):
    out = []
    for (name, dtype), fns in sorted(transcendental_names(t).items()):
        kernel = t.ns(name, dtype, n, "batch")
        naive = t.ns(name, dtype, n, "naive_proj")
        if kernel is None and naive is None and t.get(name, dtype, n, "copy") is None:
            continue  # case not in this run
        ratio = None if kernel is None or naive is None else naive / kernel
        out.append((name, dtype, ", ".join(fns), kernel, naive, ratio,
                    "no naive loop" if naive is None else _verdict(ratio >= 4.0)))
    return out


def inline_rows(t, n=100_000):
    """Item 6: at -O2 and -O3 -march=native, inline forward maps <= naive and <= 1.5 kernel."""
    out = []
    for c in t.cases:
        if c["kind"] != "forward":
            continue
        name, dtype = c["name"], c["dtype"]
        kernel = t.ns(name, dtype, n, "batch")
        if kernel is None:
            continue
        row = [name, dtype, kernel]
        ok_naive = ok_kernel = True
        for flags in ("o2", "native"):
            inl, nv = t.ns(name, dtype, n, f"inline_{flags}"), t.ns(name, dtype, n, f"naive_{flags}")
            r_nv = None if inl is None or nv is None else inl / nv
            r_k = None if inl is None else inl / kernel
            row += [inl, r_nv, r_k]
            ok_naive = ok_naive and (r_nv is None or r_nv <= 1.0)
            ok_kernel = ok_kernel and (r_k is not None and r_k <= 1.5)
        out.append(row + [_verdict(ok_naive), _verdict(ok_kernel)])
    return out


def _inline_worst(inl, col, ratio):
    """'k of n fail; worst NAME ratio' for one verdict column of inline_rows (the ratio
    at -O2 at index ratio, at -O3 -march=native at ratio + 3)."""
    failed = [r for r in inl if r[col] == "**FAIL**"]
    if not failed:
        return f"0 of {len(inl)} fail"
    worst = max(failed, key=lambda r: max(v for v in (r[ratio], r[ratio + 3]) if v is not None))
    value = max(v for v in (worst[ratio], worst[ratio + 3]) if v is not None)
    return f"{len(failed)} of {len(inl)} fail; worst {worst[0]} ({worst[1]}) {value:.2f}"


def python_n1_rows(t):
    out = []
    for c in t.cases:
        r = t.get(c["name"], c["dtype"], 1, "python_alloc")
        if r is None:
            continue
        has_params = _has_params(t, c["name"])
        limit = 1500.0 if has_params else 1000.0
        with_out = t.ns(c["name"], c["dtype"], 1, "python")
        out.append((c["name"], c["dtype"], r[t.stat] / 1000, None if with_out is None else with_out / 1000,
                    t.ns(c["name"], c["dtype"], 1, "batch"), limit / 1000, r[t.stat] <= limit))
    return out


def _has_params(t, name):
    try:
        import mcwarp
        f = getattr(mcwarp, name)
        owner = getattr(f, "warp", None) or getattr(f, "function", None)
        return bool(owner.params)
    except (ImportError, AttributeError):
        return False


def python_big_rows(t, n=10**6):
    out = []
    for c in t.cases:
        py, k = t.ns(c["name"], c["dtype"], n, "python"), t.ns(c["name"], c["dtype"], n, "batch")
        if py is None or k is None:
            continue
        out.append((c["name"], c["dtype"], k, py, py / k, py / k <= 1.05))
    return out


def peer_rows(res):
    peers = res.get("peers")
    if not peers:
        return None
    out = []
    use_min = res.get("stat", "min") == "min"
    for r in peers.get("rows", []):
        if use_min and "mcwarp_min" in r:
            r = dict(r, mcwarp_ns=r["mcwarp_min"], peer_ns=r["peer_min"], peer_ns_numpy=r["peer_numpy_min"],
                     copy_ns=r["copy_min"])
        ours, theirs = r.get("mcwarp_ns"), r.get("peer_ns")
        ratio = None if ours is None or theirs is None else ours / theirs
        if r.get("peer_constant"):  # the peer returned a literal: nothing to compare
            out.append((r["mcwarp"], r["peer"] + " (constant)", ours, theirs, r.get("peer_ns_numpy"),
                        r.get("copy_ns"), ratio, None))
            continue
        out.append((r["mcwarp"], r["peer"], ours, theirs, r.get("peer_ns_numpy"), r.get("copy_ns"), ratio,
                    None if ratio is None else ratio <= 1.0))
    return out


def _pts_ratio(p, stat):
    key = "_min" if stat == "ns_min" else ""
    a, b = p.get("mcwarp_ms" + key), p.get("peer_ms" + key, p.get("scipy_ms" + key))
    return None if a is None or not b else a / b


def _group(rows, idx_ok):
    oks = [r[idx_ok] for r in rows if r[idx_ok] is not None]
    if not oks:
        return None
    return all(oks)


def _worst(rows, idx_val, idx_name=0, largest=True):
    vals = [r for r in rows if r[idx_val] is not None]
    if not vals:
        return "-"
    r = max(vals, key=lambda r: r[idx_val]) if largest else min(vals, key=lambda r: r[idx_val])
    return f"{r[idx_name]} {_f(r[idx_val])}"


# ------------------------------------------------------------------ the document
def write(res, path, png=True):
    t = Table(res)
    m = res.get("machine", {})
    cmd = m.get("command", "python -m mcwarp.bench")
    lines = ["# mcwarp performance", "",
             "Generated by `make bench` (`" + cmd + "`) and `make bench-peers`; do not edit by hand: "
             "`python -m mcwarp.bench --docs-only` regenerates it from `bench/results.json`.", "",
             f"Machine: {m.get('cpu', '?')}, {m.get('cpu_count', '?')} cores "
             f"({', '.join(m.get('cpu_flags', []))}); {m.get('compiler', '?')}; Python {m.get('python', '?')}, "
             f"numpy {m.get('numpy', '?')}, scipy {m.get('scipy', '?')}; mcwarp {m.get('mcwarp', '?')} "
             f"(commit {m.get('git_commit', '?')}); {m.get('date', '?')}; mode `{res.get('mode', '?')}`. "
             f"ISA levels measured: {', '.join(res.get('isa_levels', [])) or '-'} (default "
             f"`{res.get('isa_default', '?')}`); all threads = {res.get('threads', '?')}.", "",
             "All times are ns per point, the " + ("minimum" if t.stat == "ns_min" else "median") +
             " over the interleaved repeats (the machine is shared: the minimum is the run least "
             "disturbed by other jobs; `spread` columns give min-max, bench/results.json also has the "
             "median and quartiles of every row). Ratios and verdicts use the same statistic, of "
             "variants measured in the same run, interleaved. `copy_ref` is a memcpy of 5 reals a "
             "point (20 B in float32, 40 B in float64), the bound the targets are stated against; "
             "`copy` streams the bytes the case itself reads and writes. `naive` is the textbook "
             "formula over libm (bench/naive.h), `inline` the header function in a plain loop; "
             "`_o2` / `_native` are compiled `-O2` / `-O3 -march=native` without `-fno-math-errno`, "
             "as a renderer would, `_proj` with the project's flags.", ""]

    # Done-when summary
    tr, f64, nv, inl = target_rows(t), f64_rows(t), naive_rows(t), inline_rows(t)
    pn1, pbig, pr = python_n1_rows(t), python_big_rows(t), peer_rows(res)
    pts = [dict(p, ratio=_pts_ratio(p, t.stat)) for p in res.get("pointsets", [])]
    judged = [p for p in pts if p.get("judged", True)]
    pts_ok = _group([(p["case"], p["ratio"], None if p["ratio"] is None else p["ratio"] <= 1.0)
                     for p in judged], 2)

    def part(rows, kinds, limit_stems):
        sel = [r for r in rows if r[1] in kinds and (limit_stems is None or any(r[0] == n for s in limit_stems
                                                                               for n in t.case_names(s, r[1])))]
        return sel
    fast_fwd = part(tr, ("forward",), TARGETS_FAST)
    lobe_fwd = part(tr, ("forward",), TARGETS_LOBE)
    pdfs = part(tr, ("pdf",), None)
    invs = part(tr, ("inverse",), None)
    nv_measured = [r for r in nv if r[5] is not None]
    nv_missing = [r[0] + " (" + r[1] + ")" for r in nv if r[5] is None]
    def inl_group(col):
        return _group([(r[0], r[col] == "**PASS**" if r[col] != "not measured" else None) for r in inl], 1)
    inl_naive, inl_kernel = inl_group(-2), inl_group(-1)
    lines += ["## Done when (issue 9), as measured in this run", "",
              _table(["line", "verdict", "worst"], [
                  ("f32 N=1e7 1 thread: disk (both), hemisphere, sphere, cosine forward <= 1.0 x 20 B copy",
                   _verdict(_group(fast_fwd, 6)), _worst(fast_fwd, 4)),
                  ("f32 N=1e7: Phong lobes, cone, cap (and their _axis forms) forward <= 2.0 x copy",
                   _verdict(_group(lobe_fwd, 6)), _worst(lobe_fwd, 4)),
                  ("f32 N=1e7: their pdfs <= 1.5 x copy", _verdict(_group(pdfs, 6)), _worst(pdfs, 4)),
                  ("f32 N=1e7: their inverses <= 2.5 x copy", _verdict(_group(invs, 6)), _worst(invs, 4)),
                  ("f64 N=1e7: those forward maps <= 2.0 x 40 B copy", _verdict(_group(f64, 5)), _worst(f64, 3)),
                  ("N=1e5: every warp calling a transcendental >= 4x faster than the naive libm loop",
                   _verdict(_group([(r[0], r[5] >= 4.0) for r in nv_measured], 1)),
                   _worst(nv_measured, 5, largest=False) + (f"; {len(nv_missing)} without a naive loop"
                                                            if nv_missing else "")),
                  ("inline forward maps at -O2 and -O3 -march=native: <= the naive formula (N=1e5)",
                   _verdict(inl_naive), _inline_worst(inl, -2, 4)),
                  ("inline forward maps at -O2 and -O3 -march=native: <= 1.5x the batch kernel (N=1e5)",
                   _verdict(inl_kernel), _inline_worst(inl, -1, 5)),
                  ("point sets (stratified, Latin hypercube, Sobol, Halton) at least as fast as "
                   "scipy.stats.qmc (same n, d)", _verdict(pts_ok),
                   _worst([(p["case"], p["ratio"]) for p in judged], 1)),
                  ("Python N=1: whole call < 1.0 us (no parameters) / < 1.5 us (parameters)",
                   _verdict(_group(pn1, 6)), _worst(pn1, 2)),
                  ("Python N=1e6: within 1.05x of the C kernel", _verdict(_group(pbig, 5)), _worst(pbig, 4)),
                  ("make bench-peers: mcwarp <= the JIT peer on each shared warp (N=1e7, 1 thread)",
                   _verdict(None if pr is None else _group(pr, 7)),
                   "peer not run" if pr is None else _worst([r for r in pr if r[7] is not None], 6)),
              ]), "",
              "How the lines are read: \"Phong lobes, cone, cap\" are `square_to_phong_lobe`, "
              "`square_to_uniform_cone`, `square_to_uniform_cap` and their `_axis` forms; \"their pdfs and "
              "inverses\" are the pdfs (<= 1.5) and inverses (<= 2.5) of every warp of both forward lines; "
              "the bound is the same-run memcpy of 20 B a point (40 B in float64) whatever the case's own "
              "bytes. A warp \"calls a transcendental function\" when it needs one for every point: its "
              "textbook loop calls one inside its loop (read from the object code), or, without a textbook "
              "loop, its inline loop reaches one, libm's or mcwarp's own; one without a naive loop is "
              "listed, not judged. The Python N = 1 line uses the whole call without `out=`. Bit identity across "
              "dispatch levels and thread counts is a test (`make test`), not a benchmark line. The "
              "sections below give every number behind each verdict.", ""]

    same = [m.get("python_same_bits") for m in res.get("meta", {}).values() if "python_same_bits" in m]
    if same:
        lines += [f"Sanity: the Python call and the driver's C kernel gave the same bits in {sum(same)} of "
                  f"{len(same)} cases (they are the same code; a mismatch means a stale build)"
                  + ("." if all(same) else ": **rebuild** (`make all`) and rerun."), ""]
    lines += ["## Memory-bound targets: f32, N = 1e7, one thread", "",
              f"Command: `{cmd}` (rows `batch`, `copy_ref`, N = 10000000, float32).", "",
              _table(["case", "kind", "kernel ns", "20 B copy ns", "kernel / copy", "limit", "verdict"],
                     [r[:6] + (_verdict(r[6]),) for r in tr]), "",
              "### float64 forward maps, N = 1e7, against the 40 B copy", "",
              _table(["case", "kernel ns", "40 B copy ns", "kernel / copy", "limit", "verdict"],
                     [r[:5] + (_verdict(r[5]),) for r in f64]), ""]

    # per ISA level
    levels = res.get("isa_levels", [])
    if levels:
        lines += ["## Per dispatch level", ""]
        for n, what in ((10**7, "N = 1e7 (memory-bound targets)"), (100_000, "N = 1e5 (in cache)")):
            hdr = ["case", "dtype"] + [f"{lv} ns" for lv in levels] + [f"{lv} / copy" for lv in levels]
            rows = []
            for stem in TARGETS:
                for kind in KINDS:
                    for name in t.case_names(stem, kind):
                        for dtype in ("float32", "float64"):
                            vals = [t.ns(name, dtype, n, "batch", isa=lv) for lv in levels]
                            if sum(v is not None for v in vals) < 2:
                                continue
                            ref = t.ns(name, dtype, n, "copy_ref")
                            rows.append([name, dtype] + vals +
                                        [None if v is None or not ref else v / ref for v in vals])
            if rows:
                lines += [f"### {what}, one thread", "",
                          f"Each level forced in the same run (`mcw_isa_set`), interleaved; command `{cmd}`.", "",
                          _table(hdr, rows), ""]
        # every case in cache: how much each level gains over the portable one
        gains = defaultdict(list)
        for c in t.cases:
            base = t.ns(c["name"], c["dtype"], 100_000, "batch", isa=levels[0])
            for lv in levels[1:]:
                v = t.ns(c["name"], c["dtype"], 100_000, "batch", isa=lv)
                if base and v:
                    gains[(lv, c["dtype"])].append(base / v)
        if gains:
            lines += [f"### Every case at N = 1e5: speed-up over `{levels[0]}`", "",
                      _table(["level", "dtype", "cases", "geometric mean", "min", "max"],
                             [(lv, dt, len(g), math.exp(sum(map(math.log, g)) / len(g)), min(g), max(g))
                              for (lv, dt), g in sorted(gains.items())]), ""]

    # in-cache naive/kernel
    lines += ["## In cache (N = 1e5): naive libm loop / kernel, for the warps whose inline form calls a "
              "transcendental function", "",
              "Which cases call one is read from the call graph of build/bench/loops_probe.o (bench/loops.c "
              "at -O1 -fno-inline, `objdump -dr`): the naive textbook loop calls one of libm's "
              "transcendental functions inside its loop (once per point, not once per call as a cone's "
              "pdf takes the cosine of its half-angle), or, for a warp without a naive loop, the inline "
              "loop reaches one of libm's or mcwarp's own (impl/vmath.inl, the sincos polynomials; marked "
              "`(mcwarp)`). "
              "The naive loop here is built with the project's flags (`naive_proj`).", "",
              f"Command: `{cmd}` (rows `batch`, `naive_proj`, N = 100000).", "",
              _table(["case", "dtype", "transcendental functions reached", "kernel ns", "naive ns", "naive / kernel", "verdict (>= 4)"],
                     nv), ""]
    if nv_missing:
        lines += ["No naive loop written for: " + ", ".join(nv_missing) + ".", ""]

    lines += ["## Inline header functions vs naive formula and kernel (forward maps, N = 1e5, one thread)", "",
              "inline / naive <= 1.0 and inline / kernel <= 1.5 at both renderer builds, judged apart (a row without a "
              "naive loop is judged on the kernel ratio alone).", "",
              f"Command: `{cmd}` (rows `batch`, `inline_o2`, `naive_o2`, `inline_native`, `naive_native`).", "",
              _table(["case", "dtype", "kernel ns", "-O2 ns", "-O2 inline/naive", "-O2 inline/kernel",
                      "native ns", "native inline/naive", "native inline/kernel", "vs naive", "vs kernel"], inl), ""]

    lines += ["## Python call", "",
              "N = 1: `python_alloc` is the whole call without `out=` (what a user writes), `python` with "
              "`out=`; the limit is 1.0 us without shape parameters, 1.5 us with.", "",
              f"Command: `{cmd}` (rows `python_alloc`, `python`, `batch`, N = 1 and N = 1000000).", "",
              _table(["case", "dtype", "whole call us", "with out= us", "C kernel ns", "limit us", "verdict"],
                     [r[:6] + (_verdict(r[6]),) for r in pn1]), "",
              "N = 1e6: the Python call with `out=` against the C kernel (same input, interleaved).", "",
              _table(["case", "dtype", "C kernel ns", "Python ns", "Python / kernel", "verdict (<= 1.05)"],
                     [r[:5] + (_verdict(r[5]),) for r in pbig]) if pbig else "No N = 1e6 rows in this run.", ""]

    lines += ["## Point sets vs scipy.stats.qmc", "",
              "Whole calls (construction and scrambling included on both sides), milliseconds, "
              "interleaved; the cases are mcwarp._bench_points' (the peer in brackets: scipy.stats.qmc, "
              "or the numpy formula of a set scipy lacks; cmj and pmj02 against plain `rng.random`, the "
              "cost floor of any random set, are shown but not judged). The quick run keeps d <= 8; "
              "`--full` runs every case.", "",
              f"Command: `{cmd}` (`pointsets` in bench/results.json).", "",
              _table(["case", "mcwarp ms", "spread", "peer ms", "spread", "mcwarp / peer", "verdict (<= 1)"],
                     [(p["case"], p["mcwarp_ms"], f"{_f(p['mcwarp_ms_min'])}-{_f(p['mcwarp_ms_max'])}",
                       p.get("peer_ms", p.get("scipy_ms")),
                       f"{_f(p.get('peer_ms_min'))}-{_f(p.get('peer_ms_max'))}" if "peer_ms" in p else "-",
                       p["ratio"],
                       "not judged" if not p.get("judged", True) else
                       _verdict(None if p["ratio"] is None else p["ratio"] <= 1.0))
                      for p in pts]) if pts else "Not measured in this run.", ""]

    # thread scaling
    rows = []
    for c in t.cases:
        if c["stem"] not in TARGETS or c["kind"] != "forward":
            continue
        for n in (1000, 100_000, 10**6, 10**7):
            one = t.ns(c["name"], c["dtype"], n, "batch")
            many = t.ns(c["name"], c["dtype"], n, "batch", threads=t.threads)
            if one is None or many is None:
                continue
            c1 = t.ns(c["name"], c["dtype"], n, "copy")
            cm = t.ns(c["name"], c["dtype"], n, "copy", threads=t.threads)
            py1, pym = t.ns(c["name"], c["dtype"], n, "python"), t.ns(c["name"], c["dtype"], n, "python_threads",
                                                                       threads=t.threads)
            rows.append((c["name"], c["dtype"], n, one, many, one / many, None if not c1 or not cm else c1 / cm,
                         None if not py1 or not pym else py1 / pym))
    lines += [f"## Thread scaling ({t.threads} threads vs one)", "",
              "C: the driver's pthread pool splits the batch into contiguous shares; Python: the wrapper's "
              "`threads=` keyword where it has one. On this shared 2-core machine the second core is "
              "often busy with other jobs: read the speed-ups as what a shared machine gives.", "",
              f"Command: `{cmd}` (rows with `threads` > 1).", "",
              _table(["case", "dtype", "N", "1 thread ns", f"{t.threads} threads ns", "speed-up",
                      "copy speed-up", "Python threads= speed-up"], rows) if rows else "Not measured.", ""]

    # peers
    lines += ["## Peers side by side (`make bench-peers`)", ""]
    if pr is None:
        lines += ["Not run: `make bench-peers` writes bench/peers.json (it installs Mitsuba 3 into "
                  ".venv-peers; where that cannot be done it says why and stops).", ""]
    else:
        p = res["peers"]
        lines += [f"Command: `{p.get('command', 'make bench-peers')}`; {p.get('peer_version', '')}, variant "
                  f"`{p.get('variant', '?')}`, {p.get('peer_threads', '?')} thread; float32, N = "
                  f"{p.get('n', '?')}; {p.get('date', '')}. mcwarp's kernel (called from C) and the peer's "
                  "warp run interleaved in one process. `peer` is the JIT-compiled call with its inputs "
                  "already in Dr.Jit arrays and its result evaluated (`dr.eval` + `dr.sync_thread`); "
                  "`peer+numpy` adds the transfer from and back to numpy.", "",
                  _table(["mcwarp", "peer", "mcwarp ns", "peer ns", "peer+numpy ns", "20 B copy ns",
                          "mcwarp / peer", "mcwarp / (peer+numpy)", "verdict (<= 1)"],
                         [r[:7] + (None if not r[4] or r[2] is None else r[2] / r[4],
                                   "n/a (constant)" if r[1].endswith("(constant)") else _verdict(r[7]))
                          for r in pr]), ""]
        if p.get("notes"):
            lines += [p["notes"], ""]

    # all cases at N = 1e5
    lines += ["## Every case, N = 1e5 (in cache), one thread", "",
              "kernel / copy against the case's own bytes; naive, numpy, Python and inline over the kernel; "
              "inline over naive, both at -O2.", "", f"Command: `{cmd}`.", "",
              _table(["case", "dtype", "kernel ns", "spread", "kernel/copy", "naive/kernel", "numpy/kernel",
                      "Python/kernel", "inline -O2/kernel", "inline/naive -O2"],
                     _all_rows(t, 100_000)), ""]
    big = _all_rows(t, 10**7)
    if big:
        lines += ["## Every case measured at N = 1e7, one thread", "",
                  _table(["case", "dtype", "kernel ns", "spread", "kernel/copy", "naive/kernel", "numpy/kernel",
                          "Python/kernel", "inline -O2/kernel", "inline/naive -O2"], big), ""]
    if png:
        lines += ["![f32, N = 1e7, one thread: kernel / 20 B copy](performance.png)", ""]
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines))
    if png:
        plot(t, res, os.path.join(os.path.dirname(os.path.abspath(path)), "performance.png"))


def _all_rows(t, n):
    rows = []
    for c in t.cases:
        name, dtype = c["name"], c["dtype"]
        r = t.get(name, dtype, n, "batch")
        if r is None:
            continue
        k = r[t.stat]

        def over(v, base=k):
            x = t.ns(name, dtype, n, v)
            return None if x is None or not base else x / base
        nv2 = t.ns(name, dtype, n, "naive_o2")
        in2 = t.ns(name, dtype, n, "inline_o2")
        cp = t.ns(name, dtype, n, "copy")
        rows.append((name, dtype, k, _spread(r), None if not cp else k / cp,
                     over("naive_proj"), over("numpy"), over("python"), over("inline_o2"),
                     None if nv2 is None or in2 is None else in2 / nv2))
    return rows


def plot(t, res, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    rows = target_rows(t)
    rows = [r for r in rows if r[4] is not None]
    fig, ax = plt.subplots(figsize=(11, 0.28 * max(len(rows), 4) + 1.5))
    if rows:
        labels = [r[0] for r in rows]
        y = list(range(len(rows)))
        ax.barh(y, [r[4] for r in rows], color=["tab:green" if r[6] else "tab:red" for r in rows],
                label="mcwarp kernel / 20 B copy")
        ax.scatter([r[5] for r in rows], y, marker="|", s=200, color="k", label="target")
        peers = {r[0]: r for r in (peer_rows(res) or [])}
        px = [(i, peers[r[0]][3] / peers[r[0]][5]) for i, r in enumerate(rows)
              if r[0] in peers and peers[r[0]][7] is not None and peers[r[0]][3] and peers[r[0]][5]]
        if px:
            ax.scatter([v for _, v in px], [i for i, _ in px], marker="D", color="tab:blue",
                       label="JIT peer (Mitsuba 3 llvm) / its run's copy")
        ax.set_yticks(y)
        ax.set_yticklabels(labels, fontsize=7)
        ax.invert_yaxis()
        ax.axvline(1.0, color="grey", lw=0.5)
        ax.set_xscale("log")
        ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3, fontsize=8, frameon=False)
    else:
        ax.text(0.5, 0.5, "no N = 1e7 rows in this run", ha="center", va="center")
    ax.set_xlabel("time / same-run memcpy of 20 B a point (float32, N = 1e7, one thread)")
    ax.set_title("mcwarp batch kernels against the memory bound", pad=24)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary(res):
    t = Table(res)
    tr = [r for r in target_rows(t) if r[4] is not None]
    lines = [f"{len(res.get('rows', []))} rows; the markdown has the tables."]
    if tr:
        lines.append("f32 N=1e7 kernel / 20 B copy: " + ", ".join(f"{r[0]} {r[4]:.2f}" for r in tr[:8]) + " ...")
    return "\n".join(lines)
