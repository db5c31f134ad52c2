/* mcwarp/impl/rectangle.inl -- body of mcwarp/rectangle.h for one precision (see impl/prec_begin.h).
 *
 * Uniform directions in the solid angle of a rectangle: the area-preserving map of
 * C. Urena, M. Fajardo, A. King, "An Area-Preserving Parametrization for Spherical
 * Rectangles", Computer Graphics Forum 32(4) (EGSR 2013), rewritten so that it keeps its
 * accuracy where the textbook forms cancel: small and distant rectangles (1e-8 sr and
 * less), rectangles seen nearly edge-on, viewpoints near the rectangle's plane, in float32
 * as well as float64.
 *
 * The rectangle.  corner s, edges ex and ey, relative to the viewpoint (the origin).  ex and
 * ey must be perpendicular to within |ex.ey| <= 1e-4 |ex||ey|; what is sampled is the exact
 * rectangle with corner s, edge ex and edge ey' = ey - (ex.ey / ex.ex) ex (the part of ey
 * perpendicular to ex: ey itself when the edges are exactly perpendicular), in the plane
 * through s spanned by ex and ey.
 *
 * The local frame.  x along ex, y along ey', z along the plane's normal, oriented so that
 * the rectangle lies at height z > 0: the rectangle is [x0, x1] x [y0, y1] in the plane
 * z = z0.  The preparation (mcw_spherical_rectangle_setup) computes these local coordinates
 * from the exact inputs, scaled by a power of two (exact), with error-free transformations
 * (two-sum, two-product by fma, K-fold compensated sums): x0 = s.ex / |ex|,
 * y0 = s.ey' / |ey'| and z0 = |s.(ex x ey)| / |ex x ey| carry a relative error of a few ulps
 * however the viewpoint sits (z0 = 1e-6 |s| is exact to a few ulps, where the dot product
 * with a rounded normal would keep no digit).  Everything after that works in local
 * coordinates and in forms without cancellation:
 *
 * Solid angle.  The rectangle is cut along the lines x = 0 and y = 0 (through the foot of
 * the viewpoint) into at most four pieces, each inside one quadrant, so every corner vector
 * of a piece has non-negative coordinates.  Each piece is two triangles, whose solid angles
 * are Van Oosterom & Strackee's tan(O/2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| +
 * (b.c)|a|) ("The solid angle of a plane triangle", IEEE Trans. Biomed. Eng. 30(2), 1983):
 * the triple product is z0 times the piece's edge lengths (exact), every dot product is a
 * sum of non-negative terms, so no step cancels.  The half-angles of the (up to eight)
 * triangles add by complex multiplication of (1 - t1 t2, t1 + t2) factors, and one atan2
 * gives the total.  Measured: within 2.3 ulps of a 50-digit reference for unit squares at
 * distances 1 ... 1e4, face-on, oblique and edge-on (viewpoint 1e-6 of the size above the
 * plane), above the centre (6.28 sr) and next to an edge, where the angle-sum form
 * g0 + g1 + g2 + g3 - 2 pi keeps no digit in float32 below about 1e-6 sr (nor in float64
 * seen edge-on).
 *
 * First coordinate.  x_u solves Omega([x0, x_u] x [y0, y1]) = u0 Omega, or for u0 > 1/2
 * Omega([x_u, x1] x [y0, y1]) = (1 - u0) Omega, the sub-rectangle's solid angle computed by
 * the same stable formula (across x = 0 as the precomputed half plus one piece), so the
 * residual is accurate relative to the smaller part: the cdf's flat tails, where the
 * density is 1e-6 of its peak, keep their precision.  Start: Urena's closed form
 *     sin(phi) = sin A / sqrt((b1 - b0)^2 + 4 b0 b1 sin^2(A/2)),   x = z0 tan(phi),
 * phi the angle of the moving edge's plane, A the signed solid angle of [0, x_u] x [y0, y1]
 * (precomputed part plus u0 Omega), b_j = y_j / sqrt(y_j^2 + z0^2) -- where it is reliable:
 * not where A cancels (u0 Omega << |A|) nor where 1 - |sin(phi)| < 64 eps (x_u >> z0, the
 * edge-on case).  There the start is a rational cdf m t / (t + k (1 - t)) on the part of
 * [x0, x1] on one side of x = 0 that holds the sample (exact for a density ~ 1 / (x - c)^2,
 * k^2 the ratio of the end densities).  Then Halley steps, f' = z0 (h1 - h0) / (x^2 + z0^2)
 * and f'' in closed form (its difference y1 / r1^3 - y0 / r0^3 written without
 * cancellation), inside the bracket the residuals' signs give; a step leaving it goes to an
 * end not yet evaluated (the root may be there) or bisects in asinh(x / z0) (geometric far
 * from the foot, arithmetic near it), as does a run of growing steps ("creeping" in a tail).
 * The last step is taken once it is below 2^-14 (float64: 2^-28) of sqrt(x^2 + z0^2) or the
 * residual is at the rounding level of its terms.  Measured on 192 000 samples of 3 000
 * random rectangles (edges 1e-3 ... 1e3, offsets and heights 1e-7 ... 1e4): 0.8 (float32)
 * / 0.9 (float64) residual evaluations per sample on average, 99.9 % within 4, at most 10;
 * with edges 1e-6 ... 1e6 and offsets 1e-12 ... 1e6, at most 29 to the last ulp, and
 * MCW__RECT_MAXIT = 24 still leaves x_u within 2 ulps.  x_u is within 2.2 ulps of
 * max(|x_u|, x1 - x0) of the exact root in all of these (float32 against float64).
 *
 * Second coordinate.  Urena's h_v = h0 + u1 (h1 - h0), h_j = y_j / sqrt(d^2 + y_j^2),
 * d^2 = x_u^2 + z0^2, y_v = h_v d / sqrt(1 - h_v^2), with h1 - h0 computed as a difference
 * of square roots without cancellation, and 1 - h_v^2 = (1 - h_v)(1 + h_v) from
 * 1 -+ h_v = (1 - u1)(1 -+ h0) + u1 (1 -+ h1), where 1 -+ h_j near 0 is d^2 / (r (r + |y|)):
 * sums of non-negative terms, accurate even when h_v is 1 - 1e-12.  Within 3.7 ulps.
 *
 * Directions.  The point (x_u, y_v, z0) is turned into a unit direction by the rounded
 * frame: within 2.3 ulps of 1 (angle and components) of the exact map's, which is all a
 * unit vector can hold (a rectangle 1e-4 rad across is resolved to ~1e-3 of its size in
 * float32, a sliver seen 1e-6 above its plane not at all).  The density is 1 / Omega inside
 * the rectangle's cone widened by an angle of MCW_SUPPORT_SLACK (8 ulps of 1; produced
 * samples lie within 2 ulps of it), so every sample has pdf > 0, and 0 outside.  The
 * inverse meets the direction with the plane -- the hit point and its offsets from the
 * edges, (z0 l.x - x0 l.z) / l.z by Kahan's difference of products -- and evaluates the cdfs
 * by the same stable formulas: where the frame is exact (edges along the axes) within 2 ulps
 * at any distance; else backward stable (exact for a direction within a few ulps of 1 of
 * the given one), so its error in u is eps times the condition number, about the distance
 * in rectangle sizes (1e4 ulps at 1e4).
 *
 * No product of three lengths is formed (ratios instead), and products of small
 * corrections are floored at 2^-60 (float64 2^-510) so no subnormal number appears.
 *
 * Range: finite inputs, non-zero edges perpendicular to 1e-4, the viewpoint off the plane;
 * the height z0 and both edge lengths at least 2^-55 (float32) / 2^-503 (float64) times the
 * power of two just above the largest input coordinate (below that, intermediates would
 * underflow), and the solid angle at least 2^-100 sr (float32, 7.9e-31) / 2^-967 sr
 * (float64), 2^23 ulps above underflow (below it the map was measured to lose up to 1e3
 * ulps).  The setup refuses anything else with MCW_ERR_PARAM - MCW__PID_rectangle and fills
 * the struct with NaN, so that every function returns NaN (the scalar API's convention).
 *
 * The setup's error-free products use fma(), correct whatever the compiler's contraction
 * setting (a software fma where the CPU has none; the setup runs once per rectangle).
 * MCW__RECT_MAXIT (default 24) may be defined before including mcwarp/rectangle.h.
 */

