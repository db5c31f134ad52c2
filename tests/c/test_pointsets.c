/* tests/c/test_pointsets.c -- the fast batch point sets (csrc/halton.c, sobol.c, pointsets.c)
 * against straightforward reference loops, bit for bit, at every instruction-set level this
 * CPU has (mcw_isa_set; the kernels' variants are in mcwarp/impl/points_isa.h).
 *
 * The references are the loops the batch functions had before they were made fast: one
 * scalar call per coordinate (mcw_halton_f64 / mcw_sobol_f64 of the headers), and one
 * generator call per draw for the stratified sets and the Latin hypercube (jitter in
 * output order, then Fisher-Yates with mcw_pcg32_bounded), whose generator must also end
 * in the same state.  Sizes straddle the chunk, segment and table sizes; skips include
 * indices near 2^32 (Sobol's end) and 2^64 (Halton wraps); both precisions, scrambled and
 * not.  Also: the multiply-high remainder of points_isa.h equals % for every base. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mcwarp/batch.h"
#include "mcwarp/halton.h"
#include "mcwarp/impl/points_isa.h"
#include "mcwarp/pcg32.h"
#include "mcwarp/pointsets.h"
#include "mcwarp/sobol.h"

#include "check.h"

#define NMAX 5000
#define DMAX 64
static double bd[NMAX * DMAX], rd[NMAX * DMAX];
static float bf[NMAX * DMAX], rf[NMAX * DMAX];

static const size_t NS[] = {1, 2, 3, 7, 15, 16, 17, 100, 127, 128, 129, 511, 512, 513, 1023, 1024, 1025, 2047, 2048, 2049, 4095, 4096, 4097};
static const size_t DS[] = {1, 2, 3, 8, 33, 64};
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* The reference generators, one body per precision (T, suffix). */
#define REFS(T, tag)                                                                        \
    static void ref_halton_##tag(size_t n, size_t d, uint64_t skip, uint32_t seed, int scr, \
                                 T *out) {                                                  \
        size_t i, j;                                                                        \
        for (i = 0; i < n; ++i)                                                             \
            for (j = 0; j < d; ++j)                                                         \
                out[i * d + j] = mcw_halton_##tag(skip + i, (unsigned)j, seed, scr);        \
    }                                                                                       \
    static void ref_sobol_##tag(size_t n, size_t d, uint64_t skip, uint32_t seed, int scr,  \
                                T *out) {                                                   \
        size_t i, j;                                                                        \
        for (i = 0; i < n; ++i)                                                             \
            for (j = 0; j < d; ++j)                                                         \
                out[i * d + j] = mcw_sobol_##tag((uint32_t)(skip + i), (unsigned)j, seed, scr); \
    }                                                                                       \
    static double ref_jitter_##tag(mcw_pcg32 *rng, int jitter) {                            \
        return jitter ? mcw_pcg32_next_f64(rng) : 0.5;                                      \
    }                                                                                       \
    static void ref_stratified_##tag(size_t n, mcw_pcg32 *rng, int jitter, T *out) {        \
        size_t i;                                                                           \
        for (i = 0; i < n; ++i) out[i] = mcw_stratified_1d_##tag(i, n, ref_jitter_##tag(rng, jitter)); \
    }                                                                                       \
    static void ref_jittered_##tag(size_t nx, size_t ny, mcw_pcg32 *rng, int jitter, T *out) { \
        size_t i;                                                                           \
        for (i = 0; i < nx * ny; ++i) {                                                     \
            double xi0 = ref_jitter_##tag(rng, jitter), xi1 = ref_jitter_##tag(rng, jitter); \
            mcw_vec2_##tag p = mcw_jittered_2d_##tag(i, nx, ny, xi0, xi1);                  \
            out[2 * i] = p.x;                                                               \
            out[2 * i + 1] = p.y;                                                           \
        }                                                                                   \
    }                                                                                       \
    static void ref_lhs_##tag(size_t n, size_t d, mcw_pcg32 *rng, int jitter, T *out) {     \
        size_t i, j;                                                                        \
        for (j = 0; j < d; ++j) {                                                           \
            for (i = 0; i < n; ++i)                                                         \
                out[i * d + j] = mcw_stratified_1d_##tag(i, n, ref_jitter_##tag(rng, jitter)); \
            for (i = n - 1; i > 0; --i) {                                                   \
                size_t k = mcw_pcg32_bounded(rng, (uint32_t)(i + 1));                       \
                T tmp = out[i * d + j];                                                     \
                out[i * d + j] = out[k * d + j];                                            \
                out[k * d + j] = tmp;                                                       \
            }                                                                               \
        }                                                                                   \
    }
