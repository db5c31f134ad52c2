/* mcwarp/impl/common.inl -- helpers of one precision (see impl/prec_begin.h). */

/** Make a 2-vector. */
static inline MCW_VEC2 MCW_FN(mcw_make_vec2)(MCW_T x, MCW_T y) {
    MCW_VEC2 v;
    v.x = x;
    v.y = y;
    return v;
}

/** Make a 3-vector. */
static inline MCW_VEC3 MCW_FN(mcw_make_vec3)(MCW_T x, MCW_T y, MCW_T z) {
    MCW_VEC3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/** Dot product. */
static inline MCW_T MCW_FN(mcw_dot)(MCW_VEC3 a, MCW_VEC3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* The bits of a real and back (a union: GCC and Clang vectorise it). */
#undef MCW__UINT
#if MCW_PREC == 32
#define MCW__UINT uint32_t
#else
#define MCW__UINT uint64_t
#endif
static inline MCW__UINT MCW_FN(mcw__bits)(MCW_T x) {
    union { MCW_T f; MCW__UINT u; } v;
    v.f = x;
    return v.u;
}
static inline MCW_T MCW_FN(mcw__from_bits)(MCW__UINT u) {
    union { MCW_T f; MCW__UINT u; } v;
    v.u = u;
    return v.f;
}

/* c ? a : b, chosen with a mask on the bits: exactly the same value (NaNs and -0.0
 * included), but branch-free in a scalar build.  A plain select of data-dependent c
 * vectorises in a batch kernel, yet a scalar -O2 build (a renderer's loop over an inline
 * function) compiles it into a branch that random samples mispredict half the time.
 * This form still vectorises (a compare, an and/andnot/or).  c: 0 or 1 (a comparison). */
static inline MCW_T MCW_FN(mcw__select)(int c, MCW_T a, MCW_T b) {
    MCW__UINT m = (MCW__UINT)0 - (MCW__UINT)c;
    return MCW_FN(mcw__from_bits)((MCW_FN(mcw__bits)(a) & m) | (MCW_FN(mcw__bits)(b) & ~m));
}

/* a / b, with IEEE's value when b is +-0 (a * copysign(inf, b): +-inf, and NaN for 0/0 and
 * NaN/0: the same bits as the division) but without executing a division by zero.  The
 * spherical triangle's setup flags a degenerate triangle (a vertex at the origin, zero
 * solid angle, a zero-length edge normal) by the infinities its divisions give and its
 * isfinite tests; UBSan's float-divide-by-zero (make sanitize) rejects the division itself.
 * GGX's cap point divides by |m|, 0 for a zero m (a NaN result by contract). */
static inline MCW_T MCW_FN(mcw__div_ieee)(MCW_T a, MCW_T b) {
    return b != 0 ? a / b : a * MCW_COPYSIGN((MCW_T)INFINITY, b);
}

/* Clamp to [0, 1 - ulp]: the half-open unit interval every inverse returns and every
 * forward map works in.  NaN passes through (both comparisons are false), so bad input
 * stays visible instead of turning into a plausible number. */
static inline MCW_T MCW_FN(mcw__clamp_open)(MCW_T u) {
    return u < 0 ? MCW_R(0.0) : (u > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : u);
}

/* Clamp to [0, 1]; NaN passes through. */
static inline MCW_T MCW_FN(mcw__clamp01)(MCW_T u) {
    return u < 0 ? MCW_R(0.0) : (u > 1 ? MCW_R(1.0) : u);
}

/* The same clamps (to [0, 1], to [0, 1 - ulp]) with mask selects (mcw__select):
 * bit-identical, branch-free in a scalar build.  For maps whose clamped coordinates then
 * feed a data-dependent select: there GCC threads the clamp's branches into that select's
 * comparison, a compare that (without -fno-trapping-math, as a renderer builds) it can
 * then neither if-convert nor vectorise. */
static inline MCW_T MCW_FN(mcw__clamp01_masked)(MCW_T u) {
    return MCW_FN(mcw__select)(u < 0, MCW_R(0.0), MCW_FN(mcw__select)(u > 1, MCW_R(1.0), u));
}
static inline MCW_T MCW_FN(mcw__clamp_open_masked)(MCW_T u) {
    return MCW_FN(mcw__select)(u < 0, MCW_R(0.0),
                               MCW_FN(mcw__select)(u > MCW_ONE_MINUS_EPS, MCW_ONE_MINUS_EPS, u));
}

/* An azimuth from atan2 (in [-pi, pi]) as a coordinate in [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw__azimuth_to_unit)(MCW_T phi) {
    MCW_T u = phi * MCW_INV_2PI;
    return MCW_FN(mcw__clamp_open)(u < 0 ? u + 1 : u);
}

/* sin(2 pi r) and cos(2 pi r) for |r| <= 1/8 turn: the polynomials of mcw_sincos_turns
 * (their only copy), for callers whose angle is already reduced. */
static inline void MCW_FN(mcw__sincos_small)(MCW_T r, MCW_T *sin_out, MCW_T *cos_out) {
    MCW_T r2 = r * r;
#if MCW_PREC == 32
    /* float32: near-minimax polynomials (relative error 3e-9 and 6e-11 before rounding;
     * python/mcwarp/_gen_sincos.py fits them), a quarter the length of the float64 ones */
    MCW_T sp = -75.3939208984375f;
    MCW_T cp = 59.202991485595703f;
    sp = sp * r2 + 81.592361450195312f;
    sp = sp * r2 + -41.341663360595703f;
    sp = sp * r2 + 6.2831854820251465f;
    cp = cp * r2 + -85.442306518554688f;
    cp = cp * r2 + 64.939308166503906f;
    cp = cp * r2 + -19.739208221435547f;
    cp = cp * r2 + 1.0f;
#else
    MCW_T sp = MCW_R(0.104229162208139841173);
    MCW_T cp = MCW_R(-0.0363828411425456707718);
    sp = sp * r2 + MCW_R(-0.718122301778500512232);
    sp = sp * r2 + MCW_R(3.81995258484828212773);
    sp = sp * r2 + MCW_R(-15.0946425768229903918);
    sp = sp * r2 + MCW_R(42.058693944897653145);
    sp = sp * r2 + MCW_R(-76.7058597530613858416);
    sp = sp * r2 + MCW_R(81.6052492760750542034);
    sp = sp * r2 + MCW_R(-41.341702240399760234);
    sp = sp * r2 + MCW_R(6.28318530717958647693);
    cp = cp * r2 + MCW_R(0.28200596845579121507);
    cp = cp * r2 + MCW_R(-1.71439071108867206542);
    cp = cp * r2 + MCW_R(7.90353637131846880421);
    cp = cp * r2 + MCW_R(-26.4262567833743974529);
    cp = cp * r2 + MCW_R(60.2446413718766603627);
    cp = cp * r2 + MCW_R(-85.456817206693727736);
    cp = cp * r2 + MCW_R(64.939394022668291491);
    cp = cp * r2 + MCW_R(-19.7392088021787172377);
    cp = cp * r2 + MCW_R(1.0);
#endif
    *sin_out = sp * r;
    *cos_out = cp;
}

/** sin(2 pi u) and cos(2 pi u) of an angle u given in turns, |u| <= 2^20, without libm.
 *  The reduction is exact: q = round(4 u) and r = u - q/4 in [-1/8, 1/8] are computed
 *  without rounding (q/4 lies on a coarser grid than u), so the argument keeps every bit
 *  of u (2 pi u would round first).  sin(2 pi r) and cos(2 pi r) are polynomials in r,
 *  evaluated by Horner in the working precision: in float64 Taylor to r^17 and r^18
 *  (truncation below 1e-19 relative), in float32 near-minimax fits to r^7 and r^8
 *  (relative error 3e-9 and 6e-11, python/mcwarp/_gen_sincos.py); the quadrant is a
 *  branch-free swap and sign.  Error bound, tested
 *  against libm in double (tests/c/test_core.c): 1.5 ulps of 1 in float32 and float64.
 *  Unlike sinf/cosf it vectorises.  NaN propagates. */
static inline void MCW_FN(mcw_sincos_turns)(MCW_T u, MCW_T *sin_out, MCW_T *cos_out) {
    MCW_T finite_u = u == u ? u : MCW_R(0.0); /* NaN -> int would be undefined */
    int32_t q = (int32_t)(4 * finite_u + (u >= 0 ? MCW_R(0.5) : MCW_R(-0.5)));
    MCW_T r = u - (MCW_T)q * MCW_R(0.25);
    MCW_T sn, cs;
    MCW__UINT a, b;
    MCW_FN(mcw__sincos_small)(r, &sn, &cs);
    /* angle = 2 pi r + q pi/2, quadrant q & 3 (two's complement keeps it right for q < 0):
     * odd quadrants swap sin and cos; sin is negative in quadrants 2, 3, cos in 1, 2.
     * Done on the bits (mcw__select and a sign flip, exactly -x), not with plain selects,
     * which a scalar build compiles into branches that random angles mispredict half the
     * time. */
    a = MCW_FN(mcw__bits)(MCW_FN(mcw__select)(q & 1, cs, sn));
    b = MCW_FN(mcw__bits)(MCW_FN(mcw__select)(q & 1, sn, cs));
    *sin_out = MCW_FN(mcw__from_bits)(a ^ ((MCW__UINT)(q & 2) << (MCW_PREC - 2)));
    *cos_out = MCW_FN(mcw__from_bits)(b ^ ((MCW__UINT)((q + 1) & 2) << (MCW_PREC - 2)));
}

/* The direction with sin(theta) = s and cos(theta) = z about +z, at the azimuth of the
 * sample u in [0, 1] (2 pi u; clamped, NaN propagates). */
static inline MCW_VEC3 MCW_FN(mcw__polar_dir)(MCW_T s, MCW_T z, MCW_T u) {
    MCW_T sn, cs;
    MCW_FN(mcw_sincos_turns)(MCW_FN(mcw__clamp01)(u), &sn, &cs);
    return MCW_FN(mcw_make_vec3)(s * cs, s * sn, z);
}

/* 1 - cos(theta) of a unit direction about +z, without cancellation near the pole:
 * (x^2 + y^2) / (1 + z) in the upper hemisphere, 1 - z (no cancellation) below. */
static inline MCW_T MCW_FN(mcw__one_minus_z)(MCW_VEC3 w) {
    return w.z > 0 ? (w.x * w.x + w.y * w.y) / (1 + w.z) : 1 - w.z;
}

/* sin(theta) from t = 1 - cos(theta), as sqrt(t (2 - t)): no 1 - cos^2 cancellation. */
static inline MCW_T MCW_FN(mcw__sin_from_t)(MCW_T t) {
    MCW_T s2 = t * (2 - t);
    return MCW_SQRT(s2 > 0 ? s2 : MCW_R(0.0));
}

/* Loads and stores between flat arrays and vectors (used by the batch kernels). */
static inline MCW_T MCW_FN(mcw__load1)(const MCW_T *p) { return p[0]; }
static inline MCW_VEC2 MCW_FN(mcw__load2)(const MCW_T *p) { return MCW_FN(mcw_make_vec2)(p[0], p[1]); }
static inline MCW_VEC3 MCW_FN(mcw__load3)(const MCW_T *p) { return MCW_FN(mcw_make_vec3)(p[0], p[1], p[2]); }
static inline void MCW_FN(mcw__store1)(MCW_T *p, MCW_T v) { p[0] = v; }
static inline void MCW_FN(mcw__store2)(MCW_T *p, MCW_VEC2 v) { p[0] = v.x; p[1] = v.y; }
static inline void MCW_FN(mcw__store3)(MCW_T *p, MCW_VEC3 v) { p[0] = v.x; p[1] = v.y; p[2] = v.z; }

/* Input checks of the batch kernels: nonzero when the input is unusable. */
static inline int MCW_FN(mcw__bad_u1)(MCW_T u) { return !(u >= 0 && u <= 1); }
static inline int MCW_FN(mcw__bad_u2)(MCW_VEC2 u) {
    return !(u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1);
}
static inline int MCW_FN(mcw__bad_x1)(MCW_T x) { return !isfinite(x); }
static inline int MCW_FN(mcw__bad_x2)(MCW_VEC2 v) { return !(isfinite(v.x) && isfinite(v.y)); }
static inline int MCW_FN(mcw__bad_x3)(MCW_VEC3 v) {
    return !(isfinite(v.x) && isfinite(v.y) && isfinite(v.z));
}

/* Direction arguments.  Every pdf and inverse whose points are directions (the warps of
 * domain sphere or hemisphere) takes w as a unit vector, and checks it: w is a unit vector
 * when | |w|^2 - 1 | <= MCW_UNIT_TOLERANCE = 2^-10 (|w| within ~5e-4 of 1).  Beyond it the pdf
 * is 0 and the inverse NaN (and the batch kernels return MCW_ERR_INPUT), so a forgotten
 * normalisation (w = (0, 0, 2): |w|^2 - 1 = 3) is not a plausible wrong number.  The
 * tolerance accepts, with a margin of 2^10 or more, every output of mcwarp's forward maps
 * in both precisions and any vector normalised in float32 and then widened to float64
 * (| |w|^2 - 1 | of a few float32 ulps, <= 2^-21); it rejects vectors whose length is off
 * by more than ~0.05 %.  NaN components are not "off" (NaN propagates as before; the
 * batch kernels flag it as non-finite); an infinite one is. */
#define MCW_UNIT_TOLERANCE 0.0009765625 /* 2^-10, exact in both precisions */
#define MCW__UNIT_TOL ((MCW_T)MCW_UNIT_TOLERANCE)
/* Nonzero when w is finite-length-off-unit: | |w|^2 - 1 | > 2^-10 (0 for NaN). */
static inline int MCW_FN(mcw__off_unit)(MCW_VEC3 w) {
    MCW_T d = (w.x * w.x + w.y * w.y + w.z * w.z) - 1;
    return MCW_FABS(d) > MCW__UNIT_TOL;
}
/* A direction pdf's value p at w: p, or 0 when w is not a unit vector (bit-exact select),
 * or NaN when a component of w is NaN (|w|^2 is NaN): a body that reads only w.z would
 * otherwise give a plausible value, or Inf (Phong at (NaN, 1, 2): fuzz_warps). */
static inline MCW_T MCW_FN(mcw__unit_pdf)(MCW_VEC3 w, MCW_T p) {
    MCW_T d = (w.x * w.x + w.y * w.y + w.z * w.z) - 1;
    MCW_T q = p * (d == d ? MCW_R(1.0) : MCW_NAN); /* p * 1 is p, bit for bit */
    return MCW_FN(mcw__select)(MCW_FABS(d) > MCW__UNIT_TOL, MCW_R(0.0), q);
}
/* A direction inverse's value u at w: u, or NaN when w is not a unit vector. */
static inline MCW_VEC2 MCW_FN(mcw__unit_inv)(MCW_VEC3 w, MCW_VEC2 u) {
    int off = MCW_FN(mcw__off_unit)(w);
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__select)(off, MCW_NAN, u.x),
                                 MCW_FN(mcw__select)(off, MCW_NAN, u.y));
}
/* The batch kernels' input check for direction points: non-finite or not unit. */
static inline int MCW_FN(mcw__bad_dir3)(MCW_VEC3 w) {
    MCW_T d = (w.x * w.x + w.y * w.y + w.z * w.z) - 1;
    return !(MCW_FABS(d) <= MCW__UNIT_TOL);
}

