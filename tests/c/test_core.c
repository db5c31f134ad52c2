/* tests/c/test_core.c -- C tests driven by the registry (mcwarp/registry.h).
 *
 * For every registry warp and both precisions: the scalar inline function equals the
 * compiled batch kernel bit for bit; forward maps give finite points with a finite,
 * positive pdf, including on the edge set u in {0, 2^-24, 0.5, 1 - 2^-24, 1}^2;
 * float32 agrees with float64; the inverse undoes the forward map; the batch status
 * codes report bad parameters, bad input and NULL pointers.  Then PCG32 against the
 * reference stream, the point sets' stratification, and the rejection sampler.
 * Prints one line per failure and a closing "N passed, N failed" line.
 */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "mcwarp/batch.h"
#include "mcwarp/cone.h"
#include "mcwarp/cosine.h"
#include "mcwarp/disk.h"
#include "mcwarp/frame.h"
#include "mcwarp/halton.h"
#include "mcwarp/hg.h"
#include "mcwarp/microfacet.h"
#include "mcwarp/pcg32.h"
#include "mcwarp/phong.h"
#include "mcwarp/pointsets.h"
#include "mcwarp/profile.h"
#include "mcwarp/rectangle.h"
#include "mcwarp/sobol.h"
#include "mcwarp/sphere.h"
#include "mcwarp/triangle.h"
#include "mcwarp/vmf.h"

#include "check.h"

#define NRAND 4096
#define NEDGE 25
#define NPTS (NRAND + NEDGE)

/* The same u for both precisions: PCG32 floats on the 2^-24 grid (exact in both),
 * followed by the edge set. */
static double u_all[NPTS][2];

static void make_inputs(void) {
    static const double edge[5] = {0.0, 0x1p-24, 0.5, 1.0 - 0x1p-24, 1.0};
    mcw_pcg32 rng;
    int i;
    mcw_pcg32_seed(&rng, 20261213u, 7u);
    for (i = 0; i < NRAND; ++i) {
        u_all[i][0] = (double)mcw_pcg32_next_f32(&rng);
        u_all[i][1] = (double)mcw_pcg32_next_f32(&rng);
    }
    for (i = 0; i < NEDGE; ++i) {
        u_all[NRAND + i][0] = edge[i / 5];
        u_all[NRAND + i][1] = edge[i % 5];
    }
}

/* Results of one precision, widened to double for the cross-precision comparison. */
typedef struct {
    double fwd[NPTS][3];
    double pdf[NPTS];
    double inv[NPTS][2];
} results;

static results res32, res64;

/* Test parameter values (TEST_<name>) and out-of-range ones (BAD_<name>), as initialisers
 * of `double [size]`: every parameter of MCW_PARAMS has both.  They are instantiated
 * only inside the test of a warp that takes the parameter. */
#include "test_params.h"
#define BAD_exponent {-1.0}
#define BAD_axis {0.0, 0.0, 0.0}
#define BAD_half_angle {0.0}
#define BAD_one_minus_cos {2.5}
#define BAD_ends {-1.0, 1.0}
#define BAD_corners {0.0, 0.0, 0.0, 0.0}
#define BAD_rate {0.0}
#define BAD_x_max {-1.0}
#define BAD_vertices {0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0}
#define BAD_triangle {1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 3.0, 0.0, 0.0}
#define BAD_rectangle {-0.5, -0.3, 1.2, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0}
#define BAD_kappa {-1.0}
#define BAD_g {1.0}
#define BAD_alpha {0.3, 0.0}
#define BAD_wi {0.0, 0.0, 0.0}

#define MCW__CATT(a, b) MCW__CAT_(a, b)

/* PVAL_size (a parameter as the batch API takes it) is in test_params.h. */

/* Per-parameter locals of a warp test: the test and bad values in this precision, and
 * the scalar-API value the validator makes of the test value. */