#if MCW_PREC == 32
#define MCW__RECT_CONV 6.1035156e-5f /* 2^-14; Halley: stop when the step is below this of d */
#define MCW__RECT_Z_MIN 2.7755576e-17f /* 2^-55; smallest height z0 (coordinates scaled to <= 1) */
#define MCW__RECT_OMEGA_MIN 7.888609e-31f /* 2^-100; smallest solid angle: 2^23 ulps above underflow */
#define MCW__RECT_FLOOR 8.6736174e-19f /* 2^-60 */
#else
#define MCW__RECT_CONV 3.725290298461914e-9 /* 2^-28 */
#define MCW__RECT_Z_MIN 3.818670454374506e-152 /* 2^-503 */
#define MCW__RECT_OMEGA_MIN 8.016673440035891e-292 /* 2^-967 */
#define MCW__RECT_FLOOR 2.983336292480083e-154 /* 2^-510 */
#endif
#ifndef MCW__RECT_MAXIT
#define MCW__RECT_MAXIT 24 /* residual evaluations per sample, at most */
#endif

/** A rectangle prepared for sampling (mcw_spherical_rectangle_setup): its local frame and
 *  coordinates, solid angle and the constants of the sampling map.  Lengths are in units
 *  of the input scaled by a power of two (so that the largest input coordinate is in
 *  [0.5, 1)); directions do not depend on the scale. */
typedef struct MCW_FN(mcw_spherical_rectangle) {
    MCW_VEC3 ax, ay, az;      /* world directions of the local axes: ex / |ex|, ey' / |ey'|,
                                 and the plane's normal pointing from the viewpoint to it */
    MCW_T x0, x1, y0, y1, z0; /* the rectangle [x0, x1] x [y0, y1] at height z0 > 0 */
    MCW_T wx, wy;             /* its edge lengths |ex|, |ey'| (scaled) */
    MCW_T solid_angle;        /* Omega, in steradians */
    MCW_T pdf;                /* 1 / Omega */
    MCW_T g0, g1;             /* signed solid angles of [0, x0] x Y and [0, x1] x Y */
    MCW_T b0, b1, db;         /* y_j / sqrt(y_j^2 + z0^2) and b1 - b0 */
    MCW_T p0, pm, p1;         /* densities of x_u at x0, 0 and x1 (solid angle per length) */
    MCW_T cx0, sx0, cx1, sx1; /* inward normals of the edge planes x = x0, x = x1, y = y0, */
    MCW_T cy0, sy0, cy1, sy1; /* y = y1: (cx0, 0, -sx0), (-cx1, 0, sx1), (0, cy0, -sy0), ... */
} MCW_FN(mcw_spherical_rectangle);

/* ------------------------------------------------------------------ exact arithmetic */

/* The sum of p[0 .. n-1] (n >= 1) as if computed in three times the working precision and
 * rounded (Ogita, Rump & Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26(6),
 * 2005, SumK with K = 3): two error-free sweeps, then a plain sum.  p is overwritten. */
static inline MCW_T MCW_FN(mcw__rect_sum3)(MCW_T *p, int n) {
    int i, k;
    MCW_T s = 0;
    for (k = 0; k < 2; ++k)
        for (i = 1; i < n; ++i) MCW_FN(mcw__two_sum)(p[i], p[i - 1], &p[i], &p[i - 1]);
    for (i = 0; i < n - 1; ++i) s += p[i];
    return s + p[n - 1];
}

/* The six exact terms of a.b (products and their errors) appended to t at *n. */
static inline void MCW_FN(mcw__rect_dot_terms)(MCW_VEC3 a, MCW_VEC3 b, MCW_T scale, MCW_T *t,
                                               int *n) {
    MCW_FN(mcw__two_prod)(a.x, scale * b.x, &t[*n], &t[*n + 1]);
    MCW_FN(mcw__two_prod)(a.y, scale * b.y, &t[*n + 2], &t[*n + 3]);
    MCW_FN(mcw__two_prod)(a.z, scale * b.z, &t[*n + 4], &t[*n + 5]);
    *n += 6;
}

/* ------------------------------------------------------------------ solid angles */

/* max(t, 2^-60) (float64: 2^-510) for t >= 0: in a product of two small factors that only
 * corrects a term near 1, so that it never forms a subnormal number (a hundred times slower
 * on x86) -- the change, below 2^-120 absolute, is invisible in the sum. */
static inline MCW_T MCW_FN(mcw__rect_floor)(MCW_T t) {
    return t > MCW__RECT_FLOOR ? t : MCW__RECT_FLOOR;
}

