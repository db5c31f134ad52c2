/* tests/fuzz/fuzz_warps_body.h -- the warp harness for one precision (included twice by
 * fuzz_warps.c, inside impl/prec_begin.h / prec_end.h).
 *
 * Every batch entry point of the registry -- each warp's forward map, pdf and inverse
 * (MCW_REGISTRY) and each non-warp function (MCW_FUNCTIONS) -- gets a wrapper of one
 * signature, (n, in, parameter pointers by id, out), and a row of the table below, by
 * expanding the X-macro lists exactly as impl/kernels.h does: a new registry line is
 * fuzzed with no new code here. */

#include "fuzz_values.h"

#if MCW_PREC == 32
#define FZ_PROBE_MAX FLT_MAX
#else
#define FZ_PROBE_MAX DBL_MAX
#endif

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
            /* relative slack, plus 64 denormal ulps (rounding of denormal coordinates) */
            span = (MCW_FABS(lo) > MCW_FABS(hi) ? MCW_FABS(lo) : MCW_FABS(hi)) * FZ_TOL +
                   64 * (MCW_MIN_NORMAL * MCW_EPS);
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

/* The documented-bad input points (docs/robustness.md, "Edge inputs"), classified as the
 * library classifies them: FZ_GOOD, FZ_NONFINITE (a component NaN or +-Inf), FZ_NONUNIT (a
 * finite direction argument -- a point of a sphere / hemisphere warp's pdf or inverse, or
 * of a 3-D function -- with | |w|^2 - 1 | > mcw_unit_tolerance(), |w|^2 summed in the
 * point's precision as impl/common.inl's mcw__bad_dir3 sums it, so the boundary is the
 * library's), FZ_BADU (a forward map's u outside [0, 1]). */
static int MCW_FN(fz_classify)(const MCW_FN(fz_entry) * e, const MCW_T *x) {
    int k;
    if (!MCW_FN(fz_finite)(x, e->din)) return FZ_NONFINITE;
    if (e->kind == FZ_FWD) {
        for (k = 0; k < e->din; ++k)
            if (!(x[k] >= 0 && x[k] <= 1)) return FZ_BADU;
        return FZ_GOOD;
    }
    if (e->din == 3 && (e->kind == FZ_FUNC || !strcmp(e->domain, "sphere") ||
                        !strcmp(e->domain, "hemisphere"))) {
        MCW_T d = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1;
        if (!((double)MCW_FABS(d) <= mcw_unit_tolerance())) return FZ_NONUNIT;
    }
    return FZ_GOOD;
}

/* A good point clearly off the warp's domain (by more than FZ_TOL), where the pdf is 0;
 * domains without an outside (sphere, line, plane) and the 3-D triangle are not tested. */
static int MCW_FN(fz_off_domain)(const char *domain, const MCW_T *x, MCW_T *const *pv) {
    const MCW_T t = FZ_TOL;
    if (!strcmp(domain, "interval")) return x[0] < -t || x[0] > 1 + t;
    if (!strcmp(domain, "symmetric_interval")) return x[0] < -1 - t || x[0] > 1 + t;
    if (!strcmp(domain, "half_line"))
        return x[0] < -t || x[0] > pv[MCW__PID_x_max][0] * (1 + t);
    if (!strcmp(domain, "square"))
        return x[0] < -t || x[0] > 1 + t || x[1] < -t || x[1] > 1 + t;
    if (!strcmp(domain, "symmetric_square"))
        return x[0] < -1 - t || x[0] > 1 + t || x[1] < -1 - t || x[1] > 1 + t;
    if (!strcmp(domain, "disk")) return x[0] * x[0] + x[1] * x[1] > 1 + t;
    if (!strcmp(domain, "triangle")) return x[0] < -t || x[1] < -t || x[0] + x[1] > 1 + t;
    if (!strcmp(domain, "hemisphere")) return x[2] < -t;
    return 0;
}

static void MCW_FN(fz_report)(const MCW_FN(fz_entry) * e, size_t n, size_t i, const MCW_T *x,
                              const MCW_T *y, MCW_T *const *pv, int status, int cls,
                              const char *why) {
    static const char *const cls_name[] = {"good", "non-finite", "non-unit", "u outside [0, 1]"};
    char buf[400];
    int len = 0, k;
    for (k = 0; k < e->din; ++k)
        len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)x[k]);
    len += snprintf(buf + len, sizeof buf - (size_t)len, " ->");
    for (k = 0; k < e->dout; ++k)
        len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)y[k]);
    for (k = 0; e->pids[k] >= 0; ++k) {
        int j, id = e->pids[k];
        len += snprintf(buf + len, sizeof buf - (size_t)len, "; %s", mcw_param_get((size_t)id)->name);
        for (j = 0; j < mcw_param_get((size_t)id)->size; ++j)
            len += snprintf(buf + len, sizeof buf - (size_t)len, " %.17g", (double)pv[id][j]);
    }
    FZ_FAIL("%s_f%d_n: output %s (n=%zu, point %zu, status %d, input %s:%s)", e->name,
            MCW_PREC, why, n, i, status, cls_name[cls], buf);
}

