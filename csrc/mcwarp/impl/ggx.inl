/* mcwarp/impl/ggx.inl -- the GGX (Trowbridge-Reitz) microfacet lobe and the Blinn-Phong
 * half-vector lobe; see mcwarp/microfacet.h.  Compiled once per precision; no include
 * guard on purpose.
 *
 * Anisotropic everywhere, by the stretch of Heitz 2014/2018: in the configuration
 * scaled by (1/alpha_x, 1/alpha_y) in the tangent plane the lobe is the isotropic one of
 * roughness 1 (the "hemisphere configuration"): a normal m of the lobe corresponds to the
 * stretched normal n ~ (m.x / alpha_x, m.y / alpha_y, m.z), a direction w to
 * w_std ~ (alpha_x w.x, alpha_y w.y, w.z).  Everything is computed from slopes and from
 * x, y components (never tan(theta) from a rounded z, never sin^2 from 1 - z^2), so
 * alpha = 1e-4 keeps its lobe width in float32.
 *
 * Visible normals (Dupuy & Benyoub 2023, spherical caps): in the hemisphere
 * configuration, with i the unit stretched view, a point c drawn uniformly on the
 * spherical cap z > -b of the unit sphere gives the stretched normal n = (c + i) / |c + i|
 * (c is then the mirror direction of i about n); b = i.z gives the distribution of
 * visible normals, b = k i.z with Eto & Tokuyoshi's k <= 1 the bounded one.  The cap is
 * written in stable forms (u.x the height on the cap, u.y the azimuth, as the other
 * lobes have them): with q = 1 - u.x,
 *     1 - z = u.x (1 + b),   1 + z = q (1 + b) + (1 - b),   h.z = z + i.z = q (1 + b) + (i.z - b),
 *     sin^2 = (1 - z)(1 + z),   1 - i.z = (i.x^2 + i.y^2) / (1 + i.z),
 * so no term cancels.  Near the cap's point c = -i (reachable only at u.x -> 1, where the
 * cap's rim passes through -i) the map blows up: every normal on the visibility horizon
 * (i.n = 0) is the image of c = -i, approached from the direction of h = c + i, so the
 * normal n = h / |h| is ill-conditioned there, by 1/|h| (a unit in the last place of u
 * turns it by ~eps / |h|; no float32 computation of it could agree with float64), and
 * i.n = |h| / 2 is small.  So when |h| < tau = 2^-10, h is nudged to tau i + h |h| / tau
 * (then i.n >= 1/2: the sample is safely visible, and well-conditioned; its mirror
 * direction moves along the great circle towards i and stays on the cap).  That affects
 * only u.x > 1 - tau / (1 + b) (h.z >= (1 - u.x)(1 + b)), a set of probability
 * < tau^2 / 4 = 2.4e-7, moves those samples by at most 2 tau in the hemisphere
 * configuration (where their density, ~ i.n, is low), and is part of the documented map:
 * the inverse does not undo it (it cannot: the nudged normals are also images of other
 * u), so round trips hold for u.x <= 1 - 2^-10 only.  tau is the same in both
 * precisions, so float32 and float64 agree there too.  (Outside the nudge the samples
 * keep pdf > 0 in float32 with tau down to ~1e-5: the pdfs' factor wi.m is formed by a
 * compensated dot product, mcw__ggx_dot2, from components that each hold their relative
 * precision.)
 */

/* ------------------------------------------------------------------ shared pieces */

/* Smith's Lambda of GGX from the projected roughness term P = ax^2 wx^2 + ay^2 wy^2 and
 * z = |w.z|: Lambda = (sqrt(1 + P/z^2) - 1) / 2 = P / (2 z (z + sqrt(z^2 + P))), which
 * does not cancel for small P.  z is taken as at least MCW_SQRT_MIN (the rim nudge), so
 * Lambda stays finite at the horizon. */
static inline MCW_T MCW_FN(mcw__ggx_lambda_pz)(MCW_T p, MCW_T z) {
    z = z > MCW_SQRT_MIN ? z : MCW_SQRT_MIN;
    return p / (2 * z * (z + MCW_SQRT(z * z + p)));
}

/* a.b by Ogita, Rump & Oishi's Dot2 (Accurate Sum and Dot Product, SISC 26(6) 2005,
 * Alg. 5.3): as if computed in twice the precision, then rounded; the visible pdfs'
 * factor wi.m cancels near the visibility boundary (wi.m ~ 1e-3 and below at the
 * samples with the cap point near -i), where the plain dot product loses eps / (wi.m). */
