/* mcwarp/impl/tabulated.inl -- body of mcwarp/tabulated.h for one precision.
 *
 * Tables: a mcw_table_header, then arrays of MCW_T (and uint32_t for the alias table):
 *   distribution1d         cdf[n + 1]
 *   distribution1d_linear  cdf[n], ends[2 (n - 1)]  (segment k: density at its left and
 *                          right end, ends[2k], ends[2k + 1])
 *   distribution2d         marginal cdf[m + 1], then m conditional cdfs of n + 1 values
 *   alias_table            q[n], pmf[n], alias[n] (uint32_t)
 * Builders read the weights in the table's precision and sum them in float64.
 */
#if MCW_PREC == 32
#define MCW__TAB_NEXT nextafterf
#else
#define MCW__TAB_NEXT nextafter
#endif
#define MCW__TAB_CDF(table) ((const MCW_T *)((const char *)(table) + MCW_TABLE_HEADER_BYTES))
#define MCW__TAB_CDF_W(mem) ((MCW_T *)((char *)(mem) + MCW_TABLE_HEADER_BYTES))

/* ---------------------------------------------------------------- shared helpers */

/* Check n weights (stride 1): status, and the largest weight in *wmax. */
static inline int MCW_FN(mcw__tab_check)(const MCW_T *w, size_t n, double *wmax) {
    size_t i;
    double mx = 0.0;
    for (i = 0; i < n; ++i) {
        double v = (double)w[i];
        if (!(v >= 0.0) || !(v <= DBL_MAX)) return MCW_ERR_WEIGHTS; /* negative, NaN, Inf */
        if (v > mx) mx = v;
    }
    if (!(mx > 0.0)) return MCW_ERR_ZERO_SUM;
    *wmax = mx;
    return MCW_OK;
}

/* The weights are scaled by pre * inv, inv = 1 / (wmax * pre): pre is 1 (so w * pre * inv
 * is w * inv, bit for bit) unless the largest weight is a float64 denormal, whose 1 / wmax
 * overflows (found by fuzzing: every pmf and cdf was NaN); then pre = 2^600, which scales
 * the weights exactly. */
static inline double MCW_FN(mcw__tab_pre)(double wmax) {
    return wmax < DBL_MIN ? ldexp(1.0, 600) : 1.0; /* no hex literal: C++11 includes this */
}

/* Compensated sum of w[i] * pre * inv over n weights, in float64. */
static inline double MCW_FN(mcw__tab_sum)(const MCW_T *w, size_t n, double pre, double inv) {
    size_t i;
    double s = 0.0, c = 0.0;
    for (i = 0; i < n; ++i) mcw__neumaier_add_f64(&s, &c, (double)w[i] * pre * inv);
    return s + c;
}

/* cdf[0..n] of n weights scaled by pre * inv, whose compensated sum is total (> 0): the running
 * compensated prefix over total, rounded once; cdf[0] = 0, cdf[n] = 1, monotone, and a
 * zero weight repeats the previous value exactly. */
static inline void MCW_FN(mcw__tab_fill_cdf)(const MCW_T *w, size_t n, double pre, double inv,
                                             double total,
                                             MCW_T *cdf) {
    size_t i;
    double s = 0.0, c = 0.0;
    cdf[0] = MCW_R(0.0);
    for (i = 0; i < n; ++i) {
        MCW_T v;
        mcw__neumaier_add_f64(&s, &c, (double)w[i] * pre * inv);
        v = (MCW_T)((s + c) / total);
        if (w[i] == 0 || v < cdf[i]) v = cdf[i];
        cdf[i + 1] = v > MCW_R(1.0) ? MCW_R(1.0) : v;
    }
    cdf[n] = MCW_R(1.0);
}

/* The bin of x among n bins of width 1/scale starting at a, clamped to [0, n - 1]; the
 * one lookup every pdf, inverse and sampling guard uses. */
static inline size_t MCW_FN(mcw__tab_bin)(MCW_T x, MCW_T a, MCW_T scale, size_t n) {
    MCW_T v = (x - a) * scale;
    size_t j;
    if (!(v > 0)) return 0;
    if (!(v < (MCW_T)n)) return n - 1;
    j = (size_t)v;
    return j < n ? j : n - 1;
}

/* The largest i < n with cdf[i] <= u (u clamped to [0, 1 - ulp]; cdf[0] = 0, cdf[n] = 1),
 * so cdf[i] <= u < cdf[i + 1]; *t = the remapped offset (u - cdf[i]) / (cdf[i+1] - cdf[i])
 * in [0, 1 - ulp]. */
static inline size_t MCW_FN(mcw__tab_find)(const MCW_T *cdf, size_t n, MCW_T u, MCW_T *t) {
    size_t lo = 0, hi = n;
    u = MCW_FN(mcw__clamp_open)(u);
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (cdf[mid] <= u)
            lo = mid;
        else
            hi = mid;
    }
    *t = MCW_FN(mcw__clamp_open)((u - cdf[lo]) / (cdf[lo + 1] - cdf[lo]));
    return lo;
}

