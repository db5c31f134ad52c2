/* tests/c/test_edges.c -- semantics at the edges of the C API, for every registry warp in
 * both precisions (issue 11, item 4; docs/robustness.md tables them, tests/test_edges.py is
 * the Python side).
 *
 * - u: -0.0, 0 and 1.0 are valid (MCW_OK); one ulp below 0 or above 1, NaN and +-Inf give
 *   MCW_ERR_INPUT with every output still written (a sentinel is overwritten) and the
 *   other points of the batch unchanged; outside [0, 1] the forward maps clamp, so one
 *   ulp outside gives the point of the edge, bit for bit.
 * - pdf and inverse: NaN/Inf points give MCW_ERR_INPUT, every output written.  Directions
 *   (domain sphere/hemisphere) must be unit vectors, | |w|^2 - 1 | <= MCW_UNIT_TOLERANCE
 *   (2^-10): beyond it the scalar pdf is 0 and the inverse NaN, the batch kernel writes
 *   the same and returns MCW_ERR_INPUT; within it (2^-11) all is as usual; float32 outputs
 *   widened to double are accepted by the float64 functions.
 * - parameters: NaN or Inf in any parameter gives MCW_ERR_PARAM - id and nothing is written
 *   (x_max = Inf is valid: no truncation).
 * - NULL with n > 0: MCW_ERR_NULL; n = 0: MCW_OK whatever the pointers; n as large as
 *   2^32 is not truncated (NULL still refused); n * 3 * sizeof(T) beyond size_t:
 *   MCW_ERR_SIZE (nothing is read).
 * - out == in (in place) when the output has no more values per point than the input:
 *   the same bits as a separate output (each block is read before it is written), also for
 *   an output large enough for non-temporal stores.
 * - More than 2^31 points: one call over 2^31 + 2^20 + 77 points of interval_to_tent_pdf_f32
 *   in memory that aliases a 4 MiB buffer over and over (memfd mapped repeatedly; Linux),
 *   status MCW_OK and the right values: an index that wrapped at 2^31 would read or
 *   write outside the mapping.
 * Prints "N passed, N failed".
 */
#if defined(__linux__)
#define _GNU_SOURCE /* memfd_create, MAP_FIXED */
#endif
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mcwarp/batch.h"
#include "mcwarp/cone.h"
#include "mcwarp/cosine.h"
#include "mcwarp/disk.h"
#include "mcwarp/hg.h"
#include "mcwarp/microfacet.h"
#include "mcwarp/pcg32.h"
#include "mcwarp/phong.h"
#include "mcwarp/profile.h"
#include "mcwarp/rectangle.h"
#include "mcwarp/sphere.h"
#include "mcwarp/triangle.h"
#include "mcwarp/vmf.h"

#include "check.h"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#define NPTS 1000

#include "test_params.h"