/* Error-free transformations (for the setups of the spherical polygons): a + b and a b
 * as *hi + *lo exactly.  TwoSum (Knuth; any rounding to nearest, no branch) and TwoProd
 * by a fused multiply-add (exact barring underflow).  a and b are read before *hi and
 * *lo are written, so they may alias the outputs. */
static inline void MCW_FN(mcw__two_sum)(MCW_T a, MCW_T b, MCW_T *hi, MCW_T *lo) {
    MCW_T s = a + b, bb = s - a;
    *hi = s;
    *lo = (a - (s - bb)) + (b - bb);
}
/* Neumaier's compensated summation step: *s + *c is the running sum, the rounding error of
 * each addition kept in *c (Neumaier 1974; exact error of a + b by Fast2Sum on the larger). */
static inline void MCW_FN(mcw__neumaier_add)(MCW_T *s, MCW_T *c, MCW_T x) {
    MCW_T t = *s + x;
    *c += MCW_FABS(*s) >= MCW_FABS(x) ? (*s - t) + x : (x - t) + *s;
    *s = t;
}
/* The rounding error of p = fl(a b): a b - p exactly (Dekker 1971, Veltkamp splitting by
 * 2^ceil(prec/2) + 1), or 0 where the splitting would overflow (|a|, |b| beyond ~1e300 /
 * ~8e34, where p is Inf or the error irrelevant).  Plain operations, no FMA: it vectorises
 * and gives the same bits at every instruction-set level.  Needs round-to-nearest and no
 * contraction of these lines into FMAs (the build pins -ffp-contract=off); a contracted
 * build still gets a correction of the right size, only not exact. */
static inline MCW_T MCW_FN(mcw__prod_err)(MCW_T a, MCW_T b, MCW_T p) {
#if MCW_PREC == 32
    const MCW_T split = 4097.0f; /* 2^12 + 1 */
#else
    const MCW_T split = 134217729.0; /* 2^27 + 1 */
#endif
    MCW_T ca = split * a, cb = split * b;
    MCW_T ah = ca - (ca - a), bh = cb - (cb - b);
    MCW_T al = a - ah, bl = b - bh;
    MCW_T e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    return e - e == 0 ? e : MCW_R(0.0); /* e - e is NaN for e = +-inf or NaN */
}
static inline void MCW_FN(mcw__two_prod)(MCW_T a, MCW_T b, MCW_T *hi, MCW_T *lo) {
    MCW_T q = a * b;
    *hi = q;
    *lo = MCW_FMA(a, b, -q);
}
