/* mcwarp/impl/vmf.inl -- body of mcwarp/vmf.h for one precision (see impl/prec_begin.h).
 *
 * The von Mises-Fisher distribution on the unit sphere S^2, of concentration kappa >= 0
 * about a unit axis a, per unit solid angle:
 *     p(w) = kappa / (2 pi (1 - exp(-2 kappa))) exp(kappa (cos(theta) - 1)),  cos = w.a,
 * which is 1 / (4 pi) at kappa = 0 (the limit).  In t = 1 - cos(theta) in [0, 2] it is
 * a truncated exponential: dt dphi is the solid angle, and the cdf of t is
 *     F(t) = (1 - exp(-kappa t)) / (1 - exp(-2 kappa)) = expm1(-kappa t) / expm1(-2 kappa),
 * so sampling is the inversion of a truncated exponential (W. Jakob, "Numerically stable
 * sampling of the von Mises-Fisher distribution on S^2", 2012, written in t):
 *     t = -log1p(u e) / kappa,  e = expm1(-2 kappa) in [-1, 0],  u = u.x (u.x -> 0 is the pole).
 * Stable forms, chosen by the argument of log1p (x = u e in [-1, 0]):
 *   - x >= -1/2: t = 2 u q(x) r(kappa), q(x) = log1p(x) / x, r(kappa) = -expm1(-2 kappa) /
 *     (2 kappa), both 1 at 0: no 0/0 at kappa = 0 (t = 2 u, the uniform sphere), no
 *     cancellation and no underflow for tiny kappa or u (t / (2 u) -> 1 exactly);
 *   - x < -1/2 (u > 1/2 and kappa > 0.34): 1 + x = (1 - u) + u exp(-2 kappa), a sum of
 *     two positive terms (1 - u exact), so t = -log((1 - u) + u exp(-2 kappa)) / kappa
 *     keeps full precision where 1 + u expm1(-2 kappa) would cancel (u -> 1, kappa large).
 * sin(theta) = sqrt(t (2 - t)) needs 2 - t accurately where t -> 2 (kappa < 40, u -> 1);
 * by the symmetry t -> 2 - t, u -> 1 - u, kappa -> -kappa,
 *     2 - t = 2 (1 - u) q((1 - u) expm1(2 kappa)) expm1(2 kappa) / (2 kappa),
 * used for u > F(1) = 1 / (1 + exp(-kappa)) (there s < 1 < t, and t = 2 - s) and
 * kappa <= 40 (expm1(80) is finite in float32); elsewhere t <= 1 (u <= F(1)) or
 * t <= -log(2^-53) / 40 < 0.92 (kappa > 40), so s = 2 - t does not cancel.  One log1p per
 * point serves both forms (its argument selected per point); the functions of kappa alone
 * come from libm (see MCW__VMF_EXPK below), computed once per batch call.
 * Nothing computes exp(2 kappa) for large kappa or sinh: kappa up to the largest finite
 * float works.  The pdf uses -expm1(-2 kappa) in its normaliser and t from
 * (x^2 + y^2) / (1 + z) (mcw__one_minus_z) or mcw_one_minus_cos about an axis, never
 * 1 - z.  Valid kappa: finite and >= 0; outside (negative, NaN, Inf) every function of
 * this scalar API returns NaN, and the batch API rejects it with a status.
 */

/* exp and expm1 of arguments made of kappa alone, which are loop-invariant in a batch
 * call: libm's, whose calls (const, with -fno-math-errno) a batch loop computes once before
 * it.  mcwarp's vectorisable MCW_EXP / MCW_EXPM1 are for per-point arguments: on an
 * invariant one GCC 12 keeps their range checks in the loop as selects on an invariant
 * condition, which it cannot vectorise (the whole kernel then stays scalar). */
#if MCW_PREC == 32
#define MCW__VMF_EXPK expf
#define MCW__VMF_EXPM1K expm1f
#else
#define MCW__VMF_EXPK exp
#define MCW__VMF_EXPM1K expm1
#endif
/* Without -fno-math-errno (a renderer's build: GCC then does not define
 * __NO_MATH_ERRNO__) a loop cannot hoist a libm call, which may set errno, and the three
 * calls ran per point: there they are called through separate functions that GCC and
 * Clang do not inline but know to be const (as in profile.inl), the same libm results.
 * The project's builds call libm directly (the batch kernels vectorise that way). */
