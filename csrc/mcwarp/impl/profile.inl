/* mcwarp/impl/profile.inl -- body of mcwarp/profile.h for one precision (see impl/prec_begin.h).
 *
 * 1-D and planar profiles, each a forward map (cdf inversion), its density and its
 * inverse (the cdf):
 *   interval_to_tent         1 - |x| on [-1, 1]                          (per unit length)
 *   interval_to_linear       (1 - x) v0 + x v1 on [0, 1], normalised     (per unit length)
 *   interval_to_exponential  rate e^(-rate x) on [0, x_max], normalised  (per unit length)
 *   interval_to_std_normal   e^(-x^2/2) / sqrt(2 pi) on the line         (per unit length)
 *   square_to_tent           (1 - |x|)(1 - |y|) on [-1, 1]^2             (per unit area)
 *   square_to_bilinear       bilinear in the four corner values, [0, 1]^2 (per unit area)
 *   square_to_std_normal     e^(-|p|^2/2) / (2 pi) on the plane           (per unit area)
 *
 * Every forward map works on u clamped to [0, 1 - ulp] (the normal maps also from below,
 * see there) and keeps its samples strictly inside the support, so each sample has a
 * finite pdf > 0 that is a normal number (a flush-to-zero FPU keeps it positive).  The
 * forms avoid cancellation: the tent from min(u, 1 - u) (1 - u is exact for u >= 1/2),
 * the linear map with no division by v1 - v0, the exponential with log1p / expm1 and
 * no 1 + u (e^(-rate x_max) - 1) near -1, the normal quantile from min(u, 1 - u).  The
 * Gaussian and exponential densities take their exponent as an exact product (Dekker's
 * splitting; no FMA needed), so their relative error stays at a few ulps in the far tail,
 * where a rounded x^2 or rate x would cost (x^2 / 2) or (rate x) half-ulps.
 *
 * Parameters (scalar API: out of range gives NaN from every function; batch API: status):
 *   ends    (v0, v1) = the density at 0 and at 1: finite, >= 0, not both 0 (any scale:
 *           the functions divide by max(v0, v1) first, so 1e-30 or 1e30 work in float32);
 *   corners (v00, v10, v01, v11) = the density at (0,0), (1,0), (0,1), (1,1): finite,
 *           >= 0, not all 0 (any scale, as for ends);
 *   rate    in [2^-102, 2^126] (float32), [2^-969, 2^1022] (float64);   x_max  >= the smallest
 *           normal number, or inf (untruncated); rate x_max below EPS^2: uniform (see
 *           MCW__EXP_A_MIN).
 */

/* erfc: float32 has mcwarp's vectorisable one (impl/vmath.inl, 0.501 ulp), float64 libm's
 * (the kit does not carry erfc). */
#if MCW_PREC == 32
#define MCW__ERFC mcw_erfc_f32
#else
#define MCW__ERFC erfc
#endif

/* The smallest u the normal maps use: u = 0 (and anything below) is clamped to 2^-122,
 * the same value in both precisions (so u = 0 gives the same sample in both).  It keeps
 * the densities at the samples normal numbers in float32: the plane's pdf there is
 * u / (2 pi) = 2^-124.65, the line's 2^-118.32 (FLT_MIN = 2^-126).  Largest radius of
 * square_to_std_normal: sqrt(2 * 122 ln 2) = 13.0049; lowest x of interval_to_std_normal:
 * -12.7353. */
#define MCW__NORMAL_U_MIN MCW_R(1.88079096131566e-37 /* 2^-122 */)

/* ------------------------------------------------------------------ invariant checks */

/* x if ok, else NaN, by arithmetic: x times a factor 1 or NaN chosen from ok alone.
 * Not a select of x: where ok and x are loop-invariant (a parameter check in a batch loop),
 * GCC 12 hoists the factor and everything computed from it, whereas a select `ok ? x : NaN`
 * of a computed x stays in the loop and keeps the loop scalar. */
static inline MCW_T MCW_FN(mcw__nan_unless)(int ok, MCW_T x) {
    /* x * 1 is x (-0, inf and NaN payloads kept); a factor of invariants, like hg.inl's,
     * and no 0 / 0 (which `make sanitize`'s float-divide-by-zero check aborts on) */
    return x * (ok ? MCW_R(1.0) : MCW_NAN);
}

/* ------------------------------------------------------------------ exact products */

/* (mcw__prod_err, the exact error of a product, is in impl/common.inl.) */

/* e^(-(hi + lo)) for |lo| <= ulp(hi): e^(-hi) (1 - lo), the first-order term being
 * exact to well below an ulp. */
static inline MCW_T MCW_FN(mcw__exp_neg2)(MCW_T hi, MCW_T lo) {
    return MCW_EXP(-hi) * (1 - lo);
}