/* The complex factor (1 - t1 t2) + i (t1 + t2) whose argument is half the solid angle of
 * the rectangle [a0, a1] x [b0, b1] at height z > 0, for 0 <= a0 <= a1, 0 <= b0 <= b1 (one
 * quadrant about the foot of the viewpoint), with its widths wa = a1 - a0, wb = b1 - b0
 * given accurately.  t1, t2 are tan(O/2) of its triangles (p00, p10, p11) and
 * (p00, p11, p01) by Van Oosterom & Strackee: numerators z wa wb, denominators sums of
 * non-negative terms.  Each O/2 <= pi/4, so t1 t2 <= tan^2(pi/8) and 1 - t1 t2 >= 0.82. */
static inline void MCW_FN(mcw__rect_quadrant)(MCW_T a0, MCW_T a1, MCW_T wa, MCW_T b0, MCW_T b1,
                                              MCW_T wb, MCW_T z, MCW_T *re, MCW_T *im) {
    /* all in ratios of lengths (no product of three lengths, which could underflow) */
    MCW_T z2 = z * z, aa = a0 * a1 + z2;
    MCW_T i00 = 1 / MCW_SQRT(a0 * a0 + b0 * b0 + z2), i10 = 1 / MCW_SQRT(a1 * a1 + b0 * b0 + z2);
    MCW_T i11 = 1 / MCW_SQRT(a1 * a1 + b1 * b1 + z2), i01 = 1 / MCW_SQRT(a0 * a0 + b1 * b1 + z2);
    MCW_T c_00_11 = (aa + b0 * b1) * i00 * i11; /* cosines between corner directions */
    MCW_T d1 = 1 + (aa + b0 * b0) * i00 * i10 + c_00_11 + (a1 * a1 + b0 * b1 + z2) * i10 * i11;
    MCW_T d2 = 1 + c_00_11 + (a0 * a0 + b0 * b1 + z2) * i00 * i01 + (aa + b1 * b1) * i11 * i01;
    MCW_T zr = z * i00;
    MCW_T t1 = zr * (wa * i10) * (wb * i11) / d1, t2 = zr * (wa * i11) * (wb * i01) / d2;
    *re = 1 - MCW_FN(mcw__rect_floor)(t1) * MCW_FN(mcw__rect_floor)(t2);
    *im = t1 + t2;
}

/* The pieces of [lo, hi] (width w = hi - lo) on either side of 0, mirrored to [0, inf):
 * returns their number (1 or 2) and writes (start, end, width) of each. */
static inline int MCW_FN(mcw__rect_split)(MCW_T lo, MCW_T hi, MCW_T w, MCW_T *p) {
    if (lo >= 0) {
        p[0] = lo, p[1] = hi, p[2] = w;
        return 1;
    }
    if (hi <= 0) {
        p[0] = -hi, p[1] = -lo, p[2] = w;
        return 1;
    }
    p[0] = 0, p[1] = hi, p[2] = hi;
    p[3] = 0, p[4] = -lo, p[5] = -lo;
    return 2;
}

/* Solid angle of the rectangle [x0, x1] x [y0, y1] at height z > 0 seen from the origin
 * (widths wx = x1 - x0, wy = y1 - y0 given accurately): the product of the quadrant
 * factors, one atan2.  The half-angles sum to at most pi (the result to at most 2 pi).
 * 0 for an empty rectangle. */
static inline MCW_T MCW_FN(mcw__rect_solid_angle)(MCW_T x0, MCW_T x1, MCW_T wx, MCW_T y0,
                                                  MCW_T y1, MCW_T wy, MCW_T z) {
    MCW_T px[6], py[6], re = 1, im = 0;
    int nx = MCW_FN(mcw__rect_split)(x0, x1, wx, px), ny = MCW_FN(mcw__rect_split)(y0, y1, wy, py);
    int i, j;
    for (i = 0; i < nx; ++i)
        for (j = 0; j < ny; ++j) {
            MCW_T qr, qi, r;
            MCW_FN(mcw__rect_quadrant)(px[3 * i], px[3 * i + 1], px[3 * i + 2], py[3 * j],
                                       py[3 * j + 1], py[3 * j + 2], z, &qr, &qi);
            r = re * qr - MCW_FN(mcw__rect_floor)(im) * MCW_FN(mcw__rect_floor)(qi);
            im = re * qi + im * qr;
            re = r;
        }
    /* arg in [0, pi]; past pi/2 measured from pi/2, away from atan2's cut at pi (a total
     * near 2 pi, im rounded below 0, must not become -2 pi) */
    return re >= 0 ? 2 * MCW_ATAN2(im, re) : MCW_PI + 2 * MCW_ATAN2(-re, im > 0 ? im : MCW_R(0.0));
}

/* h(yb) - h(ya) for h(y) = y / sqrt(d2 + y^2), ya <= yb, w = yb - ya (given accurately),
 * without cancellation: for ya, yb of one sign d2 w (|ya| + |yb|) / (ra rb (|yb| ra + |ya| rb)),
 * else the plain difference (of opposite signs).  ra, rb are sqrt(d2 + y^2), given. */
static inline MCW_T MCW_FN(mcw__rect_dh)(MCW_T ya, MCW_T yb, MCW_T w, MCW_T ra, MCW_T rb, MCW_T d2) {
    MCW_T aa = MCW_FABS(ya), ab = MCW_FABS(yb);
    return (ya >= 0 || yb <= 0) ? d2 / (ra * rb) * (w / (ab * ra + aa * rb)) * (aa + ab)
                                : yb / rb - ya / ra;
}

/* a b - c d to 1.5 ulps (Kahan's algorithm, by fused multiply-adds). */
static inline MCW_T MCW_FN(mcw__rect_dop)(MCW_T a, MCW_T b, MCW_T c, MCW_T d) {
    MCW_T cd = c * d;
    return MCW_FMA(a, b, -cd) + MCW_FMA(-c, d, cd);
}

/* ------------------------------------------------------------------ preparation */