#define CATT(a, b) MCW__CAT_(a, b)
#define PLOC(name, size)                                                                     \
    static const double name##_td[size] = TEST_##name;                                       \
    MCW_T name##_tb[size], name##_nb[size];                                                  \
    MCW__CATT_P(name) name##_s;                                                              \
    {                                                                                        \
        int k_;                                                                              \
        for (k_ = 0; k_ < size; ++k_) name##_tb[k_] = name##_nb[k_] = (MCW_T)name##_td[k_];  \
    }                                                                                        \
    check(MCW_FN(mcw__param_##name)(PVAL_##size(name##_tb), &name##_s) == 0,                 \
          "the test value of " #name " is valid", wname);
#define MCW__CATT_P(name) CATT(MCW__PTYPE_, name)
#define BARG(name, size) , PVAL_##size(name##_tb)
#define SARG(name, size) , name##_s
/* the argument list with parameter `which` replaced by its copy holding `bad` first */
#define NARG(name, size) , (which == MCW__PID_##name ? PVAL_##size(name##_nb) : PVAL_##size(name##_tb))
#define PARAM_ID(name, size) MCW__PID_##name,
#define SETBAD(name, size)                                                                   \
    name##_nb[0] = (MCW_T)name##_td[0];                                                      \
    if (which == MCW__PID_##name) name##_nb[0] = bad;

#define PREC_NAME_32 "f32"
#define PREC_NAME_64 "f64"
#define IS_DIR_sphere 1
#define IS_DIR_hemisphere 1
#define IS_DIR_interval 0
#define IS_DIR_symmetric_interval 0
#define IS_DIR_half_line 0
#define IS_DIR_line 0
#define IS_DIR_square 0
#define IS_DIR_symmetric_square 0
#define IS_DIR_plane 0
#define IS_DIR_disk 0
#define IS_DIR_triangle 0
#define IS_DIR_triangle_3d 0

/* A value no kernel writes: a NaN with a payload. */
#define SENTINEL_BITS_32 0x7fc0beefu
#define SENTINEL_BITS_64 0x7ff800000000beefull

/* Directions must be unit vectors (warps of domain sphere / hemisphere only). */
#define DIRCHECK_0(stem, inverse, params)
#define DIRCHECK_1(stem, inverse, params)                                                    \
    {                                                                                         \
            static const double scale[] = {2.0, 0.0, 1.0009765625 * 1.0009765625, 0.99, 1e30}; \
            for (i = 0; i < 5; ++i) {                                                         \
                MCW_VEC3 w = MCW_FN(mcw__load3)(x + 3), wb;                                   \
                MCW_VEC2 back;                                                                \
                MCW_T s = (MCW_T)scale[i];                                                    \
                wb = MCW_FN(mcw_make_vec3)(w.x * s, w.y * s, w.z * s);                        \
                check(MCW_FN(mcw_##stem##_pdf)(wb params(SARG)) == 0, "scalar pdf of a non-unit w is 0", wname); \
                back = MCW_FN(mcw_##inverse)(wb params(SARG));                                \
                check(isnan(back.x) && isnan(back.y), "scalar inverse of a non-unit w is NaN", wname); \
                memcpy(y, x, sizeof(MCW_T) * 9);                                              \
                MCW_FN(mcw__store3)(y + 3, wb);                                               \
                check(MCW_FN_N(mcw_##stem##_pdf)(3, y params(BARG), p) == MCW_ERR_INPUT && p[1] == 0 && \
                          p[0] > 0 && p[2] > 0, "batch pdf: MCW_ERR_INPUT, 0 at the non-unit w only", wname); \
                check(MCW_FN_N(mcw_##inverse)(3, y params(BARG), v) == MCW_ERR_INPUT && isnan(v[2]) && \
                          isnan(v[3]) && isfinite(v[0]) && isfinite(v[5]),                    \
                      "batch inverse: MCW_ERR_INPUT, NaN at the non-unit w only", wname);     \
            }                                                                                 \
            /* within the tolerance (|w|^2 - 1 = 2^-11): accepted */                          \
            for (i = 0; i < NPTS * 3; ++i) y[i] = x[i] * (MCW_T)1.000244110827527; /* sqrt(1 + 2^-11) */ \
            check(MCW_FN_N(mcw_##stem##_pdf)(NPTS, y params(BARG), p) == MCW_OK, "|w|^2 - 1 = 2^-11 accepted by the pdf", wname); \
            check(MCW_FN_N(mcw_##inverse)(NPTS, y params(BARG), v) == MCW_OK, "... and the inverse", wname); \
    }

/* Outputs written since the sentinel fill: none of the m values still holds it. */
#define EDGE_ENTRY(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref)  \
    static void MCW_FN(fill_##stem)(MCW_T *p, size_t m) {                                     \
        size_t k;                                                                             \
        for (k = 0; k < m; ++k) p[k] = MCW_FN(mcw__from_bits)(CATT(SENTINEL_BITS_, MCW_PREC)); \
    }                                                                                         \
    static int MCW_FN(written_##stem)(const MCW_T *p, size_t m) {                             \
        size_t k;                                                                             \
        for (k = 0; k < m; ++k)                                                               \
            if (MCW_FN(mcw__bits)(p[k]) == CATT(SENTINEL_BITS_, MCW_PREC)) return 0;          \
        return 1;                                                                             \
    }                                                                                         \
    static int MCW_FN(untouched_##stem)(const MCW_T *p, size_t m) {                           \
        size_t k;                                                                             \
        for (k = 0; k < m; ++k)                                                               \
            if (MCW_FN(mcw__bits)(p[k]) != CATT(SENTINEL_BITS_, MCW_PREC)) return 0;          \
        return 1;                                                                             \
    }                                                                                         \
    static void MCW_FN(edge_##stem)(void) {                                                   \
        static MCW_T u[NPTS * 2], x[NPTS * 3], p[NPTS], v[NPTS * 2], y[NPTS * 3], q[NPTS * 3]; \
        const char *wname = #stem " (" CATT(PREC_NAME_, MCW_PREC) ")";                        \
        const MCW_T below0 = -MCW_FN(mcw__from_bits)(1), above1 = MCW_R(1.0) + MCW_EPS;       \
        const MCW_T edge_in[] = {MCW_R(-0.0), MCW_R(0.0), MCW_R(1.0)};                        \
        MCW_T bad_u[5];                                                                       \
        int i, k, st, ok;                                                                     \
        params(PLOC)                                                                          \
        bad_u[0] = below0, bad_u[1] = above1, bad_u[2] = MCW_NAN, bad_u[3] = (MCW_T)INFINITY; \
        bad_u[4] = -(MCW_T)INFINITY;                                                          \
        {   /* valid points: u of a PCG32 stream */                                           \
            mcw_pcg32 rng;                                                                    \
            mcw_pcg32_seed(&rng, 17u, 3u);                                                    \
            for (i = 0; i < NPTS * din; ++i) u[i] = (MCW_T)mcw_pcg32_next_f32(&rng);          \
        }                                                                                     \
        check(MCW_FN_N(mcw_##stem)(NPTS, u params(BARG), x) == MCW_OK, "forward status", wname); \
        /* u edges: -0.0, 0, 1 valid; one ulp outside, NaN, Inf flagged, all written */      \
        for (k = 0; k < din; ++k) {                                                           \
            MCW_T ub[2] = {MCW_R(0.5), MCW_R(0.5)}, xe[3], xc[3];                             \
            for (i = 0; i < 3; ++i) {                                                         \
                ub[k] = edge_in[i];                                                           \
                st = MCW_FN_N(mcw_##stem)(1, ub params(BARG), xe);                            \
                ok = st == MCW_OK;                                                            \
                for (st = 0; st < dout; ++st) ok &= isfinite(xe[st]);                         \
                check(ok, "u = -0.0, 0 or 1: MCW_OK, finite", wname);                         \
            }                                                                                 \
            for (i = 0; i < 5; ++i) {                                                         \
                MCW_T ua[3 * 2];                                                              \
                MCW_FN(fill_##stem)(y, 3 * dout);                                             \
                memcpy(ua, u, sizeof ua);                                                     \
                ua[din + k] = bad_u[i]; /* the middle point of three */                       \
                st = MCW_FN_N(mcw_##stem)(3, ua params(BARG), y);                             \
                check(st == MCW_ERR_INPUT, "u outside [0, 1] or not finite: MCW_ERR_INPUT", wname); \
                check(MCW_FN(written_##stem)(y, 3 * dout), "... and every output written", wname); \
                check(memcmp(y, x, sizeof(MCW_T) * dout) == 0 &&                              \
                          memcmp(y + 2 * dout, x + 2 * dout, sizeof(MCW_T) * dout) == 0,      \
                      "... and the other points unchanged", wname);                           \
                if (i < 2) { /* one ulp outside: clamped to the edge, bit for bit */          \
                    ub[0] = ua[din], ub[1] = ua[din + din - 1];                               \
                    ub[k] = i == 0 ? MCW_R(0.0) : MCW_R(1.0);                                 \
                    MCW_FN_N(mcw_##stem)(1, ub params(BARG), xc);                             \
                    check(memcmp(xc, y + dout, sizeof(MCW_T) * dout) == 0,                    \
                          "one ulp outside [0, 1] gives the point of the edge", wname);       \
                }                                                                             \
            }                                                                                 \
        }                                                                                     \
        /* pdf / inverse at NaN and Inf: flagged, all written */                              \
        for (i = 2; i < 5; ++i) {                                                             \
            memcpy(y, x, sizeof(MCW_T) * 3 * dout);                                           \
            y[dout + dout - 1] = bad_u[i];                                                    \
            MCW_FN(fill_##stem)(q, 3 * din);                                                  \
            check(MCW_FN_N(mcw_##stem##_pdf)(3, y params(BARG), p) == MCW_ERR_INPUT, "pdf of NaN/Inf: MCW_ERR_INPUT", wname); \
            check(isfinite(p[0]) && isfinite(p[2]), "... the other pdfs finite", wname);      \
            check(MCW_FN_N(mcw_##inverse)(3, y params(BARG), q) == MCW_ERR_INPUT, "inverse of NaN/Inf: MCW_ERR_INPUT", wname); \
            check(MCW_FN(written_##stem)(q, 3 * din), "... every output written", wname);     \
        }                                                                                     \
        CATT(DIRCHECK_, CATT(IS_DIR_, domain))(stem, inverse, params)                         \
        {   /* NaN and Inf in every parameter: MCW_ERR_PARAM - id, nothing written */         \
            int ids[] = {params(PARAM_ID) - 1}, j, b;                                         \
            for (j = 0; ids[j] >= 0; ++j) {                                                   \
                int which = ids[j];                                                           \
                for (b = 0; b < 3; ++b) {                                                     \
                    MCW_T bad = b == 0 ? MCW_NAN : b == 1 ? (MCW_T)INFINITY : -(MCW_T)INFINITY; \
                    int expect = MCW_ERR_PARAM - which;                                       \
                    (void)bad;                                                                \
                    params(SETBAD)                                                            \
                    if (which == MCW__PID_x_max && b == 1) expect = MCW_OK; /* no truncation */ \
                    MCW_FN(fill_##stem)(y, 3 * dout);                                         \
                    check(MCW_FN_N(mcw_##stem)(3, u params(NARG), y) == expect, "NaN/Inf parameter: its status", wname); \
                    if (expect != MCW_OK) check(MCW_FN(untouched_##stem)(y, 3 * dout), "... nothing written", wname); \
                    check(MCW_FN_N(mcw_##stem##_pdf)(3, x params(NARG), p) == expect, "... pdf", wname); \
                    check(MCW_FN_N(mcw_##inverse)(3, x params(NARG), v) == expect, "... inverse", wname); \
                }                                                                             \
            }                                                                                 \
        }                                                                                     \
        /* NULL, n = 0, huge n */                                                             \
        check(MCW_FN_N(mcw_##stem)(5, u params(BARG), NULL) == MCW_ERR_NULL, "NULL out", wname); \
        check(MCW_FN_N(mcw_##stem##_pdf)(5, NULL params(BARG), p) == MCW_ERR_NULL, "NULL pdf in", wname); \
        check(MCW_FN_N(mcw_##stem##_pdf)(5, x params(BARG), NULL) == MCW_ERR_NULL, "NULL pdf out", wname); \
        check(MCW_FN_N(mcw_##inverse)(5, NULL params(BARG), v) == MCW_ERR_NULL, "NULL inverse in", wname); \
        check(MCW_FN_N(mcw_##stem##_pdf)(0, NULL params(BARG), NULL) == MCW_OK, "n = 0", wname); \
        check(MCW_FN_N(mcw_##inverse)(0, NULL params(BARG), NULL) == MCW_OK, "n = 0", wname); \
        check(MCW_FN_N(mcw_##stem)((size_t)1 << 31, NULL params(BARG), NULL) == MCW_ERR_NULL && \
                  (sizeof(size_t) < 8 ||                                                      \
                   MCW_FN_N(mcw_##stem)((size_t)1 << (sizeof(size_t) < 8 ? 0 : 32), NULL params(BARG), NULL) == MCW_ERR_NULL), \
              "n = 2^31, 2^32: not truncated (NULL refused)", wname);                         \
        {                                                                                     \
            size_t big[] = {SIZE_MAX, SIZE_MAX / 3 + 1, SIZE_MAX / (3 * sizeof(MCW_T)) + 1};  \
            for (i = 0; i < 3; ++i) {                                                         \
                check(MCW_FN_N(mcw_##stem)(big[i], u params(BARG), y) == MCW_ERR_SIZE, "n * dim overflows: MCW_ERR_SIZE", wname); \
                check(MCW_FN_N(mcw_##stem##_pdf)(big[i], x params(BARG), p) == MCW_ERR_SIZE, "... pdf", wname); \
                check(MCW_FN_N(mcw_##inverse)(big[i], x params(BARG), v) == MCW_ERR_SIZE, "... inverse", wname); \
            }                                                                                 \
        }                                                                                     \
        /* in place (out == in) where the output is no wider than the input */               \
        MCW_FN_N(mcw_##stem##_pdf)(NPTS, x params(BARG), p);                                  \
        memcpy(y, x, sizeof(MCW_T) * NPTS * dout);                                            \
        check(MCW_FN_N(mcw_##stem##_pdf)(NPTS, y params(BARG), y) == MCW_OK &&                \
                  memcmp(y, p, sizeof(MCW_T) * NPTS) == 0, "pdf in place == pdf", wname);     \
        if (din <= dout) {                                                                    \
            MCW_FN_N(mcw_##inverse)(NPTS, x params(BARG), v);                                 \
            memcpy(y, x, sizeof(MCW_T) * NPTS * dout);                                        \
            check(MCW_FN_N(mcw_##inverse)(NPTS, y params(BARG), y) == MCW_OK &&               \
                      memcmp(y, v, sizeof(MCW_T) * NPTS * din) == 0, "inverse in place == inverse", wname); \
        }                                                                                     \
        if (dout <= din) {                                                                    \
            memcpy(y, u, sizeof(MCW_T) * NPTS * din);                                         \
            check(MCW_FN_N(mcw_##stem)(NPTS, y params(BARG), y) == MCW_OK &&                  \
                      memcmp(y, x, sizeof(MCW_T) * NPTS * dout) == 0, "forward in place == forward", wname); \
        }                                                                                     \
    }
#define CALL_EDGE(stem, ...) MCW_FN(edge_##stem)();

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(EDGE_ENTRY)
static void MCW_FN(edges)(void) { MCW_REGISTRY(CALL_EDGE) }
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(EDGE_ENTRY)
static void MCW_FN(edges)(void) { MCW_REGISTRY(CALL_EDGE) }
#include "mcwarp/impl/prec_end.h"

/* In place over an output large enough for the non-temporal stores (>= 4 MiB). */
static void in_place_streaming(void) {
    size_t n = (size_t)1 << 20, i;
    double *u = malloc(n * 2 * sizeof *u), *x = malloc(n * 2 * sizeof *x);
    mcw_pcg32 rng;
    if (!u || !x) {
        check(0, "allocate 32 MiB", "in place, streaming");
        free(u), free(x);
        return;
    }
    mcw_pcg32_seed(&rng, 5u, 5u);
    for (i = 0; i < 2 * n; ++i) u[i] = mcw_pcg32_next_f64(&rng);
    check(mcw_square_to_uniform_disk_concentric_f64_n(n, u, x) == MCW_OK, "status", "in place, streaming");
    check(mcw_square_to_uniform_disk_concentric_f64_n(n, u, u) == MCW_OK && memcmp(u, x, n * 2 * sizeof *u) == 0,
          "16 MiB in place == separate output", "in place, streaming");
    free(u), free(x);
}

/* One call over more than 2^31 points, in aliased memory: a 4 MiB memfd mapped again and
 * again, read-only for the input and (another memfd) writable for the output. */
static void more_than_2_31_points(void) {
#if defined(__linux__) && SIZE_MAX > 0xffffffffu
    const size_t chunk = (size_t)4 << 20, per = chunk / sizeof(float);
    const size_t n = ((size_t)1 << 31) + ((size_t)1 << 20) + 77;
    const size_t span = (n * sizeof(float) + chunk - 1) / chunk * chunk;
    int fin = memfd_create("mcwarp-in", 0), fout = memfd_create("mcwarp-out", 0), ok = 1, st;
    unsigned char *in = NULL, *out = NULL;
    float *ref = malloc(chunk);
    size_t off, i;
    double t0 = (double)clock();
    if (fin < 0 || fout < 0 || !ref || ftruncate(fin, (off_t)chunk) || ftruncate(fout, (off_t)chunk)) {
        check(0, "memfd_create / ftruncate", "n > 2^31");
        return;
    }
    {   /* the input pattern: x in [0, 1), point k of each chunk */
        float *p = mmap(NULL, chunk, PROT_READ | PROT_WRITE, MAP_SHARED, fin, 0);
        ok = p != MAP_FAILED;
        for (i = 0; ok && i < per; ++i) p[i] = (float)i / (float)per;
        if (ok) check(mcw_interval_to_tent_pdf_f32_n(per, p, ref) == MCW_OK, "reference", "n > 2^31");
        if (ok) munmap(p, chunk);
    }
    in = mmap(NULL, span, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    out = mmap(NULL, span, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    ok &= in != MAP_FAILED && out != MAP_FAILED;
    for (off = 0; ok && off < span; off += chunk) {
        ok &= mmap(in + off, chunk, PROT_READ, MAP_SHARED | MAP_FIXED | MAP_POPULATE, fin, 0) != MAP_FAILED;
        ok &= mmap(out + off, chunk, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_FIXED | MAP_POPULATE, fout, 0) != MAP_FAILED;
    }
    check(ok, "map 8 GiB of aliased memory", "n > 2^31");
    if (ok) {
        st = mcw_interval_to_tent_pdf_f32_n(n, (const float *)(const void *)in, (float *)(void *)out);
        check(st == MCW_OK, "one call over 2^31 + 2^20 + 77 points: MCW_OK", "n > 2^31");
        /* every chunk aliases the same memory: it holds the values of the last pass, which
         * are the values of any pass */
        check(memcmp(out, ref, chunk) == 0, "the outputs are the warp of the inputs", "n > 2^31");
        {   /* and the last point, past 2^31, read through its own address */
            const float *last_in = (const float *)(const void *)in + (n - 1);
            const float *last_out = (const float *)(const void *)out + (n - 1);
            check(*last_out == mcw_interval_to_tent_pdf_f32(*last_in), "point n - 1 (> 2^31)", "n > 2^31");
        }
        printf("n > 2^31: %zu points in %.1f s of CPU\n", n, ((double)clock() - t0) / CLOCKS_PER_SEC);
    }
    if (in != MAP_FAILED && in) munmap(in, span);
    if (out != MAP_FAILED && out) munmap(out, span);
    close(fin), close(fout), free(ref);
#else
    printf("n > 2^31: not run (needs Linux memfd and a 64-bit size_t)\n");
#endif
}

int main(void) {
    edges_f32();
    edges_f64();
    in_place_streaming();
    {   /* float32 outputs of the direction warps, widened, are valid float64 directions */
        static float u[2 * 4096], w[3 * 4096];
        static double wd[3 * 4096], p[4096];
        mcw_pcg32 rng;
        int i;
        mcw_pcg32_seed(&rng, 9u, 9u);
        for (i = 0; i < 2 * 4096; ++i) u[i] = mcw_pcg32_next_f32(&rng);
        mcw_square_to_uniform_sphere_f32_n(4096, u, w);
        for (i = 0; i < 3 * 4096; ++i) wd[i] = (double)w[i];
        check(mcw_square_to_uniform_sphere_pdf_f64_n(4096, wd, p) == MCW_OK, "float32 directions in float64",
              "unit tolerance");
        mcw_square_to_cosine_hemisphere_f32_n(4096, u, w);
        for (i = 0; i < 3 * 4096; ++i) wd[i] = (double)w[i];
        check(mcw_square_to_cosine_hemisphere_pdf_f64_n(4096, wd, p) == MCW_OK, "float32 directions in float64",
              "unit tolerance");
        check(mcw_unit_tolerance() == 0x1p-10, "mcw_unit_tolerance() == 2^-10", "unit tolerance");
    }
    /* MCWARP_TEST_SKIP_HUGE=1 (make valgrind, where 2^31 points would take minutes) skips
     * it, with a note; make test-c and make sanitize run it. */
    if (getenv("MCWARP_TEST_SKIP_HUGE") && strcmp(getenv("MCWARP_TEST_SKIP_HUGE"), "0") != 0)
        printf("test_edges: the call over 2^31 points skipped (MCWARP_TEST_SKIP_HUGE)\n");
    else
        more_than_2_31_points();
    printf("test_edges: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
