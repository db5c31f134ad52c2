/* tests/c/test_vmath.c -- the vectorisable exp, expm1, log, log1p and atan2 of
 * mcwarp/impl/vmath.inl against libm, and bit for bit against themselves.
 *
 * 1. Special values: C99 Annex F cases, each checked exactly (value, sign of zero, NaN).
 * 2. float32, dense: every float in the ranges of sweeps32() below (all floats of the
 *    central binades, every float of a few more, and every 61st/257th float of the whole
 *    line, NaNs and infinities included), against the double libm function rounded in the
 *    error measure (double libm is within 2^-52 relative: 2^-29 of a float ulp).
 *    `test_vmath --full` sweeps all 2^32 floats of each one-argument function instead
 *    (a few minutes a function here); `--n64 N` sets the float64 points per function.
 * 3. float64: 10^7 points per function (log-uniform over the whole range, random bit
 *    patterns, neighbourhoods of 0, 1, -1, of the reduction boundaries (multiples of ln2/2,
 *    powers of 2 times sqrt 2, the atan ranges) and of the overflow/underflow thresholds)
 *    against the x87 80-bit long double libm (expl, expm1l, logl, log1pl, atan2l).
 * 4. Bits: the same inputs give the same bits in a vectorised loop (-O3, default ISA), a
 *    scalar loop (one out-of-line call per value), a loop built at -O2 (vmath_loop.c,
 *    linked as vlo2_*), and loops compiled for AVX2 and AVX-512 (target attributes; a
 *    level the CPU lacks is skipped, and the skip printed).
 * The maximum errors are asserted against the bounds the doc comments state (BOUND_*).
 * Performance is not measured here (make bench-vmath).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mcwarp/common.h"
#include "check.h"

/* The bounds stated in vmath.inl, in ulps. */
#define BOUND32 0.501
#define BOUND_EXP64 0.54
#define BOUND_EXP64_SUB 0.76 /* exp's subnormal results, rounded twice */
#define BOUND_EXPM1_64 0.65
#define BOUND_LOG64 0.90
#define BOUND_LOG1P64 0.90
#define BOUND_ATAN2_64 1.60

/* ------------------------------------------------------------------------------------ */
/* The loops.  Each macro use is one line, which the vectorisation report names
 * (`make vecreport-vmath` checks that every line marked VMATH-LOOP is vectorised). */
#define TGT_AVX2 __attribute__((target("avx2")))
#define TGT_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw")))
#define LOOP1(pre, attr, fn, T) \
    attr static void pre##_##fn(size_t n, const T *restrict x, T *restrict y) { \
        for (size_t i = 0; i < n; ++i) y[i] = mcw_##fn(x[i]); }
#define LOOP2(pre, attr, fn, T) \
    attr static void pre##_##fn(size_t n, const T *restrict a, const T *restrict b, T *restrict y) { \
        for (size_t i = 0; i < n; ++i) y[i] = mcw_##fn(a[i], b[i]); }
/* The scalar path: one out-of-line call per value (a call in the loop keeps it scalar). */
#define SCALAR1(fn, T) \
    __attribute__((noinline)) static T one_##fn(T x) { return mcw_##fn(x); } \
    static void sca_##fn(size_t n, const T *x, T *y) { for (size_t i = 0; i < n; ++i) y[i] = one_##fn(x[i]); }
#define SCALAR2(fn, T) \
    __attribute__((noinline)) static T one_##fn(T a, T b) { return mcw_##fn(a, b); } \
    static void sca_##fn(size_t n, const T *a, const T *b, T *y) { \
        for (size_t i = 0; i < n; ++i) y[i] = one_##fn(a[i], b[i]); }

LOOP1(vec, , exp_f32, float)               /* VMATH-LOOP */
LOOP1(vec, , expm1_f32, float)             /* VMATH-LOOP */
LOOP1(vec, , log_f32, float)               /* VMATH-LOOP */
LOOP1(vec, , log1p_f32, float)             /* VMATH-LOOP */
LOOP2(vec, , atan2_f32, float)             /* VMATH-LOOP */
LOOP1(vec, , exp_f64, double)              /* VMATH-LOOP */
LOOP1(vec, , expm1_f64, double)            /* VMATH-LOOP */
LOOP1(vec, , log_f64, double)              /* VMATH-LOOP */
LOOP1(vec, , log1p_f64, double)            /* VMATH-LOOP */
LOOP2(vec, , atan2_f64, double)            /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, exp_f32, float)      /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, expm1_f32, float)    /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, log_f32, float)      /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, log1p_f32, float)    /* VMATH-LOOP */
LOOP2(avx2, TGT_AVX2, atan2_f32, float)    /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, exp_f64, double)     /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, expm1_f64, double)   /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, log_f64, double)     /* VMATH-LOOP */
LOOP1(avx2, TGT_AVX2, log1p_f64, double)   /* VMATH-LOOP */
LOOP2(avx2, TGT_AVX2, atan2_f64, double)   /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, exp_f32, float)    /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, expm1_f32, float)  /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, log_f32, float)    /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, log1p_f32, float)  /* VMATH-LOOP */
LOOP2(avx512, TGT_AVX512, atan2_f32, float)  /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, exp_f64, double)   /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, expm1_f64, double) /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, log_f64, double)   /* VMATH-LOOP */
LOOP1(avx512, TGT_AVX512, log1p_f64, double) /* VMATH-LOOP */
LOOP2(avx512, TGT_AVX512, atan2_f64, double) /* VMATH-LOOP */
SCALAR1(exp_f32, float)
SCALAR1(expm1_f32, float)
SCALAR1(log_f32, float)
SCALAR1(log1p_f32, float)
SCALAR2(atan2_f32, float)
SCALAR1(exp_f64, double)
SCALAR1(expm1_f64, double)
SCALAR1(log_f64, double)
SCALAR1(log1p_f64, double)
SCALAR2(atan2_f64, double)

