/* mcwarp/impl/phong.inl -- body of mcwarp/phong.h for one precision.
 *
 * The normalised Phong lobe of exponent n >= 0 about a unit axis a:
 *     p(w) = (n + 1) / (2 pi) cos^n(theta),  cos(theta) = w.a > 0,
 * per unit solid angle (0 on the far side).  It is the pdf proportional to the
 * lecture's Phong BRDF lobe C (r . w)^q about the mirror direction r.  Sampling
 * inverts the cdf of cos(theta): cos(theta) = (1 - u.x)^(1/(n+1)).  Everything is done
 * in t = 1 - cos(theta), which is tiny for sharp lobes:
 *     t = -expm1(log1p(-u.x) / (n + 1)),  sin(theta) = sqrt(t (2 - t)),
 *     cos^n(theta) = exp(n log1p(-t)),    u.x = -expm1((n + 1) log1p(-t)),
 * with u.x in [0, 1 - ulp], so log1p never sees -1.  The lobe keeps its width for n up
 * to 1e12 and beyond in float32 (cos(theta) rounds to 1 there, but x and y carry the
 * direction).  Valid n: finite and >= 0 (n = 0 is the uniform hemisphere); a negative
 * or NaN n gives NaN from every function in this scalar API (forward map, pdf,
 * inverse), and the batch API rejects it with a status.
 */

/* Validate an exponent for the batch kernels: finite and >= 0. */
static inline int MCW_FN(mcw__param_exponent)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= 0 && isfinite(in));
}

/* The lobe about +z, given t = 1 - cos(theta) and the azimuth sample. */
static inline MCW_VEC3 MCW_FN(mcw__lobe_dir)(MCW_T t, MCW_T uy) {
    return MCW_FN(mcw__polar_dir)(MCW_FN(mcw__sin_from_t)(t), 1 - t, uy);
}

/* 1 - cos(theta) of the sample u.x for exponent n. */
static inline MCW_T MCW_FN(mcw__phong_t)(MCW_T ux, MCW_T exponent) {
    MCW_T t = -MCW_EXPM1(MCW_LOG1P(-MCW_FN(mcw__clamp_open)(ux)) / (exponent + 1));
    return exponent >= 0 ? t : MCW_NAN;
}

/* The density at a direction with cos(theta) = c > 0 and t = 1 - c.  log(cos) comes
 * from log1p(-t) near the axis (t computed without cancellation) and from log(c) away
 * from it, where c is accurate and t, rounded, may exceed 1 at the horizon.  The product
 * n log(cos), up to -37 in the tail, is taken exactly (hi + lo, Dekker) and the exp of
 * hi corrected by (1 + lo): its rounding would otherwise be amplified n log(cos)-fold. */
static inline MCW_T MCW_FN(mcw__phong_density)(MCW_T t, MCW_T c, MCW_T exponent) {
    MCW_T log_cos = t < MCW_R(0.5) ? MCW_LOG1P(-t) : MCW_LOG(c);
    MCW_T hi = exponent * log_cos;
    MCW_T lo = MCW_FN(mcw__prod_err)(exponent, log_cos, hi);
    MCW_T p = (exponent + 1) * MCW_INV_2PI * (MCW_EXP(hi) * (1 + lo));
    return exponent >= 0 ? p : MCW_NAN;
}

/* u.x from t = 1 - cos(theta); t >= 1 (outside the lobe's hemisphere) clamps to 1 - ulp. */
static inline MCW_T MCW_FN(mcw__phong_u)(MCW_T t, MCW_T exponent) {
    MCW_T u = t < 1 ? MCW_FN(mcw__clamp_open)(-MCW_EXPM1((exponent + 1) * MCW_LOG1P(-t)))
                    : MCW_ONE_MINUS_EPS;
    return exponent >= 0 ? u : MCW_NAN;
}

