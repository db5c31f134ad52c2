/* mcwarp/triangle.h -- uniform points on planar triangles and uniform directions in spherical triangles.
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_TRIANGLE_H
#define MCWARP_TRIANGLE_H

#include "mcwarp/common.h"
#include "mcwarp/registry.h" /* parameter ids: the status codes of the setup functions */
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/triangle.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/triangle.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_TRIANGLE_H */
