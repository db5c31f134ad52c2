/* mcwarp/halton.h -- the Halton sequence, plain or scrambled, counter-based.
 *
 * J. H. Halton, "On the efficiency of certain quasi-random sequences of points in
 * evaluating multi-dimensional integrals", Numer. Math. 2, 1960: coordinate d of point
 * i is the radical inverse of i in the d-th prime base.  Scrambling is nested (Owen
 * type): digit k of the radical inverse is shifted cyclically by an amount hashed
 * from (seed, dim, digits 0..k-1 of i), for all digits down to the working precision
 * (the trailing zeros of i included), which keeps the stratification of the sequence
 * and makes each point uniformly random (a restricted form of Owen 1995's scrambling,
 * as in PBRT-v4's OwenScrambledRadicalInverse).  Point i of seed s is a pure function.
 */
#ifndef MCWARP_HALTON_H
#define MCWARP_HALTON_H

#include "mcwarp/common.h"
#include "mcwarp/hash.h"
#include "mcwarp/impl/limits.h" /* MCW_HALTON_MAX_DIMS */
#ifdef __cplusplus
extern "C" {
#endif


/** The prime base of dimension dim (< MCW_HALTON_MAX_DIMS). */
static inline unsigned mcw_halton_base(unsigned dim) {
    static const unsigned short primes[MCW_HALTON_MAX_DIMS] = {
        2,   3,   5,   7,   11,  13,  17,  19,  23,  29,  31,  37,  41,  43,  47,  53,
        59,  61,  67,  71,  73,  79,  83,  89,  97,  101, 103, 107, 109, 113, 127, 131,
        137, 139, 149, 151, 157, 163, 167, 173, 179, 181, 191, 193, 197, 199, 211, 223,
        227, 229, 233, 239, 241, 251, 257, 263, 269, 271, 277, 281, 283, 293, 307, 311};
    return primes[dim];
}

/** Coordinate `dim` of Halton point `index` in float64, in [0, 1): the radical inverse
 *  in base mcw_halton_base(dim), scrambled with `seed` if `scramble` is nonzero. */
static inline double mcw_halton_value(uint64_t index, unsigned dim, uint32_t seed, int scramble) {
    const unsigned base = mcw_halton_base(dim);
    const double inv_base = 1.0 / base;
    double weight = inv_base, sum = 0.0;
    uint32_t prefix = mcw_hash_combine_u32(mcw_hash_u32(seed), (uint32_t)dim);
    /* scrambled: every digit whose weight still counts in a double (the tail of zeros
     * of i gets random digits too); plain: the digits of i */
    while (scramble ? weight * base > 5.551115123125783e-17 /* 2^-54 */ : index != 0) {
        unsigned digit = (unsigned)(index % base);
        index /= base;
        if (scramble) {
            unsigned shifted = (digit + mcw_hash_u32(prefix) % base) % base;
            prefix = mcw_hash_combine_u32(prefix, digit);
            digit = shifted;
        }
        sum += digit * weight;
        weight *= inv_base;
    }
    return sum < 1.0 ? sum : 0.9999999999999999 /* 1 - 2^-53 */;
}

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/halton.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/halton.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_HALTON_H */
