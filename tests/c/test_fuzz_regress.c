/* tests/c/test_fuzz_regress.c -- the inputs the libFuzzer harnesses of tests/fuzz/ found
 * to break a documented promise, one check each, kept after the fix (docs/robustness.md,
 * "Fuzzing").  Run by `make test-c`. */
#include "mcwarp/batch.h"
#include "mcwarp/microfacet.h"
#include "mcwarp/tabulated.h"

#include <float.h>
#include <math.h>

#include "check.h"

/* fuzz_warps: caps with 1 - cos(half-angle) a denormal (or 0 after rounding a tiny
 * half-angle) were accepted, and their pdf 1 / (2 pi t) was Inf (NaN at 0), the inverse
 * NaN.  Now the smallest valid t is the smallest normal, the smallest half-angle
 * 2 sqrt(min normal); at those limits every sample has a finite pdf > 0. */
static void cap_limits(void) {
    static const float u32[2] = {0.0f, 0.0f};
    static const double u64[2] = {7.68341124e-08, 0.0};
    const float axis32[3] = {0.0f, 0.6f, 0.8f};
    const double axis64[3] = {0.0, 0.6, 0.8};
    float w32[3], p32[1], v32[2];
    double w64[3], p64[1], v64[2];
    /* the reproducers: a denormal t, a half-angle whose t underflows */
    check(mcw_square_to_uniform_cap_f64_n(1, u64, 1.4821969375237396e-323, w64) ==
              MCW_ERR_PARAM - MCW__PID_one_minus_cos, "denormal t refused (f64)", "cap");
    check(mcw_square_to_uniform_cap_f32_n(1, u32, 1.1210387714598537e-44f, w32) ==
              MCW_ERR_PARAM - MCW__PID_one_minus_cos, "denormal t refused (f32)", "cap");
    check(mcw_square_to_uniform_cap_axis_f32_n(1, u32, 1.4012984643248171e-45f, axis32, w32) ==
              MCW_ERR_PARAM - MCW__PID_one_minus_cos, "denormal t refused (axis)", "cap_axis");
    check(mcw_square_to_uniform_cone_f32_n(1, u32, 1.1754943508222875e-38f, w32) ==
              MCW_ERR_PARAM - MCW__PID_half_angle, "tiny half-angle refused (f32)", "cone");
    check(mcw_square_to_uniform_cone_axis_f64_n(1, u64, 6.9169190417774516e-323, axis64, w64) ==
              MCW_ERR_PARAM - MCW__PID_half_angle, "tiny half-angle refused (f64)", "cone_axis");
    check(mcw_square_to_uniform_cone_pdf_f32_n(1, w32, 1.1754943508222875e-38f, p32) ==
              MCW_ERR_PARAM - MCW__PID_half_angle, "tiny half-angle refused (pdf)", "cone_pdf");
    /* the smallest valid sizes work: finite samples with a finite pdf > 0 and u in [0, 1) */
    check(mcw_square_to_uniform_cap_f32_n(1, u32, FLT_MIN, w32) == MCW_OK &&
              mcw_square_to_uniform_cap_pdf_f32_n(1, w32, FLT_MIN, p32) == MCW_OK &&
              isfinite(p32[0]) && p32[0] > 0 &&
              mcw_uniform_cap_to_square_f32_n(1, w32, FLT_MIN, v32) == MCW_OK && v32[0] >= 0 &&
              v32[0] < 1 && v32[1] >= 0 && v32[1] < 1,
          "t = FLT_MIN: finite pdf > 0, u in [0, 1)", "cap");
    check(mcw_square_to_uniform_cap_f64_n(1, u64, DBL_MIN, w64) == MCW_OK &&
              mcw_square_to_uniform_cap_pdf_f64_n(1, w64, DBL_MIN, p64) == MCW_OK &&
              isfinite(p64[0]) && p64[0] > 0 &&
              mcw_uniform_cap_to_square_f64_n(1, w64, DBL_MIN, v64) == MCW_OK && v64[0] >= 0 &&
              v64[0] < 1,
          "t = DBL_MIN: finite pdf > 0, u in [0, 1)", "cap");
    check(mcw_square_to_uniform_cone_f32_n(1, u32, ldexpf(1.0f, -62), w32) == MCW_OK &&
              mcw_square_to_uniform_cone_pdf_f32_n(1, w32, ldexpf(1.0f, -62), p32) == MCW_OK &&
              isfinite(p32[0]) && p32[0] > 0,
          "half-angle 2^-62: finite pdf > 0 (f32)", "cone");
    check(mcw_square_to_uniform_cone_axis_f64_n(1, u64, ldexp(1.0, -510), axis64, w64) == MCW_OK &&
              mcw_square_to_uniform_cone_axis_pdf_f64_n(1, w64, ldexp(1.0, -510), axis64, p64) ==
                  MCW_OK &&
              isfinite(p64[0]) && p64[0] > 0,
          "half-angle 2^-510: finite pdf > 0 (f64, axis)", "cone_axis");
    check(mcw_square_to_uniform_cone_f32_n(1, u32, ldexpf(1.0f, -63), w32) ==
              MCW_ERR_PARAM - MCW__PID_half_angle, "half-angle 2^-63 refused (f32)", "cone");
}