/* The same loops built at -O2 (tests/c/vmath_loop.c, -DVL_PREFIX=vlo2_). */
void vlo2_exp_f32(size_t, const float *, float *);
void vlo2_expm1_f32(size_t, const float *, float *);
void vlo2_log_f32(size_t, const float *, float *);
void vlo2_log1p_f32(size_t, const float *, float *);
void vlo2_atan2_f32(size_t, const float *, const float *, float *);
void vlo2_exp_f64(size_t, const double *, double *);
void vlo2_expm1_f64(size_t, const double *, double *);
void vlo2_log_f64(size_t, const double *, double *);
void vlo2_log1p_f64(size_t, const double *, double *);
void vlo2_atan2_f64(size_t, const double *, const double *, double *);

typedef void (*loop1_f32)(size_t, const float *, float *);
typedef void (*loop2_f32)(size_t, const float *, const float *, float *);
typedef void (*loop1_f64)(size_t, const double *, double *);
typedef void (*loop2_f64)(size_t, const double *, const double *, double *);

/* ------------------------------------------------------------------------------------ */
/* Helpers: bits, a seeded generator, errors in ulps. */
static uint32_t bits32(float x) { uint32_t u; memcpy(&u, &x, 4); return u; }
static float from32(uint32_t u) { float x; memcpy(&x, &u, 4); return x; }
static uint64_t bits64(double x) { uint64_t u; memcpy(&u, &x, 8); return u; }
static double from64(uint64_t u) { double x; memcpy(&x, &u, 8); return x; }

static uint64_t rng_state = 0x9e3779b97f4a7c15u;
static uint64_t rnd64(void) { /* splitmix64 */
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}
static double rnd_unit(void) { return (double)(rnd64() >> 11) * 0x1p-53; }
/* 2^e with e uniform in [e0, e1] (log-uniform magnitude). */
static double rnd_logu(double e0, double e1) { return exp2(e0 + (e1 - e0) * rnd_unit()); }
static double rnd_sign(void) { return (rnd64() & 1) ? -1.0 : 1.0; }
/* c moved by a random number of ulps in [-k, k] (c finite, nonzero). */
static double rnd_near(double c, int k) {
    int64_t d = (int64_t)(rnd64() % (uint64_t)(2 * k + 1)) - k;
    double a = from64(bits64(fabs(c)) + (uint64_t)d);
    return copysign(a, c);
}

#define BIG_ERR 1e30 /* a class mismatch: NaN for a number, an infinity for a finite result */

/* Error of a float result against the exact value ref (a double), in ulps of ref's binade;
 * an infinite result counts as 2^128 (so that overflow to inf is right iff ref >= 2^128 -
 * 2^103). */
static double ulp_err32(float got, double ref) {
    double g = (double)got, a, ulp;
    int e;
    if (isnan(ref)) return isnan(got) ? 0.0 : BIG_ERR;
    if (isnan(got)) return BIG_ERR;
    if (isinf(ref)) return (isinf(got) && !signbit(got) == !signbit(ref)) ? 0.0 : BIG_ERR;
    if (ref == 0.0) return got == 0.0f ? 0.0 : BIG_ERR;
    if (isinf(got)) g = copysign(0x1p128, g);
    if (fabs(ref) > 0x1p128) ref = copysign(0x1p128, ref); /* beyond the float range: inf is right */
    a = fabs(ref);
    (void)frexp(a, &e); /* a in [2^(e-1), 2^e) */
    ulp = ldexp(1.0, e - 1 - 23 < -149 ? -149 : (e - 1 > 127 ? 104 : e - 1 - 23));
    return fabs(g - ref) / ulp;
}

/* The same for a double result against a long double ref (inf counts as 2^1024). */
static double ulp_err64(double got, long double ref) {
    long double g = (long double)got, a, ulp;
    int e;
    if (isnan(ref)) return isnan(got) ? 0.0 : BIG_ERR;
    if (isnan(got)) return BIG_ERR;
    if (isinf(ref)) return (isinf(got) && !signbit(got) == !signbit(ref)) ? 0.0 : BIG_ERR;
    if (ref == 0.0L) return got == 0.0 ? 0.0 : BIG_ERR;
    if (isinf(got)) g = copysignl(0x1p1024L, g);
    if (fabsl(ref) > 0x1p1024L) ref = copysignl(0x1p1024L, ref); /* beyond the double range */
    a = fabsl(ref);
    (void)frexpl(a, &e);
    ulp = ldexpl(1.0L, e - 1 - 52 < -1074 ? -1074 : (e - 1 > 1023 ? 971 : e - 1 - 52));
    return (double)(fabsl(g - ref) / ulp);
}

static double seconds(clock_t t0) { return (double)(clock() - t0) / CLOCKS_PER_SEC; }

/* A running maximum of the error with its argument(s). */
typedef struct { double max; double arg1, arg2; long long n; } worst_t;
static void report(const char *name, const worst_t *w, double bound, double secs, int two_args) {
    char what[200];
    if (two_args)
        printf("  %-11s %11lld points  max %.4f ulp at (%.17g, %.17g)  bound %.3f  (%.1f s)\n", name, w->n,
               w->max, w->arg1, w->arg2, bound, secs);
    else
        printf("  %-11s %11lld points  max %.4f ulp at %.17g  bound %.3f  (%.1f s)\n", name, w->n, w->max,
               w->arg1, bound, secs);
    snprintf(what, sizeof what, "max error %.4f ulp <= %.3f", w->max, bound);
    check(w->max <= bound, what, name);
}

/* ------------------------------------------------------------------------------------ */
/* 1. Special values. */
static int same64(double got, double want) { /* equal, with the sign of zero; NaN = NaN */
    if (isnan(want)) return isnan(got);
    return got == want && !signbit(got) == !signbit(want);
}
static int same32(float got, float want) {
    if (isnan(want)) return isnan(got);
    return got == want && !signbit(got) == !signbit(want);
}

