/* csrc/pointsets.c -- compiled generators of mcwarp/pointsets.h (stratified 1-D, jittered
 * 2-D, Latin hypercube), one body for both precisions.  The jitter is drawn in float64
 * from the caller's mcw_pcg32 (one draw per coordinate, in output order), so the float32
 * and float64 sets of one seed are the same points to rounding.  With jitter == 0 the
 * points are stratum centres and rng may be NULL (except for the Latin hypercube, whose
 * permutations are random). */
#include "mcwarp/pointsets.h"
#include "mcwarp/batch.h"

static double mcw__jitter(mcw_pcg32 *rng, int jitter) {
    return jitter ? mcw_pcg32_next_f64(rng) : 0.5;
}

#define MCW__POINTSETS                                                                      \
    int MCW_FN_N(mcw_stratified_1d)(size_t n, mcw_pcg32 *rng, int jitter, MCW_T *out) {      \
        size_t i;                                                                           \
        if (n == 0) return MCW_OK;                                                          \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        for (i = 0; i < n; ++i) out[i] = MCW_FN(mcw_stratified_1d)(i, n, mcw__jitter(rng, jitter)); \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_jittered_2d)(size_t nx, size_t ny, mcw_pcg32 *rng, int jitter,         \
                                  MCW_T *out) {                                             \
        size_t i;                                                                           \
        if (nx == 0 || ny == 0) return MCW_OK;                                              \
        if (!out || (jitter && !rng)) return MCW_ERR_NULL;                                  \
        if (nx > (size_t)-1 / 2u / ny) return MCW_ERR_SIZE;                                 \
        for (i = 0; i < nx * ny; ++i) {                                                     \
            double xi0 = mcw__jitter(rng, jitter);                                          \
            double xi1 = mcw__jitter(rng, jitter);                                          \
            MCW_FN(mcw__store2)(out + 2 * i, MCW_FN(mcw_jittered_2d)(i, nx, ny, xi0, xi1)); \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }                                                                                       \
    int MCW_FN_N(mcw_latin_hypercube)(size_t n, size_t d, mcw_pcg32 *rng, int jitter,       \
                                      MCW_T *out) {                                         \
        size_t i, j;                                                                        \
        if (n == 0 || d == 0) return MCW_OK;                                                \
        if (!out || !rng) return MCW_ERR_NULL;                                              \
        if (n > 0xffffffffu || n > (size_t)-1 / d) return MCW_ERR_SIZE;                     \
        for (j = 0; j < d; ++j) {                                                           \
            /* stratum i holds one point; then a Fisher-Yates shuffle of the column */      \
            for (i = 0; i < n; ++i)                                                         \
                out[i * d + j] = MCW_FN(mcw_stratified_1d)(i, n, mcw__jitter(rng, jitter)); \
            for (i = n - 1; i > 0; --i) {                                                   \
                size_t k = mcw_pcg32_bounded(rng, (uint32_t)(i + 1));                       \
                MCW_T tmp = out[i * d + j];                                                 \
                out[i * d + j] = out[k * d + j];                                            \
                out[k * d + j] = tmp;                                                       \
            }                                                                               \
        }                                                                                   \
        return MCW_OK;                                                                      \
    }

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__POINTSETS
#include "mcwarp/impl/prec_end.h"
