/* tests/c/test_threads.c -- the batch kernels are reentrant: concurrent calls from several
 * threads give, bit for bit, what one serial call gives.
 *
 * For every registry warp (forward, pdf, inverse) and every non-warp function
 * (MCW_FUNCTIONS), in both precisions, a serial run over NPTS points makes the reference.
 * Then NTHREADS threads each run every kernel again, ROUNDS times, each thread starting at
 * a different kernel and cutting the points into pieces of its own size (1, 37, 128, 1000
 * and NPTS points: different block alignments), into outputs of its own; meanwhile one
 * more thread switches the instruction-set level (mcw_isa_set) among the levels this CPU
 * supports as fast as it can, so calls of different levels overlap.  Every output must
 * equal the reference to the bit.  (The scalar inline functions equal the batch kernels
 * to the bit: tests/c/test_core.c.)  Prints "N passed, N failed".
 */
#include <pthread.h>
#include <stdio.h>
#include <string.h>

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

#define NPTS 2001 /* not a multiple of the block size */
#define NTHREADS 4
#define ROUNDS 3
#define NCOPY (NTHREADS + 1) /* copy 0: the serial reference */

/* Test parameter values, by registry parameter name (a new parameter without one here
 * fails to compile). */
#include "test_params.h"

#define CATT(a, b) MCW__CAT_(a, b)
#define PLOC(name, size)                                                                     \
    static const double name##_td[size] = TEST_##name;                                       \
    MCW_T name##_tb[size];                                                                   \
    {                                                                                        \
        int k_;                                                                              \
        for (k_ = 0; k_ < size; ++k_) name##_tb[k_] = (MCW_T)name##_td[k_];                  \
    }
#define BARG(name, size) , PVAL_##size(name##_tb)

/* The same u for both precisions: PCG32 floats (exact in both), ending with the edges. */
static double u_all[NPTS][2];

static void make_inputs(void) {
    mcw_pcg32 rng;
    int i;
    mcw_pcg32_seed(&rng, 20261215u, 11u);
    for (i = 0; i < NPTS; ++i) {
        u_all[i][0] = (double)mcw_pcg32_next_f32(&rng);
        u_all[i][1] = (double)mcw_pcg32_next_f32(&rng);
    }
    u_all[0][0] = 0.0, u_all[0][1] = 1.0, u_all[1][0] = 1.0, u_all[1][1] = 0.5;
}

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

/* A kernel returned a status other than MCW_OK (from any thread). */
static void bad_status(const char *name, int s0, int s1, int s2) {
    pthread_mutex_lock(&lock);
    printf("FAIL %s: status %d %d %d\n", name, s0, s1, s2);
    ++failed;
    pthread_mutex_unlock(&lock);
}

/* One job: every kernel of one warp (or function) over points [lo, hi) into copy c.
 * Inputs (u, and the reference forward output x for the pdf and the inverse) are shared,
 * read-only once the serial run is done. */
typedef void (*job_fn)(int c, size_t lo, size_t hi);
typedef int (*cmp_fn)(int c);