/* fuzz_tabulated: float64 weights whose largest is a denormal (e.g. one weight 2^-1074)
 * built a table of NaN (1 / wmax overflowed); the weights are now pre-scaled by 2^600. */
static void denormal_weights(void) {
    static const double w1[1] = {4.9406564584124654e-324};
    static const double w3[3] = {4.9406564584124654e-324, 0.0, 1.0e-310};
    static const double u[2] = {0.25, 0.75};
    double mem[64], x[2], p[2], v[2], pm[2];
    int64_t idx[2] = {0, 2};
    size_t size = sizeof mem;
    check(mcw_alias_table_build_f64_n(mem, size, w1, 1) == MCW_OK &&
              mcw_alias_table_pmf_f64_n(mem, size, 1, idx, pm) == MCW_OK && pm[0] == 1.0,
          "alias table of one denormal weight: pmf 1", "alias");
    check(mcw_alias_table_build_f64_n(mem, size, w3, 3) == MCW_OK &&
              mcw_alias_table_sample_f64_n(mem, size, 2, u, idx) == MCW_OK && idx[0] == 2 &&
              idx[1] == 2 && mcw_alias_table_pmf_f64_n(mem, size, 2, idx, pm) == MCW_OK &&
              isfinite(pm[0]) && pm[0] > 0.99,
          "alias table of denormal weights: samples the heavy one", "alias");
    check(mcw_distribution1d_build_f64_n(mem, size, w3, 3, 0.0, 1.0) == MCW_OK &&
              mcw_distribution1d_sample_f64_n(mem, size, 2, u, x) == MCW_OK &&
              mcw_distribution1d_pdf_f64_n(mem, size, 2, x, p) == MCW_OK &&
              mcw_distribution1d_invert_f64_n(mem, size, 2, x, v) == MCW_OK && isfinite(p[0]) &&
              p[0] > 0 && isfinite(p[1]) && p[1] > 0 && v[0] >= 0 && v[0] < 1,
          "1-D table of denormal weights: finite pdf > 0 at its samples", "distribution1d");
    check(mcw_distribution1d_linear_build_f64_n(mem, size, w3, 3, 0.0, 1.0) == MCW_OK &&
              mcw_distribution1d_linear_sample_f64_n(mem, size, 2, u, x) == MCW_OK &&
              mcw_distribution1d_linear_pdf_f64_n(mem, size, 2, x, p) == MCW_OK &&
              isfinite(p[0]) && p[0] > 0 && isfinite(p[1]) && p[1] > 0,
          "linear table of denormal values: finite pdf > 0 at its samples", "distribution1d_linear");
    check(mcw_distribution2d_build_f64_n(mem, size, w3, 3, 1) == MCW_OK &&
              mcw_distribution2d_sample_f64_n(mem, size, 1, u, x) == MCW_OK &&
              mcw_distribution2d_pdf_f64_n(mem, size, 1, x, p) == MCW_OK && isfinite(x[1]) &&
              isfinite(p[0]) && p[0] > 0,
          "2-D table of denormal weights: finite pdf > 0 at its sample", "distribution2d");
}

/* fuzz_tabulated: a forged header (the right tag, counts whose table size overflows, so
 * mcw_<kind>_size is 0, recorded bytes 0) passed the table check, and sampling read far
 * past the memory (SEGV); recorded size 0 is now refused. */
static void forged_header(void) {
    double mem[12] = {0};
    mcw_table_header *h = (mcw_table_header *)(void *)mem;
    const float u[2] = {0.5f, 0.5f};
    float out[2];
    h->tag = MCW_TABLE_TAG(MCW_TABLE_KIND_2D, 32);
    h->n = 0xfffffffau;
    h->m = 0xfffffffau;
    h->bytes = 0;
    check(mcw_distribution2d_size_f32_n(0xfffffffau, 0xfffffffau) == 0 &&
              mcw_distribution2d_sample_f32_n(mem, sizeof mem, 1, u, out) == MCW_ERR_TABLE,
          "forged 2-D header with overflowing size refused", "distribution2d");
}

/* fuzz_tabulated: a float32 piecewise-linear table whose first segment has a tiny but
 * positive probability stored its end densities 2 p n / (b - a) rounded to 0, so a sample
 * drawn from that segment (u = 0) had pdf 0 (stepped 64 ulps, then the segment's centre).
 * Reproducers: (1.4e-44, 0, 0.996) on [0, 100] (sample x = 25) and (1.4e-44, 0, 4.8e-7) on
 * [-0, 1e30] (x = 2.5e29: here the weight ratio 2.9e-38 is normal, 1 / width is tiny).
 * Ends that underflow are now kept positive and the pdf reports the smallest normal. */