/* x^2 / 2 as hi + lo (hi = fl(x^2) / 2, lo its error / 2): the Gaussian exponent. */
static inline MCW_T MCW_FN(mcw__half_sq)(MCW_T x, MCW_T *lo) {
    MCW_T h = x * x;
    *lo = MCW_R(0.5) * MCW_FN(mcw__prod_err)(x, x, h);
    return MCW_R(0.5) * h;
}

/* (x^2 + y^2) / 2 as hi + lo: exact squares, then Knuth's two-sum of their heads. */
static inline MCW_T MCW_FN(mcw__half_norm2)(MCW_VEC2 p, MCW_T *lo) {
    MCW_T lx, ly;
    MCW_T hx = MCW_FN(mcw__half_sq)(p.x, &lx), hy = MCW_FN(mcw__half_sq)(p.y, &ly);
    MCW_T s = hx + hy, bb = s - hx;
    MCW_T err = (hx - (s - bb)) + (hy - bb);
    *lo = isfinite(err) ? err + lx + ly : MCW_R(0.0);
    return s;
}

/* ------------------------------------------------------------------ tent */

/* The tent sample of one coordinate: x with 1 - |x| = sqrt(2 m), m = min(u, 1 - u),
 * written x = (1 - 2m) / (1 + sqrt(2m)), which is accurate near 0 (u ~ 1/2) and near
 * +-1 (u ~ 0, 1); |x| <= 1 - ulp so that the pdf 1 - |x| > 0. */
static inline MCW_T MCW_FN(mcw__tent1)(MCW_T u) {
    /* mask selects: plain ones of the random v < 1/2 are mispredicted branches at -O2 */
    MCW_T v = MCW_FN(mcw__clamp_open_masked)(u);
    int lower = v < MCW_R(0.5);
    MCW_T m2 = 2 * MCW_FN(mcw__select)(lower, v, 1 - v);
    MCW_T a = (1 - m2) / (1 + MCW_SQRT(m2));
    a = a > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : a;
    return MCW_FN(mcw__select)(lower, -a, a);
}

/* The tent's density 1 - |x| on [-1, 1], else 0. */
static inline MCW_T MCW_FN(mcw__tent1_pdf)(MCW_T x) {
    MCW_T a = MCW_FABS(x);
    return a <= 1 ? 1 - a : (a == a ? MCW_R(0.0) : MCW_NAN);
}

/* The tent's cdf: (1 + x)^2 / 2 for x < 0, 1 - (1 - x)^2 / 2 for x >= 0 (1 - |x| is exact
 * near +-1, and the squares carry relative error only), clamped to [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw__tent1_cdf)(MCW_T x) {
    MCW_T w = 1 - MCW_FABS(x);
    MCW_T m = MCW_R(0.5) * (w > 0 ? w * w : MCW_R(0.0));
    return MCW_FN(mcw__clamp_open)(x < 0 ? m : (x == x ? 1 - m : x));
}

/** Point of [-1, 1] from the tent density 1 - |x| (per unit length), u in [0, 1].
 *  Cdf inversion (Mitsuba 3, warp.h interval_to_tent) in the form
 *  x = +-(1 - 2m) / (1 + sqrt(2m)), m = min(u, 1 - u): no cancellation near x = 0 nor
 *  near +-1.  u is clamped to [0, 1 - ulp] and |x| to 1 - ulp (the pdf there is ulp > 0). */
static inline MCW_T MCW_FN(mcw_interval_to_tent)(MCW_T u) {
    return MCW_FN(mcw__tent1)(u);
}

/** Density of mcw_interval_to_tent per unit length: 1 - |x| on [-1, 1], 0 outside. */
static inline MCW_T MCW_FN(mcw_interval_to_tent_pdf)(MCW_T x) {
    return MCW_FN(mcw__tent1_pdf)(x);
}

/** Inverse of mcw_interval_to_tent (its cdf), in [0, 1 - ulp]; points outside [-1, 1]
 *  clamp to 0 or 1 - ulp. */
static inline MCW_T MCW_FN(mcw_tent_to_interval)(MCW_T x) {
    return MCW_FN(mcw__tent1_cdf)(x);
}

/** Point of [-1, 1]^2 from the separable tent (1 - |x|)(1 - |y|) (per unit area),
 *  u in [0, 1]^2: mcw_interval_to_tent in each coordinate (Mitsuba 3, warp.h
 *  square_to_tent). */
static inline MCW_VEC2 MCW_FN(mcw_square_to_tent)(MCW_VEC2 u) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__tent1)(u.x), MCW_FN(mcw__tent1)(u.y));
}

/** Density of mcw_square_to_tent per unit area: (1 - |x|)(1 - |y|) on [-1, 1]^2, else 0. */
static inline MCW_T MCW_FN(mcw_square_to_tent_pdf)(MCW_VEC2 p) {
    return MCW_FN(mcw__tent1_pdf)(p.x) * MCW_FN(mcw__tent1_pdf)(p.y);
}

