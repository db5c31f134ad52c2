"""``make bench-peers``: mcwarp's batch kernels side by side with a JIT-compiled renderer's
warp module (Mitsuba 3's ``mitsuba.warp``, LLVM variant, one thread), in one process.

Run by bench/peers.sh in its own venv (.venv-peers, requirements-peers.txt) with the
source tree's ``python/`` on the path; mcwarp's numbers come from the C driver
(build/bench/libmcwbench.so, the kernel called from C, one thread), interleaved with the
peer's calls on the same input points, float32, N = 1e7 (``--n``).  Writes
bench/peers.json, which ``python -m mcwarp.bench`` folds into docs/performance.md.

Peer timings: ``peer`` is the call with its input already in Dr.Jit arrays, the result
evaluated (``dr.eval``) and the thread synchronised (``dr.sync_thread``); the JIT's kernel
is compiled and cached by the warm-up calls first.  ``peer+numpy`` adds the transfer from
the (n, d) numpy input to Dr.Jit arrays and of the result back to numpy (``np.array``).
"""
from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import sys
import time

import numpy as np


def _peer_params(stem, driver):
    """The peer's extra arguments for the benchmark's parameter values."""
    if "cone" in stem:
        return [math.cos(driver.param("half_angle"))]
    if "beckmann" in stem:
        return [driver.param("alpha")[0]]  # isotropic: the benchmark's alpha_x == alpha_y
    if "von_mises_fisher" in stem:
        return [driver.param("kappa")]
    return []


#: (mcwarp stem, the peer's names of forward, pdf, inverse): the warps both have with the
#: same meaning (and parameters that translate: half-angle -> cos_cutoff, alpha -> alpha_x).
SHARED = (
    ("square_to_uniform_disk", "square_to_uniform_disk", "square_to_uniform_disk_pdf", "uniform_disk_to_square"),
    ("square_to_uniform_disk_concentric", "square_to_uniform_disk_concentric",
     "square_to_uniform_disk_concentric_pdf", "uniform_disk_to_square_concentric"),
    ("square_to_uniform_sphere", "square_to_uniform_sphere", "square_to_uniform_sphere_pdf", "uniform_sphere_to_square"),
    ("square_to_uniform_hemisphere", "square_to_uniform_hemisphere", "square_to_uniform_hemisphere_pdf",
     "uniform_hemisphere_to_square"),
    ("square_to_cosine_hemisphere", "square_to_cosine_hemisphere", "square_to_cosine_hemisphere_pdf",
     "cosine_hemisphere_to_square"),
    ("square_to_uniform_cone", "square_to_uniform_cone", "square_to_uniform_cone_pdf", "uniform_cone_to_square"),
    ("square_to_beckmann", "square_to_beckmann", "square_to_beckmann_pdf", "beckmann_to_square"),
    ("square_to_von_mises_fisher", "square_to_von_mises_fisher", "square_to_von_mises_fisher_pdf",
     "von_mises_fisher_to_square"),
    ("square_to_std_normal", "square_to_std_normal", "square_to_std_normal_pdf", None),
    ("square_to_tent", "square_to_tent", "square_to_tent_pdf", "tent_to_square"),
    ("square_to_uniform_triangle", "square_to_uniform_triangle", "square_to_uniform_triangle_pdf",
     "uniform_triangle_to_square"),
)


