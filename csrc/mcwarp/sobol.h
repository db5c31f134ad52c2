/* mcwarp/sobol.h -- the Sobol sequence, plain or Owen-scrambled, counter-based.
 *
 * I. M. Sobol', "On the distribution of points in a cube and the approximate
 * evaluation of integrals", USSR Comput. Math. Math. Phys. 7(4), 1967, with the
 * direction numbers of S. Joe and F. Y. Kuo (new-joe-kuo-6.21201, 2008) for the first
 * MCW_SOBOL_MAX_DIMS dimensions.  Points are in natural (not Gray-code) order:
 * point i is the XOR of the direction numbers of the set bits of i, so every block of
 * 2^m consecutive points starting at a multiple of 2^m is a (t, m, s)-net.  Owen
 * scrambling (mcw_owen_scramble_u32, seeded per dimension by hashing (seed, dim))
 * keeps that structure, makes the points uniformly random one by one, and gives the
 * N^-1.5 RMSE of scrambled nets on smooth integrands (Owen 1997).  Point i of seed s is
 * a pure function of (i, dim, s).
 */
#ifndef MCWARP_SOBOL_H
#define MCWARP_SOBOL_H

#include "mcwarp/common.h"
#include "mcwarp/hash.h"
#include "mcwarp/impl/limits.h" /* MCW_SOBOL_MAX_DIMS */
#ifdef __cplusplus
extern "C" {
#endif


/* The 32 direction numbers of one dimension (dim < MCW_SOBOL_MAX_DIMS). */
static inline const uint32_t *mcw__sobol_matrix(unsigned dim) {
    static const uint32_t v[MCW_SOBOL_MAX_DIMS][32] = {
#include "mcwarp/impl/sobol_matrices.inl"
    };
    return v[dim];
}

/** Coordinate `dim` of Sobol point `index` as a 32-bit fixed-point fraction, unscrambled.
 *  dim must be < MCW_SOBOL_MAX_DIMS. */
static inline uint32_t mcw_sobol_u32(uint32_t index, unsigned dim) {
    const uint32_t *v = mcw__sobol_matrix(dim);
    uint32_t x = 0;
    unsigned k;
    for (k = 0; index != 0; index >>= 1, ++k)
        if (index & 1u) x ^= v[k];
    return x;
}

/** The per-dimension scrambling seed of a sequence seed. */
static inline uint32_t mcw_sobol_dim_seed(uint32_t seed, unsigned dim) {
    return mcw_hash_combine_u32(mcw_hash_u32(seed), (uint32_t)dim);
}

/** Coordinate `dim` of Owen-scrambled Sobol point `index` of sequence `seed`, 32-bit. */
static inline uint32_t mcw_sobol_owen_u32(uint32_t index, unsigned dim, uint32_t seed) {
    return mcw_owen_scramble_u32(mcw_sobol_u32(index, dim), mcw_sobol_dim_seed(seed, dim));
}

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/sobol.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/sobol.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_SOBOL_H */
