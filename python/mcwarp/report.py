"""Error against run time: the main job of ``make report`` (first version).

For each integration problem (a *scene*) with a closed-form reference, each
estimator is run at N = 2^4 ... 2^20 samples; the table gives N, the wall time of
the estimate, the absolute error against the reference and the estimator's own
standard error (sample standard deviation of f/p over sqrt(N)).  The time covers
drawing the uniform numbers, the warp (C batch kernel) and evaluating f/p.

Scenes of this version (the lecture's examples):

* ``pi``: pi by hit-or-miss in the quarter disk -- 4 * fraction of uniform points
  of the unit square with x^2 + y^2 < 1.
* ``uniform-sky``: irradiance E = int L cos(theta) dw = pi under a uniform sky L = 1,
  by uniform hemisphere sampling (f/p = 2 pi cos(theta)) and by cosine sampling
  (f/p = pi for every sample: zero variance, the lecture's "p proportional to f").

Run ``python -m mcwarp.report`` (or ``mcwarp-report``); ``--help`` lists options.
"""
from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time

import numpy as np

import mcwarp


@dataclasses.dataclass(frozen=True)
class Estimator:
    """One way to estimate a scene's integral: ``sample(n, rng)`` returns the n
    per-sample estimates f(x_i)/p(x_i), whose mean is the estimate."""

    name: str
    sample: object


@dataclasses.dataclass(frozen=True)
class Scene:
    name: str
    description: str
    reference: float
    estimators: tuple


def _hit_or_miss(n, rng):
    u = rng.random((n, 2))
    return 4.0 * (np.einsum("ij,ij->i", u, u) < 1.0)


def _irradiance_uniform(n, rng):
    w = mcwarp.square_to_uniform_hemisphere(rng.random((n, 2)))
    return w[:, 2] / mcwarp.square_to_uniform_hemisphere_pdf(w)


def _irradiance_cosine(n, rng):
    w = mcwarp.square_to_cosine_hemisphere(rng.random((n, 2)))
    return w[:, 2] / mcwarp.square_to_cosine_hemisphere_pdf(w)


SCENES = (
    Scene("pi", "pi by hit-or-miss in the quarter disk", math.pi,
          (Estimator("hit-or-miss", _hit_or_miss),)),
    Scene("uniform-sky", "irradiance under a uniform sky, E = pi", math.pi,
          (Estimator("uniform hemisphere", _irradiance_uniform),
           Estimator("cosine", _irradiance_cosine))),
)


@dataclasses.dataclass(frozen=True)
class Row:
    scene: str
    estimator: str
    n: int
    seconds: float
    estimate: float
    error: float
    std_error: float


def run(scenes=SCENES, log2_min=4, log2_max=20, seed=0):
    """Run every estimator of every scene at N = 2^log2_min ... 2^log2_max."""
    rows = []
    for si, scene in enumerate(scenes):
        for ei, est in enumerate(scene.estimators):
            for k in range(log2_min, log2_max + 1):
                n = 2**k
                rng = np.random.default_rng([seed, si, ei, k])
                t0 = time.perf_counter()
                values = est.sample(n, rng)
                estimate = float(np.mean(values))
                seconds = time.perf_counter() - t0
                se = float(np.std(values, ddof=1) / math.sqrt(n))
                rows.append(Row(scene.name, est.name, n, seconds, estimate,
                                abs(estimate - scene.reference), se))
    return rows


def format_table(rows, scenes=SCENES):
    out = []
    for scene in scenes:
        out.append(f"\n{scene.name}: {scene.description} (reference {scene.reference:.15g})")
        out.append(f"{'estimator':<20} {'N':>8} {'time [ms]':>10} {'estimate':>18} "
                   f"{'|error|':>10} {'std error':>10}")
        for r in rows:
            if r.scene == scene.name:
                out.append(f"{r.estimator:<20} {r.n:>8} {1e3 * r.seconds:>10.3f} "
                           f"{r.estimate:>18.12f} {r.error:>10.3g} {r.std_error:>10.3g}")
    return "\n".join(out)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="mcwarp-report", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0, help="seed of every estimate (default 0)")
    parser.add_argument("--max-log2", type=int, default=20, help="largest N is 2^this (default 20)")
    parser.add_argument("--quick", action="store_true", help="N up to 2^12 only")
    args = parser.parse_args(argv)
    top = 12 if args.quick else args.max_log2
    if not 4 <= top <= 26:
        parser.error("--max-log2 must be between 4 and 26")
    rows = run(log2_max=top, seed=args.seed)
    print(f"mcwarp {mcwarp.__version__}: error against run time")
    print(format_table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
