/* tests/c/amalgamate_bits.c -- the same calls through the amalgamated header and through
 * the library, for tests/test_modules.py to compare bit for bit.
 * Built twice: with -DUSE_AMALGAMATION (one TU: #define MCWARP_IMPLEMENTATION and the
 * amalgamated mcwarp.h of "cosine cone", linked with -lm only) and without (the source tree's
 * headers, linked with libmcwarp.a).  Prints one line per call: status and an FNV-1a hash of
 * the output bytes, plus the first value in hex. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#ifdef USE_AMALGAMATION
#define MCWARP_IMPLEMENTATION
#include "mcwarp.h"
#else
#include "mcwarp/batch.h"
#include "mcwarp/cone.h"
#include "mcwarp/cosine.h"
#endif

#define N 1000

static uint64_t fnv(const void *p, size_t bytes) {
    const unsigned char *c = (const unsigned char *)p;
    uint64_t h = 1469598103934665603u;
    size_t i;
    for (i = 0; i < bytes; ++i) h = (h ^ c[i]) * 1099511628211u;
    return h;
}

static void show(const char *what, int status, const void *out, size_t bytes, double first) {
    printf("%s status %d hash %016llx first %a\n", what, status, (unsigned long long)fnv(out, bytes),
           first);
}

/* u in [0, 1)^2 from a 24-bit integer hash (exact in both precisions), plus the edges. */
static double uval(unsigned i) {
    uint32_t h = i * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    if (i == 0) return 0.0;
    if (i == 1) return 1.0 - 0x1p-24;
    return (double)(h >> 8) * 0x1p-24;
}

#define RUN(T, P)                                                                          \
    do {                                                                                   \
        static T u[2 * N], x[3 * N], pdf[N], back[2 * N];                                  \
        const T axis[3] = {(T)0.25, (T)-0.5, (T)0.75};                                     \
        const T half = (T)0.3;                                                             \
        unsigned i;                                                                        \
        int st;                                                                            \
        for (i = 0; i < 2 * N; ++i) u[i] = (T)uval(i);                                     \
        st = mcw_square_to_cosine_hemisphere_##P##_n(N, u, x);                             \
        show("cosine " #P, st, x, sizeof x, (double)x[3]);                                 \
        st = mcw_square_to_cosine_hemisphere_pdf_##P##_n(N, x, pdf);                       \
        show("cosine_pdf " #P, st, pdf, sizeof pdf, (double)pdf[1]);                       \
        st = mcw_cosine_hemisphere_to_square_##P##_n(N, x, back);                          \
        show("cosine_inv " #P, st, back, sizeof back, (double)back[2]);                    \
        st = mcw_square_to_uniform_cone_axis_##P##_n(N, u, half, axis, x);                 \
        show("cone_axis " #P, st, x, sizeof x, (double)x[3]);                              \
        st = mcw_square_to_uniform_cone_axis_pdf_##P##_n(N, x, half, axis, pdf);           \
        show("cone_axis_pdf " #P, st, pdf, sizeof pdf, (double)pdf[1]);                    \
        st = mcw_uniform_cone_axis_to_square_##P##_n(N, x, half, axis, back);              \
        show("cone_axis_inv " #P, st, back, sizeof back, (double)back[2]);                 \
        st = mcw_square_to_uniform_cone_##P##_n(N, u, (T)4.0, x); /* out of range */       \
        printf("cone_bad_half_angle " #P " status %d\n", st);                              \
        {                                                                                  \
            mcw_vec2_##P v = {(T)0.125, (T)0.625};                                         \
            mcw_vec3_##P w = mcw_square_to_cosine_hemisphere_##P(v);                       \
            printf("inline cosine " #P " %a %a %a\n", (double)w.x, (double)w.y, (double)w.z); \
        }                                                                                  \
    } while (0)

int main(void) {
    RUN(float, f32);
    RUN(double, f64);
    printf("registry %u warps\n", (unsigned)mcw_registry_size());
    return 0;
}