static void test_specials(void) {
    const double inf = HUGE_VAL, nan = (double)NAN, pi = 3.14159265358979323846;
    const float inff = HUGE_VALF, nanf = NAN, pif = 3.14159265358979323846f;
    char what[160];
#define SP64(expr, want) do { double g_ = (expr); snprintf(what, sizeof what, "%s = %.17g (want %.17g)", #expr, g_, (double)(want)); check(same64(g_, (want)), what, "specials f64"); } while (0)
#define SP32(expr, want) do { float g_ = (expr); snprintf(what, sizeof what, "%s = %.9g (want %.9g)", #expr, (double)g_, (double)(want)); check(same32(g_, (want)), what, "specials f32"); } while (0)
    /* exp */
    SP64(mcw_exp_f64(-inf), 0.0); SP64(mcw_exp_f64(inf), inf); SP64(mcw_exp_f64(nan), nan);
    SP64(mcw_exp_f64(0.0), 1.0); SP64(mcw_exp_f64(-0.0), 1.0);
    SP64(mcw_exp_f64(710.0), inf); SP64(mcw_exp_f64(1e300), inf); SP64(mcw_exp_f64(-746.0), 0.0);
    SP64(mcw_exp_f64(-1e300), 0.0);
    SP64(mcw_exp_f64(-745.0), exp(-745.0)); /* the smallest subnormal, 2^-1074 */
    SP64(mcw_exp_f64(-740.0), exp(-740.0)); /* a subnormal result */
    SP64(mcw_exp_f64(709.782712893384), exp(709.782712893384)); /* just below DBL_MAX */
    SP32(mcw_exp_f32(-inff), 0.0f); SP32(mcw_exp_f32(inff), inff); SP32(mcw_exp_f32(nanf), nanf);
    SP32(mcw_exp_f32(0.0f), 1.0f); SP32(mcw_exp_f32(-0.0f), 1.0f);
    SP32(mcw_exp_f32(89.0f), inff); SP32(mcw_exp_f32(88.7228394f), inff); SP32(mcw_exp_f32(-104.0f), 0.0f);
    SP32(mcw_exp_f32(88.7228317f), expf(88.7228317f)); /* the largest finite result */
    SP32(mcw_exp_f32(-103.278931f), expf(-103.278931f)); /* the smallest subnormal */
    SP32(mcw_exp_f32(-90.0f), expf(-90.0f)); SP32(mcw_exp_f32(FLT_MAX), inff); SP32(mcw_exp_f32(-FLT_MAX), 0.0f);
    /* expm1 */
    SP64(mcw_expm1_f64(-inf), -1.0); SP64(mcw_expm1_f64(inf), inf); SP64(mcw_expm1_f64(nan), nan);
    SP64(mcw_expm1_f64(0.0), 0.0); SP64(mcw_expm1_f64(-0.0), -0.0);
    SP64(mcw_expm1_f64(0x1p-1074), 0x1p-1074); SP64(mcw_expm1_f64(-0x1p-1074), -0x1p-1074);
    SP64(mcw_expm1_f64(1e-300), 1e-300); SP64(mcw_expm1_f64(-1e-20), -1e-20);
    SP64(mcw_expm1_f64(-40.0), -1.0); SP64(mcw_expm1_f64(710.0), inf); SP64(mcw_expm1_f64(DBL_MAX), inf);
    SP64(mcw_expm1_f64(-DBL_MAX), -1.0);
    SP32(mcw_expm1_f32(-inff), -1.0f); SP32(mcw_expm1_f32(inff), inff); SP32(mcw_expm1_f32(nanf), nanf);
    SP32(mcw_expm1_f32(0.0f), 0.0f); SP32(mcw_expm1_f32(-0.0f), -0.0f);
    SP32(mcw_expm1_f32(0x1p-149f), 0x1p-149f); SP32(mcw_expm1_f32(-0x1p-149f), -0x1p-149f);
    SP32(mcw_expm1_f32(1e-10f), 1e-10f); SP32(mcw_expm1_f32(-20.0f), -1.0f); SP32(mcw_expm1_f32(89.0f), inff);
    SP32(mcw_expm1_f32(FLT_MAX), inff); SP32(mcw_expm1_f32(-FLT_MAX), -1.0f);
    /* log */
    SP64(mcw_log_f64(0.0), -inf); SP64(mcw_log_f64(-0.0), -inf); SP64(mcw_log_f64(-1.0), nan);
    SP64(mcw_log_f64(-inf), nan); SP64(mcw_log_f64(-0x1p-1074), nan); SP64(mcw_log_f64(inf), inf);
    SP64(mcw_log_f64(nan), nan); SP64(mcw_log_f64(1.0), 0.0);
    SP64(mcw_log_f64(0x1p-1074), log(0x1p-1074));
    SP64(mcw_log_f64(DBL_MAX), log(DBL_MAX)); SP64(mcw_log_f64(2.0), 0.69314718055994530942);
    SP32(mcw_log_f32(0.0f), -inff); SP32(mcw_log_f32(-0.0f), -inff); SP32(mcw_log_f32(-1.0f), nanf);
    SP32(mcw_log_f32(-inff), nanf); SP32(mcw_log_f32(-0x1p-149f), nanf); SP32(mcw_log_f32(inff), inff);
    SP32(mcw_log_f32(nanf), nanf); SP32(mcw_log_f32(1.0f), 0.0f);
    SP32(mcw_log_f32(0x1p-149f), logf(0x1p-149f)); SP32(mcw_log_f32(FLT_MAX), logf(FLT_MAX));
    /* log1p */
    SP64(mcw_log1p_f64(-1.0), -inf); SP64(mcw_log1p_f64(-1.5), nan); SP64(mcw_log1p_f64(-inf), nan);
    SP64(mcw_log1p_f64(inf), inf); SP64(mcw_log1p_f64(nan), nan); SP64(mcw_log1p_f64(0.0), 0.0);
    SP64(mcw_log1p_f64(-0.0), -0.0); SP64(mcw_log1p_f64(0x1p-1074), 0x1p-1074);
    SP64(mcw_log1p_f64(-0x1p-1074), -0x1p-1074); SP64(mcw_log1p_f64(1e-300), 1e-300);
    SP64(mcw_log1p_f64(-1e-20), -1e-20); SP64(mcw_log1p_f64(DBL_MAX), log(DBL_MAX));
    SP64(mcw_log1p_f64(-1.0 + 0x1p-53), log1p(-1.0 + 0x1p-53));
    SP32(mcw_log1p_f32(-1.0f), -inff); SP32(mcw_log1p_f32(-1.5f), nanf); SP32(mcw_log1p_f32(-inff), nanf);
    SP32(mcw_log1p_f32(inff), inff); SP32(mcw_log1p_f32(nanf), nanf); SP32(mcw_log1p_f32(0.0f), 0.0f);
    SP32(mcw_log1p_f32(-0.0f), -0.0f); SP32(mcw_log1p_f32(0x1p-149f), 0x1p-149f);
    SP32(mcw_log1p_f32(-0x1p-149f), -0x1p-149f); SP32(mcw_log1p_f32(FLT_MAX), logf(FLT_MAX));
    /* atan2: every case of C99 F.9.1.4 */
    SP64(mcw_atan2_f64(0.0, 0.0), 0.0); SP64(mcw_atan2_f64(-0.0, 0.0), -0.0);
    SP64(mcw_atan2_f64(0.0, -0.0), pi); SP64(mcw_atan2_f64(-0.0, -0.0), -pi);
    SP64(mcw_atan2_f64(0.0, -1.0), pi); SP64(mcw_atan2_f64(-0.0, -1.0), -pi);
    SP64(mcw_atan2_f64(0.0, 1.0), 0.0); SP64(mcw_atan2_f64(-0.0, 1.0), -0.0);
    SP64(mcw_atan2_f64(-1.0, 0.0), -pi / 2); SP64(mcw_atan2_f64(-1.0, -0.0), -pi / 2);
    SP64(mcw_atan2_f64(1.0, 0.0), pi / 2); SP64(mcw_atan2_f64(1.0, -0.0), pi / 2);
    SP64(mcw_atan2_f64(1.0, -inf), pi); SP64(mcw_atan2_f64(-1.0, -inf), -pi);
    SP64(mcw_atan2_f64(1.0, inf), 0.0); SP64(mcw_atan2_f64(-1.0, inf), -0.0);
    SP64(mcw_atan2_f64(DBL_MAX, -inf), pi); SP64(mcw_atan2_f64(-0x1p-1074, inf), -0.0);
    SP64(mcw_atan2_f64(inf, 1.0), pi / 2); SP64(mcw_atan2_f64(-inf, 1.0), -pi / 2);
    SP64(mcw_atan2_f64(inf, -DBL_MAX), pi / 2); SP64(mcw_atan2_f64(-inf, 0.0), -pi / 2);
    SP64(mcw_atan2_f64(inf, -inf), 3 * pi / 4); SP64(mcw_atan2_f64(-inf, -inf), -3 * pi / 4);
    SP64(mcw_atan2_f64(inf, inf), pi / 4); SP64(mcw_atan2_f64(-inf, inf), -pi / 4);
    SP64(mcw_atan2_f64(nan, 1.0), nan); SP64(mcw_atan2_f64(1.0, nan), nan); SP64(mcw_atan2_f64(nan, nan), nan);
    SP64(mcw_atan2_f64(nan, inf), nan); SP64(mcw_atan2_f64(inf, nan), nan);
    SP64(mcw_atan2_f64(1.0, 1.0), pi / 4); SP64(mcw_atan2_f64(DBL_MAX, DBL_MAX), pi / 4);
    SP64(mcw_atan2_f64(0x1p-1074, 0x1p-1074), pi / 4); SP64(mcw_atan2_f64(-1.0, -1.0), -3 * pi / 4);
    SP64(mcw_atan2_f64(0x1p-1074, DBL_MAX), 0.0); SP64(mcw_atan2_f64(DBL_MAX, 0x1p-1074), pi / 2);
    SP64(mcw_atan2_f64(0x1p-1074, 1.0), 0x1p-1074);
    SP32(mcw_atan2_f32(0.0f, 0.0f), 0.0f); SP32(mcw_atan2_f32(-0.0f, 0.0f), -0.0f);
    SP32(mcw_atan2_f32(0.0f, -0.0f), pif); SP32(mcw_atan2_f32(-0.0f, -0.0f), -pif);
    SP32(mcw_atan2_f32(0.0f, -1.0f), pif); SP32(mcw_atan2_f32(-0.0f, -1.0f), -pif);
    SP32(mcw_atan2_f32(0.0f, 1.0f), 0.0f); SP32(mcw_atan2_f32(-0.0f, 1.0f), -0.0f);
    SP32(mcw_atan2_f32(-1.0f, 0.0f), -pif / 2); SP32(mcw_atan2_f32(-1.0f, -0.0f), -pif / 2);
    SP32(mcw_atan2_f32(1.0f, 0.0f), pif / 2); SP32(mcw_atan2_f32(1.0f, -0.0f), pif / 2);
    SP32(mcw_atan2_f32(1.0f, -inff), pif); SP32(mcw_atan2_f32(-1.0f, -inff), -pif);
    SP32(mcw_atan2_f32(1.0f, inff), 0.0f); SP32(mcw_atan2_f32(-1.0f, inff), -0.0f);
    SP32(mcw_atan2_f32(inff, 1.0f), pif / 2); SP32(mcw_atan2_f32(-inff, 1.0f), -pif / 2);
    SP32(mcw_atan2_f32(inff, -inff), 3 * pif / 4); SP32(mcw_atan2_f32(-inff, -inff), -3 * pif / 4);
    SP32(mcw_atan2_f32(inff, inff), pif / 4); SP32(mcw_atan2_f32(-inff, inff), -pif / 4);
    SP32(mcw_atan2_f32(nanf, 1.0f), nanf); SP32(mcw_atan2_f32(1.0f, nanf), nanf);
    SP32(mcw_atan2_f32(0x1p-149f, 1.0f), 0x1p-149f); SP32(mcw_atan2_f32(FLT_MAX, 0x1p-149f), pif / 2);
#undef SP64
#undef SP32
    /* every pair of a grid of special arguments against libm (which follows Annex F) */
    {
        static const double sv[] = {0.0, -0.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, 1.0, -1.0, 2.5, -2.5,
                                    DBL_MAX, -DBL_MAX, HUGE_VAL, -HUGE_VAL, (double)NAN};
        size_t ns = sizeof sv / sizeof sv[0];
        int bad = 0;
        for (size_t i = 0; i < ns; ++i) {
            for (size_t j = 0; j < ns; ++j) {
                double g = mcw_atan2_f64(sv[i], sv[j]);
                double w = atan2(sv[i], sv[j]);
                float gf = mcw_atan2_f32((float)sv[i], (float)sv[j]);
                float wf = atan2f((float)sv[i], (float)sv[j]);
                if (!(isnan(w) ? isnan(g) : ulp_err64(g, (long double)w) <= 1.0 && !signbit(g) == !signbit(w))) {
                    printf("  atan2_f64(%g, %g) = %.17g, libm %.17g\n", sv[i], sv[j], g, w);
                    ++bad;
                }
                if (!(isnan(wf) ? isnan(gf) : ulp_err32(gf, (double)wf) <= 1.0 && !signbit(gf) == !signbit(wf))) {
                    printf("  atan2_f32(%g, %g) = %.9g, libm %.9g\n", sv[i], sv[j], (double)gf, (double)wf);
                    ++bad;
                }
            }
        }
        check(bad == 0, "atan2 on a 14 x 14 grid of special arguments agrees with libm", "specials atan2 grid");
    }
}

