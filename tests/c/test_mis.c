/* tests/c/test_mis.c -- MIS heuristics (mcwarp/mis.h, csrc/mis.c), both precisions.
 *
 * Weights over the strategies sum to 1 (1e-15 in float64, 2e-7 in float32) and are never
 * NaN for pdfs drawn from {0, 1e-38, 1e38, denormals, the largest finite, +Inf, random}
 * with random counts (zero included); +Inf pdfs share the weight; all-zero pdfs give all
 * 0; NaN / negative input gives NaN and MCW_ERR_INPUT; scalar == batch bit for bit; the
 * two-strategy shortcuts equal the general form; the multi-sample and one-sample MIS
 * estimators of a 1-D integral are unbiased within a stated tolerance; choose_strategy
 * picks with the stated probabilities and remaps u into [0, 1). */
#include <float.h>
#include <stdio.h>

#include "mcwarp/batch.h"
#include "mcwarp/mis.h"
#include "mcwarp/pcg32.h"

#include "check.h"

#define KMAX 6
#define NTRIALS 20000

#define MCW__TEST_MIS(T, tag, BIG, TINY, DENORM, TOL)                                        \
    static T special_##tag(mcw_pcg32 *rng) {                                                 \
        static const T pool[] = {0, 1, (T)1e-38, BIG, TINY, DENORM, (T)INFINITY, (T)3.5};    \
        uint32_t r = mcw_pcg32_bounded(rng, 16);                                              \
        if (r < 8) return pool[r];                                                           \
        return (T)ldexp(mcw_pcg32_next_f64(rng), (int)mcw_pcg32_bounded(rng, 200) - 100);    \
    }                                                                                        \
    static void test_weights_##tag(void) {                                                   \
        mcw_pcg32 rng;                                                                       \
        int t, ok_sum = 1, ok_nan = 1, ok_range = 1, ok_batch = 1, ok_single = 1;            \
        int ok_inf = 1;                                                                      \
        static T pdf[NTRIALS][KMAX], cnt[NTRIALS][KMAX], wb[NTRIALS][KMAX];                  \
        double worst = 0;                                                                    \
        mcw_pcg32_seed(&rng, 99u, 3u);                                                       \
        for (t = 0; t < NTRIALS; ++t) {                                                      \
            size_t k = 1 + mcw_pcg32_bounded(&rng, KMAX), j;                                 \
            double beta = (t % 4 == 0) ? 1.0 : (t % 4 == 1) ? 2.0 : (t % 4 == 2) ? 0.5 : (double)INFINITY; \
            T w[KMAX];                                                                       \
            int anyterm = 0, anyinf = 0, status;                                             \
            long double s = 0;                                                               \
            for (j = 0; j < k; ++j) {                                                        \
                pdf[t][j] = special_##tag(&rng);                                             \
                cnt[t][j] = (T)mcw_pcg32_bounded(&rng, 4);                                   \
                if (t % 3 == 0) cnt[t][j] = (T)1;                                            \
                if (t % 7 == 0) cnt[t][j] = (T)ldexp(1.0, (int)mcw_pcg32_bounded(&rng, 60)); \
                anyterm |= pdf[t][j] > 0 && cnt[t][j] > 0;                                   \
                anyinf |= isinf(pdf[t][j]) && cnt[t][j] > 0;                                 \
            }                                                                                \
            (void)MCW_FN_##tag(mcw_mis_weights)(k, pdf[t], cnt[t], (T)beta, w);              \
            for (j = 0; j < k; ++j) {                                                        \
                ok_nan &= !isnan(w[j]);                                                      \
                ok_range &= w[j] >= 0 && w[j] <= 1;                                          \
                s += (long double)w[j];                                                      \
                if (anyinf && !(isinf(pdf[t][j]) && cnt[t][j] > 0)) ok_inf &= w[j] == 0;     \
                if (beta == 2.0)                                                             \
                    ok_single &= MCW_FN_##tag(mcw_power_heuristic)(k, pdf[t], cnt[t], j, (T)2) == w[j]; \
                if (beta == 1.0)                                                             \
                    ok_single &= MCW_FN_##tag(mcw_balance_heuristic)(k, pdf[t], cnt[t], j) == w[j]; \
            }                                                                                \
            if (anyterm) {                                                                   \
                double e = fabs((double)(s - 1));                                            \
                if (e > worst) worst = e;                                                    \
                ok_sum &= e <= TOL;                                                          \
            } else {                                                                         \
                ok_sum &= s == 0;                                                            \
            }                                                                                \
            status = MCW_FN_N_##tag(mcw_power_heuristic)(1, k, pdf[t], cnt[t], 0, (T)beta, wb[t]); \
            ok_batch &= status == MCW_OK;                                                    \
            for (j = 0; j < k; ++j) ok_batch &= wb[t][j] == w[j];                            \
        }                                                                                    \
        check(ok_sum, "weights sum to 1 (or all 0 when no strategy can produce x)", #tag);   \
        check(ok_nan, "no NaN weight for valid input", #tag);                                \
        check(ok_range, "weights in [0, 1]", #tag);                                          \
        check(ok_inf, "+Inf pdfs take all the weight", #tag);                                \
        check(ok_batch, "batch == scalar bit for bit", #tag);                                \
        check(ok_single, "one weight == the same weight of all-at-once", #tag);              \
        printf("mis %s: worst |sum - 1| = %.3g over %d random points\n", #tag, worst, NTRIALS); \
    }                                                                                        \
    static void test_edges_##tag(void) {                                                     \
        T p[3], c[3], w[3];                                                                  \
        int64_t ch[2] = {0, 5};                                                              \
        T out[2], pr[2] = {1, 1}, pp[4] = {1, 2, 3, 4};                                      \
        p[0] = (T)INFINITY; p[1] = (T)INFINITY; p[2] = 1;                                    \
        MCW_FN_##tag(mcw_mis_weights)(3, p, NULL, (T)2, w);                                  \
        check(w[0] == (T)0.5 && w[1] == (T)0.5 && w[2] == 0, "two Inf pdfs share", #tag);    \
        c[0] = 0; c[1] = 1; c[2] = 1;                                                        \
        MCW_FN_##tag(mcw_mis_weights)(3, p, c, (T)2, w);                                     \
        check(w[0] == 0 && w[1] == 1 && w[2] == 0, "count 0 beats an Inf pdf", #tag);        \
        p[0] = BIG; p[1] = BIG; p[2] = BIG;                                                  \
        MCW_FN_##tag(mcw_mis_weights)(3, p, NULL, (T)2, w);                                  \
        check(fabs((double)w[0] - 1.0 / 3) < 1e-6, "largest finite pdfs: 1/3 each (no overflow)", #tag); \
        p[0] = DENORM; p[1] = 2 * DENORM; p[2] = 0;                                          \
        MCW_FN_##tag(mcw_mis_weights)(3, p, NULL, (T)1, w);                                  \
        check(fabs((double)w[1] - 2.0 / 3) < 1e-6 && w[2] == 0, "denormal pdfs keep their ratio", #tag); \
        p[0] = 0; p[1] = 0; p[2] = 0;                                                        \
        MCW_FN_##tag(mcw_mis_weights)(3, p, NULL, (T)2, w);                                  \
        check(w[0] == 0 && w[1] == 0 && w[2] == 0, "all-zero pdfs: all weights 0", #tag);    \
        p[0] = 1; p[1] = (T)NAN; p[2] = 1;                                                   \
        check(MCW_FN_N_##tag(mcw_balance_heuristic)(1, 3, p, NULL, 0, w) == MCW_ERR_INPUT && \
                  isnan(w[0]) && isnan(w[2]), "NaN pdf: NaN weights and MCW_ERR_INPUT", #tag); \
        p[1] = -1;                                                                           \
        check(isnan(MCW_FN_##tag(mcw_balance_heuristic)(3, p, NULL, 0)), "negative pdf: NaN", #tag); \
        p[1] = 1;                                                                            \
        check(isnan(MCW_FN_##tag(mcw_power_heuristic)(3, p, NULL, 0, (T)0)), "beta 0: NaN", #tag); \
        check(isnan(MCW_FN_##tag(mcw_balance_heuristic)(3, p, NULL, 3)), "i >= k: NaN", #tag); \
        check(fabs((double)MCW_FN_##tag(mcw_power_heuristic2)(1, 3, 1, 1) - 0.9) < 4 * TOL && \
                  fabs((double)MCW_FN_##tag(mcw_balance_heuristic2)(1, 3, 1, 1) - 0.75) < 4 * TOL && \
                  fabs((double)MCW_FN_##tag(mcw_power_heuristic2)(2, BIG, 1, BIG) - 0.8) < 4 * TOL, \
              "two-strategy shortcuts", #tag);                                               \
        check(MCW_FN_N_##tag(mcw_one_sample_mis_weight)(2, 2, pp, pr, 0, ch, 1, out) ==      \
                  MCW_ERR_INPUT && out[0] == MCW_FN_##tag(mcw_one_sample_mis_weight)(2, pp, pr, 0, 1) \
                  && isnan(out[1]), "one-sample batch: bad index gives NaN and MCW_ERR_INPUT", #tag); \
        check(MCW_FN_N_##tag(mcw_power_heuristic)(2, 2, NULL, NULL, 0, 1, w) == MCW_ERR_NULL, \
              "NULL pdf: MCW_ERR_NULL", #tag);                                               \
    }                                                                                        \
    /* integral of f(x) = x^2 on [0, 1] = 1/3 with p1 = 1 (u) and p2 = 2x (sqrt u) */        \
    static void test_unbiased_##tag(void) {                                                  \
        mcw_pcg32 rng;                                                                       \
        const int n = 200000;                                                                \
        int i, counts[3] = {0, 0, 0};                                                           \
        double two = 0, one = 0, one2 = 0;                                                   \
        T prob[2] = {1, 3}, cnt[2] = {1, 1};                                                 \
        mcw_pcg32_seed(&rng, 2024u, 11u);                                                    \
        for (i = 0; i < n; ++i) {                                                            \
            T x1 = (T)mcw_pcg32_next_f64(&rng), x2 = (T)sqrt(mcw_pcg32_next_f64(&rng));      \
            T p1[2], p2[2], u, r, x, pp[2];                                                  \
            size_t s;                                                                        \
            p1[0] = 1; p1[1] = 2 * x1;                                                       \
            p2[0] = 1; p2[1] = 2 * x2;                                                       \
            two += (double)(MCW_FN_##tag(mcw_power_heuristic)(2, p1, cnt, 0, 2) * x1 * x1 / p1[0]); \
            if (x2 > 0) two += (double)(MCW_FN_##tag(mcw_power_heuristic)(2, p2, cnt, 1, 2) * x2 * x2 / p2[1]); \
            u = (T)mcw_pcg32_next_f64(&rng);                                                 \
            s = MCW_FN_##tag(mcw_choose_strategy)(2, prob, u, &r);                           \
            ++counts[s];                                                                     \
            x = s == 0 ? r : (T)sqrt((double)r);                                             \
            pp[0] = 1; pp[1] = 2 * x;                                                        \
            if (pp[s] > 0) {                                                                 \
                double f = (double)(x * x / pp[s]);                                          \
                one += f * (double)MCW_FN_##tag(mcw_one_sample_mis_weight)(2, pp, prob, s, 1); \
                one2 += f * (double)MCW_FN_##tag(mcw_one_sample_mis_weight)(2, pp, prob, s, 2); \
            }                                                                                \
        }                                                                                    \
        two /= n; one /= n; one2 /= n;                                                       \
        /* standard deviations of these estimators are < 0.3 per sample: 5 sigma < 0.004 */ \
        check(fabs(two - 1.0 / 3) < 0.004, "two-sample MIS (power) estimate of 1/3", #tag);  \
        check(fabs(one - 1.0 / 3) < 0.004, "one-sample MIS (balance) estimate of 1/3", #tag); \
        check(fabs(one2 - 1.0 / 3) < 0.004, "one-sample MIS (power) estimate of 1/3", #tag); \
        check(fabs(counts[1] / (double)n - 0.75) < 0.005, "choose_strategy frequencies", #tag); \
        printf("mis %s: estimates %.5f %.5f %.5f (1/3 = 0.33333)\n", #tag, two, one, one2);   \
    }

#define MCW_FN_f32(name) name##_f32
#define MCW_FN_f64(name) name##_f64
#define MCW_FN_N_f32(name) name##_f32_n
#define MCW_FN_N_f64(name) name##_f64_n
MCW__TEST_MIS(float, f32, FLT_MAX, 1e-38f, 1e-45f, 2.5e-7)
MCW__TEST_MIS(double, f64, DBL_MAX, 1e-300, 4.9e-324, 1e-15)

static void test_choose(void) {
    double prob[4] = {0.0, 1.0, 0.0, 2.0}, r;
    size_t i;
    int ok = 1;
    for (i = 0; i <= 1000; ++i) {
        double u = i / 1000.0;
        size_t s = mcw_choose_strategy_f64(4, prob, u, &r);
        ok &= (s == 1 || s == 3) && r >= 0 && r < 1;
        ok &= s == (u < 1.0 / 3 ? 1u : 3u);
    }
    check(ok, "choose_strategy skips zero entries, remaps into [0, 1)", "f64");
    check(mcw_choose_strategy_f64(4, prob, 1.0, &r) == 3 && r == 0x1.fffffffffffffp-1,
          "u = 1 picks the last nonzero strategy with u' = 1 - ulp", "f64");
    prob[1] = -1;
    check(mcw_choose_strategy_f64(4, prob, 0.5, &r) == 4 && isnan(r), "negative prob: k and NaN", "f64");
}

int main(void) {
    test_weights_f32();
    test_weights_f64();
    test_edges_f32();
    test_edges_f64();
    test_unbiased_f32();
    test_unbiased_f64();
    test_choose();
    printf("test_mis: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