static inline MCW_T MCW_FN(mcw__ggx_dot2)(MCW_VEC3 a, MCW_VEC3 b) {
    MCW_T p, s, h, r, q;
    MCW_FN(mcw__two_prod)(a.x, b.x, &p, &s);
    MCW_FN(mcw__two_prod)(a.y, b.y, &h, &r);
    MCW_FN(mcw__two_sum)(p, h, &p, &q);
    s += q + r;
    MCW_FN(mcw__two_prod)(a.z, b.z, &h, &r);
    MCW_FN(mcw__two_sum)(p, h, &p, &q);
    s += q + r;
    return p + s;
}

/* P = ax^2 wx^2 + ay^2 wy^2 of a direction. */
static inline MCW_T MCW_FN(mcw__ggx_proj)(MCW_VEC3 w, MCW_VEC2 alpha) {
    MCW_T x = alpha.x * w.x, y = alpha.y * w.y;
    return x * x + y * y;
}

/* The view in the hemisphere configuration: i = (ax wx, ay wy, wz) / t with
 * t = |(ax wx, ay wy, wz)| (wi unit, wi.z >= 0), and 1 - i.z without cancellation. */
static inline MCW_VEC3 MCW_FN(mcw__ggx_stretch_view)(MCW_VEC3 wi, MCW_VEC2 alpha, MCW_T *t,
                                                     MCW_T *one_minus_iz) {
    MCW_T x = alpha.x * wi.x, y = alpha.y * wi.y, xy2 = x * x + y * y;
    MCW_T len = MCW_SQRT(xy2 + wi.z * wi.z);
    MCW_VEC3 i = MCW_FN(mcw_make_vec3)(x / len, y / len, wi.z / len);
    *t = len;
    *one_minus_iz = (i.x * i.x + i.y * i.y) / (1 + i.z);
    return i;
}

/* Eto & Tokuyoshi 2023, eq. 5 and 6: k = (1 - a^2) s^2 / (s^2 + a^2 wz^2) with
 * a = min(1, min(ax, ay)) and s = 1 + |wi.xy| (wi.z >= 0), and 1 - k =
 * a^2 (s^2 + wz^2) / (s^2 + a^2 wz^2) without cancellation. */
static inline MCW_T MCW_FN(mcw__ggx_bound_k)(MCW_VEC3 wi, MCW_VEC2 alpha, MCW_T *one_minus_k) {
    MCW_T a = alpha.x < alpha.y ? alpha.x : alpha.y;
    MCW_T s, a2, s2, den;
    a = a < 1 ? a : MCW_R(1.0);
    s = 1 + MCW_SQRT(wi.x * wi.x + wi.y * wi.y);
    a2 = a * a;
    s2 = s * s;
    den = s2 + a2 * wi.z * wi.z;
    *one_minus_k = a2 * (s2 + wi.z * wi.z) / den;
    return (1 - a2) * s2 / den;
}

/* The normal of a point of the spherical cap z > -b (the sample u), in the ellipsoid
 * configuration; see the file comment.  omb = 1 - b, gap = i.z - b >= 0, omiz = 1 - i.z.
 * h = c + i is formed in the frame of the view's azimuth e (i.xy = r e), where with
 * d = phi - phi_i - pi (from u.y - phi_i/(2 pi) - 1/2, reduced to a half turn):
 *     h.e = s cos(phi - phi_i) + r = (z - i.z) h.z / (r + s) + 2 s sin^2(d/2),
 *     z - i.z = (1 - i.z) - u.x (1 + b),
 *     h.e_perp = -s sin(d),   h.z = q (1 + b) + gap,
 * using r^2 - s^2 = z^2 - i.z^2: near c = -i every term is small by itself, so h keeps
 * its relative accuracy (c + i summed directly would lose eps / |h|). */