/* The point at offset t in bin i of n bins of width `width` from a: a + (i + t) width,
 * stepped by ulps until mcw__tab_bin finds bin i again (rounding can carry it over a bin
 * edge), else the bin's centre; kept in [a, a + n width]. */
static inline MCW_T MCW_FN(mcw__tab_place)(size_t i, MCW_T t, MCW_T a, MCW_T width, MCW_T scale,
                                          MCW_T b, size_t n) {
    MCW_T x = a + ((MCW_T)i + t) * width;
    int k;
    if (x > b) x = b;
    if (x < a) x = a;
    for (k = 0; k < 64; ++k) {
        size_t j = MCW_FN(mcw__tab_bin)(x, a, scale, n);
        if (j == i) return x;
        x = MCW__TAB_NEXT(x, j > i ? -(MCW_T)HUGE_VAL : (MCW_T)HUGE_VAL);
    }
    return a + ((MCW_T)i + MCW_R(0.5)) * width;
}

/* A bin's density: its stored probability w times bins per unit length, at least the
 * smallest normal number when w > 0 (so a reachable bin never reports 0 by underflow). */
static inline MCW_T MCW_FN(mcw__tab_density)(MCW_T w, MCW_T scale) {
    MCW_T p = w * scale;
    return (w > 0 && !(p >= MCW_MIN_NORMAL)) ? MCW_MIN_NORMAL : p;
}

/* Checks an interval [a, b] of n bins: a < b, both finite, b - a finite in this
 * precision, its bins (b - a) / n not underflowing to 0 and 2 n / (b - a) finite, and
 * each bin at least 4 spacings of this precision's numbers at max(|a|, |b|) wide (the
 * spacing just below that magnitude, the largest in [a, b]): then every bin holds
 * representable points that mcw__tab_bin maps to it, so a sample's pdf lookup finds the
 * sampled bin (found by fuzzing: 31 bins on [1 - 3 2^-24, 1 + 3 2^-23] in float32 put
 * several bins on one float, and a sample's pdf lookup landed in a zero bin). */
static inline int MCW_FN(mcw__tab_range)(MCW_T a, MCW_T b, size_t n) {
    double w = (double)b - (double)a;
    MCW_T mag;
    if (!(a == a && b == b && w > 0.0)) return MCW_ERR_RANGE;
    if (!((MCW_T)w < (MCW_T)HUGE_VAL) || !((MCW_T)(w / (double)n) > 0) ||
        !((MCW_T)(2.0 * (double)n / w) < (MCW_T)HUGE_VAL))
        return MCW_ERR_RANGE;
    mag = MCW_FABS(a) > MCW_FABS(b) ? MCW_FABS(a) : MCW_FABS(b);
    if (w < 4.0 * (double)n * ((double)mag - (double)MCW__TAB_NEXT(mag, MCW_R(0.0))))
        return MCW_ERR_RANGE;
    return MCW_OK;
}

static inline void MCW_FN(mcw__tab_header)(void *mem, unsigned kind, size_t n, size_t m,
                                           size_t bytes, double a, double b, double segments,
                                           double integral) {
    mcw_table_header *h = (mcw_table_header *)mem;
    h->tag = MCW_TABLE_TAG(kind, MCW_PREC);
    h->n = (uint64_t)n;
    h->m = (uint64_t)m;
    h->bytes = (uint64_t)bytes;
    h->a = a;
    h->b = b;
    h->scale = segments / (b - a);
    h->width = (b - a) / segments;
    h->integral = integral;
    h->reserved[0] = h->reserved[1] = h->reserved[2] = 0.0;
}

/* ------------------------------------------------ piecewise-constant 1-D distribution */

/** Bytes a piecewise-constant table of n bins needs (header + n + 1 reals); 0 if n == 0
 *  or n > MCW_TABLE_MAX_N. */
static inline size_t MCW_FN(mcw_distribution1d_size)(size_t n) {
    if (n == 0 || n > MCW_TABLE_MAX_N) return 0;
    return mcw__tab_bytes(n + 1, sizeof(MCW_T), 0);
}

/** Build the piecewise-constant distribution on [a, b] whose density is proportional to
 *  n equal-width bins of the given weights (f(x) = w[i] on bin i).  mem: `size` bytes,
 *  8-byte aligned, at least mcw_distribution1d_size(n).  Returns MCW_OK; MCW_ERR_NULL
 *  (mem or weights NULL), MCW_ERR_SIZE (n == 0 or too large), MCW_ERR_TABLE (size too
 *  small, misaligned), MCW_ERR_RANGE ([a, b] empty or not finite, or its bins narrower
 *  than 4 spacings of MCW_T at max(|a|, |b|): see mcwarp/tabulated.h), MCW_ERR_WEIGHTS (a
 *  weight negative, NaN or Inf), MCW_ERR_ZERO_SUM (all zero); on error mem is unchanged.
 *  The header's integral is sum(w) (b - a) / n.  The cdf is the float64 compensated
 *  prefix sum of w / max(w), over the total, rounded once (see mcwarp/tabulated.h). */