/* The checks on the outputs of one call: the documented contract, point by point (see
 * docs/robustness.md, "Fuzzing").  No tolerance: every entry, every parameter the
 * validators accept (extreme magnitudes included), every point. */
static void MCW_FN(fz_check)(const MCW_FN(fz_entry) * e, size_t n, const MCW_T *in, MCW_T *out,
                             MCW_T *const *pv, int status) {
    size_t i, nbad = 0;
    int k;
    const int din = e->din, dout = e->dout;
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
        const int cls = MCW_FN(fz_classify)(e, x);
        int nan_out = 0, all_nan = 1;
        const char *why = NULL;
        nbad += cls != FZ_GOOD;
        for (k = 0; k < dout; ++k) {
            if (y[k] == FZ_SENTINEL)
                FZ_FAIL("%s_f%d_n(n=%zu): out[%zu][%d] not written (status %d)", e->name,
                        MCW_PREC, n, i, k, status);
            nan_out |= y[k] != y[k];
            all_nan &= y[k] != y[k];
        }
        if (cls == FZ_NONUNIT) { /* pdf and function exactly 0, inverse NaN */
            if (e->kind == FZ_INV ? !all_nan : !(y[0] == 0))
                why = e->kind == FZ_INV ? "not NaN at a non-unit direction"
                                        : "not 0 at a non-unit direction";
        } else if (cls != FZ_GOOD && nan_out) {
            /* a non-finite point (or u outside [0, 1]): NaN propagates ... */
        } else { /* ... or the value is clamped, then it is a value of its kind */
            if (e->kind == FZ_FWD) {
                why = MCW_FN(fz_domain_fails)(e->domain, y, dout, pv);
            } else if (e->kind == FZ_INV) {
                for (k = 0; k < dout && !why; ++k)
                    if (!(y[k] >= 0 && y[k] < 1)) why = "u outside [0, 1)";
            } else if (!(y[0] >= 0 && isfinite(y[0]))) {
                why = "not finite and >= 0";
            } else if (e->kind == FZ_PDF && cls == FZ_GOOD &&
                       MCW_FN(fz_off_domain)(e->domain, x, pv) && !(y[0] == 0)) {
                why = "not 0 off the domain";
            }
        }
        if (why) MCW_FN(fz_report)(e, n, i, x, y, pv, status, cls, why);
    }
    /* Status against the inputs: MCW_ERR_INPUT exactly when some point is documented-bad. */
    if (nbad && status != MCW_ERR_INPUT)
        FZ_FAIL("%s_f%d_n(n=%zu): %zu bad input points but status %d", e->name, MCW_PREC, n,
                nbad, status);
    if (!nbad && status != MCW_OK)
        FZ_FAIL("%s_f%d_n(n=%zu): every point good but status %d", e->name, MCW_PREC, n,
                status);
}

/* A forward map's samples have a pdf > 0 (finite) and an inverse in [0, 1), with MCW_OK. */
static void MCW_FN(fz_check_pair)(const MCW_FN(fz_entry) * e, size_t n, const MCW_T *u,
                                  const MCW_T *x, MCW_T *const *pv) {
    MCW_T *p = (MCW_T *)fz_alloc(n, sizeof(MCW_T));
    MCW_T *v = (MCW_T *)fz_alloc(n * (size_t)e->din, sizeof(MCW_T));
    size_t i;
    int s = e->pdf(n, x, pv, p);
    if (s != MCW_OK) FZ_FAIL("%s_pdf_f%d_n of its own samples: status %d", e->name, MCW_PREC, s);
    for (i = 0; i < n; ++i)
        if (!(p[i] > 0 && isfinite(p[i])))
            FZ_FAIL("%s_pdf_f%d_n of its sample: not finite and > 0 (sample %zu, u = %.9g %.9g, "
                    "pdf %g, first parameter %.17g)", e->name, MCW_PREC, i,
                    (double)u[i * (size_t)e->din],
                    (double)u[i * (size_t)e->din + (size_t)(e->din - 1)], (double)p[i],
                    e->pids[0] >= 0 ? (double)pv[e->pids[0]][0] : 0.0);
    if (e->inv) {
        s = e->inv(n, x, pv, v);
        if (s != MCW_OK)
            FZ_FAIL("inverse of %s_f%d_n of its own samples: status %d", e->name, MCW_PREC, s);
        for (i = 0; i < n * (size_t)e->din; ++i)
            if (!(v[i] >= 0 && v[i] < 1))
                FZ_FAIL("inverse of %s_f%d_n of a sample: outside [0, 1) (u = %g, first "
                        "parameter %.17g)", e->name, MCW_PREC, (double)v[i],
                        e->pids[0] >= 0 ? (double)pv[e->pids[0]][0] : 0.0);
    }
    free(p);
    free(v);
}

