/* tests/fuzz/fuzz_tabulated_body.h -- the tabulated-distribution harness for one precision
 * (included twice by fuzz_tabulated.c, inside impl/prec_begin.h / prec_end.h). */

#include "fuzz_values.h"

/* A weight: mostly ordinary non-negative values, with zeros and every edge value. */
static MCW_T MCW_FN(fzt_weight)(fz_in *in) {
    unsigned m = fz_u8(in);
    if (m < 64) return MCW_FN(fz_unit)(in);
    if (m < 96) return 0;
    return MCW_FN(fz_value)(in);
}

static int MCW_FN(fzt_build_status_ok)(int s) {
    return s == MCW_OK || s == MCW_ERR_NULL || s == MCW_ERR_SIZE || s == MCW_ERR_TABLE ||
           s == MCW_ERR_RANGE || s == MCW_ERR_WEIGHTS || s == MCW_ERR_ZERO_SUM;
}

#define FZT_POINT_STATUS(name, s)                                                        \
    if (!((s) == MCW_OK || (s) == MCW_ERR_INPUT))                                        \
    FZ_FAIL("%s_f%d_n on a built table: status %d", name, MCW_PREC, s)

/* One case: build a table of a kind chosen by the input from fuzzed weights in memory of a
 * fuzzed size and alignment, then (if it was built) sample, evaluate and invert it at
 * fuzzed points, checking statuses and the kind of every output. */