/** Inverse of mcw_square_to_tent, in [0, 1 - ulp]^2 (the 1-D cdf in each coordinate). */
static inline MCW_VEC2 MCW_FN(mcw_tent_to_square)(MCW_VEC2 p) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__tent1_cdf)(p.x), MCW_FN(mcw__tent1_cdf)(p.y));
}

/* ------------------------------------------------------------------ linear */

/* Validate the ends (v0, v1) for the batch kernels: finite, >= 0, not both 0.  They are
 * passed on as given (the functions rescale them). */
static inline int MCW_FN(mcw__param_ends)(const MCW_T *in, MCW_VEC2 *out) {
    if (!in) return 1;
    *out = MCW_FN(mcw_make_vec2)(in[0], in[1]);
    return !(in[0] >= 0 && in[1] >= 0 && isfinite(in[0]) && isfinite(in[1]) &&
             (in[0] > 0 || in[1] > 0));
}

/* The ends divided by the larger one (which becomes exactly 1), so that their squares
 * neither overflow nor underflow; NaN for ends out of range. */
static inline MCW_VEC2 MCW_FN(mcw__unit_ends)(MCW_T a, MCW_T b) {
    MCW_T s = a > b ? a : b;
    /* the divisor is made NaN, not the result (a / NaN is NaN), by arithmetic: no select,
     * so the batch loops hoist it where the ends are invariant */
    int ok = (a >= 0) & (b >= 0) & (s > 0) & (s < (MCW_T)HUGE_VAL);
    s = MCW_FN(mcw__nan_unless)(ok, s);
    return MCW_FN(mcw_make_vec2)(a / s, b / s);
}

/* Sample the linear density (1 - x) a + x b on [0, 1] (a, b unit ends, max(a, b) = 1):
 *   x = u (a + b) / (a + sqrt((1 - u) a^2 + u b^2)),
 * the root of the cdf's quadratic with the subtraction rationalised away: every term is
 * >= 0, so it is exact to a few ulps for a ~ b, a = 0 and b = 0 alike, with no branch.
 * The denominator is 0 only at u = 0 with a = 0 (x = 0 then).  x is clamped to
 * [MCW_SQRT_MIN, 1 - ulp] (2^-63 / 2^-511), so that the density at x, >= min(x, 1 - x)
 * for unit ends, is a normal number > 0 even where an end is 0. */
static inline MCW_T MCW_FN(mcw__linear_sample)(MCW_T u, MCW_VEC2 e) {
    MCW_T v = MCW_FN(mcw__clamp_open)(u);
    MCW_T d = e.x + MCW_SQRT((1 - v) * (e.x * e.x) + v * (e.y * e.y));
    MCW_T x = v * (e.x + e.y) / (d > 0 ? d : MCW_R(1.0));
    return x < MCW_SQRT_MIN ? MCW_SQRT_MIN : (x > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : x);
}

/* The normalised linear density 2 ((1 - x) a + x b) / (a + b) on [0, 1], else 0. */
static inline MCW_T MCW_FN(mcw__linear_density)(MCW_T x, MCW_VEC2 e) {
    MCW_T p = 2 * ((1 - x) * e.x + x * e.y) / (e.x + e.y);
    return x >= 0 && x <= 1 ? p : (x == x && p == p ? MCW_R(0.0) : MCW_NAN);
}

/* The cdf x ((2 - x) a + x b) / (a + b) (all terms >= 0), x clamped to [0, 1], and the
 * result to [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw__linear_cdf)(MCW_T x, MCW_VEC2 e) {
    MCW_T c = x < 0 ? MCW_R(0.0) : (x > 1 ? MCW_R(1.0) : x);
    return MCW_FN(mcw__clamp_open)(c * ((2 - c) * e.x + c * e.y) / (e.x + e.y));
}

/** Point of [0, 1] from the linear density proportional to (1 - x) v0 + x v1 (per unit
 *  length; ends = (v0, v1)), u in [0, 1].  x = u (v0 + v1) / (v0 + sqrt(lerp(u, v0^2,
 *  v1^2))): the cdf inversion of Mitsuba 3 (warp.h interval_to_linear) without its
 *  switch between formulas at |v0 - v1| > 1e-4 (v0 + v1): this form has no cancellation
 *  for v0 ~ v1 nor for an end at 0.  The ends are first divided by max(v0, v1).  u is
 *  clamped to [0, 1 - ulp] and x to [2^-63, 1 - 2^-24] (float32) / [2^-511, 1 - 2^-53]
 *  (float64), so the pdf at x is > 0 also where an end is 0.  Ends not finite, negative
 *  or both 0: NaN. */
static inline MCW_T MCW_FN(mcw_interval_to_linear)(MCW_T u, MCW_VEC2 ends) {
    return MCW_FN(mcw__linear_sample)(u, MCW_FN(mcw__unit_ends)(ends.x, ends.y));
}