/* The struct filled with NaN (what a refused rectangle gives: NaN from every function). */
static inline void MCW_FN(mcw__rect_fill_nan)(MCW_FN(mcw_spherical_rectangle) *r) {
    MCW_VEC3 n = MCW_FN(mcw_make_vec3)(MCW_NAN, MCW_NAN, MCW_NAN);
    r->ax = r->ay = r->az = n;
    r->x0 = r->x1 = r->y0 = r->y1 = r->z0 = r->wx = r->wy = MCW_NAN;
    r->solid_angle = r->pdf = r->g0 = r->g1 = r->b0 = r->b1 = r->db = MCW_NAN;
    r->p0 = r->pm = r->p1 = MCW_NAN;
    r->cx0 = r->sx0 = r->cx1 = r->sx1 = r->cy0 = r->sy0 = r->cy1 = r->sy1 = MCW_NAN;
}

/* The unit inward normal (c, s) of the plane through the origin and the edge line at
 * coordinate e, height z: c = z / sqrt(z^2 + e^2), s = e / sqrt(z^2 + e^2). */
static inline void MCW_FN(mcw__rect_edge_normal)(MCW_T e, MCW_T z, MCW_T *c, MCW_T *s) {
    MCW_T n = MCW_SQRT(z * z + e * e);
    *c = z / n;
    *s = e / n;
}

/* The density of x_u (solid angle per unit length of x) at x: z0 (h1 - h0) / (x^2 + z0^2). */
static inline MCW_T MCW_FN(mcw__rect_density_x)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_T x) {
    MCW_T d2 = x * x + r->z0 * r->z0;
    return r->z0 * MCW_FN(mcw__rect_dh)(r->y0, r->y1, r->wy, MCW_SQRT(d2 + r->y0 * r->y0),
                                         MCW_SQRT(d2 + r->y1 * r->y1), d2) / d2;
}

/* Scale v by a power of two (exact) to a largest coordinate in [0.5, 1); *k receives the
 * exponent that undoes it (v_original = v 2^k).  0 for a zero vector. */
static inline int MCW_FN(mcw__rect_unit_scale)(MCW_VEC3 *v, int *k) {
    MCW_T m = MCW_FABS(v->x);
    m = MCW_FABS(v->y) > m ? MCW_FABS(v->y) : m;
    m = MCW_FABS(v->z) > m ? MCW_FABS(v->z) : m;
    if (!(m > 0)) return 0;
    (void)MCW_FREXP(m, k);
    v->x = MCW_LDEXP(v->x, -*k), v->y = MCW_LDEXP(v->y, -*k), v->z = MCW_LDEXP(v->z, -*k);
    return 1;
}

/** Prepare the rectangle with the given corner and edges (relative to the viewpoint) for
 *  sampling: the local frame, the local coordinates computed to a few ulps by error-free
 *  transformations, the solid angle and the constants of the map (see the top of
 *  mcwarp/impl/rectangle.inl).  Prepare a light once per shading point and sample it many
 *  times.  Returns MCW_OK, or MCW_ERR_PARAM - MCW__PID_rectangle (and *out filled with NaN)
 *  when a value is not finite, an edge is zero, the edges are not perpendicular to within
 *  |ex.ey| <= 1e-4 |ex||ey|, the viewpoint lies in the rectangle's plane, the height or an
 *  edge is below 2^-55 (float32) / 2^-503 (float64) of the coordinate scale, or the solid
 *  angle is below 2^-100 / 2^-967 sr.  Not exactly perpendicular edges: the rectangle of
 *  edges ex and ey' = ey - (ex.ey / ex.ex) ex is sampled (ey itself when they are). */
