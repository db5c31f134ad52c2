/* mcwarp/impl/prec_begin.h -- the precision kit.
 *
 * Define MCW_PREC to 32 or 64, include this file, then a module body (*.inl),
 * then impl/prec_end.h.  Module bodies are written once against these names:
 *
 *   MCW_T             the real type (float / double)
 *   MCW_FN(name)      name_f32 / name_f64        MCW_FN_N(name)  name_f32_n / name_f64_n
 *   MCW_R(lit)        a literal of the real type (1.5 -> 1.5f in float32)
 *   MCW_VEC2/3/4, MCW_FRAME   the vector and frame types of this precision
 *   MCW_SQRT, MCW_EXP, ...  the elementary functions of this precision: MCW_EXP, MCW_EXPM1,
 *                     MCW_LOG, MCW_LOG1P and MCW_ATAN2 are mcwarp's own vectorisable
 *                     mcw_exp, ... (impl/vmath.inl: branch-free, stated ulp bounds, the
 *                     same bits at every instruction-set level); the rest are libm's
 *                     (MCW_ERF / MCW_ERFC are C99 erf / erfc; MCW_FMA is C99 fma:
 *                     exact products for error-free transformations, correct whatever
 *                     the compiler's contraction setting; software where the CPU has none)
 *   MCW_MIN_NORMAL    the smallest normal number (2^-126 / 2^-1022)
 *   MCW_EPS           machine epsilon (2^-23 / 2^-52)
 *   MCW_ONE_MINUS_EPS the largest value below 1 (1 - 2^-24 / 1 - 2^-53)
 *   MCW_U32_BITS/SCALE  how many top bits of a 32-bit integer a unit-interval value
 *                     keeps (24 / 32) and their weight, so k 2^-bits < 1 exactly
 *   MCW_SQRT_MIN      sqrt of the smallest normal number (2^-63 / 2^-511): the
 *                     smallest z a rim sample is nudged to, chosen so that z, z^2 and
 *                     z/pi stay normal numbers (a flush-to-zero FPU keeps pdf > 0)
 *
 * The float32 instance is compiled with -Wdouble-promotion -Werror, so a bare
 * double literal cannot slip into float code.
 */
#if !defined(MCW_PREC)
#error "define MCW_PREC to 32 or 64 before including mcwarp/impl/prec_begin.h"
#endif

#if MCW_PREC == 32
#define MCW_T float
#define MCW_FN(name) name##_f32
#define MCW_FN_N(name) name##_f32_n
#define MCW_R(x) x##f
#define MCW_VEC2 mcw_vec2_f32
#define MCW_VEC3 mcw_vec3_f32
#define MCW_VEC4 mcw_vec4_f32
#define MCW_FRAME mcw_frame_f32
#define MCW_SQRT sqrtf
#define MCW_EXP MCW_FN(mcw_exp)
#define MCW_EXPM1 MCW_FN(mcw_expm1)
#define MCW_LOG MCW_FN(mcw_log)
#define MCW_LOG1P MCW_FN(mcw_log1p)
#define MCW_SIN sinf
#define MCW_COS cosf
#define MCW_ATAN2 MCW_FN(mcw_atan2)
#define MCW_FABS fabsf
#define MCW_COPYSIGN copysignf
#define MCW_FMA fmaf
#define MCW_ERF erff
#define MCW_ERFC erfcf
#define MCW_LDEXP ldexpf
#define MCW_FREXP frexpf
#define MCW_ILOGB ilogbf
#define MCW_MIN_NORMAL 1.1754944e-38f /* 2^-126 */
#define MCW_EPS 1.1920929e-7f /* 2^-23 */
#define MCW_ONE_MINUS_EPS 0.99999994f /* 1 - 2^-24 */
#define MCW_SQRT_MIN 1.0842022e-19f /* 2^-63 */
#define MCW_U32_BITS 24
#define MCW_U32_SCALE 5.9604645e-8f /* 2^-24 */
#elif MCW_PREC == 64
#define MCW_T double
#define MCW_FN(name) name##_f64
#define MCW_FN_N(name) name##_f64_n
#define MCW_R(x) x
#define MCW_VEC2 mcw_vec2_f64
#define MCW_VEC3 mcw_vec3_f64
#define MCW_VEC4 mcw_vec4_f64
#define MCW_FRAME mcw_frame_f64
#define MCW_SQRT sqrt
#define MCW_EXP MCW_FN(mcw_exp)
#define MCW_EXPM1 MCW_FN(mcw_expm1)
#define MCW_LOG MCW_FN(mcw_log)
#define MCW_LOG1P MCW_FN(mcw_log1p)
#define MCW_SIN sin
#define MCW_COS cos
#define MCW_ATAN2 MCW_FN(mcw_atan2)
#define MCW_FABS fabs
#define MCW_COPYSIGN copysign
#define MCW_FMA fma
#define MCW_ERF erf
#define MCW_ERFC erfc
#define MCW_LDEXP ldexp
#define MCW_FREXP frexp
#define MCW_ILOGB ilogb
#define MCW_MIN_NORMAL 2.2250738585072014e-308 /* 2^-1022 */
#define MCW_EPS 2.220446049250313e-16 /* 2^-52 */
#define MCW_ONE_MINUS_EPS 0.9999999999999999 /* 1 - 2^-53 */
#define MCW_SQRT_MIN 1.4916681462400413e-154 /* 2^-511 */
#define MCW_U32_BITS 32
#define MCW_U32_SCALE 2.3283064365386963e-10 /* 2^-32 */
#else
#error "MCW_PREC must be 32 or 64"
#endif

/* A quiet NaN of the working precision (the cast keeps float code free of doubles). */
#define MCW_NAN ((MCW_T)NAN)

/* Constants, correctly rounded to the working precision by the literal macro. */
#define MCW_PI       MCW_R(3.14159265358979323846)
#define MCW_TWO_PI   MCW_R(6.28318530717958647692)
#define MCW_PI_2     MCW_R(1.57079632679489661923)
#define MCW_PI_4     MCW_R(0.785398163397448309616)
#define MCW_INV_PI   MCW_R(0.318309886183790671538)
#define MCW_INV_2PI  MCW_R(0.159154943091895335769)
#define MCW_INV_4PI  MCW_R(0.0795774715459476678844)
/* Relative slack on a pdf's support edge, so that rounding in the forward map never
 * puts a produced sample outside the support the pdf checks (8 ulp). */
#define MCW_SUPPORT_SLACK (MCW_R(8.0) * MCW_EPS)
