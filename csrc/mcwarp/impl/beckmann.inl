/* mcwarp/impl/beckmann.inl -- the Beckmann microfacet lobe; see mcwarp/microfacet.h.
 * Compiled once per precision; no include guard on purpose.
 *
 * The anisotropic Beckmann distribution of normals, per unit solid angle of m,
 *     D(m) = exp(-q) / (pi ax ay mz^4),   q = ((mx/ax)^2 + (my/ay)^2) / mz^2 = tan^2-like,
 * is the slope density P22(p) = exp(-(px^2/ax^2 + py^2/ay^2)) / (pi ax ay) of the slopes
 * p = -(mx, my)/mz, divided by mz^4.  Everything is written in slopes: q comes from mx and
 * my (never from 1 - mz^2), so a lobe of alpha = 1e-4 keeps its width in float32 where
 * mz rounds to 1.  Smith's Lambda of a direction w depends on
 *     a = |wz| / sigma,  sigma = sqrt(ax^2 wx^2 + ay^2 wy^2)   (a = 1 / (alpha_w tan theta)),
 *     Lambda = (exp(-a^2) / (a sqrt(pi)) - erfc(a)) / 2
 * (Walter et al. 2007, eq. 27; Heitz 2014, JCGT 3(2), eq. 83 and Sec. 5.3 for the
 * anisotropic alpha_w).  Visible normals (Heitz & d'Eon 2014) are sampled in the
 * configuration stretched to alpha = 1, where the view is wi' = (ax wx, ay wy, wz) and,
 * in a frame turned so that wi' has azimuth 0, the slopes (x, y) have the density
 *     G1(wi) (1 - x tan theta') exp(-x^2 - y^2) / pi   on x < a = cot theta' = wz / sigma:
 * y is an independent normal of variance 1/2, and x has the closed-form cdf
 *     C(x) = F(x) / F(a),   F(x) = wz erfc(-x) + sigma exp(-x^2) / sqrt(pi),
 * which is inverted by a safeguarded Newton iteration.  The back-rotated, unstretched
 * slopes give m.  Parameters: alpha (each in [1e-4, 1e4], validated by the batch API),
 * wi unit (a view below the surface is taken as -wi, mcw_microfacet_upper_view).
 */

#define MCW__BK_SQRT_PI MCW_R(1.77245385090551602729816748334)
#define MCW__BK_INV_SQRT_PI MCW_R(0.564189583547756286948079451561)
#define MCW__BK_SQRT_HALF MCW_R(0.707106781186547524400844362105)
/* The smallest u the visible-normal sampler uses (u = 0 and below are clamped to it),
 * the same in both precisions (so u = 0 gives the same sample in both): it bounds the
 * unit-roughness slopes (|x|, |y| <= 5.6, x^2 + y^2 <= 62) so that D(m), and the visible
 * pdf even at wi.m = eps, stay normal numbers at every sample in float32 (e^-62 =
 * 1.2e-27).  The mass it clamps, 2 * 2^-44 = 1.1e-13, is far below any test's resolution. */
#define MCW__BK_U_MIN MCW_R(5.684341886080802e-14 /* 2^-44 */)
#if MCW_PREC == 32
#define MCW__BK_CF_TERMS 24
#else
#define MCW__BK_CF_TERMS 64
#endif
/* The bracket of the slope x of the visible-normal sampler: C(-30) and 1 - C(30)
 * underflow to 0 in both precisions, far below the clamped u. */
/* The erfc of Lambda and G1: float32 has mcwarp's vectorisable one (impl/vmath.inl,
 * 0.501 ulp), float64 libm's.  The visible-normal functions (not vectorised: a Newton
 * iteration) keep libm's erfc in both precisions (MCW_ERFC), so their samples are those
 * the accuracy table measured. */
#if MCW_PREC == 32
#define MCW__BK_ERFC mcw_erfc_f32
#else
#define MCW__BK_ERFC erfc
#endif
/* Lambda and G1 evaluate both of their forms and select (branch-free) in float32, where
 * the batch loops then vectorise; float64, whose libm erfc keeps the loops scalar, keeps
 * the branches, which skip the form not needed (measured, branch-free f64 G1: 293 against
 * 142 ns).  The same formulas either way. */
#define MCW__BK_BRANCH_FREE (MCW_PREC == 32)
#define MCW__BK_X_LIMIT MCW_R(30.0)
#define MCW__BK_MAX_ITER 32