static inline int MCW_FN(mcw_spherical_rectangle_setup)(MCW_VEC3 corner, MCW_VEC3 edge_x,
                                                        MCW_VEC3 edge_y,
                                                        MCW_FN(mcw_spherical_rectangle) *out) {
    const int refused = (int)MCW_ERR_PARAM - (int)MCW__PID_rectangle;
    MCW_FN(mcw_spherical_rectangle) r;
    MCW_T v[9], m = 0, scale, t[24], c, exx, eyy, exy, lx, wy, nn, h, x0, x1, y0, y1, z0, e[4];
    MCW_VEC3 s, ex, ey, nh;
    int i, n, k, expo, kx, ky;
    if (!out) return refused;
    MCW_FN(mcw__rect_fill_nan)(out);
    v[0] = corner.x, v[1] = corner.y, v[2] = corner.z;
    v[3] = edge_x.x, v[4] = edge_x.y, v[5] = edge_x.z;
    v[6] = edge_y.x, v[7] = edge_y.y, v[8] = edge_y.z;
    for (i = 0; i < 9; ++i) {
        if (!isfinite(v[i])) return refused;
        m = MCW_FABS(v[i]) > m ? MCW_FABS(v[i]) : m;
    }
    if (!(m > 0)) return refused;
    /* scale by a power of two (exact) so that the largest coordinate is in [0.5, 1) */
    (void)MCW_FREXP(m, &expo);
    scale = MCW_LDEXP(MCW_R(1.0), -expo);
    for (i = 0; i < 9; ++i) v[i] *= scale;
    s = MCW_FN(mcw_make_vec3)(v[0], v[1], v[2]);
    ex = MCW_FN(mcw_make_vec3)(v[3], v[4], v[5]);
    ey = MCW_FN(mcw_make_vec3)(v[6], v[7], v[8]);

    /* the edges scaled on their own (by powers of two) to a largest coordinate in [0.5, 1):
     * their products, and the error terms of the expansions, stay normal numbers */
    if (!(MCW_FN(mcw__rect_unit_scale)(&ex, &kx) && MCW_FN(mcw__rect_unit_scale)(&ey, &ky)))
        return refused;
    exx = MCW_FN(mcw_dot)(ex, ex);
    eyy = MCW_FN(mcw_dot)(ey, ey);
    n = 0;
    MCW_FN(mcw__rect_dot_terms)(ex, ey, MCW_R(1.0), t, &n);
    exy = MCW_FN(mcw__rect_sum3)(t, n);
    if (!(MCW_FABS(exy) <= MCW_R(1e-4) * MCW_SQRT(exx) * MCW_SQRT(eyy))) return refused;
    lx = MCW_SQRT(exx);
    c = exy / exx;                    /* ey' = ey - c ex */
    wy = MCW_SQRT(eyy - c * exy);     /* |ey'|, c exy <= 1e-8 eyy: no cancellation */

    /* N = ex x ey, each component an exact four-term expansion; h = s.N from 24 terms */
    n = 0;
    {
        const MCW_T a[3] = {ex.x, ex.y, ex.z}, b[3] = {ey.x, ey.y, ey.z}, sv[3] = {s.x, s.y, s.z};
        MCW_T comp[3];
        for (i = 0; i < 3; ++i) {
            int j = (i + 1) % 3, l = (i + 2) % 3;
            MCW_FN(mcw__two_prod)(a[j], b[l], &e[0], &e[1]);
            MCW_FN(mcw__two_prod)(-a[l], b[j], &e[2], &e[3]);
            for (k = 0; k < 4; ++k) MCW_FN(mcw__two_prod)(sv[i], e[k], &t[n + 2 * k], &t[n + 2 * k + 1]);
            n += 8;
            comp[i] = MCW_FN(mcw__rect_sum3)(e, 4);
        }
        nh = MCW_FN(mcw_make_vec3)(comp[0], comp[1], comp[2]);
    }
    h = MCW_FN(mcw__rect_sum3)(t, n);
    nn = MCW_SQRT(MCW_FN(mcw_dot)(nh, nh));
    z0 = MCW_FABS(h) / nn;
    /* x0 = s.ex / |ex|, y0 = (s.ey - c s.ex) / |ey'| */
    n = 0;
    MCW_FN(mcw__rect_dot_terms)(s, ex, MCW_R(1.0), t, &n);
    x0 = MCW_FN(mcw__rect_sum3)(t, n) / lx;
    n = 0;
    MCW_FN(mcw__rect_dot_terms)(s, ey, MCW_R(1.0), t, &n);
    MCW_FN(mcw__rect_dot_terms)(s, ex, -c, t, &n);
    y0 = MCW_FN(mcw__rect_sum3)(t, n) / wy;
    /* x1 = (s + ex).ex / |ex| and y1 = (s + ey').ey' / |ey'| from the exact terms too (not
     * x0 + |ex|, whose rounding, eps |x0|, is large next to a small x1) */
    n = 0;
    MCW_FN(mcw__rect_dot_terms)(s, ex, MCW_R(1.0), t, &n);
    MCW_FN(mcw__rect_dot_terms)(ex, ex, MCW_LDEXP(MCW_R(1.0), kx), t, &n);
    x1 = MCW_FN(mcw__rect_sum3)(t, n) / lx;
    n = 0;
    MCW_FN(mcw__rect_dot_terms)(s, ey, MCW_R(1.0), t, &n);
    MCW_FN(mcw__rect_dot_terms)(s, ex, -c, t, &n);
    MCW_FN(mcw__rect_dot_terms)(ey, ey, MCW_LDEXP(MCW_R(1.0), ky), t, &n);
    MCW_FN(mcw__rect_dot_terms)(ex, ey, -c * MCW_LDEXP(MCW_R(1.0), ky), t, &n);
    y1 = MCW_FN(mcw__rect_sum3)(t, n) / wy;

    r.ax = MCW_FN(mcw_make_vec3)(ex.x / lx, ex.y / lx, ex.z / lx);
    r.ay = MCW_FN(mcw_make_vec3)((ey.x - c * ex.x) / wy, (ey.y - c * ex.y) / wy,
                                 (ey.z - c * ex.z) / wy);
    nn = h > 0 ? nn : -nn;
    r.az = MCW_FN(mcw_make_vec3)(nh.x / nn, nh.y / nn, nh.z / nn);
    /* the edge lengths back in the common scale */
    lx = MCW_LDEXP(lx, kx);
    wy = MCW_LDEXP(wy, ky);
    if (!(z0 >= MCW__RECT_Z_MIN && lx >= MCW__RECT_Z_MIN && wy >= MCW__RECT_Z_MIN &&
          isfinite(x0) && isfinite(y0) && isfinite(x1) && isfinite(y1)))
        return refused;
    r.x0 = x0, r.x1 = x1, r.wx = lx;
    r.y0 = y0, r.y1 = y1, r.wy = wy;
    r.z0 = z0;
    r.solid_angle = MCW_FN(mcw__rect_solid_angle)(r.x0, r.x1, r.wx, r.y0, r.y1, r.wy, z0);
    r.pdf = 1 / r.solid_angle;
    if (!(r.solid_angle >= MCW__RECT_OMEGA_MIN && isfinite(r.pdf))) return refused;
    /* constants of the sampling map */
    r.g0 = x0 >= 0 ? MCW_FN(mcw__rect_solid_angle)(0, x0, x0, r.y0, r.y1, wy, z0)
                   : -MCW_FN(mcw__rect_solid_angle)(x0, 0, -x0, r.y0, r.y1, wy, z0);
    r.g1 = r.x1 >= 0 ? MCW_FN(mcw__rect_solid_angle)(0, r.x1, r.x1, r.y0, r.y1, wy, z0)
                     : -MCW_FN(mcw__rect_solid_angle)(r.x1, 0, -r.x1, r.y0, r.y1, wy, z0);
    {
        MCW_T q0 = MCW_SQRT(r.y0 * r.y0 + z0 * z0), q1 = MCW_SQRT(r.y1 * r.y1 + z0 * z0);
        r.b0 = r.y0 / q0;
        r.b1 = r.y1 / q1;
        r.db = MCW_FN(mcw__rect_dh)(r.y0, r.y1, wy, q0, q1, z0 * z0);
    }
    r.p0 = MCW_FN(mcw__rect_density_x)(&r, r.x0);
    r.pm = MCW_FN(mcw__rect_density_x)(&r, 0);
    r.p1 = MCW_FN(mcw__rect_density_x)(&r, r.x1);
    MCW_FN(mcw__rect_edge_normal)(r.x0, z0, &r.cx0, &r.sx0);
    MCW_FN(mcw__rect_edge_normal)(r.x1, z0, &r.cx1, &r.sx1);
    MCW_FN(mcw__rect_edge_normal)(r.y0, z0, &r.cy0, &r.sy0);
    MCW_FN(mcw__rect_edge_normal)(r.y1, z0, &r.cy1, &r.sy1);
    *out = r;
    return MCW_OK;
}

/* Validate a rectangle for the batch kernels (9 values: corner, edge_x, edge_y) and
 * prepare it: nonzero when mcw_spherical_rectangle_setup refuses it. */
static inline int MCW_FN(mcw__param_rectangle)(const MCW_T *in, MCW_FN(mcw_spherical_rectangle) *out) {
    if (!in) return 1;
    return MCW_FN(mcw_spherical_rectangle_setup)(MCW_FN(mcw_make_vec3)(in[0], in[1], in[2]),
                                                 MCW_FN(mcw_make_vec3)(in[3], in[4], in[5]),
                                                 MCW_FN(mcw_make_vec3)(in[6], in[7], in[8]),
                                                 out) != MCW_OK;
}