#if !defined(__NO_MATH_ERRNO__) && (defined(__GNUC__) || defined(__clang__))
MCW__CONST_FN MCW_T MCW_FN(mcw__vmf_expk_call)(MCW_T a) {
    return MCW__VMF_EXPK(a);
}
MCW__CONST_FN MCW_T MCW_FN(mcw__vmf_expm1k_call)(MCW_T a) {
    return MCW__VMF_EXPM1K(a);
}
#undef MCW__VMF_EXPK
#undef MCW__VMF_EXPM1K
#define MCW__VMF_EXPK MCW_FN(mcw__vmf_expk_call)
#define MCW__VMF_EXPM1K MCW_FN(mcw__vmf_expm1k_call)
#endif

/* Validate a concentration for the batch kernels: finite and >= 0. */
static inline int MCW_FN(mcw__param_kappa)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= 0 && isfinite(in));
}

/* 1 for a valid kappa, else 0. */
static inline int MCW_FN(mcw__vmf_ok)(MCW_T kappa) {
    return kappa >= 0 && kappa < (MCW_T)HUGE_VAL; /* not isfinite: it keeps loops scalar */
}

/* log1p(x) / x for x > -1, 1 at x = 0 (and for |x| so small that log1p(x) == x). */
static inline MCW_T MCW_FN(mcw__log1p_ratio)(MCW_T x) {
    return x != 0 ? MCW_LOG1P(x) / x : MCW_R(1.0);
}

/* (exp(2 k) - 1) / (2 k) for k = kappa or -kappa, given em = expm1(2 k): 1 + k at
 * |k| < eps (the next term, 2 k^2 / 3, is below eps^2), else em / k / 2, which cannot
 * overflow in 2 k; for k = -kappa it is about 1 / (2 kappa) > 0 for every finite kappa
 * (subnormal beyond kappa = 4e37 in float32, so the pdf stays finite: about
 * kappa / (2 pi)).  Both sides are computed, then selected: in a batch loop (k invariant)
 * that is a select between two hoisted values. */
static inline MCW_T MCW_FN(mcw__vmf_r)(MCW_T k, MCW_T em) {
    /* the divisor is 1 where r is not used (|k| < eps), so that k = 0 executes no 0/0
     * (make sanitize); the same bits otherwise, and k is loop-invariant, so it is hoisted */
    MCW_T r = MCW_R(0.5) * (em / (MCW_FABS(k) < MCW_EPS ? MCW_R(1.0) : k));
    return MCW_FABS(k) < MCW_EPS ? 1 + k : r;
}

/* t = 1 - cos(theta) and s = 2 - t = 1 + cos(theta) of the vMF sample u (clamped to
 * [0, 1 - ulp]), both to a few ulps relative (see the comment at the top): the smaller of
 * the two from its stable form, the other (in [1, 2]) as 2 minus it.  t <= 1 exactly for
 * v <= F(1) = 1 / (1 + exp(-kappa)) (>= 1/2), so t is the small one there; above it s,
 * from its own form while kappa <= 40; beyond 40, F(1) rounds to 1 (t <= 0.92 for every
 * v), and expm1(2 kappa) may overflow.  One log1p per point serves both forms (its
 * argument selected per point), plus the log of the second form of t.
 * The validity check is a factor (1 or NaN) of the results and the kappa <= 40 test a
 * copysign, never a select of a per-point value on an invariant condition, which GCC 12
 * would not vectorise (nor an invariant select it can thread through the others). */
/* Always inlined: at -O2 a renderer's unit that uses several vMF functions kept it a
 * call per point, whose functions of kappa (three libm calls) then ran per point. */
