/* mcwarp/impl/points_isa.h -- instruction-set variants of the point-set kernels
 * (csrc/halton.c, csrc/sobol.c), and the remainder by multiplication they use; internal
 * to those files (and their test, tests/c/test_pointsets.c).
 *
 * A hot loop is written once as a macro MCW__X(name, attr) and instantiated for each level
 * by MCW__POINTS_VARIANTS(MCW__X): name##_portable (the build's own flags), and on x86 with
 * GCC or Clang name##_avx2 and name##_avx512 (function target attributes, so one build
 * runs on any x86-64).  The loops do only integer operations and unfused double
 * multiplies and adds in a fixed order (the build pins -ffp-contract=off), so every level
 * returns the same bits (tests/c/test_pointsets.c runs each level the CPU has and compares).
 * mcw__points_isa() is the level to use now: MCWARP_ISA=portable|avx2|avx512 if set and
 * supported, else the best the CPU has.  (When the library-wide dispatch, mcw_isa_get() of
 * mcwarp/batch.h, is in, this function returns that instead.)
 */
#ifndef MCWARP_POINTS_ISA_H
#define MCWARP_POINTS_ISA_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__)) && \
    !defined(MCW_NO_ISA_VARIANTS)
#define MCW__POINTS_X86 1
#define MCW__ATTR_PORTABLE
#define MCW__ATTR_AVX2 __attribute__((target("avx2")))
/* AVX-512 F, VL, BW (and DQ for the kernels that multiply 64-bit lanes: with DQ, GCC also
 * widens 32 x 32-bit multiplies through vpmullq, which is slower than vpmuludq). */
#if defined(__clang__)
#define MCW__ATTR_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw")))
#define MCW__ATTR_AVX512DQ __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq")))
#else /* GCC: full-width vectors (its generic tuning may otherwise prefer 256 bits) */
#define MCW__ATTR_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw,prefer-vector-width=512")))
#define MCW__ATTR_AVX512DQ \
    __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,prefer-vector-width=512")))
#endif
#define MCW__POINTS_VARIANTS(X)                                                             \
    X(portable, MCW__ATTR_PORTABLE)                                                         \
    X(avx2, MCW__ATTR_AVX2)                                                                 \
    X(avx512, MCW__ATTR_AVX512)
#define MCW__POINTS_VARIANTS_DQ(X)                                                          \
    X(portable, MCW__ATTR_PORTABLE)                                                         \
    X(avx2, MCW__ATTR_AVX2)                                                                 \
    X(avx512, MCW__ATTR_AVX512DQ)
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

/* Levels, numbered as mcwarp/batch.h's MCW_ISA_PORTABLE, _AVX2, _AVX512. */
#define MCW__PISA_PORTABLE 0
#define MCW__PISA_AVX2 1
#define MCW__PISA_AVX512 2

/* Whether this build and CPU can run a level. */
static inline int mcw__points_isa_supported(int level) {
#if MCW__POINTS_X86
    __builtin_cpu_init();
    if (level == MCW__PISA_AVX2) return __builtin_cpu_supports("avx2") != 0;
    if (level == MCW__PISA_AVX512)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
#endif
    return level == MCW__PISA_PORTABLE;
}

/* The level the point-set kernels use now. */
static inline int mcw__points_isa(void) {
    const char *e = getenv("MCWARP_ISA");
    int level;
    if (e) {
        level = !strcmp(e, "portable") ? MCW__PISA_PORTABLE
              : !strcmp(e, "avx2")     ? MCW__PISA_AVX2
              : !strcmp(e, "avx512")   ? MCW__PISA_AVX512
                                       : -1;
        if (level >= 0 && mcw__points_isa_supported(level)) return level;
    }
    for (level = MCW__PISA_AVX512; level > MCW__PISA_PORTABLE; --level)
        if (mcw__points_isa_supported(level)) return level;
    return MCW__PISA_PORTABLE;
}

/* name##_avx512, _avx2 or _portable (declared by MCW__POINTS_VARIANTS) for a level. */
#if MCW__POINTS_X86
#define MCW__POINTS_PICK(name, level)                                                       \
    ((level) == MCW__PISA_AVX512 ? name##_avx512                                            \
     : (level) == MCW__PISA_AVX2 ? name##_avx2                                              \
                                 : name##_portable)
#else
#define MCW__POINTS_PICK(name, level) ((void)(level), name##_portable)
#endif

#endif /* MCWARP_POINTS_ISA_H */