/** Density of mcw_interval_to_linear per unit length: 2 lerp(x, v0, v1) / (v0 + v1) on
 *  [0, 1], 0 outside; NaN for ends out of range. */
static inline MCW_T MCW_FN(mcw_interval_to_linear_pdf)(MCW_T x, MCW_VEC2 ends) {
    return MCW_FN(mcw__linear_density)(x, MCW_FN(mcw__unit_ends)(ends.x, ends.y));
}

/** Inverse of mcw_interval_to_linear (its cdf x ((2 - x) v0 + x v1) / (v0 + v1)), in
 *  [0, 1 - ulp]; points outside [0, 1] clamp to 0 or 1 - ulp. */
static inline MCW_T MCW_FN(mcw_linear_to_interval)(MCW_T x, MCW_VEC2 ends) {
    return MCW_FN(mcw__linear_cdf)(x, MCW_FN(mcw__unit_ends)(ends.x, ends.y));
}

/* ------------------------------------------------------------------ bilinear */

/* Validate the corners (v00, v10, v01, v11) for the batch kernels: finite, >= 0, not all
 * 0.  Passed on as given (the functions rescale them). */
static inline int MCW_FN(mcw__param_corners)(const MCW_T *in, MCW_VEC4 *out) {
    int k, ok = 1, any = 0;
    if (!in) return 1;
    for (k = 0; k < 4; ++k) {
        ok &= in[k] >= 0 && isfinite(in[k]);
        any |= in[k] > 0;
    }
    out->x = in[0];
    out->y = in[1];
    out->z = in[2];
    out->w = in[3];
    return !(ok && any);
}

/* The corners divided by the largest (which becomes 1); NaN for corners out of range. */
static inline MCW_VEC4 MCW_FN(mcw__unit_corners)(MCW_VEC4 c) {
    MCW_T s = c.x > c.y ? c.x : c.y;
    MCW_T t = c.z > c.w ? c.z : c.w;
    int ok;
    s = s > t ? s : t;
    /* no branch, no isfinite (s >= 0 there), no select: the batch loops vectorise */
    ok = (c.x >= 0) & (c.y >= 0) & (c.z >= 0) & (c.w >= 0) & (s > 0) & (s < (MCW_T)HUGE_VAL);
    s = MCW_FN(mcw__nan_unless)(ok, s);
    c.x /= s;
    c.y /= s;
    c.z /= s;
    c.w /= s;
    return c;
}

/* The conditional ends in x at height y: (lerp(y, v00, v01), lerp(y, v10, v11)),
 * rescaled to a maximum of 1. */
static inline MCW_VEC2 MCW_FN(mcw__bilinear_row)(MCW_T y, MCW_VEC4 c) {
    return MCW_FN(mcw__unit_ends)((1 - y) * c.x + y * c.z, (1 - y) * c.y + y * c.w);
}

/** Point of [0, 1]^2 from the bilinear density through the corner values corners =
 *  (v00, v10, v01, v11) at (0,0), (1,0), (0,1), (1,1) (per unit area), u in [0, 1]^2.
 *  Mitsuba 3 (warp.h square_to_bilinear): y from the linear marginal with ends
 *  (v00 + v10, v01 + v11), then x from the linear conditional with ends
 *  (lerp(y, v00, v01), lerp(y, v10, v11)), both by mcw_interval_to_linear's form (so
 *  zero corners and equal corners need no special case).  Each coordinate lies in
 *  [2^-63, 1 - 2^-24] (float32) / [2^-511, 1 - 2^-53] (float64), where the density is
 *  > 0.  Corners not finite, negative or all 0: NaN. */
static inline MCW_VEC2 MCW_FN(mcw_square_to_bilinear)(MCW_VEC2 u, MCW_VEC4 corners) {
    MCW_VEC4 c = MCW_FN(mcw__unit_corners)(corners);
    MCW_T y = MCW_FN(mcw__linear_sample)(u.y, MCW_FN(mcw__unit_ends)(c.x + c.y, c.z + c.w));
    MCW_T x = MCW_FN(mcw__linear_sample)(u.x, MCW_FN(mcw__bilinear_row)(y, c));
    return MCW_FN(mcw_make_vec2)(x, y);
}

/** Density of mcw_square_to_bilinear per unit area: bilerp(x, y) / mean(corners), i.e.
 *  4 ((1-x)(1-y) v00 + x(1-y) v10 + (1-x)y v01 + xy v11) / (v00 + v10 + v01 + v11), on
 *  [0, 1]^2, 0 outside; NaN for corners out of range. */