/* ------------------------------------------------------------------------------------ */
/* 2. float32 sweeps. */
#define CHUNK 65536
static float in32[CHUNK], in32b[CHUNK], out32[CHUNK];

typedef struct { uint32_t lo, hi, step; } brange; /* bit patterns lo..hi (inclusive), step */

static uint32_t fb(float x) { return bits32(x); } /* the bits of a positive float */

typedef struct {
    const char *name;
    loop1_f32 loop;
    double (*ref)(double);
} fn32;

static void flush32(const fn32 *f, size_t n, worst_t *w) {
    f->loop(n, in32, out32);
    for (size_t i = 0; i < n; ++i) {
        double e = ulp_err32(out32[i], f->ref((double)in32[i]));
        if (e > w->max) { w->max = e; w->arg1 = (double)in32[i]; }
    }
    w->n += (long long)n;
}

static void sweep32(const fn32 *f, const brange *r, size_t nr, int full) {
    worst_t w = {0.0, 0.0, 0.0, 0};
    clock_t t0 = clock();
    size_t n = 0;
    static const brange all = {0u, 0xffffffffu, 1u};
    if (full) { r = &all; nr = 1; }
    for (size_t k = 0; k < nr; ++k) {
        uint64_t b;
        for (b = r[k].lo; b <= r[k].hi; b += (uint64_t)r[k].step * (uint64_t)test_quick()) {
            in32[n++] = from32((uint32_t)b);
            if (n == CHUNK) { flush32(f, n, &w); n = 0; }
        }
    }
    if (n) flush32(f, n, &w);
    report(f->name, &w, BOUND32, seconds(t0), 0);
}

