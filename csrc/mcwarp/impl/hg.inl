/* mcwarp/impl/hg.inl -- body of mcwarp/hg.h for one precision (see impl/prec_begin.h).
 *
 * The Henyey-Greenstein phase function of mean cosine g, -1 < g < 1, per unit solid angle:
 *     p(theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos(theta))^(3/2)),
 * theta the angle between the sampled direction and the axis (+z, or the given axis).
 * Convention: the axis is the direction of propagation of the incoming light, and theta
 * the scattering angle, so g > 0 scatters forward (most samples near the axis), g < 0
 * backward, and the mean of cos(theta) is g.  (PBRT-v4's HenyeyGreenstein(cos, g) takes
 * cos = dot(wo, wi) with wo pointing back to where the light came from, hence its
 * 1 + g^2 + 2 g cos; its SampleHenyeyGreenstein(wo, ...) is this map about -wo.)
 * L. G. Henyey, J. L. Greenstein, "Diffuse radiation in the Galaxy", ApJ 93, 1941.
 *
 * Everything is written in t = 1 - cos(theta) and s = 1 + cos(theta) = 2 - t, so that
 * nothing cancels near either pole.  With D = 1 + g^2 - 2 g cos(theta):
 *     D = (1 - g)^2 + 2 g t  (g >= 0),   D = (1 + g)^2 - 2 g s  (g < 0),
 * sums of non-negative terms.  The cdf of t (from the axis) is
 *     F(t) = (1 + g) / (2 g) (1 - (1 - g) / sqrt(D)) = (1 + g) t / (sqrt(D) (sqrt(D) + 1 - g)),
 * the second form free of the 0/0 at g = 0 (F = t / 2: the uniform sphere).  Inverting it
 * (the inverse cdf of PBRT-v4 Sec. 11.3.1, here solved for t and s without cancellation):
 *     t = 2 u (1 - g)^2 (1 + g - g u) / C^2,   s = 2 (1 - u) (1 + g)^2 (1 - g u) / C^2,
 *     C = 1 + g - 2 g u,
 * with C, 1 + g - g u and 1 - g u each evaluated as a sum of non-negative terms for
 * either sign of g (e.g. C = (1 - g) + 2 g (1 - u) for g >= 0, (1 + g) - 2 g u for g < 0).
 * u.x -> 0 is the axis (theta = 0) for every g.  The map is exact at g = 0 (t = 2 u) and
 * smooth through it: there is no isotropic branch, so no |g| < eps test to get wrong.
 * Valid g: -1 < g < 1 (|g| = 1 is a delta, not a density); outside it (or NaN) every
 * function of this scalar API returns NaN, and the batch API rejects it with a status.
 */

/* Validate a mean cosine for the batch kernels: -1 < g < 1. */
static inline int MCW_FN(mcw__param_g)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in > -1 && in < 1);
}

/* 1 for a valid g, else 0. */
static inline int MCW_FN(mcw__hg_ok)(MCW_T g) {
    return g > -1 && g < 1;
}

/* 1 for a valid g, else NaN: a result times it is itself (x * 1 keeps -0 and inf) or NaN.
 * A factor, not a select of the result: in a batch loop g is invariant, and GCC 12 does not
 * vectorise a per-point select on an invariant condition. */
static inline MCW_T MCW_FN(mcw__hg_nan_unless_ok)(MCW_T g) {
    return MCW_FN(mcw__hg_ok)(g) ? MCW_R(1.0) : MCW_NAN;
}

/* t = 1 - cos(theta) and s = 1 + cos(theta) of the HG sample u (clamped to [0, 1 - ulp]),
 * both to a few ulps relative. */
