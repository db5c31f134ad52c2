/* mcwarp/impl/cone.inl -- body of mcwarp/cone.h for one precision.
 *
 * A cone of half-angle alpha about +z is the spherical cap t = 1 - cos(theta) <= t_max,
 * t_max = 1 - cos(alpha) = 2 sin^2(alpha / 2).  The size is given as the half-angle,
 * which float32 holds to full relative precision down to microradians and below; the
 * cosine of a tiny cone (cos_cutoff) would round to 1 and collapse the cone.  Inside,
 * everything works in t.  Valid half-angle: 2^-62 (float32; 2^-510 float64) <= alpha <= pi
 * (alpha = pi is the whole sphere, pi/2 the hemisphere); valid t_max: the smallest normal
 * (2^-126; 2^-1022) <= t_max <= 2.  Smaller caps were refused once fuzzing found them: their
 * t_max is 0 or a denormal, and the pdf 1 / (2 pi t_max) Inf or NaN.  The same caps can be given directly by t_max
 * (mcw_square_to_uniform_cap).  In this scalar API a size outside its range gives NaN
 * from every function; the batch API rejects it with a status.
 */

/** 1 - cos(half_angle) = 2 sin^2(half_angle / 2), accurate for tiny angles; NaN for a
 *  half-angle outside [2 sqrt(min normal), pi] (below, 1 - cos is not a normal number). */
static inline MCW_T MCW_FN(mcw_cone_one_minus_cos)(MCW_T half_angle) {
    /* the range check selects the argument (sin(NaN) = NaN), not the result: batch loops
     * then hoist the whole computation, which is invariant */
    MCW_T a = half_angle >= 2 * MCW_SQRT_MIN && half_angle <= MCW_PI ? half_angle : MCW_NAN;
    MCW_T s = MCW_SIN(MCW_R(0.5) * a);
    return 2 * s * s;
}

/* Validate a half-angle for the batch kernels: in [2 sqrt(min normal), pi]. */
static inline int MCW_FN(mcw__param_half_angle)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= 2 * MCW_SQRT_MIN && in <= MCW_PI);
}

/* Validate a cap size 1 - cos(alpha) for the batch kernels: in [min normal, 2]. */
static inline int MCW_FN(mcw__param_one_minus_cos)(MCW_T in, MCW_T *out) {
    *out = in;
    return !(in >= MCW_MIN_NORMAL && in <= 2);
}

/* t_max itself if it is a valid cap size, else NaN (so every function gives NaN). */
static inline MCW_T MCW_FN(mcw__cap_t)(MCW_T one_minus_cos) {
    return one_minus_cos >= MCW_MIN_NORMAL && one_minus_cos <= 2 ? one_minus_cos : MCW_NAN;
}

/* A direction of the cap t <= t_max, given t_max and 2 - t_max (both accurate): t = u.x
 * t_max, and 2 - t = (2 - t_max) + (1 - u.x) t_max, which keeps sin(theta) =
 * sqrt(t (2 - t)) accurate also for caps near the whole sphere, where 2 - t cancels. */
static inline MCW_VEC3 MCW_FN(mcw__cap_sample)(MCW_VEC2 u, MCW_T t_max, MCW_T two_minus_t_max) {
    MCW_T v = MCW_FN(mcw__clamp_open)(u.x);
    MCW_T t = v * t_max;
    MCW_T s2 = t * (two_minus_t_max + (1 - v) * t_max);
    return MCW_FN(mcw__polar_dir)(MCW_SQRT(s2), 1 - t, u.y);
}

/** Uniform direction in the spherical cap 1 - cos(theta) <= one_minus_cos about +z (density
 *  per unit solid angle 1 / (2 pi one_minus_cos)): t = u.x t_max, sin(theta) =
 *  sqrt(t (2 - t)), phi = 2 pi u.y (PBRT-v4 Sec. A.5.4, SampleUniformCone, written in t).
 *  The cap is given by t_max = 1 - cos(alpha) in (0, 2], which keeps full precision for
 *  cones of any size (1e-14 for a cone of 1.4e-7 rad); outside that range: NaN.  u.x is
 *  clamped to [0, 1 - ulp] so samples stay strictly inside the cap. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_cap)(MCW_VEC2 u, MCW_T one_minus_cos) {
    MCW_T t_max = MCW_FN(mcw__cap_t)(one_minus_cos);
    return MCW_FN(mcw__cap_sample)(u, t_max, 2 - t_max);
}

/** Density of mcw_square_to_uniform_cap per unit solid angle: 1 / (2 pi t_max) inside the
 *  cap (t from (x^2 + y^2) / (1 + z), compared with t_max widened by 8 ulp), else 0. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_cap_pdf)(MCW_VEC3 w, MCW_T one_minus_cos) {
    MCW_T t_max = MCW_FN(mcw__cap_t)(one_minus_cos);
    MCW_T t = MCW_FN(mcw__one_minus_z)(w);
    return MCW_FN(mcw__unit_pdf)(w, t <= t_max * (1 + MCW_SUPPORT_SLACK) ? MCW_INV_2PI / t_max
                                                : (t_max == t_max ? MCW_R(0.0) : MCW_NAN));
}

/* The inverse of a cap given a valid t_max (or NaN). */
static inline MCW_VEC2 MCW_FN(mcw__cap_to_square)(MCW_VEC3 w, MCW_T t_max) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw__one_minus_z)(w) / t_max),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(w.y, w.x)));
}

