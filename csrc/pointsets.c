/* csrc/pointsets.c -- compiled generators of mcwarp/pointsets.h (stratified 1-D, jittered
 * 2-D, Latin hypercube), one body for both precisions.  The jitter is drawn in float64
 * from the caller's mcw_pcg32 (one draw per coordinate, in output order), so the float32
 * and float64 sets of one seed are the same points to rounding.  With jitter == 0 the
 * points are stratum centres and rng may be NULL (except for the Latin hypercube, whose
 * permutations are random).  The jitter is drawn a block at a time (mcw__pcg32_fill, the same
 * draws as one call each), the Fisher-Yates swap targets a batch at a time: the same bits as
 * the one-draw-at-a-time loops (tests/c/test_pointsets.c keeps those as the reference). */
#include "mcwarp/pointsets.h"
#include "mcwarp/batch.h"

/* Points per block: the jitter of a block is drawn first, into a buffer. */
#define MCW__PBLOCK 256
/* Fisher-Yates swaps per batch: their targets are drawn first (they depend on the
 * generator only), so the swaps' memory accesses are independent and overlap. */
#define MCW__PSWAPS 64

/* The next `count` outputs of rng, the values of `count` calls of mcw_pcg32_next_u32, and
 * rng advanced past them.  Four copies of the LCG run interleaved, each stepping four
 * states at a time (s_(t+4) = a^4 s_t + c (1 + a + a^2 + a^3) mod 2^64), so the
 * multiplies overlap instead of forming one chain. */
static void mcw__pcg32_fill(mcw_pcg32 *rng, size_t count, uint32_t *out) {
    const uint64_t a = MCW__PCG32_MULT, c = rng->inc, a2 = a * a;
    const uint64_t a4 = a2 * a2, c4 = c * (1u + a) * (1u + a2);
    uint64_t s0 = rng->state, s1 = s0 * a + c, s2 = s1 * a + c, s3 = s2 * a + c;
    size_t i = 0;
    for (; i + 4 <= count; i += 4) {
        /* the output of a state: mcw_pcg32_next_u32 of a copy (its step is dead code) */
        mcw_pcg32 g0 = {s0, 0}, g1 = {s1, 0}, g2 = {s2, 0}, g3 = {s3, 0};
        out[i] = mcw_pcg32_next_u32(&g0);
        out[i + 1] = mcw_pcg32_next_u32(&g1);
        out[i + 2] = mcw_pcg32_next_u32(&g2);
        out[i + 3] = mcw_pcg32_next_u32(&g3);
        s0 = s0 * a4 + c4;
        s1 = s1 * a4 + c4;
        s2 = s2 * a4 + c4;
        s3 = s3 * a4 + c4;
    }
    rng->state = s0;
    for (; i < count; ++i) out[i] = mcw_pcg32_next_u32(rng);
}

/* mcw_pcg32_next_f64 of the two draws hi, lo. */
static double mcw__f64_from_draws(uint32_t hi, uint32_t lo) {
    return (double)(((uint64_t)(hi >> 5u) << 26u) | (lo >> 6u)) * 0x1p-53;
}

/* mcw_pcg32_bounded, one division fewer: r >= bound implies r >= the threshold
 * (0 - bound) % bound, which is below bound. */
static uint32_t mcw__bounded(mcw_pcg32 *rng, uint32_t bound) {
    for (;;) {
        uint32_t r = mcw_pcg32_next_u32(rng);
        if (r >= bound || r >= (0u - bound) % bound) return r % bound;
    }
}

/* The jitter of m points (one float64 each, 0.5 without jitter) into xi. */
static void mcw__jitters(mcw_pcg32 *rng, int jitter, size_t m, double *xi) {
    uint32_t draws[2 * MCW__PBLOCK];
    size_t r0, r;
    if (!jitter) {
        for (r = 0; r < m; ++r) xi[r] = 0.5;
        return;
    }
    for (r0 = 0; r0 < m; r0 += MCW__PBLOCK) {
        size_t c = m - r0 < MCW__PBLOCK ? m - r0 : MCW__PBLOCK;
        mcw__pcg32_fill(rng, 2 * c, draws);
        for (r = 0; r < c; ++r) xi[r0 + r] = mcw__f64_from_draws(draws[2 * r], draws[2 * r + 1]);
    }
}