static inline MCW_VEC3 MCW_FN(mcw__ggx_cap_normal)(MCW_VEC2 u, MCW_VEC2 alpha, MCW_VEC3 i,
                                                   MCW_T b, MCW_T omb, MCW_T gap, MCW_T omiz) {
    MCW_T uy = MCW_FN(mcw__clamp_open)(u.x), q = 1 - uy, opb = 1 + b;
    MCW_T s2 = uy * opb * (q * opb + omb);
    MCW_T s = MCW_SQRT(s2 > 0 ? s2 : MCW_R(0.0));
    MCW_T r = MCW_SQRT(i.x * i.x + i.y * i.y);
    MCW_T ex = r > 0 ? i.x / r : MCW_R(1.0), ey = r > 0 ? i.y / r : MCW_R(0.0);
    MCW_T ai = r > 0 ? MCW_ATAN2(i.y, i.x) * MCW_INV_2PI : MCW_R(0.0);
    MCW_T w = MCW_FN(mcw__clamp01)(u.y) - (ai + MCW_R(0.5));
    MCW_T tau = MCW_R(0.0009765625 /* 2^-10 */), h2, g, sn, cs, hp, hq, hx, hy, hz, mx, my, len;
    w = w > MCW_R(0.5) ? w - 1 : (w < MCW_R(-0.5) ? w + 1 : w);
    MCW_FN(mcw_sincos_turns)(MCW_R(0.5) * w, &sn, &cs); /* sin, cos of d/2 */
    hz = q * opb + gap;
    hp = (r + s > 0 ? (omiz - uy * opb) * hz / (r + s) : MCW_R(0.0)) + 2 * s * sn * sn;
    hq = -2 * s * sn * cs;
    hx = hp * ex - hq * ey;
    hy = hp * ey + hq * ex;
    h2 = hx * hx + hy * hy + hz * hz;
    if (h2 < tau * tau) { /* c ~ -i: h -> tau i + h |h| / tau */
        g = MCW_SQRT(h2) / tau;
        hx = tau * i.x + g * hx;
        hy = tau * i.y + g * hy;
        hz = tau * i.z + g * hz;
    }
    mx = alpha.x * hx;
    my = alpha.y * hy;
    len = MCW_SQRT(mx * mx + my * my + hz * hz);
    hz = hz / len;
    return MCW_FN(mcw_make_vec3)(mx / len, my / len, hz > 0 ? hz : MCW_SQRT_MIN);
}

/* The stretched unit normal n of m, and the mirror direction c = 2 (i.n) n - i of the
 * stretched view about it (the cap point the samplers would have drawn); returns i.n. */
static inline MCW_T MCW_FN(mcw__ggx_cap_point)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 i,
                                               MCW_VEC3 *c, MCW_T *nz) {
    MCW_T x = m.x / alpha.x, y = m.y / alpha.y, len = MCW_SQRT(x * x + y * y + m.z * m.z);
    MCW_VEC3 n = MCW_FN(mcw_make_vec3)(MCW_FN(mcw__div_ieee)(x, len), MCW_FN(mcw__div_ieee)(y, len),
                                       MCW_FN(mcw__div_ieee)(m.z, len)); /* len = 0 for m = 0 */
    MCW_T in = MCW_FN(mcw_dot)(i, n);
    *c = MCW_FN(mcw_make_vec3)(2 * in * n.x - i.x, 2 * in * n.y - i.y, 2 * in * n.z - i.z);
    *nz = n.z;
    return in;
}

/* Inverse of the cap sampler: u from the cap point c of m. */
static inline MCW_VEC2 MCW_FN(mcw__ggx_cap_to_square)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 i,
                                                      MCW_T b) {
    MCW_VEC3 c;
    MCW_T nz, omz;
    (void)MCW_FN(mcw__ggx_cap_point)(m, alpha, i, &c, &nz);
    omz = c.z > 0 ? (c.x * c.x + c.y * c.y) / (1 + c.z) : 1 - c.z;
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(omz / (1 + b)),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(c.y, c.x)));
}

/* ------------------------------------------------------------------ D, Lambda, G */

/** GGX (Trowbridge-Reitz) normal distribution D(m), per unit solid angle of m, for a unit
 *  normal m; 0 for m.z <= 0.  D(m) = 1 / (pi ax ay (mx^2/ax^2 + my^2/ay^2 + mz^2)^2), which
 *  needs no tan(theta) and holds at the pole and at the horizon.  Walter et al.,
 *  Microfacet Models for Refraction through Rough Surfaces, EGSR 2007, eq. 33 (anisotropic
 *  form: Heitz, Understanding the Masking-Shadowing Function, JCGT 3(2) 2014, eq. 85).
 *  alpha in [1e-4, 1e4] (the batch API refuses others). */