/* sqrt(x^2 + y^2) without overflow or underflow of the squares. */
static inline MCW_T MCW_FN(mcw__beckmann_hypot)(MCW_T x, MCW_T y) {
    MCW_T ax = MCW_FABS(x), ay = MCW_FABS(y), m = ax > ay ? ax : ay;
    MCW_T d = m > 0 ? m : MCW_R(1.0); /* both evaluated, one selected: no branch */
    MCW_T rx = ax / d, ry = ay / d, h = m * MCW_SQRT(rx * rx + ry * ry);
    return m > 0 ? h : (m == m ? MCW_R(0.0) : m);
}

/* sigma = sqrt(ax^2 wx^2 + ay^2 wy^2): the direction's distance from the pole in the
 * configuration stretched to alpha = 1 (times |wi'|). */
static inline MCW_T MCW_FN(mcw__beckmann_sigma)(MCW_VEC3 w, MCW_VEC2 alpha) {
    return MCW_FN(mcw__beckmann_hypot)(alpha.x * w.x, alpha.y * w.y);
}

/* Lambda as a function of a = cot(theta) / alpha_w >= 0.  For a < 2 the closed form
 * (exp(-a^2) / (a sqrt(pi)) - erfc(a)) / 2 (it cancels by a factor up to ~20 there); for
 * a >= 2, where the cancellation grows as 4 a^2, the continued fraction of erfc (Abramowitz
 * & Stegun 7.1.14): sqrt(pi) e^(a^2) erfc(a) = 1 / (a + K), K = (1/2)/(a + 1/(a + (3/2)/(a
 * + ...))), so Lambda = exp(-a^2) K / (2 sqrt(pi) a (a + K)), no cancellation (24 / 64
 * terms, evaluated bottom-up: truncation 1.1e-9 / 4.2e-17 relative at a = 2, less beyond).
 * a = +inf gives 0; a is taken >= 2^-63 / 2^-511 (MCW_SQRT_MIN), so the horizon gives a
 * large finite value. */
static inline MCW_T MCW_FN(mcw__beckmann_lambda_a)(MCW_T a) {
    MCW_T e, k, closed, cf;
    int i;
    a = a > MCW_SQRT_MIN ? a : MCW_SQRT_MIN;
    e = MCW_EXP(-a * a);
#if !MCW__BK_BRANCH_FREE
    if (a < 2) return MCW_R(0.5) * (e / (a * MCW__BK_SQRT_PI) - MCW__BK_ERFC(a));
    if (!(a < (MCW_T)INFINITY)) return MCW_R(0.0);
#endif
    k = MCW_R(0.0);
#if MCW__BK_BRANCH_FREE && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8
#pragma GCC unroll 32
#endif
    for (i = MCW__BK_CF_TERMS; i >= 1; --i) k = (MCW_R(0.5) * (MCW_T)i) / (a + k);
    cf = e * k / (MCW_R(2.0) * MCW__BK_SQRT_PI * a * (a + k));
#if MCW__BK_BRANCH_FREE
    /* float32: both forms are evaluated and one selected, the fraction's loop unrolled
     * (no branch: the batch loops vectorise) */
    closed = MCW_R(0.5) * (e / (a * MCW__BK_SQRT_PI) - MCW__BK_ERFC(a));
    return a < 2 ? closed : (a < (MCW_T)INFINITY ? cf : MCW_R(0.0));
#else
    (void)closed;
    return cf;
#endif
}

/* 1 / (cos(theta) (1 + Lambda)) of a direction with |wz| = cos(theta) and sigma: the
 * factor G1(wi) / wi.z of the visible-normal density, in the form
 *     2 sqrt(pi) / (wz sqrt(pi) erfc(-a) + sigma exp(-a^2)),  a = wz / sigma,
 * a sum of non-negative terms: finite and > 0 at grazing incidence (wz = 0: 2 sqrt(pi) /
 * sigma) and 1 at normal incidence (sigma = 0). */
static inline MCW_T MCW_FN(mcw__beckmann_g1_over_cos)(MCW_T wz, MCW_T sigma) {
    MCW_T a = sigma > 0 ? wz / sigma : (MCW_T)INFINITY;
    MCW_T tail = sigma > 0 ? sigma * MCW_EXP(-a * a) : MCW_R(0.0);
    return MCW_R(2.0) * MCW__BK_SQRT_PI / (wz * MCW__BK_SQRT_PI * MCW_ERFC(-a) + tail);
}

