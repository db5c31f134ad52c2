/* csrc/halton.c -- batch generator of mcwarp/halton.h: points skip .. skip + n - 1 of the
 * d-dimensional Halton sequence, row-major (n, d), one body for both precisions.
 * MCW_ERR_SIZE if d > MCW_HALTON_MAX_DIMS.
 *
 * The same bits as mcw_halton_value point by point (tests/c/test_pointsets.c and
 * tests/test_pointsets_reference.py compare them), computed faster:
 * - Rows in chunks of MCW__HCHUNK: every dimension of a chunk is computed into a buffer of
 *   its own (structure of arrays), then stored into the chunk's rows, which stay in cache.
 * - The low L digits of the index come from a table of b^L entries (b^L <= MCW__HTABLE),
 *   built once per chunk and dimension by the reference recurrence: for each residue r of
 *   the index mod b^L, the partial sum after L digits and, scrambled, the hash prefix
 *   after them.  The radical inverse is summed from the least significant digit of the
 *   index (weight 1/b) up, the order of mcw_halton_value, so the table's partial sum is
 *   the reference's partial sum, and the remaining digits are added in the same order.
 * - Consecutive indices with the same high part i div b^L (a segment: up to b^L points)
 *   share their high digits, so those are computed once per segment (one 64-bit division
 *   per digit per segment, not per point) and each step over the segment's points is a
 *   branch-free loop of 32-bit integer operations that the compiler vectorises: two
 *   hashes, x mod b by multiplication (Granlund & Montgomery), a conditional subtraction,
 *   and one multiply-add in double (the reference's `sum += digit * weight`, unfused).
 * - Unscrambled, the high digits add the same term digit * weight to every point of a
 *   segment, and only as many as the high part has digits (zero digits add +0.0, which
 *   changes no sum: the reference stops at the last nonzero digit).
 */
#include "mcwarp/halton.h"
#include "mcwarp/batch.h"
#include "mcwarp/impl/points_isa.h"

#define MCW__HCHUNK 4096 /* rows per chunk */
#define MCW__HTABLE 1024 /* entries of the largest low-digit table (>= the largest base) */

/* One dimension's constants and low-digit table. */
typedef struct {
    uint32_t base, magic, P; /* P = base^L, the table size */
    unsigned shift, L, K;    /* K: digits of a scrambled value */
    double w[64];            /* weight of digit k: (1/b)^(k+1) by repeated multiplication */
    uint32_t pref[MCW__HTABLE];
    double sum[MCW__HTABLE];
} mcw__hdim;

/* Constants of dimension dim, and its table for a chunk of `count` points (L is the
 * largest with b^L <= min(count, MCW__HTABLE), so a short chunk builds a small table). */
static void mcw__halton_setup(mcw__hdim *t, unsigned dim, uint32_t seed, int scramble,
                              size_t count) {
    const uint32_t b = mcw_halton_base(dim);
    const double inv_base = 1.0 / b;
    double weight = inv_base;
    size_t limit = count < MCW__HTABLE ? count : MCW__HTABLE;
    uint32_t size, hm[MCW__HTABLE / 2], l, dd, r;
    t->base = b;
    mcw__mod_magic(b, &t->magic, &t->shift);
    for (r = 0; r < 64; ++r) {
        t->w[r] = weight;
        weight *= inv_base;
    }
    t->K = 0; /* the reference's loop condition, weight * base > 2^-54 */
    while (t->K < 64 && t->w[t->K] * b > 0x1p-54) ++t->K;
    t->P = 1;
    t->L = 0;
    while ((size_t)t->P * b <= limit) {
        t->P *= b;
        ++t->L;
    }
    t->pref[0] = mcw_hash_combine_u32(mcw_hash_u32(seed), (uint32_t)dim);
    t->sum[0] = 0.0;
    /* level l -> l + 1: entry r + dd b^l extends entry r by digit dd (dd = 0 in place, last) */
    for (l = 0, size = 1; l < t->L; ++l, size *= b) {
        const double wl = t->w[l];
        uint32_t *pref = t->pref;
        double *sum = t->sum;
        if (scramble)
            for (r = 0; r < size; ++r) hm[r] = mcw__mod_u32(mcw_hash_u32(pref[r]), b, t->magic, t->shift);
        for (dd = b - 1; dd > 0; --dd) {
            uint32_t *restrict dp = pref + dd * size;
            double *restrict ds = sum + dd * size;
            for (r = 0; r < size; ++r) {
                uint32_t s = dd;
                if (scramble) {
                    s = dd + hm[r];
                    s = s >= b ? s - b : s;
                    dp[r] = mcw_hash_combine_u32(pref[r], dd);
                }
                ds[r] = sum[r] + (double)(int32_t)s * wl;
            }
        }
        for (r = 0; r < size; ++r) { /* dd = 0, in place */
            if (scramble) pref[r] = mcw_hash_combine_u32(pref[r], 0u);
            sum[r] += (double)(int32_t)(scramble ? hm[r] : 0u) * wl;
        }
    }
}

