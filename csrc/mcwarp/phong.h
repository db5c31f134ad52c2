/* mcwarp/phong.h -- normalised Phong lobes cos^n about +z or about any axis.
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_PHONG_H
#define MCWARP_PHONG_H

#include "mcwarp/common.h"
#include "mcwarp/frame.h" /* the basis about the lobe axis */
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/phong.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/phong.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_PHONG_H */
