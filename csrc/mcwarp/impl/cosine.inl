/* mcwarp/impl/cosine.inl -- body of mcwarp/cosine.h for one precision. */

/** Cosine-weighted direction on the upper hemisphere (density cos(theta)/pi per unit
 *  solid angle) by Malley's method: a concentric-disk point lifted to z = sqrt(1 - r^2).
 *  z is computed as 2 sqrt(v (1 - v)) from the sample coordinate v that sets the
 *  concentric radius r = |2v - 1|, so it keeps full relative precision at the rim
 *  (1 - x^2 - y^2 would cancel, and so would 1 - r^2 from the rounded r).  Edge samples with r = 1
 *  (u.x or u.y equal to 0 or 1) are nudged to z = MCW_SQRT_MIN (2^-63 / 2^-511), so every
 *  sample has a positive, normal pdf.  PBRT-v4 Sec. A.5.3; Shirley & Chiu 1997.
 *  u in [0, 1]^2 (clamped; NaN propagates to x and y). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_cosine_hemisphere)(MCW_VEC2 u) {
    MCW_T one_minus_r2;
    MCW_VEC2 p = MCW_FN(mcw__concentric)(u, &one_minus_r2);
    MCW_T z = MCW_SQRT(one_minus_r2);
    return MCW_FN(mcw_make_vec3)(p.x, p.y, z > MCW_SQRT_MIN ? z : MCW_SQRT_MIN);
}

/** Density of mcw_square_to_cosine_hemisphere per unit solid angle: cos(theta)/pi = z/pi
 *  for z > 0, 0 on and below the horizon (w is assumed unit). */
static inline MCW_T MCW_FN(mcw_square_to_cosine_hemisphere_pdf)(MCW_VEC3 w) {
    return MCW_FN(mcw__unit_pdf)(w, w.z > 0 ? w.z * MCW_INV_PI : MCW_R(0.0));
}

/** Inverse of mcw_square_to_cosine_hemisphere: the concentric inverse of (x, y), in
 *  [0, 1 - ulp]^2; continuous (no seam).  z is not used, so directions below the
 *  horizon map like their mirror images above it. */
static inline MCW_VEC2 MCW_FN(mcw_cosine_hemisphere_to_square)(MCW_VEC3 w) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_uniform_disk_to_square_concentric)(MCW_FN(mcw_make_vec2)(w.x, w.y)));
}