static inline MCW_T MCW_FN(mcw_square_to_bilinear_pdf)(MCW_VEC2 p, MCW_VEC4 corners) {
    MCW_VEC4 c = MCW_FN(mcw__unit_corners)(corners);
    MCW_T f = (1 - p.y) * ((1 - p.x) * c.x + p.x * c.y) + p.y * ((1 - p.x) * c.z + p.x * c.w);
    MCW_T s = 4 / ((c.x + c.y) + (c.z + c.w)), d = f * s;
    int inside = p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1;
    /* off the square: 0, NaN for corners out of range (s NaN); not d == d, which is NaN
     * far off the square, where f overflows to Inf - Inf (found by fuzzing) */
    return inside ? d : (p.x == p.x && p.y == p.y ? 0 * s : MCW_NAN);
}

/** Inverse of mcw_square_to_bilinear, in [0, 1 - ulp]^2: u.y the marginal cdf of y,
 *  u.x the conditional cdf of x at that y (coordinates outside [0, 1] clamp). */
static inline MCW_VEC2 MCW_FN(mcw_bilinear_to_square)(MCW_VEC2 p, MCW_VEC4 corners) {
    MCW_VEC4 c = MCW_FN(mcw__unit_corners)(corners);
    MCW_T y = p.y < 0 ? MCW_R(0.0) : (p.y > 1 ? MCW_R(1.0) : p.y);
    MCW_T uy = MCW_FN(mcw__linear_cdf)(y, MCW_FN(mcw__unit_ends)(c.x + c.y, c.z + c.w));
    MCW_VEC2 row = MCW_FN(mcw__bilinear_row)(y, c);
    /* at a row of zero density (y = 0 or 1 with both of its corners 0) any u.x will do:
     * take the uniform cdf there rather than 0/0 */
    MCW_T uc = MCW_FN(mcw__linear_cdf)(p.x, row);
    MCW_T uf = MCW_FN(mcw__clamp_open)(p.x < 0 ? MCW_R(0.0) : p.x);
    /* both evaluated and selected (no branch: the batch loop vectorises) */
    MCW_T ux = row.x == row.x ? uc : (((c.x == c.x) & (y == y)) ? uf : MCW_NAN);
    return MCW_FN(mcw_make_vec2)(ux, uy);
}

/* ------------------------------------------------------------------ exponential */

/* The smallest valid rate, 2 MIN_NORMAL / EPS (2^-102 in float32, 2^-969 in float64):
 * the density rate e^(-rate x) at every sample (x <= -log(EPS / 2) / rate, u being
 * clamped to 1 - ulp) stays a normal number, and the untruncated tail, 36.7 / rate at
 * most, stays finite. */
#define MCW__EXP_RATE_MIN (2 * MCW_MIN_NORMAL / MCW_EPS)
/* The largest valid rate, 1 / MIN_NORMAL (2^126 / 2^1022): the density's largest value,
 * rate / (1 - e^(-rate x_max)), then stays below 2 max(rate, 1 / x_max), finite. */
#define MCW__EXP_RATE_MAX (MCW_R(1.0) / MCW_MIN_NORMAL)
/* The uniform limit: where rate x_max < EPS^2 (2^-46 / 2^-104) the truncated exponential
 * is the uniform density on [0, x_max] to a relative EPS^2 / 2, far below an ulp, and the
 * functions use the rate EPS^2 / x_max instead (the same density to within that), so that
 * rate x_max never underflows: no 0 / 0, no density 1 / 0. */
#define MCW__EXP_A_MIN (MCW_EPS * MCW_EPS)

/* Validate a rate for the batch kernels: in [MCW__EXP_RATE_MIN, MCW__EXP_RATE_MAX]. */
static inline int MCW_FN(mcw__param_rate)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= MCW__EXP_RATE_MIN && in <= MCW__EXP_RATE_MAX);
}

/* Validate a truncation point for the batch kernels: >= the smallest normal number (the
 * density, ~1 / x_max at most for a short interval, stays finite), inf allowed
 * (untruncated). */
static inline int MCW_FN(mcw__param_x_max)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= MCW_MIN_NORMAL);
}

/* rate itself if (rate, x_max) are valid, else NaN (so every function gives NaN). */
static inline int MCW_FN(mcw__exp_valid)(MCW_T rate, MCW_T x_max) {
    return (rate >= MCW__EXP_RATE_MIN) & (rate <= MCW__EXP_RATE_MAX) & (x_max >= MCW_MIN_NORMAL);
}

/* The rate the functions use: max(rate, EPS^2 / x_max) (the uniform limit above; rate
 * itself whenever rate x_max >= EPS^2, and always when untruncated), a const call on the
 * invariants (no select of a computed value in the batch loop).  x_max is read only when
 * valid (no division by 0). */
