/* tests/c/test_estimator.c -- the streaming accumulator (mcwarp/estimator.h, csrc/estimator.c).
 *
 * One-at-a-time (Welford), array (blockwise two-pass) and merged-chunk (Chan) forms agree
 * with a long-double two-pass reference (mean 1e-15 relative, Welford's 1e-13; variance
 * 1e-12 for arrays, 1e-13 for the rest) and stay close on data with a huge offset (1e9 +
 * noise of 1: Welford 1e-6, merged chunks 1e-7, arrays 1e-12 in the variance); float32 data are
 * accumulated in double; non-finite samples are reported; empty states give NaN. */
#include <stdio.h>

#include "mcwarp/batch.h"
#include "mcwarp/estimator.h"
#include "mcwarp/pcg32.h"

#include "check.h"

#define N 100003
static double x[N];
static float xf[N];

/* Neumaier's compensated sum of v[i] - m (squared if sq): the reference where long
 * double is no wider than double (valgrind: see long_double_is_wide in check.h). */
static double neumaier(const double *v, size_t n, double m, int sq) {
    double s = 0, c = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        double d = v[i] - m, y = sq ? d * d : d, t = s + y;
        c += fabs(s) >= fabs(y) ? (s - t) + y : (y - t) + s;
        s = t;
    }
    return s + c;
}

static void reference(const double *v, size_t n, double *mean, double *var) {
    long double s = 0, q = 0, m;
    size_t i;
    if (!long_double_is_wide()) {
        double md = neumaier(v, n, 0.0, 0) / (double)n;
        md += neumaier(v, n, md, 0) / (double)n; /* the mean's rounding, corrected */
        *mean = md;
        *var = neumaier(v, n, md, 1) / (double)(n - 1);
        return;
    }
    for (i = 0; i < n; ++i) s += (long double)v[i];
    m = s / n;
    for (i = 0; i < n; ++i) q += ((long double)v[i] - m) * ((long double)v[i] - m);
    *mean = (double)m;
    *var = (double)(q / (n - 1));
}

static int close_rel(double a, double b, double tol) {
    return isfinite(a) && fabs(a - b) <= tol * fabs(b);
}

static void run(const char *name, double offset, double welford_var_tol, double merged_var_tol) {
    const double mean_tol = 1e-15;
    mcw_pcg32 rng;
    mcw_welford_f64 one = mcw_welford_init(), arr = mcw_welford_init(), merged = mcw_welford_init();
    mcw_welford_f64 f32 = mcw_welford_init();
    double m, v, mf, vf;
    size_t i, start = 0;
    mcw_pcg32_seed(&rng, 5u, 1u);
    for (i = 0; i < N; ++i) {
        x[i] = offset + 2.0 * mcw_pcg32_next_f64(&rng) - 1.0 + (i % 3);
        xf[i] = (float)x[i];
    }
    reference(x, N, &m, &v);
    for (i = 0; i < N; ++i) mcw_welford_add(&one, x[i]);
    check(mcw_welford_add_f64_n(&arr, N, x) == MCW_OK, "status ok", name);
    /* chunks of irregular sizes, each accumulated alone, then merged in order */
    while (start < N) {
        size_t len = 1 + (size_t)mcw_pcg32_bounded(&rng, 5000);
        mcw_welford_f64 part = mcw_welford_init();
        if (len > N - start) len = N - start;
        if (len % 2) {
            mcw_welford_add_array_f64(&part, len, x + start);
        } else {
            for (i = 0; i < len; ++i) mcw_welford_add(&part, x[start + i]);
        }
        check(mcw_welford_merge_n(&merged, 1, &part) == MCW_OK, "merge status", name);
        start += len;
    }
    check(one.count == N && arr.count == N && merged.count == N, "counts", name);
    check(close_rel(mcw_welford_mean(&one), m, 1e-13), "Welford mean", name);
    check(close_rel(mcw_welford_mean(&arr), m, mean_tol), "array mean", name);
    check(close_rel(mcw_welford_mean(&merged), m, mean_tol), "merged mean", name);
    check(close_rel(mcw_welford_variance(&one, 1), v, welford_var_tol), "Welford variance", name);
    check(close_rel(mcw_welford_variance(&arr, 1), v, 1e-12), "array variance", name);
    check(close_rel(mcw_welford_variance(&merged, 1), v, merged_var_tol), "merged variance", name);
    check(close_rel(mcw_welford_stderr(&arr), sqrt(v / N), 1e-12), "stderr", name);
    /* float32 data: the same statistics as the float32 values converted to double */
    for (i = 0; i < N; ++i) x[i] = (double)xf[i];
    reference(x, N, &mf, &vf);
    check(mcw_welford_add_f32_n(&f32, N, xf) == MCW_OK, "f32 status", name);
    check(close_rel(mcw_welford_mean(&f32), mf, mean_tol), "f32 data mean (in double)", name);
    check(close_rel(mcw_welford_variance(&f32, 1), vf, offset > 0 ? 1e-6 : 1e-12),
          "f32 data variance (in double)", name);
    printf("estimator %s: relative error of mean / variance: Welford %.2g / %.2g, array %.2g / "
           "%.2g, merged chunks %.2g / %.2g\n", name, fabs(mcw_welford_mean(&one) / m - 1),
           fabs(mcw_welford_variance(&one, 1) / v - 1), fabs(mcw_welford_mean(&arr) / m - 1),
           fabs(mcw_welford_variance(&arr, 1) / v - 1), fabs(mcw_welford_mean(&merged) / m - 1),
           fabs(mcw_welford_variance(&merged, 1) / v - 1));
}

int main(void) {
    mcw_welford_f64 e = mcw_welford_init(), a = mcw_welford_init();
    double bad[3] = {1.0, (double)NAN, 2.0};
    /* bounds: 30x the measured errors (offset 1e9: the rounding of the mean, see estimator.h) */
    run("offset 0", 0.0, 1e-13, 1e-13);
    run("offset 1e9", 1e9, 1e-6, 1e-7);
    check(isnan(mcw_welford_mean(&e)) && isnan(mcw_welford_variance(&e, 0)) &&
              isnan(mcw_welford_stderr(&e)), "empty: NaN", "edge");
    mcw_welford_add(&e, 3.0);
    check(mcw_welford_mean(&e) == 3.0 && mcw_welford_variance(&e, 0) == 0.0 &&
              isnan(mcw_welford_variance(&e, 1)), "one sample: ddof 1 is NaN", "edge");
    mcw_welford_merge(&a, &e);
    check(a.count == 1 && a.mean == 3.0, "merge into empty copies", "edge");
    check(mcw_welford_add_f64_n(&a, 3, bad) == MCW_ERR_INPUT && isnan(a.mean),
          "NaN sample: MCW_ERR_INPUT and NaN mean", "edge");
    check(mcw_welford_add_f64_n(NULL, 3, bad) == MCW_ERR_NULL, "NULL acc", "edge");
    printf("test_estimator: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