/* D(m) for m.z > 0 (q from the slopes, 0 where exp(-q) underflows); 0 for m.z <= 0. */
static inline MCW_T MCW_FN(mcw__beckmann_d)(MCW_VEC3 m, MCW_VEC2 alpha) {
    MCW_T sx, sy, e, z2;
    if (!(m.z > 0)) return MCW_R(0.0);
    sx = m.x / alpha.x / m.z;
    sy = m.y / alpha.y / m.z;
    e = MCW_EXP(-(sx * sx + sy * sy));
    z2 = m.z * m.z;
    return e > 0 ? e / (MCW_PI * alpha.x * alpha.y * z2 * z2) : MCW_R(0.0);
}

/* The unit normal with slopes (px, py): (-px, -py, 1) / sqrt(1 + px^2 + py^2). */
static inline MCW_VEC3 MCW_FN(mcw__beckmann_normal)(MCW_T px, MCW_T py) {
    MCW_T n = MCW_SQRT(1 + px * px + py * py);
    return MCW_FN(mcw_make_vec3)(-px / n, -py / n, 1 / n);
}

/** Beckmann normal distribution D(m), per unit solid angle of m, for a unit normal m:
 *  D(m) = exp(-((mx/ax)^2 + (my/ay)^2) / mz^2) / (pi ax ay mz^4) for m.z > 0, else 0
 *  (underflows to 0 near the horizon).  Slopes from mx, my: no 1 - mz^2, so alpha = 1e-4
 *  keeps its lobe in float32.  Beckmann & Spizzichino 1963; Walter et al., "Microfacet
 *  Models for Refraction through Rough Surfaces", EGSR 2007, eq. 25; anisotropic:
 *  Heitz, "Understanding the Masking-Shadowing Function", JCGT 3(2) 2014, eq. 82.
 *  alpha in [1e-4, 1e4] (batch API: status; scalar API: any alpha > 0 evaluates). */
static inline MCW_T MCW_FN(mcw_beckmann_d)(MCW_VEC3 m, MCW_VEC2 alpha) {
    return MCW_FN(mcw__beckmann_d)(m, alpha);
}

/** Smith's Lambda of the Beckmann distribution for a unit direction w (dimensionless):
 *  (exp(-a^2)/(a sqrt(pi)) - erfc(a)) / 2, a = |w.z| / sqrt(ax^2 wx^2 + ay^2 wy^2)
 *  (Walter et al. 2007, eq. 27; anisotropic: Heitz 2014, JCGT 3(2), eq. 83, Sec. 5.3).
 *  Symmetric in the sign of w.z (as PBRT's Lambda); 0 at the pole; at the horizon, where
 *  it tends to +inf, it is the finite value at a = 2^-63 / 2^-511 (2.6e18 / 1.9e153).
 *  Measured relative error (at the rounded w, against mpmath): <= 6 ulps for a < 1,
 *  <= 25 ulps for 1 <= a < 2 where the closed form cancels (there Lambda < 0.06, so G1
 *  and G2 keep full precision), and for a >= 2 (continued fraction) a few ulps plus the
 *  conditioning of exp(-a^2), 2 a^2 ulps of a's own rounding. */
static inline MCW_T MCW_FN(mcw_beckmann_lambda)(MCW_VEC3 w, MCW_VEC2 alpha) {
    MCW_T sigma = MCW_FN(mcw__beckmann_sigma)(w, alpha);
    MCW_T a = sigma > 0 ? MCW_FABS(w.z) / sigma : (MCW_T)INFINITY;
    return MCW_FN(mcw__beckmann_lambda_a)(a);
}

/** Smith's masking function G1(w) = 1 / (1 + Lambda(w)) of the Beckmann distribution for
 *  a unit direction w, in [0, 1] (Walter et al. 2007, eq. 27 and Heitz 2014, eq. 43).
 *  For a < 1 in the form 2 a sqrt(pi) / (a sqrt(pi) erfc(-a) + exp(-a^2)), which is 0
 *  exactly at the horizon and has no cancellation.  Symmetric in the sign of w.z (the
 *  caller applies the hemisphere test chi+(w.m), as PBRT does). */
