/* mcwarp/hash.h -- small integer hashes for counter-based randomisation.
 *
 * The low-discrepancy sequences are scrambled by hashing (seed, dimension, digits)
 * instead of drawing from a stream, so point i of seed s is a pure function: runs
 * split across threads, processes or machines give the same points.
 */
#ifndef MCWARP_HASH_H
#define MCWARP_HASH_H

#include "mcwarp/common.h"
#ifdef __cplusplus
extern "C" {
#endif

/** A 32-bit integer hash with low bias ("lowbias32", C. Wellons, hash-prospector, 2020). */
static inline uint32_t mcw_hash_u32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/** Hash of a value combined into a seed (boost::hash_combine's mixing, then mcw_hash_u32). */
static inline uint32_t mcw_hash_combine_u32(uint32_t seed, uint32_t v) {
    return mcw_hash_u32(seed ^ (v + 0x9e3779b9u + (seed << 6) + (seed >> 2)));
}

/** The bits of x in reverse order. */
static inline uint32_t mcw_reverse_bits_u32(uint32_t x) {
    x = ((x & 0xaaaaaaaau) >> 1) | ((x & 0x55555555u) << 1);
    x = ((x & 0xccccccccu) >> 2) | ((x & 0x33333333u) << 2);
    x = ((x & 0xf0f0f0f0u) >> 4) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x & 0xff00ff00u) >> 8) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

/** Base-2 Owen scrambling (a nested uniform scramble: the flip of each bit depends on
 *  all more significant bits) of a 32-bit fixed-point value in [0, 1), by a hash.
 *  B. Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020, with the
 *  Laine-Karras-style hash improved by N. Vegdahl, "Building a Better LK Hash" (2021). */
static inline uint32_t mcw_owen_scramble_u32(uint32_t x, uint32_t seed) {
    x = mcw_reverse_bits_u32(x);
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return mcw_reverse_bits_u32(x);
}

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_HASH_H */