static inline int MCW_FN(mcw_distribution1d_build)(void *mem, size_t size, const MCW_T *weights,
                                                  size_t n, MCW_T a, MCW_T b) {
    size_t need = MCW_FN(mcw_distribution1d_size)(n);
    double wmax = 0.0, pre, inv, total;
    int st = mcw__tab_memory(mem, size, need);
    if (st == MCW_OK && !weights) st = MCW_ERR_NULL;
    if (st == MCW_OK) st = MCW_FN(mcw__tab_range)(a, b, n);
    if (st == MCW_OK) st = MCW_FN(mcw__tab_check)(weights, n, &wmax);
    if (st != MCW_OK) return st;
    pre = MCW_FN(mcw__tab_pre)(wmax);
    inv = 1.0 / (wmax * pre);
    total = MCW_FN(mcw__tab_sum)(weights, n, pre, inv);
    MCW_FN(mcw__tab_fill_cdf)(weights, n, pre, inv, total, MCW__TAB_CDF_W(mem));
    MCW_FN(mcw__tab_header)(mem, MCW_TABLE_KIND_1D, n, 1, need, (double)a, (double)b, (double)n,
                            total * wmax * (((double)b - (double)a) / (double)n));
    return MCW_OK;
}

/** Sample the piecewise-constant distribution: x in [a, b] from one uniform u in [0, 1]
 *  (u = 1 is taken as 1 - ulp), with density mcw_distribution1d_pdf (length measure).
 *  The bin is the largest i with cdf[i] <= u, the position in it the remapped offset
 *  (u - cdf[i]) / (cdf[i+1] - cdf[i]) (pbrt-v4 PiecewiseConstant1D::Sample), so the map
 *  is monotone and invertible.  NaN u gives NaN. */
static inline MCW_T MCW_FN(mcw_distribution1d_sample)(const void *table, MCW_T u) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t n = (size_t)h->n, i;
    MCW_T t;
    if (u != u) return MCW_NAN;
    i = MCW_FN(mcw__tab_find)(MCW__TAB_CDF(table), n, u, &t);
    return MCW_FN(mcw__tab_place)(i, t, (MCW_T)h->a, (MCW_T)h->width, (MCW_T)h->scale,
                                 (MCW_T)h->b, n);
}

/** Density of mcw_distribution1d_sample at x, in the length measure: on bin i, the stored
 *  probability cdf[i+1] - cdf[i] times n / (b - a) (= w[i] / integral to the cdf's
 *  rounding); 0 outside [a, b]; NaN for NaN x.  A bin with positive stored probability
 *  reports at least the smallest normal number. */
static inline MCW_T MCW_FN(mcw_distribution1d_pdf)(const void *table, MCW_T x) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    MCW_T a = (MCW_T)h->a, scale = (MCW_T)h->scale;
    size_t j;
    if (x != x) return MCW_NAN;
    if (!(x >= a && x <= (MCW_T)h->b)) return MCW_R(0.0);
    j = MCW_FN(mcw__tab_bin)(x, a, scale, (size_t)h->n);
    return MCW_FN(mcw__tab_density)(cdf[j + 1] - cdf[j], scale);
}

/** Inverse of mcw_distribution1d_sample: the cdf at x, cdf[j] + s (cdf[j+1] - cdf[j]) for
 *  x at offset s in bin j, clamped to [0, 1 - ulp]; x outside [a, b] is clamped to it
 *  first; NaN for NaN x.  In a zero-weight bin it returns the bin's cdf value (no u
 *  samples there). */
static inline MCW_T MCW_FN(mcw_distribution1d_invert)(const void *table, MCW_T x) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    MCW_T a = (MCW_T)h->a, b = (MCW_T)h->b, scale = (MCW_T)h->scale, s;
    size_t j;
    if (x != x) return MCW_NAN;
    x = x < a ? a : (x > b ? b : x);
    j = MCW_FN(mcw__tab_bin)(x, a, scale, (size_t)h->n);
    s = (x - a) * scale - (MCW_T)j;
    s = s < 0 ? MCW_R(0.0) : (s > 1 ? MCW_R(1.0) : s);
    return MCW_FN(mcw__clamp_open)(cdf[j] + s * (cdf[j + 1] - cdf[j]));
}

/** Discrete sampling of the same table: the bin index i for u (as mcw_distribution1d_sample
 *  chooses it), its probability cdf[i+1] - cdf[i] in *prob and the remapped uniform
 *  (u - cdf[i]) / (cdf[i+1] - cdf[i]) in [0, 1 - ulp] in *u_remapped (either may be NULL).
 *  NaN u gives index 0 with NaN outputs. */
static inline size_t MCW_FN(mcw_distribution1d_sample_discrete)(const void *table, MCW_T u,
                                                               MCW_T *prob, MCW_T *u_remapped) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    MCW_T t;
    size_t i;
    if (u != u) {
        if (prob) *prob = MCW_NAN;
        if (u_remapped) *u_remapped = MCW_NAN;
        return 0;
    }
    i = MCW_FN(mcw__tab_find)(cdf, (size_t)h->n, u, &t);
    if (prob) *prob = cdf[i + 1] - cdf[i];
    if (u_remapped) *u_remapped = t;
    return i;
}

