/* mcwarp/impl/sphere.inl -- body of mcwarp/sphere.h for one precision. */

/** Uniform direction on the unit sphere (density per unit solid angle):
 *  z = 1 - 2 u.x, phi = 2 pi u.y, with sin(theta) = 2 sqrt(u.x (1 - u.x)) taken from the
 *  sample (no 1 - z^2 cancellation at the poles).  Archimedes' hat-box theorem; PBRT-v4
 *  Sec. A.5.2.  u in [0, 1]^2 (clamped; NaN propagates). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_sphere)(MCW_VEC2 u) {
    MCW_T v = MCW_FN(mcw__clamp01)(u.x);
    MCW_T s = 2 * MCW_SQRT(v * (1 - v));
    return MCW_FN(mcw__polar_dir)(s, 1 - 2 * v, u.y);
}

/** Density of mcw_square_to_uniform_sphere per unit solid angle: 1/(4 pi) for every
 *  direction (w is assumed unit; it is not checked). */
static inline MCW_T MCW_FN(mcw_square_to_uniform_sphere_pdf)(MCW_VEC3 w) {
    (void)w;
    return MCW_INV_4PI;
}

/** Inverse of mcw_square_to_uniform_sphere: u = ((1 - z) / 2, phi / 2pi) in
 *  [0, 1 - ulp]^2, with 1 - z from (x^2 + y^2) / (1 + z) near the north pole.  The seam
 *  is phi = 0; the poles map to u.y = 0 (their azimuth is undefined). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_sphere_to_square)(MCW_VEC3 w) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__one_minus_z)(w) * MCW_R(0.5)),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x)));
}

/** Uniform direction on the upper hemisphere z > 0 (per unit solid angle):
 *  t = 1 - z = u.x, sin(theta) = sqrt(t (2 - t)), phi = 2 pi u.y.  u.x is clamped to
 *  [0, 1 - ulp], so z >= ulp > 0: no sample lies on the rim.  PBRT-v4 Sec. A.5.2. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_hemisphere)(MCW_VEC2 u) {
    MCW_T t = MCW_FN(mcw__clamp_open)(u.x);
    return MCW_FN(mcw__polar_dir)(MCW_FN(mcw__sin_from_t)(t), 1 - t, u.y);
}

/** Density of mcw_square_to_uniform_hemisphere per unit solid angle: 1/(2 pi) for
 *  z >= 0, 0 below the horizon. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_hemisphere_pdf)(MCW_VEC3 w) {
    return w.z >= 0 ? MCW_INV_2PI : MCW_R(0.0);
}

/** Inverse of mcw_square_to_uniform_hemisphere: u = (1 - z, phi / 2pi) in
 *  [0, 1 - ulp]^2, 1 - z computed without cancellation near the pole.  Seam at phi = 0;
 *  directions below the horizon clamp to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_hemisphere_to_square)(MCW_VEC3 w) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__one_minus_z)(w)),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x)));
}
