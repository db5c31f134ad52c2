/* mcwarp/estimator.h -- streaming mean, variance and standard error (Welford; mergeable).
 *
 * B. P. Welford, "Note on a method for calculating corrected sums of squares and
 * products", Technometrics 4(3), 1962: one sample at a time,
 *     n += 1;  d = x - mean;  mean += d / n;  m2 += d (x - mean).
 * T. F. Chan, G. H. Golub and R. J. LeVeque, "Updating formulae and a pairwise algorithm
 * for computing sample variances", COMPSTAT 1982 (Stanford report STAN-CS-79-773, 1979):
 * two partial states A, B merge into the state of all their samples,
 *     n = nA + nB;  d = mean_B - mean_A;  mean = mean_A + d nB / n;
 *     m2 = m2_A + m2_B + d^2 nA nB / n,
 * so results from threads, processes or machines combine into what one pass over all
 * the samples gives, up to rounding.  Arrays are added by the corrected two-pass formula
 * (Chan, Golub & LeVeque 1983: m0 = sum x / n, m2 = sum (x - m0)^2 - (sum (x - m0))^2 / n),
 * with blocked and compensated sums, then merged once -- more accurate than Welford's
 * update (which rounds the mean at every sample) and faster.  Every form works on
 * deviations from a mean, so a huge common offset (1e9 + noise of 1) does not cancel
 * the variance away as the textbook sum(x^2) - n mean^2 does; what remains is the
 * rounding of the mean itself (ulp(1e9) = 1.2e-7): Welford's mean drifts by about
 * sqrt(n) such ulps, and each merge rounds the difference of two means, so k merges cost
 * about k ulp(mean) |mean_b - mean_a| in m2 (measured: 2.5e-9 relative in the variance
 * for 1e5 samples at offset 1e9 merged from ~40 chunks; 1e-13 for one array).
 *
 * The state (mcw_welford_f64, impl/welford_type.h) is float64 only: float32 samples are
 * accumulated in double.  Non-finite samples propagate (the mean becomes Inf or NaN) as
 * in numpy; the batch forms in mcwarp/batch.h also report them with MCW_ERR_INPUT.
 * Header-only; plain C99.
 */
#ifndef MCWARP_ESTIMATOR_H
#define MCWARP_ESTIMATOR_H

#include "mcwarp/common.h"
#include "mcwarp/impl/welford_type.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Terms per block of the sums of mcw_welford_add_array_*. */
#define MCW_WELFORD_BLOCK 256

/** The empty state. */
static inline mcw_welford_f64 mcw_welford_init(void) {
    mcw_welford_f64 a;
    a.count = 0;
    a.mean = 0.0;
    a.m2 = 0.0;
    return a;
}

/** Add one sample x (Welford's update). */
static inline void mcw_welford_add(mcw_welford_f64 *acc, double x) {
    double d = x - acc->mean;
    acc->count += 1;
    acc->mean += d / (double)acc->count;
    acc->m2 += d * (x - acc->mean);
}

/** Merge the samples of b into *acc (Chan et al.'s pairwise formula; b unchanged). */
static inline void mcw_welford_merge(mcw_welford_f64 *acc, const mcw_welford_f64 *b) {
    double na, nb, n, d;
    if (b->count == 0) return;
    if (acc->count == 0) {
        *acc = *b;
        return;
    }
    na = (double)acc->count;
    nb = (double)b->count;
    n = na + nb;
    d = b->mean - acc->mean;
    acc->count += b->count;
    acc->mean += d * (nb / n);
    acc->m2 += b->m2 + d * d * (na * (nb / n));
}

/** The mean of the samples added; NaN if there are none. */
static inline double mcw_welford_mean(const mcw_welford_f64 *acc) {
    return acc->count ? acc->mean : (double)NAN;
}

/** Their variance m2 / (count - ddof): ddof = 1 the unbiased sample variance, 0 the
 *  population variance (numpy's default); NaN if count <= ddof. */
static inline double mcw_welford_variance(const mcw_welford_f64 *acc, double ddof) {
    double dof = (double)acc->count - ddof;
    return dof > 0 ? acc->m2 / dof : (double)NAN;
}

/** The standard error of the mean, sqrt(variance(ddof = 1) / count); NaN if count < 2. */
static inline double mcw_welford_stderr(const mcw_welford_f64 *acc) {
    return acc->count > 1 ? sqrt(mcw_welford_variance(acc, 1.0) / (double)acc->count)
                          : (double)NAN;
}

/* One array body per sample precision: the corrected two-pass formula over the whole
 * array (sums of blocks of MCW_WELFORD_BLOCK terms, the blocks' partial sums added with
 * Neumaier compensation), then one merge into the state. */
#define MCW__WELFORD_ARRAY(T, tag)                                                            \
    static inline double mcw__welford_sum_##tag(size_t n, const T *x, double shift,          \
                                                double *sq) {                                \
        double s = 0.0, comp = 0.0, q = 0.0;                                                 \
        size_t i = 0, j;                                                                     \
        while (i < n) {                                                                      \
            size_t b = n - i < MCW_WELFORD_BLOCK ? n - i : MCW_WELFORD_BLOCK;                \
            double bs = 0.0, bq = 0.0;                                                       \
            for (j = 0; j < b; ++j) {                                                        \
                double d = (double)x[i + j] - shift;                                         \
                bs += d;                                                                     \
                bq += d * d;                                                                 \
            }                                                                                \
            mcw__neumaier_add_f64(&s, &comp, bs);                                            \
            q += bq;                                                                         \
            i += b;                                                                          \
        }                                                                                    \
        if (sq) *sq = q;                                                                     \
        return s + comp;                                                                     \
    }                                                                                        \
    /** Add n samples x[0..n-1]: their mean m0 = sum / n, then m2 = sum (x - m0)^2 -        \
     *  (sum (x - m0))^2 / n and mean = m0 + sum (x - m0) / n (Chan, Golub & LeVeque 1983), \
     *  merged into *acc (Chan et al. 1979).  Two passes over x. */                         \
    static inline void mcw_welford_add_array_##tag(mcw_welford_f64 *acc, size_t n,          \
                                                   const T *x) {                             \
        mcw_welford_f64 blk;                                                                 \
        double m0, c, q;                                                                     \
        if (n == 0) return;                                                                  \
        m0 = mcw__welford_sum_##tag(n, x, 0.0, NULL) / (double)n;                            \
        c = mcw__welford_sum_##tag(n, x, m0, &q);                                            \
        blk.count = n;                                                                       \
        blk.mean = m0 + c / (double)n;                                                       \
        blk.m2 = q - c * (c / (double)n);                                                    \
        if (!(blk.m2 >= 0) && !isnan(blk.m2)) blk.m2 = 0.0;                                  \
        mcw_welford_merge(acc, &blk);                                                        \
    }
MCW__WELFORD_ARRAY(float, f32)
MCW__WELFORD_ARRAY(double, f64)
#undef MCW__WELFORD_ARRAY

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_ESTIMATOR_H */
