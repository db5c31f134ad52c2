/* mcwarp/common.h -- types and small helpers shared by every mcwarp header.
 *
 * mcwarp is header-only at its scalar layer: every function here and in the module
 * headers is `static inline`, has no global state, allocates nothing and does no I/O.
 * Each function exists in float32 (`_f32`) and float64 (`_f64`); both come from one
 * body (impl/<module>.inl) compiled twice through the precision kit (impl/prec_begin.h).
 */
#ifndef MCWARP_COMMON_H
#define MCWARP_COMMON_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "mcwarp/status.h"
#ifdef __cplusplus
extern "C" {
#endif

/* The version, in this one place: setup.py (the Python package's version), the shared
 * library's soname and file name, mcwarp.pc and the CMake package all read these three
 * lines; mcw_version() returns MCW_VERSION_STRING as the library was compiled. */
#define MCW_VERSION_MAJOR 0
#define MCW_VERSION_MINOR 1
#define MCW_VERSION_PATCH 0
/** "MAJOR.MINOR.PATCH" */
#define MCW_VERSION_STRING MCW__XSTR(MCW_VERSION_MAJOR) "." MCW__XSTR(MCW_VERSION_MINOR) "." MCW__XSTR(MCW_VERSION_PATCH)
/** One number for #if tests: MAJOR * 10000 + MINOR * 100 + PATCH. */
#define MCW_VERSION (MCW_VERSION_MAJOR * 10000 + MCW_VERSION_MINOR * 100 + MCW_VERSION_PATCH)
#define MCW__STR(x) #x
#define MCW__XSTR(x) MCW__STR(x)
/* The names of earlier releases. */
#define MCWARP_VERSION_MAJOR MCW_VERSION_MAJOR
#define MCWARP_VERSION_MINOR MCW_VERSION_MINOR
#define MCWARP_VERSION_PATCH MCW_VERSION_PATCH

#define MCW__DEFINE_TYPES(T, tag)                                                     \
    /** A point in the plane (a square sample, a disk point). */                       \
    typedef struct mcw_vec2_##tag { T x, y; } mcw_vec2_##tag;                          \
    /** A point in space (a direction on the unit sphere). */                          \
    typedef struct mcw_vec3_##tag { T x, y, z; } mcw_vec3_##tag;                       \
    /** Four reals (e.g. the corner values of a bilinear patch). */                    \
    typedef struct mcw_vec4_##tag { T x, y, z, w; } mcw_vec4_##tag;                    \
    /** An orthonormal frame: tangent s, bitangent t, normal n (right-handed). */      \
    typedef struct mcw_frame_##tag { mcw_vec3_##tag s, t, n; } mcw_frame_##tag;
MCW__DEFINE_TYPES(float, f32)
MCW__DEFINE_TYPES(double, f64)
#undef MCW__DEFINE_TYPES

/* Two function attributes of the bodies, GCC and Clang only (plain static inline
 * elsewhere): MCW__CONST_FN, a function the compiler does not inline but knows to be
 * const (it reads no memory), so that a loop with invariant arguments (a batch kernel, or
 * a renderer's loop at -O2) calls it once, before the loop; MCW__ALWAYS_INLINE, a helper
 * that must not stay a call per point at -O2. */
#if defined(__GNUC__) || defined(__clang__)
#define MCW__CONST_FN static __attribute__((const, noinline, unused))
#define MCW__ALWAYS_INLINE static inline __attribute__((always_inline, unused))
#else
#define MCW__CONST_FN static inline
#define MCW__ALWAYS_INLINE static inline
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/common.inl"
#include "mcwarp/impl/vmath.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/common.inl"
#include "mcwarp/impl/vmath.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_COMMON_H */