/* Coordinate `t` of the m consecutive points from index idx, in float64 (the value of
 * mcw_halton_value before its final clamp), into v; lane is scratch of MCW__HTABLE.
 * One body per instruction-set level (mcwarp/impl/points_isa.h). */
#define MCW__HALTON_FILL(isa, attr)                                                         \
    attr static void mcw__halton_fill_##isa(const mcw__hdim *t, uint64_t idx, size_t m,     \
                                            int scramble, double *restrict v,               \
                                            uint32_t *restrict lane) {                      \
        const uint32_t b = t->base, magic = t->magic;                                       \
        const unsigned shift = t->shift;                                                    \
        size_t r = 0;                                                                       \
        while (r < m) {                                                                     \
            uint64_t lo = idx % t->P, hi = idx / t->P;                                      \
            size_t len = (size_t)(t->P - lo), l;                                            \
            uint32_t hd[64];                                                                \
            unsigned k, nd = t->L;                                                          \
            double *restrict vs = v + r;                                                    \
            if (len > m - r) len = m - r;                                                   \
            /* a segment never wraps past index 2^64 - 1 */                                 \
            if (idx != 0 && (uint64_t)len > (uint64_t)0 - idx) len = (size_t)((uint64_t)0 - idx); \
            for (; hi != 0 && nd < 64; ++nd, hi /= b) hd[nd] = (uint32_t)(hi % b);          \
            for (l = 0; l < len; ++l) vs[l] = t->sum[lo + l];                               \
            if (scramble) {                                                                 \
                for (k = nd; k < t->K; ++k) hd[k] = 0;                                      \
                for (l = 0; l < len; ++l) lane[l] = t->pref[lo + l];                        \
                for (k = t->L; k < t->K; ++k) {                                             \
                    const uint32_t dig = hd[k];                                             \
                    const double wk = t->w[k];                                              \
                    for (l = 0; l < len; ++l) {                                             \
                        uint32_t p = lane[l];                                               \
                        uint32_t s = dig + mcw__mod_u32(mcw_hash_u32(p), b, magic, shift);  \
                        s = s >= b ? s - b : s;                                             \
                        lane[l] = mcw_hash_combine_u32(p, dig);                             \
                        vs[l] += (double)(int32_t)s * wk;                                   \
                    }                                                                       \
                }                                                                           \
            } else {                                                                        \
                for (k = t->L; k < nd; ++k) {                                               \
                    const double c = (double)hd[k] * t->w[k];                               \
                    for (l = 0; l < len; ++l) vs[l] += c;                                   \
                }                                                                           \
            }                                                                               \
            idx += len;                                                                     \
            r += len;                                                                       \
        }                                                                                   \
    }
MCW__POINTS_VARIANTS(MCW__HALTON_FILL)

#define MCW__HALTON_BATCH                                                                   \
    int MCW_FN_N(mcw_halton)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble, \
                             MCW_T *out) {                                                   \
        size_t i0, j, r;                                                                    \
        mcw__hdim t;                                                                        \
        double v[MCW__HCHUNK];                                                              \
        uint32_t lane[MCW__HTABLE];                                                         \
        const int isa = mcw__points_isa();                                                  \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (d > MCW_HALTON_MAX_DIMS || n > (size_t)-1 / d) return MCW_ERR_SIZE;             \
        for (i0 = 0; i0 < n; i0 += MCW__HCHUNK) {                                           \
            size_t m = n - i0 < MCW__HCHUNK ? n - i0 : MCW__HCHUNK;                         \
            MCW_T *o = out + i0 * d;                                                        \
            for (j = 0; j < d; ++j) {                                                       \
                mcw__halton_setup(&t, (unsigned)j, seed, scramble, m);                      \
                MCW__POINTS_PICK(mcw__halton_fill, isa)(&t, skip + i0, m, scramble, v, lane); \
                for (r = 0; r < m; ++r)                                                     \
                    o[r * d + j] = MCW_FN(mcw__clamp_open)(                                 \
                        (MCW_T)(v[r] < 1.0 ? v[r] : 0x1.fffffffffffffp-1));                 \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__HALTON_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__HALTON_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