static inline MCW_T MCW_FN(mcw_beckmann_g1)(MCW_VEC3 w, MCW_VEC2 alpha) {
    MCW_T sigma = MCW_FN(mcw__beckmann_sigma)(w, alpha), wz = MCW_FABS(w.z);
    MCW_T a = wz / (sigma > 0 ? sigma : MCW_R(1.0)); /* used where sigma > 0 */
    MCW_T hi, lo, g;
#if !MCW__BK_BRANCH_FREE
    if (!(sigma > 0)) return wz == wz ? MCW_R(1.0) : wz;
    if (a >= 1) return 1 / (1 + MCW_FN(mcw__beckmann_lambda_a)(a));
#endif
    lo = MCW_R(2.0) * a * MCW__BK_SQRT_PI / (a * MCW__BK_SQRT_PI * MCW__BK_ERFC(-a) + MCW_EXP(-a * a));
#if MCW__BK_BRANCH_FREE
    /* float32: both forms are evaluated and one selected (no branch, see
     * mcw__beckmann_lambda_a) */
    hi = 1 / (1 + MCW_FN(mcw__beckmann_lambda_a)(a));
    g = a >= 1 ? hi : lo;
    return sigma > 0 ? g : (wz == wz ? MCW_R(1.0) : wz);
#else
    (void)hi;
    (void)g;
    return lo;
#endif
}

/* Lambda(wi) as a call that GCC and Clang do not inline but know to be const, so that a
 * loop with an invariant wi (the batch G2) evaluates it once, before the loop (inlined,
 * its selects on invariant values stay in the loop and keep it scalar; see
 * mcw__exp_neg_call in impl/profile.inl). */
MCW__CONST_FN MCW_T MCW_FN(mcw__beckmann_lambda_call)(MCW_T wx, MCW_T wy, MCW_T wz, MCW_T ax, MCW_T ay) {
    return MCW_FN(mcw_beckmann_lambda)(MCW_FN(mcw_make_vec3)(wx, wy, wz), MCW_FN(mcw_make_vec2)(ax, ay));
}

/** Height-correlated Smith masking-shadowing G2(wo, wi) = 1 / (1 + Lambda(wo) + Lambda(wi))
 *  of the Beckmann distribution (Heitz 2014, JCGT 3(2), eq. 99), in [0, 1], for unit wo
 *  and wi; symmetric in the signs of wo.z and wi.z (the caller applies the hemisphere
 *  tests).  A sum of non-negative terms; about 1e-19 / 1e-153 when either is exactly
 *  grazing (see mcw_beckmann_lambda). */
static inline MCW_T MCW_FN(mcw_beckmann_g2)(MCW_VEC3 wo, MCW_VEC2 alpha, MCW_VEC3 wi) {
    return 1 / (1 + MCW_FN(mcw_beckmann_lambda)(wo, alpha) +
                MCW_FN(mcw__beckmann_lambda_call)(wi.x, wi.y, wi.z, alpha.x, alpha.y));
}

/* ------------------------------------------------------------------ full distribution */

/** Normal m from the Beckmann distribution, density D(m) cos(theta_m) per unit solid angle
 *  (see mcw_square_to_beckmann_pdf): the slopes p = (ax rho cos phi, ay rho sin phi) with
 *  rho^2 = -log(1 - u.x), phi = 2 pi u.y (polar map: no centre singularity at u = (0.5,
 *  0.5)), m = (px, py, 1) / sqrt(1 + |p|^2).  Walter et al. 2007, eqs. 28-29, in slopes
 *  (anisotropic: Heitz 2014, JCGT 3(2)).  u in [0, 1]^2, u.x clamped to [0, 1 - ulp]:
 *  every sample has finite slopes, so m.z > 0 and a finite pdf > 0.  alpha in [1e-4, 1e4]
 *  (alpha <= 0 or NaN gives NaN). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_beckmann)(MCW_VEC2 u, MCW_VEC2 alpha) {
    MCW_T rho = MCW_SQRT(-MCW_LOG1P(-MCW_FN(mcw__clamp_open)(u.x))), sn, cs, px, py, n;
    /* an invalid alpha is replaced by NaN (an invariant select of the argument, not of the
     * result: the batch loop vectorises), which every component then carries */
    int ok = alpha.x > 0 && alpha.y > 0;
    MCW_T ax = ok ? alpha.x : MCW_NAN, ay = ok ? alpha.y : MCW_NAN;
    MCW_FN(mcw_sincos_turns)(MCW_FN(mcw__clamp01)(u.y), &sn, &cs);
    px = ax * rho * cs;
    py = ay * rho * sn;
    n = MCW_SQRT(1 + px * px + py * py);
    return MCW_FN(mcw_make_vec3)(px / n, py / n, 1 / n);
}

