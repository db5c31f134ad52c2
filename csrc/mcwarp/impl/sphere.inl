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
    return MCW_FN(mcw__unit_pdf)(w, MCW_INV_4PI);
}

/** Inverse of mcw_square_to_uniform_sphere: u = ((1 - z) / 2, phi / 2pi) in
 *  [0, 1 - ulp]^2, with 1 - z from (x^2 + y^2) / (1 + z) near the north pole.  The seam
 *  is phi = 0; the poles map to u.y = 0 (their azimuth is undefined). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_sphere_to_square)(MCW_VEC3 w) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__one_minus_z)(w) * MCW_R(0.5)),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x))));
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
    return MCW_FN(mcw__unit_pdf)(w, w.z >= 0 ? MCW_INV_2PI : MCW_R(0.0));
}

/** Inverse of mcw_square_to_uniform_hemisphere: u = (1 - z, phi / 2pi) in
 *  [0, 1 - ulp]^2, 1 - z computed without cancellation near the pole.  Seam at phi = 0;
 *  directions below the horizon clamp to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_hemisphere_to_square)(MCW_VEC3 w) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__one_minus_z)(w)),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x))));
}

/** Uniform direction on the unit sphere by Clarberg's octahedral equal-area map (density
 *  per unit solid angle 1/(4 pi)): P. Clarberg, "Fast Equal-Area Mapping of the
 *  (Hemi)Sphere using SIMD", JGT 13(3), 2008, in the form of PBRT-v4 Sec. 3.8.3
 *  (EqualAreaSquareToSphere).  With (a, b) = 2 u - 1 and the L1 radius r = |a| + |b| on
 *  the upper half (|a| + |b| <= 1) or r = 2 - |a| - |b| on the lower (folded over the
 *  diagonals): 1 - |z| = r^2, sin(theta) = r sqrt(2 - r^2), phi in each quadrant linear
 *  in the position along the L1 circle.  Continuous on the whole square (its edges fold
 *  onto the lower half's meridians x = 0, y = 0, its corners onto -z) and equal-area, so
 *  stratified u stay stratified.  Written without cancellation: the distances to the
 *  square's centre lines (|a|, |b|) and to its edges (1 - |a| = 2 min(u, 1 - u), exact)
 *  come from u directly, so r is accurate near both poles, |z| = 1 - r^2 is taken as
 *  d (2 - d) from the exact d = 1 - r near the equator, sin(theta) comes from r (not
 *  from 1 - z^2), and the azimuth is the sine or cosine of the smaller angle to an axis
 *  (mcw_sincos_turns), so x and y keep full relative precision on the seams: x = 0
 *  exactly on a = 0, z = 0 exactly on the equator, (0, 0, +-1) at the poles.
 *  u in [0, 1]^2 (clamped; NaN propagates). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_sphere_equal_area)(MCW_VEC2 u) {
    MCW_T px = MCW_FN(mcw__clamp01)(u.x), py = MCW_FN(mcw__clamp01)(u.y);
    MCW_T a = 2 * px - 1, b = 2 * py - 1;
    MCW_T ap = MCW_FABS(a), bp = MCW_FABS(b);
    /* distances to the square's edges: exact (1 - p is exact for p >= 1/2) */
    MCW_T ea = 2 * (px < MCW_R(0.5) ? px : 1 - px), eb = 2 * (py < MCW_R(0.5) ? py : 1 - py);
    /* signed distance from the diagonals, 1 - |a| - |b|, with one exact term (ea = 1 - |a|
     * exactly when |a| >= 1/2, the larger one when the sum is near 1) */
    MCW_T sd = ap >= bp ? ea - bp : eb - ap;
    int north = sd >= 0;
    /* (c, s): the L1 coordinates along x and y in the quadrant, c + s = r */
    MCW_T c = north ? ap : eb, s = north ? bp : ea;
    MCW_T r = c + s;
    MCW_T d = MCW_FABS(sd); /* 1 - r */
    MCW_T small = c < s ? c : s;
    MCW_T sn, cs, sin_theta, cos_phi, sin_phi;
    /* the smaller angle to the x or y axis, in turns: (small / r) / 4 in [0, 1/8] */
    MCW_FN(mcw_sincos_turns)(r > 0 ? MCW_R(0.25) * (small / r) : MCW_R(0.0), &sn, &cs);
    cos_phi = c < s ? sn : cs;
    sin_phi = c < s ? cs : sn;
    sin_theta = r * MCW_SQRT(2 - r * r);
    return MCW_FN(mcw_make_vec3)(MCW_COPYSIGN(cos_phi * sin_theta, a),
                                 MCW_COPYSIGN(sin_phi * sin_theta, b),
                                 MCW_COPYSIGN(d * (2 - d), sd));
}

