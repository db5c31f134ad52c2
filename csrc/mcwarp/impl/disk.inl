/* mcwarp/impl/disk.inl -- body of mcwarp/disk.h for one precision. */

/** Uniform point on the unit disk (density per unit area) by the polar map
 *  r = sqrt(u.x), phi = 2 pi u.y.  PBRT-v4, Sec. A.5.1 (SampleUniformDiskPolar).
 *  u in [0, 1]^2 (clamped; NaN propagates); the point lies in the closed unit disk. */
static inline MCW_VEC2 MCW_FN(mcw_square_to_uniform_disk)(MCW_VEC2 u) {
    MCW_T r = MCW_SQRT(MCW_FN(mcw__clamp01)(u.x));
    MCW_T sn, cs;
    MCW_FN(mcw_sincos_turns)(MCW_FN(mcw__clamp01)(u.y), &sn, &cs);
    return MCW_FN(mcw_make_vec2)(r * cs, r * sn);
}

/** Density of mcw_square_to_uniform_disk per unit area: 1/pi inside the closed unit
 *  disk (widened by 8 ulp so rounded samples on the rim stay inside), 0 outside. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_disk_pdf)(MCW_VEC2 p) {
    return p.x * p.x + p.y * p.y <= 1 + MCW_SUPPORT_SLACK ? MCW_INV_PI : MCW_R(0.0);
}

/** Inverse of mcw_square_to_uniform_disk: u = (r^2, phi / 2pi), in [0, 1 - ulp]^2.
 *  The seam is phi = 0 (u.y wraps from 1 - ulp to 0); the centre maps to (0, 0). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_disk_to_square)(MCW_VEC2 p) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(p.x * p.x + p.y * p.y),
                            MCW_FN(mcw__azimuth_to_unit)(MCW_ATAN2(p.y, p.x)));
}

/* The concentric map, also returning 1 - r^2 of the point exactly as the sample gives
 * it: r = |2v - 1| for the dominant coordinate v, so 1 - r^2 = 4 v (1 - v), computed
 * from v itself (1 - v is exact for v >= 1/2).  The cosine lift needs it: 1 - x^2 - y^2,
 * or 1 - r^2 from the rounded r, cancels at the rim, where 2v - 1 has already lost the
 * low bits of v. */
static inline MCW_VEC2 MCW_FN(mcw__concentric)(MCW_VEC2 u, MCW_T *one_minus_r2) {
    MCW_T ux = MCW_FN(mcw__clamp01)(u.x), uy = MCW_FN(mcw__clamp01)(u.y);
    MCW_T a = 2 * ux - 1, b = 2 * uy - 1;
    /* Branch-free (selects only, so batch loops vectorise).  The dominant coordinate r
     * (|r| >= the other, num) sets the radius; the angle is (pi/4)(num/r) from the x
     * axis when x dominates and pi/2 - (pi/4)(num/r) when y does, so with
     * (s, c) = sin, cos of (pi/4)(num/r) = 2 pi (num/r)/8 the point is r (c, s) or
     * r (s, c): the angle is already reduced, no quadrant logic.  At the centre
     * a = b = 0 the ratio 0/0 becomes 0/1 = 0 (num = 0 whenever r = 0); adding +0
     * turns the product's -0 into +0, and 1 - r^2 = 1 comes from v = 1/2. */
    int x_major = MCW_FABS(a) > MCW_FABS(b);
    MCW_T r = x_major ? a : b;
    MCW_T num = x_major ? b : a;
    MCW_T ratio = num / (r != 0 ? r : MCW_R(1.0));
    MCW_T v = x_major ? ux : uy;
    MCW_T sn, cs;
    *one_minus_r2 = 4 * v * (1 - v);
    MCW_FN(mcw__sincos_small)(MCW_R(0.125) * ratio, &sn, &cs);
    return MCW_FN(mcw_make_vec2)(r * (x_major ? cs : sn) + 0, r * (x_major ? sn : cs) + 0);
}