REFS(float, f32)
REFS(double, f64)

static char what[200];

/* Each case's reference once, then the batch function at each level. */
static void qmc_cases(const int *levels, int nlevels) {
    static const uint64_t hskips[] = {0, 1, 12345, ((uint64_t)1 << 40) + 7,
                                      ~(uint64_t)0 - 3000, (uint64_t)1 << 63};
    static const uint64_t sskips[] = {0, 1, 12345, 0xffffffffu - 4100u};
    size_t a, b, c;
    int scr, lv;
    for (a = 0; a < COUNT(NS); ++a)
        for (b = 0; b < COUNT(DS); ++b)
            for (scr = 0; scr < 2; ++scr) {
                size_t n = NS[a], d = DS[b];
                uint32_t seed = (uint32_t)(977u * a + 31u * b + 7u);
                if (n * d > 600000) continue;
                for (c = 0; c < COUNT(hskips); ++c) {
                    uint64_t skip = hskips[c];
                    if (d > 8 && n > 600 && c != 0 && c != 4) continue; /* keep the run short */
                    sprintf(what, "halton n=%zu d=%zu skip=%llu scramble=%d", n, d,
                            (unsigned long long)skip, scr);
                    ref_halton_f64(n, d, skip, seed, scr, rd);
                    ref_halton_f32(n, d, skip, seed, scr, rf);
                    for (lv = 0; lv < nlevels; ++lv) {
                        mcw_isa_set(levels[lv]);
                        check(mcw_halton_f64_n(n, d, skip, seed, scr, bd) == MCW_OK &&
                                  !memcmp(bd, rd, n * d * sizeof(double)), what, mcw_isa_name(levels[lv]));
                        check(mcw_halton_f32_n(n, d, skip, seed, scr, bf) == MCW_OK &&
                                  !memcmp(bf, rf, n * d * sizeof(float)), what, mcw_isa_name(levels[lv]));
                    }
                }
                for (c = 0; c < COUNT(sskips); ++c) {
                    uint64_t skip = sskips[c];
                    if (skip + n > ((uint64_t)1 << 32)) continue;
                    sprintf(what, "sobol n=%zu d=%zu skip=%llu scramble=%d", n, d,
                            (unsigned long long)skip, scr);
                    ref_sobol_f64(n, d, skip, seed, scr, rd);
                    ref_sobol_f32(n, d, skip, seed, scr, rf);
                    for (lv = 0; lv < nlevels; ++lv) {
                        mcw_isa_set(levels[lv]);
                        check(mcw_sobol_f64_n(n, d, skip, seed, scr, bd) == MCW_OK &&
                                  !memcmp(bd, rd, n * d * sizeof(double)), what, mcw_isa_name(levels[lv]));
                        check(mcw_sobol_f32_n(n, d, skip, seed, scr, bf) == MCW_OK &&
                                  !memcmp(bf, rf, n * d * sizeof(float)), what, mcw_isa_name(levels[lv]));
                    }
                }
            }
    /* the last Sobol index, 2^32 - 1 */
    ref_sobol_f64(5, 3, 0xfffffffbu, 9u, 1, rd);
    for (lv = 0; lv < nlevels; ++lv) {
        mcw_isa_set(levels[lv]);
        check(mcw_sobol_f64_n(5, 3, 0xfffffffbu, 9u, 1, bd) == MCW_OK &&
                  !memcmp(bd, rd, 15 * sizeof(double)), "sobol up to index 2^32 - 1", mcw_isa_name(levels[lv]));
    }
}

static int same_state(const mcw_pcg32 *a, const mcw_pcg32 *b) {
    return a->state == b->state && a->inc == b->inc;
}