/** Inverse of mcw_square_to_uniform_cap: u = (t / t_max, phi / 2pi) in [0, 1 - ulp]^2;
 *  seam at phi = 0; directions outside the cap clamp to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_cap_to_square)(MCW_VEC3 w, MCW_T one_minus_cos) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw__cap_to_square)(w, MCW_FN(mcw__cap_t)(one_minus_cos)));
}

/** Uniform direction in the cone of the given half-angle about +z: the cap of
 *  t_max = mcw_cone_one_minus_cos(half_angle) (density 1 / (2 pi (1 - cos alpha))). */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_cone)(MCW_VEC2 u, MCW_T half_angle) {
    /* 2 - t_max = 1 + cos(alpha) = 2 cos^2(alpha / 2): accurate for cones near the sphere */
    MCW_T c = MCW_COS(MCW_R(0.5) * half_angle);
    return MCW_FN(mcw__cap_sample)(u, MCW_FN(mcw_cone_one_minus_cos)(half_angle), 2 * c * c);
}

/** Density of mcw_square_to_uniform_cone per unit solid angle (see the cap's). */
static inline MCW_T MCW_FN(mcw_square_to_uniform_cone_pdf)(MCW_VEC3 w, MCW_T half_angle) {
    return MCW_FN(mcw_square_to_uniform_cap_pdf)(w, MCW_FN(mcw_cone_one_minus_cos)(half_angle));
}

/** Inverse of mcw_square_to_uniform_cone, in [0, 1 - ulp]^2 (see the cap's). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_cone_to_square)(MCW_VEC3 w, MCW_T half_angle) {
    /* mcw_cone_one_minus_cos is already NaN outside the range (no second check, which
     * would keep the batch loop from vectorising) */
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw__cap_to_square)(w, MCW_FN(mcw_cone_one_minus_cos)(half_angle)));
}

/* ---------------------------------------------------------------- cones about an axis
 *
 * A cone or cap about a unit axis is the +z form rotated by the frame of T. Duff et al.,
 * "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017.  Its pdf must accept every
 * sample the rotation produces, and a direction in world coordinates holds its angle to
 * an arbitrary axis only to about an ulp of 1, whatever the cone's size: each world
 * component is rounded (and the frame is orthonormal only to a few ulps), which moves the
 * direction by an angle d <= c eps in any direction.  Near the edge theta_max that moves
 * t = 1 - cos(theta) by
 *     t(theta_max + d) - t_max = sin(theta_max) d + cos(theta_max) d^2 / 2 + ...
 *                             <= sin(theta_max) d + d^2 / 2,
 * an error relative to t_max of about 2 d / theta_max for small cones: 2e-4 for a
 * 1e-3 rad cone in float32, where the +z form's 8-ulp relative slack (1e-6) rejects
 * about 1 in 1e5 samples (pdf 0; about 1 in 1000 at 1e-5 rad).  So the support test of the axis
 * forms widens t_max by this angular term, besides the relative slack:
 *     t <= t_max (1 + 8 eps) + sin(theta_max) d + d^2 / 2,   d = 4 eps,
 * with sin(theta_max) = sqrt(t_max (2 - t_max)) and t = mcw_one_minus_cos(w, axis).  The
 * bound d: each world component is a three-term sum l.x s + l.y t + l.z n, rounded to
 * within about 1.5 eps, which moves the direction by at most sqrt(3) 1.5 eps = 2.6 eps;
 * the frame's own non-orthogonality and the rounding of the local sample change theta
 * only relatively (a few ulps of t, which the relative slack and the angular term, at
 * least 2 d / pi = 2.5 eps relative, both cover).  Measured (tests/test_lobes.py and the
 * accuracy sweeps): the worst angle beyond the edge is 0.52 eps, over 4e6 samples next
 * to the edge per axis and size, in both precisions.  The widening is 2 d / theta_max
 * relative in t: 2e-9 at 1e-6 rad in float64; in float32 1e-3 at 1e-3 rad and 10 % at
 * 1e-5 rad, where float32 cannot place a direction about an oblique axis to better than
 * a few % of the cone anyway.  The pdf stays exactly 1 / (2 pi t_max) inside.
 */