MCW__CONST_FN MCW_T MCW_FN(mcw__exp_rate_eff_call)(MCW_T rate, MCW_T x_max) {
    MCW_T lo = MCW__EXP_A_MIN / (x_max >= MCW_MIN_NORMAL ? x_max : MCW_R(1.0));
    return rate < lo ? lo : rate;
}
static inline MCW_T MCW_FN(mcw__exp_rate)(MCW_T rate, MCW_T x_max) {
    return MCW_FN(mcw__nan_unless)(MCW_FN(mcw__exp_valid)(rate, x_max), MCW_FN(mcw__exp_rate_eff_call)(rate, x_max));
}

/* The same with a mask select (mcw__select), for the functions whose invariant work is a
 * const call on r * x_max: at -O2 the plain select is branches in a renderer's loop, which
 * keep that call in the loop.  (The inverse keeps the plain one: inlining its expm1 of
 * r * x_max, GCC 12 would then keep that expm1's selects in the batch loop.) */
static inline MCW_T MCW_FN(mcw__exp_rate_masked)(MCW_T rate, MCW_T x_max) {
    return MCW_FN(mcw__select)(MCW_FN(mcw__exp_valid)(rate, x_max), MCW_FN(mcw__exp_rate_eff_call)(rate, x_max), MCW_NAN);
}

/* e^(-a) and e^(-a) - 1, the truncation terms of the exponential profile: separate
 * functions that GCC and Clang do not inline but know to be const (they read no memory),
 * so that a loop with an invariant a (a batch kernel) calls them once, before the loop.
 * Inlined, the branch-free exp and expm1 of an invariant argument were threaded into
 * invariant branches that stayed in the loop and kept it scalar.  Other compilers: plain
 * static inline functions. */
MCW__CONST_FN MCW_T MCW_FN(mcw__exp_neg_call)(MCW_T a) {
    return MCW_EXP(-a);
}
MCW__CONST_FN MCW_T MCW_FN(mcw__expm1_neg_call)(MCW_T a) {
    return MCW_EXPM1(-a);
}

/** Point of [0, x_max] from the exponential density rate e^(-rate x), truncated at x_max
 *  and normalised (per unit length), u in [0, 1]; x_max = inf is the untruncated one.
 *  Cdf inversion with E = expm1(-rate x_max) (-1 when untruncated):
 *      x = -log1p(u E) / rate                         where |u E| < 1/2,
 *      x = -log((1 - u) + u e^(-rate x_max)) / rate   elsewhere,
 *  two forms of one expression: log1p keeps x accurate near 0 (for rate x_max from 1e-8
 *  up, where u E is tiny), and near the top, where 1 + u E cancels, the second form adds
 *  two non-negative terms (1 - u is exact there).  Untruncated this is -log1p(-u) / rate
 *  and -log(1 - u) / rate, never log(0): u is clamped to [0, 1 - ulp], so the tail ends at
 *  x = 16.6 / rate (float32) or 36.7 / rate (float64).  x is clamped to x_max.  Valid:
 *  rate in [2^-102, 2^126] / [2^-969, 2^1022], x_max >= the smallest normal or inf;
 *  otherwise NaN.  Where rate x_max < EPS^2 the rate EPS^2 / x_max is used (uniform to
 *  far below an ulp: x = u x_max to a few ulps). */
static inline MCW_T MCW_FN(mcw_interval_to_exponential)(MCW_T u, MCW_T rate, MCW_T x_max) {
    MCW_T r = MCW_FN(mcw__exp_rate_masked)(rate, x_max);
    MCW_T v = MCW_FN(mcw__clamp_open)(u);
    MCW_T a = r * x_max;
    MCW_T ve = v * MCW_FN(mcw__expm1_neg_call)(a);
    /* both logarithms are evaluated and one selected (no branch: the batch loop vectorises) */
    MCW_T l1 = MCW_LOG1P(ve), l2 = MCW_LOG((1 - v) + v * MCW_FN(mcw__exp_neg_call)(a));
    MCW_T l = MCW_FN(mcw__select)(ve > MCW_R(-0.5), l1, l2);
    MCW_T x = MCW_R(0.0) - l / r;
    return x > x_max ? x_max : x;
}

/** Density of mcw_interval_to_exponential per unit length: rate e^(-rate x) /
 *  (-expm1(-rate x_max)) on [0, x_max], 0 outside; rate x is taken as an exact product,
 *  so the relative error stays at a few ulps far into the tail.  NaN for parameters out
 *  of range. */
static inline MCW_T MCW_FN(mcw_interval_to_exponential_pdf)(MCW_T x, MCW_T rate, MCW_T x_max) {
    MCW_T r = MCW_FN(mcw__exp_rate_masked)(rate, x_max);
    MCW_T h = r * x;
    MCW_T p = r * MCW_FN(mcw__exp_neg2)(h, MCW_FN(mcw__prod_err)(r, x, h)) /
              -MCW_FN(mcw__expm1_neg_call)(r * x_max);
    return x >= 0 && x <= x_max ? p : (x == x && r == r ? MCW_R(0.0) : MCW_NAN);
}