/** Density of mcw_square_to_beckmann per unit solid angle: D(m) cos(theta_m) =
 *  exp(-q) / (pi ax ay mz^3) for m.z > 0, else 0 (q from the slopes, see mcw_beckmann_d). */
static inline MCW_T MCW_FN(mcw_square_to_beckmann_pdf)(MCW_VEC3 m, MCW_VEC2 alpha) {
    /* times an invariant 1 or NaN (p * 1 is p, also -0): the batch loop vectorises */
    MCW_T ok = alpha.x > 0 && alpha.y > 0 ? MCW_R(1.0) : MCW_NAN;
    return MCW_FN(mcw__unit_pdf)(m, MCW_FN(mcw__beckmann_d)(m, alpha) * m.z * ok);
}

/** Inverse of mcw_square_to_beckmann, in [0, 1 - ulp]^2: u.x = -expm1(-rho^2) with
 *  rho^2 = (mx/(ax mz))^2 + (my/(ay mz))^2, u.y the azimuth of the stretched slopes (seam
 *  at phi = 0).  Normals on or below the horizon map to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_beckmann_to_square)(MCW_VEC3 m, MCW_VEC2 alpha) {
    MCW_T sx = m.x / alpha.x, sy = m.y / alpha.y, ux = MCW_ONE_MINUS_EPS;
    MCW_T ok = alpha.x > 0 && alpha.y > 0 ? MCW_R(1.0) : MCW_NAN; /* invariant, see above */
    if (m.z > 0) {
        MCW_T px = sx / m.z, py = sy / m.z;
        ux = MCW_FN(mcw__clamp_open)(-MCW_EXPM1(-(px * px + py * py)));
    }
    ux = ux * ok;
    return MCW_FN(mcw__unit_inv)(m, MCW_FN(mcw_make_vec2)(ux, MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(sy, sx))));
}

/* ------------------------------------------------------------------ visible normals */

/* The view as the visible-normal sampler uses it: wz = wi.z >= 0 and sigma (see the top
 * of this file), the azimuth (c, s) of the stretched view (c = 1, s = 0 at normal
 * incidence, where it is undefined: the tangent's fallback), a = wz / sigma (+inf at
 * normal incidence), e^(-a^2), and F(a) = wz erfc(-a) + sigma e^(-a^2) / sqrt(pi), the
 * normaliser of the slope cdf (F(a) = 2 wz (1 + Lambda)). */
typedef struct MCW_FN(mcw__beckmann_view) {
    MCW_T wz, sigma, c, s, a, ea, norm;
} MCW_FN(mcw__beckmann_view);

static inline MCW_FN(mcw__beckmann_view) MCW_FN(mcw__beckmann_view_of)(MCW_VEC3 wi, MCW_VEC2 alpha) {
    MCW_FN(mcw__beckmann_view) v;
    MCW_VEC3 w = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T sx = alpha.x * w.x, sy = alpha.y * w.y;
    v.wz = w.z;
    v.sigma = MCW_FN(mcw__beckmann_hypot)(sx, sy);
    if (v.sigma > 0) {
        v.c = sx / v.sigma;
        v.s = sy / v.sigma;
        v.a = v.wz / v.sigma;
        v.ea = MCW_EXP(-v.a * v.a);
    } else {
        v.c = MCW_R(1.0);
        v.s = MCW_R(0.0);
        v.a = (MCW_T)INFINITY;
        v.ea = MCW_R(0.0);
    }
    v.norm = v.wz * MCW_ERFC(-v.a) + v.sigma * MCW__BK_INV_SQRT_PI * v.ea;
    return v;
}

/* F(a) - F(x) = 2 sigma / sqrt(pi) * J, J = integral_x^a (a - t) e^(-t^2) dt >= 0, the
 * unnormalised upper tail of the slope cdf.  Near the top (d = a - x small) the
 * difference form cancels (the density vanishes at x = a), so there
 * J = e^(-a^2) d^2 sum_k H_k(a) d^k / (k! (k + 2)) (the Taylor series of e^(-(a - s)^2)
 * in s, Hermite polynomials by their recurrence), used for d <= 1 and d (2a + d) <= 4
 * (40 terms: truncation below 4e-21 relative, checked against mpmath); elsewhere
 * wz (erfc(x) - erfc(a)) - sigma (e^(-x^2) - e^(-a^2)) / sqrt(pi). */
