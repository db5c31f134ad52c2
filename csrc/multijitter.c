/* csrc/multijitter.c -- batch generators of mcwarp/multijitter.h (contract in
 * impl/multijitter_protos.h), one body for both precisions. */
#include "mcwarp/multijitter.h"
#include "mcwarp/batch.h"

#define MCW__MULTIJITTER_BATCH                                                              \
    int MCW_FN_N(mcw_cmj)(size_t n, size_t d, uint64_t skip, uint32_t pattern_size,         \
                          uint32_t seed, MCW_T *out) {                                      \
        size_t i, j;                                                                        \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (pattern_size == 0 || n > (size_t)-1 / d || skip > UINT64_MAX - n)               \
            return MCW_ERR_SIZE;                                                            \
        for (i = 0; i < n; ++i) {                                                           \
            uint64_t index = skip + i;                                                      \
            uint32_t s = (uint32_t)(index % pattern_size);                                  \
            for (j = 0; j < d; j += 2) {                                                    \
                double x, y;                                                                \
                uint32_t p = mcw_cmj_pattern_seed(seed, index / pattern_size, (unsigned)(j / 2)); \
                mcw_cmj_point(s, pattern_size, p, &x, &y);                                  \
                out[i * d + j] = MCW_FN(mcw__unit_round_down)(x);                           \
                if (j + 1 < d) out[i * d + j + 1] = MCW_FN(mcw__unit_round_down)(y);        \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_pmj02)(size_t n, uint64_t skip, uint32_t seed, MCW_T *out) {           \
        size_t i;                                                                           \
        if (n == 0) return MCW_OK;                                                          \
        if (!out) return MCW_ERR_NULL;                                                      \
        if (skip > 0x100000000u || n > 0x100000000u - skip) return MCW_ERR_SIZE;            \
        for (i = 0; i < n; ++i)                                                             \
            MCW_FN(mcw__store2)(out + 2 * i, MCW_FN(mcw_pmj02)((uint32_t)(skip + i), seed)); \
        return MCW_OK;                                                                      \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__MULTIJITTER_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__MULTIJITTER_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