def _median(xs):
    return float(np.median(xs))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m mcwarp._bench_peers")
    parser.add_argument("--n", type=float, default=1e7)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--only", default=None, help="substring of the mcwarp stems to run")
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    n = int(args.n)

    import drjit as dr
    import mitsuba as mi

    variant = next((v for v in ("llvm_ad_rgb", "llvm_rgb") if v in mi.variants()), None)
    if variant is None:
        print(f"bench-peers: skipped: this Mitsuba build has no LLVM variant ({mi.variants()})")
        return 0
    mi.set_variant(variant)
    dr.set_thread_count(1)

    from mcwarp import _bench_driver
    driver = _bench_driver.Driver(make=False)
    driver.set_threads(1)

    def to_dr(x):
        if x.ndim == 1:
            return mi.Float(np.ascontiguousarray(x))
        cols = [np.ascontiguousarray(x[:, k]) for k in range(x.shape[1])]
        return mi.Point2f(*cols) if x.shape[1] == 2 else mi.Vector3f(*cols)

    def peer_timer(f, x_np, extra):
        x_dr = to_dr(x_np)
        dr.eval(x_dr)
        dr.sync_thread()

        def bare():
            t0 = time.perf_counter()
            y = f(x_dr, *extra)
            dr.eval(y)
            dr.sync_thread()
            return time.perf_counter() - t0

        def with_numpy():
            t0 = time.perf_counter()
            y = f(to_dr(x_np), *extra)
            dr.eval(y)
            dr.sync_thread()
            np.array(y)
            return time.perf_counter() - t0
        y = f(x_dr, *extra)
        dr.eval(y)
        constant = dr.width(y) < x_np.shape[0]  # a literal: the peer wrote no array
        return bare, with_numpy, constant

    rows = []
    for stem, *names in SHARED:
        if args.only and args.only not in stem:
            continue
        for kind, pname in zip(("forward", "pdf", "inverse"), names):
            if pname is None:
                continue
            case = next((c for c in driver.cases if c["stem"] == stem and c["kind"] == kind and c["prec"] == 32), None)
            f = getattr(mi.warp, pname, None)
            if case is None or f is None:
                continue
            driver.prepare(case, n)
            x = driver.input_array(case, n).copy()
            extra = _peer_params(stem, driver)
            bare, with_np, constant = peer_timer(f, x, extra)
            timers = {"mcwarp": lambda: driver.time("batch", 1, 1),
                      "copy": lambda: driver.time("copy_ref", 1, 1),
                      "peer": bare, "peer_numpy": with_np}
            for t in timers.values():  # warm-up: the JIT compiles and caches its kernel
                t()
                t()
            samples = {k: [] for k in timers}
            keys = list(timers)
            for r in range(args.repeats):
                for k in keys[r % 4:] + keys[:r % 4]:
                    samples[k].append(1e9 * timers[k]() / n)
            row = {"mcwarp": case["name"], "peer": f"mitsuba.warp.{pname}", "kind": kind, "n": n,
                   "mcwarp_ns": _median(samples["mcwarp"]), "peer_ns": _median(samples["peer"]),
                   "peer_ns_numpy": _median(samples["peer_numpy"]), "copy_ns": _median(samples["copy"]),
                   "peer_constant": bool(constant)}
            for k in keys:
                row[f"{k}_min"], row[f"{k}_max"] = float(min(samples[k])), float(max(samples[k]))
            rows.append(row)
            print(f"{case['name']:<40} mcwarp {row['mcwarp_ns']:7.2f} ns  peer {row['peer_ns']:7.2f} ns  "
                  f"(+numpy {row['peer_ns_numpy']:7.2f})  20 B copy {row['copy_ns']:5.2f} ns", flush=True)
    out = args.out or os.path.join(_bench_driver.ROOT, "bench", "peers.json")
    res = {"command": "make bench-peers", "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
           "peer_version": f"mitsuba {mi.__version__}, drjit {dr.__version__}", "variant": variant,
           "peer_threads": dr.thread_count(), "n": n, "dtype": "float32", "repeats": args.repeats,
           "numpy": np.__version__, "rows": rows,
           "notes": "Parameters: cone half-angle 0.3 (the peer's cos_cutoff = cos 0.3), Beckmann alpha 0.3 "
                    "(isotropic), von Mises-Fisher kappa 15. A peer pdf marked `constant` returns a "
                    "literal (one value, no array written: its density without the domain test), so its "
                    "time is not comparable. mcwarp at its default dispatch level "
                    f"(`{driver.lib.mcwb_isa_name(driver.isa_get()).decode()}`)."}
    with open(out, "w") as f:
        json.dump(res, f, indent=1)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