#define PLOC(name, size)                                                                     \
    static const double name##_td[size] = TEST_##name, name##_bd[size] = BAD_##name;         \
    MCW_T name##_tb[size], name##_bb[size];                                                  \
    MCW__CATT(MCW__PTYPE_, name) name##_s;
#define PFILL(name, size)                                                                    \
    {                                                                                        \
        int k_;                                                                              \
        for (k_ = 0; k_ < size; ++k_) {                                                      \
            name##_tb[k_] = (MCW_T)name##_td[k_];                                            \
            name##_bb[k_] = (MCW_T)name##_bd[k_];                                            \
        }                                                                                    \
    }                                                                                        \
    check(MCW_FN(mcw__param_##name)(PVAL_##size(name##_bb), &name##_s) != 0,                 \
          "the bad value of " #name " is refused", wname);                                   \
    check(MCW_FN(mcw__param_##name)(PVAL_##size(name##_tb), &name##_s) == 0,                 \
          "the test value of " #name " is valid", wname);

/* Scalar-call and batch-call parameter lists. */
#define SARG(name, size) , name##_s
#define BARG(name, size) , PVAL_##size(name##_tb)

/* Store helpers to widen results. */
#define WIDEN_1(dst, v) ((dst)[0] = (double)(v), (dst)[1] = 0, (dst)[2] = 0)
#define WIDEN_2(dst, v) ((dst)[0] = (double)(v).x, (dst)[1] = (double)(v).y, (dst)[2] = 0)
#define WIDEN_3(dst, v) ((dst)[0] = (double)(v).x, (dst)[1] = (double)(v).y, (dst)[2] = (double)(v).z)

#define TEST_ENTRY(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref)  \
    static void MCW_FN(test_##stem)(results *r) {                                            \
        static MCW_T u[NPTS * 2], x[NPTS * dout], p[NPTS], v[NPTS * 2];                      \
        int i, same = 1, finite = 1, positive = 1, same_pdf = 1, same_inv = 1, st;           \
        const char *wname = #stem " (" MCW__CATT(PREC_NAME_, MCW_PREC) ")";                   \
        params(PLOC)                                                                         \
        params(PFILL)                                                                        \
        for (i = 0; i < NPTS; ++i) {                                                         \
            u[din * i] = (MCW_T)u_all[i][0];                                                 \
            if (din == 2) u[din * i + din - 1] = (MCW_T)u_all[i][1];                         \
        }                                                                                    \
        st = MCW_FN_N(mcw_##stem)(NPTS, u params(BARG), x);                                  \
        check(st == MCW_OK, "forward batch status", wname);                                   \
        st = MCW_FN_N(mcw_##stem##_pdf)(NPTS, x params(BARG), p);                            \
        check(st == MCW_OK, "pdf batch status", wname);                                       \
        st = MCW_FN_N(mcw_##inverse)(NPTS, x params(BARG), v);                               \
        check(st == MCW_OK, "inverse batch status", wname);                                   \
        for (i = 0; i < NPTS; ++i) {                                                         \
            MCW__CATT(MCW__VEC_, dout) y =                                                   \
                MCW_FN(mcw_##stem)(MCW__CATT(MCW__LOAD_, din)(u + din * i) params(SARG));    \
            MCW__CATT(MCW__VEC_, dout) yb = MCW__CATT(MCW__LOAD_, dout)(x + dout * i);       \
            MCW_T q = MCW_FN(mcw_##stem##_pdf)(y params(SARG));                              \
            MCW__CATT(MCW__VEC_, din) back = MCW_FN(mcw_##inverse)(y params(SARG));          \
            MCW__CATT(MCW__VEC_, din) backb = MCW__CATT(MCW__LOAD_, din)(v + din * i);       \
            double wb[3];                                                                    \
            int k;                                                                           \
            same &= memcmp(&y, &yb, sizeof y) == 0;                                          \
            same_pdf &= memcmp(&q, &p[i], sizeof q) == 0;                                    \
            same_inv &= memcmp(&back, &backb, sizeof back) == 0;                             \
            finite &= MCW__CATT(MCW__BADX_, dout)(y) == 0 && isfinite(q);                    \
            positive &= q > 0;                                                               \
            MCW__CATT(WIDEN_, dout)(r->fwd[i], y);                                           \
            r->pdf[i] = (double)q;                                                           \
            MCW__CATT(WIDEN_, din)(wb, back);                                                \
            for (k = 0; k < din; ++k) {                                                      \
                r->inv[i][k] = wb[k];                                                        \
                finite &= wb[k] >= 0 && wb[k] < 1;                                           \
            }                                                                                \
        }                                                                                    \
        check(same, "scalar forward == batch forward (bitwise)", wname);                      \
        check(same_pdf, "scalar pdf == batch pdf (bitwise)", wname);                          \
        check(same_inv, "scalar inverse == batch inverse (bitwise)", wname);                  \
        check(finite, "finite outputs, inverse in [0, 1)", wname);                            \
        check(positive, "pdf > 0 at every produced sample", wname);                           \
        /* status codes */                                                                   \
        u[0] = (MCW_T)1.5;                                                                   \
        check(MCW_FN_N(mcw_##stem)(1, u params(BARG), x) == MCW_ERR_INPUT, "u > 1 flagged", wname); \
        u[0] = MCW_NAN;                                                                      \
        check(MCW_FN_N(mcw_##stem)(1, u params(BARG), x) == MCW_ERR_INPUT, "NaN u flagged", wname); \
        x[0] = MCW_NAN;                                                                      \
        check(MCW_FN_N(mcw_##stem##_pdf)(1, x params(BARG), p) == MCW_ERR_INPUT, "NaN pdf input flagged", wname); \
        check(MCW_FN_N(mcw_##inverse)(1, x params(BARG), v) == MCW_ERR_INPUT, "NaN inverse input flagged", wname); \
        check(MCW_FN_N(mcw_##stem)(1, NULL params(BARG), x) == MCW_ERR_NULL, "NULL input", wname); \
        check(MCW_FN_N(mcw_##stem)(0, NULL params(BARG), NULL) == MCW_OK, "n = 0 with NULL is fine", wname); \
        {   /* each parameter alone out of range gives MCW_ERR_PARAM - its id */             \
            int ids[] = {params(PARAM_ID) - 1}, k;                                           \
            for (k = 0; ids[k] >= 0; ++k) {                                                  \
                int which = ids[k];                                                          \
                u[0] = u[1] = MCW_R(0.5);                                                    \
                check(MCW_FN_N(mcw_##stem)(1, u params(BADARG), x) == MCW_ERR_PARAM - which,  \
                      "bad parameter rejected with its status code", wname);                  \
                check(MCW_FN_N(mcw_##stem##_pdf)(1, x params(BADARG), p) == MCW_ERR_PARAM - which, \
                      "bad parameter rejected by the pdf", wname);                            \
            }                                                                                \
        }                                                                                    \
    }

/* Argument lists with the parameter of id `which` out of range. */
#define PARAM_ID(name, size) MCW__PID_##name,
#define BADARG(name, size) , (which == MCW__PID_##name ? PVAL_##size(name##_bb) : PVAL_##size(name##_tb))

#define PREC_NAME_32 "f32"
#define PREC_NAME_64 "f64"

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(TEST_ENTRY)
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(TEST_ENTRY)
#include "mcwarp/impl/prec_end.h"

/* Functions that are not warps (MCW_FUNCTIONS): at points on the whole sphere (the
 * uniform-sphere map of the test inputs; 1-D and 2-D points are the inputs themselves),
 * scalar == batch to the bit, finite values, and the status codes. */
#define TEST_FUNCTION(name, module, din, params, doc, ref)                                  \
    static void MCW_FN(test_f_##name)(void) {                                               \
        static MCW_T x[NPTS * 3], y[NPTS];                                                   \
        int i, same = 1, finite = 1, st;                                                     \
        const char *wname = #name " (" MCW__CATT(PREC_NAME_, MCW_PREC) ")";                   \
        params(PLOC)                                                                         \
        params(PFILL)                                                                        \
        for (i = 0; i < NPTS; ++i) {                                                         \
            MCW_VEC2 u2 = MCW_FN(mcw_make_vec2)((MCW_T)u_all[i][0], (MCW_T)u_all[i][1]);     \
            MCW_VEC3 w = MCW_FN(mcw_square_to_uniform_sphere)(u2);                           \
            x[din * i] = din == 3 ? w.x : u2.x;                                              \
            if (din >= 2) x[din * i + 1] = din == 3 ? w.y : u2.y;                            \
            if (din == 3) x[din * i + 2] = w.z;                                              \
        }                                                                                    \
        st = MCW_FN_N(mcw_##name)(NPTS, x params(BARG), y);                                  \
        check(st == MCW_OK, "batch status", wname);                                           \
        for (i = 0; i < NPTS; ++i) {                                                         \
            MCW_T q = MCW_FN(mcw_##name)(MCW__CATT(MCW__LOAD_, din)(x + din * i) params(SARG)); \
            same &= memcmp(&q, &y[i], sizeof q) == 0;                                        \
            finite &= isfinite(q);                                                           \
        }                                                                                    \
        check(same, "scalar == batch (bitwise)", wname);                                      \
        check(finite, "finite values on the sphere", wname);                                  \
        x[0] = MCW_NAN;                                                                      \
        check(MCW_FN_N(mcw_##name)(1, x params(BARG), y) == MCW_ERR_INPUT, "NaN input flagged", wname); \
        check(MCW_FN_N(mcw_##name)(1, NULL params(BARG), y) == MCW_ERR_NULL, "NULL input", wname); \
        check(MCW_FN_N(mcw_##name)(0, NULL params(BARG), NULL) == MCW_OK, "n = 0 with NULL is fine", wname); \
        {                                                                                    \
            int ids[] = {params(PARAM_ID) - 1}, k;                                           \
            for (k = 0; ids[k] >= 0; ++k) {                                                  \
                int which = ids[k];                                                          \
                x[0] = x[1] = 0; x[din - 1] = 1;                                             \
                check(MCW_FN_N(mcw_##name)(1, x params(BADARG), y) == MCW_ERR_PARAM - which,  \
                      "bad parameter rejected with its status code", wname);                  \
            }                                                                                \
        }                                                                                    \
    }
#define CALL_FUNCTION(name, module, din, params, doc, ref) MCW_FN(test_f_##name)();

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_FUNCTIONS(TEST_FUNCTION)
static void MCW_FN(test_functions)(void) { MCW_FUNCTIONS(CALL_FUNCTION) }
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_FUNCTIONS(TEST_FUNCTION)
static void MCW_FN(test_functions)(void) { MCW_FUNCTIONS(CALL_FUNCTION) }
#include "mcwarp/impl/prec_end.h"

static double wrap_dist(double a, double b) {
    double d = fabs(a - b);
    return d > 0.5 ? 1.0 - d : d;
}

/* float32 against float64 on the same u (exact in both).  Points: absolute 4e-6
 * (some float32 ulps of 1; the Phong exponent amplifies u's rounding a little); pdf:
 * relative 1e-4 at points away from the support edge; inverse: absolute 2e-5, with
 * the azimuth compared across its seam. */
static void compare_precisions(const char *name, int din, int dout) {
    int i, k;
    double worst_f = 0, worst_p = 0, worst_i = 0;
    char what[160];
    for (i = 0; i < NPTS; ++i) {
        double rel;
        /* u = 1 clamps to 1 - 2^-24 in float32 but 1 - 2^-53 in float64: a different
         * sample by design (the far tail of a lobe), so it is not compared */
        if (u_all[i][0] == 1.0 || u_all[i][1] == 1.0) continue;
        for (k = 0; k < dout; ++k) {
            double d = fabs(res32.fwd[i][k] - res64.fwd[i][k]);
            if (d > worst_f) worst_f = d;
        }
        rel = fabs(res32.pdf[i] - res64.pdf[i]) / res64.pdf[i];
        if (i < NRAND && rel > worst_p) worst_p = rel;
        for (k = 0; k < din; ++k) {
            /* u.x -> 0 is the pole (or centre) of every map here, where the azimuth is
             * ill-conditioned (|d phi| ~ eps / sin(theta)), and undefined at u.x = 0 */
            double d = wrap_dist(res32.inv[i][k], res64.inv[i][k]);
            if (d > worst_i && (k == 0 || u_all[i][0] > 1e-6)) worst_i = d;
        }
    }
    snprintf(what, sizeof what, "f32 ~ f64 forward (worst %.3g)", worst_f);
    check(worst_f <= 4e-6, what, name);
    snprintf(what, sizeof what, "f32 ~ f64 pdf (worst relative %.3g)", worst_p);
    check(worst_p <= 1e-4, what, name);
    snprintf(what, sizeof what, "f32 ~ f64 inverse (worst %.3g)", worst_i);
    check(worst_i <= 2e-5, what, name);
}

/* Round trip in float64: inverse(forward(u)) == u (azimuth compared across its seam). */
static void check_round_trip(const char *name, int din) {
    int i;
    double worst = 0;
    char what[128];
    for (i = 0; i < NRAND; ++i) {
        double d = fabs(res64.inv[i][0] - u_all[i][0]);
        if (din == 2) d = fmax(d, wrap_dist(res64.inv[i][1], u_all[i][1]));
        if (d > worst) worst = d;
    }
    snprintf(what, sizeof what, "f64 round trip (worst %.3g)", worst);
    check(worst <= 1e-9, what, name);
}

#define RUN_ENTRY(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref)   \
    test_##stem##_f32(&res32);                                                               \
    test_##stem##_f64(&res64);                                                               \
    compare_precisions(#stem, din, dout);                                                    \
    check_round_trip(#stem, din);

/* PCG32 against the reference implementation's demo stream (seed 42, stream 54). */
static void test_pcg32(void) {
    static const uint32_t want[6] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                     0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
    mcw_pcg32 rng;
    int i, ok = 1;
    mcw_pcg32_seed(&rng, 42u, 54u);
    for (i = 0; i < 6; ++i) ok &= mcw_pcg32_next_u32(&rng) == want[i];
    check(ok, "matches the reference stream", "pcg32");
    mcw_pcg32_init(&rng, 42u, 54u);
    check(mcw_pcg32_next_u32(&rng) == want[0], "compiled seeding == inline seeding", "pcg32");
}

/* Point sets: one point per stratum, in [0, 1), f32 == f64 to rounding. */
static void test_pointsets(void) {
    enum { N = 97, NX = 7, NY = 5, D = 4 };
    static double s64[N], g64[NX * NY * 2], l64[N * D];
    static float s32[N], g32[NX * NY * 2];
    int i, j, ok = 1, ok32 = 1;
    mcw_pcg32 rng;
    mcw_pcg32_seed(&rng, 1u, 2u);
    check(mcw_stratified_1d_f64_n(N, &rng, 1, s64) == MCW_OK, "status", "stratified_1d");
    mcw_pcg32_seed(&rng, 1u, 2u);
    check(mcw_stratified_1d_f32_n(N, &rng, 1, s32) == MCW_OK, "status", "stratified_1d");
    for (i = 0; i < N; ++i) {
        ok &= s64[i] >= (double)i / N && s64[i] < (double)(i + 1) / N && s64[i] < 1;
        ok32 &= fabs((double)s32[i] - s64[i]) <= 1e-7 && s32[i] < 1.0f;
    }
    check(ok, "one point per stratum", "stratified_1d");
    check(ok32, "float32 == float64 to rounding", "stratified_1d");

    ok = 1;
    mcw_pcg32_seed(&rng, 3u, 4u);
    check(mcw_jittered_2d_f64_n(NX, NY, &rng, 1, g64) == MCW_OK, "status", "jittered_2d");
    for (i = 0; i < NX * NY; ++i) {
        int cx = i % NX, cy = i / NX;
        ok &= (int)(g64[2 * i] * NX) == cx && (int)(g64[2 * i + 1] * NY) == cy;
    }
    check(ok, "one point per cell, row-major", "jittered_2d");
    check(mcw_jittered_2d_f32_n(NX, NY, NULL, 0, g32) == MCW_OK, "no rng needed without jitter", "jittered_2d");
    check(g32[0] == 0.5f / NX && g32[1] == 0.5f / NY, "cell centres without jitter", "jittered_2d");

    mcw_pcg32_seed(&rng, 5u, 6u);
    check(mcw_latin_hypercube_f64_n(N, D, &rng, 1, l64) == MCW_OK, "status", "latin_hypercube");
    for (j = 0; j < D; ++j) {
        static int seen[N];
        int ok_j = 1;
        memset(seen, 0, sizeof seen);
        for (i = 0; i < N; ++i) {
            int s = (int)(l64[i * D + j] * N);
            ok_j &= s >= 0 && s < N && !seen[s];
            if (s >= 0 && s < N) seen[s] = 1;
        }
        check(ok_j, "each coordinate hits every stratum once", "latin_hypercube");
    }
    check(mcw_latin_hypercube_f64_n(N, D, NULL, 1, l64) == MCW_ERR_NULL, "NULL rng", "latin_hypercube");
}

/* Rejection: points inside the open disk, about 4/pi candidates per point. */
static void test_rejection(void) {
    enum { N = 100000 };
    static double p[2 * N];
    uint64_t candidates = 0;
    double ratio;
    int i, inside = 1;
    mcw_pcg32 rng;
    mcw_pcg32_seed(&rng, 9u, 9u);
    check(mcw_sample_uniform_disk_rejection_f64_n(N, &rng, p, &candidates) == MCW_OK, "status",
          "rejection");
    for (i = 0; i < N; ++i) inside &= p[2 * i] * p[2 * i] + p[2 * i + 1] * p[2 * i + 1] < 1;
    check(inside, "inside the unit disk", "rejection");
    ratio = (double)candidates / N;
    /* acceptance pi/4: 1.2732 candidates per point, sd of the ratio ~0.0017 at N = 1e5 */
    check(fabs(ratio - 4 / 3.14159265358979) < 0.01, "candidates per point near 4/pi", "rejection");
}

/* The Duff et al. frame is orthonormal, including at n = -z and near it. */
static void test_frame(void) {
    static const double ns[4][3] = {{0, 0, 1}, {0, 0, -1}, {1e-9, 0, -1}, {0.6, 0, -0.8}};
    int i, ok = 1;
    for (i = 0; i < 4; ++i) {
        double len = sqrt(ns[i][0] * ns[i][0] + ns[i][1] * ns[i][1] + ns[i][2] * ns[i][2]);
        mcw_frame_f64 f = mcw_frame_from_normal_f64(
            mcw_make_vec3_f64(ns[i][0] / len, ns[i][1] / len, ns[i][2] / len));
        ok &= fabs(mcw_dot_f64(f.s, f.s) - 1) < 1e-15 && fabs(mcw_dot_f64(f.t, f.t) - 1) < 1e-15;
        ok &= fabs(mcw_dot_f64(f.s, f.t)) < 1e-15 && fabs(mcw_dot_f64(f.s, f.n)) < 1e-15 &&
              fabs(mcw_dot_f64(f.t, f.n)) < 1e-15;
    }
    check(ok, "orthonormal about +z, -z, near -z and oblique", "frame");
}

/* Sobol and Halton: batch == scalar, in [0, 1), unscrambled Sobol's first points. */
static void test_lowdiscrepancy(void) {
    enum { N = 257, D = 5 };
    static double s64[N * D], h64[N * D];
    static float s32[N * D];
    int i, j, same = 1, inside = 1;
    check(mcw_sobol_f64_n(N, D, 3u, 77u, 1, s64) == MCW_OK, "status", "sobol");
    check(mcw_sobol_f32_n(N, D, 3u, 77u, 1, s32) == MCW_OK, "status", "sobol");
    check(mcw_halton_f64_n(N, D, 3u, 77u, 1, h64) == MCW_OK, "status", "halton");
    for (i = 0; i < N; ++i)
        for (j = 0; j < D; ++j) {
            same &= s64[i * D + j] == mcw_sobol_f64((uint32_t)(3 + i), (unsigned)j, 77u, 1);
            same &= s32[i * D + j] == mcw_sobol_f32((uint32_t)(3 + i), (unsigned)j, 77u, 1);
            same &= h64[i * D + j] == mcw_halton_f64((uint64_t)(3 + i), (unsigned)j, 77u, 1);
            inside &= s64[i * D + j] >= 0 && s64[i * D + j] < 1 && s32[i * D + j] < 1.0f &&
                      h64[i * D + j] >= 0 && h64[i * D + j] < 1;
        }
    check(same, "batch == scalar", "sobol/halton");
    check(inside, "in [0, 1)", "sobol/halton");
    check(mcw_sobol_f64(1u, 0u, 0u, 0) == 0.5 && mcw_sobol_f64(3u, 1u, 0u, 0) == 0.25,
          "unscrambled points", "sobol");
    check(mcw_halton_f64(1u, 1u, 0u, 0) == 1.0 / 3.0, "unscrambled points", "halton");
    check(mcw_sobol_f64_n(1, 65, 0u, 0u, 0, s64) == MCW_ERR_SIZE, "d > 64 rejected", "sobol");
    check(mcw_sobol_f64_n(2, 1, 0xffffffffu, 0u, 0, s64) == MCW_ERR_SIZE, "index >= 2^32 rejected", "sobol");
}

/* mcw_sincos_turns against libm: float32 against sin/cos in double, float64 against
 * sinl/cosl in long double; the documented bound is 1.5 ulps of 1. */
static void test_sincos_turns(void) {
    mcw_pcg32 rng;
    int i;
    double worst32 = 0, worst64 = 0;
    char what[128];
    const long double two_pi = 6.283185307179586476925286766559L;
    mcw_pcg32_seed(&rng, 123u, 4u);
    for (i = 0; i < 2000000 / test_quick(); ++i) {
        double u = i < 1000 ? i / 999.0 : mcw_pcg32_next_f64(&rng);
        float uf = (float)u;
        float s32, c32;
        double s64, c64;
        mcw_sincos_turns_f32(uf, &s32, &c32);
        mcw_sincos_turns_f64(u, &s64, &c64);
        worst32 = fmax(worst32, fmax(fabs((double)s32 - sin(6.283185307179586 * (double)uf)),
                                     fabs((double)c32 - cos(6.283185307179586 * (double)uf))) / 0x1p-23);
        worst64 = fmax(worst64, (double)(fmaxl(fabsl((long double)s64 - sinl(two_pi * (long double)u)),
                                               fabsl((long double)c64 - cosl(two_pi * (long double)u))) / 0x1p-52L));
    }
    snprintf(what, sizeof what, "float32 within 1.5 ulps of 1 (worst %.3g)", worst32);
    check(worst32 <= 1.5, what, "sincos_turns");
    snprintf(what, sizeof what, "float64 within 1.5 ulps of 1 (worst %.3g)", worst64);
    if (long_double_is_wide())
        check(worst64 <= 1.5, what, "sincos_turns");
    else
        printf("sincos_turns: float64 check skipped: long double is not wider than double here (valgrind)\n");
}

/* mcw_version is the header's version; mcw_status_string explains every status of
 * mcwarp/status.h, names the parameter of each parameter error (with its valid range),
 * and gives a generic sentence, never NULL, for any other code. */
static void test_version_and_status_strings(void) {
    static const int known[] = {MCW_OK, MCW_ERR_NULL, MCW_ERR_SIZE, MCW_ERR_INPUT, MCW_ERR_WEIGHTS,
                                MCW_ERR_ZERO_SUM, MCW_ERR_RANGE, MCW_ERR_TABLE, MCW_ERR_UNSUPPORTED};
    static const int unknown[] = {1, 42, -9, -12, -15, MCW_ERR_PARAM + 1, -1000000, INT_MIN, INT_MAX};
    const char *generic = mcw_status_string(INT_MIN);
    const size_t nk = sizeof known / sizeof known[0];
    char expect[64];
    size_t i, j;
    sprintf(expect, "%d.%d.%d", MCW_VERSION_MAJOR, MCW_VERSION_MINOR, MCW_VERSION_PATCH);
    check(strcmp(mcw_version(), MCW_VERSION_STRING) == 0 && strcmp(mcw_version(), expect) == 0,
          "mcw_version() == MCW_VERSION_STRING == MAJOR.MINOR.PATCH", "version");
    check(MCW_VERSION == MCW_VERSION_MAJOR * 10000 + MCW_VERSION_MINOR * 100 + MCW_VERSION_PATCH &&
              MCWARP_VERSION_MAJOR == MCW_VERSION_MAJOR && MCWARP_VERSION_MINOR == MCW_VERSION_MINOR &&
              MCWARP_VERSION_PATCH == MCW_VERSION_PATCH,
          "MCW_VERSION and the MCWARP_VERSION_* aliases", "version");
    check(generic != NULL && strstr(generic, "unknown") != NULL, "generic string for unknown codes", "status");
    for (i = 0; i < nk; ++i) {
        const char *s = mcw_status_string(known[i]);
        check(s != NULL && strlen(s) > 6 && s != generic, "every status has its own sentence", "status");
        for (j = 0; j < i; ++j)
            check(s != NULL && strcmp(s, mcw_status_string(known[j])) != 0, "sentences differ", "status");
    }
    for (i = 0; i < mcw_param_count(); ++i) {
        const mcw_param_info *p = mcw_param_get(i);
        const char *s = mcw_status_string(MCW_ERR_PARAM - p->id);
        char quoted[64];
        sprintf(quoted, "'%s'", p->name);
        check(s != NULL && s != generic && strstr(s, quoted) != NULL && strstr(s, p->range) != NULL,
              "a parameter error names its parameter and range", p->name);
    }
    for (i = 0; i < sizeof unknown / sizeof unknown[0]; ++i)
        check(mcw_status_string(unknown[i]) == generic, "unknown codes get the generic string", "status");
    check(mcw_status_string(MCW_ERR_PARAM - (int)mcw_param_count()) == generic,
          "a parameter id past the table is unknown", "status");
}

int main(void) {
    make_inputs();
    MCW_REGISTRY(RUN_ENTRY)
    test_pcg32();
    test_pointsets();
    test_rejection();
    test_frame();
    test_lowdiscrepancy();
    test_sincos_turns();
    test_functions_f32();
    test_functions_f64();
    test_version_and_status_strings();
    check(mcw_function_get(mcw_function_count()) == NULL, "function table bounds", "registry");
    check(mcw_registry_size() > 0 && mcw_registry_get(mcw_registry_size()) == NULL,
          "registry table size and bounds", "registry");
    printf("test_core: batch kernels at ISA level %s; %d passed, %d failed\n", mcw_isa_name(mcw_isa_get()),
           passed, failed);
    return failed != 0;
}