/** Probability of bin i (cdf[i+1] - cdf[i]); 0 for i >= n. */
static inline MCW_T MCW_FN(mcw_distribution1d_pmf)(const void *table, size_t i) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    return i < (size_t)h->n ? cdf[i + 1] - cdf[i] : MCW_R(0.0);
}

/* ------------------------------------------------- piecewise-linear 1-D distribution */

/** Bytes a piecewise-linear table of n nodes needs (header + 3 n - 2 reals); 0 if n < 2
 *  or n > MCW_TABLE_MAX_N. */
static inline size_t MCW_FN(mcw_distribution1d_linear_size)(size_t n) {
    if (n < 2 || n > MCW_TABLE_MAX_N) return 0;
    return mcw__tab_bytes(3 * n - 2, sizeof(MCW_T), 0);
}

/** Build the piecewise-linear distribution on [a, b] whose density is proportional to the
 *  linear interpolation of n >= 2 values at the equally spaced nodes a + k (b - a)/(n - 1).
 *  Statuses as mcw_distribution1d_build (n < 2 is MCW_ERR_SIZE).  The segment
 *  probabilities are the compensated float64 trapezoid sums over the total, stored as a
 *  cdf; each segment then stores the densities at its two ends, scaled so that the
 *  segment integrates to its *stored* probability (so pdf and sampler agree in float32
 *  too; the density may jump by rounding at a node).  Integral: the trapezoid sum. */
static inline int MCW_FN(mcw_distribution1d_linear_build)(void *mem, size_t size,
                                                         const MCW_T *values, size_t n,
                                                         MCW_T a, MCW_T b) {
    size_t need = MCW_FN(mcw_distribution1d_linear_size)(n), k;
    double wmax = 0.0, pre, inv, total, s = 0.0, c = 0.0, scale;
    MCW_T *cdf, *ends;
    int st = mcw__tab_memory(mem, size, need);
    if (st == MCW_OK && !values) st = MCW_ERR_NULL;
    if (st == MCW_OK) st = MCW_FN(mcw__tab_range)(a, b, n - 1);
    if (st == MCW_OK) st = MCW_FN(mcw__tab_check)(values, n, &wmax);
    if (st != MCW_OK) return st;
    pre = MCW_FN(mcw__tab_pre)(wmax);
    inv = 1.0 / (wmax * pre);
    cdf = MCW__TAB_CDF_W(mem);
    ends = cdf + n;
    for (k = 0; k + 1 < n; ++k)
        mcw__neumaier_add_f64(&s, &c, 0.5 * ((double)values[k] * pre * inv + (double)values[k + 1] * pre * inv));
    total = s + c;
    s = c = 0.0;
    cdf[0] = MCW_R(0.0);
    for (k = 0; k + 1 < n; ++k) {
        double m = 0.5 * ((double)values[k] * pre * inv + (double)values[k + 1] * pre * inv);
        MCW_T v;
        mcw__neumaier_add_f64(&s, &c, m);
        v = (MCW_T)((s + c) / total);
        if (m == 0.0 || v < cdf[k]) v = cdf[k];
        cdf[k + 1] = v > MCW_R(1.0) ? MCW_R(1.0) : v;
    }
    cdf[n - 1] = MCW_R(1.0);
    scale = (double)(n - 1) / ((double)b - (double)a);
    for (k = 0; k + 1 < n; ++k) {
        double p = (double)cdf[k + 1] - (double)cdf[k];
        double l = (double)values[k] * pre * inv, r = (double)values[k + 1] * pre * inv;
        if (p > 0.0 && l + r > 0.0) {
            ends[2 * k] = (MCW_T)(2.0 * p * scale * (l / (l + r)));
            ends[2 * k + 1] = (MCW_T)(2.0 * p * scale * (r / (l + r)));
            /* a positive end density that underflows to 0 in this precision (a tiny
             * probability times a tiny 1 / width; found by fuzzing: pdf 0 at samples)
             * is kept positive (the smallest subnormal; the pdf reports at least the
             * smallest normal there): every other end is as computed */
            if (l > 0.0 && !(ends[2 * k] > 0)) ends[2 * k] = MCW_MIN_NORMAL * MCW_EPS;
            if (r > 0.0 && !(ends[2 * k + 1] > 0)) ends[2 * k + 1] = MCW_MIN_NORMAL * MCW_EPS;
        } else {
            ends[2 * k] = ends[2 * k + 1] = MCW_R(0.0);
        }
    }
    MCW_FN(mcw__tab_header)(mem, MCW_TABLE_KIND_1D_LINEAR, n, 1, need, (double)a, (double)b,
                            (double)(n - 1),
                            total * wmax * (((double)b - (double)a) / (double)(n - 1)));
    return MCW_OK;
}

/* Density of a segment with end densities l, r at offset s in [0, 1] (lerp of positive
 * terms); at least the smallest normal where the exact value is positive. */
static inline MCW_T MCW_FN(mcw__tab_lerp_density)(MCW_T l, MCW_T r, MCW_T s) {
    MCW_T p = (1 - s) * l + s * r;
    if (!(p >= MCW_MIN_NORMAL) && ((l > 0 && s < 1) || (r > 0 && s > 0))) p = MCW_MIN_NORMAL;
    return p;
}