#define NEG 0x80000000u
static void sweeps32(int full) {
    const uint32_t top = 0xffffffffu;
    /* exp: every float with 2^-4 <= |x| <= 104 (below 2^-4 e^x is near 1, beyond 0 or inf) */
    const brange r_exp[] = {{fb(0x1p-4f), fb(104.0f), 1}, {NEG | fb(0x1p-4f), NEG | fb(104.0f), 1}, {0, top, 257}};
    const brange r_expm1[] = {{fb(0x1p-6f), fb(90.0f), 1}, {NEG | fb(0x1p-6f), NEG | fb(20.0f), 1}, {0, top, 257}};
    /* log: every float in [1/8, 8), every subnormal, every 61st positive float, and the line */
    const brange r_log[] = {{fb(0.125f), fb(8.0f), 1}, {1, fb(0x1p-126f), 1}, {0, fb(HUGE_VALF), 61}, {0, top, 257}};
    const brange r_log1p[] = {{fb(0x1p-6f), fb(16.0f), 1}, {NEG | fb(0x1p-6f), NEG | fb(1.0f), 1},
                              {0, fb(HUGE_VALF), 61}, {NEG, NEG | fb(1.0f), 61}, {0, top, 257}};
    const fn32 fexp = {"exp_f32", vec_exp_f32, exp}, fexpm1 = {"expm1_f32", vec_expm1_f32, expm1};
    const fn32 flog = {"log_f32", vec_log_f32, log}, flog1p = {"log1p_f32", vec_log1p_f32, log1p};
    printf("float32 against double libm%s:\n", full ? ", every float" : "");
    sweep32(&fexp, r_exp, sizeof r_exp / sizeof r_exp[0], full);
    sweep32(&fexpm1, r_expm1, sizeof r_expm1 / sizeof r_expm1[0], full);
    sweep32(&flog, r_log, sizeof r_log / sizeof r_log[0], full);
    sweep32(&flog1p, r_log1p, sizeof r_log1p / sizeof r_log1p[0], full);
}

static void flush_atan2_32(size_t n, worst_t *w) {
    vec_atan2_f32(n, in32, in32b, out32);
    for (size_t i = 0; i < n; ++i) {
        double e = ulp_err32(out32[i], atan2((double)in32[i], (double)in32b[i]));
        if (!(fabsf(out32[i]) <= 3.14159274f) && !isnan(out32[i])) e = BIG_ERR; /* in [-pi, pi] */
        if (e > w->max) { w->max = e; w->arg1 = (double)in32[i]; w->arg2 = (double)in32b[i]; }
    }
    w->n += (long long)n;
}

/* atan2: y = every float in [2^-12, 1] against x = +-1 and the swapped pairs (so every
 * reduction range and octant meets every t of those binades), then 2e7 random pairs. */
