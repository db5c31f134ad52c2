/* mcwarp/impl/common.inl -- helpers of one precision (see impl/prec_begin.h). */

/** Make a 2-vector. */
static inline MCW_VEC2 MCW_FN(mcw_make_vec2)(MCW_T x, MCW_T y) {
    MCW_VEC2 v;
    v.x = x;
    v.y = y;
    return v;
}

/** Make a 3-vector. */
static inline MCW_VEC3 MCW_FN(mcw_make_vec3)(MCW_T x, MCW_T y, MCW_T z) {
    MCW_VEC3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/** Dot product. */
static inline MCW_T MCW_FN(mcw_dot)(MCW_VEC3 a, MCW_VEC3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* Clamp to [0, 1 - ulp]: the half-open unit interval every inverse returns and every
 * forward map works in.  NaN passes through (both comparisons are false), so bad input
 * stays visible instead of turning into a plausible number. */
static inline MCW_T MCW_FN(mcw__clamp_open)(MCW_T u) {
    return u < 0 ? MCW_R(0.0) : (u > MCW_ONE_MINUS_EPS ? MCW_ONE_MINUS_EPS : u);
}

/* Clamp to [0, 1]; NaN passes through. */
static inline MCW_T MCW_FN(mcw__clamp01)(MCW_T u) {
    return u < 0 ? MCW_R(0.0) : (u > 1 ? MCW_R(1.0) : u);
}

/* An azimuth from atan2 (in [-pi, pi]) as a coordinate in [0, 1 - ulp]. */
static inline MCW_T MCW_FN(mcw__azimuth_to_unit)(MCW_T phi) {
    MCW_T u = phi * MCW_INV_2PI;
    return MCW_FN(mcw__clamp_open)(u < 0 ? u + 1 : u);
}

/* The azimuth 2 pi u of a sample u in [0, 1], taken in (-pi, pi]: u - 1 is exact for
 * u > 0.5 (Sterbenz), and 2 pi (u - 1) has half the rounding error of 2 pi u there, so
 * near u = 1 the direction's small y component keeps its relative precision.  NaN
 * propagates. */
static inline MCW_T MCW_FN(mcw__azimuth)(MCW_T u) {
    MCW_T v = MCW_FN(mcw__clamp01)(u);
    return MCW_TWO_PI * (v > MCW_R(0.5) ? v - 1 : v);
}

/* The direction with azimuth phi, sin(theta) = s and cos(theta) = z about +z. */
static inline MCW_VEC3 MCW_FN(mcw__polar_dir)(MCW_T s, MCW_T z, MCW_T phi) {
    return MCW_FN(mcw_make_vec3)(s * MCW_COS(phi), s * MCW_SIN(phi), z);
}

/* 1 - cos(theta) of a unit direction about +z, without cancellation near the pole:
 * (x^2 + y^2) / (1 + z) in the upper hemisphere, 1 - z (no cancellation) below. */
static inline MCW_T MCW_FN(mcw__one_minus_z)(MCW_VEC3 w) {
    return w.z > 0 ? (w.x * w.x + w.y * w.y) / (1 + w.z) : 1 - w.z;
}

/* sin(theta) from t = 1 - cos(theta), as sqrt(t (2 - t)): no 1 - cos^2 cancellation. */
static inline MCW_T MCW_FN(mcw__sin_from_t)(MCW_T t) {
    MCW_T s2 = t * (2 - t);
    return MCW_SQRT(s2 > 0 ? s2 : MCW_R(0.0));
}

/* Loads and stores between flat arrays and vectors (used by the batch kernels). */
static inline MCW_T MCW_FN(mcw__load1)(const MCW_T *p) { return p[0]; }
static inline MCW_VEC2 MCW_FN(mcw__load2)(const MCW_T *p) { return MCW_FN(mcw_make_vec2)(p[0], p[1]); }
static inline MCW_VEC3 MCW_FN(mcw__load3)(const MCW_T *p) { return MCW_FN(mcw_make_vec3)(p[0], p[1], p[2]); }
static inline void MCW_FN(mcw__store1)(MCW_T *p, MCW_T v) { p[0] = v; }
static inline void MCW_FN(mcw__store2)(MCW_T *p, MCW_VEC2 v) { p[0] = v.x; p[1] = v.y; }
static inline void MCW_FN(mcw__store3)(MCW_T *p, MCW_VEC3 v) { p[0] = v.x; p[1] = v.y; p[2] = v.z; }

/* Input checks of the batch kernels: nonzero when the input is unusable. */
static inline int MCW_FN(mcw__bad_u1)(MCW_T u) { return !(u >= 0 && u <= 1); }
static inline int MCW_FN(mcw__bad_u2)(MCW_VEC2 u) {
    return !(u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1);
}
static inline int MCW_FN(mcw__bad_x1)(MCW_T x) { return !isfinite(x); }
static inline int MCW_FN(mcw__bad_x2)(MCW_VEC2 v) { return !(isfinite(v.x) && isfinite(v.y)); }
static inline int MCW_FN(mcw__bad_x3)(MCW_VEC3 v) {
    return !(isfinite(v.x) && isfinite(v.y) && isfinite(v.z));
}
