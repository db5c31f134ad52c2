/* mcwarp/multijitter.h -- correlated multi-jittered (CMJ) and progressive multi-jittered
 * (0,2) point sets, counter-based.
 *
 * CMJ: A. Kensler, "Correlated Multi-Jittered Sampling", Pixar Technical Memo 13-01, 2013.
 * A pattern of N points (any N >= 1) lives on an m x n grid, m = floor(sqrt(N)),
 * n = ceil(N / m), so m n >= N.  Point s of the pattern, after the sample order is
 * shuffled (s' = permute(s, N)), sits in grid cell (column s' mod m, row s' div m) and in
 * the fine x stratum permute(s' mod m, m) n + permute(s' div m, n) of m n (the same
 * column and row permutations for the whole pattern: "correlated"):
 *     x = (permute(s' mod m, m) + (permute(s' div m, n) + jx) / n) / m,
 *     y = (s' + jy) / N,
 * with permute() Kensler's hash-based cycle-walking permutation and jx, jy his hashed
 * jitter (32 bits).  Hence: each of the N y strata holds one point; each of the m n fine x
 * strata and each of the m x n cells holds at most one; when N = m n (squares, m x (m+1)
 * rectangles, ...) every cell, every fine x stratum and every coarse column and row holds
 * exactly one: the multi-jitter property (Chiu, Shirley & Wang 1994).  For other N (e.g.
 * primes) row r is the band of y strata r m .. r m + m - 1 (height m / N, not 1 / n) and
 * the last one is partial: each cell of columns x bands holds at most one point and
 * column counts differ by at most 1.
 * Global index i is point i mod N of pattern i div N; each pattern has its own hashed
 * seed, so one call can produce many independent patterns.  Dimensions 2j and 2j+1 are
 * x and y of an independent pattern (seed hashed with j), as Kensler suggests for
 * higher dimensions: every 1-D projection and every pair (2j, 2j+1) is stratified.
 *
 * pmj02: P. Christensen, A. Kensler and C. Kilpatrick, "Progressive Multi-Jittered Sample
 * Sequences", EGSR 2018.  Its (0,2) variant is a base-2 (0,2)-sequence: for every k, the
 * first 2^k points (and every aligned block of 2^k) have exactly one point in each
 * elementary interval [a 2^-p, (a+1) 2^-p) x [b 2^-q, (b+1) 2^-q), p + q = k.  mcwarp
 * builds a sequence with exactly this property, not the paper's sequential construction
 * (whose choice among the free sub-strata differs in distribution beyond the (0,2)
 * property): an Owen-scrambled (0,2) Sobol' sequence, counter-
 * based, O(1) per point: x = Owen(van der Corput(i)), y = Owen(Sobol'_2(i)) (the
 * Pascal-matrix second dimension), each scrambled by mcw_owen_scramble_u32 (Burley 2020,
 * a nested base-2 scramble: elementary intervals are preserved) with its own hashed seed,
 * then a hashed fraction fills the bits below 2^-32 (float64).  Index i < 2^32.
 * Not included: the blue-noise (pmj02bn) best-candidate variant, which is sequential.
 *
 * Every coordinate is computed in float64 and, in float32, rounded down (toward 0), so it
 * stays < 1 and never leaves its stratum by rounding up; float64 values are clamped to
 * [0, 1 - ulp].  Point i of seed s is a pure function of (i, s) (and N for CMJ).
 */
#ifndef MCWARP_MULTIJITTER_H
#define MCWARP_MULTIJITTER_H

#include "mcwarp/common.h"
#include "mcwarp/hash.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Element i (< l) of a pseudo-random permutation of 0..l-1 keyed by p (Kensler 2013,
 *  listing 3: a hash that is a bijection on the next power of two, by cycle walking). */
static inline uint32_t mcw_cmj_permute(uint32_t i, uint32_t l, uint32_t p) {
    uint32_t w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= p;
        i *= 0xe170893du;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3fu;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1u | p >> 27;
        i *= 0x6935fa69u;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & w) >> 2;
        i *= 0xc860a3dfu;
        i &= w;
        i ^= i >> 5;
    } while (i >= l);
    return (i + p) % l;
}

/** Kensler's hashed jitter of (i, p) in [0, 1), as a float64 multiple of 2^-32. */
static inline double mcw_cmj_randfloat(uint32_t i, uint32_t p) {
    i ^= p;
    i ^= i >> 17;
    i ^= i >> 10;
    i *= 0xb36534e5u;
    i ^= i >> 12;
    i ^= i >> 21;
    i *= 0x93fc4795u;
    i ^= 0xdf6e307fu;
    i ^= i >> 17;
    i *= 1u | p >> 18;
    return (double)i * 2.3283064365386963e-10 /* 2^-32 */;
}

