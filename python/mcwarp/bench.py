"""Speed of mcwarp, side by side with its baselines, in one run (``make bench``).

For every registry entry (forward map, pdf, inverse) and every function of
``mcwarp.functions()``, in float32 and float64, at N points and one or all threads:

* ``batch`` -- the compiled batch kernel, called from C (bench/bench.c), at every ISA
  dispatch level the CPU and build support;
* ``inline_o2`` / ``inline_native`` / ``inline_proj`` -- the inline header function in a
  plain C loop, compiled ``-O2``, ``-O3 -march=native`` (both without
  ``-fno-math-errno``, as a renderer would) and with the project's flags;
* ``naive_*`` -- the textbook formula over libm (bench/naive.h), the same three builds;
* ``copy`` / ``copy_ref`` -- memcpy of the bytes the case reads and writes, and of
  5 reals a point (20 B / 40 B): the memory bound, measured in the same run;
* ``python`` (``out=`` given), ``python_alloc`` (no ``out=``), ``python_threads``
  (``threads=``, where the wrapper has it) -- the Python call;
* ``numpy`` -- the textbook formula in numpy (where one is given), and ``np_copy`` /
  ``np_copy_ref`` -- ``numpy.copyto`` of the same bytes.

Machines here are shared and noisy: the variants of a case are interleaved (every
repeat runs each once, in a rotated order) and each row keeps the median, the
quartiles, min and max of the repeats.  Results go to ``bench/results.json`` and
``docs/performance.md`` (with ``docs/performance.png``); ``--quick`` (the default) runs
N = 1, 1e3, 1e5 for every case and N = 1e6, 1e7 for the warps the issue's targets name,
in a few minutes; ``--full`` runs every N for every case.
"""
from __future__ import annotations

import argparse
import datetime
import gc
import inspect
import json
import math
import os
import platform
import re
import subprocess
import sys
import time
import warnings

import numpy as np

import mcwarp

from . import _bench_driver
from ._bench_numpy import NUMPY

#: The warps the issue's "Done when" list names (f32 forward, pdf and inverse at N = 1e7;
#: f64 forward maps): the quick run measures them at N = 1e6 and 1e7 as well.
TARGETS_FAST = ("square_to_uniform_disk", "square_to_uniform_disk_concentric",
                "square_to_uniform_hemisphere", "square_to_uniform_sphere",
                "square_to_cosine_hemisphere")
TARGETS_LOBE = ("square_to_phong_lobe", "square_to_phong_lobe_axis", "square_to_uniform_cone",
                "square_to_uniform_cone_axis", "square_to_uniform_cap", "square_to_uniform_cap_axis")
TARGETS = TARGETS_FAST + TARGETS_LOBE

QUICK_NS = (1, 1000, 100_000, 1_000_000, 10_000_000)
FULL_NS = QUICK_NS
RESULTS = os.path.join(_bench_driver.ROOT, "bench", "results.json")


def is_target(case):
    return case["stem"] in TARGETS and (case["prec"] == 32 or case["kind"] == "forward")


# ------------------------------------------------------------------ timing helpers
def _calibrate(timer, target):
    """Repetitions per timed sample so that a sample takes about `target` seconds."""
    k = 1
    t = timer(1)  # warm-up: page faults, caches, lazy binding
    if t >= target:
        return 1
    while True:
        t = timer(k)
        if t >= target / 10 or k >= 10**7:
            break
        k *= 10
    return max(1, int(math.ceil(k * target / max(t, 1e-9))))


def _stats(samples):
    s = np.sort(np.asarray(samples))
    return {"ns_median": float(np.median(s)), "ns_min": float(s[0]), "ns_max": float(s[-1]),
            "ns_q1": float(np.percentile(s, 25)), "ns_q3": float(np.percentile(s, 75))}


def time_interleaved(timers, n, repeats, target):
    """{key: stats} for timers {key: f(k) -> seconds for k calls}, interleaved: every
    repeat runs each timer once, the order rotated from repeat to repeat."""
    keys = list(timers)
    inner = {k: _calibrate(timers[k], target) for k in keys}
    samples = {k: [] for k in keys}
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for r in range(repeats):
            order = keys[r % len(keys):] + keys[:r % len(keys)]
            for k in order:
                samples[k].append(1e9 * timers[k](inner[k]) / (inner[k] * n))
    finally:
        if gc_was:
            gc.enable()
    return {k: dict(_stats(samples[k]), repeats=repeats, inner=inner[k]) for k in keys}