static inline MCW_T MCW_FN(mcw_ggx_d)(MCW_VEC3 m, MCW_VEC2 alpha) {
    MCW_T sx = m.x / alpha.x, sy = m.y / alpha.y, s;
    if (!(m.z > 0)) return MCW_R(0.0);
    s = sx * sx + sy * sy + m.z * m.z;
    return MCW_R(1.0) / (MCW_PI * alpha.x * alpha.y * s * s);
}

/** Smith's Lambda(w) of GGX (dimensionless), for a direction w (this scalar form: any
 *  length > 0; the batch kernel and Python refuse non-unit w, as for every direction):
 *  Lambda = (sqrt(1 + (ax^2 wx^2 + ay^2 wy^2) / wz^2) - 1) / 2, Heitz, Understanding the
 *  Masking-Shadowing Function in Microfacet-Based BRDFs, JCGT 3(2) 2014, eq. 86, in the
 *  form P / (2 z (z + sqrt(z^2 + P))) that does not cancel; symmetric in w.z (as PBRT-v4's
 *  Lambda of tan^2(theta)); |w.z| is taken as at least 2^-63 (float32) / 2^-511 (float64),
 *  so Lambda is finite (huge) at the horizon.  alpha in [1e-4, 1e4]. */
static inline MCW_T MCW_FN(mcw_ggx_lambda)(MCW_VEC3 w, MCW_VEC2 alpha) {
    MCW_T n = MCW_SQRT(w.x * w.x + w.y * w.y + w.z * w.z);
    MCW_VEC3 v = MCW_FN(mcw_make_vec3)(MCW_FN(mcw__div_ieee)(w.x, n), MCW_FN(mcw__div_ieee)(w.y, n),
                                       MCW_FN(mcw__div_ieee)(w.z, n)); /* n = 0 for w = 0 */
    return MCW_FN(mcw__ggx_lambda_pz)(MCW_FN(mcw__ggx_proj)(v, alpha), MCW_FABS(v.z));
}

/** Smith's masking function G1(w) = 1 / (1 + Lambda(w)) of GGX, for a direction w (this
 *  scalar form: any length > 0; the batch kernel and Python refuse non-unit w), in [0, 1]: 2 |wz| / (|wz| + sqrt(wz^2 + ax^2 wx^2 + ay^2 wy^2)) (w unit),
 *  which is 0 at the horizon without a 0/0.  Heitz 2014 (JCGT 3(2)), eq. 43 and 86;
 *  symmetric in w.z.  alpha in [1e-4, 1e4]. */
static inline MCW_T MCW_FN(mcw_ggx_g1)(MCW_VEC3 w, MCW_VEC2 alpha) {
    MCW_T n = MCW_SQRT(w.x * w.x + w.y * w.y + w.z * w.z);
    MCW_VEC3 v = MCW_FN(mcw_make_vec3)(MCW_FN(mcw__div_ieee)(w.x, n), MCW_FN(mcw__div_ieee)(w.y, n),
                                       MCW_FN(mcw__div_ieee)(w.z, n)); /* n = 0 for w = 0 */
    MCW_T z = MCW_FABS(v.z);
    return 2 * z / (z + MCW_SQRT(z * z + MCW_FN(mcw__ggx_proj)(v, alpha)));
}

/** Height-correlated Smith masking-shadowing G2(wo, wi) = 1 / (1 + Lambda(wo) +
 *  Lambda(wi)) of GGX, in [0, 1] (Heitz 2014, JCGT 3(2), eq. 99); wo and wi directions
 *  (any length > 0; the batch API normalises wi), Lambda as mcw_ggx_lambda (symmetric in
 *  z, finite at the horizon, where G2 is ~0).  alpha in [1e-4, 1e4]. */
static inline MCW_T MCW_FN(mcw_ggx_g2)(MCW_VEC3 wo, MCW_VEC2 alpha, MCW_VEC3 wi) {
    return 1 / (1 + MCW_FN(mcw_ggx_lambda)(wo, alpha) + MCW_FN(mcw_ggx_lambda)(wi, alpha));
}

/* 1 / (wz (1 + Lambda(wi))) * wz = 2 / (wz + t): the normaliser of the visible normals
 * (G1(wi) / wi.z without the 0/0 at grazing), for wi unit with wz >= 0. */
static inline MCW_T MCW_FN(mcw__ggx_vis_norm)(MCW_VEC3 wi, MCW_VEC2 alpha) {
    return 2 / (wi.z + MCW_SQRT(wi.z * wi.z + MCW_FN(mcw__ggx_proj)(wi, alpha)));
}