static void sweep_atan2_32(void) {
    worst_t w = {0.0, 0.0, 0.0, 0};
    clock_t t0 = clock();
    size_t n = 0;
    for (int line = 0; line < 4; ++line) {
        uint32_t step = (line == 0 ? 1 : 3) * (uint32_t)test_quick();
        for (uint32_t b = fb(0x1p-12f); b <= fb(1.0f); b += step) {
            float t = from32(b), one = (line & 1) ? -1.0f : 1.0f;
            in32[n] = line < 2 ? t : one;       /* y */
            in32b[n] = line < 2 ? one : t;      /* x */
            if (line == 3) in32b[n] = -t;
            if (++n == CHUNK) { flush_atan2_32(n, &w); n = 0; }
        }
    }
    for (long i = 0; i < 20000000L / test_quick(); ++i) {
        float a, b;
        uint64_t r = rnd64();
        switch (r % 4) {
        case 0: /* random bit patterns (any float, NaN and inf included) */
            a = from32((uint32_t)(r >> 32)); b = from32((uint32_t)rnd64());
            break;
        case 1: /* ratio log-uniform in 2^[-40, 40], magnitudes over the whole range */
            b = (float)(rnd_sign() * rnd_logu(-149, 127));
            a = (float)((double)b * rnd_sign() * rnd_logu(-40, 40));
            break;
        case 2: /* ratios near the range boundaries 7/16, 11/16 and 1 */
            b = (float)(rnd_sign() * rnd_logu(-100, 100));
            a = (float)((double)b * rnd_sign() * ((r >> 8) % 3 == 0 ? 0.4375 : (r >> 8) % 3 == 1 ? 0.6875 : 1.0) *
                        (1.0 + 1e-6 * (2 * rnd_unit() - 1)));
            if ((r >> 16) & 1) { float s = a; a = b; b = s; }
            break;
        default: /* uniform in the square [-1, 1]^2 */
            a = (float)(2 * rnd_unit() - 1); b = (float)(2 * rnd_unit() - 1);
            break;
        }
        in32[n] = a; in32b[n] = b;
        if (++n == CHUNK) { flush_atan2_32(n, &w); n = 0; }
    }
    if (n) flush_atan2_32(n, &w);
    report("atan2_f32", &w, BOUND32, seconds(t0), 1);
}

/* ------------------------------------------------------------------------------------ */
/* 3. float64 against long double. */
static long n64 = 10000000L; /* points per float64 function (--n64 N to change; / test_quick()) */
static double in64[CHUNK], in64b[CHUNK], out64[CHUNK];

static double sample_exp(int expm1) {
    uint64_t r = rnd64();
    static const double ln2 = 0.69314718055994530942;
    switch (r % 10) {
    case 0: return -750.0 + 1465.0 * rnd_unit();
    case 1: return rnd_sign() * rnd_logu(-1074, 10);
    case 2: return from64(rnd64()); /* any bit pattern */
    case 3: return rnd_near(((double)((int64_t)(rnd64() % 2100) - 1076) + 0.5) * ln2, 64); /* k boundaries */
    case 4: return rnd_near((double)((int64_t)(rnd64() % 2100) - 1076) * ln2 + 1e-300, 64);
    case 5: { /* overflow and underflow thresholds */
        static const double th[] = {709.782712893384, -708.3964185322641, -745.1332191019411, -744.4400719213812,
                                    -36.7368005696771, -37.42994775023705};
        return rnd_near(th[(r >> 8) % (expm1 ? 6 : 4)], 1 << 20);
    }
    case 6: return 2 * rnd_unit() - 1;
    case 7: return rnd_sign() * rnd_logu(-80, -20);
    case 8: return expm1 ? -60.0 + 80.0 * rnd_unit() : -20.0 + 40.0 * rnd_unit();
    default: return rnd_sign() * rnd_unit() * ln2 / 2 * 1.01;
    }
}

static double sample_log(void) {
    uint64_t r = rnd64();
    switch (r % 8) {
    case 0: return rnd_logu(-1074, 1024);
    case 1: return 1.0 + rnd_sign() * rnd_logu(-60, -1);
    case 2: { /* powers of two times sqrt(2) (the split point), and powers of two */
        double c = ldexp((r >> 8) & 1 ? 1.4142135623730951 : 1.0, (int)(rnd64() % 2098) - 1074);
        return rnd_near(c, 64);
    }
    case 3: return from64(rnd64());
    case 4: return 4 * rnd_unit();
    case 5: return from64(rnd64() >> 12); /* subnormal */
    case 6: return rnd_near(1.0, 1 << 12);
    default: return rnd_logu(-3, 3);
    }
}

static double sample_log1p(void) {
    uint64_t r = rnd64();
    switch (r % 9) {
    case 0: return -1.0 + rnd_logu(-53, 0);
    case 1: return rnd_sign() * rnd_logu(-1074, -0.0001);
    case 2: return rnd_logu(-1074, 1024);
    case 3: { /* 1 + x at the split points 2^j sqrt(2), 2^j sqrt(1/2) */
        double c = ldexp((r >> 8) & 1 ? 1.4142135623730951 : 0.7071067811865476, (int)(rnd64() % 80) - 10) - 1.0;
        return rnd_near(c, 64);
    }
    case 4: return -1.0 + 5.0 * rnd_unit();
    case 5: return from64(rnd64());
    case 6: return 2 * rnd_unit() - 1;
    case 7: return rnd_sign() * rnd_logu(-60, -1);
    default: return rnd_logu(-1, 60);
    }
}

static void sample_atan2(double *y, double *x) {
    uint64_t r = rnd64();
    double a, b;
    switch (r % 7) {
    case 0: a = from64(rnd64()); b = from64(rnd64()); break;
    case 1:
        b = rnd_sign() * rnd_logu(-1074, 1023);
        a = b * rnd_sign() * rnd_logu(-60, 60);
        break;
    case 2: {
        static const double c[] = {0.4375, 0.6875, 1.0};
        b = rnd_sign() * rnd_logu(-300, 300);
        a = b * rnd_sign() * c[(r >> 8) % 3] * (1.0 + 1e-9 * (2 * rnd_unit() - 1));
        break;
    }
    case 3: a = 2 * rnd_unit() - 1; b = 2 * rnd_unit() - 1; break;
    case 4: a = rnd_sign() * from64(rnd64() >> 10); b = rnd_sign() * from64(rnd64() >> 10); break; /* tiny */
    case 5: a = rnd_sign() * DBL_MAX * rnd_unit(); b = rnd_sign() * DBL_MAX * rnd_unit(); break;  /* huge */
    default:
        b = rnd_sign() * rnd_logu(-1074, 1023);
        a = b * rnd_sign() * rnd_logu(-1100, 1100);
        break;
    }
    if ((r >> 20) & 1) { double s = a; a = b; b = s; }
    *y = a;
    *x = b;
}