static inline void MCW_FN(mcw__hg_ts)(MCW_T u, MCW_T g, MCW_T *t_out, MCW_T *s_out) {
    MCW_T v = MCW_FN(mcw__clamp_open)(u), w = 1 - v;
    MCW_T gm = 1 - g, gp = 1 + g;
    /* c = 1 + g - 2 g v, b = 1 + g - g v, bs = 1 - g v: sums of non-negative terms */
    MCW_T c = g >= 0 ? gm + 2 * g * w : gp - 2 * g * v;
    MCW_T b = g >= 0 ? 1 + g * w : gp - g * v;
    MCW_T bs = g >= 0 ? gm + g * w : 1 - g * v;
    MCW_T ic2 = 1 / (c * c);
    MCW_T t = 2 * v * (gm * gm) * b * ic2;
    MCW_T s = 2 * w * (gp * gp) * bs * ic2;
    *t_out = MCW_FN(mcw__hg_ok)(g) ? t : MCW_NAN;
    *s_out = MCW_FN(mcw__hg_ok)(g) ? s : MCW_NAN;
}

/* The +z direction of the sample u. */
static inline MCW_VEC3 MCW_FN(mcw__hg_local)(MCW_VEC2 u, MCW_T g) {
    MCW_T t, s;
    MCW_FN(mcw__hg_ts)(u.x, g, &t, &s);
    /* z from whichever of t, s is small (the other is in [1, 2]): full precision at both poles */
    return MCW_FN(mcw__polar_dir)(MCW_SQRT(t * s), t <= 1 ? 1 - t : s - 1, u.y);
}

/* D = 1 + g^2 - 2 g cos(theta) from t = 1 - cos (g >= 0) or s = 1 + cos (g < 0). */
static inline MCW_T MCW_FN(mcw__hg_d)(MCW_T t, MCW_T s, MCW_T g) {
    return g >= 0 ? (1 - g) * (1 - g) + 2 * g * t : (1 + g) * (1 + g) - 2 * g * s;
}

/* The density (1 - g^2) / (4 pi D^(3/2)) at t = 1 - cos and s = 1 + cos; NaN for a bad g. */
static inline MCW_T MCW_FN(mcw__hg_density)(MCW_T t, MCW_T s, MCW_T g) {
    MCW_T d = MCW_FN(mcw__hg_d)(t, s, g);
    MCW_T p = MCW_INV_4PI * ((1 - g) * (1 + g)) / (d * MCW_SQRT(d));
    return p * MCW_FN(mcw__hg_nan_unless_ok)(g);
}

/* u.x = F(t) = (1 + g) t / (sqrt(D) (sqrt(D) + 1 - g)), in [0, 1 - ulp]; NaN for a bad g. */
static inline MCW_T MCW_FN(mcw__hg_u)(MCW_T t, MCW_T s, MCW_T g) {
    MCW_T r = MCW_SQRT(MCW_FN(mcw__hg_d)(t, s, g));
    MCW_T u = (1 + g) * t / (r * (r + (1 - g)));
    return MCW_FN(mcw__clamp_open)(u) * MCW_FN(mcw__hg_nan_unless_ok)(g);
}

/* 1 + cos(theta) of a unit direction about +z, without cancellation near the south pole:
 * (x^2 + y^2) / (1 - z) in the lower hemisphere, 1 + z above. */
static inline MCW_T MCW_FN(mcw__one_plus_z)(MCW_VEC3 w) {
    return w.z < 0 ? (w.x * w.x + w.y * w.y) / (1 - w.z) : 1 + w.z;
}

/* -a, exactly. */
static inline MCW_VEC3 MCW_FN(mcw__neg3)(MCW_VEC3 a) {
    return MCW_FN(mcw_make_vec3)(-a.x, -a.y, -a.z);
}

