/* csrc/sobol.c -- batch generator of mcwarp/sobol.h: points skip .. skip + n - 1 of the
 * d-dimensional Sobol sequence, row-major (n, d), one body for both precisions.
 * MCW_ERR_SIZE if d > MCW_SOBOL_MAX_DIMS or an index would reach 2^32.  Rows in chunks, each
 * dimension of a chunk by the incremental recurrence below, then scrambled and stored: the
 * same bits as mcw_sobol point by point (tests/c/test_pointsets.c compares them). */
#include "mcwarp/sobol.h"
#include "mcwarp/batch.h"
#include "mcwarp/impl/points_isa.h"

/* Rows per chunk: each dimension of a chunk is computed into a buffer of its own
 * (structure of arrays, MCW__SCHUNK x d values on the stack), then the chunk's rows are
 * written one after the other. */
#define MCW__SCHUNK 128

/* Consecutive points incrementally: from index i to i + 1 the bits 0..t flip, where t
 * is the number of trailing ones of i, so x(i + 1) = x(i) ^ (V_0 ^ ... ^ V_t).  Bit
 * reversal is linear over xor, so the reversed points (the domain in which Owen
 * scrambling hashes, mcw_owen_scramble_u32) follow the same recurrence with reversed
 * direction numbers.  prefix[32] (after index 2^32 - 1, never used) is 0. */
static void mcw__sobol_prefix_xor(unsigned dim, int reversed, uint32_t prefix[33]) {
    const uint32_t *v = mcw__sobol_matrix(dim);
    uint32_t acc = 0;
    int k;
    for (k = 0; k < 32; ++k) prefix[k] = acc ^= reversed ? mcw_reverse_bits_u32(v[k]) : v[k];
    prefix[32] = 0;
}

static unsigned mcw__trailing_ones(uint32_t i) {
#if defined(__GNUC__) || defined(__clang__)
    return i == 0xffffffffu ? 32u : (unsigned)__builtin_ctz(~i);
#else
    unsigned t = 0;
    while (i & 1u) {
        i >>= 1;
        ++t;
    }
    return t;
#endif
}

/* mcw_reverse_bits_u32 in a form that vectorises without a byte shuffle: bits, pairs, then
 * the four nibbles of each 16-bit half in one step, then the halves (a rotation).  The
 * usual last two steps (bytes, halves) form a byte swap, which compilers turn into bswap,
 * and baseline x86-64 (SSE2) has no vector byte swap, so that loop would stay scalar (22 %
 * more instructions); with AVX2 the byte swap is one shuffle, so those levels keep it. */
static inline uint32_t mcw__reverse_bits_vec(uint32_t x) {
    x = ((x & 0xaaaaaaaau) >> 1) | ((x & 0x55555555u) << 1);
    x = ((x & 0xccccccccu) >> 2) | ((x & 0x33333333u) << 2);
    x = ((x & 0x000f000fu) << 12) | ((x & 0x00f000f0u) << 4) | ((x & 0x0f000f00u) >> 4) |
        ((x & 0xf000f000u) >> 12);
    return (x >> 16) | (x << 16);
}
#define MCW__SOBOL_REVERSE_portable mcw__reverse_bits_vec
#define MCW__SOBOL_REVERSE_avx2 mcw_reverse_bits_u32
#define MCW__SOBOL_REVERSE_avx512 mcw_reverse_bits_u32

/* The hash of Owen scrambling (mcw_owen_scramble_u32) on a bit-reversed value: reversing
 * its result completes the scramble. */
static inline uint32_t mcw__owen_hash(uint32_t x, uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

/* One dimension of m consecutive points as 32-bit fractions into x: *acc is the
 * (reversed, if scramble) value of the first and becomes that of the point after the
 * last; t[r] is the number of trailing ones of the index of point r; prefix is
 * mcw__sobol_prefix_xor's.  Then Owen-scrambled with dim_seed if scramble.  One body per
 * instruction-set level (mcwarp/impl/points_isa.h). */
#define MCW__SOBOL_FILL(isa, attr)                                                          \
    attr static void mcw__sobol_fill_##isa(size_t m, const unsigned char *t,                \
                                           const uint32_t *prefix, uint32_t *acc,           \
                                           int scramble, uint32_t dim_seed,                 \
                                           uint32_t *restrict x) {                          \
        uint32_t a = *acc;                                                                  \
        size_t r;                                                                           \
        for (r = 0; r < m; ++r) {                                                           \
            x[r] = a;                                                                       \
            a ^= prefix[t[r]];                                                              \
        }                                                                                   \
        *acc = a;                                                                           \
        if (scramble)                                                                       \
            for (r = 0; r < m; ++r) x[r] = MCW__SOBOL_REVERSE_##isa(mcw__owen_hash(x[r], dim_seed)); \
    }
MCW__POINTS_VARIANTS(MCW__SOBOL_FILL)

#define MCW__SOBOL_BATCH                                                                    \
    int MCW_FN_N(mcw_sobol)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble,  \
                            MCW_T *out) {                                                    \
        size_t i0, j, r;                                                                    \
        uint32_t prefix[MCW_SOBOL_MAX_DIMS][33], acc[MCW_SOBOL_MAX_DIMS];                   \
        uint32_t dim_seed[MCW_SOBOL_MAX_DIMS], x[MCW_SOBOL_MAX_DIMS * MCW__SCHUNK];         \
        unsigned char t[MCW__SCHUNK];                                                       \
        int isa;                                                                            \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (d > MCW_SOBOL_MAX_DIMS || skip > 0xffffffffu || n > 0xffffffffu - skip + 1u)    \
            return MCW_ERR_SIZE;                                                            \
        isa = mcw__points_isa();                                                            \
        for (j = 0; j < d; ++j) {                                                           \
            mcw__sobol_prefix_xor((unsigned)j, scramble, prefix[j]);                        \
            acc[j] = mcw_sobol_u32((uint32_t)skip, (unsigned)j);                            \
            if (scramble) acc[j] = mcw_reverse_bits_u32(acc[j]);                            \
            dim_seed[j] = mcw_sobol_dim_seed(seed, (unsigned)j);                            \
        }                                                                                   \
        for (i0 = 0; i0 < n; i0 += MCW__SCHUNK) {                                           \
            size_t m = n - i0 < MCW__SCHUNK ? n - i0 : MCW__SCHUNK;                         \
            uint32_t idx = (uint32_t)(skip + i0);                                           \
            MCW_T *o = out + i0 * d;                                                        \
            for (r = 0; r < m; ++r) t[r] = (unsigned char)mcw__trailing_ones(idx + (uint32_t)r); \
            for (j = 0; j < d; ++j)                                                         \
                MCW__POINTS_PICK(mcw__sobol_fill, isa)(m, t, prefix[j], &acc[j], scramble,  \
                                                       dim_seed[j], x + j * MCW__SCHUNK);   \
            for (r = 0; r < m; ++r)                                                         \
                for (j = 0; j < d; ++j)                                                     \
                    o[r * d + j] = MCW_FN(mcw__unit_from_u32)(x[j * MCW__SCHUNK + r]);      \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__SOBOL_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__SOBOL_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
