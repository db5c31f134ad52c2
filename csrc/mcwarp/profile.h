/* mcwarp/profile.h -- 1-D and planar profiles: tent, linear, bilinear, exponential and normal densities.
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_PROFILE_H
#define MCWARP_PROFILE_H

#include "mcwarp/common.h"
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/profile.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/profile.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_PROFILE_H */
