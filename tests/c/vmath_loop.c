/* tests/c/vmath_loop.c -- one plain loop per vmath function and precision.
 *
 * Three uses:
 * - `make vecreport-vmath` compiles it with -fopt-info-vec for the default ISA, -mavx2 and
 *   -mavx512f and fails unless the compiler reports every loop marked VMATH-LOOP (here and
 *   in tests/c/test_vmath.c) as vectorised;
 * - test_vmath links a copy built at -O2 (-DVL_PREFIX=vlo2_) and compares its bits with
 *   the -O3 loops of the test;
 * - `make bench-vmath` builds it with -DVMATH_BENCH: ns/value of each loop against the same
 *   loop over libm, at each ISA (a measurement, not a test).
 */
#ifdef VMATH_BENCH
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#endif
#include "mcwarp/common.h"

#ifndef VL_PREFIX
#define VL_PREFIX vl_
#endif
#define VL_CAT2(a, b) a##b
#define VL_CAT(a, b) VL_CAT2(a, b)
#define VL(name) VL_CAT(VL_PREFIX, name)

#define VL_DECL1(name, T) void VL(name)(size_t n, const T *restrict x, T *restrict y)
#define VL_DECL2(name, T) void VL(name)(size_t n, const T *restrict y, const T *restrict x, T *restrict z)
VL_DECL1(exp_f32, float);
VL_DECL1(expm1_f32, float);
VL_DECL1(log_f32, float);
VL_DECL1(log1p_f32, float);
VL_DECL2(atan2_f32, float);
VL_DECL1(exp_f64, double);
VL_DECL1(expm1_f64, double);
VL_DECL1(log_f64, double);
VL_DECL1(log1p_f64, double);
VL_DECL2(atan2_f64, double);

VL_DECL1(exp_f32, float) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_exp_f32(x[i]); /* VMATH-LOOP */
}
VL_DECL1(expm1_f32, float) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_expm1_f32(x[i]); /* VMATH-LOOP */
}
VL_DECL1(log_f32, float) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_log_f32(x[i]); /* VMATH-LOOP */
}
VL_DECL1(log1p_f32, float) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_log1p_f32(x[i]); /* VMATH-LOOP */
}
VL_DECL2(atan2_f32, float) {
    for (size_t i = 0; i < n; ++i) z[i] = mcw_atan2_f32(y[i], x[i]); /* VMATH-LOOP */
}
VL_DECL1(exp_f64, double) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_exp_f64(x[i]); /* VMATH-LOOP */
}
VL_DECL1(expm1_f64, double) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_expm1_f64(x[i]); /* VMATH-LOOP */
}
VL_DECL1(log_f64, double) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_log_f64(x[i]); /* VMATH-LOOP */
}
VL_DECL1(log1p_f64, double) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_log1p_f64(x[i]); /* VMATH-LOOP */
}
VL_DECL2(atan2_f64, double) {
    for (size_t i = 0; i < n; ++i) z[i] = mcw_atan2_f64(y[i], x[i]); /* VMATH-LOOP */
}