/** Density of mcw_distribution1d_linear_sample at x, in the length measure: on segment k
 *  at offset s, (1 - s) l_k + s r_k with the stored end densities; 0 outside [a, b]; NaN
 *  for NaN x.  A node belongs to the segment on its right (the last node to the last). */
static inline MCW_T MCW_FN(mcw_distribution1d_linear_pdf)(const void *table, MCW_T x) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t segs = (size_t)h->n - 1, k;
    const MCW_T *ends = MCW__TAB_CDF(table) + segs + 1;
    MCW_T a = (MCW_T)h->a, scale = (MCW_T)h->scale, s;
    if (x != x) return MCW_NAN;
    if (!(x >= a && x <= (MCW_T)h->b)) return MCW_R(0.0);
    k = MCW_FN(mcw__tab_bin)(x, a, scale, segs);
    s = (x - a) * scale - (MCW_T)k;
    s = s < 0 ? MCW_R(0.0) : (s > 1 ? MCW_R(1.0) : s);
    return MCW_FN(mcw__tab_lerp_density)(ends[2 * k], ends[2 * k + 1], s);
}

/** Sample the piecewise-linear distribution: x in [a, b] from one uniform u in [0, 1]
 *  (u = 1 taken as 1 - ulp), density mcw_distribution1d_linear_pdf (length measure).
 *  The segment k and the remapped t come from the cdf as for the piecewise-constant
 *  table; within the segment, with end densities l, r scaled by max(l, r), the offset is
 *  s = t (l + r) / (l + sqrt((1 - t) l^2 + t r^2)), the inverse of the linear cdf written
 *  without cancellation for l ~ r and without a branch (0/0 at l = t = 0 is taken as 0).
 *  The point is stepped by ulps until the pdf finds segment k with a positive density
 *  there (a sample on a node where the density is 0 moves off it).  NaN u gives NaN. */
static inline MCW_T MCW_FN(mcw_distribution1d_linear_sample)(const void *table, MCW_T u) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t segs = (size_t)h->n - 1, k;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    const MCW_T *ends = cdf + segs + 1;
    MCW_T a = (MCW_T)h->a, b = (MCW_T)h->b, width = (MCW_T)h->width, scale = (MCW_T)h->scale;
    MCW_T t, l, r, mx, den, s, x, centre;
    int it;
    if (u != u) return MCW_NAN;
    k = MCW_FN(mcw__tab_find)(cdf, segs, u, &t);
    l = ends[2 * k];
    r = ends[2 * k + 1];
    mx = l > r ? l : r;
    if (mx > 0) {
        l /= mx;
        r /= mx;
    }
    den = l + MCW_SQRT((1 - t) * (l * l) + t * (r * r));
    s = den > 0 ? t * (l + r) / den : MCW_R(0.0);
    s = s < 0 ? MCW_R(0.0) : (s > 1 ? MCW_R(1.0) : s);
    x = a + ((MCW_T)k + s) * width;
    centre = a + ((MCW_T)k + MCW_R(0.5)) * width;
    if (x > b) x = b;
    if (x < a) x = a;
    for (it = 0; it < 64; ++it) {
        size_t j = MCW_FN(mcw__tab_bin)(x, a, scale, segs);
        if (j == k && MCW_FN(mcw_distribution1d_linear_pdf)(table, x) > 0) return x;
        x = MCW__TAB_NEXT(x, (j > k || (j == k && x > centre)) ? -(MCW_T)HUGE_VAL : (MCW_T)HUGE_VAL);
    }
    return centre;
}

/** Inverse of mcw_distribution1d_linear_sample: the cdf at x, cdf[k] + F(s) (cdf[k+1] -
 *  cdf[k]) with the segment's normalised linear cdf F(s) = s (l (2 - s) + r s) / (l + r)
 *  (positive terms only), clamped to [0, 1 - ulp]; x clamped to [a, b]; NaN for NaN x. */
static inline MCW_T MCW_FN(mcw_distribution1d_linear_invert)(const void *table, MCW_T x) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t segs = (size_t)h->n - 1, k;
    const MCW_T *cdf = MCW__TAB_CDF(table);
    const MCW_T *ends = cdf + segs + 1;
    MCW_T a = (MCW_T)h->a, b = (MCW_T)h->b, scale = (MCW_T)h->scale, s, l, r, mx, f;
    if (x != x) return MCW_NAN;
    x = x < a ? a : (x > b ? b : x);
    k = MCW_FN(mcw__tab_bin)(x, a, scale, segs);
    s = (x - a) * scale - (MCW_T)k;
    s = s < 0 ? MCW_R(0.0) : (s > 1 ? MCW_R(1.0) : s);
    l = ends[2 * k];
    r = ends[2 * k + 1];
    mx = l > r ? l : r;
    if (mx > 0) {
        l /= mx;
        r /= mx;
        f = s * (l * (2 - s) + r * s) / (l + r);
    } else {
        f = s;
    }
    f = f > 1 ? MCW_R(1.0) : f;
    return MCW_FN(mcw__clamp_open)(cdf[k] + f * (cdf[k + 1] - cdf[k]));
}