/* ------------------------------------------------------------------ the map */

/* Solid angle of [x0, x] x [y0, y1] (dx = x - x0, accurate) and of [x, x1] x [y0, y1]
 * (dx = x1 - x): across x = 0 the precomputed part beyond 0 (-g0 or g1) plus one piece. */
static inline MCW_T MCW_FN(mcw__rect_cdf_lo)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_T x,
                                             MCW_T dx) {
    return r->x0 < 0 && x > 0
               ? MCW_FN(mcw__rect_solid_angle)(0, x, x, r->y0, r->y1, r->wy, r->z0) - r->g0
               : MCW_FN(mcw__rect_solid_angle)(r->x0, x, dx, r->y0, r->y1, r->wy, r->z0);
}
static inline MCW_T MCW_FN(mcw__rect_cdf_hi)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_T x,
                                             MCW_T dx) {
    return r->x1 > 0 && x < 0
               ? MCW_FN(mcw__rect_solid_angle)(x, 0, -x, r->y0, r->y1, r->wy, r->z0) + r->g1
               : MCW_FN(mcw__rect_solid_angle)(x, r->x1, dx, r->y0, r->y1, r->wy, r->z0);
}

/* asinh(t) for any finite t (log1p form; log(2 |t|) beyond 2^20). */
static inline MCW_T MCW_FN(mcw__rect_asinh)(MCW_T t) {
    MCW_T a = MCW_FABS(t);
    MCW_T s = a > MCW_R(1048576.0 /* 2^20 */) ? MCW_LOG(a) + MCW_R(0.693147180559945309417)
                                : MCW_LOG1P(a + a * a / (1 + MCW_SQRT(1 + a * a)));
    return MCW_COPYSIGN(s, t);
}

/* The midpoint of [lo, hi] in the variable asinh(x / z): the geometric mean far from the
 * foot of the viewpoint (|x| >> z, where the density falls as a power of |x|), the
 * arithmetic one near it; the arithmetic one if that rounds to an end. */
static inline MCW_T MCW_FN(mcw__rect_mid)(MCW_T lo, MCW_T hi, MCW_T z) {
    MCW_T s = MCW_R(0.5) * (MCW_FN(mcw__rect_asinh)(lo / z) + MCW_FN(mcw__rect_asinh)(hi / z));
    MCW_T m = z * MCW_R(0.5) * (MCW_EXPM1(s) - MCW_EXPM1(-s));
    return m > lo && m < hi ? m : MCW_R(0.5) * (lo + hi);
}

/* Offset from the start of an interval of width w, mass m, whose cdf is modelled as the
 * rational C(t) = m t / (t + k (1 - t)) (exact for a density ~ 1 / (x - c)^2, uniform when
 * k = 1), k^2 the ratio of the densities at the end and the start, at the mass c0 <= m. */
static inline MCW_T MCW_FN(mcw__rect_rational)(MCW_T w, MCW_T m, MCW_T c0, MCW_T p_start,
                                               MCW_T p_end) {
    MCW_T c = c0 / m, k = MCW_SQRT(p_end) / MCW_SQRT(p_start);
    return w * (c * k / (1 - c + c * k));
}

/* The start of the x_u search away from the closed form's range: the rational model on the
 * part of [x0, x1] on one side of 0 (where the density is monotone) holding the sample;
 * mass is the solid angle from x0 (upper = 0) or from x1 (upper = 1). */
static inline MCW_T MCW_FN(mcw__rect_guess)(const MCW_FN(mcw_spherical_rectangle) *r, int upper,
                                            MCW_T mass) {
    if (r->x0 >= 0 || r->x1 <= 0)
        return upper ? r->x1 - MCW_FN(mcw__rect_rational)(r->wx, r->solid_angle, mass, r->p1, r->p0)
                     : r->x0 + MCW_FN(mcw__rect_rational)(r->wx, r->solid_angle, mass, r->p0, r->p1);
    if (upper)
        return mass <= r->g1 ? r->x1 - MCW_FN(mcw__rect_rational)(r->x1, r->g1, mass, r->p1, r->pm)
                             : -MCW_FN(mcw__rect_rational)(-r->x0, -r->g0, mass - r->g1, r->pm, r->p0);
    return mass <= -r->g0 ? r->x0 + MCW_FN(mcw__rect_rational)(-r->x0, -r->g0, mass, r->p0, r->pm)
                          : MCW_FN(mcw__rect_rational)(r->x1, r->g1, mass + r->g0, r->pm, r->p1);
}

/* x_u of the sample u0 in [0, 1 - ulp]: the root of the stable residual by Halley steps
 * from Urena's closed form (see the top of this file).  Result in [x0, x1]. */