/* ------------------------------------------------------------------ full distribution */

/** Normal m from the full GGX distribution, density D(m) cos(theta_m) per unit solid
 *  angle of m (see mcw_square_to_ggx_pdf).  Inversion of the stretched slope distribution
 *  (Walter et al. 2007, eq. 35-36: tan^2(theta) = alpha^2 u/(1 - u); anisotropic by the
 *  stretch, Heitz 2014 JCGT 3(2) Sec. 5.3), written without tan or division:
 *  m = normalize(ax sqrt(u.x) cos(phi), ay sqrt(u.x) sin(phi), sqrt(1 - u.x)),
 *  phi = 2 pi u.y, u.x clamped to [0, 1 - ulp] so m.z > 0.  alpha in [1e-4, 1e4] (else
 *  the batch API refuses it); u in [0, 1]^2. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_ggx)(MCW_VEC2 u, MCW_VEC2 alpha) {
    MCW_T ux = MCW_FN(mcw__clamp_open)(u.x), r = MCW_SQRT(ux), z = MCW_SQRT(1 - ux);
    MCW_T sn, cs, x, y, len;
    MCW_FN(mcw_sincos_turns)(MCW_FN(mcw__clamp01)(u.y), &sn, &cs);
    x = alpha.x * r * cs;
    y = alpha.y * r * sn;
    len = MCW_SQRT(x * x + y * y + z * z);
    return MCW_FN(mcw_make_vec3)(x / len, y / len, z / len);
}

/** Density of mcw_square_to_ggx per unit solid angle of m: D(m) m.z for m.z > 0, else 0
 *  (D as mcw_ggx_d). */
static inline MCW_T MCW_FN(mcw_square_to_ggx_pdf)(MCW_VEC3 m, MCW_VEC2 alpha) {
    return MCW_FN(mcw__unit_pdf)(m, MCW_FN(mcw_ggx_d)(m, alpha) * m.z);
}

/** Inverse of mcw_square_to_ggx, in [0, 1 - ulp]^2: with the stretched slope vector
 *  (m.x/ax, m.y/ay), A = |.|^2, u.x = A / (A + m.z^2) and u.y its azimuth (seam at
 *  phi = 0).  Normals on or below the horizon map to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_ggx_to_square)(MCW_VEC3 m, MCW_VEC2 alpha) {
    MCW_T x = m.x / alpha.x, y = m.y / alpha.y, a = x * x + y * y;
    MCW_T ux = m.z > 0 ? a / (a + m.z * m.z) : MCW_ONE_MINUS_EPS;
    return MCW_FN(mcw__unit_inv)(m, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(ux),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(y, x))));
}

/* ------------------------------------------------------------------ visible normals */

/** Normal m from the GGX distribution of normals visible from wi, density
 *  D_wi(m) = G1(wi) max(0, wi.m) D(m) / wi.z per unit solid angle of m (see
 *  mcw_square_to_ggx_visible_pdf).  J. Dupuy, A. Benyoub, Sampling Visible GGX Normals
 *  with Spherical Caps, HPG 2023 (CGF 42(8)), Listing 1-3: equal in distribution to
 *  Heitz 2018 (JCGT 7(4)), with no tangent frame (so no fallback at normal incidence);
 *  stable forms and the nudge at c ~ -i of the file comment.  wi unit (the batch API
 *  normalises it); a view below the surface is taken as -wi
 *  (mcw_microfacet_upper_view); grazing wi (wi.z = 0) is valid.  alpha in [1e-4, 1e4];
 *  u in [0, 1]^2 (u.x the height on the cap, 1 - z = u.x (1 + i.z); u.y the azimuth). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_ggx_visible)(MCW_VEC2 u, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_T t, omz;
    MCW_VEC3 i = MCW_FN(mcw__ggx_stretch_view)(MCW_FN(mcw_microfacet_upper_view)(wi), alpha, &t, &omz);
    return MCW_FN(mcw__ggx_cap_normal)(u, alpha, i, i.z, omz, MCW_R(0.0), omz);
}

/** Density of mcw_square_to_ggx_visible per unit solid angle of m:
 *  D_wi(m) = 2 max(0, wi.m) D(m) / (wi.z + sqrt(wi.z^2 + ax^2 wi.x^2 + ay^2 wi.y^2)), the
 *  form of G1(wi) / wi.z = 1 / (wi.z (1 + Lambda(wi))) that holds at grazing wi.z = 0
 *  (Heitz 2018 JCGT 7(4) eq. 1; Heitz 2014 eq. 86).  0 for m.z <= 0 or wi.m <= 0. */