typedef struct {
    const char *name;
    loop1_f64 loop;
    long double (*ref)(long double);
    double bound;
    int kind; /* 0 exp, 1 expm1, 2 log, 3 log1p */
} fn64;

/* w: the error of normal results (and of all results but exp's); ws: exp's subnormal results */
static void flush64(const fn64 *f, size_t n, worst_t *w, worst_t *ws) {
    f->loop(n, in64, out64);
    for (size_t i = 0; i < n; ++i) {
        long double ref = f->ref((long double)in64[i]);
        double e = ulp_err64(out64[i], ref);
        worst_t *t = f->kind == 0 && fabsl(ref) < 0x1p-1022L ? ws : w;
        if (e > t->max) { t->max = e; t->arg1 = in64[i]; }
        ++t->n;
    }
}

static void test64(const fn64 *f) {
    worst_t w = {0.0, 0.0, 0.0, 0}, ws = {0.0, 0.0, 0.0, 0};
    clock_t t0 = clock();
    size_t n = 0;
    for (long i = 0; i < n64; ++i) {
        in64[n++] = f->kind <= 1 ? sample_exp(f->kind) : f->kind == 2 ? sample_log() : sample_log1p();
        if (n == CHUNK) { flush64(f, n, &w, &ws); n = 0; }
    }
    if (n) flush64(f, n, &w, &ws);
    report(f->name, &w, f->bound, seconds(t0), 0);
    if (f->kind == 0) report("exp_f64 sub", &ws, BOUND_EXP64_SUB, 0.0, 0);
}

static void test_atan2_64(void) {
    worst_t w = {0.0, 0.0, 0.0, 0};
    clock_t t0 = clock();
    size_t n = 0;
    for (long i = 0; i < n64; ++i) {
        sample_atan2(&in64[n], &in64b[n]);
        if (++n == CHUNK || i == n64 - 1) {
            vec_atan2_f64(n, in64, in64b, out64);
            for (size_t k = 0; k < n; ++k) {
                double e = ulp_err64(out64[k], atan2l((long double)in64[k], (long double)in64b[k]));
                if (!(fabs(out64[k]) <= 3.14159265358979323846) && !isnan(out64[k])) e = BIG_ERR;
                if (e > w.max) { w.max = e; w.arg1 = in64[k]; w.arg2 = in64b[k]; }
            }
            w.n += (long long)n;
            n = 0;
        }
    }
    report("atan2_f64", &w, BOUND_ATAN2_64, seconds(t0), 1);
}

static long double ref_expl(long double x) { return expl(x); }
static long double ref_expm1l(long double x) { return expm1l(x); }
static long double ref_logl(long double x) { return logl(x); }
static long double ref_log1pl(long double x) { return log1pl(x); }

static void tests64(void) {
    const fn64 fs[] = {{"exp_f64", vec_exp_f64, ref_expl, BOUND_EXP64, 0},
                       {"expm1_f64", vec_expm1_f64, ref_expm1l, BOUND_EXPM1_64, 1},
                       {"log_f64", vec_log_f64, ref_logl, BOUND_LOG64, 2},
                       {"log1p_f64", vec_log1p_f64, ref_log1pl, BOUND_LOG1P64, 3}};
    printf("float64 against long double libm:\n");
    for (size_t i = 0; i < sizeof fs / sizeof fs[0]; ++i) test64(&fs[i]);
    test_atan2_64();
}

/* ------------------------------------------------------------------------------------ */
/* 4. The same bits on every path. */
#define NBITS 262144
static size_t nbits = NBITS; /* the inputs compared (/ test_quick()) */
static float b32x[NBITS], b32y[NBITS], b32r[NBITS], b32o[NBITS];
static double b64x[NBITS], b64y[NBITS], b64r[NBITS], b64o[NBITS];

static int have_avx2(void) { return __builtin_cpu_supports("avx2"); }
static int have_avx512(void) {
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
}

static void same_bits32(const char *name, const char *path, size_t n) {
    char what[160];
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < n; ++i)
        if (bits32(b32r[i]) != bits32(b32o[i])) { if (!bad++) first = i; }
    snprintf(what, sizeof what, "%s: %zu of %zu differ from the vectorised -O3 loop (first at %.9g, %.9g)", path,
             bad, n, (double)b32x[first], (double)b32y[first]);
    check(bad == 0, what, name);
}
static void same_bits64(const char *name, const char *path, size_t n) {
    char what[160];
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < n; ++i)
        if (bits64(b64r[i]) != bits64(b64o[i])) { if (!bad++) first = i; }
    snprintf(what, sizeof what, "%s: %zu of %zu differ from the vectorised -O3 loop (first at %.17g, %.17g)", path,
             bad, n, b64x[first], b64y[first]);
    check(bad == 0, what, name);
}