/** Uniform point on the unit disk (per unit area) by the concentric map, which keeps
 *  strata compact and adjacent squares adjacent.  P. Shirley, K. Chiu, "A Low
 *  Distortion Map Between Disk and Square", JGT 2(3), 1997, in Shirley's later
 *  single-branch form.  The centre u = (0.5, 0.5) is guarded (no 0/0).  u in [0, 1]^2
 *  (clamped; NaN propagates). */
static inline MCW_VEC2 MCW_FN(mcw_square_to_uniform_disk_concentric)(MCW_VEC2 u) {
    MCW_T one_minus_r2;
    return MCW_FN(mcw__concentric)(u, &one_minus_r2);
}

/** Density of mcw_square_to_uniform_disk_concentric per unit area: 1/pi inside the
 *  closed unit disk (8 ulp slack), 0 outside. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_disk_concentric_pdf)(MCW_VEC2 p) {
    return MCW_FN(mcw_square_to_uniform_disk_pdf)(p);
}

/** Inverse of mcw_square_to_uniform_disk_concentric, in [0, 1 - ulp]^2 (Mitsuba 3's
 *  disk_to_square_concentric).  Continuous everywhere (no seam); points outside the
 *  disk are clamped to the square's edge. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_disk_to_square_concentric)(MCW_VEC2 p) {
#if MCW_PREC == 32
    const MCW_T rmax = 3.40282347e+38f; /* the largest finite float */
#else
    const MCW_T rmax = 1.7976931348623157e+308;
#endif
    MCW_T r = MCW_SQRT(p.x * p.x + p.y * p.y);
    MCW_T phi = MCW_ATAN2(p.y, p.x);
    MCW_T a, b;
    /* |p|^2 overflowing (a point far off the disk, |p| > ~1.8e19 in float32) made r = Inf,
     * and phi * r = 0 * Inf a NaN u on the axes (fuzz_warps: (-3.4e38, 0) gave NaN with
     * MCW_OK); the largest finite r clamps to the same edge.  Finite r: the same bits. */
    r = r < rmax ? r : rmax;
    if (phi < -MCW_PI_4) phi += MCW_TWO_PI; /* phi in [-pi/4, 7pi/4) */
    if (phi < MCW_PI_4) {
        a = r;
        b = phi * a / MCW_PI_4;
    } else if (phi < 3 * MCW_PI_4) {
        b = r;
        a = -(phi - MCW_PI_2) * b / MCW_PI_4;
    } else if (phi < 5 * MCW_PI_4) {
        a = -r;
        b = (phi - MCW_PI) * a / MCW_PI_4;
    } else {
        b = -r;
        a = -(phi - 3 * MCW_PI_2) * b / MCW_PI_4;
    }
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)((a + 1) * MCW_R(0.5)),
                            MCW_FN(mcw__clamp_open)((b + 1) * MCW_R(0.5)));
}

/** Uniform point on the unit disk (per unit area) by rejection, the baseline the
 *  warps beat: candidates uniform in [-1, 1]^2 are drawn from `rng` until one falls
 *  inside the open disk (on average 4/pi = 1.27 candidates, 2.55 random numbers).
 *  Candidate coordinates lie on a grid symmetric about 0 (never exactly +-1).  If
 *  `candidates` is not NULL it receives how many candidates were drawn (>= 1).  The
 *  density is mcw_square_to_uniform_disk_pdf.  Not invertible: it is not a warp. */
static inline MCW_VEC2 MCW_FN(mcw_sample_uniform_disk_rejection)(mcw_pcg32 *rng,
                                                                uint32_t *candidates) {
    uint32_t k = 0;
    MCW_T x, y;
    do {
        /* (2 floor(U 2^m) + 1) 2^-m - 1 for m = 24 / 53 bits: symmetric, exact */
        x = 2 * MCW_FN(mcw_pcg32_next)(rng) - 1 + MCW_EPS * MCW_R(0.5);
        y = 2 * MCW_FN(mcw_pcg32_next)(rng) - 1 + MCW_EPS * MCW_R(0.5);
        ++k;
    } while (!(x * x + y * y < 1));
    if (candidates) *candidates = k;
    return MCW_FN(mcw_make_vec2)(x, y);
}
