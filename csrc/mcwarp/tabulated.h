/* mcwarp/tabulated.h -- tabulated distributions in caller-provided memory: a piecewise-
 * constant 1-D distribution, a piecewise-linear one, a 2-D one (marginal over rows and a
 * conditional per row) and a Walker-Vose alias table.
 *
 * No malloc: for each kind, mcw_<kind>_size_<f32|f64>_n(n[, m]) says how many bytes the
 * table needs (0 for an empty or too large table), the caller provides them (8-byte
 * aligned), mcw_<kind>_build_<f32|f64>_n(mem, size, weights, ...) fills them and returns
 * an mcw_status, and the static inline functions below sample, evaluate and invert the
 * table.  The builders and the batch forms (`_n`) are compiled (csrc/tabulated.c, declared
 * in mcwarp/batch.h); a header-only user calls the inline builders mcw_<kind>_build_<p>.
 *
 * A table is a 96-byte header (mcw_table_header: kind tag, counts, support, integral)
 * followed by plain arrays of the table's real type (and, for the alias table, 32-bit
 * indices), so it can be copied, stored and reloaded byte for byte (Python pickles it).
 *
 * Choices common to every kind (see the doc comments for the formulas):
 *  - Sums and cumulative sums are built in float64 with Neumaier's compensated summation,
 *    of the weights divided by the largest one (so 1e-30 next to 1e30, or 1e300 weights,
 *    neither underflow nor overflow), whatever the table's precision; the cdf is then
 *    rounded once to the table's precision.
 *  - The density a table reports is the one its sampler draws from: a bin's probability is
 *    the difference of the *stored* cdf values, not the weight, so a float32 table of 10^6
 *    bins (whose stored cdf steps carry a relative error up to ~6 %) still has pdf equal
 *    to the sampling density.  A bin whose stored width is 0 (a zero weight, or a weight
 *    below the cdf's resolution, e.g. 1e-30 after 1e30) has pdf 0 and is never sampled.
 *  - Sampling finds the largest i with cdf[i] <= u for u clamped to [0, 1 - ulp], with
 *    cdf[0] = 0 and cdf[n] = 1 exactly, so cdf[i] <= u < cdf[i+1]: never a zero-width bin,
 *    and no `u * sum == sum` overflow into a bin past the end.  The same u gives the bin
 *    and, remapped to (u - cdf[i]) / (cdf[i+1] - cdf[i]), the position in it.  A produced
 *    point is stepped by ulps until the pdf's own bin lookup finds the sampled bin (so
 *    rounding never puts a sample in a neighbouring zero-weight bin), and its pdf is > 0.
 *  - The contract of every table a builder accepts (all four kinds, both precisions; held
 *    by the fuzz_tabulated harness, with no tolerance): a sample of u in [0, 1] lies in
 *    the support, has a finite pdf (pmf) > 0 and an inverse in [0, 1).  Hence: a positive
 *    weight whose density or pmf underflows in the table's precision (a weight 1e-44 of
 *    the largest, or a tiny probability over a huge interval) reports at least the
 *    smallest normal number (piecewise-linear end densities that round to 0 are stored as
 *    the smallest subnormal; alias pmfs are floored); and the 1-D builders refuse
 *    (MCW_ERR_RANGE) an interval whose bins (b - a) / n are narrower than 4 spacings of
 *    the precision's numbers at max(|a|, |b|) (e.g. float32 [0, 1] allows up to 2^22
 *    bins, [1e6, 1e6 + 1] 4 bins; float64 [0, 1] any count), where several bins would
 *    share one representable point and a sample's pdf lookup could miss its bin.
 */
#ifndef MCWARP_TABULATED_H
#define MCWARP_TABULATED_H

#include <float.h>

#include "mcwarp/common.h"
#ifdef __cplusplus
extern "C" {
#endif

/** The header every table starts with (precision-independent; 96 bytes). */
typedef struct mcw_table_header {
    uint64_t tag;    /* MCW_TABLE_TAG(kind, precision): what built this memory */
    uint64_t n;      /* bins (1-D, alias), nodes (linear), columns (2-D) */
    uint64_t m;      /* rows (2-D), 1 otherwise */
    uint64_t bytes;  /* the table's size in bytes, as mcw_<kind>_size returned it */
    double a, b;     /* support [a, b] (1-D kinds); [0, 1] for 2-D; 0, n for alias */
    double scale;    /* bins (segments) per unit length: n / (b - a) */
    double width;    /* bin (segment) width: (b - a) / n */
    double integral; /* integral of the weight function (see each builder) */
    double reserved[3];
} mcw_table_header;

#define MCW_TABLE_HEADER_BYTES 96u
/** Largest count of bins, nodes, rows or columns of a table (alias indices are 32-bit). */
#define MCW_TABLE_MAX_N 0xffffffffu
#define MCW_TABLE_KIND_1D 1u
#define MCW_TABLE_KIND_1D_LINEAR 2u
#define MCW_TABLE_KIND_2D 3u
#define MCW_TABLE_KIND_ALIAS 4u
#define MCW_TABLE_TAG(kind, prec) \
    ((UINT64_C(0x4d435754) << 32) | ((uint64_t)(kind) << 8) | (uint64_t)(prec))

/* Bytes of a table: the header plus `reals` reals of `real_size` bytes plus `indices`
 * 32-bit indices, rounded up to a multiple of 8; 0 if the count overflows. */
static inline size_t mcw__tab_bytes(size_t reals, size_t real_size, size_t indices) {
    size_t limit = ((size_t)-1 - MCW_TABLE_HEADER_BYTES - 8u) / 2u;
    if (reals > limit / real_size || indices > limit / 4u) return 0;
    if (reals * real_size > limit - indices * 4u) return 0;
    return (MCW_TABLE_HEADER_BYTES + reals * real_size + indices * 4u + 7u) & ~(size_t)7u;
}

/* The status of a builder's memory checks (see each builder). */
static inline int mcw__tab_memory(void *mem, size_t size, size_t need) {
    if (!mem) return MCW_ERR_NULL;
    if (need == 0) return MCW_ERR_SIZE;
    if (size < need || ((uintptr_t)mem & 7u) != 0) return MCW_ERR_TABLE;
    return MCW_OK;
}

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/tabulated.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/tabulated.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_TABULATED_H */