MCW__ALWAYS_INLINE void MCW_FN(mcw__vmf_ts)(MCW_T u, MCW_T kappa, MCW_T *t_out, MCW_T *s_out) {
    MCW_T k = kappa, one = MCW_FN(mcw__vmf_ok)(kappa) ? MCW_R(1.0) : MCW_NAN;
    MCW_T e = MCW__VMF_EXPM1K(-2 * k), e2 = MCW__VMF_EXPK(-2 * k), ep = MCW__VMF_EXPM1K(2 * k);
    MCW_T rm = MCW_FN(mcw__vmf_r)(-k, e), rp = MCW_FN(mcw__vmf_r)(k, ep);
    /* F(1), plus 1.5 (never reached) for k > 40 */
    MCW_T vt = 1 / (1 + MCW_SQRT(e2)) + (MCW_R(0.75) - MCW_COPYSIGN(MCW_R(0.75), 40 - k));
    MCW_T v = MCW_FN(mcw__clamp_open)(u), w = 1 - v; /* w exact for v >= 1/2 */
    MCW_T x = v * e;
    int upper = v > vt; /* s from its form; else t */
    MCW_T q = MCW_FN(mcw__log1p_ratio)(MCW_FN(mcw__select)(upper, w * ep, x));
    MCW_T tf = x >= MCW_R(-0.5) ? 2 * v * q * rm : -MCW_LOG(w + v * e2) / k;
    MCW_T sf = 2 * w * q * rp;
    /* per-point selects on masks (mcw__select): plain ones are mispredicted branches at -O2 */
    *t_out = MCW_FN(mcw__select)(upper, 2 - sf, tf) * one;
    *s_out = MCW_FN(mcw__select)(upper, sf, 2 - tf) * one;
}

/* The +z lobe direction of the sample u (always inlined, as mcw__vmf_ts). */
MCW__ALWAYS_INLINE MCW_VEC3 MCW_FN(mcw__vmf_local)(MCW_VEC2 u, MCW_T kappa) {
    MCW_T t, s, s2;
    MCW_FN(mcw__vmf_ts)(u.x, kappa, &t, &s);
    s2 = t * s; /* >= 0; NaN for an invalid kappa passes */
    /* z from whichever of t, s is small (the other is in [1, 2]): full precision at both poles */
    return MCW_FN(mcw__polar_dir)(MCW_SQRT(s2 < 0 ? MCW_R(0.0) : s2),
                                  MCW_FN(mcw__select)(t <= 1, 1 - t, s - 1), u.y);
}

/* The density at t = 1 - cos(theta): exp(-kappa t) / (4 pi r(kappa)),
 * r = (1 - exp(-2 kappa)) / (2 kappa), which is kappa / (2 pi (1 - exp(-2 kappa)))
 * exp(-kappa t) without 0/0 at kappa = 0. */
static inline MCW_T MCW_FN(mcw__vmf_density)(MCW_T t, MCW_T kappa) {
    MCW_T k = MCW_FN(mcw__vmf_ok)(kappa) ? kappa : MCW_NAN; /* invariant: NaN propagates */
    return MCW_INV_4PI * MCW_EXP(-k * t) / MCW_FN(mcw__vmf_r)(-k, MCW__VMF_EXPM1K(-2 * k));
}

/* u.x = F(t) = expm1(-kappa t) / expm1(-2 kappa) (t / 2 at kappa < eps, where the
 * first-order term kappa (1 - t / 2) t / 2 is below an ulp), in [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw__vmf_u)(MCW_T t, MCW_T kappa) {
    MCW_T k = MCW_FN(mcw__vmf_ok)(kappa) ? kappa : MCW_NAN; /* invariant: NaN propagates */
    /* k < eps as a per-point test t <= lim (t >= 0 or NaN): lim = +inf for k < eps, -inf
     * above, NaN at k = eps and for a NaN k; a test of k itself would be an invariant
     * condition, which GCC 12 does not vectorise */
    MCW_T lim = (MCW_EPS - k) * (MCW_T)HUGE_VAL;
    /* The divisor minus the smallest normal number: at k = 0 it is -0, and the side the
     * select discards would be 0 / 0, harmless in IEEE arithmetic but fatal under `make
     * sanitize` (float-divide-by-zero).  For k >= eps, |expm1(-2 k)| > eps, whose ulp is
     * far above the smallest normal, so the difference rounds back to it: the same bits.
     * Arithmetic, not a select: each form with a test of the invariant divisor (or of k)
     * stopped GCC 12 vectorising both vMF inverses. */
    MCW_T den = MCW__VMF_EXPM1K(-2 * k) - MCW_MIN_NORMAL;
    MCW_T u = t <= lim ? MCW_R(0.5) * t : MCW_EXPM1(-k * t) / den;
    return MCW_FN(mcw__clamp_open)(u);
}