/* Fixed probe points, the rows of docs/robustness.md "Edge inputs": every real call is
 * followed by one call on these with the same (fuzzed) parameters, so the contract is
 * checked at each documented edge for every entry and every parameter set of the corpus,
 * whatever points the corpus happens to hold (it is minimised for coverage, and the
 * branch-free kernels give an off-support point no edge of its own).  Forward maps get
 * u at and one ulp beyond the edges of [0, 1], NaN and Inf; pdfs, inverses and functions
 * points on and off bounded supports, far off (|x|^2 overflowing), non-unit and zero
 * directions, below the hemisphere, and NaN / Inf components. */
static size_t MCW_FN(fz_probes)(const MCW_FN(fz_entry) * e, MCW_T *x) {
    const MCW_T big = FZ_PROBE_MAX, inf = (MCW_T)INFINITY, nan = MCW_NAN;
    const MCW_T one_m = MCW_ONE_MINUS_EPS, one_p = 1 + MCW_EPS, tiny = MCW_MIN_NORMAL * MCW_EPS;
    const MCW_T u1[] = {0, -MCW_R(0.0), one_m, 1, one_p, -tiny, nan, inf, -inf, MCW_R(0.5)};
    const MCW_T u2[][2] = {{0, 0}, {1, 1}, {one_m, MCW_R(0.5)}, {-MCW_R(0.0), MCW_R(0.5)},
                           {one_p, MCW_R(0.5)}, {MCW_R(0.5), -tiny}, {nan, MCW_R(0.5)},
                           {MCW_R(0.5), -inf}, {MCW_R(0.5), MCW_R(0.5)}, {one_m, one_m}};
    const MCW_T x1[] = {MCW_R(1.5), MCW_R(-0.5), 2, -MCW_R(1e30), MCW_R(1e30), big, -big,
                        nan, inf, -inf, MCW_R(0.5), -MCW_R(0.0)};
    const MCW_T x2[][2] = {{MCW_R(0.9375), MCW_R(0.9375)}, {MCW_R(1.5), MCW_R(0.5)},
                           {MCW_R(-0.5), MCW_R(0.5)}, {2, 0}, {0, -2}, {-big, 0}, {big, big},
                           {-big, -MCW_R(1e30)}, {0, MCW_R(1e30)}, {nan, MCW_R(0.5)},
                           {inf, 0}, {MCW_R(0.5), MCW_R(0.5)}, {MCW_R(0.8), MCW_R(0.8)},
                           {MCW_R(0.25), MCW_R(0.25)}};
    const MCW_T x3[][3] = {{0, 0, 0}, {0, 0, 2}, {0, 0, MCW_R(1e30)}, {0, 0, -1},
                           {0, MCW_R(0.6), MCW_R(-0.8)}, {0, MCW_R(0.6), MCW_R(0.8)},
                           {nan, 1, 2}, {2, MCW_R(0.75), inf}, {1, 0, 0}, {big, 0, 0},
                           {0, 0, MCW_R(1.001)}, {MCW_R(1e-30), 0, 0}, {MCW_R(-0.6), 0, MCW_R(0.8)},
                           {0, 0, 1}, {MCW_R(0.36), MCW_R(0.48), MCW_R(0.8)}};
    const MCW_T *src;
    size_t count, k;
    if (e->kind == FZ_FWD) {
        src = e->din == 1 ? u1 : u2[0];
        count = e->din == 1 ? sizeof u1 / sizeof u1[0] : sizeof u2 / sizeof u2[0];
    } else if (e->din == 1) {
        src = x1, count = sizeof x1 / sizeof x1[0];
    } else if (e->din == 2) {
        src = x2[0], count = sizeof x2 / sizeof x2[0];
    } else {
        src = x3[0], count = sizeof x3 / sizeof x3[0];
    }
    if (x)
        for (k = 0; k < count * (size_t)e->din; ++k) x[k] = src[k];
    return count;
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
        /* the same parameters at the fixed probe points */
        n = MCW_FN(fz_probes)(e, NULL);
        inp = (MCW_T *)fz_alloc(n * (size_t)e->din, sizeof(MCW_T));
        out = (MCW_T *)fz_alloc(n * (size_t)e->dout, sizeof(MCW_T));
        MCW_FN(fz_probes)(e, inp);
        for (i = 0; i < n * (size_t)e->dout; ++i) out[i] = FZ_SENTINEL;
        status = e->fn(n, inp, pv, out);
        MCW_FN(fz_check)(e, n, inp, out, pv, status);
        free(inp);
        free(out);
    }
    for (k = 0; k < MCW__PID_COUNT; ++k) free(pv[k]);
}

#undef FZ_NTABLE
#undef FZ_TOL
#undef FZ_SENTINEL
#undef FZ_PROBE_MAX
