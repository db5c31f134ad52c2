/* mcwarp/impl/points_isa.h -- instruction-set variants of the point-set kernels
 * (csrc/halton.c, csrc/sobol.c, csrc/pointsets.c), and the remainder by multiplication
 * they use; internal to those files (and their test, tests/c/test_pointsets.c).
 *
 * A hot loop is written once as a macro X(isa, attr) and instantiated for each level by
 * MCW__POINTS_VARIANTS(X): name##_portable (the build's own flags), and where the library
 * dispatches (x86-64 with GCC or Clang, as impl/batch_macros.h decides) name##_avx2 and
 * name##_avx512 (function target attributes, so one build runs on any x86-64).  The loops
 * do only integer operations and unfused double multiplies and adds in a fixed order (the
 * build pins -ffp-contract=off), so every level returns the same bits
 * (tests/c/test_pointsets.c runs each level the CPU has and compares).  The level is the
 * library's: mcw__isa_level() (mcw_isa_get, MCWARP_ISA, mcw_isa_set; mcwarp/batch.h).
 */
#ifndef MCWARP_POINTS_ISA_H
#define MCWARP_POINTS_ISA_H

#include <stdint.h>

#include "mcwarp/batch.h"

#if !defined(MCW_NO_DISPATCH) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MCW__POINTS_X86 1
#define MCW__PATTR_PORTABLE
#define MCW__PATTR_AVX2 __attribute__((target("avx2")))
/* AVX-512 F, VL, BW (and DQ for the kernels that multiply 64-bit lanes: with DQ, GCC also
 * widens 32 x 32-bit multiplies through vpmullq, which is slower than vpmuludq).  The
 * level is only chosen where the CPU has all four (mcw_isa_supported). */
#if defined(__clang__)
#define MCW__PATTR_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw")))
#define MCW__PATTR_AVX512DQ __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq")))
#else /* GCC: full-width vectors (its generic tuning may otherwise prefer 256 bits) */
#define MCW__PATTR_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw,prefer-vector-width=512")))
#define MCW__PATTR_AVX512DQ \
    __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,prefer-vector-width=512")))
#endif
#define MCW__POINTS_VARIANTS(X)                                                             \
    X(portable, MCW__PATTR_PORTABLE)                                                        \
    X(avx2, MCW__PATTR_AVX2)                                                                \
    X(avx512, MCW__PATTR_AVX512)
#define MCW__POINTS_VARIANTS_DQ(X)                                                          \
    X(portable, MCW__PATTR_PORTABLE)                                                        \
    X(avx2, MCW__PATTR_AVX2)                                                                \
    X(avx512, MCW__PATTR_AVX512DQ)
#else
#define MCW__POINTS_X86 0
#define MCW__POINTS_VARIANTS(X) X(portable, )
#define MCW__POINTS_VARIANTS_DQ(X) X(portable, )
#endif

/* Exact x mod b for every 32-bit x, 2 <= b < 2^31: the quotient by a multiply-high
 * (T. Granlund and P. Montgomery, "Division by invariant integers using multiplication",
 * PLDI 1994, fig. 4.1): with l = ceil(log2 b) and m = floor(2^32 (2^l - b) / b) + 1,
 * t = mulhi(m, x), x div b = (t + ((x - t) >> 1)) >> (l - 1). */
static inline uint32_t mcw__mod_u32(uint32_t x, uint32_t b, uint32_t m, unsigned s) {
    uint32_t t = (uint32_t)(((uint64_t)x * m) >> 32);
    return x - ((t + ((x - t) >> 1)) >> s) * b;
}

static inline void mcw__mod_magic(uint32_t b, uint32_t *m, unsigned *s) {
    unsigned l = 0;
    while (((uint64_t)1 << l) < b) ++l;
    *m = (uint32_t)(((((uint64_t)1 << l) - b) << 32) / b + 1u);
    *s = l - 1u;
}

/* The level the point-set kernels use now: the library's (MCW_ISA_PORTABLE, _AVX2, _AVX512). */
static inline int mcw__points_isa(void) {
    return mcw__isa_level();
}

/* name##_avx512, _avx2 or _portable (declared by MCW__POINTS_VARIANTS) for a level. */
#if MCW__POINTS_X86
#define MCW__POINTS_PICK(name, level)                                                       \
    ((level) == MCW_ISA_AVX512 ? name##_avx512                                            \
     : (level) == MCW_ISA_AVX2 ? name##_avx2                                              \
                                 : name##_portable)
#else
#define MCW__POINTS_PICK(name, level) ((void)(level), name##_portable)
#endif

#endif /* MCWARP_POINTS_ISA_H */
