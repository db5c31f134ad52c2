/* csrc/disk.c -- compiled batch kernels of mcwarp/disk.h, generated from the registry. */
#include "mcwarp/disk.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_DISK
#include "mcwarp/impl/kernels.h"

/* The rejection sampler is no warp (it consumes a variable number of random numbers), so
 * it is not in the registry; one body serves both precisions. */
#define MCW__REJECTION_BATCH                                                                \
    int MCW_FN_N(mcw_sample_uniform_disk_rejection)(size_t n, mcw_pcg32 *rng, MCW_T *out,   \
                                                   uint64_t *candidates) {                  \
        size_t i;                                                                           \
        uint64_t total = 0;                                                                 \
        if (n == 0) {                                                                       \
            if (candidates) *candidates = 0;                                                \
            return MCW_OK;                                                                  \
        }                                                                                   \
        if (!rng || !out) return MCW_ERR_NULL;                                              \
        if (n > (size_t)-1 / 2u) return MCW_ERR_SIZE;                                       \
        for (i = 0; i < n; ++i) {                                                           \
            uint32_t k;                                                                     \
            MCW_FN(mcw__store2)(out + 2 * i, MCW_FN(mcw_sample_uniform_disk_rejection)(rng, &k)); \
            total += k;                                                                     \
        }                                                                                   \
        if (candidates) *candidates = total;                                                \
        return MCW_OK;                                                                      \
    }
#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__REJECTION_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__REJECTION_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