/** floor(sqrt(v)) exactly. */
static inline uint32_t mcw__isqrt_u32(uint32_t v) {
    uint32_t r = (uint32_t)sqrt((double)v); /* exact or off by one */
    while ((uint64_t)r * r > v) --r;
    while ((uint64_t)(r + 1) * (r + 1) <= v) ++r;
    return r;
}

/** The grid of a CMJ pattern of N points: m = floor(sqrt(N)) columns, n = ceil(N / m) rows. */
static inline void mcw_cmj_grid(uint32_t N, uint32_t *m, uint32_t *n) {
    uint32_t mm = N ? mcw__isqrt_u32(N) : 1u;
    *m = mm;
    *n = (uint32_t)(((uint64_t)N + mm - 1) / mm);
}

/** The seed of pattern `pattern` (global index div N) and dimension pair `pair`. */
static inline uint32_t mcw_cmj_pattern_seed(uint32_t seed, uint64_t pattern, unsigned pair) {
    uint32_t h = mcw_hash_combine_u32(mcw_hash_u32(seed ^ 0x6d6a3c1bu), (uint32_t)pattern);
    h = mcw_hash_combine_u32(h, (uint32_t)(pattern >> 32));
    return mcw_hash_combine_u32(h, pair);
}

/** Point s (< N) of the CMJ pattern of N >= 1 points keyed by p, in float64 [0, 1)^2
 *  (Kensler 2013, listing 4, square aspect). */
static inline void mcw_cmj_point(uint32_t s, uint32_t N, uint32_t p, double *x, double *y) {
    uint32_t m, n, sx, sy;
    double jx, jy;
    mcw_cmj_grid(N, &m, &n);
    s = mcw_cmj_permute(s, N, p * 0x51633e2du);
    sx = mcw_cmj_permute(s % m, m, p * 0x68bc21ebu);
    sy = mcw_cmj_permute(s / m, n, p * 0x02e5be93u);
    jx = mcw_cmj_randfloat(s, p * 0x967a889bu);
    jy = mcw_cmj_randfloat(s, p * 0x368cc8b7u);
    *x = ((double)sx * (double)n + (double)sy + jx) / ((double)m * (double)n);
    *y = ((double)s + jy) / (double)N;
}

/** Coordinate `dim` of CMJ point `index` (pattern index / N, point index mod N) with
 *  pattern size N >= 1, in float64 [0, 1). */
static inline double mcw_cmj_value(uint64_t index, uint32_t N, unsigned dim, uint32_t seed) {
    double x, y;
    uint32_t p = mcw_cmj_pattern_seed(seed, index / N, dim / 2u);
    mcw_cmj_point((uint32_t)(index % N), N, p, &x, &y);
    return dim % 2u ? y : x;
}

/** The i-th point of the second Sobol' dimension (the (0,2) partner of van der Corput) as
 *  a 32-bit fixed-point fraction: direction numbers v_1 = 1/2, v_(k+1) = v_k xor v_k / 2. */
static inline uint32_t mcw_sobol2_u32(uint32_t i) {
    uint32_t v = 0x80000000u, y = 0;
    for (; i; i >>= 1, v ^= v >> 1)
        if (i & 1u) y ^= v;
    return y;
}

/** Coordinate `dim` (0 or 1) of pmj02 point `index` (< 2^32) keyed by seed, in float64
 *  [0, 1): the Owen-scrambled (0,2) Sobol' point plus a hashed fraction below 2^-32. */
static inline double mcw_pmj02_value(uint32_t index, unsigned dim, uint32_t seed) {
    uint32_t h = mcw_hash_combine_u32(mcw_hash_u32(seed ^ 0x706d6a30u), dim);
    uint32_t bits = dim ? mcw_sobol2_u32(index) : mcw_reverse_bits_u32(index);
    uint32_t lo = mcw_hash_combine_u32(mcw_hash_u32(h ^ 0x9e3779b9u), index);
    double v = ((double)mcw_owen_scramble_u32(bits, h) + (double)lo * 2.3283064365386963e-10 /* 2^-32 */) * 2.3283064365386963e-10 /* 2^-32 */;
    return v < 1.0 ? v : 0.9999999999999999 /* 1 - 2^-53 */;
}

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/multijitter.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/multijitter.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_MULTIJITTER_H */
