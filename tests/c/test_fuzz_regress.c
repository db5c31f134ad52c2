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
    const double w[6] = {NAN, 1.0000000000000002, 2.0, 0.0, 0.6, 0.8};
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

int main(void) {
    forged_header();
    cap_limits();
    denormal_weights();
    disk_far_off();
    function_directions();
    nan_component_pdf();
    tiny_axis();
    printf("test_fuzz_regress: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