static inline MCW_T MCW_FN(mcw__rect_sample_x)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_T u0) {
    const MCW_T z = r->z0, z2 = r->z0 * r->z0, y0 = r->y0, y1 = r->y1;
    const int upper = u0 > MCW_R(0.5);
    const MCW_T rest = (1 - u0) * r->solid_angle; /* 1 - u0 is exact for u0 >= 1/2 */
    const MCW_T target = u0 * r->solid_angle;
    const MCW_T mass = upper ? rest : target; /* the solid angle the residual compares */
    MCW_T lo = r->x0, hi = r->x1, x, a, sh, ch, dn, sg, step_prev = 0;
    int it, lo_open = 1, hi_open = 1;
    if (!(target > 0)) return target == target ? r->x0 : target; /* u0 = 0; NaN */
    /* start: Urena's closed form, sin(phi) from A = signed solid angle of [0, x_u] x Y */
    a = upper ? r->g1 - rest : r->g0 + target;
    MCW_FN(mcw_sincos_turns)(a * MCW_INV_4PI, &sh, &ch);
    dn = r->db * r->db + 4 * r->b0 * r->b1 * sh * sh;
    sg = 2 * sh * ch / MCW_SQRT(dn);
    /* reliable unless sin(phi) is near 1 or A cancels (A = g +- m with m << |g|) */
    if (dn > 0 && MCW_FABS(sg) <= 1 - 64 * MCW_EPS &&
        mass >= 64 * MCW_EPS * MCW_FABS(upper ? r->g1 : r->g0)) {
        x = z * sg / MCW_SQRT((1 - sg) * (1 + sg));
    } else { /* x_u >> z0, where 1 - sin^2 phi cancels: a rational cdf matching the densities
              * at the ends of the half (x < 0 or x > 0) the sample lies in */
        x = MCW_FN(mcw__rect_guess)(r, upper, mass);
    }
    x = x > lo ? (x < hi ? x : hi) : lo; /* NaN goes to lo */
    for (it = 0; it < MCW__RECT_MAXIT; ++it) {
        MCW_T f = upper ? rest - MCW_FN(mcw__rect_cdf_hi)(r, x, r->x1 - x)
                        : MCW_FN(mcw__rect_cdf_lo)(r, x, x - r->x0) - target;
        MCW_T d2, r0, r1, g, gp, nu, kappa, xn;
        int converged;
        if (f < 0) lo = x, lo_open = 0;
        else if (f > 0) hi = x, hi_open = 0;
        else break;
        /* f' = z g / d2 with g = h1 - h0; f'' / f' = g' / g - 2 x / d2 */
        d2 = x * x + z2;
        r0 = MCW_SQRT(d2 + y0 * y0);
        r1 = MCW_SQRT(d2 + y1 * y1);
        g = MCW_FN(mcw__rect_dh)(y0, y1, r->wy, r0, r1, d2);
        /* g' = -x (y1 / r1^3 - y0 / r0^3), the difference written without cancellation:
         * y1 / r1^3 - y0 / r0^3 = g / r1^2 - h0 wy (y0 + y1) / (r0^2 r1^2) */
        gp = -x * (g / (r1 * r1) - (y0 / r0) * (r->wy / (r0 * r0)) * ((y0 + y1) / (r1 * r1)));
        nu = f / (z * g) * d2;               /* -(Newton step) */
        kappa = gp / g - 2 * x / d2;         /* f'' / f' */
        xn = x - nu / (1 - MCW_R(0.5) * nu * kappa);
        /* done after this step if it is below an ulp (error ~ step^3 / d^2) or f is at
         * the rounding level of its terms */
        converged = MCW_FABS(xn - x) <= MCW__RECT_CONV * MCW_SQRT(d2) ||
                    MCW_FABS(f) <= 4 * MCW_EPS * mass;
        if (!(xn >= lo && xn <= hi)) {
            /* outside the bracket: to an end of [x0, x1] not yet evaluated (the root may be
             * there, e.g. for u0 -> 0), else (or for NaN) bisect */
            if (xn < lo && lo_open) xn = lo;
            else if (xn > hi && hi_open) xn = hi;
            else xn = MCW_FN(mcw__rect_mid)(lo, hi, z);
            converged = 0;
        } else if ((xn - x) * step_prev > 0 && MCW_FABS(xn - x) > MCW_FABS(step_prev) &&
                   MCW_FABS(xn - x) < MCW_R(0.125) * (hi - lo)) {
            /* creeping: growing steps, each a small part of the bracket (a start
             * decades away from the root in a tail of the density): bisect */
            xn = MCW_FN(mcw__rect_mid)(lo, hi, z);
            converged = 0;
        }
        step_prev = xn - x;
        converged |= xn == x;
        x = xn;
        if (converged) break;
    }
    return x;
}

/* y_v of the sample u1 in [0, 1 - ulp] on the line x = x_u: h_v = h0 + u1 (h1 - h0),
 * y_v = h_v d / sqrt((1 - h_v)(1 + h_v)) with 1 -+ h_v as sums of non-negative terms. */
static inline MCW_T MCW_FN(mcw__rect_sample_y)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_T x,
                                               MCW_T u1) {
    const MCW_T y0 = r->y0, y1 = r->y1;
    MCW_T d2 = x * x + r->z0 * r->z0;
    MCW_T r0 = MCW_SQRT(d2 + y0 * y0), r1 = MCW_SQRT(d2 + y1 * y1);
    MCW_T h0 = y0 / r0, h1 = y1 / r1, v = 1 - u1;
    /* 1 - h and 1 + h: d2 / (r (r + |y|)) on the side where they are small */
    MCW_T m0 = y0 > 0 ? d2 / (r0 * (r0 + y0)) : 1 - h0;
    MCW_T p0 = y0 < 0 ? d2 / (r0 * (r0 - y0)) : 1 + h0;
    MCW_T m1 = y1 > 0 ? d2 / (r1 * (r1 + y1)) : 1 - h1;
    MCW_T p1 = y1 < 0 ? d2 / (r1 * (r1 - y1)) : 1 + h1;
    MCW_T dh = MCW_FN(mcw__rect_dh)(y0, y1, r->wy, r0, r1, d2);
    MCW_T hv = y1 <= 0 ? h1 - v * dh : h0 + u1 * dh;
    MCW_T y = hv * MCW_SQRT(d2) / MCW_SQRT((v * m0 + u1 * m1) * (v * p0 + u1 * p1));
    return y > y0 ? (y < y1 ? y : y1) : (y == y ? y0 : y);
}

/* Local coordinates of a world direction (rounded frame). */
static inline MCW_VEC3 MCW_FN(mcw__rect_local)(const MCW_FN(mcw_spherical_rectangle) *r, MCW_VEC3 w) {
    return MCW_FN(mcw_make_vec3)(MCW_FN(mcw_dot)(w, r->ax), MCW_FN(mcw_dot)(w, r->ay),
                                 MCW_FN(mcw_dot)(w, r->az));
}

