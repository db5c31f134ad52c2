/* tests/c/test_erfc.c -- the vectorisable float32 erfc of impl/vmath.inl (mcw_erfc_f32).
 *
 * 1. Special values: erfc(+-0) = 1, erfc(+inf) = +0, erfc(-inf) = 2, NaN -> NaN, 0 far out.
 * 2. Dense sweep against double libm erfc (within 2^-52 relative of the exact value, far
 *    below a float ulp): every 13th float of [-10.2, 10.2] and every float of +-[0.5, 4]
 *    (where the polynomial and 2 - erfc(|x|) matter most) by default (`test_erfc --full`: every float of the range), the error in ulps of the
 *    result's binade (subnormals: of 2^-149), asserted <= 0.501 (the documented bound).
 * 3. The same bits from the scalar function (one out-of-line call per value) and from a
 *    loop the compiler vectorises, at the default ISA and with AVX2 / AVX-512 target
 *    attributes where the CPU has them.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "mcwarp/common.h"
#include "check.h"

#define BOUND 0.501

static float from32(uint32_t u) { float x; memcpy(&x, &u, 4); return x; }
static uint32_t bits32(float x) { uint32_t u; memcpy(&u, &x, 4); return u; }

/* Error of a float result against ref (a double), in ulps of ref's binade. */
static double ulp_err32(float got, double ref) {
    double a, ulp;
    int e;
    if (isnan(ref)) return isnan(got) ? 0.0 : 1e30;
    if (isnan(got) || isinf(got)) return 1e30;
    a = fabs(ref);
    if (a == 0.0) return got == 0.0f ? 0.0 : fabs((double)got) / 0x1p-149;
    (void)frexp(a, &e);
    ulp = ldexp(1.0, e - 1 - 23 < -149 ? -149 : e - 1 - 23);
    return fabs((double)got - ref) / ulp;
}

typedef struct { double max, arg; long long n; } worst_t;
static void note(worst_t *w, float x) {
    double err = ulp_err32(mcw_erfc_f32(x), erfc((double)x));
    ++w->n;
    if (err > w->max) { w->max = err; w->arg = (double)x; }
}

/* x from bits lo to hi (inclusive) of positive floats, both signs, every step-th. */
static void sweep(worst_t *w, uint32_t lo, uint32_t hi, uint32_t step) {
    uint32_t b;
    for (b = lo; b <= hi && b >= lo; b += step) {
        note(w, from32(b));
        note(w, -from32(b));
        if (hi - b < step) break;
    }
}

static int same32(float a, float b) { return bits32(a) == bits32(b) || (a != a && b != b); }

static void test_specials(void) {
    char what[160];
    static const struct { float x, want; } sp[] = {
        {0.0f, 1.0f}, {-0.0f, 1.0f}, {(float)INFINITY, 0.0f}, {-(float)INFINITY, 2.0f},
        {11.0f, 0.0f}, {1e30f, 0.0f}, {-11.0f, 2.0f}, {-1e30f, 2.0f}};
    size_t i;
    for (i = 0; i < sizeof sp / sizeof sp[0]; ++i) {
        float got = mcw_erfc_f32(sp[i].x);
        snprintf(what, sizeof what, "erfc(%g) = %.9g, want %.9g", (double)sp[i].x, (double)got,
                 (double)sp[i].want);
        check(same32(got, sp[i].want) && !signbit(got), what, "erfc specials");
    }
    check(isnan(mcw_erfc_f32((float)NAN)), "erfc(NaN) is NaN", "erfc specials");
    check(mcw_erfc_f32(10.0f) > 0.0f, "erfc(10) > 0 (a subnormal)", "erfc specials");
}

/* 3. Scalar against vectorised loops. */
#define N_LOOP 4096
static float lin[N_LOOP], lout[N_LOOP], lref[N_LOOP];
__attribute__((noinline)) static float one_erfc(float x) { return mcw_erfc_f32(x); }
static void loop_default(size_t n, const float *restrict x, float *restrict y) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_erfc_f32(x[i]);
}
__attribute__((target("avx2"))) static void loop_avx2(size_t n, const float *restrict x, float *restrict y) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_erfc_f32(x[i]);
}
__attribute__((target("avx512f,avx512vl,avx512dq,avx512bw"))) static void loop_avx512(
    size_t n, const float *restrict x, float *restrict y) {
    for (size_t i = 0; i < n; ++i) y[i] = mcw_erfc_f32(x[i]);
}
static void compare(const char *name) {
    size_t i, bad = 0;
    char what[160];
    for (i = 0; i < N_LOOP; ++i) bad += !same32(lout[i], lref[i]);
    snprintf(what, sizeof what, "%zu of %d values differ from the scalar function", bad, N_LOOP);
    check(bad == 0, what, name);
}
static void test_same_bits(void) {
    size_t i;
    uint64_t s = 0x9e3779b97f4a7c15u;
    for (i = 0; i < N_LOOP; ++i) {
        s = s * 6364136223846793005u + 1442695040888963407u;
        lin[i] = (float)((double)(s >> 11) * 0x1p-53 * 24.0 - 12.0);
    }
    lin[0] = 0.0f; lin[1] = -0.0f; lin[2] = (float)INFINITY; lin[3] = -(float)INFINITY;
    lin[4] = (float)NAN; lin[5] = 10.0f; lin[6] = 9.5f; lin[7] = -1e-30f;
    for (i = 0; i < N_LOOP; ++i) lref[i] = one_erfc(lin[i]);
    loop_default(N_LOOP, lin, lout);
    compare("erfc loop (default ISA)");
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2")) { loop_avx2(N_LOOP, lin, lout); compare("erfc loop (AVX2)"); }
    if (__builtin_cpu_supports("avx512f")) { loop_avx512(N_LOOP, lin, lout); compare("erfc loop (AVX-512)"); }
}

int main(int argc, char **argv) {
    worst_t w = {0.0, 0.0, 0};
    int full = argc > 1 && strcmp(argv[1], "--full") == 0;
    char what[160];
    uint32_t top = bits32(10.2f);
    test_specials();
    test_same_bits();
    sweep(&w, 0u, top, full ? 1u : 13u * (uint32_t)test_quick());
    if (!full) sweep(&w, bits32(0.5f), bits32(4.0f), (uint32_t)test_quick());
    printf("  erfc_f32  %lld points  max %.4f ulp at %.9g  bound %.3f\n", w.n, w.max, w.arg, BOUND);
    snprintf(what, sizeof what, "max error %.4f ulp <= %.3f", w.max, BOUND);
    check(w.max <= BOUND, what, "erfc_f32 sweep");
    printf("test_erfc: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
