/* bench/loops.c -- the scalar loops of `make bench`: for every registry warp (forward, pdf,
 * inverse) and every function of MCW_FUNCTIONS, in both precisions, a plain C loop over
 * the inline header function (what a renderer writes), and the naive textbook loops of
 * bench/naive.h.
 *
 * The Makefile compiles this file three times, as a renderer would compile it, with
 * -DMCWB_TAG=<tag>: `o2` (-O2), `native` (-O3 -march=native), both WITHOUT
 * -fno-math-errno, and `proj` (the project's pinned flags).  Each object exports
 *     const mcwb_loop mcwb_inline_<tag>[], mcwb_naive_<tag>[];  (terminated by a NULL name)
 *     void mcwb_loops_init_<tag>(void);                        (prepares the parameters)
 * Nothing here lists warps: the registry's X-macros generate the inline loops.
 */
#include <math.h>
#include <stddef.h>

#include "mcwarp/cone.h"
#include "mcwarp/cosine.h"
#include "mcwarp/disk.h"
#include "mcwarp/frame.h"
#include "mcwarp/hg.h"
#include "mcwarp/microfacet.h"
#include "mcwarp/phong.h"
#include "mcwarp/profile.h"
#include "mcwarp/rectangle.h"
#include "mcwarp/registry.h"
#include "mcwarp/sphere.h"
#include "mcwarp/triangle.h"
#include "mcwarp/vmf.h"
#include "mcwarp/impl/batch_macros.h"

#include "params.h"

#ifndef MCWB_TAG
#error "compile with -DMCWB_TAG=o2|native|proj"
#endif
#define MCWB_CAT_(a, b) a##b
#define MCWB_CAT(a, b) MCWB_CAT_(a, b)
#define MCWB_TAGGED(name) MCWB_CAT(name, MCWB_TAG)

/* A parameter value as the batch API would take it (a value or a pointer). */
#define MCWB_PVAL_1(buf) (buf)[0]
#define MCWB_PVAL_2(buf) (buf)
#define MCWB_PVAL_3(buf) (buf)
#define MCWB_PVAL_4(buf) (buf)
#define MCWB_PVAL_9(buf) (buf)

/* The scalar-API value of every parameter, made once by the header's own validator from
 * the benchmark's value: MCW_FN(lp_<name>). */
#define MCWB_PSTATIC(id, name, size, shape, dflt, range) static MCW__CAT(MCW__PTYPE_, name) MCW_FN(lp_##name);
#define MCWB_PINIT(id, name, size, shape, dflt, range)                                      \
    {                                                                                       \
        static const double v_[size] = MCWB_##name;                                         \
        MCW_T t_[size];                                                                     \
        int k_;                                                                             \
        for (k_ = 0; k_ < size; ++k_) t_[k_] = (MCW_T)v_[k_];                               \
        bad |= MCW_FN(mcw__param_##name)(MCWB_PVAL_##size(t_), &MCW_FN(lp_##name));          \
    }
#define MCWB_SARG(name, size) , MCW_FN(lp_##name)

/* One inline loop: load a point, call the header function, store the result. */
#define MCWB_INLINE_LOOP(fname, din, dout, params)                                          \
    static void MCW_FN(inl_##fname)(size_t n, const void *in_, void *out_) {                \
        const MCW_T *in = (const MCW_T *)in_;                                               \
        MCW_T *out = (MCW_T *)out_;                                                         \
        size_t i;                                                                           \
        for (i = 0; i < n; ++i)                                                             \
            MCW__CAT(MCW__STORE_, dout)(out + (size_t)dout * i,                             \
                MCW_FN(mcw_##fname)(MCW__CAT(MCW__LOAD_, din)(in + (size_t)din * i) params(MCWB_SARG))); \
    }
#define MCWB_INLINE_WARP(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    MCWB_INLINE_LOOP(stem, din, dout, params)                                               \
    MCWB_INLINE_LOOP(stem##_pdf, dout, 1, params)                                           \
    MCW__CAT(MCW__IF_, has_inv)(MCWB_INLINE_LOOP(inverse, dout, din, params))
#define MCWB_INLINE_FUNC(name, module, din, params, doc, ref) MCWB_INLINE_LOOP(name, din, 1, params)

/* Table rows. */
#define MCWB_ROW(fname, prec) {#fname, prec, MCW_FN(inl_##fname)},
#define MCWB_WARP_ROWS(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    MCWB_ROW(stem, MCW_PREC) MCWB_ROW(stem##_pdf, MCW_PREC)                                  \
    MCW__CAT(MCW__IF_, has_inv)(MCWB_ROW(inverse, MCW_PREC))
#define MCWB_FUNC_ROWS(name, module, din, params, doc, ref) MCWB_ROW(name, MCW_PREC)
#define MCWB_NAIVE_ROW(name) {#name, MCW_PREC, MCW_FN(nv_##name)},

#define MCW_PREC 32
#include "loops_prec.h"
#define MCW_PREC 64
#include "loops_prec.h"

#define MCWB_N32 (sizeof inline_rows_f32 / sizeof inline_rows_f32[0])
#define MCWB_N64 (sizeof inline_rows_f64 / sizeof inline_rows_f64[0])
#define MCWB_M32 (sizeof naive_rows_f32 / sizeof naive_rows_f32[0])
#define MCWB_M64 (sizeof naive_rows_f64 / sizeof naive_rows_f64[0])

mcwb_loop MCWB_TAGGED(mcwb_inline_)[MCWB_N32 + MCWB_N64 + 1];
mcwb_loop MCWB_TAGGED(mcwb_naive_)[MCWB_M32 + MCWB_M64 + 1];

/* Fills both tables (a NULL name ends each); returns nonzero if a benchmark parameter
 * value is refused by its validator. */
int MCWB_TAGGED(mcwb_loops_init_)(void) {
    size_t i, k = 0;
    for (i = 0; i < MCWB_N32; ++i) MCWB_TAGGED(mcwb_inline_)[k++] = inline_rows_f32[i];
    for (i = 0; i < MCWB_N64; ++i) MCWB_TAGGED(mcwb_inline_)[k++] = inline_rows_f64[i];
    MCWB_TAGGED(mcwb_inline_)[k].name = NULL;
    k = 0;
    for (i = 0; i < MCWB_M32; ++i) MCWB_TAGGED(mcwb_naive_)[k++] = naive_rows_f32[i];
    for (i = 0; i < MCWB_M64; ++i) MCWB_TAGGED(mcwb_naive_)[k++] = naive_rows_f64[i];
    MCWB_TAGGED(mcwb_naive_)[k].name = NULL;
    return init_f32() | init_f64();
}