#define BITS1_32(fn) do { vec_##fn(nbits, b32x, b32r); \
    sca_##fn(nbits, b32x, b32o); same_bits32(#fn, "scalar", nbits); \
    vlo2_##fn(nbits, b32x, b32o); same_bits32(#fn, "-O2", nbits); \
    if (a2) { avx2_##fn(nbits, b32x, b32o); same_bits32(#fn, "avx2", nbits); } \
    if (a5) { avx512_##fn(nbits, b32x, b32o); same_bits32(#fn, "avx512", nbits); } } while (0)
#define BITS2_32(fn) do { vec_##fn(nbits, b32x, b32y, b32r); \
    sca_##fn(nbits, b32x, b32y, b32o); same_bits32(#fn, "scalar", nbits); \
    vlo2_##fn(nbits, b32x, b32y, b32o); same_bits32(#fn, "-O2", nbits); \
    if (a2) { avx2_##fn(nbits, b32x, b32y, b32o); same_bits32(#fn, "avx2", nbits); } \
    if (a5) { avx512_##fn(nbits, b32x, b32y, b32o); same_bits32(#fn, "avx512", nbits); } } while (0)
#define BITS1_64(fn) do { vec_##fn(nbits, b64x, b64r); \
    sca_##fn(nbits, b64x, b64o); same_bits64(#fn, "scalar", nbits); \
    vlo2_##fn(nbits, b64x, b64o); same_bits64(#fn, "-O2", nbits); \
    if (a2) { avx2_##fn(nbits, b64x, b64o); same_bits64(#fn, "avx2", nbits); } \
    if (a5) { avx512_##fn(nbits, b64x, b64o); same_bits64(#fn, "avx512", nbits); } } while (0)
#define BITS2_64(fn) do { vec_##fn(nbits, b64x, b64y, b64r); \
    sca_##fn(nbits, b64x, b64y, b64o); same_bits64(#fn, "scalar", nbits); \
    vlo2_##fn(nbits, b64x, b64y, b64o); same_bits64(#fn, "-O2", nbits); \
    if (a2) { avx2_##fn(nbits, b64x, b64y, b64o); same_bits64(#fn, "avx2", nbits); } \
    if (a5) { avx512_##fn(nbits, b64x, b64y, b64o); same_bits64(#fn, "avx512", nbits); } } while (0)

static void test_bits(void) {
    int a2 = have_avx2(), a5 = have_avx512();
    size_t i;
    printf("bits: vectorised -O3 vs scalar, -O2, avx2%s, avx512%s; %zu inputs per function\n",
           a2 ? "" : " (skipped: this CPU has no AVX2)", a5 ? "" : " (skipped: this CPU has no AVX-512)", nbits);
    /* float32: a quarter random bit patterns, the rest values of each domain */
    for (i = 0; i < nbits; ++i) {
        uint64_t r = rnd64();
        b32x[i] = (i & 3) == 0 ? from32((uint32_t)r) : (float)(rnd_sign() * rnd_logu(-150, 8));
        b32y[i] = (i & 3) == 0 ? from32((uint32_t)(r >> 32)) : (float)(rnd_sign() * rnd_logu(-150, 8));
    }
    BITS1_32(exp_f32);
    BITS1_32(expm1_f32);
    BITS1_32(log_f32);
    BITS1_32(log1p_f32);
    BITS2_32(atan2_f32);
    for (i = 0; i < nbits; ++i) b64x[i] = sample_exp(1);
    BITS1_64(exp_f64);
    BITS1_64(expm1_f64);
    for (i = 0; i < nbits; ++i) b64x[i] = sample_log();
    BITS1_64(log_f64);
    for (i = 0; i < nbits; ++i) b64x[i] = sample_log1p();
    BITS1_64(log1p_f64);
    for (i = 0; i < nbits; ++i) sample_atan2(&b64x[i], &b64y[i]);
    BITS2_64(atan2_f64);
}

/* The float32 working-precision forms (double in, double out, no final rounding; used by
 * the Phong bodies): relative error against long double below 2^-32, on random arguments
 * of the ranges their comments state (log1p_w: a = -t and a = c - 1 for floats t in
 * [0, 1), c in (0, 1]; expm1_w: y in [-708, 0]; exp_w: y in [-104, 0], and 0 below). */
static void test_working32(void) {
    double worst[3] = {0, 0, 0};
    char what[160];
    for (long i = 0; i < 2000000L / test_quick(); ++i) {
        float t = (float)rnd_logu(-149.0, 0.0), c = (float)rnd_logu(-149.0, 0.0);
        double a = (i & 1) ? -(double)(t < 1.0f ? t : 0.5f) : (double)(c <= 1.0f ? c : 1.0f) - 1.0;
        double y1 = -rnd_logu(-60.0, log2(708.0)), y2 = -rnd_logu(-60.0, log2(104.0));
        long double r0 = log1pl((long double)a), r1 = expm1l((long double)y1), r2 = expl((long double)y2);
        double e0 = a == 0.0 ? 0.0 : (double)fabsl(((long double)mcw__vm_log1p_w_f32(a) - r0) / r0);
        double e1 = (double)fabsl(((long double)mcw__vm_expm1_w_f32(y1) - r1) / r1);
        double e2 = (double)fabsl(((long double)mcw__vm_exp_w_f32(y2) - r2) / r2);
        if (e0 > worst[0]) worst[0] = e0;
        if (e1 > worst[1]) worst[1] = e1;
        if (e2 > worst[2]) worst[2] = e2;
    }
    printf("  working f32: log1p_w %.3g, expm1_w %.3g, exp_w %.3g (x 2^-32, relative)\n",
           worst[0] * 0x1p32, worst[1] * 0x1p32, worst[2] * 0x1p32);
    snprintf(what, sizeof what, "max relative errors %.3g %.3g %.3g > 2^-32", worst[0], worst[1], worst[2]);
    check(worst[0] < 0x1p-32 && worst[1] < 0x1p-32 && worst[2] < 0x1p-32, what, "working f32");
    check(mcw__vm_exp_w_f32(-104.5) == 0.0 && mcw__vm_expm1_w_f32(-708.0) == -1.0 &&
          mcw__vm_log1p_w_f32(0.0) == 0.0 && isnan(mcw__vm_log1p_w_f32((double)NAN)) &&
          isnan(mcw__vm_expm1_w_f32((double)NAN)) && isnan(mcw__vm_exp_w_f32((double)NAN)),
          "edges: exp_w(-104.5) = 0, expm1_w(-708) = -1, log1p_w(0) = 0, NaN -> NaN", "working f32");
}

int main(int argc, char **argv) {
    int full = 0;
    n64 /= test_quick();
    nbits /= (size_t)test_quick();
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--full") == 0) full = 1;
        if (strcmp(argv[i], "--n64") == 0 && i + 1 < argc) n64 = atol(argv[++i]);
    }
    clock_t t0 = clock();
    test_specials();
    test_bits();
    sweeps32(full);
    sweep_atan2_32();
    test_working32();
    if (long_double_is_wide())
        tests64();
    else
        printf("float64 against long double skipped: long double is not wider than double here (valgrind)\n");
    printf("test_vmath: %d passed, %d failed (%.1f s)\n", passed, failed, seconds(t0));
    return failed != 0;
}
