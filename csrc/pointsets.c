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
#include "mcwarp/impl/points_isa.h"

/* Points per block: the jitter of a block is drawn first, into a buffer. */
#define MCW__PBLOCK 512
/* Fisher-Yates swaps per batch: their targets are drawn first (they depend on the
 * generator only), so the swaps' memory accesses are independent and overlap. */
#define MCW__PSWAPS 64
/* Interleaved copies of the generator in mcw__jitter_fill. */
#define MCW__PCG_LANES 32

/* The float64 jitters of `blocks` x MCW__PCG_LANES / 2 points into xi, from the lanes
 * s[l] (lane l holds the state of draw t + l) stepped MCW__PCG_LANES draws at a time
 * (s <- a_L s + c_L): draw k is lane k mod L's, so the draws are those of one generator
 * called once per draw, in order, and independent lanes let the multiplies overlap and
 * vectorise.  Each jitter is mcw_pcg32_next_f64 of two consecutive draws hi, lo:
 * ((hi >> 5) 2^26 + (lo >> 6)) 2^-53, summed exactly in double (an integer < 2^53).
 * The output permutation is mcw_pcg32_next_u32's (XSH-RR).  One body per
 * instruction-set level (mcwarp/impl/points_isa.h). */
#define MCW__JITTER_FILL(isa, attr)                                                         \
    attr static void mcw__jitter_fill_##isa(uint64_t *restrict s, uint64_t a_l, uint64_t c_l, \
                                            size_t blocks, double *restrict xi) {           \
        size_t t;                                                                           \
        int l;                                                                              \
        for (t = 0; t < blocks; ++t) {                                                      \
            uint32_t draw[MCW__PCG_LANES];                                                  \
            for (l = 0; l < MCW__PCG_LANES; ++l) {                                          \
                uint64_t old = s[l];                                                        \
                uint32_t xs = (uint32_t)(((old >> 18u) ^ old) >> 27u);                      \
                uint32_t rot = (uint32_t)(old >> 59u);                                      \
                draw[l] = (xs >> rot) | (xs << ((0u - rot) & 31u));                         \
                s[l] = old * a_l + c_l;                                                     \
            }                                                                               \
            for (l = 0; l < MCW__PCG_LANES / 2; ++l)                                        \
                xi[MCW__PCG_LANES / 2 * t + l] =                                            \
                    ((double)(int32_t)(draw[2 * l] >> 5u) * 0x1p26 +                        \
                     (double)(int32_t)(draw[2 * l + 1] >> 6u)) * 0x1p-53;                   \
        }                                                                                   \
    }
MCW__POINTS_VARIANTS_DQ(MCW__JITTER_FILL)

/* ((double)(i0 + r) + xi[r]) / n for r < m, the value of mcw_stratified_1d before its
 * rounding to the working precision (i0 + m <= n < 2^53, so i0 + r is exact in double). */
#define MCW__STRATA(isa, attr)                                                              \
    attr static void mcw__strata_##isa(size_t i0, size_t m, size_t n, const double *restrict xi, \
                                       double *restrict v) {                                \
        const double base = (double)i0, dn = (double)n;                                     \
        size_t r;                                                                           \
        for (r = 0; r < m; ++r) v[r] = (base + (double)(int32_t)r + xi[r]) / dn;            \
    }
MCW__POINTS_VARIANTS_DQ(MCW__STRATA)

/* The jitter of m (<= MCW__PBLOCK) points, one float64 each (0.5 without jitter), into xi:
 * the values of m calls of mcw_pcg32_next_f64, rng advanced past them. */
static void mcw__jitters(mcw_pcg32 *rng, int jitter, size_t m, double *xi, int isa) {
    /* the portable level draws one at a time: baseline SSE2 (like NEON) has no 64-bit
     * vector multiply and no per-lane shifts, so there the lanes cost more than they save */
    size_t r, blocks = isa == MCW_ISA_PORTABLE ? 0 : m / (MCW__PCG_LANES / 2);
    if (!jitter) {
        for (r = 0; r < m; ++r) xi[r] = 0.5;
        return;
    }
    if (blocks) {
        uint64_t s[MCW__PCG_LANES], a_l = 1, c_l = 0;
        int l;
        for (l = 0; l < MCW__PCG_LANES; ++l) {
            s[l] = l ? s[l - 1] * MCW__PCG32_MULT + rng->inc : rng->state;
            c_l = c_l * MCW__PCG32_MULT + rng->inc; /* c (1 + a + ... + a^(L-1)) */
            a_l *= MCW__PCG32_MULT;                 /* a^L */
        }
        MCW__POINTS_PICK(mcw__jitter_fill, isa)(s, a_l, c_l, blocks, xi);
        rng->state = s[0];
    }
    for (r = blocks * (MCW__PCG_LANES / 2); r < m; ++r) xi[r] = mcw_pcg32_next_f64(rng);
}

