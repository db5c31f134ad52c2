/* bench/bench.c -- the C driver of `make bench`.
 *
 * Built by the Makefile, with the project's pinned flags, into build/bench/libmcwbench.so
 * (which python -m mcwarp.bench loads with ctypes, so the Python rows are timed in the
 * same process, interleaved with the C rows) and build/bench/mcwbench (bench/main.c, the
 * same driver from the command line, printing JSON lines; handy under `perf`).
 *
 * A case is one batch entry in one precision: every registry warp's forward map, pdf and
 * inverse and every function of MCW_FUNCTIONS, generated from the registry's X-macros.
 * For a case and N, mcwb_prepare() fills the input (uniform u for a forward map; the
 * forward map's output for its pdf and inverse; upper-hemisphere directions for a
 * function), then mcwb_time(variant, threads, inner) times `inner` calls of one variant:
 *
 *   MCWB_BATCH        the compiled batch kernel mcw_<name>_<f32|f64>_n (at the ISA level
 *                     set by mcwb_isa_set, where the library has dispatch)
 *   MCWB_INLINE_*     a plain loop over the inline header function (bench/loops.c), built
 *                     -O2 / -O3 -march=native (both without -fno-math-errno) / project flags
 *   MCWB_NAIVE_*      the textbook formula over libm (bench/naive.h), the same three builds
 *   MCWB_COPY         memcpy of the bytes the case reads and writes, (dim_in + dim_out)
 *                     reals a point: the memory bound of the case
 *   MCWB_COPY_REF     memcpy of 5 reals a point (20 B in float32, 40 B in float64), the
 *                     bound the targets are stated against
 *
 * threads > 1 splits the points over a pool of pthreads (the C library has none of its
 * own): each thread runs the same variant on its contiguous share.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* madvise */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "mcwarp/batch.h"
#include "mcwarp/pcg32.h"
#include "mcwarp/registry.h"

#include "params.h"

/* ---------------------------------------------------------------- variants */
enum {
    MCWB_BATCH = 0,
    MCWB_INLINE_O2, MCWB_INLINE_NATIVE, MCWB_INLINE_PROJ,
    MCWB_NAIVE_O2, MCWB_NAIVE_NATIVE, MCWB_NAIVE_PROJ,
    MCWB_COPY, MCWB_COPY_REF,
    MCWB_VARIANTS
};
static const char *const variant_names[MCWB_VARIANTS] = {
    "batch", "inline_o2", "inline_native", "inline_proj",
    "naive_o2", "naive_native", "naive_proj", "copy", "copy_ref"};

extern mcwb_loop mcwb_inline_o2[], mcwb_inline_native[], mcwb_inline_proj[];
extern mcwb_loop mcwb_naive_o2[], mcwb_naive_native[], mcwb_naive_proj[];
int mcwb_loops_init_o2(void);
int mcwb_loops_init_native(void);
int mcwb_loops_init_proj(void);

/* ---------------------------------------------------------------- batch wrappers */
static int batch_status; /* the last non-OK status of a batch call (checked by mcwb_prepare) */

