/* csrc/sobol.c -- batch generator of mcwarp/sobol.h: points skip .. skip + n - 1 of the
 * d-dimensional Sobol sequence, row-major (n, d), one body for both precisions.
 * MCW_ERR_SIZE if d > MCW_SOBOL_MAX_DIMS or an index would reach 2^32. */
#include "mcwarp/sobol.h"
#include "mcwarp/batch.h"

/* Consecutive points incrementally: from index i to i + 1 the bits 0..t flip, where t
 * is the number of trailing ones of i, so x(i + 1) = x(i) ^ (V_0 ^ ... ^ V_t). */
static void mcw__sobol_prefix_xor(unsigned dim, uint32_t prefix[32]) {
    const uint32_t *v = mcw__sobol_matrix(dim);
    uint32_t acc = 0;
    int k;
    for (k = 0; k < 32; ++k) prefix[k] = acc ^= v[k];
}

static unsigned mcw__trailing_ones(uint32_t i) {
    unsigned t = 0;
    while (i & 1u) {
        i >>= 1;
        ++t;
    }
    return t;
}

#define MCW__SOBOL_BATCH                                                                    \
    int MCW_FN_N(mcw_sobol)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble,  \
                            MCW_T *out) {                                                    \
        size_t i, j;                                                                        \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (d > MCW_SOBOL_MAX_DIMS || skip > 0xffffffffu || n > 0xffffffffu - skip + 1u)    \
            return MCW_ERR_SIZE;                                                            \
        for (j = 0; j < d; ++j) {                                                           \
            uint32_t prefix[32];                                                            \
            uint32_t dim_seed = mcw_sobol_dim_seed(seed, (unsigned)j);                      \
            uint32_t index = (uint32_t)skip;                                                \
            uint32_t x = mcw_sobol_u32(index, (unsigned)j);                                 \
            mcw__sobol_prefix_xor((unsigned)j, prefix);                                     \
            for (i = 0; i < n; ++i, ++index) {                                              \
                out[i * d + j] = MCW_FN(mcw__unit_from_u32)(                                \
                    scramble ? mcw_owen_scramble_u32(x, dim_seed) : x);                     \
                if (i + 1 < n) x ^= prefix[mcw__trailing_ones(index)];                      \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__SOBOL_BATCH
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__SOBOL_BATCH
#include "mcwarp/impl/prec_end.h"