def _py_loop(f, *args, **kw):
    def run(k):
        t0 = time.perf_counter()
        for _ in range(k):
            f(*args, **kw)
        return time.perf_counter() - t0
    return run


# ------------------------------------------------------------------ the Python side
def _python_function(case):
    return getattr(mcwarp, case["name"])


def _python_params(driver, fn):
    """The benchmark's parameter values, shaped as the Python function takes them."""
    params = getattr(fn, "warp", None) or getattr(fn, "function", None)
    out = []
    for p in params.params:
        v = driver.param(p.name)
        out.append(v if p.size == 1 else np.asarray(v).reshape(p.shape))
    return out


def _has_threads(fn):
    try:
        return "threads" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


# ------------------------------------------------------------------ the run
def plan(driver, ns, full, only):
    pattern = re.compile(only) if only else None
    for case in driver.cases:
        if pattern and not pattern.search(case["name"]):
            continue
        for n in ns:
            if n >= 1_000_000 and not full and not is_target(case):
                continue
            yield case, n


_NP_BUFFERS = {}


def _np_buffers(size, dtype):
    """A source (filled) and a destination array for numpy.copyto, kept between cases."""
    key = (size, np.dtype(dtype).name)
    if key not in _NP_BUFFERS:
        if len(_NP_BUFFERS) > 8:
            _NP_BUFFERS.clear()
        _NP_BUFFERS[key] = (np.full(size, 0.5, dtype), np.zeros(size, dtype))
    return _NP_BUFFERS[key]


def variants_for(n, full, threads, nlevels):
    """Which variants a (case, N) runs: everything in --full; in --quick the in-cache
    comparisons up to N = 1e5, the Python call against the kernel at 1e6, and the kernel
    against the memory bound (and the threads) at 1e7."""
    every = full or n <= 100_000
    v = {"levels": nlevels if every else 1,
         "batch_threads": threads > 1 and n >= (1000 if full else 100_000),
         "copy_threads": threads > 1 and (n >= 1000 if full else n == 100_000),
         "loops": every,
         "copy": full or n <= 1_000_000,
         "copy_ref": True,
         "python": full or n <= 1_000_000,
         "python_alloc": n <= 1000,
         "python_threads": threads > 1 and n >= 100_000 and (full or n <= 1_000_000),
         "numpy": n > 1 and every,
         "np_copy": n > 1 and every}
    return v


