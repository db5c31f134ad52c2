/* mcwarp/cone.h -- uniform directions in a cone (a spherical cap): the light-source case.
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_CONE_H
#define MCWARP_CONE_H

#include "mcwarp/common.h"
#include "mcwarp/frame.h" /* the basis about a cone axis */
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/cone.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/cone.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_CONE_H */
