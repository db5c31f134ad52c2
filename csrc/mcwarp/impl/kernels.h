/* mcwarp/impl/kernels.h -- instantiate the batch kernels of one module in both precisions.
 * A module source defines MCW__MODULE_REGISTRY (its MCW_REGISTRY_<MODULE> list), and
 * MCW__MODULE_FUNCTIONS (its MCW_FUNCTIONS_<MODULE> list) if it has functions that are not
 * warps, and includes its header, mcwarp/batch.h and then this file. */
#if MCW__DISPATCH && !defined(MCW__STREAM_DEFINED)
#define MCW__STREAM_DEFINED
#include <immintrin.h>
#include <stdint.h>
#include <string.h>
/* Copy `bytes` from src to dst, the 16/32/64-byte-aligned middle of dst by non-temporal
 * stores (the ends by memcpy).  Values are moved, never changed: every level the same. */
#define MCW__STREAM_BODY(width, type, loadu, stream)                                         \
    {                                                                                        \
        unsigned char *d = (unsigned char *)dst;                                             \
        const unsigned char *s = (const unsigned char *)src;                                 \
        size_t head = (size_t)(-(uintptr_t)d & (width - 1));                                 \
        if (head > bytes) head = bytes;                                                      \
        memcpy(d, s, head);                                                                  \
        d += head, s += head, bytes -= head;                                                 \
        for (; bytes >= width; d += width, s += width, bytes -= width)                       \
            stream((type *)(void *)d, loadu((const type *)(const void *)s));                 \
        memcpy(d, s, bytes);                                                                 \
    }
static inline void mcw__stream_portable(void *dst, const void *src, size_t bytes)
    MCW__STREAM_BODY(16, __m128i, _mm_loadu_si128, _mm_stream_si128)
static inline MCW__ATTR_AVX2 void mcw__stream_avx2(void *dst, const void *src, size_t bytes)
    MCW__STREAM_BODY(32, __m256i, _mm256_loadu_si256, _mm256_stream_si256)
static inline MCW__ATTR_AVX512 void mcw__stream_avx512(void *dst, const void *src, size_t bytes)
    MCW__STREAM_BODY(64, __m512i, _mm512_loadu_si512, _mm512_stream_si512)
#endif

#ifndef MCW__MODULE_FUNCTIONS
#define MCW__MODULE_FUNCTIONS(F)
#endif
#ifndef MCW_NO_F32 /* MCW_NO_F32 / MCW_NO_F64 leave a precision out (make lib PRECISIONS=...) */
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#ifndef MCW__SOA_HELPERS_F32 /* once per translation unit (several modules in one: amalgamation) */
#define MCW__SOA_HELPERS_F32
MCW__ISA_VARIANTS(MCW__SOA_HELPERS, ())
#endif
MCW__MODULE_REGISTRY(MCW__KERNELS)
MCW__MODULE_FUNCTIONS(MCW__FKERNELS)
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#ifndef MCW__SOA_HELPERS_F64 /* once per translation unit (several modules in one: amalgamation) */
#define MCW__SOA_HELPERS_F64
MCW__ISA_VARIANTS(MCW__SOA_HELPERS, ())
#endif
MCW__MODULE_REGISTRY(MCW__KERNELS)
MCW__MODULE_FUNCTIONS(MCW__FKERNELS)
#include "mcwarp/impl/prec_end.h"
#endif
#undef MCW__MODULE_REGISTRY
#undef MCW__MODULE_FUNCTIONS