static void linear_end_underflow(void) {
    static const float w1[3] = {1.4012984643248171e-44f, 0.0f, 0.99609375f};
    static const float w2[3] = {1.4012984643248171e-44f, 0.0f, 4.76837158203125e-07f};
    static const float lo[2] = {0.0f, -0.0f}, hi[2] = {100.0f, 1.00000002e+30f};
    const float *ws[2] = {w1, w2};
    static const float u[3] = {0.0f, 1.0e-45f, 0.5f};
    double mem[32];
    float x[3], p[3], v[3];
    int k, i, good;
    for (k = 0; k < 2; ++k) {
        good = mcw_distribution1d_linear_build_f32_n(mem, sizeof mem, ws[k], 3, lo[k], hi[k]) ==
                   MCW_OK &&
               mcw_distribution1d_linear_sample_f32_n(mem, sizeof mem, 3, u, x) == MCW_OK &&
               mcw_distribution1d_linear_pdf_f32_n(mem, sizeof mem, 3, x, p) == MCW_OK &&
               mcw_distribution1d_linear_invert_f32_n(mem, sizeof mem, 3, x, v) == MCW_OK;
        for (i = 0; i < 3; ++i)
            good &= x[i] >= lo[k] && x[i] <= hi[k] && isfinite(p[i]) && p[i] > 0 && v[i] >= 0 &&
                    v[i] < 1;
        check(good, k == 0 ? "linear (1.4e-44, 0, 0.996) on [0, 100]: samples with pdf > 0"
                           : "linear (1.4e-44, 0, 4.8e-7) on [0, 1e30]: samples with pdf > 0",
              "distribution1d_linear");
    }
}

/* fuzz_tabulated: a float32 alias table whose positive weight has a pmf below the smallest
 * subnormal stored pmf 0 while q > 0, so the entry was drawn (u = 0) with pmf 0.  A
 * positive weight's pmf is now at least the smallest normal number. */
static void alias_pmf_underflow(void) {
    static const float w[4] = {1.4012984643248171e-45f, 1.0f, 1.0f, 1.0f};
    static const float u[2] = {0.0f, 0.0f};
    double mem[32];
    int64_t idx[2];
    float pm[2];
    check(mcw_alias_table_build_f32_n(mem, sizeof mem, w, 4) == MCW_OK &&
              mcw_alias_table_sample_f32_n(mem, sizeof mem, 1, u, idx) == MCW_OK &&
              mcw_alias_table_sample2_f32_n(mem, sizeof mem, 1, u, idx + 1) == MCW_OK &&
              idx[0] == 0 && idx[1] == 0 &&
              mcw_alias_table_pmf_f32_n(mem, sizeof mem, 2, idx, pm) == MCW_OK &&
              pm[0] == FLT_MIN && pm[1] == FLT_MIN,
          "alias weight 1.4e-45 of 3: drawn at u = 0 with pmf FLT_MIN, not 0", "alias");
}

/* fuzz_tabulated: bins narrower than a few float spacings at the interval's ends (31 bins
 * on [1 - 3 2^-24, 1 + 3 2^-23] in float32: 7 floats for 31 bins) gave samples whose pdf
 * lookup found another (zero) bin.  Such intervals are refused (MCW_ERR_RANGE: each bin
 * must be at least 4 spacings at max(|a|, |b|) wide); at exactly 4 spacings every bin,
 * alone positive, gives samples with pdf > 0, in both kinds and precisions. */
static void narrow_bins(void) {
    float w32[32];
    double w64[32], mem[128];
    const float a32 = 0.99999982f, b32 = 1.00000036f, c32 = 1.0f + 124.0f * FLT_EPSILON;
    const double c64 = 1.0 + 124.0 * DBL_EPSILON;
    static const float u32[3] = {0.0f, 0.5f, 0.99999994f};
    static const double u64[3] = {0.0, 0.5, 0.99999999999999989};
    float x32[3], p32[3], v32[3];
    double x64[3], p64[3], v64[3];
    int i, j, good = 1;
    size_t size = sizeof mem;
    for (i = 0; i < 32; ++i) w32[i] = 1.0f, w64[i] = 1.0;
    check(mcw_distribution1d_build_f32_n(mem, size, w32, 31, a32, b32) == MCW_ERR_RANGE &&
              mcw_distribution1d_linear_build_f32_n(mem, size, w32, 32, a32, b32) == MCW_ERR_RANGE &&
              mcw_distribution1d_build_f64_n(mem, size, w64, 31, 1.0 - 3 * DBL_EPSILON / 2,
                                             1.0 + 3 * DBL_EPSILON) == MCW_ERR_RANGE,
          "31 bins over 7 floats refused (MCW_ERR_RANGE)", "distribution1d");
    check(mcw_distribution1d_build_f32_n(mem, size, w32, 31, 1.0f, nextafterf(c32, 0.0f)) ==
              MCW_ERR_RANGE,
          "31 bins of just under 4 float spacings refused", "distribution1d");
    for (j = 0; j < 31; ++j) { /* bin j alone positive, on [1, 1 + 124 eps]: 4 spacings a bin */
        for (i = 0; i < 32; ++i) w32[i] = (float)(i == j), w64[i] = (double)(i == j);
        good &= mcw_distribution1d_build_f32_n(mem, size, w32, 31, 1.0f, c32) == MCW_OK &&
                mcw_distribution1d_sample_f32_n(mem, size, 3, u32, x32) == MCW_OK &&
                mcw_distribution1d_pdf_f32_n(mem, size, 3, x32, p32) == MCW_OK &&
                mcw_distribution1d_invert_f32_n(mem, size, 3, x32, v32) == MCW_OK;
        for (i = 0; i < 3; ++i) good &= p32[i] > 0 && isfinite(p32[i]) && v32[i] >= 0 && v32[i] < 1;
        good &= mcw_distribution1d_linear_build_f64_n(mem, size, w64, 32, 1.0, c64) == MCW_OK &&
                mcw_distribution1d_linear_sample_f64_n(mem, size, 3, u64, x64) == MCW_OK &&
                mcw_distribution1d_linear_pdf_f64_n(mem, size, 3, x64, p64) == MCW_OK &&
                mcw_distribution1d_linear_invert_f64_n(mem, size, 3, x64, v64) == MCW_OK;
        for (i = 0; i < 3; ++i) good &= p64[i] > 0 && isfinite(p64[i]) && v64[i] >= 0 && v64[i] < 1;
    }
    check(good, "bins of 4 spacings, each alone positive: samples with pdf > 0", "distribution1d");
}

