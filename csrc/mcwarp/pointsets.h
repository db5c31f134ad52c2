/* mcwarp/pointsets.h -- stratified 1-D, jittered 2-D and Latin hypercube point sets.
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_POINTSETS_H
#define MCWARP_POINTSETS_H

#include "mcwarp/common.h"
#include "mcwarp/pcg32.h"
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/pointsets.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/pointsets.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_POINTSETS_H */