/** Density of mcw_square_to_uniform_sphere_equal_area per unit solid angle: 1/(4 pi) for
 *  every direction (w is assumed unit; it is not checked). */
static inline MCW_T MCW_FN(mcw_square_to_uniform_sphere_equal_area_pdf)(MCW_VEC3 w) {
    (void)w;
    return MCW_FN(mcw__unit_pdf)(w, MCW_INV_4PI);
}

/** Inverse of mcw_square_to_uniform_sphere_equal_area, in [0, 1 - ulp]^2 (Clarberg 2008;
 *  PBRT-v4 EqualAreaSphereToSquare, with atan2 instead of its polynomial).  r = sqrt(1 -
 *  |z|) with 1 - |z| = (x^2 + y^2) / (1 + |z|) near the poles; the smaller angle beta of
 *  (|x|, |y|) to an axis, atan2(min, max) in [0, pi/4], gives the smaller L1 coordinate
 *  (2 beta / pi) r and the larger r - (2 beta / pi) r without cancellation; on the lower
 *  half they are distances from the square's edge, so u near the corners keeps full
 *  precision.  Round trips hold to a few ulps everywhere except on the square's edges,
 *  which the map folds: u and 1 - u on an edge give the same direction, x = 0 or y = 0 on
 *  the lower half, and the sign of x or y picks the side (u < 1/2 for a zero of either
 *  sign). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_sphere_equal_area_to_square)(MCW_VEC3 w) {
    MCW_T ax = MCW_FABS(w.x), ay = MCW_FABS(w.y), az = MCW_FABS(w.z);
    MCW_T om = az > MCW_R(0.5) ? (ax * ax + ay * ay) / (1 + az) : 1 - az;
    MCW_T r = MCW_SQRT(om);
    MCW_T lo = ax < ay ? ax : ay, hi = ax < ay ? ay : ax;
    MCW_T small = MCW_ATAN2(lo, hi) * (2 * MCW_INV_PI) * r, large = r - small;
    MCW_T c = ax < ay ? small : large, s = ax < ay ? large : small; /* along x, along y */
    /* distance of u from the centre line (north) or half the distance from the edge (south) */
    int north = w.z >= 0;
    MCW_T hx = north ? MCW_R(0.5) * c : MCW_R(0.5) * s; /* north: |a| / 2; south: (1 - |a|) / 2 */
    MCW_T hy = north ? MCW_R(0.5) * s : MCW_R(0.5) * c;
    /* on a folded edge (x = 0 or y = 0 on the lower half) both sides are preimages: the
     * side u < 1/2 is returned for either sign of zero */
    MCW_T ux = north ? MCW_R(0.5) + MCW_COPYSIGN(hx, w.x) : (w.x > 0 ? 1 - hx : hx);
    MCW_T uy = north ? MCW_R(0.5) + MCW_COPYSIGN(hy, w.y) : (w.y > 0 ? 1 - hy : hy);
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(ux), MCW_FN(mcw__clamp_open)(uy)));
}