#define MCW__POINTSETS                                                                      \
    int MCW_FN_N(mcw_stratified_1d)(size_t n, mcw_pcg32 *rng, int jitter, MCW_T *out) {      \
        size_t i0, r;                                                                       \
        double xi[MCW__PBLOCK];                                                             \
        if (n == 0) return MCW_OK;                                                          \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        for (i0 = 0; i0 < n; i0 += MCW__PBLOCK) {                                           \
            size_t m = n - i0 < MCW__PBLOCK ? n - i0 : MCW__PBLOCK;                         \
            mcw__jitters(rng, jitter, m, xi);                                               \
            for (r = 0; r < m; ++r) out[i0 + r] = MCW_FN(mcw_stratified_1d)(i0 + r, n, xi[r]); \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_jittered_2d)(size_t nx, size_t ny, mcw_pcg32 *rng, int jitter,         \
                                  MCW_T *out) {                                             \
        size_t i0, r, n, col = 0, row = 0;                                                  \
        double xi[2 * MCW__PBLOCK];                                                         \
        if (nx == 0 || ny == 0) return MCW_OK;                                              \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        if (nx > (size_t)-1 / 2u / ny) return MCW_ERR_SIZE;                                 \
        n = nx * ny;                                                                        \
        for (i0 = 0; i0 < n; i0 += MCW__PBLOCK) { /* point i draws xi0 then xi1 */          \
            size_t m = n - i0 < MCW__PBLOCK ? n - i0 : MCW__PBLOCK;                         \
            mcw__jitters(rng, jitter, 2 * m, xi);                                           \
            for (r = 0; r < m; ++r) {                                                       \
                /* mcw_jittered_2d(i, ...) with col = i % nx, row = i / nx by counting */   \
                out[2 * (i0 + r)] = MCW_FN(mcw_stratified_1d)(col, nx, xi[2 * r]);          \
                out[2 * (i0 + r) + 1] = MCW_FN(mcw_stratified_1d)(row, ny, xi[2 * r + 1]);  \
                if (++col == nx) {                                                          \
                    col = 0;                                                                \
                    ++row;                                                                  \
                }                                                                           \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_latin_hypercube)(size_t n, size_t d, mcw_pcg32 *rng, int jitter,       \
                                      MCW_T *out) {                                         \
        size_t i, i0, j, r, c;                                                              \
        double xi[MCW__PBLOCK];                                                             \
        uint32_t k[MCW__PSWAPS];                                                            \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out || !rng) return MCW_ERR_NULL;                                              \
        if (n > 0xffffffffu || n > (size_t)-1 / d) return MCW_ERR_SIZE;                     \
        for (j = 0; j < d; ++j) {                                                           \
            /* stratum i holds one point; then a Fisher-Yates shuffle of the column */      \
            MCW_T *col = out + j;                                                           \
            for (i0 = 0; i0 < n; i0 += MCW__PBLOCK) {                                       \
                size_t m = n - i0 < MCW__PBLOCK ? n - i0 : MCW__PBLOCK;                     \
                mcw__jitters(rng, jitter, m, xi);                                           \
                for (r = 0; r < m; ++r)                                                     \
                    col[(i0 + r) * d] = MCW_FN(mcw_stratified_1d)(i0 + r, n, xi[r]);        \
            }                                                                               \
            for (i = n - 1; i > 0;) { /* swap i with k(i) in [0, i], for i = n - 1 .. 1 */  \
                size_t cnt = i < MCW__PSWAPS ? i : MCW__PSWAPS;                             \
                for (c = 0; c < cnt; ++c) k[c] = mcw__bounded(rng, (uint32_t)(i - c + 1));  \
                for (c = 0; c < cnt; ++c) {                                                 \
                    MCW_T *a = col + (i - c) * d, *b = col + (size_t)k[c] * d, tmp = *a;    \
                    *a = *b;                                                                \
                    *b = tmp;                                                               \
                }                                                                           \
                i -= cnt;                                                                   \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
