/* mcwarp/pcg32.h -- a small caller-owned random number generator (PCG32).
 *
 * M. E. O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
 * Algorithms for Random Number Generation", HMC-CS-2014-0905 (2014): the 64-bit LCG
 * with the XSH-RR output permutation, identical to the reference pcg32_random_r, so a
 * (seed, stream) pair gives the same stream as every other PCG32.  No global state:
 * the caller owns an mcw_pcg32 and passes it in; two streams never interact.
 */
#ifndef MCWARP_PCG32_H
#define MCWARP_PCG32_H

#include "mcwarp/common.h"
#include "mcwarp/impl/pcg32_type.h"
#ifdef __cplusplus
extern "C" {
#endif

#define MCW__PCG32_MULT 6364136223846793005ULL

/** The next 32 random bits. */
static inline uint32_t mcw_pcg32_next_u32(mcw_pcg32 *rng) {
    uint64_t old = rng->state;
    uint32_t xorshifted, rot;
    rng->state = old * MCW__PCG32_MULT + rng->inc;
    xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((0u - rot) & 31u));
}

/** Seed a generator: `seed` picks the starting point, `stream` one of 2^63 streams
 *  (the reference pcg32_srandom_r). */
static inline void mcw_pcg32_seed(mcw_pcg32 *rng, uint64_t seed, uint64_t stream) {
    rng->state = 0u;
    rng->inc = (stream << 1u) | 1u;
    (void)mcw_pcg32_next_u32(rng);
    rng->state += seed;
    (void)mcw_pcg32_next_u32(rng);
}

/** A uniform integer in [0, bound) without modulo bias; bound must be > 0. */
static inline uint32_t mcw_pcg32_bounded(mcw_pcg32 *rng, uint32_t bound) {
    uint32_t threshold = (0u - bound) % bound;
    for (;;) {
        uint32_t r = mcw_pcg32_next_u32(rng);
        if (r >= threshold) return r % bound;
    }
}

/** A uniform float32 in [0, 1 - 2^-24], on the grid k 2^-24 (24 random bits). */
static inline float mcw_pcg32_next_f32(mcw_pcg32 *rng) {
    return (float)(mcw_pcg32_next_u32(rng) >> 8u) * 5.9604645e-8f /* 2^-24 */;
}

/** A uniform float64 in [0, 1 - 2^-53], on the grid k 2^-53 (53 bits from two draws). */
static inline double mcw_pcg32_next_f64(mcw_pcg32 *rng) {
    uint64_t hi = mcw_pcg32_next_u32(rng) >> 5u; /* 27 bits */
    uint64_t lo = mcw_pcg32_next_u32(rng) >> 6u; /* 26 bits */
    return (double)((hi << 26u) | lo) * 1.1102230246251565e-16 /* 2^-53 */;
}

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_PCG32_H */