#ifdef VMATH_BENCH
/* The microbenchmark: in-cache arrays (4096 values), each variant timed in turn, 31
 * interleaved rounds, the median per variant; ns per value and the libm/mcwarp ratio. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define NB 4096
#define ROUNDS 31
#define REPS 50

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#define LIBM_LOOP1(name, T, f)                                                   \
    static void libm_##name(size_t n, const T *restrict x, T *restrict y) {      \
        for (size_t i = 0; i < n; ++i) y[i] = f(x[i]);                           \
    }
#define LIBM_LOOP2(name, T, f)                                                              \
    static void libm_##name(size_t n, const T *restrict y, const T *restrict x, T *restrict z) { \
        for (size_t i = 0; i < n; ++i) z[i] = f(y[i], x[i]);                                \
    }
LIBM_LOOP1(exp_f32, float, expf)
LIBM_LOOP1(expm1_f32, float, expm1f)
LIBM_LOOP1(log_f32, float, logf)
LIBM_LOOP1(log1p_f32, float, log1pf)
LIBM_LOOP2(atan2_f32, float, atan2f)
LIBM_LOOP1(exp_f64, double, exp)
LIBM_LOOP1(expm1_f64, double, expm1)
LIBM_LOOP1(log_f64, double, log)
LIBM_LOOP1(log1p_f64, double, log1p)
LIBM_LOOP2(atan2_f64, double, atan2)

static float xf[NB], yf[NB], zf[NB];
static double xd[NB], yd[NB], zd[NB];
static volatile double sink;

#define TIME1(call, arr_out) do { double t0 = now();                          \
    for (int r = 0; r < REPS; ++r) { call; sink += (double)arr_out[r]; }         \
    t = (now() - t0) / (REPS * (double)NB) * 1e9; } while (0)

#define BENCH1(name, T, X, Y, lo, hi) do {                                       \
    double a[ROUNDS], b[ROUNDS], t;                                              \
    for (int i = 0; i < NB; ++i) X[i] = (T)(lo + (hi - lo) * ((double)i + 0.5) / NB); \
    for (int k = 0; k < ROUNDS; ++k) {                                           \
        TIME1(VL(name)(NB, X, Y), Y); a[k] = t;                                  \
        TIME1(libm_##name(NB, X, Y), Y); b[k] = t;                               \
    }                                                                            \
    qsort(a, ROUNDS, sizeof a[0], cmp); qsort(b, ROUNDS, sizeof b[0], cmp);      \
    printf("%-10s [%g, %g]  mcwarp %6.3f ns  libm %6.3f ns  libm/mcwarp %5.2f\n", #name, \
           (double)lo, (double)hi, a[ROUNDS / 2], b[ROUNDS / 2], b[ROUNDS / 2] / a[ROUNDS / 2]); \
} while (0)

#define BENCH2(name, T, Yv, X, Z) do {                                           \
    double a[ROUNDS], b[ROUNDS], t;                                              \
    for (int i = 0; i < NB; ++i) { double u = ((double)i + 0.5) / NB;            \
        Yv[i] = (T)(4 * u - 2); X[i] = (T)(((i * 7919) % NB) * (4.0 / NB) - 2); } \
    for (int k = 0; k < ROUNDS; ++k) {                                           \
        TIME1(VL(name)(NB, Yv, X, Z), Z); a[k] = t;                              \
        TIME1(libm_##name(NB, Yv, X, Z), Z); b[k] = t;                           \
    }                                                                            \
    qsort(a, ROUNDS, sizeof a[0], cmp); qsort(b, ROUNDS, sizeof b[0], cmp);      \
    printf("%-10s [-2, 2]^2    mcwarp %6.3f ns  libm %6.3f ns  libm/mcwarp %5.2f\n", #name, \
           a[ROUNDS / 2], b[ROUNDS / 2], b[ROUNDS / 2] / a[ROUNDS / 2]);         \
} while (0)

int main(void) {
#if defined(__AVX512F__)
    if (!__builtin_cpu_supports("avx512f")) { printf("vmath microbenchmark -mavx512f: skipped, no AVX-512F\n"); return 0; }
#elif defined(__AVX2__)
    if (!__builtin_cpu_supports("avx2")) { printf("vmath microbenchmark -mavx2: skipped, no AVX2\n"); return 0; }
#endif
    printf("vmath microbenchmark (%s): %d values in cache, median of %d rounds\n",
#if defined(__AVX512F__)
           "-mavx512f",
#elif defined(__AVX2__)
           "-mavx2",
#else
           "default ISA",
#endif
           NB, ROUNDS);
    BENCH1(exp_f32, float, xf, yf, -20.0, 20.0);
    BENCH1(expm1_f32, float, xf, yf, -2.0, 2.0);
    BENCH1(log_f32, float, xf, yf, 1e-3, 1e3);
    BENCH1(log1p_f32, float, xf, yf, -0.9, 10.0);
    BENCH2(atan2_f32, float, yf, xf, zf);
    BENCH1(exp_f64, double, xd, yd, -20.0, 20.0);
    BENCH1(expm1_f64, double, xd, yd, -2.0, 2.0);
    BENCH1(log_f64, double, xd, yd, 1e-3, 1e3);
    BENCH1(log1p_f64, double, xd, yd, -0.9, 10.0);
    BENCH2(atan2_f64, double, yd, xd, zd);
    return 0;
}
#endif /* VMATH_BENCH */