def measure_case(driver, case, n, *, repeats, target, full, threads, levels, check_bits):
    """The rows of one case at one N, all variants interleaved."""
    status = driver.prepare(case, n)
    x = driver.input_array(case, n)
    fn = _python_function(case)
    params = _python_params(driver, fn)
    dtype = np.float32 if case["prec"] == 32 else np.float64
    out_shape = (n,) if case["dim_out"] == 1 else (n, case["dim_out"])
    # the Python rows write where the C kernel writes (the driver's output buffer): the
    # two then differ only by the cost of the Python layer, not by where the memory lies
    out = driver.output_array(case, n)
    check = np.empty(out_shape, dtype=dtype)
    want = variants_for(n, full, threads, len(levels))
    timers, meta = {}, {}
    best = driver.isa_get()
    for level, name in levels[len(levels) - want["levels"]:]:  # the default level is last
        def c_batch(k, level=level):
            driver.isa_set(level)
            return driver.time("batch", 1, k)
        timers[("batch", name, 1)] = c_batch
    for v in ("batch", "copy"):
        if want[v + "_threads"]:
            def c_thr(k, v=v):
                driver.isa_set(best)
                return driver.time(v, threads, k)
            timers[(v, levels[-1][1] if v == "batch" else "", threads)] = c_thr
    if want["loops"]:
        for v in ("inline_o2", "inline_native", "inline_proj",
                  "naive_o2", "naive_native", "naive_proj"):
            if driver.has(case, v):
                timers[(v, "", 1)] = lambda k, v=v: driver.time(v, 1, k)
    for v in ("copy", "copy_ref"):
        if want[v]:
            timers[(v, "", 1)] = lambda k, v=v: driver.time(v, 1, k)
    if want["python"]:
        # one thread, as the C kernel it is compared with (python_threads: the split)
        timers[("python", "", 1)] = _py_loop(fn, x, *params, out=out, threads=1)
    if want["python_alloc"]:
        timers[("python_alloc", "", 1)] = _py_loop(fn, x, *params)
    if want["python_threads"] and _has_threads(fn):
        timers[("python_threads", "", threads)] = _py_loop(fn, x, *params, out=out, threads=threads)
    ref = NUMPY.get(case["name"])
    if ref is not None and want["numpy"]:
        timers[("numpy", "", 1)] = _py_loop(ref, x, *params)
    if want["np_copy"]:
        src, dst = _np_buffers(n * (case["dim_in"] + case["dim_out"]), dtype)
        timers[("np_copy", "", 1)] = _py_loop(np.copyto, dst, src)
        src5, dst5 = _np_buffers(5 * n, dtype)
        timers[("np_copy_ref", "", 1)] = _py_loop(np.copyto, dst5, src5)
    # N = 1e6 decides the Python-vs-kernel line (a 5 % effect): more and longer samples there
    if n >= 10_000_000:
        reps, tgt = max(3, repeats // 2), target
    elif n >= 1_000_000:
        reps, tgt = max(9, repeats), max(target, 5e-3)
    else:
        reps, tgt = repeats, target
    stats = time_interleaved(timers, n, reps, tgt)
    driver.isa_set(best)
    if check_bits:
        # the Python call and the driver's batch kernel are the same code: same bits
        fn(x, *params, out=check)
        driver.time("batch", 1, 1)
        meta["python_same_bits"] = bool(np.array_equal(check.view(np.uint8),
                                                       driver.output_array(case, n).view(np.uint8)))
    rows = []
    for (variant, isa, t), s in stats.items():
        rows.append(dict(case=case["name"], dtype=case["dtype"], n=n, variant=variant, isa=isa, threads=t,
                         status=status, **s))
    return rows, meta


def pointset_cases():
    """(name, mcwarp callable, scipy callable or None, n, d): from
    mcwarp._bench_points when present, else the four families against scipy.stats.qmc."""
    try:
        from . import _bench_points
        return list(_bench_points.pointset_cases())
    except ImportError:
        pass
    from scipy.stats import qmc
    seed_kw = "rng" if "rng" in inspect.signature(qmc.Sobol).parameters else "seed"
    cases = []
    for n, d in ((2**16, 2), (2**20, 2), (2**16, 8)):
        m = int(round(math.log2(n)))
        cases.append((f"sobol n=2^{m} d={d}", lambda n=n, d=d: mcwarp.sobol(n, d, rng=1),
                      lambda n=n, d=d: qmc.Sobol(d, scramble=True, **{seed_kw: 1}).random(n), n, d))
        cases.append((f"halton n=2^{m} d={d}", lambda n=n, d=d: mcwarp.halton(n, d, rng=1),
                      lambda n=n, d=d: qmc.Halton(d, scramble=True, **{seed_kw: 1}).random(n), n, d))
        cases.append((f"latin_hypercube n=2^{m} d={d}", lambda n=n, d=d: mcwarp.latin_hypercube(n, d, rng=1),
                      lambda n=n, d=d: qmc.LatinHypercube(d, **{seed_kw: 1}).random(n), n, d))
    for n in (2**16, 2**20):
        m = int(round(math.log2(n)))
        # scipy's stratified sample of [0, 1) is the 1-D Latin hypercube
        cases.append((f"stratified_1d n=2^{m} d=1", lambda n=n: mcwarp.stratified_1d(n, rng=1),
                      lambda n=n: qmc.LatinHypercube(1, **{seed_kw: 1}).random(n), n, 1))
    return cases


def measure_pointsets(repeats, target, small=False):
    """Point sets against their peer (scipy.stats.qmc, or the numpy formula the case names),
    interleaved; `small` (the quick run) keeps d <= 8."""
    rows = []
    for name, ours, theirs, n, d in pointset_cases():
        if small and d > 8:
            continue
        timers = {"mcwarp": lambda k, f=ours: _py_loop(f)(k)}
        if theirs is not None:
            timers["peer"] = lambda k, f=theirs: _py_loop(f)(k)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # scipy warns on n not a power of 2 (Sobol')
            st = time_interleaved(timers, n, repeats, target)
        m = int(round(math.log2(n)))
        label = f"{name} n=2^{m} d={d}" if 2**m == n else f"{name} n={n} d={d}"
        row = {"case": label, "n": n, "d": d,
               # the Done-when line: scipy.stats.qmc, or the numpy formula of a set scipy lacks
               "judged": "scipy" in name or name.startswith(("stratified", "jittered")),
               "mcwarp_ms": st["mcwarp"]["ns_median"] * n * 1e-6,
               "mcwarp_ms_min": st["mcwarp"]["ns_min"] * n * 1e-6,
               "mcwarp_ms_max": st["mcwarp"]["ns_max"] * n * 1e-6}
        if "peer" in st:
            row.update(peer_ms=st["peer"]["ns_median"] * n * 1e-6, peer_ms_min=st["peer"]["ns_min"] * n * 1e-6,
                       peer_ms_max=st["peer"]["ns_max"] * n * 1e-6)
        rows.append(row)
    return rows


def machine_info(argv):
    info = {"date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "command": "python -m mcwarp.bench " + " ".join(argv),
            "python": platform.python_version(), "numpy": np.__version__,
            "mcwarp": mcwarp.__version__, "cpu_count": os.cpu_count(), "platform": platform.platform()}
    try:
        import scipy
        info["scipy"] = scipy.__version__
    except ImportError:
        info["scipy"] = None
    try:
        with open("/proc/cpuinfo") as f:
            text = f.read()
        model = re.search(r"^model name\s*:\s*(.*)$", text, re.M)
        flags = re.search(r"^flags\s*:\s*(.*)$", text, re.M)
        info["cpu"] = model.group(1).strip() if model else platform.processor()
        have = set(flags.group(1).split()) if flags else set()
        info["cpu_flags"] = sorted(have & {"sse2", "sse4_2", "avx", "avx2", "fma", "avx512f",
                                           "avx512dq", "avx512bw", "avx512vl"})
    except OSError:
        info["cpu"] = platform.processor()
    try:
        cc = os.environ.get("CC", "cc")
        info["compiler"] = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        info["compiler"] = None
    try:
        info["git_commit"] = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=_bench_driver.ROOT,
                                            capture_output=True, text=True).stdout.strip() or None
    except OSError:
        info["git_commit"] = None
    info["flags"] = {
        "library": "-O3 -ffp-contract=off -fno-math-errno -fno-trapping-math",
        "inline_o2": "-std=gnu99 -O2", "inline_native": "-std=gnu99 -O3 -march=native",
        "inline_proj": "-std=c99 -O3 -ffp-contract=off -fno-math-errno -fno-trapping-math",
    }
    info["mcwarp_isa"] = mcwarp.isa() if hasattr(mcwarp, "isa") else None
    return info