/** Inverse of mcw_interval_to_exponential (its cdf expm1(-rate x) / expm1(-rate x_max)),
 *  in [0, 1 - ulp]; points outside [0, x_max] clamp to 0 or 1 - ulp. */
static inline MCW_T MCW_FN(mcw_exponential_to_interval)(MCW_T x, MCW_T rate, MCW_T x_max) {
    MCW_T r = MCW_FN(mcw__exp_rate)(rate, x_max);
    MCW_T c = x < 0 ? MCW_R(0.0) : (x > x_max ? x_max : x);
    return MCW_FN(mcw__clamp_open)(MCW_EXPM1(-r * c) / MCW_FN(mcw__expm1_neg_call)(r * x_max));
}

/* ------------------------------------------------------------------ normal */

/* The standard normal quantile at p in (0, 1): Wichura's AS241 (PPND16), "The
 * Percentage Points of the Normal Distribution", Applied Statistics 37(3), 477-484, 1988:
 * a rational function of q = p - 1/2 for |q| <= 0.425, else of r = sqrt(-log(m)),
 * m = min(p, 1 - p) (1 - p is exact for p >= 1/2), in two ranges split at r = 5.  The
 * same coefficients serve float32 (rounded to float): measured relative error below 3 ulps
 * in both precisions (against 50-digit mpmath, u over [2^-122, 1 - ulp]). */
static inline MCW_T MCW_FN(mcw__ppnd16)(MCW_T p) {
    MCW_T q = p - MCW_R(0.5), num, den, r, x;
    if (MCW_FABS(q) <= MCW_R(0.425)) {
        r = MCW_R(0.180625) - q * q;
        num = MCW_R(2.5090809287301226727e3);
        num = num * r + MCW_R(3.3430575583588128105e4);
        num = num * r + MCW_R(6.7265770927008700853e4);
        num = num * r + MCW_R(4.5921953931549871457e4);
        num = num * r + MCW_R(1.3731693765509461125e4);
        num = num * r + MCW_R(1.9715909503065514427e3);
        num = num * r + MCW_R(1.3314166789178437745e2);
        num = num * r + MCW_R(3.3871328727963666080e0);
        den = MCW_R(5.2264952788528545610e3);
        den = den * r + MCW_R(2.8729085735721942674e4);
        den = den * r + MCW_R(3.9307895800092710610e4);
        den = den * r + MCW_R(2.1213794301586595867e4);
        den = den * r + MCW_R(5.3941960214247511077e3);
        den = den * r + MCW_R(6.8718700749205790830e2);
        den = den * r + MCW_R(4.2313330701600911252e1);
        den = den * r + MCW_R(1.0);
        return q * num / den;
    }
    r = MCW_SQRT(-MCW_LOG(q < 0 ? p : 1 - p));
    if (r <= 5) {
        r -= MCW_R(1.6);
        num = MCW_R(7.74545014278341407640e-4);
        num = num * r + MCW_R(2.27238449892691845833e-2);
        num = num * r + MCW_R(2.41780725177450611770e-1);
        num = num * r + MCW_R(1.27045825245236838258e0);
        num = num * r + MCW_R(3.64784832476320460504e0);
        num = num * r + MCW_R(5.76949722146069140550e0);
        num = num * r + MCW_R(4.63033784615654529590e0);
        num = num * r + MCW_R(1.42343711074968357734e0);
        den = MCW_R(1.05075007164441684324e-9);
        den = den * r + MCW_R(5.47593808499534494600e-4);
        den = den * r + MCW_R(1.51986665636164571966e-2);
        den = den * r + MCW_R(1.48103976427480074590e-1);
        den = den * r + MCW_R(6.89767334985100004550e-1);
        den = den * r + MCW_R(1.67638483018380384940e0);
        den = den * r + MCW_R(2.05319162663775882187e0);
        den = den * r + MCW_R(1.0);
    } else {
        r -= 5;
        num = MCW_R(2.01033439929228813265e-7);
        num = num * r + MCW_R(2.71155556874348757815e-5);
        num = num * r + MCW_R(1.24266094738807843860e-3);
        num = num * r + MCW_R(2.65321895265761230930e-2);
        num = num * r + MCW_R(2.96560571828504891230e-1);
        num = num * r + MCW_R(1.78482653991729133580e0);
        num = num * r + MCW_R(5.46378491116411436990e0);
        num = num * r + MCW_R(6.65790464350110377720e0);
        den = MCW_R(2.04426310338993978564e-15);
        den = den * r + MCW_R(1.42151175831644588870e-7);
        den = den * r + MCW_R(1.84631831751005468180e-5);
        den = den * r + MCW_R(7.86869131145613259100e-4);
        den = den * r + MCW_R(1.48753612908506148525e-2);
        den = den * r + MCW_R(1.36929880922735805310e-1);
        den = den * r + MCW_R(5.99832206555887937690e-1);
        den = den * r + MCW_R(1.0);
    }
    x = num / den;
    return q < 0 ? -x : x;
}