/** Uniform direction in the solid angle of a rectangle (density per unit solid angle
 *  1 / Omega, see mcw_square_to_spherical_rectangle_pdf), by the area-preserving map of
 *  C. Urena, M. Fajardo, A. King, "An Area-Preserving Parametrization for Spherical
 *  Rectangles", EGSR 2013: u.x sets the position along edge_x by the solid-angle cdf, u.y
 *  the position along edge_y' given it; u = (0, 0) is the corner.  Computed without
 *  cancellation for rectangles of any size and distance and viewpoints near the plane (see
 *  the top of mcwarp/impl/rectangle.inl): the direction is within a few ulps of 1 of the
 *  exact map's.  The rectangle must be prepared by mcw_spherical_rectangle_setup (a refused
 *  one gives NaN).  u in [0, 1]^2, clamped to [0, 1 - ulp]; NaN propagates. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_spherical_rectangle)(MCW_VEC2 u,
                                                                 MCW_FN(mcw_spherical_rectangle) rectangle) {
    const MCW_FN(mcw_spherical_rectangle) *r = &rectangle;
    MCW_T x = MCW_FN(mcw__rect_sample_x)(r, MCW_FN(mcw__clamp_open)(u.x));
    MCW_T y = MCW_FN(mcw__rect_sample_y)(r, x, MCW_FN(mcw__clamp_open)(u.y));
    MCW_T inv = 1 / MCW_SQRT(x * x + y * y + r->z0 * r->z0);
    MCW_T lx = x * inv, ly = y * inv, lz = r->z0 * inv;
    return MCW_FN(mcw_make_vec3)(lx * r->ax.x + ly * r->ay.x + lz * r->az.x,
                                 lx * r->ax.y + ly * r->ay.y + lz * r->az.y,
                                 lx * r->ax.z + ly * r->ay.z + lz * r->az.z);
}

/** Density of mcw_square_to_spherical_rectangle per unit solid angle: 1 / Omega for
 *  directions w in the rectangle's cone widened by an angle of MCW_SUPPORT_SLACK (8 ulps of
 *  1; a produced sample is within a few ulps of it, so every sample has pdf > 0), else 0:
 *  the test is n.w >= -slack |w| for the unit inward normals n of the four edge planes.
 *  Omega was computed by the setup (see the top of mcwarp/impl/rectangle.inl).  NaN for a
 *  refused rectangle. */
static inline MCW_T MCW_FN(mcw_square_to_spherical_rectangle_pdf)(MCW_VEC3 w,
                                                                  MCW_FN(mcw_spherical_rectangle) rectangle) {
    const MCW_FN(mcw_spherical_rectangle) *r = &rectangle;
    MCW_VEC3 l = MCW_FN(mcw__rect_local)(r, w);
    MCW_T len = MCW_SQRT(l.x * l.x + l.y * l.y + l.z * l.z);
    MCW_T slack = -MCW_SUPPORT_SLACK * len;
    int inside = len > 0 && r->cx0 * l.x - r->sx0 * l.z >= slack &&
                 r->sx1 * l.z - r->cx1 * l.x >= slack && r->cy0 * l.y - r->sy0 * l.z >= slack &&
                 r->sy1 * l.z - r->cy1 * l.y >= slack;
    return MCW_FN(mcw__unit_pdf)(w, inside ? r->pdf : (r->pdf == r->pdf ? MCW_R(0.0) : MCW_NAN));
}

/** Inverse of mcw_square_to_spherical_rectangle: u in [0, 1 - ulp]^2 from the point where w
 *  meets the rectangle's plane (clamped to the rectangle; directions away from the plane go
 *  to the nearest edge), u.x = Omega([x0, x] x Y) / Omega or 1 - Omega([x, x1] x Y) / Omega,
 *  u.y = (h(y) - h0) / (h1 - h0), by the same stable formulas as the forward map.  Backward
 *  stable: the exact inverse of a direction within a few ulps of 1 of w, so its error in u
 *  is about eps / (the rectangle's angular size across w), e.g. 1e4 ulps for a unit square
 *  1e4 away.  NaN for a refused rectangle. */
static inline MCW_VEC2 MCW_FN(mcw_spherical_rectangle_to_square)(MCW_VEC3 w,
                                                                 MCW_FN(mcw_spherical_rectangle) rectangle) {
    const MCW_FN(mcw_spherical_rectangle) *r = &rectangle;
    MCW_VEC3 l = MCW_FN(mcw__rect_local)(r, w);
    MCW_T x, y, dx0, dx1, dy0, dy1, a, d2, r0, r1, ry, g, u0, u1;
    /* the hit point, accurate relative to its size (near the foot of the viewpoint), and its
     * offsets from the edges, accurate relative to theirs: (z0 l.x - x0 l.z) / l.z, ... */
    if (l.z > 0) {
        x = r->z0 * l.x / l.z;
        y = r->z0 * l.y / l.z;
        dx0 = MCW_FN(mcw__rect_dop)(r->z0, l.x, r->x0, l.z) / l.z;
        dx1 = MCW_FN(mcw__rect_dop)(r->x1, l.z, r->z0, l.x) / l.z;
        dy0 = MCW_FN(mcw__rect_dop)(r->z0, l.y, r->y0, l.z) / l.z;
        dy1 = MCW_FN(mcw__rect_dop)(r->y1, l.z, r->z0, l.y) / l.z;
    } else { /* parallel to the plane or away from it: the edge it points at */
        dx0 = l.x > 0 ? r->wx : 0, dx1 = l.x > 0 ? 0 : r->wx, x = l.x > 0 ? r->x1 : r->x0;
        dy0 = l.y > 0 ? r->wy : 0, dy1 = l.y > 0 ? 0 : r->wy, y = l.y > 0 ? r->y1 : r->y0;
    }
    /* clamped to the rectangle */
    if (!(dx0 > 0)) x = r->x0, dx0 = 0, dx1 = r->wx;
    if (!(dx1 > 0)) x = r->x1, dx1 = 0, dx0 = r->wx;
    if (!(dy0 > 0)) y = r->y0, dy0 = 0, dy1 = r->wy;
    if (!(dy1 > 0)) y = r->y1, dy1 = 0, dy0 = r->wy;
    a = MCW_FN(mcw__rect_cdf_lo)(r, x, dx0);
    u0 = a <= MCW_R(0.5) * r->solid_angle
             ? a / r->solid_angle
             : 1 - MCW_FN(mcw__rect_cdf_hi)(r, x, dx1) / r->solid_angle;
    d2 = x * x + r->z0 * r->z0;
    r0 = MCW_SQRT(d2 + r->y0 * r->y0);
    r1 = MCW_SQRT(d2 + r->y1 * r->y1);
    ry = MCW_SQRT(d2 + y * y);
    g = MCW_FN(mcw__rect_dh)(r->y0, r->y1, r->wy, r0, r1, d2);
    a = MCW_FN(mcw__rect_dh)(r->y0, y, dy0, r0, ry, d2);
    u1 = a <= MCW_R(0.5) * g ? a / g : 1 - MCW_FN(mcw__rect_dh)(y, r->y1, dy1, ry, r1, d2) / g;
    u0 = w.x == w.x && w.y == w.y && w.z == w.z ? u0 : MCW_NAN; /* NaN propagates */
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(u0), MCW_FN(mcw__clamp_open)(u1)));
}

#undef MCW__RECT_CONV
#undef MCW__RECT_Z_MIN
#undef MCW__RECT_OMEGA_MIN
#undef MCW__RECT_FLOOR