/** Direction from the normalised Phong lobe cos^n about +z (density per unit solid
 *  angle (n + 1)/(2 pi) cos^n(theta), see mcw_square_to_phong_lobe_pdf).  The standard
 *  cdf inversion (e.g. Lafortune & Willems 1994, "Using the modified Phong reflectance
 *  model for physically based rendering"), in the stable form above.  u in [0, 1]^2. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_phong_lobe)(MCW_VEC2 u, MCW_T exponent) {
    return MCW_FN(mcw__lobe_dir)(MCW_FN(mcw__phong_t)(u.x, exponent), u.y);
}

/** Density of mcw_square_to_phong_lobe per unit solid angle: (n + 1)/(2 pi) cos^n(theta)
 *  for z > 0, 0 otherwise; 1 - cos(theta) from (x^2 + y^2)/(1 + z), exact near the axis. */
static inline MCW_T MCW_FN(mcw_square_to_phong_lobe_pdf)(MCW_VEC3 w, MCW_T exponent) {
    return w.z > 0 ? MCW_FN(mcw__phong_density)(MCW_FN(mcw__one_minus_z)(w), w.z, exponent)
                   : MCW_R(0.0);
}

/** Inverse of mcw_square_to_phong_lobe, in [0, 1 - ulp]^2; seam at phi = 0.
 *  Directions on or below the horizon map to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_phong_lobe_to_square)(MCW_VEC3 w, MCW_T exponent) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__phong_u)(MCW_FN(mcw__one_minus_z)(w), exponent),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x)));
}

/** Direction from the normalised Phong lobe cos^n about a unit axis (e.g. the mirror
 *  direction): the +z lobe rotated by the Duff et al. 2017 frame of the axis (density
 *  per unit solid angle, see mcw_square_to_phong_lobe_axis_pdf).  The axis must be unit
 *  length (the batch API normalises it); directions may fall below a surface the axis
 *  is not normal to: that is the caller's visibility test. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_phong_lobe_axis)(MCW_VEC2 u, MCW_T exponent,
                                                             MCW_VEC3 axis) {
    /* The rotation adds a few ulps of error to cos(theta) = w.axis; a sample at the rim
     * (local z ~ ulp, reachable for n < ~0.1) could land just below the horizon, where
     * the pdf is 0.  Keep local z >= 8 ulp so every sample has pdf > 0. */
    MCW_T t = MCW_FN(mcw__phong_t)(u.x, exponent);
    t = t > 1 - MCW_SUPPORT_SLACK ? 1 - MCW_SUPPORT_SLACK : t;
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw__lobe_dir)(t, u.y));
}

/** Density of mcw_square_to_phong_lobe_axis per unit solid angle:
 *  (n + 1)/(2 pi) cos^n(theta) with cos(theta) = w.axis > 0, else 0.  1 - cos(theta) comes
 *  from mcw_one_minus_cos (a cross product), never from 1 - w.axis. */
static inline MCW_T MCW_FN(mcw_square_to_phong_lobe_axis_pdf)(MCW_VEC3 w, MCW_T exponent,
                                                              MCW_VEC3 axis) {
    MCW_T c = MCW_FN(mcw_dot)(w, axis);
    return c > 0 ? MCW_FN(mcw__phong_density)(MCW_FN(mcw_one_minus_cos)(w, axis), c, exponent)
                 : MCW_R(0.0);
}

/** Inverse of mcw_square_to_phong_lobe_axis, in [0, 1 - ulp]^2: u.x from
 *  mcw_one_minus_cos, u.y from the azimuth in the axis frame (seam at phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_phong_lobe_axis_to_square)(MCW_VEC3 w, MCW_T exponent,
                                                             MCW_VEC3 axis) {
    MCW_VEC3 l = MCW_FN(mcw_frame_to_local)(MCW_FN(mcw_frame_from_normal)(axis), w);
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__phong_u)(MCW_FN(mcw_one_minus_cos)(w, axis), exponent),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(l.y, l.x)));
}