static inline MCW_T MCW_FN(mcw_square_to_ggx_visible_pdf)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_VEC3 v = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T d = MCW_FN(mcw__ggx_dot2)(v, m);
    return MCW_FN(mcw__unit_pdf)(m, d > 0 ? d * MCW_FN(mcw_ggx_d)(m, alpha) * MCW_FN(mcw__ggx_vis_norm)(v, alpha) : MCW_R(0.0));
}

/** Inverse of mcw_square_to_ggx_visible, in [0, 1 - ulp]^2: the cap point c, the mirror
 *  direction of the stretched view about the stretched normal, gives
 *  u.x = (1 - c.z) / (1 + i.z) and u.y = its azimuth (seam at phi = 0).  Normals outside
 *  the support (invisible, or below the horizon) give a clamped u.x. */
static inline MCW_VEC2 MCW_FN(mcw_ggx_visible_to_square)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_T t, omz;
    MCW_VEC3 i = MCW_FN(mcw__ggx_stretch_view)(MCW_FN(mcw_microfacet_upper_view)(wi), alpha, &t, &omz);
    return MCW_FN(mcw__unit_inv)(m, MCW_FN(mcw__ggx_cap_to_square)(m, alpha, i, i.z));
}

/** Density per unit solid angle of the reflected direction wo = 2 (wi.m) m - wi when m is
 *  drawn by mcw_square_to_ggx_visible: D_wi(m) / (4 |wo.m|) with m = (wi + wo)/|wi + wo|,
 *  which is D(m) / (2 (wi.z + sqrt(wi.z^2 + ax^2 wi.x^2 + ay^2 wi.y^2))) (wi.m = wo.m;
 *  Heitz 2018, JCGT 7(4), eq. 2 with Walter et al. 2007 eq. 14).  A density on the whole
 *  sphere of wo: directions below the horizon are produced too (a renderer discards
 *  them); 0 where m.z <= 0 or wo = -wi.  wo unit; wi as mcw_square_to_ggx_visible. */
static inline MCW_T MCW_FN(mcw_ggx_visible_reflect_pdf)(MCW_VEC3 wo, MCW_VEC2 alpha, MCW_VEC3 wi) {
    MCW_VEC3 v = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T hx = v.x + wo.x, hy = v.y + wo.y, hz = v.z + wo.z;
    MCW_T len = MCW_SQRT(hx * hx + hy * hy + hz * hz);
    MCW_VEC3 m;
    if (!(len > 0)) return MCW_R(0.0);
    m = MCW_FN(mcw_make_vec3)(hx / len, hy / len, hz / len);
    return MCW_R(0.25) * MCW_FN(mcw_ggx_d)(m, alpha) * MCW_FN(mcw__ggx_vis_norm)(v, alpha);
}

/* ------------------------------------------------------------------ bounded VNDF */

/* The bounded cap's b = k i.z and the pdf's denominator k wi.z + t, for the upper view. */
static inline MCW_VEC3 MCW_FN(mcw__ggx_bounded_setup)(MCW_VEC3 v, MCW_VEC2 alpha, MCW_T *b,
                                                      MCW_T *omb, MCW_T *gap, MCW_T *den,
                                                      MCW_T *omiz) {
    MCW_T t, omz, omk, k;
    MCW_VEC3 i = MCW_FN(mcw__ggx_stretch_view)(v, alpha, &t, &omz);
    k = MCW_FN(mcw__ggx_bound_k)(v, alpha, &omk);
    *b = k * i.z;
    *gap = omk * i.z;
    *omb = omz + *gap;
    *den = k * v.z + t;
    *omiz = omz;
    return i;
}

/* Support of the bounded sampler: the cap point c of m lies on the cap z > -b, i.e.
 * c.z + b = 2 (i.n) n.z - (i.z - b) > 0, with a slack of 8 eps (1 + 1/(i.n)): the
 * rounding of a sample near the cap's rim moves its cap point by ~eps / |c + i| =
 * eps / (2 i.n).  Returns 2 (wi.m) / (k wi.z + t) D(m) > 0 inside, else 0. */