/* mcw__strata, or for n >= 2^53 (where i0 + r may not be exact) the plain conversion. */
static void mcw__strata(size_t i0, size_t m, size_t n, const double *xi, double *v, int isa) {
    size_t r;
    if ((uint64_t)n < ((uint64_t)1 << 53)) {
        MCW__POINTS_PICK(mcw__strata, isa)(i0, m, n, xi, v);
        return;
    }
    for (r = 0; r < m; ++r) v[r] = ((double)(i0 + r) + xi[r]) / (double)n;
}

/* mcw_pcg32_bounded, one division fewer: r >= bound implies r >= the threshold
 * (0 - bound) % bound, which is below bound. */
static uint32_t mcw__bounded(mcw_pcg32 *rng, uint32_t bound) {
    for (;;) {
        uint32_t r = mcw_pcg32_next_u32(rng);
        if (r >= bound || r >= (0u - bound) % bound) return r % bound;
    }
}

#define MCW__POINTSETS                                                                      \
    int MCW_FN_N(mcw_stratified_1d)(size_t n, mcw_pcg32 *rng, int jitter, MCW_T *out) {     \
        size_t i0, r;                                                                       \
        double xi[MCW__PBLOCK], v[MCW__PBLOCK];                                             \
        int isa;                                                                            \
        if (n == 0) return MCW_OK;                                                          \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        isa = mcw__points_isa();                                                            \
        for (i0 = 0; i0 < n; i0 += MCW__PBLOCK) {                                           \
            size_t m = n - i0 < MCW__PBLOCK ? n - i0 : MCW__PBLOCK;                         \
            mcw__jitters(rng, jitter, m, xi, isa);                                          \
            mcw__strata(i0, m, n, xi, v, isa);                                              \
            for (r = 0; r < m; ++r) out[i0 + r] = MCW_FN(mcw__clamp_open)((MCW_T)v[r]);     \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_jittered_2d)(size_t nx, size_t ny, mcw_pcg32 *rng, int jitter,         \
                                  MCW_T *out) {                                             \
        size_t i0, r, n, col = 0, row = 0;                                                  \
        double xi[MCW__PBLOCK];                                                             \
        int isa;                                                                            \
        if (nx == 0 || ny == 0) return MCW_OK;                                              \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        if (nx > (size_t)-1 / 2u / ny) return MCW_ERR_SIZE;                                 \
        n = nx * ny;                                                                        \
        isa = mcw__points_isa();                                                            \
        for (i0 = 0; i0 < n; i0 += MCW__PBLOCK / 2) { /* point i draws xi0 then xi1 */      \
            size_t m = n - i0 < MCW__PBLOCK / 2 ? n - i0 : MCW__PBLOCK / 2;                 \
            mcw__jitters(rng, jitter, 2 * m, xi, isa);                                      \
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
        double xi[MCW__PBLOCK], v[MCW__PBLOCK];                                             \
        uint32_t k[MCW__PSWAPS];                                                            \
        int isa;                                                                            \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out || !rng) return MCW_ERR_NULL;                                              \
        if (n > 0xffffffffu || n > (size_t)-1 / d) return MCW_ERR_SIZE;                     \
        isa = mcw__points_isa();                                                            \
        for (j = 0; j < d; ++j) {                                                           \
            /* stratum i holds one point; then a Fisher-Yates shuffle of the column */      \
            MCW_T *col = out + j;                                                           \
            for (i0 = 0; i0 < n; i0 += MCW__PBLOCK) {                                       \
                size_t m = n - i0 < MCW__PBLOCK ? n - i0 : MCW__PBLOCK;                     \
                mcw__jitters(rng, jitter, m, xi, isa);                                      \
                mcw__strata(i0, m, n, xi, v, isa);                                          \
                for (r = 0; r < m; ++r)                                                     \
                    col[(i0 + r) * d] = MCW_FN(mcw__clamp_open)((MCW_T)v[r]);               \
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

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
#endif