/* ------------------------------------------------------------ 2-D distribution */

/** Bytes a 2-D table of ny rows and nx columns needs (header + (ny + 1) + ny (nx + 1)
 *  reals); 0 if a count is 0 or too large. */
static inline size_t MCW_FN(mcw_distribution2d_size)(size_t nx, size_t ny) {
    if (nx == 0 || ny == 0 || nx > MCW_TABLE_MAX_N || ny > MCW_TABLE_MAX_N) return 0;
    if (nx + 1 > ((size_t)-1 / sizeof(MCW_T) - ny - 1) / ny) return 0;
    return mcw__tab_bytes(ny + 1 + ny * (nx + 1), sizeof(MCW_T), 0);
}

/** Build the 2-D distribution on the unit square whose density is proportional to an
 *  ny-by-nx image (row-major: image[j nx + i] is the cell x in [i/nx, (i+1)/nx), y in
 *  [j/ny, (j+1)/ny)): a marginal cdf over rows (row sums) and a conditional cdf per row,
 *  all from float64 compensated sums of w / max(w) (pbrt-v4 PiecewiseConstant2D).  A
 *  row of zeros gets a uniform conditional (never sampled, pdf 0).  Statuses as
 *  mcw_distribution1d_build.  Integral: the image's mean (its integral over the square). */
static inline int MCW_FN(mcw_distribution2d_build)(void *mem, size_t size, const MCW_T *image,
                                                  size_t nx, size_t ny) {
    size_t need = MCW_FN(mcw_distribution2d_size)(nx, ny), i, j;
    double wmax = 0.0, pre, inv, total, s = 0.0, c = 0.0;
    MCW_T *marg, *cond;
    int st = mcw__tab_memory(mem, size, need);
    if (st == MCW_OK && !image) st = MCW_ERR_NULL;
    if (st == MCW_OK) st = MCW_FN(mcw__tab_check)(image, nx * ny, &wmax);
    if (st != MCW_OK) return st;
    pre = MCW_FN(mcw__tab_pre)(wmax);
    inv = 1.0 / (wmax * pre);
    marg = MCW__TAB_CDF_W(mem);
    cond = marg + ny + 1;
    for (j = 0; j < ny; ++j) mcw__neumaier_add_f64(&s, &c, MCW_FN(mcw__tab_sum)(image + j * nx, nx, pre, inv));
    total = s + c;
    s = c = 0.0;
    marg[0] = MCW_R(0.0);
    for (j = 0; j < ny; ++j) {
        double row = MCW_FN(mcw__tab_sum)(image + j * nx, nx, pre, inv);
        MCW_T *cj = cond + j * (nx + 1), v;
        if (row > 0.0) {
            MCW_FN(mcw__tab_fill_cdf)(image + j * nx, nx, pre, inv, row, cj);
        } else {
            for (i = 0; i <= nx; ++i) cj[i] = (MCW_T)((double)i / (double)nx);
        }
        mcw__neumaier_add_f64(&s, &c, row);
        v = (MCW_T)((s + c) / total);
        if (row == 0.0 || v < marg[j]) v = marg[j];
        marg[j + 1] = v > MCW_R(1.0) ? MCW_R(1.0) : v;
    }
    marg[ny] = MCW_R(1.0);
    MCW_FN(mcw__tab_header)(mem, MCW_TABLE_KIND_2D, nx, ny, need, 0.0, 1.0, (double)nx,
                            total * wmax / ((double)nx * (double)ny));
    return MCW_OK;
}

/** Sample the 2-D distribution: p in [0, 1]^2 from u in [0, 1]^2 (1 taken as 1 - ulp),
 *  density mcw_distribution2d_pdf (area measure on the unit square).  The row j and y
 *  come from u.y by the marginal, the column i and x from u.x by row j's conditional,
 *  each with the remapped offset and the bin guard of the 1-D table, so the map is
 *  monotone in each coordinate and invertible.  NaN in u gives NaN. */
static inline MCW_VEC2 MCW_FN(mcw_distribution2d_sample)(const void *table, MCW_VEC2 u) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t nx = (size_t)h->n, ny = (size_t)h->m, i, j;
    const MCW_T *marg = MCW__TAB_CDF(table);
    const MCW_T *cond = marg + ny + 1;
    MCW_T tx, ty, fx = (MCW_T)nx, fy = (MCW_T)ny;
    MCW_VEC2 p;
    if (u.x != u.x || u.y != u.y) return MCW_FN(mcw_make_vec2)(MCW_NAN, MCW_NAN);
    j = MCW_FN(mcw__tab_find)(marg, ny, u.y, &ty);
    i = MCW_FN(mcw__tab_find)(cond + j * (nx + 1), nx, u.x, &tx);
    p.x = MCW_FN(mcw__tab_place)(i, tx, MCW_R(0.0), (MCW_T)(1.0 / (double)nx), fx, MCW_R(1.0), nx);
    p.y = MCW_FN(mcw__tab_place)(j, ty, MCW_R(0.0), (MCW_T)(1.0 / (double)ny), fy, MCW_R(1.0), ny);
    return p;
}

