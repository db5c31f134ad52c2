/* tests/fuzz/fuzz_warps_body.h -- the warp harness for one precision (included twice by
 * fuzz_warps.c, inside impl/prec_begin.h / prec_end.h).
 *
 * Every batch entry point of the registry -- each warp's forward map, pdf and inverse
 * (MCW_REGISTRY) and each non-warp function (MCW_FUNCTIONS) -- gets a wrapper of one
 * signature, (n, in, parameter pointers by id, out), and a row of the table below, by
 * expanding the X-macro lists exactly as impl/kernels.h does: a new registry line is
 * fuzzed with no new code here. */

#include "fuzz_values.h"

/* Arguments of a batch call from the parameter buffers, indexed by parameter id. */
#define FZ_ARG(name, size) , MCW__CAT(FZ_ARG_, size)(name)
#define FZ_ARG_1(name) pv[MCW__PID_##name][0]
#define FZ_ARG_2(name) pv[MCW__PID_##name]
#define FZ_ARG_3(name) pv[MCW__PID_##name]
#define FZ_ARG_4(name) pv[MCW__PID_##name]
#define FZ_ARG_9(name) pv[MCW__PID_##name]
#define FZ_PID(name, size) MCW__PID_##name,

#define FZ_WRAP1(fname, params)                                                        \
    static int MCW_FN(fzw_##fname)(size_t n, const MCW_T *in, MCW_T *const *pv,       \
                                   MCW_T *out) {                                      \
        (void)pv;                                                                     \
        return MCW_FN_N(mcw_##fname)(n, in params(FZ_ARG), out);                      \
    }
#define FZ_WRAP_INV_0(inverse, params)
#define FZ_WRAP_INV_1(inverse, params) FZ_WRAP1(inverse, params)
#define FZ_WRAPS(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    FZ_WRAP1(stem, params)                                                             \
    FZ_WRAP1(stem##_pdf, params)                                                       \
    MCW__CAT(FZ_WRAP_INV_, has_inv)(inverse, params)
#define FZ_FWRAPS(name, module, din, params, doc, ref) FZ_WRAP1(name, params)

MCW_REGISTRY(FZ_WRAPS)
MCW_FUNCTIONS(FZ_FWRAPS)

typedef int (*MCW_FN(fz_fn))(size_t, const MCW_T *, MCW_T *const *, MCW_T *);

/* One batch entry point: its kind, dimensions of its input and output points, the domain
 * of the warp (registry), its parameter ids, and for a forward map its pdf and inverse. */
typedef struct MCW_FN(fz_entry) {
    const char *name;
    int kind; /* FZ_FWD, FZ_PDF, FZ_INV, FZ_FUNC */
    int din, dout;
    const char *domain;
    int pids[4]; /* terminated by -1 */
    MCW_FN(fz_fn) fn, pdf, inv;
} MCW_FN(fz_entry);

#define FZ_INVPTR_0(inverse) NULL
#define FZ_INVPTR_1(inverse) MCW_FN(fzw_##inverse)
#define FZ_INVROW_0(inverse, din, dout, params, domain)
#define FZ_INVROW_1(inverse, din, dout, params, domain)                                \
    {#inverse, FZ_INV, dout, din, #domain, {params(FZ_PID) - 1}, MCW_FN(fzw_##inverse), NULL, NULL},
#define FZ_ROWS(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    {#stem, FZ_FWD, din, dout, #domain, {params(FZ_PID) - 1}, MCW_FN(fzw_##stem),        \
     MCW_FN(fzw_##stem##_pdf), MCW__CAT(FZ_INVPTR_, has_inv)(inverse)},                 \
    {#stem "_pdf", FZ_PDF, dout, 1, #domain, {params(FZ_PID) - 1}, MCW_FN(fzw_##stem##_pdf), \
     NULL, NULL},                                                                       \
    MCW__CAT(FZ_INVROW_, has_inv)(inverse, din, dout, params, domain)
#define FZ_FROWS(name, module, din, params, doc, ref)                                   \
    {#name, FZ_FUNC, din, 1, "function", {params(FZ_PID) - 1}, MCW_FN(fzw_##name), NULL, NULL},

static const MCW_FN(fz_entry) MCW_FN(fz_table)[] = {MCW_REGISTRY(FZ_ROWS) MCW_FUNCTIONS(FZ_FROWS)};
#define FZ_NTABLE (sizeof MCW_FN(fz_table) / sizeof MCW_FN(fz_table)[0])

/* Tolerances: unit length and the edges of planar domains, in ulps of 1. */
#define FZ_TOL (64 * MCW_EPS)

/* Is the warped point x (dout reals) in the warp's domain?  NULL if so, else what fails. */
static const char *MCW_FN(fz_domain_fails)(const char *domain, const MCW_T *x, int dout,
                                           MCW_T *const *pv) {
    int k;
    for (k = 0; k < dout; ++k)
        if (!isfinite(x[k])) return "not finite";
    if (!strcmp(domain, "interval")) return x[0] >= 0 && x[0] <= 1 ? NULL : "outside [0, 1]";
    if (!strcmp(domain, "symmetric_interval"))
        return x[0] >= -1 && x[0] <= 1 ? NULL : "outside [-1, 1]";
    if (!strcmp(domain, "half_line"))
        return x[0] >= 0 && x[0] <= pv[MCW__PID_x_max][0] ? NULL : "outside [0, x_max]";
    if (!strcmp(domain, "line") || !strcmp(domain, "plane")) return NULL;
    if (!strcmp(domain, "square"))
        return x[0] >= 0 && x[0] <= 1 && x[1] >= 0 && x[1] <= 1 ? NULL : "outside [0, 1]^2";
    if (!strcmp(domain, "symmetric_square"))
        return x[0] >= -1 && x[0] <= 1 && x[1] >= -1 && x[1] <= 1 ? NULL : "outside [-1, 1]^2";
    if (!strcmp(domain, "disk"))
        return x[0] * x[0] + x[1] * x[1] <= 1 + FZ_TOL ? NULL : "outside the unit disk";
    if (!strcmp(domain, "triangle"))
        return x[0] >= 0 && x[1] >= 0 && x[0] + x[1] <= 1 + FZ_TOL ? NULL
                                                                    : "outside the triangle";
    if (!strcmp(domain, "triangle_3d")) {
        const MCW_T *v = pv[MCW__PID_vertices];
        for (k = 0; k < 3; ++k) {
            MCW_T lo = v[k], hi = v[k], span;
            int j;
            for (j = 1; j < 3; ++j) {
                lo = v[3 * j + k] < lo ? v[3 * j + k] : lo;
                hi = v[3 * j + k] > hi ? v[3 * j + k] : hi;
            }
            span = (MCW_FABS(lo) > MCW_FABS(hi) ? MCW_FABS(lo) : MCW_FABS(hi)) * FZ_TOL;
            if (!(x[k] >= lo - span && x[k] <= hi + span)) return "outside the triangle's box";
        }
        return NULL;
    }
    if (!strcmp(domain, "sphere") || !strcmp(domain, "hemisphere")) {
        double len2 = (double)x[0] * (double)x[0] + (double)x[1] * (double)x[1] +
                      (double)x[2] * (double)x[2];
        if (!(fabs(len2 - 1) <= (double)FZ_TOL)) return "not of unit length";
        if (!strcmp(domain, "hemisphere") && !(x[2] > 0)) return "not in z > 0";
        return NULL;
    }
    return "unknown domain (add it to fz_domain_fails)";
}

static int MCW_FN(fz_finite)(const MCW_T *x, int dim) {
    int k;
    for (k = 0; k < dim; ++k)
        if (!isfinite(x[k])) return 0;
    return 1;
}

/* Entry points with a violation found and not yet fixed (docs/robustness.md, "Fuzzing",
 * open findings): their output checks are skipped unless MCWARP_FUZZ_STRICT is set; the
 * status, the NULL / size checks and the sanitizers still apply.  Empty this list as the
 * findings are fixed. */
static int MCW_FN(fz_known_open)(const char *name) {
    static const char *const open_findings[] = {
        "square_to_spherical_triangle", /* valid-looking thin triangles: NaN samples */
        "spherical_triangle_to_square", /* the same triangles: NaN u for unit directions */
    };
    size_t k;
    if (getenv("MCWARP_FUZZ_STRICT")) return 0;
    for (k = 0; k < sizeof open_findings / sizeof open_findings[0]; ++k)
        if (!strncmp(name, open_findings[k], strlen(open_findings[k]))) return 1;
    return 0;
}

/* A parameter of extreme magnitude: some component nonzero and below sqrt(min normal),
 * or above 1 / sqrt(min normal), where products of parameters under- or overflow. */
static int MCW_FN(fz_extreme)(const MCW_FN(fz_entry) * e, MCW_T *const *pv) {
    int k, j;
    for (k = 0; e->pids[k] >= 0; ++k) {
        int id = e->pids[k];
        for (j = 0; j < mcw_param_get((size_t)id)->size; ++j) {
            MCW_T a = MCW_FABS(pv[id][j]);
            if ((a > 0 && a < MCW_SQRT_MIN) || (a > 1 / MCW_SQRT_MIN && a < (MCW_T)INFINITY))
                return 1;
        }
    }
    return 0;
}

/* A distinctive finite value marking outputs not yet written. */
#define FZ_SENTINEL MCW_R(-12345.678)

static void MCW_FN(fz_check_status)(const MCW_FN(fz_entry) * e, int status, size_t n) {
    int k;
    if (status == MCW_OK || status == MCW_ERR_INPUT) return;
    for (k = 0; e->pids[k] >= 0; ++k)
        if (status == MCW_ERR_PARAM - e->pids[k]) return;
    FZ_FAIL("%s_f%d_n(n=%zu): status %d is not OK, INPUT or one of its parameters' codes",
            e->name, MCW_PREC, n, status);
}

static int MCW_FN(fz_is_param_error)(const MCW_FN(fz_entry) * e, int status) {
    int k;
    for (k = 0; e->pids[k] >= 0; ++k)
        if (status == MCW_ERR_PARAM - e->pids[k]) return 1;
    return 0;
}

/* The checks on the outputs of one call (see docs/robustness.md, "Fuzzing"). */
static void MCW_FN(fz_check)(const MCW_FN(fz_entry) * e, size_t n, const MCW_T *in, MCW_T *out,
                             MCW_T *const *pv, int status) {
    size_t i, nbad = 0;
    int k;
    const int din = e->din, dout = e->dout;
    const int strict = getenv("MCWARP_FUZZ_STRICT") != NULL;
    const int extreme = MCW_FN(fz_extreme)(e, pv) || MCW_FN(fz_known_open)(e->name);
    MCW_FN(fz_check_status)(e, status, n);
    if (MCW_FN(fz_is_param_error)(e, status)) { /* parameters first: nothing written */
        for (i = 0; i < n * (size_t)dout; ++i)
            if (!(out[i] == FZ_SENTINEL))
                FZ_FAIL("%s_f%d_n: status %d (a parameter error) but out[%zu] was written",
                        e->name, MCW_PREC, status, i);
        return;
    }
    for (i = 0; i < n; ++i) {
        const MCW_T *x = in + i * (size_t)din, *y = out + i * (size_t)dout;
        int bad = !MCW_FN(fz_finite)(x, din), nan_out = 0;
        const char *why = NULL;
        if (e->kind == FZ_FWD)
            for (k = 0; k < din; ++k) bad |= !(x[k] >= 0 && x[k] <= 1);
        nbad += (size_t)bad;
        for (k = 0; k < dout; ++k) {
            if (y[k] == FZ_SENTINEL)
                FZ_FAIL("%s_f%d_n(n=%zu): out[%zu][%d] not written (status %d)", e->name,
                        MCW_PREC, n, i, k, status);
            nan_out |= y[k] != y[k];
        }
        /* A bad input point of a forward map may give NaN (or be clamped, then it must
         * be valid). */
        if (bad && nan_out && e->kind == FZ_FWD) continue;
        /* Tolerated unless MCWARP_FUZZ_STRICT is set (docs/robustness.md, "Fuzzing"): any
         * value from a pdf, inverse or function at a point off its support, non-finite or
         * not (a non-unit or zero direction, a point outside the disk ...: their
         * semantics are the edge table's), and non-finite results under a parameter of
         * extreme magnitude.  On the support every check holds. */
        if (!strict && e->kind != FZ_FWD &&
            MCW_FN(fz_domain_fails)(e->kind == FZ_FUNC ? "sphere" : e->domain, x, din, pv))
            continue;
        if (!strict && extreme) continue;
        if (e->kind == FZ_FWD) {
            why = MCW_FN(fz_domain_fails)(e->domain, y, dout, pv);
        } else if (e->kind == FZ_INV) {
            for (k = 0; k < dout && !why; ++k)
                if (!(y[k] >= 0 && y[k] < 1)) why = "u outside [0, 1)";
        } else { /* pdf or function: a finite value >= 0 */
            if (!(y[0] >= 0 && isfinite(y[0]))) why = "not finite and >= 0";
        }
        if (why) {
            char buf[400];
            int len = 0;
            for (k = 0; k < din; ++k)
                len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)x[k]);
            len += snprintf(buf + len, sizeof buf - (size_t)len, " ->");
            for (k = 0; k < dout; ++k)
                len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)y[k]);
            for (k = 0; e->pids[k] >= 0; ++k) {
                int j, id = e->pids[k];
                len += snprintf(buf + len, sizeof buf - (size_t)len, "; %s", mcw_param_get((size_t)id)->name);
                for (j = 0; j < mcw_param_get((size_t)id)->size; ++j)
                    len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)pv[id][j]);
            }
            FZ_FAIL("%s_f%d_n: output %s (n=%zu, point %zu, status %d, input %s:%s)", e->name,
                    MCW_PREC, why, n, i, status, bad ? "bad" : "good", buf);
        }
    }
    /* Status against the inputs: INPUT exactly when some input was non-finite (forward
     * maps: or outside [0, 1]); pdfs, inverses and functions may also refuse finite points
     * off their support (tolerant: see docs/robustness.md). */
    if (nbad && status != MCW_ERR_INPUT)
        FZ_FAIL("%s_f%d_n(n=%zu): %zu bad input points but status %d", e->name, MCW_PREC, n,
                nbad, status);
    if (!nbad && status != MCW_OK && e->kind == FZ_FWD)
        FZ_FAIL("%s_f%d_n(n=%zu): every u in [0, 1] but status %d", e->name, MCW_PREC, n,
                status);
}