#: libm's transcendental functions (either precision); sqrt, fabs, fma ... are not.
LIBM_TRANSCENDENTAL = {f + suf for f in ("sin", "cos", "sincos", "tan", "asin", "acos", "atan", "atan2", "exp",
                                        "exp2", "expm1", "log", "log2", "log10", "log1p", "pow", "erf", "erfc",
                                        "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "cbrt", "hypot")
                       for suf in ("", "f")}


def _own_transcendental():
    """mcwarp's own elementary functions: those defined in csrc/mcwarp/impl/vmath.inl, and
    the sin/cos polynomials (names with "sincos")."""
    names = set()
    try:
        with open(os.path.join(_bench_driver.ROOT, "csrc", "mcwarp", "impl", "vmath.inl")) as f:
            names |= set(re.findall(r"^static inline [^(]*MCW_FN\((\w+)\)\s*\(", f.read(), re.M))
    except OSError:
        pass
    return names


def _call_graph(obj, in_loops=False):
    """{function: set of called symbols} from `objdump -dr` of an object built with
    -fno-inline -ffunction-sections (every call a relocation).  With in_loops, only the
    calls that lie inside a loop of the function (between a backward branch and its
    target): what the function calls once per point, not once per call."""
    text = subprocess.run(["objdump", "-dr", "--no-show-raw-insn", obj], capture_output=True, text=True,
                          check=True).stdout
    graph, current, calls, loops = {}, None, [], []

    def close():
        if current is not None:
            graph.setdefault(current, set()).update(
                sym for at, sym in calls if not in_loops or any(lo <= at <= hi for lo, hi in loops))

    for line in text.splitlines():
        m = re.match(r"^[0-9a-f]+ <([\w.]+)>:", line)
        if m:
            close()
            current, calls, loops = m.group(1).split(".")[0], [], []
            continue
        j = re.match(r"^\s*([0-9a-f]+):\s+(?:j\w*|b(?:\.\w+)?|c?bn?z|tbn?z)\s+(?:[^,]*,\s*)*([0-9a-f]+) <", line)
        if j and int(j.group(2), 16) < int(j.group(1), 16):
            loops.append((int(j.group(2), 16), int(j.group(1), 16)))
        r = re.search(r"^\s*([0-9a-f]+):\s+R_(?:X86_64_(?:PLT32|PC32)|AARCH64_(?:CALL26|JUMP26))\s+([\w.]+)",
                      line)
        if r and current is not None:
            sym = r.group(2)
            if sym.startswith(".text."):
                sym = sym[len(".text."):]
            if not sym.startswith("."):
                calls.append((int(r.group(1), 16), sym.split(".")[0]))
    close()
    return graph


def transcendental_calls():
    """{"inline"|"naive": {"<C name>|<f32|f64>": sorted transcendental functions it reaches}}
    for every inline and naive loop of the driver: its call graph in build/bench/loops_probe.o
    (bench/loops.c at -O1 -fno-inline), libm's transcendental functions and mcwarp's own
    (vmath.inl, the sincos polynomials), without the precision suffix.  None without objdump."""
    obj = os.path.join(_bench_driver.ROOT, "build", "bench", "loops_probe.o")
    try:
        graph = _call_graph(obj)
        per_point = _call_graph(obj, in_loops=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    own = _own_transcendental()

    def label(sym):
        base = re.sub(r"_f(32|64)$", "", sym)
        if sym in LIBM_TRANSCENDENTAL:
            return sym
        if base in own or "sincos" in base:
            return base + " (mcwarp)"
        return None

    memo = {}

    def reach(fn, seen):
        if fn in memo:
            return memo[fn]
        out = set()
        for callee in graph.get(fn, ()):
            tag = label(callee)
            if tag:
                out.add(tag)
            elif callee in graph and callee not in seen:
                out |= reach(callee, seen | {callee})
        memo[fn] = out
        return out

    def reach_per_point(fn):
        out = set()
        for callee in per_point.get(fn, ()):
            tag = label(callee)
            if tag:
                out.add(tag)
            elif callee in graph:
                out |= reach(callee, {fn, callee})
        return out

    calls = {"inline": {}, "naive": {}, "naive_per_point": {}}
    for fn in graph:
        m = re.match(r"^(inl|nv)_(\w+)_(f32|f64)$", fn)
        if m:
            key = f"{m.group(2)}|{m.group(3)}"
            calls["inline" if m.group(1) == "inl" else "naive"][key] = sorted(reach(fn, {fn}))
            if m.group(1) == "nv":
                calls["naive_per_point"][key] = sorted(reach_per_point(fn))
    return calls


def run(ns=QUICK_NS, *, full=False, repeats=5, target_ms=2.0, only=None, threads=None, pointsets=True,
        progress=None, isa_levels=True, check_bits=True):
    """All rows of a run (without writing anything): {"rows", "pointsets", "meta",
    "cases", "isa_levels", "threads"}."""
    driver = _bench_driver.Driver()
    threads = os.cpu_count() if threads is None else threads
    if threads > 1:
        driver.set_threads(threads)
    levels = driver.isa_levels()
    best = driver.isa_get()
    levels = sorted(levels, key=lambda lv: (lv[0] == best, lv[0]))  # the default level last
    if not isa_levels:
        levels = [lv for lv in levels if lv[0] == best]
    work = list(plan(driver, ns, full, only))
    rows, meta = [], {}
    t0 = time.time()
    for i, (case, n) in enumerate(work):
        r, m = measure_case(driver, case, n, repeats=repeats, target=target_ms * 1e-3, full=full,
                            threads=threads, levels=levels, check_bits=check_bits and n <= 100_000)
        rows += r
        if m:
            meta.setdefault(f"{case['name']}|{case['dtype']}", {}).update(m)
        if progress:
            progress(i + 1, len(work), case, n, time.time() - t0)
    points = measure_pointsets(max(3, repeats), target_ms * 1e-3, small=not full) if pointsets else []
    return {"rows": rows, "pointsets": points, "meta": meta,
            "cases": [{k: c[k] for k in ("name", "kind", "stem", "dtype", "dim_in", "dim_out", "naive")}
                      for c in driver.cases],
            "isa_levels": [name for _, name in levels], "isa_default": driver.lib.mcwb_isa_name(best).decode(),
            "threads": threads, "transcendental": transcendental_calls()}


def _round(v):
    return float(f"{v:.5g}") if isinstance(v, float) else v


def write_results(res, path):
    """bench/results.json: one row a line (times to 5 significant digits), the rest indented."""
    rows = res.get("rows", [])
    head = {k: v for k, v in res.items() if k != "rows"}
    text = json.dumps(head, indent=1)
    body = ",\n".join(json.dumps({k: _round(v) for k, v in r.items()}) for r in rows)
    with open(path, "w") as f:
        f.write(text[:-2] + ',\n "rows": [\n' + body + "\n ]\n}\n")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(prog="python -m mcwarp.bench", description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true", help="(default) every case at N <= 1e5, targets to 1e7")
    mode.add_argument("--full", action="store_true", help="every case at every N")
    parser.add_argument("--ns", type=lambda s: [int(float(v)) for v in s.split(",")],
                        help="comma-separated N values (default 1,1e3,1e5,1e6,1e7)")
    parser.add_argument("--only", help="regular expression: only the cases whose C name matches")
    parser.add_argument("--repeats", type=int, default=None, help="repeats per row (default 5 quick, 9 full)")
    parser.add_argument("--target-ms", type=float, default=None, help="time of one timed sample (default 0.5 ms quick, 2 ms full)")
    parser.add_argument("--threads", type=int, default=None, help="'all threads' (default os.cpu_count())")
    parser.add_argument("--no-pointsets", action="store_true")
    parser.add_argument("--stat", choices=("min", "median"), default="min",
                        help="the statistic of the repeats that ratios and verdicts use (default min)")
    parser.add_argument("--out", default=RESULTS, help="results JSON (default bench/results.json)")
    parser.add_argument("--docs", default=os.path.join(_bench_driver.ROOT, "docs", "performance.md"),
                        help="the markdown written (docs/performance.md; '' for none)")
    parser.add_argument("--docs-only", action="store_true", help="regenerate the docs from --out, measure nothing")
    args = parser.parse_args(argv)
    from . import _bench_docs
    peers = os.path.join(os.path.dirname(os.path.abspath(args.out)), "peers.json")
    if args.docs_only:
        with open(args.out) as f:
            res = json.load(f)
        if os.path.exists(peers):  # the latest `make bench-peers` run
            with open(peers) as f:
                res["peers"] = json.load(f)
        res["stat"] = args.stat
        _bench_docs.write(res, args.docs)
        print(f"wrote {args.docs}")
        return 0
    ns = args.ns or (FULL_NS if args.full else QUICK_NS)
    repeats = args.repeats or (9 if args.full else 5)
    target = args.target_ms or (2.0 if args.full else 0.5)

    def progress(i, total, case, n, elapsed):
        if sys.stderr.isatty() or i == total or i % 25 == 0:
            print(f"\r[{i}/{total}] {case['name']} {case['dtype']} N={n}  {elapsed:.0f} s", end="",
                  file=sys.stderr, flush=True)
    try:
        res = run(ns, full=args.full, repeats=repeats, target_ms=target, only=args.only, threads=args.threads,
                  pointsets=not args.no_pointsets, progress=progress)
    except _bench_driver.DriverMissing as e:
        print(f"mcwarp.bench: {e}", file=sys.stderr)
        return 2
    print(file=sys.stderr)
    res["machine"] = machine_info(argv)
    res["mode"] = "full" if args.full else "quick"
    res["stat"] = args.stat
    if os.path.exists(peers):
        with open(peers) as f:
            res["peers"] = json.load(f)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    write_results(res, args.out)
    print(f"wrote {args.out}")
    if args.docs:
        _bench_docs.write(res, args.docs)
        print(f"wrote {args.docs}")
    print(_bench_docs.summary(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
