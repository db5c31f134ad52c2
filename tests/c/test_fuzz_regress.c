/* tests/c/test_fuzz_regress.c -- the inputs the libFuzzer harnesses of tests/fuzz/ found
 * to break a documented promise, one check each, kept after the fix (docs/robustness.md,
 * "Fuzzing").  Run by `make test-c`. */
#include "mcwarp/batch.h"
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

int main(void) {
    forged_header();
    cap_limits();
    denormal_weights();
    linear_end_underflow();
    alias_pmf_underflow();
    narrow_bins();
    printf("test_fuzz_regress: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