#define MCW__CONE_ANGLE_SLACK (MCW_R(4.0) * MCW_EPS)

/* t_max widened by the relative slack and the angular slack above (NaN stays NaN). */
static inline MCW_T MCW_FN(mcw__cap_axis_limit)(MCW_T t_max) {
    MCW_T s2 = t_max * (2 - t_max);
    MCW_T d = MCW__CONE_ANGLE_SLACK;
    return t_max * (1 + MCW_SUPPORT_SLACK) + MCW_SQRT(s2 > 0 ? s2 : MCW_R(0.0)) * d +
           MCW_R(0.5) * d * d;
}

/* Density of the cap t <= t_max about the unit axis (see above); NaN for a NaN t_max. */
static inline MCW_T MCW_FN(mcw__cap_axis_pdf)(MCW_VEC3 w, MCW_T t_max, MCW_VEC3 axis) {
    MCW_T t = MCW_FN(mcw_one_minus_cos)(w, axis);
    return t <= MCW_FN(mcw__cap_axis_limit)(t_max)
               ? MCW_INV_2PI / t_max
               : (t_max == t_max ? MCW_R(0.0) : MCW_NAN);
}

/* Inverse of the cap t <= t_max about the unit axis, in [0, 1 - ulp]^2. */
static inline MCW_VEC2 MCW_FN(mcw__cap_axis_to_square)(MCW_VEC3 w, MCW_T t_max, MCW_VEC3 axis) {
    MCW_VEC3 l = MCW_FN(mcw_frame_to_local)(MCW_FN(mcw_frame_from_normal)(axis), w);
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(MCW_FN(mcw_one_minus_cos)(w, axis) / t_max),
                                 MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(l.y, l.x)));
}

/** Uniform direction in the spherical cap 1 - cos(theta) <= one_minus_cos about a unit
 *  axis (density per unit solid angle 1 / (2 pi one_minus_cos)): the +z cap of
 *  mcw_square_to_uniform_cap rotated by the Duff et al. 2017 frame of the axis.  The axis
 *  must be unit length (the batch API normalises it); one_minus_cos in (0, 2], else NaN. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_cap_axis)(MCW_VEC2 u, MCW_T one_minus_cos,
                                                              MCW_VEC3 axis) {
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw_square_to_uniform_cap)(u, one_minus_cos));
}

/** Density of mcw_square_to_uniform_cap_axis per unit solid angle: 1 / (2 pi t_max) where
 *  t = mcw_one_minus_cos(w, axis) <= t_max (1 + 8 eps) + sin(theta_max) 4 eps + 8 eps^2,
 *  the angular slack of world coordinates (see above), else 0; NaN for a bad size. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_cap_axis_pdf)(MCW_VEC3 w, MCW_T one_minus_cos,
                                                               MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__cap_axis_pdf)(w, MCW_FN(mcw__cap_t)(one_minus_cos), axis));
}

/** Inverse of mcw_square_to_uniform_cap_axis: u = (t / t_max, phi / 2pi) in [0, 1 - ulp]^2,
 *  t from mcw_one_minus_cos, phi the azimuth in the axis frame (seam at phi = 0);
 *  directions outside the cap clamp to u.x = 1 - ulp. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_cap_axis_to_square)(MCW_VEC3 w, MCW_T one_minus_cos,
                                                              MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw__cap_axis_to_square)(w, MCW_FN(mcw__cap_t)(one_minus_cos), axis));
}

/** Uniform direction in the cone of the given half-angle about a unit axis (density per
 *  unit solid angle 1 / (2 pi (1 - cos alpha))): the +z cone of mcw_square_to_uniform_cone
 *  rotated by the Duff et al. 2017 frame.  half_angle in (0, pi], else NaN. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_cone_axis)(MCW_VEC2 u, MCW_T half_angle,
                                                               MCW_VEC3 axis) {
    return MCW_FN(mcw_frame_to_world)(MCW_FN(mcw_frame_from_normal)(axis),
                                      MCW_FN(mcw_square_to_uniform_cone)(u, half_angle));
}

/** Density of mcw_square_to_uniform_cone_axis per unit solid angle (see the cap's). */
static inline MCW_T MCW_FN(mcw_square_to_uniform_cone_axis_pdf)(MCW_VEC3 w, MCW_T half_angle,
                                                                MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw__cap_axis_pdf)(w, MCW_FN(mcw_cone_one_minus_cos)(half_angle), axis));
}

/** Inverse of mcw_square_to_uniform_cone_axis, in [0, 1 - ulp]^2 (see the cap's). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_cone_axis_to_square)(MCW_VEC3 w, MCW_T half_angle,
                                                               MCW_VEC3 axis) {
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw__cap_axis_to_square)(w, MCW_FN(mcw_cone_one_minus_cos)(half_angle), axis));
}
#undef MCW__CONE_ANGLE_SLACK
