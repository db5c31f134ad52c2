/* csrc/estimator.c -- compiled forms of mcwarp/estimator.h (contract in
 * impl/estimator_protos.h). */
#include "mcwarp/estimator.h"
#include "mcwarp/batch.h"

#define MCW__ESTIMATOR_BATCH                                                                \
    int MCW_FN_N(mcw_welford_add)(mcw_welford_f64 *acc, size_t n, const MCW_T *x) {         \
        size_t i;                                                                           \
        int bad = 0;                                                                        \
        if (!acc) return MCW_ERR_NULL;                                                      \
        if (n == 0) return MCW_OK;                                                          \
        if (!x) return MCW_ERR_NULL;                                                        \
        for (i = 0; i < n; ++i) bad |= !isfinite(x[i]);                                     \
        MCW_FN(mcw_welford_add_array)(acc, n, x);                                           \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__ESTIMATOR_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__ESTIMATOR_BATCH
#include "mcwarp/impl/prec_end.h"
#endif

int mcw_welford_merge_n(mcw_welford_f64 *acc, size_t n, const mcw_welford_f64 *parts) {
    size_t i;
    if (!acc || (n && !parts)) return MCW_ERR_NULL;
    for (i = 0; i < n; ++i) mcw_welford_merge(acc, parts + i);
    return MCW_OK;
}
