/* mcwarp/microfacet.h -- microfacet lobes: GGX (Trowbridge-Reitz) and Beckmann normal
 * distributions, isotropic and anisotropic; their D(m), Smith Lambda, G1 and
 * height-correlated G2; sampling of the full distribution (density D(m) cos theta_m) and
 * of the normals visible from a view direction wi; the Blinn-Phong half-vector lobe.
 *
 * Conventions: the shading frame has the normal +z and the tangents x and y, in which
 * alpha = (alpha_x, alpha_y) are given; wi points from the surface towards the viewer;
 * microfacet normals m lie on the upper hemisphere; densities are per unit solid angle
 * of m.  The density of the reflected direction wo = 2 (wi.m) m - wi is the density of m
 * times 1 / (4 |wo.m|) (mcw_microfacet_reflect_jacobian).
 *
 * Header-only: include it and call the static inline functions (float32 `_f32`,
 * float64 `_f64`).  The compiled batch forms (`_n`) are declared in mcwarp/batch.h.
 */
#ifndef MCWARP_MICROFACET_H
#define MCWARP_MICROFACET_H

#include "mcwarp/common.h"
#include "mcwarp/frame.h"
#include "mcwarp/profile.h" /* the normal quantile (AS241) of the Beckmann visible-normal sampler */
#include "mcwarp/phong.h" /* the Blinn-Phong lobe is the Phong lobe of exponent n + 1 */
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/microfacet.inl"
#include "mcwarp/impl/ggx.inl"
#include "mcwarp/impl/beckmann.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/microfacet.inl"
#include "mcwarp/impl/ggx.inl"
#include "mcwarp/impl/beckmann.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_MICROFACET_H */