/** Density of mcw_distribution2d_sample at p, in the area measure of the unit square:
 *  ny P(row j) nx P(column i | row j), with the stored probabilities (at least the
 *  smallest normal number where both are positive); 0 outside [0, 1]^2; NaN for NaN. */
static inline MCW_T MCW_FN(mcw_distribution2d_pdf)(const void *table, MCW_VEC2 p) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t nx = (size_t)h->n, ny = (size_t)h->m, i, j;
    const MCW_T *marg = MCW__TAB_CDF(table);
    const MCW_T *cj;
    MCW_T pm, pc, fx = (MCW_T)nx, fy = (MCW_T)ny;
    if (p.x != p.x || p.y != p.y) return MCW_NAN;
    if (!(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1)) return MCW_R(0.0);
    j = MCW_FN(mcw__tab_bin)(p.y, MCW_R(0.0), fy, ny);
    i = MCW_FN(mcw__tab_bin)(p.x, MCW_R(0.0), fx, nx);
    cj = marg + ny + 1 + j * (nx + 1);
    pm = marg[j + 1] - marg[j];
    pc = cj[i + 1] - cj[i];
    if (!(pm > 0 && pc > 0)) return MCW_R(0.0);
    pm = pm * fy * (pc * fx);
    return pm >= MCW_MIN_NORMAL ? pm : MCW_MIN_NORMAL;
}

/** Inverse of mcw_distribution2d_sample: u.y = the marginal cdf at p.y, u.x = row j's
 *  conditional cdf at p.x, each clamped to [0, 1 - ulp]; p clamped to [0, 1]^2 first;
 *  NaN for NaN. */
static inline MCW_VEC2 MCW_FN(mcw_distribution2d_invert)(const void *table, MCW_VEC2 p) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t nx = (size_t)h->n, ny = (size_t)h->m, i, j;
    const MCW_T *marg = MCW__TAB_CDF(table);
    const MCW_T *cj;
    MCW_T sx, sy, x, y, fx = (MCW_T)nx, fy = (MCW_T)ny;
    if (p.x != p.x || p.y != p.y) return MCW_FN(mcw_make_vec2)(MCW_NAN, MCW_NAN);
    x = MCW_FN(mcw__clamp01)(p.x);
    y = MCW_FN(mcw__clamp01)(p.y);
    j = MCW_FN(mcw__tab_bin)(y, MCW_R(0.0), fy, ny);
    i = MCW_FN(mcw__tab_bin)(x, MCW_R(0.0), fx, nx);
    cj = marg + ny + 1 + j * (nx + 1);
    sy = MCW_FN(mcw__clamp01)(y * fy - (MCW_T)j);
    sx = MCW_FN(mcw__clamp01)(x * fx - (MCW_T)i);
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(cj[i] + sx * (cj[i + 1] - cj[i])),
                                 MCW_FN(mcw__clamp_open)(marg[j] + sy * (marg[j + 1] - marg[j])));
}

/* ---------------------------------------------------------- Walker-Vose alias table */

/** Bytes an alias table of n entries needs (header + 2 n reals + n 32-bit indices); 0 if
 *  n == 0 or n > MCW_TABLE_MAX_N. */
static inline size_t MCW_FN(mcw_alias_table_size)(size_t n) {
    if (n == 0 || n > MCW_TABLE_MAX_N) return 0;
    return mcw__tab_bytes(2 * n, sizeof(MCW_T), n);
}

/** Build a Walker (1977) / Vose (1991) alias table of n weights: entry i keeps itself with
 *  probability q[i] and otherwise its alias[i], so index i is drawn with probability
 *  w[i] / sum(w) in O(1).  Built without work memory by the sweep of Huebschle-Schneider
 *  & Sanders 2019 ("Parallel weighted random sampling", SWEEP), with the scaled weights
 *  p_i = n w_i / sum(w) and the running residual in float64 (sum compensated, weights over
 *  their maximum); entries the sweep leaves over by rounding get q = 1 (alias to
 *  themselves), except zero weights, which alias to a positive entry, so a zero weight is
 *  never drawn.  pmf[i] = w[i] / sum(w) rounded, at least the smallest normal number for
 *  w[i] > 0 (so a drawn index never has pmf 0).  Statuses as mcw_distribution1d_build
 *  (no range).  Integral: sum(w). */