static void MCW_FN(fzt_run)(fz_in *in) {
    unsigned kind = fz_u8(in) % 5u, mmode = fz_u8(in);
    size_t n = fz_u8(in) % 65u, ny = 1 + fz_u8(in) % 8u, nw, need, size, off, i, np;
    MCW_T a = 0, b = 1, *w, *u, *x, *y, *v;
    int64_t *idx;
    unsigned char *buf, *mem;
    int s, bad_w = 0, all_zero = 1;
    if (kind == 4) { /* no table at all: random bytes must be refused, never read past */
        size = fz_u8(in) % 200u;
        buf = (unsigned char *)fz_alloc(size, 1);
        fz_bytes(in, buf, size);
        u = (MCW_T *)fz_alloc(2, sizeof(MCW_T));
        y = (MCW_T *)fz_alloc(2, sizeof(MCW_T));
        u[0] = u[1] = MCW_R(0.5);
        s = MCW_FN_N(mcw_distribution1d_sample)(buf, size, 1, u, y);
        if (s != MCW_ERR_TABLE && !(size == 0 && s == MCW_ERR_NULL))
            FZ_FAIL("distribution1d_sample_f%d_n on %zu random bytes: status %d", MCW_PREC, size, s);
        s = MCW_FN_N(mcw_distribution2d_sample)(buf, size, 1, u, y);
        if (s != MCW_ERR_TABLE && !(size == 0 && s == MCW_ERR_NULL))
            FZ_FAIL("distribution2d_sample_f%d_n on %zu random bytes: status %d", MCW_PREC, size, s);
        free(buf);
        free(u);
        free(y);
        return;
    }
    if (kind == 2) n = 1 + n % 16u; /* 2-D: n columns, ny rows */
    nw = kind == 2 ? n * ny : n;
    if (kind < 2 && fz_u8(in) < 96) {
        a = MCW_FN(fz_value)(in);
        b = MCW_FN(fz_value)(in);
    }
    w = (MCW_T *)fz_alloc(nw, sizeof(MCW_T));
    for (i = 0; i < nw; ++i) {
        w[i] = MCW_FN(fzt_weight)(in);
        bad_w |= !(w[i] >= 0 && isfinite(w[i]));
        all_zero &= w[i] == 0;
    }
    need = kind == 0   ? MCW_FN_N(mcw_distribution1d_size)(n)
           : kind == 1 ? MCW_FN_N(mcw_distribution1d_linear_size)(n)
           : kind == 2 ? MCW_FN_N(mcw_distribution2d_size)(n, ny)
                       : MCW_FN_N(mcw_alias_table_size)(n);
    /* memory: the exact size, or a few bytes short, at an 8-byte or odd alignment */
    size = need;
    if ((mmode & 3u) == 1u) size = need > (mmode >> 2) ? need - (mmode >> 2) : 0;
    off = (mmode & 12u) == 4u ? 1u + (mmode >> 4) % 7u : 0u;
    buf = (unsigned char *)fz_alloc(size + off + 8u, 1);
    mem = buf + ((8u - ((uintptr_t)buf & 7u)) & 7u) + off;
    s = kind == 0   ? MCW_FN_N(mcw_distribution1d_build)(mem, size, w, n, a, b)
        : kind == 1 ? MCW_FN_N(mcw_distribution1d_linear_build)(mem, size, w, n, a, b)
        : kind == 2 ? MCW_FN_N(mcw_distribution2d_build)(mem, size, w, n, ny)
                    : MCW_FN_N(mcw_alias_table_build)(mem, size, w, n);
    if (getenv("MCWARP_FUZZ_DEBUG")) { /* print the case (to turn a reproducer into a test) */
        fprintf(stderr, "kind %u f%d n %zu ny %zu size %zu/%zu off %zu a %.9g b %.9g: status %d; w", kind,
                MCW_PREC, n, ny, size, need, off, (double)a, (double)b, s);
        for (i = 0; i < nw; ++i) fprintf(stderr, " %.17g", (double)w[i]);
        fprintf(stderr, "\n");
    }
    if (!MCW_FN(fzt_build_status_ok)(s))
        FZ_FAIL("table kind %u build_f%d (n=%zu): status %d", kind, MCW_PREC, n, s);
    if (s == MCW_OK && (bad_w || all_zero || off || size < need))
        FZ_FAIL("table kind %u build_f%d (n=%zu): OK with %s", kind, MCW_PREC, n,
                bad_w ? "a bad weight" : all_zero ? "all weights zero" : "bad memory");
    if (s == MCW_OK) {
        /* the contract of every table a builder accepts (mcwarp/tabulated.h): samples of
         * u in [0, 1] in the support with a finite pdf (pmf) > 0 and an inverse in [0, 1);
         * no tolerance */
        MCW_T lo = a < b ? a : b, hi = a < b ? b : a;
        np = fz_u8(in) % 33u;
        u = (MCW_T *)fz_alloc(2 * np, sizeof(MCW_T));
        x = (MCW_T *)fz_alloc(2 * np, sizeof(MCW_T));
        y = (MCW_T *)fz_alloc(2 * np, sizeof(MCW_T));
        v = (MCW_T *)fz_alloc(2 * np, sizeof(MCW_T));
        idx = (int64_t *)fz_alloc(np, sizeof(int64_t));
        for (i = 0; i < 2 * np; ++i) u[i] = fz_u8(in) < 200 ? MCW_FN(fz_unit)(in) : MCW_FN(fz_value)(in);
        if (kind < 2) {
            int (*smp)(const void *, size_t, size_t, const MCW_T *, MCW_T *) =
                kind == 0 ? MCW_FN_N(mcw_distribution1d_sample) : MCW_FN_N(mcw_distribution1d_linear_sample);
            int (*pdf)(const void *, size_t, size_t, const MCW_T *, MCW_T *) =
                kind == 0 ? MCW_FN_N(mcw_distribution1d_pdf) : MCW_FN_N(mcw_distribution1d_linear_pdf);
            int (*inv)(const void *, size_t, size_t, const MCW_T *, MCW_T *) =
                kind == 0 ? MCW_FN_N(mcw_distribution1d_invert) : MCW_FN_N(mcw_distribution1d_linear_invert);
            s = smp(mem, size, np, u, x);
            FZT_POINT_STATUS("sample", s);
            s = pdf(mem, size, np, x, y);
            FZT_POINT_STATUS("pdf", s);
            s = inv(mem, size, np, x, v);
            FZT_POINT_STATUS("invert", s);
            for (i = 0; i < np; ++i) {
                if (!(u[i] >= 0 && u[i] <= 1)) continue;
                if (!(x[i] >= lo && x[i] <= hi))
                    FZ_FAIL("table kind %u sample_f%d: %g outside [%g, %g] (u = %g)", kind,
                            MCW_PREC, (double)x[i], (double)lo, (double)hi, (double)u[i]);
                if (!(y[i] > 0 && isfinite(y[i])))
                    FZ_FAIL("table kind %u pdf_f%d of a sample: %g, not finite and > 0 (x = %g)",
                            kind, MCW_PREC, (double)y[i], (double)x[i]);
                if (!(v[i] >= 0 && v[i] < 1))
                    FZ_FAIL("table kind %u invert_f%d of a sample: %g outside [0, 1)", kind,
                            MCW_PREC, (double)v[i]);
            }
            /* pdf and inverse at arbitrary points: >= 0 (0 outside) and in [0, 1) */
            for (i = 0; i < np; ++i) x[i] = MCW_FN(fz_value)(in);
            s = pdf(mem, size, np, x, y);
            FZT_POINT_STATUS("pdf", s);
            s = inv(mem, size, np, x, v);
            FZT_POINT_STATUS("invert", s);
            for (i = 0; i < np; ++i)
                if (x[i] == x[i] && !(y[i] >= 0 && isfinite(y[i]) && v[i] >= 0 && v[i] < 1))
                    FZ_FAIL("table kind %u pdf/invert_f%d at x = %g: %g, %g", kind, MCW_PREC,
                            (double)x[i], (double)y[i], (double)v[i]);
            if (kind == 0) {
                s = MCW_FN_N(mcw_distribution1d_sample_discrete)(mem, size, np, u, idx, y, v);
                FZT_POINT_STATUS("sample_discrete", s);
                for (i = 0; i < np; ++i)
                    if (u[i] >= 0 && u[i] <= 1 &&
                        !(idx[i] >= 0 && (size_t)idx[i] < n && y[i] > 0 && y[i] <= 1 &&
                          v[i] >= 0 && v[i] < 1))
                        FZ_FAIL("sample_discrete_f%d: index %lld, prob %g, u' %g (u = %g)",
                                MCW_PREC, (long long)idx[i], (double)y[i], (double)v[i], (double)u[i]);
                for (i = 0; i < np; ++i) { /* any index: negative, past the end, huge */
                    uint64_t r = fz_u64(in);
                    idx[i] = (int64_t)((r >> (fz_u8(in) % 64u)) - 8u);
                }
                s = MCW_FN_N(mcw_distribution1d_pmf)(mem, size, np, idx, y);
                FZT_POINT_STATUS("pmf", s);
                for (i = 0; i < np; ++i)
                    if (idx[i] >= 0 && !(y[i] >= 0 && y[i] <= 1))
                        FZ_FAIL("pmf_f%d(%lld) = %g", MCW_PREC, (long long)idx[i], (double)y[i]);
            }
        } else if (kind == 2) {
            s = MCW_FN_N(mcw_distribution2d_sample)(mem, size, np, u, x);
            FZT_POINT_STATUS("distribution2d_sample", s);
            s = MCW_FN_N(mcw_distribution2d_pdf)(mem, size, np, x, y);
            FZT_POINT_STATUS("distribution2d_pdf", s);
            s = MCW_FN_N(mcw_distribution2d_invert)(mem, size, np, x, v);
            FZT_POINT_STATUS("distribution2d_invert", s);
            for (i = 0; i < np; ++i) {
                if (!(u[2 * i] >= 0 && u[2 * i] <= 1 && u[2 * i + 1] >= 0 && u[2 * i + 1] <= 1))
                    continue;
                if (!(x[2 * i] >= 0 && x[2 * i] <= 1 && x[2 * i + 1] >= 0 && x[2 * i + 1] <= 1))
                    FZ_FAIL("distribution2d_sample_f%d: (%g, %g) outside [0, 1]^2", MCW_PREC,
                            (double)x[2 * i], (double)x[2 * i + 1]);
                if (!(y[i] > 0 && isfinite(y[i])))
                    FZ_FAIL("distribution2d_pdf_f%d of a sample: %g", MCW_PREC, (double)y[i]);
                if (!(v[2 * i] >= 0 && v[2 * i] < 1 && v[2 * i + 1] >= 0 && v[2 * i + 1] < 1))
                    FZ_FAIL("distribution2d_invert_f%d of a sample: (%g, %g)", MCW_PREC,
                            (double)v[2 * i], (double)v[2 * i + 1]);
            }
        } else {
            s = MCW_FN_N(mcw_alias_table_sample)(mem, size, np, u, idx);
            FZT_POINT_STATUS("alias_table_sample", s);
            for (i = 0; i < np; ++i)
                if (u[i] >= 0 && u[i] <= 1 && !(idx[i] >= 0 && (size_t)idx[i] < n))
                    FZ_FAIL("alias_table_sample_f%d: index %lld of %zu", MCW_PREC, (long long)idx[i], n);
            s = MCW_FN_N(mcw_alias_table_sample2)(mem, size, np, u, idx);
            FZT_POINT_STATUS("alias_table_sample2", s);
            for (i = 0; i < np; ++i)
                if (u[2 * i] >= 0 && u[2 * i] <= 1 && u[2 * i + 1] >= 0 && u[2 * i + 1] <= 1 &&
                    !(idx[i] >= 0 && (size_t)idx[i] < n))
                    FZ_FAIL("alias_table_sample2_f%d: index %lld of %zu", MCW_PREC, (long long)idx[i], n);
            s = MCW_FN_N(mcw_alias_table_pmf)(mem, size, np, idx, y);
            FZT_POINT_STATUS("alias_table_pmf", s);
            for (i = 0; i < np; ++i)
                if (u[2 * i] >= 0 && u[2 * i] <= 1 && u[2 * i + 1] >= 0 && u[2 * i + 1] <= 1 &&
                    !(y[i] > 0 && y[i] <= 1))
                    FZ_FAIL("alias_table_pmf_f%d of a sampled index %lld: %g", MCW_PREC,
                            (long long)idx[i], (double)y[i]);
        }
        /* a table of one kind is not a table of another, nor of the other precision */
        s = kind == 3 ? MCW_FN_N(mcw_distribution1d_sample)(mem, size, np, u, x)
                      : MCW_FN_N(mcw_alias_table_sample)(mem, size, np, u, idx);
        if (s != MCW_ERR_TABLE) FZ_FAIL("table kind %u read as another kind: status %d", kind, s);
        free(u);
        free(x);
        free(y);
        free(v);
        free(idx);
    }
    free(w);
    free(buf);
}