/* A forward map's samples have a pdf > 0 (finite) and an inverse in [0, 1). */
static void MCW_FN(fz_check_pair)(const MCW_FN(fz_entry) * e, size_t n, const MCW_T *u,
                                  const MCW_T *x, MCW_T *const *pv) {
    const int lax = (getenv("MCWARP_FUZZ_STRICT") == NULL && MCW_FN(fz_extreme)(e, pv)) ||
                    MCW_FN(fz_known_open)(e->name);
    MCW_T *p = (MCW_T *)fz_alloc(n, sizeof(MCW_T));
    MCW_T *v = (MCW_T *)fz_alloc(n * (size_t)e->din, sizeof(MCW_T));
    size_t i;
    int s = e->pdf(n, x, pv, p), k;
    if (s != MCW_OK && !lax) FZ_FAIL("%s_pdf_f%d_n of its own samples: status %d", e->name, MCW_PREC, s);
    for (i = 0; i < n && !lax; ++i)
        if (!(p[i] > 0 && isfinite(p[i])))
            FZ_FAIL("%s_pdf_f%d_n of its sample: not finite and > 0 (sample %zu, u = %.9g %.9g, "
                    "pdf %g, first parameter %.17g)", e->name, MCW_PREC, i,
                    (double)u[i * (size_t)e->din],
                    (double)u[i * (size_t)e->din + (size_t)(e->din - 1)], (double)p[i],
                    e->pids[0] >= 0 ? (double)pv[e->pids[0]][0] : 0.0);
    if (e->inv) {
        s = e->inv(n, x, pv, v);
        if (s != MCW_OK && !lax)
            FZ_FAIL("inverse of %s_f%d_n of its own samples: status %d", e->name, MCW_PREC, s);
        for (i = 0; i < n * (size_t)e->din && !lax; ++i)
            if (!(v[i] >= 0 && v[i] < 1))
                FZ_FAIL("inverse of %s_f%d_n of a sample: outside [0, 1) (u = %g, first "
                        "parameter %.17g)", e->name, MCW_PREC, (double)v[i],
                        e->pids[0] >= 0 ? (double)pv[e->pids[0]][0] : 0.0);
    }
    (void)k;
    free(p);
    free(v);
}