/* u clamped to [2^-122, 1 - ulp] (NaN passes), the range of the normal maps. */
static inline MCW_T MCW_FN(mcw__normal_u)(MCW_T u) {
    return u < MCW__NORMAL_U_MIN ? MCW__NORMAL_U_MIN : (u > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : u);
}

/** Point of the real line from the standard normal density (per unit length), u in
 *  [0, 1]: the quantile by Wichura's AS241 (PPND16, Applied Statistics 37(3), 1988) on
 *  min(u, 1 - u), accurate in the tails (not erfinv(2u - 1), which cancels: in float32
 *  u = 1e-9 would give -Inf).  u is clamped to [2^-122, 1 - ulp]: u = 0 gives
 *  x = -12.7353 in both precisions (2^-122 keeps the float32 pdf there, 2^-118.3, a
 *  normal number, and u = 0 the same sample in both), u = 1 gives +5.2947 (float32) /
 *  +8.2095 (float64).  Measured error: 2.6 ulps (float32) / 2.9 ulps (float64) relative. */
static inline MCW_T MCW_FN(mcw_interval_to_std_normal)(MCW_T u) {
    return MCW_FN(mcw__ppnd16)(MCW_FN(mcw__normal_u)(u));
}

/** Density of mcw_interval_to_std_normal per unit length: e^(-x^2/2) / sqrt(2 pi), with
 *  x^2 taken exactly (relative error a few ulps at any x; 0 beyond |x| ~ 38.6 / 14.1). */
static inline MCW_T MCW_FN(mcw_interval_to_std_normal_pdf)(MCW_T x) {
    MCW_T lo, hi = MCW_FN(mcw__half_sq)(x, &lo);
    return MCW_R(0.398942280401432677939946059934) * MCW_FN(mcw__exp_neg2)(hi, lo);
}

/** Inverse of mcw_interval_to_std_normal (its cdf erfc(-x / sqrt 2) / 2, C99 erfc), in
 *  [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw_std_normal_to_interval)(MCW_T x) {
    return MCW_FN(mcw__clamp_open)(MCW_R(0.5) * MCW__ERFC(x * MCW_R(-0.707106781186547524400844362105)));
}

/** Point of the plane from the standard 2-D normal density e^(-|p|^2/2) / (2 pi) (per
 *  unit area), u in [0, 1]^2: Box & Muller 1958, "A Note on the Generation of Random
 *  Normal Deviates", Ann. Math. Statist. 29(2): r = sqrt(-2 log u.x), phi = 2 pi u.y
 *  (mcw_sincos_turns).  The tail is at u.x -> 0, where log keeps the full relative
 *  precision of u.x.  u.x is clamped to [2^-122, 1] (u.x = 0 would be log 0), so the
 *  largest radius is sqrt(244 ln 2) = 13.0049 and the pdf at every sample, u.x / (2 pi)
 *  >= 2^-124.65, is a normal number in both precisions; u.y is clamped to [0, 1]. */
static inline MCW_VEC2 MCW_FN(mcw_square_to_std_normal)(MCW_VEC2 u) {
    MCW_T ux = u.x < MCW__NORMAL_U_MIN ? MCW__NORMAL_U_MIN : (u.x > 1 ? MCW_R(1.0) : u.x);
    MCW_T r = MCW_SQRT(2 * (MCW_R(0.0) - MCW_LOG(ux)));
    MCW_T sn, cs;
    MCW_FN(mcw_sincos_turns)(MCW_FN(mcw__clamp01)(u.y), &sn, &cs);
    return MCW_FN(mcw_make_vec2)(r * cs, r * sn);
}

/** Density of mcw_square_to_std_normal per unit area: e^(-(x^2 + y^2)/2) / (2 pi), with
 *  x^2 + y^2 taken exactly (relative error a few ulps at any radius). */
static inline MCW_T MCW_FN(mcw_square_to_std_normal_pdf)(MCW_VEC2 p) {
    MCW_T lo, hi = MCW_FN(mcw__half_norm2)(p, &lo);
    return MCW_INV_2PI * MCW_FN(mcw__exp_neg2)(hi, lo);
}

/** Inverse of mcw_square_to_std_normal, in [0, 1 - ulp]^2: u.x = e^(-|p|^2/2) (exact
 *  squares, full relative precision in the tail), u.y the azimuth / 2 pi (seam at
 *  phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_std_normal_to_square)(MCW_VEC2 p) {
    MCW_T lo, hi = MCW_FN(mcw__half_norm2)(p, &lo);
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__exp_neg2)(hi, lo)),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(p.y, p.x)));
}

#undef MCW__ERFC
#undef MCW__NORMAL_U_MIN