static inline int MCW_FN(mcw_alias_table_build)(void *mem, size_t size, const MCW_T *weights,
                                               size_t n) {
    size_t need = MCW_FN(mcw_alias_table_size)(n), i, j, k, last_heavy;
    double wmax = 0.0, pre, inv, total, f, w;
    MCW_T *q, *pmf;
    uint32_t *alias;
    int st = mcw__tab_memory(mem, size, need);
    if (st == MCW_OK && !weights) st = MCW_ERR_NULL;
    if (st == MCW_OK) st = MCW_FN(mcw__tab_check)(weights, n, &wmax);
    if (st != MCW_OK) return st;
    pre = MCW_FN(mcw__tab_pre)(wmax);
    inv = 1.0 / (wmax * pre);
    total = MCW_FN(mcw__tab_sum)(weights, n, pre, inv);
    f = (double)n / total;
    q = MCW__TAB_CDF_W(mem);
    pmf = q + n;
    alias = (uint32_t *)(void *)(pmf + n);
#define MCW__TAB_P(idx) ((double)weights[idx] * pre * inv * f)
    for (k = 0; k < n; ++k) {
        pmf[k] = (MCW_T)((double)weights[k] * pre * inv / total);
        /* a positive weight's pmf is at least the smallest normal number (as the
         * densities of the other kinds): a float32 pmf of 1e-46 rounded to 0, and the
         * sweep could still draw the entry (found by fuzzing) */
        if (weights[k] > 0 && !(pmf[k] >= MCW_MIN_NORMAL)) pmf[k] = MCW_MIN_NORMAL;
        q[k] = MCW_R(-1.0); /* unassigned */
        alias[k] = (uint32_t)k;
    }
    for (i = 0; i < n && MCW__TAB_P(i) >= 1.0; ++i) {
    }
    for (j = 0; j < n && MCW__TAB_P(j) < 1.0; ++j) {
    }
    last_heavy = j;
    w = j < n ? MCW__TAB_P(j) : 0.0;
    while (j < n) {
        if (w > 1.0) { /* heavy j fills light bucket i */
            if (i >= n) break;
            q[i] = (MCW_T)MCW__TAB_P(i);
            alias[i] = (uint32_t)j;
            w = (w + MCW__TAB_P(i)) - 1.0;
            for (++i; i < n && MCW__TAB_P(i) >= 1.0; ++i) {
            }
        } else { /* j is light now: the next heavy fills it */
            size_t jn;
            for (jn = j + 1; jn < n && MCW__TAB_P(jn) < 1.0; ++jn) {
            }
            if (jn >= n) break;
            q[j] = (MCW_T)w;
            alias[j] = (uint32_t)jn;
            w = (w + MCW__TAB_P(jn)) - 1.0;
            j = jn;
            last_heavy = j;
        }
    }
    if (last_heavy >= n) /* no heavy entry at all (rounding): any positive one */
        for (last_heavy = 0; last_heavy < n && weights[last_heavy] == 0; ++last_heavy) {
        }
    for (k = 0; k < n; ++k) {
        if (q[k] >= 0) continue;
        if (weights[k] == 0) {
            q[k] = MCW_R(0.0);
            alias[k] = (uint32_t)last_heavy;
        } else {
            q[k] = MCW_R(1.0);
            alias[k] = (uint32_t)k;
        }
    }
#undef MCW__TAB_P
    MCW_FN(mcw__tab_header)(mem, MCW_TABLE_KIND_ALIAS, n, 1, need, 0.0, (double)n, (double)n,
                            total * wmax);
    return MCW_OK;
}

/** Draw an index from the alias table with two uniforms: entry i = floor(u0 n) (u0 in
 *  [0, 1], 1 taken as 1 - ulp), kept if u1 < q[i], else alias[i].  O(1).  NaN u0 gives
 *  entry 0's outcome. */
static inline size_t MCW_FN(mcw_alias_table_sample2)(const void *table, MCW_T u0, MCW_T u1) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t n = (size_t)h->n, i;
    const MCW_T *q = MCW__TAB_CDF(table);
    const uint32_t *alias = (const uint32_t *)(const void *)(q + 2 * n);
    MCW_T x = MCW_FN(mcw__clamp_open)(u0) * (MCW_T)n;
    i = x > 0 ? (size_t)x : 0;
    if (i >= n) i = n - 1;
    return u1 < q[i] ? i : (size_t)alias[i];
}

/** Draw an index from the alias table with one uniform u in [0, 1] (1 taken as 1 - ulp):
 *  i = floor(u n), and the remapped fraction u n - i decides between i and alias[i].
 *  The fraction keeps only the bits of u below those spent on i (in float32 with n = 10^6,
 *  about 4 bits): use mcw_alias_table_sample2 where q must be resolved finely. */
static inline size_t MCW_FN(mcw_alias_table_sample)(const void *table, MCW_T u) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t n = (size_t)h->n, i;
    MCW_T x = MCW_FN(mcw__clamp_open)(u) * (MCW_T)n;
    i = x > 0 ? (size_t)x : 0;
    if (i >= n) i = n - 1;
    return MCW_FN(mcw_alias_table_sample2)(table, u, x - (MCW_T)i);
}

/** Probability of index i, w[i] / sum(w) (rounded once; at least the smallest normal
 *  number for a positive weight); 0 for i >= n. */
static inline MCW_T MCW_FN(mcw_alias_table_pmf)(const void *table, size_t i) {
    const mcw_table_header *h = (const mcw_table_header *)table;
    size_t n = (size_t)h->n;
    return i < n ? MCW__TAB_CDF(table)[n + i] : MCW_R(0.0);
}

#undef MCW__TAB_NEXT
#undef MCW__TAB_CDF
#undef MCW__TAB_CDF_W