/** Direction from the von Mises-Fisher distribution of concentration kappa about +z
 *  (density per unit solid angle kappa / (2 pi (1 - exp(-2 kappa))) exp(kappa (z - 1)),
 *  see mcw_square_to_von_mises_fisher_pdf): t = 1 - cos(theta) by inverting its truncated
 *  exponential cdf in the stable forms above (W. Jakob, "Numerically stable sampling of
 *  the von Mises-Fisher distribution on S^2", 2012), sin(theta) = sqrt(t (2 - t)),
 *  phi = 2 pi u.y.  u.x -> 0 is the pole; u.x is clamped to [0, 1 - ulp].  Valid kappa:
 *  finite and >= 0 (0: the uniform sphere); otherwise NaN.  Works for every finite kappa
 *  in float32 and float64 (no exp(2 kappa), no sinh). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_von_mises_fisher)(MCW_VEC2 u, MCW_T kappa) {
    return MCW_FN(mcw__vmf_local)(u, kappa);
}

/** Density of mcw_square_to_von_mises_fisher per unit solid angle:
 *  exp(-kappa t) kappa / (2 pi (-expm1(-2 kappa))) with t = 1 - cos(theta) from
 *  (x^2 + y^2) / (1 + z) in the upper hemisphere (1 - z below); 1 / (4 pi) at kappa = 0.
 *  Positive on the whole sphere (it underflows to 0 only far outside the lobe, beyond
 *  kappa t ~ 87 in float32, which no sample reaches: kappa t <= -log(2^-24) = 16.6, or
 *  36.7 in float64).  NaN for an invalid kappa. */
static inline MCW_T MCW_FN(mcw_square_to_von_mises_fisher_pdf)(MCW_VEC3 w, MCW_T kappa) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__vmf_density)(MCW_FN(mcw__one_minus_z)(w), kappa));
}

/** Inverse of mcw_square_to_von_mises_fisher: u = (F(t), phi / 2pi) in [0, 1 - ulp]^2,
 *  F(t) = expm1(-kappa t) / expm1(-2 kappa), t from (x^2 + y^2) / (1 + z).  Seam at
 *  phi = 0; the poles map to u.y = 0.  NaN for an invalid kappa. */
static inline MCW_VEC2 MCW_FN(mcw_von_mises_fisher_to_square)(MCW_VEC3 w, MCW_T kappa) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__vmf_u)(MCW_FN(mcw__one_minus_z)(w), kappa),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x))));
}

/** Direction from the von Mises-Fisher distribution of concentration kappa about a unit
 *  axis (density per unit solid angle, see mcw_square_to_von_mises_fisher_axis_pdf): the
 *  +z lobe of mcw_square_to_von_mises_fisher rotated by the frame of T. Duff et al.,
 *  "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017 (exact near -z).  The axis
 *  must be unit length (the batch API normalises it); its support is the whole sphere.
 *  Valid kappa: finite and >= 0; otherwise NaN. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_von_mises_fisher_axis)(MCW_VEC2 u, MCW_T kappa,
                                                                   MCW_VEC3 axis) {
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw__vmf_local)(u, kappa));
}

/** Density of mcw_square_to_von_mises_fisher_axis per unit solid angle:
 *  exp(-kappa t) kappa / (2 pi (-expm1(-2 kappa))), t = 1 - cos(theta) about the axis from
 *  mcw_one_minus_cos (a cross product), never 1 - w.axis.  NaN for an invalid kappa. */
static inline MCW_T MCW_FN(mcw_square_to_von_mises_fisher_axis_pdf)(MCW_VEC3 w, MCW_T kappa,
                                                                    MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__vmf_density)(MCW_FN(mcw_one_minus_cos)(w, axis), kappa));
}

/** Inverse of mcw_square_to_von_mises_fisher_axis, in [0, 1 - ulp]^2: u.x = F(t) with t
 *  from mcw_one_minus_cos, u.y from the azimuth in the axis frame (seam at phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_von_mises_fisher_axis_to_square)(MCW_VEC3 w, MCW_T kappa,
                                                                   MCW_VEC3 axis) {
    MCW_VEC3 l = MCW_FN(mcw_frame_to_local)(MCW_FN(mcw_frame_from_normal)(axis), w);
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__vmf_u)(MCW_FN(mcw_one_minus_cos)(w, axis), kappa),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(l.y, l.x))));
}

#undef MCW__VMF_EXPK
#undef MCW__VMF_EXPM1K