static inline MCW_T MCW_FN(mcw__beckmann_upper)(MCW_T x, MCW_T ex, const MCW_FN(mcw__beckmann_view) *v) {
    MCW_T d = v->a - x;
    if (v->sigma > 0 && d <= 1 && d * (2 * v->a + d) <= 4) {
        MCW_T c0 = MCW_R(1.0), c1 = 2 * v->a * d, c2, sum = MCW_R(0.5) + c1 / 3;
        int k;
        for (k = 1; k < 40; ++k) {
            c2 = (2 * v->a * d * c1 - 2 * d * d * c0) / (MCW_T)(k + 1);
            sum += c2 / (MCW_T)(k + 3);
            c0 = c1;
            c1 = c2;
        }
        return 2 * v->sigma * MCW__BK_INV_SQRT_PI * v->ea * d * d * sum;
    }
    return v->wz * (MCW_ERFC(x) - MCW_ERFC(v->a)) - v->sigma * MCW__BK_INV_SQRT_PI * (ex - v->ea);
}

/* The slope x (in the stretched, turned frame) with C(x) = u, u in [U_MIN, 1 - ulp]: a
 * Newton iteration on log C(x) = log u (u <= 1/2) or on log(1 - C(x)) = log(1 - u)
 * (u > 1/2; 1 - u exact, the tail from mcw__beckmann_upper), so both tails are solved to
 * relative precision; the logarithms make the tails nearly linear (Newton converges from
 * either side).  Safeguarded by a bracket [-30, min(a, 30)] that shrinks at every step; a
 * step leaving it goes half-way to the bracket's end instead.  Start: the exact solution
 * at normal incidence, ndtri(u) / sqrt(2), for a >= 0.7; the exact one at grazing
 * incidence shifted by a, a - sqrt(-log u), below; near the top (u > 1/2) not below
 * a - sqrt((1 - u) F(a) sqrt(pi) / (sigma e^(-a^2))), from the leading term of the
 * series.  Measured on a float64 transcription of this loop (20000 random u.x and
 * incidences): 5.9 iterations on average, at most 21 (of 32 allowed), the root to < 1 ulp
 * of the exact one (mpmath). */
static inline MCW_T MCW_FN(mcw__beckmann_slope_x)(MCW_T u, const MCW_FN(mcw__beckmann_view) *v) {
    int upper = u > MCW_R(0.5), it;
    MCW_T lo = -MCW__BK_X_LIMIT, hi = v->a < MCW__BK_X_LIMIT ? v->a : MCW__BK_X_LIMIT;
    MCW_T target = (upper ? 1 - u : u) * v->norm, x;
    if (v->a >= MCW_R(0.7)) {
        x = MCW_FN(mcw__ppnd16)(u) * MCW__BK_SQRT_HALF;
    } else {
        x = v->a - MCW_SQRT(-(upper ? MCW_LOG1P(-(1 - u)) : MCW_LOG(u)));
    }
    if (upper && v->sigma > 0 && v->ea > 0 && x > v->a - 1) {
        MCW_T d0 = MCW_SQRT(target * MCW__BK_SQRT_PI / (v->sigma * v->ea));
        x = x < v->a && x > v->a - d0 ? x : v->a - d0;
    }
    if (!(x < hi)) x = hi - MCW_R(0.5) * (hi - lo < 1 ? hi - lo : MCW_R(1.0));
    if (!(x > lo)) x = lo + MCW_R(0.5);
    for (it = 0; it < MCW__BK_MAX_ITER; ++it) {
        MCW_T ex = MCW_EXP(-x * x), val, dval, g, xn;
        MCW_T dens = 2 * MCW__BK_INV_SQRT_PI * ex * (v->wz - v->sigma * x);
        if (upper) {
            val = MCW_FN(mcw__beckmann_upper)(x, ex, v);
            dval = -dens;
        } else {
            val = v->wz * MCW_ERFC(-x) + v->sigma * MCW__BK_INV_SQRT_PI * ex;
            dval = dens;
        }
        g = val > 0 ? MCW_LOG(val / target) : -(MCW_T)INFINITY;
        if (g == 0) return x;
        /* val grows with x below, shrinks above: g > 0 means x is past the root below,
         * short of it above */
        if ((g > 0) != upper) hi = x;
        else lo = x;
        xn = (val > 0 && dval != 0) ? x - g * val / dval : MCW_NAN;
        if (!(xn > lo && xn < hi)) {
            MCW_T end = xn >= hi ? hi : lo;
            xn = xn == xn ? MCW_R(0.5) * (x + end) : MCW_R(0.5) * (lo + hi);
        }
        if (!(MCW_FABS(xn - x) > 2 * MCW_EPS * MCW_FABS(x)) || !(xn > lo && xn < hi)) return xn;
        x = xn;
    }
    return x;
}