#define BW_PVAL_1(name) MCW_FN(bp_##name)[0]
#define BW_PVAL_2(name) MCW_FN(bp_##name)
#define BW_PVAL_3(name) MCW_FN(bp_##name)
#define BW_PVAL_4(name) MCW_FN(bp_##name)
#define BW_PVAL_9(name) MCW_FN(bp_##name)
#define BW_PSTATIC(id, name, size, shape, dflt, range) static MCW_T MCW_FN(bp_##name)[size];
#define BW_PINIT(id, name, size, shape, dflt, range)                                        \
    {                                                                                       \
        static const double v_[size] = MCWB_##name;                                         \
        int k_;                                                                             \
        for (k_ = 0; k_ < size; ++k_) MCW_FN(bp_##name)[k_] = (MCW_T)v_[k_];                \
    }
#define BW_ARG(name, size) , BW_PVAL_##size(name)
#define BW_FN(fname, params)                                                                \
    static void MCW_FN(bw_##fname)(size_t n, const void *in, void *out) {                   \
        int st_ = MCW_FN_N(mcw_##fname)(n, (const MCW_T *)in params(BW_ARG), (MCW_T *)out); \
        if (st_ != MCW_OK) batch_status = st_;                                              \
    }
#define BW_WARP(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    BW_FN(stem, params) BW_FN(stem##_pdf, params)                                           \
    MCW__CAT(MCW__IF_, has_inv)(BW_FN(inverse, params))
#define BW_FUNC(name, module, din, params, doc, ref) BW_FN(name, params)

/* The cases: name, kind, the warp it belongs to, dimensions, and the batch entry that
 * makes its input (a forward map for a pdf or inverse; the hemisphere for a function). */
typedef struct {
    const char *name, *kind, *stem;
    int prec, din, dout;
    mcwb_loop_fn batch, source;
    int src_din;
    mcwb_loop_fn loops[MCWB_VARIANTS]; /* inline and naive loops (NULL: none) */
    char json[512];
} mcwb_case;

#define CASE_WARP(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    {#stem, "forward", #stem, MCW_PREC, din, dout, MCW_FN(bw_##stem), NULL, din, {0}, ""},   \
    {#stem "_pdf", "pdf", #stem, MCW_PREC, dout, 1, MCW_FN(bw_##stem##_pdf), MCW_FN(bw_##stem), din, {0}, ""}, \
    MCW__CAT(MCW__IF_, has_inv)(CASE_INV(stem, din, dout, inverse))
#define CASE_INV(stem, din, dout, inverse)                                                  \
    {#inverse, "inverse", #stem, MCW_PREC, dout, din, MCW_FN(bw_##inverse), MCW_FN(bw_##stem), din, {0}, ""},
#define CASE_FUNC(name, module, din, params, doc, ref)                                      \
    {#name, "function", #name, MCW_PREC, din, 1, MCW_FN(bw_##name),                         \
     MCW_FN(bw_square_to_uniform_hemisphere), 2, {0}, ""},

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_PARAMS(BW_PSTATIC)
MCW_REGISTRY(BW_WARP)
MCW_FUNCTIONS(BW_FUNC)
static void MCW_FN(bw_init)(void) { MCW_PARAMS(BW_PINIT) }
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_PARAMS(BW_PSTATIC)
MCW_REGISTRY(BW_WARP)
MCW_FUNCTIONS(BW_FUNC)
static void MCW_FN(bw_init)(void) { MCW_PARAMS(BW_PINIT) }
#include "mcwarp/impl/prec_end.h"

static mcwb_case cases[] = {
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
    MCW_REGISTRY(CASE_WARP) MCW_FUNCTIONS(CASE_FUNC)
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
    MCW_REGISTRY(CASE_WARP) MCW_FUNCTIONS(CASE_FUNC)
#include "mcwarp/impl/prec_end.h"
};
#define NCASES ((int)(sizeof cases / sizeof cases[0]))

/* ---------------------------------------------------------------- parameters */
#define PV_ROW(id, name, size, shape, dflt, range) {#name, size, MCWB_##name},
static const struct { const char *name; int size; double v[9]; } param_values[] = {
    MCW_PARAMS(PV_ROW)};

/** The benchmark's value of parameter `name` into out (up to 9 reals); its size, or -1. */
int mcwb_param_value(const char *name, double *out) {
    size_t i;
    for (i = 0; i < sizeof param_values / sizeof param_values[0]; ++i)
        if (strcmp(param_values[i].name, name) == 0) {
            memcpy(out, param_values[i].v, (size_t)param_values[i].size * sizeof(double));
            return param_values[i].size;
        }
    return -1;
}

/* ---------------------------------------------------------------- ISA dispatch */
#ifdef MCWB_HAVE_ISA
int mcwb_isa_count(void) { return MCW_ISA_COUNT; }
int mcwb_isa_supported(int level) { return mcw_isa_supported(level); }
int mcwb_isa_get(void) { return mcw_isa_get(); }
int mcwb_isa_set(int level) { return mcw_isa_set(level); }
const char *mcwb_isa_name(int level) { return mcw_isa_name(level); }
#else
/* A library without runtime dispatch: one level, whatever the build compiled. */
int mcwb_isa_count(void) { return 1; }
int mcwb_isa_supported(int level) { return level == 0; }
int mcwb_isa_get(void) { return 0; }
int mcwb_isa_set(int level) { return level == 0 ? 0 : -1; }
const char *mcwb_isa_name(int level) { return level == 0 ? "build" : ""; }
#endif

/* ---------------------------------------------------------------- state */
static int current = -1;           /* prepared case */
static size_t cur_n;               /* prepared N */
static void *buf_in, *buf_out, *buf_csrc, *buf_cdst;
static size_t cap_in, cap_out, cap_csrc, cap_cdst;
static size_t copy_stride;         /* bytes a point for the copy variants */
static int initialised;

static void *grow(void *p, size_t *cap, size_t bytes) {
    if (bytes <= *cap && p) return p;
    free(p);
    bytes = (bytes + 63) / 64 * 64;
    p = NULL;
    /* Large buffers as numpy allocates its own (aligned to 2 MiB and, on Linux, marked
     * for transparent huge pages): the C rows and the Python rows, which write into a
     * numpy array, then see the same kind of memory, and a TLB difference is not
     * mistaken for the cost of the Python layer. */
    if (posix_memalign(&p, bytes >= (4u << 20) ? (2u << 20) : 64, bytes ? bytes : 64) != 0) return NULL;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= (4u << 20)) (void)madvise(p, bytes, MADV_HUGEPAGE);
#endif
    memset(p, 0, bytes); /* first touch, outside any timing */
    *cap = bytes;
    return p;
}

static mcwb_loop_fn find(const mcwb_loop *table, const char *name, int prec) {
    for (; table->name; ++table)
        if (table->prec == prec && strcmp(table->name, name) == 0) return table->fn;
    return NULL;
}

/** Prepares the loop tables; 0 on success (nonzero: a benchmark parameter was refused). */
int mcwb_init(void) {
    int i, bad;
    if (initialised) return 0;
    bad = mcwb_loops_init_o2() | mcwb_loops_init_native() | mcwb_loops_init_proj();
    bw_init_f32();
    bw_init_f64();
    for (i = 0; i < NCASES; ++i) {
        mcwb_case *c = &cases[i];
        c->loops[MCWB_INLINE_O2] = find(mcwb_inline_o2, c->name, c->prec);
        c->loops[MCWB_INLINE_NATIVE] = find(mcwb_inline_native, c->name, c->prec);
        c->loops[MCWB_INLINE_PROJ] = find(mcwb_inline_proj, c->name, c->prec);
        c->loops[MCWB_NAIVE_O2] = find(mcwb_naive_o2, c->name, c->prec);
        c->loops[MCWB_NAIVE_NATIVE] = find(mcwb_naive_native, c->name, c->prec);
        c->loops[MCWB_NAIVE_PROJ] = find(mcwb_naive_proj, c->name, c->prec);
        snprintf(c->json, sizeof c->json,
                 "{\"name\": \"%s\", \"kind\": \"%s\", \"stem\": \"%s\", \"prec\": %d, "
                 "\"dim_in\": %d, \"dim_out\": %d, \"naive\": %s}",
                 c->name, c->kind, c->stem, c->prec, c->din, c->dout,
                 c->loops[MCWB_NAIVE_PROJ] ? "true" : "false");
    }
    initialised = 1;
    return bad;
}

int mcwb_case_count(void) { return NCASES; }
/** One case as a JSON object: name, kind, stem, prec, dim_in, dim_out, naive. */
const char *mcwb_case_json(int i) { return i >= 0 && i < NCASES ? cases[i].json : NULL; }
int mcwb_variant_count(void) { return MCWB_VARIANTS; }
const char *mcwb_variant_name(int v) { return v >= 0 && v < MCWB_VARIANTS ? variant_names[v] : NULL; }
int mcwb_case_find(const char *name, int prec) {
    int i;
    for (i = 0; i < NCASES; ++i)
        if (cases[i].prec == prec && strcmp(cases[i].name, name) == 0) return i;
    return -1;
}

/** Allocates and fills the buffers of case i at n points.  Returns the status of one
 *  batch call on that input (0 = MCW_OK), or 1 if memory ran out, 2 for a bad index. */
int mcwb_prepare(int i, size_t n) {
    const mcwb_case *c;
    size_t real, k, nu, ncopy;
    mcw_pcg32 rng;
    void *u;
    if (mcwb_init() != 0) return 3;
    if (i < 0 || i >= NCASES) return 2;
    c = &cases[i];
    real = c->prec == 32 ? sizeof(float) : sizeof(double);
    ncopy = (size_t)(c->din + c->dout > 5 ? c->din + c->dout : 5);
    buf_in = grow(buf_in, &cap_in, n * (size_t)c->din * real);
    buf_out = grow(buf_out, &cap_out, n * (size_t)(c->dout > c->src_din ? c->dout : c->src_din) * real);
    buf_csrc = grow(buf_csrc, &cap_csrc, n * ncopy * real);
    buf_cdst = grow(buf_cdst, &cap_cdst, n * ncopy * real);
    if (!buf_in || !buf_out || !buf_csrc || !buf_cdst) return 1;
    /* uniform u on the 2^-24 grid (the same values in both precisions) */
    mcw_pcg32_seed(&rng, 20260709u, 1u);
    nu = n * (size_t)c->src_din;
    u = c->source ? buf_out : buf_in;
    for (k = 0; k < nu; ++k) {
        float x = mcw_pcg32_next_f32(&rng);
        if (c->prec == 32) ((float *)u)[k] = x;
        else ((double *)u)[k] = x;
    }
    batch_status = 0;
    if (c->source) c->source(n, buf_out, buf_in);
    memset(buf_csrc, 1, n * ncopy * real);
    c->batch(n, buf_in, buf_out);
    current = i;
    cur_n = n;
    return batch_status;
}

void *mcwb_in_ptr(void) { return buf_in; }
void *mcwb_out_ptr(void) { return buf_out; }
int mcwb_has_variant(int i, int v) {
    if (i < 0 || i >= NCASES || v < 0 || v >= MCWB_VARIANTS) return 0;
    if (v >= MCWB_INLINE_O2 && v <= MCWB_NAIVE_PROJ) return cases[i].loops[v] != NULL;
    return 1;
}

static void copy_loop(size_t n, const void *in, void *out) { memcpy(out, in, n * copy_stride); }

/* ---------------------------------------------------------------- thread pool */
#define MAX_THREADS 64
static struct {
    mcwb_loop_fn fn;
    size_t n, sin, sout;
    const char *in;
    char *out;
    int quit;
} job;
static int pool_size = 1;
static pthread_t pool[MAX_THREADS];
static pthread_barrier_t bar_start, bar_done;

static void run_share(int k, int t) {
    /* contiguous shares on multiples of 64 points */
    size_t blocks = (job.n + 63) / 64;
    size_t lo = blocks * (size_t)k / (size_t)t * 64, hi = blocks * (size_t)(k + 1) / (size_t)t * 64;
    if (hi > job.n) hi = job.n;
    if (lo < hi) job.fn(hi - lo, job.in + lo * job.sin, job.out + lo * job.sout);
}

static void *worker(void *arg) {
    int k = (int)(size_t)arg;
    for (;;) {
        pthread_barrier_wait(&bar_start);
        if (job.quit) break;
        run_share(k, pool_size);
        pthread_barrier_wait(&bar_done);
    }
    return NULL;
}

/** Makes a pool of t threads (the caller is one of them); returns t, or -1. */
int mcwb_set_threads(int t) {
    int k;
    if (t < 1 || t > MAX_THREADS) return -1;
    if (t == pool_size) return t;
    if (pool_size > 1) {
        job.quit = 1;
        pthread_barrier_wait(&bar_start);
        for (k = 1; k < pool_size; ++k) pthread_join(pool[k], NULL);
        pthread_barrier_destroy(&bar_start);
        pthread_barrier_destroy(&bar_done);
        job.quit = 0;
    }
    pool_size = t;
    if (t == 1) return 1;
    pthread_barrier_init(&bar_start, NULL, (unsigned)t);
    pthread_barrier_init(&bar_done, NULL, (unsigned)t);
    for (k = 1; k < t; ++k)
        if (pthread_create(&pool[k], NULL, worker, (void *)(size_t)k) != 0) return -1;
    return t;
}

static void dispatch(mcwb_loop_fn fn, size_t n, const void *in, size_t sin, void *out, size_t sout,
                     int threads) {
    if (threads <= 1 || pool_size <= 1) {
        fn(n, in, out);
        return;
    }
    job.fn = fn;
    job.n = n;
    job.in = (const char *)in;
    job.out = (char *)out;
    job.sin = sin;
    job.sout = sout;
    pthread_barrier_wait(&bar_start);
    run_share(0, pool_size);
    pthread_barrier_wait(&bar_done);
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/** Seconds taken by `inner` calls of variant v on the prepared case, each over all its
 *  points, split over the pool when threads > 1 (the pool of mcwb_set_threads).
 *  Negative if the variant does not exist for the case. */
double mcwb_time(int v, int threads, long inner) {
    const mcwb_case *c;
    mcwb_loop_fn fn;
    size_t real, sin, sout;
    const void *in;
    void *out;
    long r;
    double t0;
    if (current < 0 || !mcwb_has_variant(current, v)) return -1.0;
    c = &cases[current];
    real = c->prec == 32 ? sizeof(float) : sizeof(double);
    in = buf_in;
    out = buf_out;
    sin = (size_t)c->din * real;
    sout = (size_t)c->dout * real;
    if (v == MCWB_BATCH) {
        fn = c->batch;
    } else if (v == MCWB_COPY || v == MCWB_COPY_REF) {
        fn = copy_loop;
        copy_stride = (size_t)(v == MCWB_COPY ? c->din + c->dout : 5) * real;
        in = buf_csrc;
        out = buf_cdst;
        sin = sout = copy_stride;
    } else {
        fn = c->loops[v];
    }
    t0 = now();
    for (r = 0; r < inner; ++r) dispatch(fn, cur_n, in, sin, out, sout, threads);
    return now() - t0;
}