/* One fuzz case of this precision. */
static void MCW_FN(fz_run)(fz_in *in) {
    unsigned pick_lo = fz_u8(in), pick = pick_lo | (fz_u8(in) << 8);
    const MCW_FN(fz_entry) *e = &MCW_FN(fz_table)[pick % FZ_NTABLE];
    unsigned mode = fz_u8(in);
    size_t n = fz_u8(in) % 65u, i, nin, nout;
    MCW_T *pv[MCW__PID_COUNT] = {0};
    MCW_T *inp, *out;
    int k, status;
    /* Parameters: each one from the fuzz bytes, in a buffer of exactly its size. */
    for (k = 0; e->pids[k] >= 0; ++k) {
        int id = e->pids[k];
        const mcw_param_info *info = mcw_param_get((size_t)id);
        pv[id] = (MCW_T *)fz_alloc((size_t)info->size, sizeof(MCW_T));
        if (info->size == 3)
            MCW_FN(fz_point)(in, pv[id], 3);
        else
            for (i = 0; i < (size_t)info->size; ++i) pv[id][i] = MCW_FN(fz_value)(in);
    }
    if (mode < 8) { /* n = 0 with NULL pointers: OK (or a parameter error) */
        status = e->fn(0, NULL, pv, NULL);
        if (!(status == MCW_OK || MCW_FN(fz_is_param_error)(e, status)))
            FZ_FAIL("%s_f%d_n(0, NULL, ..., NULL): status %d", e->name, MCW_PREC, status);
    } else if (mode < 24) { /* NULL with n > 0, or a count n * dim cannot hold */
        MCW_T one[3] = {MCW_R(0.5), MCW_R(0.5), MCW_R(0.5)}, res[3];
        size_t big = (size_t)-1 - (size_t)fz_u32(in) % ((size_t)-1 / 3u * 2u);
        if (mode < 12) {
            status = e->fn(n + 1, NULL, pv, res);
        } else if (mode < 16) {
            status = e->fn(n + 1, one, pv, NULL);
        } else {
            status = e->fn(big, one, pv, res);
        }
        if (!(MCW_FN(fz_is_param_error)(e, status) ||
              status == (mode < 16 ? MCW_ERR_NULL : MCW_ERR_SIZE)))
            FZ_FAIL("%s_f%d_n(mode %u, n = %zu): status %d", e->name, MCW_PREC, mode,
                    mode < 16 ? n + 1 : big, status);
    } else {
        nin = n * (size_t)e->din;
        nout = n * (size_t)e->dout;
        inp = (MCW_T *)fz_alloc(nin, sizeof(MCW_T));
        out = (MCW_T *)fz_alloc(nout, sizeof(MCW_T));
        for (i = 0; i < n; ++i) MCW_FN(fz_point)(in, inp + i * (size_t)e->din, e->din);
        for (i = 0; i < nout; ++i) out[i] = FZ_SENTINEL;
        status = e->fn(n, inp, pv, out);
        MCW_FN(fz_check)(e, n, inp, out, pv, status);
        if (status == MCW_OK && e->kind == FZ_FWD && n > 0)
            MCW_FN(fz_check_pair)(e, n, inp, out, pv);
        free(inp);
        free(out);
    }
    for (k = 0; k < MCW__PID_COUNT; ++k) free(pv[k]);
}

#undef FZ_NTABLE
#undef FZ_TOL
#undef FZ_SENTINEL