/* fuzz_warps: interval_to_exponential accepted a denormal x_max (pdf 1 / x_max = Inf), a
 * denormal rate (untruncated samples Inf) and pairs whose product rate x_max underflows
 * (1e-30 * 1e-30 in float32: 0 / 0 in the pdf and the inverse).  Now rate >= 2^-102 /
 * 2^-969 and <= 2^126 / 2^1022, x_max >= the smallest normal, and rate x_max < eps^2
 * samples the uniform limit.
 * The sweep: every valid scale pair gives finite samples in [0, x_max] with a finite
 * pdf > 0 and an inverse in [0, 1) within 1e-3 of u; the linear and bilinear profiles
 * (whose parameters also multiply) likewise at every scale of their ends / corners. */
#define EXP_SWEEP(T, SUF, DEN, TMAX, RMIN, NMIN, RMAX)                                          \
    do {                                                                                  \
        const T sc[10] = {DEN, NMIN, RMIN, (T)1e-30, (T)1e-10, 1, (T)1e10, RMAX, TMAX, \
                          (T)INFINITY};                                                   \
        const T u[6] = {0, (T)1e-30, (T)0.25, (T)0.5, (T)0.999, 1};                       \
        int i, j, k, bad = 0, nok = 0;                                                    \
        for (i = 0; i < 10; ++i)                                                          \
            for (j = 0; j < 10; ++j) {                                                    \
                T x[6], p[6], v[6];                                                       \
                const T r = sc[i], xm = sc[j];                                            \
                const int valid = r >= RMIN && r <= RMAX && xm >= NMIN;                   \
                int s = mcw_interval_to_exponential_##SUF##_n(6, u, r, xm, x);            \
                if (!valid) {                                                             \
                    bad += s != (r >= RMIN && r <= RMAX ? MCW_ERR_PARAM - MCW__PID_x_max  \
                                                        : MCW_ERR_PARAM - MCW__PID_rate); \
                    continue;                                                             \
                }                                                                         \
                ++nok;                                                                    \
                s |= mcw_interval_to_exponential_pdf_##SUF##_n(6, x, r, xm, p);           \
                s |= mcw_exponential_to_interval_##SUF##_n(6, x, r, xm, v);               \
                bad += s != MCW_OK;                                                       \
                for (k = 0; k < 6; ++k)                                                   \
                    bad += !(isfinite(x[k]) && x[k] >= 0 && x[k] <= xm && isfinite(p[k]) && \
                             p[k] > 0 && v[k] >= 0 && v[k] < 1 &&                         \
                             fabs((double)v[k] - (double)u[k]) < 1e-3) &&                   \
                           printf("%g %g %g: %g %g %g\n", (double)r, (double)xm, (double)u[k], (double)x[k], (double)p[k], (double)v[k]); \
            }                                                                             \
        check(bad == 0 && nok == 54, "exponential at every scale pair: finite, pdf > 0, "  \
              "inverse ~ u; the rest refused", "interval_to_exponential_" #SUF);          \
    } while (0)

#define LIN_SWEEP(T, SUF, DEN, TMAX)                                                      \
    do {                                                                                  \
        const T sc[7] = {0, DEN, (T)1e-30, 1, (T)1e30, TMAX, (T)0.5};                     \
        const T u[8] = {0, (T)0.25, (T)0.5, 1, (T)1e-30, (T)0.75, (T)0.999, (T)0.3};     \
        int i, j, k, l, bad = 0;                                                          \
        for (i = 0; i < 7; ++i)                                                           \
            for (j = 0; j < 7; ++j) {                                                     \
                T ends[2], x[8], p[8], v[8], c[4], y[8], q[4], w[8];                      \
                ends[0] = sc[i];                                                          \
                ends[1] = sc[j];                                                          \
                if (i == 0 && j == 0) continue;                                           \
                bad += mcw_interval_to_linear_##SUF##_n(8, u, ends, x) != MCW_OK;         \
                bad += mcw_interval_to_linear_pdf_##SUF##_n(8, x, ends, p) != MCW_OK;     \
                bad += mcw_linear_to_interval_##SUF##_n(8, x, ends, v) != MCW_OK;         \
                for (k = 0; k < 8; ++k)                                                   \
                    bad += !(x[k] >= 0 && x[k] <= 1 && isfinite(p[k]) && p[k] > 0 &&     \
                             v[k] >= 0 && v[k] < 1);                                      \
                for (l = 0; l < 7; ++l) {                                                 \
                    c[0] = sc[i];                                                         \
                    c[1] = sc[j];                                                         \
                    c[2] = sc[l];                                                         \
                    c[3] = sc[(i + j + l) % 7];                                           \
                    bad += mcw_square_to_bilinear_##SUF##_n(4, u, c, y) != MCW_OK;        \
                    bad += mcw_square_to_bilinear_pdf_##SUF##_n(4, y, c, q) != MCW_OK;    \
                    bad += mcw_bilinear_to_square_##SUF##_n(4, y, c, w) != MCW_OK;        \
                    for (k = 0; k < 4; ++k)                                               \
                        bad += !(y[2 * k] >= 0 && y[2 * k] <= 1 && y[2 * k + 1] >= 0 &&   \
                                 y[2 * k + 1] <= 1 && isfinite(q[k]) && q[k] > 0 &&       \
                                 w[2 * k] >= 0 && w[2 * k] < 1 && w[2 * k + 1] >= 0 &&    \
                                 w[2 * k + 1] < 1);                                       \
                }                                                                         \
            }                                                                             \
        check(bad == 0, "linear and bilinear at every scale of ends / corners: finite, "  \
              "pdf > 0, inverse in [0, 1)", "interval_to_linear_" #SUF);                  \
    } while (0)

static void exponential_scales(void) {
    /* the reproducers */
    const float u32[2] = {0.25f, 0.75f};
    float x32[2], p32[2];
    check(mcw_interval_to_exponential_f32_n(2, u32, 1e-30f, 1e-30f, x32) == MCW_OK &&
              mcw_interval_to_exponential_pdf_f32_n(2, x32, 1e-30f, 1e-30f, p32) == MCW_OK &&
              isfinite(p32[0]) && fabsf(p32[0] * 1e-30f - 1) < 1e-6f &&
              fabsf(x32[1] / 1e-30f - 0.75f) < 1e-6f,
          "rate = x_max = 1e-30 (f32): the uniform limit, pdf 1 / x_max", "interval_to_exponential");
    check(mcw_interval_to_exponential_f32_n(2, u32, 1.0f, 1.4e-45f, x32) ==
              MCW_ERR_PARAM - MCW__PID_x_max,
          "denormal x_max refused (f32)", "interval_to_exponential");
    check(mcw_interval_to_exponential_f32_n(2, u32, 1.4e-45f, INFINITY, x32) ==
              MCW_ERR_PARAM - MCW__PID_rate,
          "denormal rate refused (f32)", "interval_to_exponential");
    EXP_SWEEP(float, f32, 1.4e-45f, FLT_MAX, ldexpf(1.0f, -102), FLT_MIN, ldexpf(1.0f, 126));
    EXP_SWEEP(double, f64, 4.9e-324, DBL_MAX, ldexp(1.0, -969), DBL_MIN, ldexp(1.0, 1022));
    LIN_SWEEP(float, f32, 1.4e-45f, FLT_MAX);
    LIN_SWEEP(double, f64, 4.9e-324, DBL_MAX);
}

/* fuzz_warps: spherical triangles whose vertices lie at very different distances had NaN
 * edge normals (|p2 x p0|^2 underflowed after the common scaling) or lost the triple
 * product to its dropped error terms: NaN samples (float32 reproducer) and NaN inverses
 * of unit directions inside (float64 reproducer), pdf 0 at samples from a 2^29 spread.
 * Now vertices more than 2^12 / 2^26 apart in scale are scaled one by one, and the edge
 * lengths are taken without underflow.  Checked: every sample of a 4 x 4 grid of u is a
 * finite unit vector with a finite pdf > 0 and an inverse in [0, 1), and a triangle
 * with one vertex 1e-30 times nearer has the pdf of the normalised one. */
#define SPH_CHECK(T, SUF, TRI, TOL, WHAT)                                                 \
    do {                                                                                  \
        T u[32], w[48], p[16], v[32];                                                     \
        int k, bad = 0, s;                                                                \
        for (k = 0; k < 16; ++k) {                                                        \
            u[2 * k] = (T)(k % 4) / 3 * (T)0.999;                                         \
            u[2 * k + 1] = (T)(k / 4) / 3 * (T)0.999;                                     \
        }                                                                                 \
        u[0] = (T)0.186;                                                                  \
        u[1] = (T)0.187;                                                                  \
        s = mcw_square_to_spherical_triangle_##SUF##_n(16, u, TRI, w);                    \
        s |= mcw_square_to_spherical_triangle_pdf_##SUF##_n(16, w, TRI, p);               \
        s |= mcw_spherical_triangle_to_square_##SUF##_n(16, w, TRI, v);                   \
        for (k = 0; k < 16; ++k) {                                                        \
            double x0 = (double)w[3 * k], x1 = (double)w[3 * k + 1], x2 = (double)w[3 * k + 2]; \
            double n = x0 * x0 + x1 * x1 + x2 * x2;                                       \
            bad += !(isfinite(n) && fabs(n - 1) < TOL && isfinite(p[k]) && p[k] > 0 &&    \
                     v[2 * k] >= 0 && v[2 * k] < 1 && v[2 * k + 1] >= 0 && v[2 * k + 1] < 1); \
        }                                                                                 \
        check(s == MCW_OK && bad == 0, WHAT, "square_to_spherical_triangle_" #SUF);       \
    } while (0)

static void spherical_triangle_spread(void) {
    const float t32[9] = {-1.8e-6f, -1.8e-6f, -1.8e-6f, 1.0f, 1e7f, -0.0f, 1e-8f, -1.2e-7f, -1.8e-6f};
    const double t64[9] = {0.458, 0.345, 1e4, 1.3e118, 0.345, 0.380, 1e4, 1e4, 1e4};
    const double w64[3] = {0.70710678118654757, 0.0, 0.70710678118654757};
    /* the float32 reproducer with the harness's u = (0.186, 0.187) first */
    SPH_CHECK(float, f32, t32, 1e-5, "thin-looking triangle of spread vertices (f32 reproducer)");
    SPH_CHECK(double, f64, t64, 1e-12, "triangle of spread vertices (f64 reproducer)");
    {
        double v64[2], p64[1];
        check(mcw_spherical_triangle_to_square_f64_n(1, w64, t64, v64) == MCW_OK &&
                  v64[0] >= 0 && v64[0] < 1 && v64[1] >= 0 && v64[1] < 1 &&
                  mcw_square_to_spherical_triangle_pdf_f64_n(1, w64, t64, p64) == MCW_OK &&
                  isfinite(p64[0]),
              "inverse of the unit direction (0.707, 0, 0.707): in [0, 1) (f64 reproducer)",
              "spherical_triangle_to_square_f64");
    }
    {
        /* the same directions, one vertex 1e-30 (f32) / 1e-300 (f64) times nearer */
        const float a32[9] = {1, 0.1f, 0.2f, 0.1f, 1, 0.3f, 0.2f, 0.1f, 1};
        float b32[9], w32[3], pa[1], pb[1];
        const double a64[9] = {1, 0.1, 0.2, 0.1, 1, 0.3, 0.2, 0.1, 1};
        double b64[9], wd[3], qa[1], qb[1];
        const float u32[2] = {0.3f, 0.6f};
        const double ud[2] = {0.3, 0.6};
        int k;
        for (k = 0; k < 9; ++k) {
            b32[k] = k < 3 ? a32[k] * 1e-30f : a32[k];
            b64[k] = k >= 6 ? a64[k] * 1e-300 : a64[k];
        }
        SPH_CHECK(float, f32, b32, 1e-5, "vertices 1e-30 apart in scale (f32)");
        SPH_CHECK(double, f64, b64, 1e-12, "vertices 1e-300 apart in scale (f64)");
        check(mcw_square_to_spherical_triangle_f32_n(1, u32, a32, w32) == MCW_OK &&
                  mcw_square_to_spherical_triangle_pdf_f32_n(1, w32, a32, pa) == MCW_OK &&
                  mcw_square_to_spherical_triangle_pdf_f32_n(1, w32, b32, pb) == MCW_OK &&
                  isfinite(pa[0]) && fabsf(pb[0] / pa[0] - 1) < 1e-5f,
              "spread vertices: the pdf of the normalised triangle (f32)", "spherical_triangle");
        check(mcw_square_to_spherical_triangle_f64_n(1, ud, a64, wd) == MCW_OK &&
                  mcw_square_to_spherical_triangle_pdf_f64_n(1, wd, a64, qa) == MCW_OK &&
                  mcw_square_to_spherical_triangle_pdf_f64_n(1, wd, b64, qb) == MCW_OK &&
                  isfinite(qa[0]) && fabs(qb[0] / qa[0] - 1) < 1e-13,
              "spread vertices: the pdf of the normalised triangle (f64)", "spherical_triangle");
    }
}

/* fuzz_warps: the concentric disk's inverse of a point so far off the disk that |p|^2
 * overflows, (-3.4e38, 0) in float32, gave NaN with MCW_OK (r = Inf, then 0 * Inf); a
 * point off the disk has a finite u in [0, 1 - ulp], the edge it is clamped to. */
static void disk_far_off(void) {
    const float p32[4] = {-3.4e38f, 0.0f, 3.0e20f, 0.0f};
    const double p64[4] = {-1.7e308, 0.0, 0.0, 1e200};
    float u32[4], d32[2];
    double u64[4];
    int k, ok = 1;
    check(mcw_uniform_disk_to_square_concentric_f32_n(2, p32, u32) == MCW_OK,
          "far off the disk: MCW_OK (f32)", "disk_concentric");
    check(mcw_uniform_disk_to_square_concentric_f64_n(2, p64, u64) == MCW_OK,
          "far off the disk: MCW_OK (f64)", "disk_concentric");
    for (k = 0; k < 4; ++k) ok &= u32[k] >= 0 && u32[k] < 1 && u64[k] >= 0 && u64[k] < 1;
    check(ok, "far off the disk: u finite in [0, 1 - ulp]", "disk_concentric");
    check(u32[0] == 0.0f && u32[1] == 0.5f && u64[2] == 0.5 && u64[3] == 1 - DBL_EPSILON / 2,
          "far off the disk: the edge it is clamped to", "disk_concentric");
    check(mcw_square_to_uniform_disk_pdf_f32_n(2, p32, d32) == MCW_OK && d32[0] == 0 &&
              d32[1] == 0, "far off the disk: pdf 0", "disk_pdf");
}

/* fuzz_warps: the non-warp functions of a direction (MCW_FUNCTIONS) took it as given:
 * ggx_lambda, ggx_g1, ggx_g2 of the zero vector gave NaN with MCW_OK, D(m) of a huge m
 * Inf or a scaled value.  Now a direction off | |w|^2 - 1 | <= 2^-10 gives 0 and
 * MCW_ERR_INPUT (the warps' rule), and a unit w the value it had. */
static void function_directions(void) {
    const double alpha[2] = {0.3, 0.3}, wi[3] = {0.0, 0.6, 0.8};
    const double w[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 1e30, 0.0, 0.6, 0.8};
    const float alpha32[2] = {0.3f, 0.3f}, w32[6] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 2.0f};
    double out[3];
    float out32[2];
    int s;
    s = mcw_ggx_lambda_f64_n(3, w, alpha, out);
    check(s == MCW_ERR_INPUT && out[0] == 0 && out[1] == 0 &&
              out[2] == mcw_ggx_lambda_f64(mcw_make_vec3_f64(0.0, 0.6, 0.8), mcw_make_vec2_f64(0.3, 0.3)),
          "ggx_lambda of 0 and 1e30 z: 0, MCW_ERR_INPUT; unit w unchanged", "ggx_lambda");
    s = mcw_ggx_g1_f64_n(3, w, alpha, out);
    check(s == MCW_ERR_INPUT && out[0] == 0 && out[1] == 0 && out[2] > 0 && out[2] <= 1,
          "ggx_g1 of the zero vector: 0, MCW_ERR_INPUT", "ggx_g1");
    s = mcw_ggx_g2_f64_n(3, w, alpha, wi, out);
    check(s == MCW_ERR_INPUT && out[0] == 0 && out[1] == 0 && out[2] > 0 && out[2] <= 1,
          "ggx_g2 of the zero vector: 0, MCW_ERR_INPUT", "ggx_g2");
    s = mcw_ggx_d_f64_n(3, w, alpha, out);
    check(s == MCW_ERR_INPUT && out[0] == 0 && out[1] == 0 && isfinite(out[2]) && out[2] > 0,
          "ggx_d of a huge m: 0, MCW_ERR_INPUT", "ggx_d");
    s = mcw_beckmann_d_f32_n(2, w32, alpha32, out32);
    check(s == MCW_ERR_INPUT && out32[0] == 0 && out32[1] == 0,
          "beckmann_d of (0, 0, 0), (0, 0, 2): 0, MCW_ERR_INPUT", "beckmann_d");
}

/* fuzz_warps: a direction pdf at a point with a NaN component gave Inf (Phong and
 * blinn_phong_d of (NaN, 1.0000000000000002, 2), exponent 1e4: the body reads only z, and
 * the unit check lets NaN through); non-finite points give NaN or a clamped value. */
static void nan_component_pdf(void) {
    const double w[6] = {(double)NAN, 1.0000000000000002, 2.0, 0.0, 0.6, 0.8};
    double p[2], d[2];
    int s = mcw_square_to_phong_lobe_pdf_f64_n(2, w, 1e4, p);
    int t = mcw_blinn_phong_d_f64_n(2, w, 1e4, d);
    check(s == MCW_ERR_INPUT && isnan(p[0]) && isfinite(p[1]) && p[1] >= 0,
          "Phong pdf of (NaN, 1, 2): NaN, MCW_ERR_INPUT", "phong_pdf");
    check(t == MCW_ERR_INPUT && isnan(d[0]) && isfinite(d[1]) && d[1] >= 0,
          "blinn_phong_d of (NaN, 1, 2): NaN, MCW_ERR_INPUT", "blinn_phong_d");
}

/* fuzz_warps: a float32 axis so small that its squares are denormal, (6.7e-23, 1.7e-36,
 * -3.8e-36), was normalised to length 1.03: the cone's samples were not unit vectors, and
 * their pdf 0 and inverse NaN (MCW_ERR_INPUT).  The axis is now rescaled first. */
static void tiny_axis(void) {
    const float axis[3] = {6.6848931389093421e-23f, 1.7384289024814474e-36f, -3.799935080446708e-36f};
    const float u[2] = {0.015692234039306641f, 0.5f};
    const double axis64[3] = {1e-300, 0.0, 1e-310};
    const double u64[2] = {0.25, 0.5};
    float w[3], p[1], v[2];
    double w64[3], len64;
    float len;
    check(mcw_square_to_uniform_cone_axis_f32_n(1, u, 0.38670402765274048f, axis, w) == MCW_OK,
          "tiny axis: MCW_OK", "cone_axis");
    len = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    check(fabsf(len - 1) < 1e-6f, "tiny axis: a unit sample", "cone_axis");
    check(mcw_square_to_uniform_cone_axis_pdf_f32_n(1, w, 0.38670402765274048f, axis, p) == MCW_OK &&
              isfinite(p[0]) && p[0] > 0 &&
              mcw_uniform_cone_axis_to_square_f32_n(1, w, 0.38670402765274048f, axis, v) == MCW_OK &&
              v[0] >= 0 && v[0] < 1 && v[1] >= 0 && v[1] < 1,
          "tiny axis: pdf > 0 and u in [0, 1) at the sample", "cone_axis");
    check(mcw_square_to_uniform_cone_axis_f64_n(1, u64, 0.3, axis64, w64) == MCW_OK,
          "tiny axis: MCW_OK (f64)", "cone_axis");
    len64 = w64[0] * w64[0] + w64[1] * w64[1] + w64[2] * w64[2];
    check(fabs(len64 - 1) < 1e-14, "tiny axis: a unit sample (f64)", "cone_axis");
}

/* fuzz_warps probes (session 7): two off-support points far away gave NaN.
 * square_to_bilinear_pdf at (FLT_MAX, FLT_MAX) / (DBL_MAX, DBL_MAX): the bilinear f
 * overflowed to Inf - Inf and the off-square branch returned NaN for a NaN d; now 0.
 * uniform_triangle_3d_to_square of (FLT_MAX, 0, 0) / (DBL_MAX, 0, 0): the edge functions
 * overflowed and the map gave NaN; now a finite u in [0, 1 - ulp].  Reproducer
 * parameters as found (corners, vertices). */
static void far_off_points(void) {
    const float c32[4] = {0.99999898672103882f, 3.1415927410125732f, 1.0000000031710769e-30f,
                          0.0010000000474974513f};
    const double c64[4] = {1.0000000000000013, 1.0000000000000002, 1.0000000000000013, 0.0};
    const float p32[4] = {FLT_MAX, FLT_MAX, -FLT_MAX, -1e30f};
    const double p64[4] = {DBL_MAX, DBL_MAX, -DBL_MAX, -1e30};
    const float v32[9] = {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    const double v64[9] = {-3.3306690738754696e-15, -3.3306690738754696e-15, -2.886579864025407e-15,
                           0.7774963453412056, -3.3306690738754696e-15, 0.0,
                           0.00067138648591935635, -3.3306690738754696e-15, -3.3306690738754696e-15};
    const float x32[9] = {FLT_MAX, 0.0f, 0.0f, FLT_MAX, -FLT_MAX, 0.0f, 0.25f, 0.25f, 0.5f};
    const double x64[9] = {DBL_MAX, 0.0, 0.0, DBL_MAX, -DBL_MAX, 0.0, -DBL_MAX, DBL_MAX, DBL_MAX};
    float d32[2], u32[6];
    double d64[2], u64[6];
    int k, ok = 1;
    check(mcw_square_to_bilinear_pdf_f32_n(2, p32, c32, d32) == MCW_OK && d32[0] == 0 && d32[1] == 0,
          "far off the square: pdf 0 (f32)", "bilinear_pdf");
    check(mcw_square_to_bilinear_pdf_f64_n(2, p64, c64, d64) == MCW_OK && d64[0] == 0 && d64[1] == 0,
          "far off the square: pdf 0 (f64)", "bilinear_pdf");
    check(mcw_uniform_triangle_3d_to_square_f32_n(3, x32, v32, u32) == MCW_OK &&
              mcw_uniform_triangle_3d_to_square_f64_n(3, x64, v64, u64) == MCW_OK,
          "far off the triangle: MCW_OK", "triangle_3d_inverse");
    for (k = 0; k < 6; ++k) ok &= u32[k] >= 0 && u32[k] < 1 && u64[k] >= 0 && u64[k] < 1;
    check(ok, "far off the triangle: u finite in [0, 1 - ulp]", "triangle_3d_inverse");
}

/* fuzz_warps (a 100 s timed run, session 7): a float32 sliver, every vertex within 1e-19
 * of the plane y = 0 through the viewpoint (solid angle 3.3e-20, the sines of the angles
 * at A and C 6e-20 and 8e-20), was accepted and gave NaN samples (u = (0, 0) and most
 * others).  Now the sines of those angles must be at least sqrt(smallest normal)
 * (2^-63 / 2^-511): refused with the triangle's code; the float64 triangle (sines far
 * above 2^-511) is still served, with finite unit samples. */
static void sliver_refused(void) {
    const float t32[9] = {-1.7881393432617188e-06f, 1.4012984643248171e-45f, 2.0f, 0.75f,
                          1.0842021724855044e-19f, 0.0f, 0.53119140863418579f,
                          1.0842021724855044e-19f, 0.6035153865814209f};
    double t64[9], w64[3], p64[1];
    const float u32[2] = {0.0f, 0.0f};
    const double u64[2] = {0.3, 0.6};
    float w32[3];
    int k;
    for (k = 0; k < 9; ++k) t64[k] = (double)t32[k];
    check(mcw_square_to_spherical_triangle_f32_n(1, u32, t32, w32) ==
              MCW_ERR_PARAM - MCW__PID_triangle,
          "float32 sliver of angle sines 6e-20: refused", "spherical_triangle");
    check(mcw_square_to_spherical_triangle_f64_n(1, u64, t64, w64) == MCW_OK &&
              fabs(w64[0] * w64[0] + w64[1] * w64[1] + w64[2] * w64[2] - 1) < 1e-14 &&
              mcw_square_to_spherical_triangle_pdf_f64_n(1, w64, t64, p64) == MCW_OK &&
              p64[0] > 0 && isfinite(p64[0]),
          "the same sliver in float64: served, unit sample, pdf > 0", "spherical_triangle");
}

int main(void) {
    forged_header();
    cap_limits();
    denormal_weights();
    linear_end_underflow();
    alias_pmf_underflow();
    narrow_bins();
    exponential_scales();
    spherical_triangle_spread();
    disk_far_off();
    function_directions();
    nan_component_pdf();
    tiny_axis();
    far_off_points();
    sliver_refused();
    printf("test_fuzz_regress: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
