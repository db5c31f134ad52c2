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

/* The lobe about +z, given t = 1 - cos(theta) in the working precision (double) and the
 * azimuth sample: sin^2 = t (2 - t) and cos = 1 - t each rounded once to the precision
 * (float64: the operations of mcw__sin_from_t and 1 - t). */
static inline MCW_VEC3 MCW_FN(mcw__lobe_dir)(double t, MCW_T uy) {
    MCW_T s2 = (MCW_T)(t * (2 - t));
    return MCW_FN(mcw__polar_dir)(MCW_SQRT(s2 > 0 ? s2 : MCW_R(0.0)), (MCW_T)(1 - t), uy);
}

/* 1 - cos(theta) of the sample u.x for exponent n: -expm1(log1p(-u.x) / (n + 1)), in the
 * working precision (impl/vmath.inl: float32 computes in double and rounds once).
 * float32 multiplies by 1/(n + 1), taken once (its rounding, 2^-53, is far below float's);
 * float64 divides (correctly rounded; a product by 1/(n + 1) corrected by Dekker's exact
 * error gave the same bits and was 5 % slower). */
static inline double MCW_FN(mcw__phong_t)(MCW_T ux, MCW_T exponent) {
    double n1 = (double)exponent + 1.0;
    double l = MCW_FN(mcw__vm_log1p_w)(-(double)MCW_FN(mcw__clamp_open)(ux));
#if MCW_PREC == 32
    double y = l * (1.0 / n1);
#else
    double y = l / n1;
#endif
    double t = 0.0 - MCW_FN(mcw__vm_expm1_w)(y); /* 0 - : +0 at u.x = 0 */
    return exponent >= 0 ? t : (double)NAN;
}

/* 1 - cos(theta) in the working precision (double) for cos(theta) = w.z > 0, and about a
 * unit axis a for cos(theta) = w.a > 0: the formulas of mcw__one_minus_z and
 * mcw_one_minus_cos (the same operations, so float64 gets their bits), evaluated in double
 * for float32, where the rounding of the float formula, amplified n t-fold in the
 * density, was its largest error. */
static inline double MCW_FN(mcw__phong_omz_w)(MCW_VEC3 w) {
    double x = (double)w.x, y = (double)w.y, z = (double)w.z;
    return (x * x + y * y) / (1 + z);
}
static inline double MCW_FN(mcw__phong_omc_w)(MCW_VEC3 w, MCW_VEC3 a) {
    double wx = (double)w.x, wy = (double)w.y, wz = (double)w.z;
    double ax = (double)a.x, ay = (double)a.y, az = (double)a.z;
    double c = wx * ax + wy * ay + wz * az;
    double dx = wx - ax, dy = wy - ay, dz = wz - az;
    double cx = dy * az - dz * ay, cy = dz * ax - dx * az, cz = dx * ay - dy * ax;
    return (cx * cx + cy * cy + cz * cz) / (1 + c);
}

/* log(cos(theta)) in the working precision, from log1p(-t) near the axis (t computed
 * without cancellation) and from log(c) away from it, where c is accurate and t, rounded,
 * may exceed 1 at the horizon.  float32: one logarithm of the selected argument (-t or
 * c - 1, exact in double or to 2^-53); float64: both, selected. */
static inline double MCW_FN(mcw__phong_log_cos)(double t, MCW_T c) {
#if MCW_PREC == 32
    return mcw__vm_log1p_w_f32(t < 0.5 ? -t : (double)c - 1.0);
#else
    return t < 0.5 ? MCW_LOG1P(-t) : MCW_LOG(c);
#endif
}

/* The density at a direction with cos(theta) = c > 0 and t = 1 - c.  The product
 * n log(cos), up to -37 in the tail, is taken exactly (hi + lo; float64: Dekker, float32:
 * in double, where its rounding is negligible) and the exp of hi corrected by (1 + lo):
 * its rounding would otherwise be amplified n log(cos)-fold. */