#define JOB_ENTRY(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    static MCW_T MCW_FN(u_##stem)[NPTS * din];                                                \
    static MCW_T MCW_FN(x_##stem)[NCOPY][NPTS * dout];                                        \
    static MCW_T MCW_FN(p_##stem)[NCOPY][NPTS];                                               \
    static MCW_T MCW_FN(v_##stem)[NCOPY][NPTS * din];                                         \
    static void MCW_FN(job_##stem)(int c, size_t lo, size_t hi) {                             \
        const MCW_T *x = MCW_FN(x_##stem)[0] + dout * lo;                                     \
        int st[3];                                                                            \
        params(PLOC)                                                                          \
        if (c == 0 && lo == 0) { /* the serial run fills the inputs first */                  \
            int i;                                                                            \
            for (i = 0; i < NPTS; ++i) {                                                      \
                MCW_FN(u_##stem)[din * i] = (MCW_T)u_all[i][0];                               \
                if (din == 2) MCW_FN(u_##stem)[din * i + 1] = (MCW_T)u_all[i][1];             \
            }                                                                                 \
        }                                                                                     \
        st[0] = MCW_FN_N(mcw_##stem)(hi - lo, MCW_FN(u_##stem) + din * lo params(BARG),       \
                                     MCW_FN(x_##stem)[c] + dout * lo);                        \
        st[1] = MCW_FN_N(mcw_##stem##_pdf)(hi - lo, x params(BARG), MCW_FN(p_##stem)[c] + lo);  \
        st[2] = MCW_FN_N(mcw_##inverse)(hi - lo, x params(BARG), MCW_FN(v_##stem)[c] + din * lo); \
        if (st[0] != MCW_OK || st[1] != MCW_OK || st[2] != MCW_OK)                            \
            bad_status(#stem, st[0], st[1], st[2]);                                           \
    }                                                                                         \
    static int MCW_FN(cmp_##stem)(int c) {                                                    \
        return memcmp(MCW_FN(x_##stem)[c], MCW_FN(x_##stem)[0], sizeof MCW_FN(x_##stem)[0]) == 0 \
            && memcmp(MCW_FN(p_##stem)[c], MCW_FN(p_##stem)[0], sizeof MCW_FN(p_##stem)[0]) == 0 \
            && memcmp(MCW_FN(v_##stem)[c], MCW_FN(v_##stem)[0], sizeof MCW_FN(v_##stem)[0]) == 0; \
    }

/* Functions that are not warps: at directions of the uniform sphere (1-D/2-D: u itself). */
#define JOB_FUNCTION(name, module, din, params, doc, ref)                                    \
    static MCW_T MCW_FN(fx_##name)[NPTS * din];                                               \
    static MCW_T MCW_FN(fy_##name)[NCOPY][NPTS];                                              \
    static void MCW_FN(job_f_##name)(int c, size_t lo, size_t hi) {                           \
        int st;                                                                               \
        params(PLOC)                                                                          \
        if (c == 0 && lo == 0) {                                                              \
            int i;                                                                            \
            for (i = 0; i < NPTS; ++i) {                                                      \
                MCW_VEC2 u2 = MCW_FN(mcw_make_vec2)((MCW_T)u_all[i][0], (MCW_T)u_all[i][1]);  \
                MCW_VEC3 w = MCW_FN(mcw_square_to_uniform_sphere)(u2);                        \
                MCW_T *x = MCW_FN(fx_##name) + din * i;                                       \
                x[0] = din == 3 ? w.x : u2.x;                                                 \
                if (din >= 2) x[1] = din == 3 ? w.y : u2.y;                                   \
                if (din == 3) x[din - 1] = w.z;                                               \
            }                                                                                 \
        }                                                                                     \
        st = MCW_FN_N(mcw_##name)(hi - lo, MCW_FN(fx_##name) + din * lo params(BARG),         \
                                  MCW_FN(fy_##name)[c] + lo);                                 \
        if (st != MCW_OK) bad_status(#name, st, MCW_OK, MCW_OK);                              \
    }                                                                                         \
    static int MCW_FN(cmp_f_##name)(int c) {                                                  \
        return memcmp(MCW_FN(fy_##name)[c], MCW_FN(fy_##name)[0], sizeof MCW_FN(fy_##name)[0]) == 0; \
    }

#define LIST_ENTRY(stem, ...) {MCW_FN(job_##stem), MCW_FN(cmp_##stem), #stem},
#define LIST_FUNCTION(name, ...) {MCW_FN(job_f_##name), MCW_FN(cmp_f_##name), #name},

typedef struct {
    job_fn run;
    cmp_fn same;
    const char *name;
} job;

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(JOB_ENTRY)
MCW_FUNCTIONS(JOB_FUNCTION)
static const job jobs_f32[] = {MCW_REGISTRY(LIST_ENTRY) MCW_FUNCTIONS(LIST_FUNCTION)};
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(JOB_ENTRY)
MCW_FUNCTIONS(JOB_FUNCTION)
static const job jobs_f64[] = {MCW_REGISTRY(LIST_ENTRY) MCW_FUNCTIONS(LIST_FUNCTION)};
#include "mcwarp/impl/prec_end.h"

#define N32 (sizeof jobs_f32 / sizeof jobs_f32[0])
#define N64 (sizeof jobs_f64 / sizeof jobs_f64[0])
#define NJOBS (N32 + N64)

static const job *job_at(size_t k) { return k < N32 ? &jobs_f32[k] : &jobs_f64[k - N32]; }

static const size_t piece_sizes[NTHREADS] = {1, 37, 128, 1000};
static int workers_done; /* read by the ISA switcher; both under `lock` */
static long isa_switches;

static void *worker(void *arg) {
    int t = (int)(size_t)arg, c = t + 1, round;
    size_t k;
    for (round = 0; round < ROUNDS; ++round) {
        /* the last round in one piece: a call over every point at once */
        size_t piece = round == ROUNDS - 1 ? NPTS : piece_sizes[t];
        for (k = 0; k < NJOBS; ++k) {
            const job *j = job_at((k + (size_t)t * 7) % NJOBS);
            size_t lo;
            for (lo = 0; lo < NPTS; lo += piece) j->run(c, lo, lo + piece < NPTS ? lo + piece : NPTS);
        }
    }
    pthread_mutex_lock(&lock);
    ++workers_done;
    pthread_mutex_unlock(&lock);
    return NULL;
}

static void *isa_switcher(void *arg) {
    int levels[MCW_ISA_COUNT], count = 0, level, i = 0, done = 0;
    (void)arg;
    for (level = 0; level < MCW_ISA_COUNT; ++level)
        if (mcw_isa_supported(level)) levels[count++] = level;
    while (!done) {
        if (mcw_isa_set(levels[i++ % count]) != MCW_OK) {
            pthread_mutex_lock(&lock);
            ++failed;
            pthread_mutex_unlock(&lock);
        }
        ++isa_switches;
        pthread_mutex_lock(&lock);
        done = workers_done == NTHREADS;
        pthread_mutex_unlock(&lock);
    }
    return NULL;
}

int main(void) {
    pthread_t threads[NTHREADS], switcher;
    int t, levels = 0, level, start_level = mcw_isa_get();
    size_t k;
    make_inputs();
    /* serial reference, at the default level */
    for (k = 0; k < NJOBS; ++k) job_at(k)->run(0, 0, NPTS);
    for (level = 0; level < MCW_ISA_COUNT; ++level) levels += mcw_isa_supported(level);
    check(pthread_create(&switcher, NULL, isa_switcher, NULL) == 0, "start the ISA switcher", "threads");
    for (t = 0; t < NTHREADS; ++t)
        check(pthread_create(&threads[t], NULL, worker, (void *)(size_t)t) == 0, "start a worker", "threads");
    for (t = 0; t < NTHREADS; ++t) pthread_join(threads[t], NULL);
    pthread_join(switcher, NULL);
    mcw_isa_set(start_level);
    for (k = 0; k < NJOBS; ++k) {
        const job *j = job_at(k);
        char what[160];
        for (t = 1; t <= NTHREADS; ++t) {
            snprintf(what, sizeof what, "thread %d (pieces of %zu, then one call) == serial, bitwise (%s)",
                     t - 1, piece_sizes[t - 1], k < N32 ? "f32" : "f64");
            check(j->same(t), what, j->name);
        }
    }
    printf("test_threads: %zu kernel groups x %d threads x %d rounds, %d ISA levels switched %ld times\n",
           (size_t)NJOBS, NTHREADS, ROUNDS, levels, isa_switches);
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
