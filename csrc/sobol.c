/* csrc/sobol.c -- batch generator of mcwarp/sobol.h: points skip .. skip + n - 1 of the
 * d-dimensional Sobol sequence, row-major (n, d), one body for both precisions.
 * MCW_ERR_SIZE if d > MCW_SOBOL_MAX_DIMS or an index would reach 2^32. */
#include "mcwarp/sobol.h"
#include "mcwarp/batch.h"

#define MCW__SOBOL_BATCH                                                                    \
    int MCW_FN_N(mcw_sobol)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble,  \
                            MCW_T *out) {                                                    \
        size_t i, j;                                                                        \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (d > MCW_SOBOL_MAX_DIMS || skip > 0xffffffffu || n > 0xffffffffu - skip + 1u)    \
            return MCW_ERR_SIZE;                                                            \
        for (j = 0; j < d; ++j) {                                                           \
            uint32_t dim_seed = mcw_sobol_dim_seed(seed, (unsigned)j);                      \
            for (i = 0; i < n; ++i) {                                                       \
                uint32_t x = mcw_sobol_u32((uint32_t)(skip + i), (unsigned)j);              \
                if (scramble) x = mcw_owen_scramble_u32(x, dim_seed);                        \
                out[i * d + j] = MCW_FN(mcw__unit_from_u32)(x);                             \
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
