/* csrc/tabulated.c -- compiled builders and batch forms of mcwarp/tabulated.h, one body
 * for both precisions.  The builders are the inline ones; the batch functions check the
 * table (kind, precision, recorded size) once, then loop over the points calling the
 * scalar inline functions, so scalar and batch results are the same bits. */
#include "mcwarp/tabulated.h"
#include "mcwarp/batch.h"

/* Does `size` bytes at table hold a table of this kind whose recorded size is `bytes`? */
static int mcw__tab_valid(const void *table, size_t size, unsigned kind, int prec) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    if (!table) return MCW_ERR_NULL;
    if (((uintptr_t)table & 7u) != 0 || size < MCW_TABLE_HEADER_BYTES) return MCW_ERR_TABLE;
    if (h->tag != MCW_TABLE_TAG(kind, prec) || h->bytes > size || h->n == 0 || h->m == 0 ||
        h->n > MCW_TABLE_MAX_N || h->m > MCW_TABLE_MAX_N)
        return MCW_ERR_TABLE;
    return MCW_OK;
}

#define MCW__TAB_CHECK(kind, size_expr)                                                     \
    const mcw_table_header *h = (const mcw_table_header *)table;                            \
    size_t i;                                                                               \
    int bad = 0, st = mcw__tab_valid(table, size, kind, MCW_PREC);                          \
    if (st != MCW_OK) return st;                                                            \
    /* bytes 0: counts whose size overflows (a forged header; found by fuzzing) */         \
    if ((uint64_t)(size_expr) != h->bytes || h->bytes == 0) return MCW_ERR_TABLE;           \
    if (n == 0) return MCW_OK;                                                              \
    if (n > (size_t)-1 / 4u) return MCW_ERR_SIZE;

#define MCW__TAB_SIZE_1D MCW_FN(mcw_distribution1d_size)((size_t)h->n)
#define MCW__TAB_SIZE_LIN MCW_FN(mcw_distribution1d_linear_size)((size_t)h->n)
#define MCW__TAB_SIZE_2D MCW_FN(mcw_distribution2d_size)((size_t)h->n, (size_t)h->m)
#define MCW__TAB_SIZE_ALIAS MCW_FN(mcw_alias_table_size)((size_t)h->n)

/* A 1-D point kernel: out[i] = scalar(table, in[i]); `badu` flags inputs outside [0, 1]
 * (samplers) or NaN only (pdf, inverse). */
#define MCW__TAB_1D_KERNEL(name, kind, size_expr, scalar, badu)                              \
    int MCW_FN_N(name)(const void *table, size_t size, size_t n, const MCW_T *in, MCW_T *out) { \
        MCW__TAB_CHECK(kind, size_expr)                                                     \
        (void)h;                                                                            \
        if (!in || !out) return MCW_ERR_NULL;                                               \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_T x = in[i];                                                                \
            bad |= badu ? !(x >= 0 && x <= 1) : x != x;                                     \
            out[i] = scalar(table, x);                                                      \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }

#define MCW__TAB_2D_KERNEL(name, scalar, badu)                                               \
    int MCW_FN_N(name)(const void *table, size_t size, size_t n, const MCW_T *in, MCW_T *out) { \
        MCW__TAB_CHECK(MCW_TABLE_KIND_2D, MCW__TAB_SIZE_2D)                                 \
        if (!in || !out) return MCW_ERR_NULL;                                               \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_VEC2 p = MCW_FN(mcw_make_vec2)(in[2 * i], in[2 * i + 1]);                   \
            bad |= badu ? !(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1)                   \
                        : (p.x != p.x || p.y != p.y);                                       \
            MCW_FN(mcw__store2)(out + 2 * i, scalar(table, p));                             \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }

#define MCW__TABULATED                                                                       \
    size_t MCW_FN_N(mcw_distribution1d_size)(size_t n) {                                    \
        return MCW_FN(mcw_distribution1d_size)(n);                                          \
    }                                                                                       \
    int MCW_FN_N(mcw_distribution1d_build)(void *mem, size_t size, const MCW_T *weights,    \
                                           size_t n, MCW_T a, MCW_T b) {                    \
        return MCW_FN(mcw_distribution1d_build)(mem, size, weights, n, a, b);               \
    }                                                                                       \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_sample, MCW_TABLE_KIND_1D, MCW__TAB_SIZE_1D,      \
                       MCW_FN(mcw_distribution1d_sample), 1)                                \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_pdf, MCW_TABLE_KIND_1D, MCW__TAB_SIZE_1D,         \
                       MCW_FN(mcw_distribution1d_pdf), 0)                                   \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_invert, MCW_TABLE_KIND_1D, MCW__TAB_SIZE_1D,      \
                       MCW_FN(mcw_distribution1d_invert), 0)                                \
    int MCW_FN_N(mcw_distribution1d_sample_discrete)(const void *table, size_t size,        \
                                                     size_t n, const MCW_T *u,              \
                                                     int64_t *index, MCW_T *prob,           \
                                                     MCW_T *u_remapped) {                   \
        MCW__TAB_CHECK(MCW_TABLE_KIND_1D, MCW__TAB_SIZE_1D)                                 \
        if (!u || !index) return MCW_ERR_NULL;                                              \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_T p, r;                                                                     \
            bad |= !(u[i] >= 0 && u[i] <= 1);                                               \
            index[i] = (int64_t)MCW_FN(mcw_distribution1d_sample_discrete)(table, u[i], &p, &r); \
            if (prob) prob[i] = p;                                                          \
            if (u_remapped) u_remapped[i] = r;                                              \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }                                                                                       \
    int MCW_FN_N(mcw_distribution1d_pmf)(const void *table, size_t size, size_t n,          \
                                         const int64_t *index, MCW_T *out) {                \
        MCW__TAB_CHECK(MCW_TABLE_KIND_1D, MCW__TAB_SIZE_1D)                                 \
        if (!index || !out) return MCW_ERR_NULL;                                            \
        for (i = 0; i < n; ++i) {                                                           \
            bad |= index[i] < 0;                                                            \
            out[i] = index[i] < 0 ? MCW_R(0.0)                                              \
                                  : MCW_FN(mcw_distribution1d_pmf)(table, (size_t)index[i]); \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }                                                                                       \
    size_t MCW_FN_N(mcw_distribution1d_linear_size)(size_t n) {                             \
        return MCW_FN(mcw_distribution1d_linear_size)(n);                                   \
    }                                                                                       \
    int MCW_FN_N(mcw_distribution1d_linear_build)(void *mem, size_t size,                   \
                                                  const MCW_T *values, size_t n, MCW_T a,   \
                                                  MCW_T b) {                                \
        return MCW_FN(mcw_distribution1d_linear_build)(mem, size, values, n, a, b);         \
    }                                                                                       \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_linear_sample, MCW_TABLE_KIND_1D_LINEAR,          \
                       MCW__TAB_SIZE_LIN, MCW_FN(mcw_distribution1d_linear_sample), 1)      \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_linear_pdf, MCW_TABLE_KIND_1D_LINEAR,             \
                       MCW__TAB_SIZE_LIN, MCW_FN(mcw_distribution1d_linear_pdf), 0)         \
    MCW__TAB_1D_KERNEL(mcw_distribution1d_linear_invert, MCW_TABLE_KIND_1D_LINEAR,          \
                       MCW__TAB_SIZE_LIN, MCW_FN(mcw_distribution1d_linear_invert), 0)      \
    size_t MCW_FN_N(mcw_distribution2d_size)(size_t nx, size_t ny) {                        \
        return MCW_FN(mcw_distribution2d_size)(nx, ny);                                     \
    }                                                                                       \
    int MCW_FN_N(mcw_distribution2d_build)(void *mem, size_t size, const MCW_T *image,      \
                                           size_t nx, size_t ny) {                          \
        return MCW_FN(mcw_distribution2d_build)(mem, size, image, nx, ny);                  \
    }                                                                                       \
    MCW__TAB_2D_KERNEL(mcw_distribution2d_sample, MCW_FN(mcw_distribution2d_sample), 1)     \
    MCW__TAB_2D_KERNEL(mcw_distribution2d_invert, MCW_FN(mcw_distribution2d_invert), 0)     \
    int MCW_FN_N(mcw_distribution2d_pdf)(const void *table, size_t size, size_t n,          \
                                         const MCW_T *p, MCW_T *out) {                      \
        MCW__TAB_CHECK(MCW_TABLE_KIND_2D, MCW__TAB_SIZE_2D)                                 \
        if (!p || !out) return MCW_ERR_NULL;                                                \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_VEC2 q = MCW_FN(mcw_make_vec2)(p[2 * i], p[2 * i + 1]);                     \
            bad |= q.x != q.x || q.y != q.y;                                                \
            out[i] = MCW_FN(mcw_distribution2d_pdf)(table, q);                              \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }                                                                                       \
    size_t MCW_FN_N(mcw_alias_table_size)(size_t n) { return MCW_FN(mcw_alias_table_size)(n); } \
    int MCW_FN_N(mcw_alias_table_build)(void *mem, size_t size, const MCW_T *weights,       \
                                        size_t n) {                                         \
        return MCW_FN(mcw_alias_table_build)(mem, size, weights, n);                        \
    }                                                                                       \
    int MCW_FN_N(mcw_alias_table_sample)(const void *table, size_t size, size_t n,          \
                                         const MCW_T *u, int64_t *out) {                    \
        MCW__TAB_CHECK(MCW_TABLE_KIND_ALIAS, MCW__TAB_SIZE_ALIAS)                           \
        if (!u || !out) return MCW_ERR_NULL;                                                \
        for (i = 0; i < n; ++i) {                                                           \
            bad |= !(u[i] >= 0 && u[i] <= 1);                                               \
            out[i] = (int64_t)MCW_FN(mcw_alias_table_sample)(table, u[i]);                  \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }                                                                                       \
    int MCW_FN_N(mcw_alias_table_sample2)(const void *table, size_t size, size_t n,         \
                                          const MCW_T *u, int64_t *out) {                   \
        MCW__TAB_CHECK(MCW_TABLE_KIND_ALIAS, MCW__TAB_SIZE_ALIAS)                           \
        if (!u || !out) return MCW_ERR_NULL;                                                \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_T u0 = u[2 * i], u1 = u[2 * i + 1];                                         \
            bad |= !(u0 >= 0 && u0 <= 1 && u1 >= 0 && u1 <= 1);                            \
            out[i] = (int64_t)MCW_FN(mcw_alias_table_sample2)(table, u0, u1);               \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }                                                                                       \
    int MCW_FN_N(mcw_alias_table_pmf)(const void *table, size_t size, size_t n,             \
                                      const int64_t *index, MCW_T *out) {                   \
        MCW__TAB_CHECK(MCW_TABLE_KIND_ALIAS, MCW__TAB_SIZE_ALIAS)                           \
        if (!index || !out) return MCW_ERR_NULL;                                            \
        for (i = 0; i < n; ++i) {                                                           \
            bad |= index[i] < 0;                                                            \
            out[i] = index[i] < 0 ? MCW_R(0.0)                                              \
                                  : MCW_FN(mcw_alias_table_pmf)(table, (size_t)index[i]);   \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__TABULATED
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__TABULATED
#include "mcwarp/impl/prec_end.h"
#endif
