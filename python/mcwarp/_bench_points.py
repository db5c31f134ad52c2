"""Point-set benchmark cases: mcwarp's generators side by side with ``scipy.stats.qmc``.

``pointset_cases()`` is what the benchmark (``python -m mcwarp.bench``) times; it does not
time anything itself.  Each case is ``(name, mcwarp_callable, peer_callable_or_None, n, d)``:
both callables take no argument and return the ``(n, d)`` float64 points.  The peer is
``scipy.stats.qmc`` where it has the same point set (Sobol', Halton, Latin hypercube, each
scrambled and not; the engine is constructed inside the call, as a user does for one set,
so scipy's permutation / scramble setup is counted like mcwarp's), and a plain numpy
formula over ``numpy.random.Generator.random`` where scipy has none (stratified 1-D,
jittered 2-D; CMJ and pmj02 against i.i.d. ``rng.random``, the cost floor of any random
set).  The case name says which peer it is.  Sizes: n in {2^10, 2^16, 2^20} and, for the
d-dimensional sets, d in {2, 8, 32}.

``python -m mcwarp._bench_points`` runs a quick interleaved timing of all the cases (median
of repeats, mcwarp and peer alternating) and prints the ratios; ``--quick`` fewer repeats.
"""
from __future__ import annotations

import warnings

import numpy as np

SIZES = (2**10, 2**16, 2**20)
DIMS = (2, 8, 32)


def _scipy_qmc():
    try:
        from scipy.stats import qmc
    except ImportError:  # scipy is a test dependency, not a runtime one
        return None
    return qmc


def _cases_for(sizes=SIZES, dims=DIMS):
    import mcwarp

    qmc = _scipy_qmc()
    cases = []

    def add(name, ours, peer, n, d):
        cases.append((name, ours, peer, n, d))

    for n in sizes:
        for d in dims:
            for scr in (True, False):
                tag = "scrambled" if scr else "plain"
                add(f"halton {tag} [scipy qmc.Halton]",
                    lambda n=n, d=d, s=scr: mcwarp.halton(n, d, scramble=s, rng=1),
                    None if qmc is None else
                    (lambda n=n, d=d, s=scr: qmc.Halton(d, scramble=s, seed=1).random(n)),
                    n, d)
                add(f"sobol {tag} [scipy qmc.Sobol]",
                    lambda n=n, d=d, s=scr: mcwarp.sobol(n, d, scramble=s, rng=1),
                    None if qmc is None else
                    (lambda n=n, d=d, s=scr: qmc.Sobol(d, scramble=s, seed=1).random(n)),
                    n, d)
                kind = "jittered" if scr else "centred"
                add(f"latin_hypercube {kind} [scipy qmc.LatinHypercube]",
                    lambda n=n, d=d, s=scr: mcwarp.latin_hypercube(n, d, jitter=s, rng=1),
                    None if qmc is None else
                    (lambda n=n, d=d, s=scr: qmc.LatinHypercube(d, scramble=s, seed=1).random(n)),
                    n, d)
            add("cmj [numpy rng.random]",
                lambda n=n, d=d: mcwarp.cmj(n, d, rng=1),
                lambda n=n, d=d: np.random.default_rng(1).random((n, d)), n, d)

        def strat_np(n=n):
            rng = np.random.default_rng(1)
            return ((np.arange(n) + rng.random(n)) / n)[:, None]

        add("stratified_1d jittered [numpy (arange + rng.random) / n]",
            lambda n=n: mcwarp.stratified_1d(n, rng=1), strat_np, n, 1)
        side = int(round(n ** 0.5))

        def jit_np(side=side):
            rng = np.random.default_rng(1)
            j = np.arange(side * side)
            out = np.empty((side * side, 2))
            xi = rng.random((side * side, 2))
            out[:, 0] = (j % side + xi[:, 0]) / side
            out[:, 1] = (j // side + xi[:, 1]) / side
            return out

        add("jittered_2d [numpy grid + rng.random]",
            lambda side=side: mcwarp.jittered_2d(side, side, rng=1), jit_np, side * side, 2)
        add("pmj02 [numpy rng.random]", lambda n=n: mcwarp.pmj02(n, rng=1),
            lambda n=n: np.random.default_rng(1).random((n, 2)), n, 2)
    return cases


def pointset_cases():
    """The point-set benchmark cases: a list of ``(name, mcwarp_callable, peer_or_None, n, d)``.

    n in {2^10, 2^16, 2^20}, d in {2, 8, 32} (1 and 2 for the stratified sets), mcwarp in
    float64 against ``scipy.stats.qmc`` (or the numpy formula named in brackets).
    """
    return _cases_for()


def _time(f, repeats):
    import time

    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return ts


def main(argv=None):
    import argparse

    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="fewer repeats")
    p.add_argument("--filter", default="", help="only cases whose name contains this")
    p.add_argument("--rounds", type=int, default=0, help="interleaved rounds (default by n)")
    args = p.parse_args(argv)
    warnings.simplefilter("ignore")
    rows = []
    for name, ours, peer, n, d in pointset_cases():
        if args.filter not in name:
            continue
        rounds = args.rounds or (3 if args.quick else 7) * (1 if n >= 2**20 else 3)
        ours(), peer and peer()  # warm-up
        to, tp = [], []
        for _ in range(rounds):  # interleaved: one of ours, one of the peer's
            to += _time(ours, 1)
            if peer is not None:
                tp += _time(peer, 1)
        mo = float(np.median(to))
        mp = float(np.median(tp)) if tp else float("nan")
        rows.append((name, n, d, mo, mp))
        print(f"{name:58s} n=2^{int(np.log2(n)):<2d} d={d:<2d} mcwarp {mo * 1e3:9.3f} ms  "
              f"peer {mp * 1e3:9.3f} ms  ratio {mo / mp:6.3f}", flush=True)
    return rows


if __name__ == "__main__":
    main()