static inline MCW_T MCW_FN(mcw__ggx_bounded_density)(MCW_VEC3 m, MCW_VEC2 alpha, MCW_VEC3 v) {
    MCW_T b, omb, gap, den, omiz, in, nz, d = MCW_FN(mcw__ggx_dot2)(v, m);
    MCW_VEC3 c, i;
    if (!(d > 0 && m.z > 0)) return MCW_R(0.0);
    i = MCW_FN(mcw__ggx_bounded_setup)(v, alpha, &b, &omb, &gap, &den, &omiz);
    in = MCW_FN(mcw__ggx_cap_point)(m, alpha, i, &c, &nz);
    if (!(in > 0) || !(2 * in * nz - gap > -MCW_R(8.0) * MCW_EPS * (1 + 1 / in))) return MCW_R(0.0);
    return 2 * d * MCW_FN(mcw_ggx_d)(m, alpha) / den;
}

/** Normal m from Eto & Tokuyoshi's bounded distribution of visible normals, density per
 *  unit solid angle of m 2 (wi.m) D(m) / (k wi.z + t) on its support (see
 *  mcw_square_to_ggx_visible_bounded_pdf), t = |(ax wi.x, ay wi.y, wi.z)|.  K. Eto,
 *  Y. Tokuyoshi, Bounded VNDF Sampling for Smith-GGX Reflections, SIGGRAPH Asia 2023
 *  Technical Communications, Listing 1, eq. 5-6: Dupuy & Benyoub's cap sampler on the
 *  smaller cap z > -k i.z, k = (1 - a^2) s^2 / (s^2 + a^2 wi.z^2), a = min(1, ax, ay),
 *  s = 1 + |wi.xy|; the normals it leaves out reflect wi below the horizon.  Stable
 *  forms and the nudge of the file comment.  wi as mcw_square_to_ggx_visible; alpha in
 *  [1e-4, 1e4]; u in [0, 1]^2. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_ggx_visible_bounded)(MCW_VEC2 u, MCW_VEC2 alpha,
                                                                 MCW_VEC3 wi) {
    MCW_T b, omb, gap, den, omiz;
    MCW_VEC3 i = MCW_FN(mcw__ggx_bounded_setup)(MCW_FN(mcw_microfacet_upper_view)(wi), alpha, &b,
                                                &omb, &gap, &den, &omiz);
    return MCW_FN(mcw__ggx_cap_normal)(u, alpha, i, b, omb, gap, omiz);
}

/** Density of mcw_square_to_ggx_visible_bounded per unit solid angle of m:
 *  2 max(0, wi.m) D(m) / (k wi.z + t) (Eto & Tokuyoshi 2023, eq. 8 times 4 |wo.m|) where
 *  the stretched mirror direction c = 2 (i.n) n - i of the view lies on the cap
 *  c.z > -k i.z (up to a slack of 8 eps (1 + 1/(i.n)), so that rounded samples near the
 *  rim keep pdf > 0; the mass it adds is below 1e-6 in float32), else 0; 0 for
 *  m.z <= 0. */
static inline MCW_T MCW_FN(mcw_square_to_ggx_visible_bounded_pdf)(MCW_VEC3 m, MCW_VEC2 alpha,
                                                                  MCW_VEC3 wi) {
    return MCW_FN(mcw__unit_pdf)(m, MCW_FN(mcw__ggx_bounded_density)(m, alpha, MCW_FN(mcw_microfacet_upper_view)(wi)));
}

/** Inverse of mcw_square_to_ggx_visible_bounded, in [0, 1 - ulp]^2: from the cap point
 *  c, u.x = (1 - c.z) / (1 + k i.z) and u.y its azimuth (seam at phi = 0).  Normals
 *  outside the support give a clamped u.x. */
static inline MCW_VEC2 MCW_FN(mcw_ggx_visible_bounded_to_square)(MCW_VEC3 m, MCW_VEC2 alpha,
                                                                 MCW_VEC3 wi) {
    MCW_T b, omb, gap, den, omiz;
    MCW_VEC3 i = MCW_FN(mcw__ggx_bounded_setup)(MCW_FN(mcw_microfacet_upper_view)(wi), alpha, &b,
                                                &omb, &gap, &den, &omiz);
    return MCW_FN(mcw__unit_inv)(m, MCW_FN(mcw__ggx_cap_to_square)(m, alpha, i, b));
}