/* The visible-normal cdf of the slope x, C(x) = F(x) / F(a), in [0, 1 - ulp]; 1 - ulp at
 * and beyond the top x >= a. */
static inline MCW_T MCW_FN(mcw__beckmann_slope_cdf)(MCW_T x, const MCW_FN(mcw__beckmann_view) *v) {
    MCW_T f;
    if (!(x < v->a)) return x == x ? MCW_ONE_MINUS_EPS : x;
    if (x > 0) {
        MCW_T upper = MCW_FN(mcw__beckmann_upper)(x, MCW_EXP(-x * x), v);
        return MCW_FN(mcw__clamp_open)(1 - upper / v->norm);
    }
    f = v->wz * MCW_ERFC(-x) + v->sigma * MCW__BK_INV_SQRT_PI * MCW_EXP(-x * x);
    return MCW_FN(mcw__clamp_open)(f / v->norm);
}

/* u clamped to [U_MIN, 1 - ulp] (NaN passes). */
static inline MCW_T MCW_FN(mcw__beckmann_u)(MCW_T u) {
    return u < MCW__BK_U_MIN ? MCW__BK_U_MIN : (u > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : u);
}

/** Normal m visible from wi, from the Beckmann distribution of visible normals, density
 *  D_wi(m) = G1(wi) max(0, wi.m) D(m) / wi.z per unit solid angle (see
 *  mcw_square_to_beckmann_visible_pdf).  Heitz & d'Eon, "Importance Sampling
 *  Microfacet-Based BSDFs using the Distribution of Visible Normals", EGSR 2014 (the
 *  stretch to alpha = 1 and the slope sampling), with the slope x drawn by inverting its
 *  closed-form cdf numerically, as Jakob's "An Improved Visible Normal Sampling Routine
 *  for the Beckmann Distribution" (2014) does, here in x with a log-Newton iteration to
 *  full precision and an exact near-horizon series (see mcw__beckmann_slope_x); the slope
 *  y from the normal quantile of u.y (AS241, accurate in both tails).  u in [0, 1]^2,
 *  clamped to [2^-44, 1 - ulp] (both precisions), so the slopes are finite (m.z > 0) and
 *  the pdf at every sample a normal number > 0.  wi unit, any
 *  direction: wi.z < 0 is taken as -wi, grazing wi.z = 0 is valid, normal incidence uses
 *  the x axis as the tangent.  alpha in [1e-4, 1e4] (alpha <= 0 or NaN gives NaN). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_beckmann_visible)(MCW_VEC2 u, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_FN(mcw__beckmann_view) v = MCW_FN(mcw__beckmann_view_of)(wi, alpha);
    MCW_T x = MCW_FN(mcw__beckmann_slope_x)(MCW_FN(mcw__beckmann_u)(u.x), &v);
    MCW_T y = MCW_FN(mcw__ppnd16)(MCW_FN(mcw__beckmann_u)(u.y)) * MCW__BK_SQRT_HALF;
    MCW_T px = alpha.x * (v.c * x - v.s * y), py = alpha.y * (v.s * x + v.c * y);
    if (!(alpha.x > 0 && alpha.y > 0)) return MCW_FN(mcw_make_vec3)(MCW_NAN, MCW_NAN, MCW_NAN);
    return MCW_FN(mcw__beckmann_normal)(px, py);
}

/** Density of mcw_square_to_beckmann_visible per unit solid angle of m:
 *  D_wi(m) = G1(wi) max(0, wi.m) D(m) / wi.z (Heitz & d'Eon 2014, eq. 2), with
 *  G1(wi) / wi.z in its stable form (finite at grazing wi, see mcw__beckmann_g1_over_cos);
 *  wi.z < 0 is taken as -wi.  0 for m.z <= 0 or wi.m <= -8 ulp; where rounding leaves a
 *  sample at -8 ulp < wi.m < ulp (the horizon of the visible normals), wi.m is taken as
 *  one ulp (MCW_EPS), so every sample has pdf > 0 (a change of the density on a band of
 *  solid angle ~1e-7 / 1e-16, far below any test's resolution). */
