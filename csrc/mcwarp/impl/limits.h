/* mcwarp/impl/limits.h -- sizes of the built-in tables (no includes: also read by the cffi build). */
#ifndef MCWARP_LIMITS_H
#define MCWARP_LIMITS_H
/** Number of Sobol dimensions with direction numbers (dims 0 .. 63). */
#define MCW_SOBOL_MAX_DIMS 64
/** Number of Halton dimensions (prime bases 2 .. 311). */
#define MCW_HALTON_MAX_DIMS 64
#endif