/** Density per unit solid angle of the reflected direction wo = 2 (wi.m) m - wi when m is
 *  drawn by mcw_square_to_ggx_visible_bounded: D(m) / (2 (k wi.z + t)) with
 *  m = (wi + wo)/|wi + wo| (Eto & Tokuyoshi 2023, Listing 2, eq. 8 for wi.z >= 0) where m
 *  is in the sampler's support (mcw_square_to_ggx_visible_bounded_pdf), else 0 -- every
 *  wo above the horizon is in it; on the whole sphere of wo (directions below the
 *  horizon are produced too).  wo unit; wi as mcw_square_to_ggx_visible. */
static inline MCW_T MCW_FN(mcw_ggx_visible_bounded_reflect_pdf)(MCW_VEC3 wo, MCW_VEC2 alpha,
                                                                MCW_VEC3 wi) {
    MCW_VEC3 v = MCW_FN(mcw_microfacet_upper_view)(wi);
    MCW_T hx = v.x + wo.x, hy = v.y + wo.y, hz = v.z + wo.z, p;
    MCW_T len = MCW_SQRT(hx * hx + hy * hy + hz * hz);
    MCW_VEC3 m;
    if (!(len > 0)) return MCW_R(0.0);
    m = MCW_FN(mcw_make_vec3)(hx / len, hy / len, hz / len);
    p = MCW_FN(mcw__ggx_bounded_density)(m, alpha, v);
    /* 2 (wi.m) D / den divided by 4 wo.m = 4 wi.m */
    return p > 0 ? p / (4 * MCW_FN(mcw__ggx_dot2)(v, m)) : MCW_R(0.0);
}

/* ------------------------------------------------------------------ Blinn-Phong */

/** Blinn-Phong half-vector distribution D(m) = (n + 2) / (2 pi) cos^n(theta_m) per unit
 *  solid angle of m (normalised: integral of D(m) cos(theta_m) = 1), 0 for m.z <= 0.
 *  J. Blinn, Models of Light Reflection for Computer Synthesized Pictures, SIGGRAPH 1977;
 *  normalisation as Walter et al. 2007, eq. 30.  cos^n from exp(n log1p(-t)),
 *  t = 1 - cos from (x^2 + y^2)/(1 + z), near the pole.  exponent finite and >= 0
 *  (else NaN here, a status in the batch API). */
static inline MCW_T MCW_FN(mcw_blinn_phong_d)(MCW_VEC3 m, MCW_T exponent) {
    MCW_T t, log_cos, p;
    if (!(m.z > 0)) return exponent >= 0 ? MCW_R(0.0) : MCW_NAN;
    t = MCW_FN(mcw__one_minus_z)(m);
    log_cos = t < MCW_R(0.5) ? MCW_LOG1P(-t) : MCW_LOG(m.z);
    p = (exponent + 2) * MCW_INV_2PI * MCW_EXP(exponent * log_cos);
    return exponent >= 0 ? p : MCW_NAN;
}

/** Normal m from the Blinn-Phong distribution, density D(m) cos(theta_m) =
 *  (n + 2)/(2 pi) cos^(n+1)(theta_m) per unit solid angle: the normalised Phong lobe of
 *  exponent n + 1 (mcw_square_to_phong_lobe; Walter et al. 2007, eq. 31-32).  exponent
 *  finite and >= 0; u in [0, 1]^2. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_blinn_phong)(MCW_VEC2 u, MCW_T exponent) {
    return MCW_FN(mcw_square_to_phong_lobe)(u, exponent >= 0 ? exponent + 1 : MCW_NAN);
}

/** Density of mcw_square_to_blinn_phong per unit solid angle of m:
 *  (n + 2)/(2 pi) cos^(n+1)(theta_m) for m.z > 0, else 0. */
static inline MCW_T MCW_FN(mcw_square_to_blinn_phong_pdf)(MCW_VEC3 m, MCW_T exponent) {
    return MCW_FN(mcw_square_to_phong_lobe_pdf)(m, exponent >= 0 ? exponent + 1 : MCW_NAN);
}

/** Inverse of mcw_square_to_blinn_phong, in [0, 1 - ulp]^2 (mcw_phong_lobe_to_square of
 *  exponent n + 1; seam at phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_blinn_phong_to_square)(MCW_VEC3 m, MCW_T exponent) {
    return MCW_FN(mcw_phong_lobe_to_square)(m, exponent >= 0 ? exponent + 1 : MCW_NAN);
}
