/* csrc/halton.c -- batch generator of mcwarp/halton.h: points skip .. skip + n - 1 of the
 * d-dimensional Halton sequence, row-major (n, d), one body for both precisions.
 * MCW_ERR_SIZE if d > MCW_HALTON_MAX_DIMS. */
#include "mcwarp/halton.h"
#include "mcwarp/batch.h"

#define MCW__HALTON_BATCH                                                                   \
    int MCW_FN_N(mcw_halton)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble, \
                             MCW_T *out) {                                                   \
        size_t i, j;                                                                        \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (d > MCW_HALTON_MAX_DIMS || n > (size_t)-1 / d) return MCW_ERR_SIZE;             \
        for (i = 0; i < n; ++i)                                                             \
            for (j = 0; j < d; ++j)                                                         \
                out[i * d + j] = MCW_FN(mcw_halton)(skip + i, (unsigned)j, seed, scramble); \
        return MCW_OK;                                                                      \
    }

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__HALTON_BATCH
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__HALTON_BATCH
#include "mcwarp/impl/prec_end.h"