static void stratified_cases(const char *level) {
    size_t a, b;
    int jitter;
    for (a = 0; a < COUNT(NS); ++a)
        for (jitter = 0; jitter < 2; ++jitter) {
            size_t n = NS[a];
            mcw_pcg32 g1, g2;
            sprintf(what, "stratified_1d n=%zu jitter=%d (f64, f32)", n, jitter);
            mcw_pcg32_seed(&g1, n, 5u);
            g2 = g1;
            ref_stratified_f64(n, &g1, jitter, rd);
            check(mcw_stratified_1d_f64_n(n, &g2, jitter, bd) == MCW_OK &&
                      !memcmp(bd, rd, n * sizeof(double)) && same_state(&g1, &g2), what, level);
            ref_stratified_f32(n, &g1, jitter, rf);
            check(mcw_stratified_1d_f32_n(n, &g2, jitter, bf) == MCW_OK &&
                      !memcmp(bf, rf, n * sizeof(float)) && same_state(&g1, &g2), what, level);
            for (b = 0; b < COUNT(DS); ++b) {
                size_t d = DS[b];
                if (n * d > 200000) continue;
                sprintf(what, "latin_hypercube n=%zu d=%zu jitter=%d", n, d, jitter);
                ref_lhs_f64(n, d, &g1, jitter, rd);
                check(mcw_latin_hypercube_f64_n(n, d, &g2, jitter, bd) == MCW_OK &&
                          !memcmp(bd, rd, n * d * sizeof(double)) && same_state(&g1, &g2), what, level);
                ref_lhs_f32(n, d, &g1, jitter, rf);
                check(mcw_latin_hypercube_f32_n(n, d, &g2, jitter, bf) == MCW_OK &&
                          !memcmp(bf, rf, n * d * sizeof(float)) && same_state(&g1, &g2), what, level);
            }
        }
    {
        static const size_t grids[][2] = {{1, 1}, {1, 7}, {3, 5}, {64, 64}, {300, 7}, {257, 3}};
        for (a = 0; a < COUNT(grids); ++a)
            for (jitter = 0; jitter < 2; ++jitter) {
                size_t nx = grids[a][0], ny = grids[a][1];
                mcw_pcg32 g1, g2;
                mcw_pcg32_seed(&g1, 99u + a, 3u);
                g2 = g1;
                sprintf(what, "jittered_2d %zu x %zu jitter=%d", nx, ny, jitter);
                ref_jittered_f64(nx, ny, &g1, jitter, rd);
                check(mcw_jittered_2d_f64_n(nx, ny, &g2, jitter, bd) == MCW_OK &&
                          !memcmp(bd, rd, 2 * nx * ny * sizeof(double)) && same_state(&g1, &g2), what, level);
                ref_jittered_f32(nx, ny, &g1, jitter, rf);
                check(mcw_jittered_2d_f32_n(nx, ny, &g2, jitter, bf) == MCW_OK &&
                          !memcmp(bf, rf, 2 * nx * ny * sizeof(float)) && same_state(&g1, &g2), what, level);
            }
    }
}

/* x mod b by multiply-high equals x % b: every base, the ends of the range, the multiples
 * of b and their neighbours near 2^32, and a million hashed values. */
static void mod_cases(void) {
    unsigned dim;
    for (dim = 0; dim < MCW_HALTON_MAX_DIMS; ++dim) {
        uint32_t b = mcw_halton_base(dim), m, x, i, bad = 0;
        unsigned s;
        mcw__mod_magic(b, &m, &s);
        for (i = 0; i < 4096; ++i) {
            uint32_t top = 0xffffffffu - (0xffffffffu % b) - i * b; /* multiples of b */
            const uint32_t xs[6] = {i, 0xffffffffu - i, top, top - 1u, top + 1u, i * b};
            int k;
            for (k = 0; k < 6; ++k) bad += mcw__mod_u32(xs[k], b, m, s) != xs[k] % b;
        }
        for (i = 0, x = dim; i < 1000000 / (uint32_t)test_quick(); ++i) {
            x = mcw_hash_u32(x + i);
            bad += mcw__mod_u32(x, b, m, s) != x % b;
        }
        sprintf(what, "mod by multiply-high, base %u", b);
        check(bad == 0, what, "mod");
    }
}

int main(void) {
    int level, levels[MCW_ISA_COUNT], nlevels = 0;
    mod_cases();
    for (level = 0; level < MCW_ISA_COUNT; ++level) {
        if (!mcw_isa_supported(level)) {
            printf("point sets: level %s not on this CPU or build\n", mcw_isa_name(level));
            continue;
        }
        check(mcw_isa_set(level) == MCW_OK && mcw__points_isa() == level,
              "mcw_isa_set selects the point sets' level", mcw_isa_name(level));
        stratified_cases(mcw_isa_name(level));
        levels[nlevels++] = level;
    }
    qmc_cases(levels, nlevels);
    printf("point sets: %d levels compared\n", nlevels);
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