/** Direction from the Henyey-Greenstein phase function of mean cosine g about +z, the
 *  direction of propagation (density per unit solid angle (1 - g^2) / (4 pi (1 + g^2 -
 *  2 g cos(theta))^(3/2)), see mcw_square_to_henyey_greenstein_pdf): g > 0 scatters
 *  forward, towards +z.  The inverse cdf of cos(theta) (Henyey & Greenstein 1941; PBRT-v4
 *  Sec. 11.3.1), solved for t = 1 - cos and s = 1 + cos without cancellation and exact at
 *  g = 0 (see the comment at the top); sin(theta) = sqrt(t s), phi = 2 pi u.y.  u.x -> 0
 *  is +z; u.x is clamped to [0, 1 - ulp].  Valid g: -1 < g < 1; otherwise NaN. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_henyey_greenstein)(MCW_VEC2 u, MCW_T g) {
    return MCW_FN(mcw__hg_local)(u, g);
}

/** Density of mcw_square_to_henyey_greenstein per unit solid angle:
 *  (1 - g^2) / (4 pi D^(3/2)), D = (1 - g)^2 + 2 g t for g >= 0 (t = 1 - z from
 *  (x^2 + y^2) / (1 + z) near +z) and (1 + g)^2 - 2 g s for g < 0 (s = 1 + z from
 *  (x^2 + y^2) / (1 - z) near -z).  Positive on the whole sphere; NaN for a bad g. */
static inline MCW_T MCW_FN(mcw_square_to_henyey_greenstein_pdf)(MCW_VEC3 w, MCW_T g) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__hg_density)(MCW_FN(mcw__one_minus_z)(w), MCW_FN(mcw__one_plus_z)(w), g));
}

/** Inverse of mcw_square_to_henyey_greenstein: u = (F(t), phi / 2pi) in [0, 1 - ulp]^2,
 *  F(t) = (1 + g) t / (sqrt(D) (sqrt(D) + 1 - g)).  Seam at phi = 0; the poles map to
 *  u.y = 0.  NaN for a bad g. */
static inline MCW_VEC2 MCW_FN(mcw_henyey_greenstein_to_square)(MCW_VEC3 w, MCW_T g) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(
        MCW_FN(mcw__hg_u)(MCW_FN(mcw__one_minus_z)(w), MCW_FN(mcw__one_plus_z)(w), g),
        MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x))));
}

/** Direction from the Henyey-Greenstein phase function of mean cosine g about a unit axis,
 *  the direction of propagation (g > 0 scatters towards the axis; density per unit solid
 *  angle, see mcw_square_to_henyey_greenstein_axis_pdf): the +z map rotated by the frame
 *  of T. Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017.  The
 *  axis must be unit length (the batch API normalises it).  Valid g: -1 < g < 1. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_henyey_greenstein_axis)(MCW_VEC2 u, MCW_T g,
                                                                    MCW_VEC3 axis) {
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw__hg_local)(u, g));
}

/** Density of mcw_square_to_henyey_greenstein_axis per unit solid angle:
 *  (1 - g^2) / (4 pi D^(3/2)) with 1 - cos(theta) = mcw_one_minus_cos(w, axis) and
 *  1 + cos(theta) = mcw_one_minus_cos(w, -axis) (cross products, never 1 -+ w.axis). */
static inline MCW_T MCW_FN(mcw_square_to_henyey_greenstein_axis_pdf)(MCW_VEC3 w, MCW_T g,
                                                                     MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__hg_density)(MCW_FN(mcw_one_minus_cos)(w, axis),
                                   MCW_FN(mcw_one_minus_cos)(w, MCW_FN(mcw__neg3)(axis)), g));
}

/** Inverse of mcw_square_to_henyey_greenstein_axis, in [0, 1 - ulp]^2: u.x = F(t) (t, s
 *  as in the pdf), u.y from the azimuth in the axis frame (seam at phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_henyey_greenstein_axis_to_square)(MCW_VEC3 w, MCW_T g,
                                                                    MCW_VEC3 axis) {
    MCW_VEC3 l = MCW_FN(mcw_frame_to_local)(MCW_FN(mcw_frame_from_normal)(axis), w);
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(
        MCW_FN(mcw__hg_u)(MCW_FN(mcw_one_minus_cos)(w, axis),
                          MCW_FN(mcw_one_minus_cos)(w, MCW_FN(mcw__neg3)(axis)), g),
        MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(l.y, l.x))));
}
