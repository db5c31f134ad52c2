/* csrc/mis.c -- batch forms of mcwarp/mis.h over n points x k strategies (row-major), one
 * body for both precisions; the contract is in impl/mis_protos.h.  Each row calls the
 * inline routine, so batch and scalar results are the same bits. */
#include "mcwarp/mis.h"
#include "mcwarp/batch.h"

static int mcw__mis_sizes(size_t n, size_t k) {
    return k != 0 && n > (size_t)-1 / k;
}

#define MCW__MIS_BATCH                                                                        \
    int MCW_FN_N(mcw_power_heuristic)(size_t n, size_t k, const MCW_T *pdf,                   \
                                      const MCW_T *count, size_t count_stride, MCW_T beta,    \
                                      MCW_T *out) {                                           \
        size_t i;                                                                             \
        int bad = 0;                                                                          \
        if (n == 0 || k == 0) return MCW_OK;                                                  \
        if (!pdf || !out) return MCW_ERR_NULL;                                                \
        if (mcw__mis_sizes(n, k)) return MCW_ERR_SIZE;                                        \
        for (i = 0; i < n; ++i)                                                               \
            bad |= MCW_FN(mcw_mis_weights)(k, pdf + i * k, count ? count + i * count_stride   \
                                                                 : NULL, beta, out + i * k);  \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                  \
    }                                                                                         \
    int MCW_FN_N(mcw_balance_heuristic)(size_t n, size_t k, const MCW_T *pdf,                 \
                                        const MCW_T *count, size_t count_stride, MCW_T *out) { \
        return MCW_FN_N(mcw_power_heuristic)(n, k, pdf, count, count_stride, MCW_R(1.0), out); \
    }                                                                                         \
    int MCW_FN_N(mcw_one_sample_mis_weight)(size_t n, size_t k, const MCW_T *pdf,             \
                                            const MCW_T *prob, size_t prob_stride,            \
                                            const int64_t *chosen, MCW_T beta, MCW_T *out) {  \
        size_t i;                                                                             \
        int bad = 0;                                                                          \
        if (n == 0) return MCW_OK;                                                            \
        if (!out || !chosen || (k && (!pdf || !prob))) return MCW_ERR_NULL;                   \
        if (mcw__mis_sizes(n, k)) return MCW_ERR_SIZE;                                        \
        for (i = 0; i < n; ++i) {                                                             \
            int64_t c = chosen[i];                                                            \
            MCW_T w = c < 0 || (uint64_t)c >= (uint64_t)k                                      \
                ? MCW_NAN                                                                     \
                : MCW_FN(mcw_one_sample_mis_weight)(k, pdf + i * k, prob + i * prob_stride,   \
                                                    (size_t)c, beta);                         \
            bad |= isnan(w);                                                                  \
            out[i] = w;                                                                       \
        }                                                                                     \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                  \
    }                                                                                         \
    int MCW_FN_N(mcw_choose_strategy)(size_t n, size_t k, const MCW_T *u, const MCW_T *prob,  \
                                      size_t prob_stride, int64_t *chosen, MCW_T *u_out) {    \
        size_t i;                                                                             \
        int bad = 0;                                                                          \
        if (n == 0) return MCW_OK;                                                            \
        if (!u || !chosen || (k && !prob)) return MCW_ERR_NULL;                               \
        if (mcw__mis_sizes(n, k)) return MCW_ERR_SIZE;                                        \
        for (i = 0; i < n; ++i) {                                                             \
            MCW_T r = MCW_NAN;                                                                \
            size_t c = k ? MCW_FN(mcw_choose_strategy)(k, prob + i * prob_stride, u[i], &r) : 0; \
            int ok = k != 0 && c < k;                                                         \
            chosen[i] = ok ? (int64_t)c : -1;                                                 \
            if (u_out) u_out[i] = ok ? r : MCW_NAN;                                           \
            bad |= !ok;                                                                       \
        }                                                                                     \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                  \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__MIS_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__MIS_BATCH
#include "mcwarp/impl/prec_end.h"
#endif