static inline MCW_T MCW_FN(mcw__phong_density)(double t, MCW_T c, MCW_T exponent) {
    double n = (double)exponent;
    double log_cos = MCW_FN(mcw__phong_log_cos)(t, c);
    double hi = n * log_cos;
    double lo = MCW_FN(mcw__vm_prod_err_w)(n, log_cos, hi);
    MCW_T p = (MCW_T)(((n + 1.0) * 0.159154943091895335769) * (MCW_FN(mcw__vm_exp_w)(hi) * (1.0 + lo)));
    return exponent >= 0 ? p : MCW_NAN;
}

/* u.x from t = 1 - cos(theta); t >= 1 (outside the lobe's hemisphere) clamps to 1 - ulp. */
static inline MCW_T MCW_FN(mcw__phong_u)(double t, MCW_T exponent) {
    double n1 = (double)exponent + 1.0;
    double y = n1 * MCW_FN(mcw__vm_log1p_w)(-t);
    MCW_T u = (MCW_T)(0.0 - MCW_FN(mcw__vm_expm1_w)(y < -708.0 ? -708.0 : y)); /* e^-708 - 1 = -1 */
    u = t < 1 ? MCW_FN(mcw__clamp_open)(u) : MCW_ONE_MINUS_EPS;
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
    return MCW_FN(mcw__unit_pdf)(w, w.z > 0 ? MCW_FN(mcw__phong_density)(MCW_FN(mcw__phong_omz_w)(w), w.z, exponent)
                   : MCW_R(0.0));
}

/** Inverse of mcw_square_to_phong_lobe, in [0, 1 - ulp]^2; seam at phi = 0.
 *  Directions on or below the horizon map to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_phong_lobe_to_square)(MCW_VEC3 w, MCW_T exponent) {
    double t = w.z > 0 ? MCW_FN(mcw__phong_omz_w)(w) : 1.0; /* >= 1: the rim */
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__phong_u)(t, exponent),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x))));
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
    double t = MCW_FN(mcw__phong_t)(u.x, exponent), t_max = (double)(1 - MCW_SUPPORT_SLACK);
    t = t > t_max ? t_max : t;
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw__lobe_dir)(t, u.y));
}

/** Density of mcw_square_to_phong_lobe_axis per unit solid angle:
 *  (n + 1)/(2 pi) cos^n(theta) with cos(theta) = w.axis > 0, else 0.  1 - cos(theta) comes
 *  from mcw_one_minus_cos (a cross product), never from 1 - w.axis. */
static inline MCW_T MCW_FN(mcw_square_to_phong_lobe_axis_pdf)(MCW_VEC3 w, MCW_T exponent,
                                                              MCW_VEC3 axis) {
    MCW_T c = MCW_FN(mcw_dot)(w, axis);
    return MCW_FN(mcw__unit_pdf)(w, c > 0 ? MCW_FN(mcw__phong_density)(MCW_FN(mcw__phong_omc_w)(w, axis), c, exponent)
                 : MCW_R(0.0));
}

/** Inverse of mcw_square_to_phong_lobe_axis, in [0, 1 - ulp]^2: u.x from
 *  mcw_one_minus_cos, u.y from the azimuth in the axis frame (seam at phi = 0). */
static inline MCW_VEC2 MCW_FN(mcw_phong_lobe_axis_to_square)(MCW_VEC3 w, MCW_T exponent,
                                                             MCW_VEC3 axis) {
    MCW_VEC3 l = MCW_FN(mcw_frame_to_local)(MCW_FN(mcw_frame_from_normal)(axis), w);
    double t = MCW_FN(mcw_dot)(w, axis) > 0 ? MCW_FN(mcw__phong_omc_w)(w, axis) : 1.0; /* rim */
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__phong_u)(t, exponent),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(l.y, l.x))));
}