static inline MCW_T MCW_FN(mcw_square_to_beckmann_visible_pdf)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_VEC3 w = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T c = MCW_FN(mcw_dot)(w, m), p;
    if (!(alpha.x > 0 && alpha.y > 0)) return MCW_NAN;
    if (!(c > -MCW_SUPPORT_SLACK)) return MCW_R(0.0);
    c = c > MCW_EPS ? c : MCW_EPS;
    p = MCW_FN(mcw__beckmann_d)(m, alpha);
    return MCW_FN(mcw__unit_pdf)(
        m, p > 0 ? MCW_FN(mcw__beckmann_g1_over_cos)(w.z, MCW_FN(mcw__beckmann_sigma)(w, alpha)) * c * p
                 : MCW_R(0.0));
}

/** Inverse of mcw_square_to_beckmann_visible, in [0, 1 - ulp]^2: the slopes of m, turned
 *  and stretched as the forward map does, through the cdfs: u.x = C(x) (closed form,
 *  erfc), u.y = erfc(-y) / 2.  Normals beyond the visible horizon (x >= a) map to
 *  u.x = 1 - ulp; m.z <= 0 is taken as 2^-63 / 2^-511. */
static inline MCW_VEC2 MCW_FN(mcw_beckmann_visible_to_square)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_FN(mcw__beckmann_view) v = MCW_FN(mcw__beckmann_view_of)(wi, alpha);
    MCW_T mz = m.z > MCW_SQRT_MIN ? m.z : MCW_SQRT_MIN;
    MCW_T tx = -m.x / alpha.x / mz, ty = -m.y / alpha.y / mz;
    MCW_T x = v.c * tx + v.s * ty, y = v.c * ty - v.s * tx;
    MCW_T u0 = MCW_FN(mcw__beckmann_slope_cdf)(x, &v);
    MCW_T u1 = MCW_FN(mcw__clamp_open)(MCW_R(0.5) * MCW_ERFC(-y));
    if (!(alpha.x > 0 && alpha.y > 0)) u0 = MCW_NAN;
    return MCW_FN(mcw__unit_inv)(m, MCW_FN(mcw_make_vec2)(u0, u1));
}

/** Density per unit solid angle of the reflected direction wo = 2 (wi.m) m - wi when m is
 *  drawn by mcw_square_to_beckmann_visible: D_wi(m) / (4 |wo.m|) with m = (wi + wo) /
 *  |wi + wo| (Heitz & d'Eon 2014, Sec. 4; Walter et al. 2007, eq. 14).  As wo.m = wi.m for
 *  the half vector, it is G1(wi) D(m) / (4 wi.z), evaluated in the stable form of
 *  G1(wi)/wi.z (finite at grazing wi).  wi.z < 0 is taken as -wi; wo may lie below the
 *  surface (a reflection through a steep facet).  0 when wi + wo = 0 or m.z <= 0. */
static inline MCW_T MCW_FN(mcw_beckmann_visible_reflect_pdf)(MCW_VEC3 wo, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_VEC3 w = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T hx = w.x + wo.x, hy = w.y + wo.y, hz = w.z + wo.z, n, d;
    MCW_VEC3 m;
    if (!(alpha.x > 0 && alpha.y > 0)) return MCW_NAN;
    n = MCW_SQRT(hx * hx + hy * hy + hz * hz);
    if (!(n > 0)) return n == n ? MCW_R(0.0) : n;
    m = MCW_FN(mcw_make_vec3)(hx / n, hy / n, hz / n);
    d = MCW_FN(mcw__beckmann_d)(m, alpha);
    return d > 0 ? MCW_R(0.25) * d * MCW_FN(mcw__beckmann_g1_over_cos)(w.z, MCW_FN(mcw__beckmann_sigma)(w, alpha))
                 : MCW_R(0.0);
}

#undef MCW__BK_SQRT_PI
#undef MCW__BK_INV_SQRT_PI
#undef MCW__BK_SQRT_HALF
#undef MCW__BK_U_MIN
#undef MCW__BK_CF_TERMS
#undef MCW__BK_X_LIMIT
#undef MCW__BK_ERFC
#undef MCW__BK_BRANCH_FREE
#undef MCW__BK_MAX_ITER
