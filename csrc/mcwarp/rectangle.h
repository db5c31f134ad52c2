/* mcwarp/rectangle.h -- uniform directions in spherical rectangles (the solid angle of a rectangular light).
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_RECTANGLE_H
#define MCWARP_RECTANGLE_H

#include "mcwarp/common.h"
#include "mcwarp/registry.h" /* the parameter id in the status of a refused rectangle */
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/rectangle.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/rectangle.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_RECTANGLE_H */
