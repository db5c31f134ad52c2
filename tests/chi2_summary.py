"""Print the p-values of the chi-square suite (the cases of tests/test_warps.py).

Run: ``make chi2-summary`` (or ``.venv/bin/python tests/chi2_summary.py``).  Under a
correct suite the p-values are uniform on [0, 1]; the summary shows their spread, the
smallest against the Sidak per-test level, and a Kolmogorov-Smirnov test of
uniformity over the suite.
"""
import os
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import mcwarp  # noqa: E402
from mcwarp import validate  # noqa: E402
from test_warps import ALPHA, ALPHA_TEST, CHI2_CASES, N_CHI2, domain_of, pdf_of, sampler_of, seed_of  # noqa: E402


def main():
    rows = []
    for case, dtype in CHI2_CASES:
        if case == "rejection":
            sampler = lambda n, rng, dt=dtype: mcwarp.sample_uniform_disk_rejection(n, rng=rng, dtype=dt)[0]  # noqa: E731
            pdf, domain, name = mcwarp.square_to_uniform_disk_pdf, validate.Domain.disk(), "rejection"
        else:
            sampler, pdf, domain, name = sampler_of(case, dtype), pdf_of(case, np.float64), domain_of(case), case.id
        res = validate.chi2_test(sampler, pdf, domain, n_samples=N_CHI2, seed=seed_of(name, dtype.__name__),
                                 alpha=ALPHA_TEST)
        rows.append((f"{name} ({np.dtype(dtype).name})", res.pvalue, res.dof))
    width = max(len(r[0]) for r in rows)
    for name, p, dof in rows:
        print(f"{name:<{width}}  p = {p:.4f}  ({dof} dof)")
    p = np.array([r[1] for r in rows])
    q = np.quantile(p, [0.0, 0.25, 0.5, 0.75, 1.0])
    print(f"\n{len(p)} chi-square tests of {N_CHI2} samples; Sidak per-test level {ALPHA_TEST:.3g} "
          f"(family {ALPHA}).")
    print("p-values: min {:.3f}, quartiles {:.3f} / {:.3f} / {:.3f}, max {:.3f}".format(*q))
    print(f"uniformity of the p-values over the suite: KS p = {stats.kstest(p, 'uniform').pvalue:.3f}")


if __name__ == "__main__":
    main()
