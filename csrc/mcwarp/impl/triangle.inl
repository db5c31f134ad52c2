/* mcwarp/impl/triangle.inl -- body of mcwarp/triangle.h for one precision (see impl/prec_begin.h).
 *
 * Three warps:
 *   square_to_uniform_triangle      u -> barycentrics (b0, b1) of the reference triangle
 *                                   b0, b1 >= 0, b0 + b1 <= 1 (Heitz 2019), area measure
 *   square_to_uniform_triangle_3d   u -> a uniform point of a triangle in space (the same map)
 *   square_to_spherical_triangle    u -> a uniform direction in the spherical triangle a
 *                                   triangle subtends at the origin (Arvo 1995), solid angle
 *
 * The two triangle parameters are structs that a setup function prepares once per
 * triangle (mcw_triangle_setup, mcw_spherical_triangle_setup); the batch kernels call it
 * once per call through the validators mcw__param_vertices / mcw__param_triangle.  A
 * struct whose setup failed holds NaNs, so every scalar function then returns NaN.
 *
 * Accurate arithmetic in the setup only: fma-based products (Kahan's difference of
 * products; Ogita-Rump-Oishi Dot2; TwoSum; double-word sums and square roots) for the
 * normals, the triple product and the solid angle's denominator, computed as if in twice
 * the working precision and rounded once.  The per-sample functions use plain
 * arithmetic (no fma: without hardware FMA, C99 fma() is a slow library call) and
 * branch-free selects, so the float32 batch loops vectorise.
 *
 * Coordinates of the spherical map: u.x is the position along the arc from the vertex B
 * (Arvo's second coordinate), u.y the area fraction (his first), so that u.x = 0 is the
 * map's pole, as in every polar map of the library (the pole's other coordinate is
 * ill-conditioned there; the C tests compare it only away from u.x = 0).
 */

/* ------------------------------------------------------------------ vector helpers */

static inline MCW_VEC3 MCW_FN(mcw__add3)(MCW_VEC3 a, MCW_VEC3 b) {
    return MCW_FN(mcw_make_vec3)(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline MCW_VEC3 MCW_FN(mcw__sub3)(MCW_VEC3 a, MCW_VEC3 b) {
    return MCW_FN(mcw_make_vec3)(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline MCW_VEC3 MCW_FN(mcw__scale3)(MCW_VEC3 a, MCW_T s) {
    return MCW_FN(mcw_make_vec3)(a.x * s, a.y * s, a.z * s);
}
static inline MCW_VEC3 MCW_FN(mcw__cross3)(MCW_VEC3 a, MCW_VEC3 b) {
    return MCW_FN(mcw_make_vec3)(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline MCW_T MCW_FN(mcw__norm3)(MCW_VEC3 a) { return MCW_SQRT(MCW_FN(mcw_dot)(a, a)); }
static inline int MCW_FN(mcw__finite3)(MCW_VEC3 a) {
    return isfinite(a.x) && isfinite(a.y) && isfinite(a.z);
}
static inline MCW_T MCW_FN(mcw__max_abs3)(MCW_VEC3 a) {
    MCW_T m = MCW_FABS(a.x);
    m = MCW_FABS(a.y) > m ? MCW_FABS(a.y) : m;
    return MCW_FABS(a.z) > m ? MCW_FABS(a.z) : m;
}

/* a b - c d with at most about one ulp of error, whatever the cancellation (Kahan's
 * algorithm; C.-P. Jeannerod, N. Louvet, J.-M. Muller, "Further analysis of Kahan's
 * algorithm for the accurate computation of 2x2 determinants", Math. Comp. 82, 2013:
 * relative error <= 2u). */
static inline MCW_T MCW_FN(mcw__diff_of_products)(MCW_T a, MCW_T b, MCW_T c, MCW_T d) {
    MCW_T w = c * d;
    MCW_T err = MCW_FMA(-c, d, w); /* w - c d, exactly */
    MCW_T f = MCW_FMA(a, b, -w);
    return f + err;
}

/* Cross product, each component by mcw__diff_of_products. */
static inline MCW_VEC3 MCW_FN(mcw__cross3_acc)(MCW_VEC3 a, MCW_VEC3 b) {
    return MCW_FN(mcw_make_vec3)(MCW_FN(mcw__diff_of_products)(a.y, b.z, a.z, b.y),
                                 MCW_FN(mcw__diff_of_products)(a.z, b.x, a.x, b.z),
                                 MCW_FN(mcw__diff_of_products)(a.x, b.y, a.y, b.x));
}

/* Dot product as if computed in twice the working precision and rounded once (Dot2 of
 * T. Ogita, S. M. Rump, S. Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput.
 * 26(6), 2005: exact products by fma, error-free sums by TwoSum). */
static inline MCW_T MCW_FN(mcw__dot3_acc)(MCW_VEC3 a, MCW_VEC3 b) {
    MCW_T av[3], bv[3], p, s;
    int i;
    av[0] = a.x; av[1] = a.y; av[2] = a.z;
    bv[0] = b.x; bv[1] = b.y; bv[2] = b.z;
    p = av[0] * bv[0];
    s = MCW_FMA(av[0], bv[0], -p);
    for (i = 1; i < 3; ++i) {
        MCW_T h = av[i] * bv[i];
        MCW_T r = MCW_FMA(av[i], bv[i], -h);
        MCW_T t = p + h;
        MCW_T z = t - p;
        s += ((p - (t - z)) + (h - z)) + r;
        p = t;
    }
    return p + s;
}

/* Sum of n products a[i] b[i] as if computed in twice the working precision (Dot2, as
 * mcw__dot3_acc), returned as hi + lo (hi the rounded result). */
static inline MCW_T MCW_FN(mcw__dotn_dw)(const MCW_T *a, const MCW_T *b, int n, MCW_T *lo) {
    MCW_T p = a[0] * b[0], s = MCW_FMA(a[0], b[0], -p), hi;
    int i;
    for (i = 1; i < n; ++i) {
        MCW_T h = a[i] * b[i], r = MCW_FMA(a[i], b[i], -h), t, z;
        MCW_FN(mcw__two_sum)(p, h, &t, &z);
        s += z + r;
        p = t;
    }
    MCW_FN(mcw__two_sum)(p, s, &hi, lo);
    return hi;
}
static inline MCW_T MCW_FN(mcw__dotn_acc)(const MCW_T *a, const MCW_T *b, int n) {
    MCW_T lo;
    return MCW_FN(mcw__dotn_dw)(a, b, n, &lo);
}

/* Double-word numbers hi + lo (|lo| <= ulp(hi) / 2), for the setup's solid angle. */
typedef struct MCW_FN(mcw__dw) { MCW_T hi, lo; } MCW_FN(mcw__dw);

static inline MCW_FN(mcw__dw) MCW_FN(mcw__dw_make)(MCW_T hi, MCW_T lo) {
    MCW_FN(mcw__dw) r;
    MCW_FN(mcw__two_sum)(hi, lo, &r.hi, &r.lo);
    return r;
}
static inline MCW_FN(mcw__dw) MCW_FN(mcw__dw_add)(MCW_FN(mcw__dw) a, MCW_FN(mcw__dw) b) {
    MCW_T h, l;
    MCW_FN(mcw__two_sum)(a.hi, b.hi, &h, &l);
    return MCW_FN(mcw__dw_make)(h, l + (a.lo + b.lo));
}
static inline MCW_FN(mcw__dw) MCW_FN(mcw__dw_mul)(MCW_FN(mcw__dw) a, MCW_FN(mcw__dw) b) {
    MCW_T p = a.hi * b.hi;
    MCW_T e = MCW_FMA(a.hi, b.hi, -p) + (a.hi * b.lo + a.lo * b.hi);
    return MCW_FN(mcw__dw_make)(p, e);
}
/* |p|^2 and |p| of a vector, as double-words (the root corrected by one Newton step). */
static inline MCW_FN(mcw__dw) MCW_FN(mcw__dw_norm)(MCW_VEC3 p, MCW_FN(mcw__dw) *sq) {
    MCW_T v[3], lo, h;
    MCW_FN(mcw__dw) r;
    v[0] = p.x; v[1] = p.y; v[2] = p.z;
    h = MCW_FN(mcw__dotn_dw)(v, v, 3, &lo);
    sq->hi = h;
    sq->lo = lo;
    r.hi = MCW_SQRT(h);
    r.lo = r.hi > 0 ? (MCW_FMA(-r.hi, r.hi, h) + lo) / (2 * r.hi) : MCW_R(0.0);
    return MCW_FN(mcw__dw_make)(r.hi, r.lo);
}
static inline MCW_FN(mcw__dw) MCW_FN(mcw__dw_dot)(MCW_VEC3 a, MCW_VEC3 b) {
    MCW_T u[3], v[3];
    MCW_FN(mcw__dw) r;
    u[0] = a.x; u[1] = a.y; u[2] = a.z;
    v[0] = b.x; v[1] = b.y; v[2] = b.z;
    r.hi = MCW_FN(mcw__dotn_dw)(u, v, 3, &r.lo);
    return r;
}

/* The triple product p0 . ((p1 - p0) x (p2 - p0)) of exact inputs, to a few ulps of the
 * result however small it is (slivers; planes through near the origin): the edges as
 * unevaluated sums hi + lo (TwoSum), each cross-product component as a sum of exact
 * fma products plus the (first-order) lo terms, then one Dot2 over the six terms. */
static inline MCW_T MCW_FN(mcw__triple_acc)(MCW_VEC3 p0, MCW_VEC3 p1, MCW_VEC3 p2) {
    MCW_T eh[2][3], el[2][3], a[6], b[6], q0[3];
    int i;
    q0[0] = p0.x; q0[1] = p0.y; q0[2] = p0.z;
    MCW_FN(mcw__two_sum)(p1.x, -p0.x, &eh[0][0], &el[0][0]);
    MCW_FN(mcw__two_sum)(p1.y, -p0.y, &eh[0][1], &el[0][1]);
    MCW_FN(mcw__two_sum)(p1.z, -p0.z, &eh[0][2], &el[0][2]);
    MCW_FN(mcw__two_sum)(p2.x, -p0.x, &eh[1][0], &el[1][0]);
    MCW_FN(mcw__two_sum)(p2.y, -p0.y, &eh[1][1], &el[1][1]);
    MCW_FN(mcw__two_sum)(p2.z, -p0.z, &eh[1][2], &el[1][2]);
    for (i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        /* n_i = e1_j e2_k - e1_k e2_j */
        MCW_T x1 = eh[0][j] * eh[1][k], r1 = MCW_FMA(eh[0][j], eh[1][k], -x1);
        MCW_T x2 = eh[0][k] * eh[1][j], r2 = MCW_FMA(eh[0][k], eh[1][j], -x2);
        MCW_T hi, lo;
        MCW_FN(mcw__two_sum)(x1, -x2, &hi, &lo);
        lo += (r1 - r2) + ((eh[0][j] * el[1][k] + el[0][j] * eh[1][k]) -
                           (eh[0][k] * el[1][j] + el[0][k] * eh[1][j]));
        a[i] = q0[i];
        b[i] = hi;
        a[i + 3] = q0[i];
        b[i + 3] = lo;
    }
    return MCW_FN(mcw__dotn_acc)(a, b, 6);
}

/* ================================================================== planar triangles */

/** Uniform point of the reference triangle b0, b1 >= 0, b0 + b1 <= 1, as barycentrics
 *  (b0, b1) of vertices 0 and 1 (b2 = 1 - b0 - b1); density per unit area 2 (see
 *  mcw_square_to_uniform_triangle_pdf).  The low-distortion map of E. Heitz, "A
 *  Low-Distortion Map Between Triangle and Square", 2019: if u0 < u1, b0 = u0/2 and
 *  b1 = u1 - b0, else b1 = u1/2 and b0 = u0 - b1.  It is continuous, keeps strata
 *  compact, and b0 + b1 = max(u0, u1) (so b2 = 1 - max(u0, u1) is exact near vertex 2:
 *  mcw__triangle_b2).  Each coordinate has one rounding, so points near every vertex
 *  keep full relative precision.  u is clamped to [0, 1] (u = 1 gives a point on the
 *  edge b0 + b1 = 1, inside the closed triangle); NaN propagates. */
static inline MCW_VEC2 MCW_FN(mcw_square_to_uniform_triangle)(MCW_VEC2 u) {
    MCW_T u0 = MCW_FN(mcw__clamp01_masked)(u.x), u1 = MCW_FN(mcw__clamp01_masked)(u.y);
    MCW_T h0 = MCW_R(0.5) * u0, h1 = MCW_R(0.5) * u1;
    int lower = u0 < u1;
    /* mask selects: a plain select of the random u0 < u1 is a mispredicted branch at -O2 */
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__select)(lower, h0, u0 - h1),
                                 MCW_FN(mcw__select)(lower, u1 - h0, h1));
}

/* b2 = 1 - b0 - b1 of the sample u, exactly: 1 - max(u0, u1). */
static inline MCW_T MCW_FN(mcw__triangle_b2)(MCW_VEC2 u) {
    MCW_T u0 = MCW_FN(mcw__clamp01_masked)(u.x), u1 = MCW_FN(mcw__clamp01_masked)(u.y);
    return 1 - (u0 < u1 ? u1 : u0);
}

/** Density of mcw_square_to_uniform_triangle per unit area of the (b0, b1) plane: 2 on
 *  the closed reference triangle (b0, b1 >= -8 ulp, b0 + b1 <= 1 + 8 ulp, so rounded
 *  samples stay inside), else 0 (NaN gives 0). */
static inline MCW_T MCW_FN(mcw_square_to_uniform_triangle_pdf)(MCW_VEC2 b) {
    int inside = b.x >= -MCW_SUPPORT_SLACK && b.y >= -MCW_SUPPORT_SLACK &&
                 b.x + b.y <= 1 + MCW_SUPPORT_SLACK;
    return inside ? MCW_R(2.0) : MCW_R(0.0);
}

/** Inverse of mcw_square_to_uniform_triangle, exact and division-free (Heitz 2019):
 *  u = (b0 + b1, 2 b1) if b0 > b1, else (2 b0, b0 + b1); clamped to [0, 1 - ulp]^2
 *  (points outside the triangle clamp; NaN propagates).  No 0/0 at any vertex, unlike
 *  the inverse of the sqrt map (u1 = b1 / (1 - b0)). */
static inline MCW_VEC2 MCW_FN(mcw_uniform_triangle_to_square)(MCW_VEC2 b) {
    MCW_T s = b.x + b.y;
    int upper = b.x > b.y;
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(upper ? s : 2 * b.x),
                                 MCW_FN(mcw__clamp_open)(upper ? 2 * b.y : s));
}

/** A triangle in space, prepared by mcw_triangle_setup: its vertices, the edges from p0,
 *  the dual vectors g_k (b_k = (x - base_k) . g_k is the barycentric coordinate of x:
 *  g_k is the inward normal of the edge opposite vertex k over the height of vertex k;
 *  base_0 = p1, base_1 = base_2 = p0), the unit normal, 1/area, and the support
 *  tolerances of the pdf (in distance, tol, and in barycentric units, tol_b). */
typedef struct MCW_FN(mcw_triangle) {
    MCW_VEC3 p0, p1, p2;
    MCW_VEC3 e1, e2;     /* p1 - p0, p2 - p0 */
    MCW_VEC3 g0, g1, g2; /* dual vectors of the barycentric coordinates */
    MCW_VEC3 normal;     /* unit normal (e1 x e2) / |e1 x e2| */
    MCW_T inv_area;      /* the pdf inside: 2 / |e1 x e2| */
    MCW_T tol;           /* distance slack: 16 ulp of the largest vertex coordinate */
    MCW_T tol_b0, tol_b1, tol_b2; /* tol |g_k|: the slack in barycentric units */
} MCW_FN(mcw_triangle);

/** Prepare a triangle of vertices p0, p1, p2 for the triangle_3d warps: edges, normal
 *  (by fma-compensated cross product, accurate for slivers), area, the barycentric dual
 *  vectors and the pdf's support tolerances.  Returns MCW_OK, or MCW_ERR_PARAM -
 *  MCW__PID_vertices when a coordinate is not finite, the area is not a normal
 *  positive number with finite reciprocal, or the vertices are collinear to within
 *  8 ulp (|e1 x e2| <= 8 eps |e1| |e2|); the struct is then filled with NaN, so the
 *  scalar functions give NaN. */
static inline int MCW_FN(mcw_triangle_setup)(MCW_VEC3 p0, MCW_VEC3 p1, MCW_VEC3 p2,
                                             MCW_FN(mcw_triangle) *out) {
    MCW_VEC3 e1 = MCW_FN(mcw__sub3)(p1, p0), e2 = MCW_FN(mcw__sub3)(p2, p0);
    MCW_VEC3 n = MCW_FN(mcw__cross3_acc)(e1, e2);
    MCW_T len = MCW_FN(mcw__norm3)(n);
    MCW_T l1 = MCW_FN(mcw__norm3)(e1), l2 = MCW_FN(mcw__norm3)(e2);
    MCW_T big = MCW_FN(mcw__max_abs3)(p0), inv_len;
    MCW_VEC3 nh;
    int ok = MCW_FN(mcw__finite3)(p0) && MCW_FN(mcw__finite3)(p1) && MCW_FN(mcw__finite3)(p2) &&
             isfinite(len) && len >= MCW_MIN_NORMAL && isfinite(2 / len) &&
             len / l1 / l2 > MCW_SUPPORT_SLACK;
    if (!ok) {
        MCW_VEC3 nan3 = MCW_FN(mcw_make_vec3)(MCW_NAN, MCW_NAN, MCW_NAN);
        out->p0 = out->p1 = out->p2 = out->e1 = out->e2 = nan3;
        out->g0 = out->g1 = out->g2 = out->normal = nan3;
        out->inv_area = out->tol = out->tol_b0 = out->tol_b1 = out->tol_b2 = MCW_NAN;
        return (int)MCW_ERR_PARAM - (int)MCW__PID_vertices;
    }
    big = MCW_FN(mcw__max_abs3)(p1) > big ? MCW_FN(mcw__max_abs3)(p1) : big;
    big = MCW_FN(mcw__max_abs3)(p2) > big ? MCW_FN(mcw__max_abs3)(p2) : big;
    inv_len = 1 / len;
    nh = MCW_FN(mcw__scale3)(n, inv_len);
    out->p0 = p0;
    out->p1 = p1;
    out->p2 = p2;
    out->e1 = e1;
    out->e2 = e2;
    out->normal = nh;
    /* g1 = (e2 x n) / |n|^2, g2 = (n x e1) / |n|^2, g0 = (n x (p2 - p1)) / |n|^2 */
    out->g1 = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(e2, nh), inv_len);
    out->g2 = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(nh, e1), inv_len);
    out->g0 = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(nh, MCW_FN(mcw__sub3)(p2, p1)), inv_len);
    out->inv_area = 2 * inv_len;
    out->tol = 2 * MCW_SUPPORT_SLACK * big;
    out->tol_b0 = out->tol * MCW_FN(mcw__norm3)(out->g0);
    out->tol_b1 = out->tol * MCW_FN(mcw__norm3)(out->g1);
    out->tol_b2 = out->tol * MCW_FN(mcw__norm3)(out->g2);
    return MCW_OK;
}

/* Validate the 9 batch values p0, p1, p2 and prepare the triangle (into a copy, see
 * mcw__param_triangle). */
static inline int MCW_FN(mcw__param_vertices)(const MCW_T *in, MCW_FN(mcw_triangle) *out) {
    MCW_FN(mcw_triangle) tri;
    int st;
    if (!in) return 1;
    st = MCW_FN(mcw_triangle_setup)(MCW_FN(mcw__load3)(in), MCW_FN(mcw__load3)(in + 3),
                                    MCW_FN(mcw__load3)(in + 6), &tri);
    *out = tri;
    return st != MCW_OK;
}

/** Uniform point of a triangle in space (density per unit area 1 / area, see
 *  mcw_square_to_uniform_triangle_3d_pdf): the barycentrics of the Heitz 2019 map
 *  (mcw_square_to_uniform_triangle), b1 = u1 - u0/2 or u1/2 and b2 = 1 - max(u0, u1)
 *  exactly, and p = p0 + (b1 e1 + b2 e2).  Near vertex 0 the point keeps the precision
 *  of b1, b2; near vertices 1 and 2, p0 + e1 = p1 and p0 + e2 = p2 exactly whenever the
 *  edge differences were exact (nearby coordinates).  The triangle comes from
 *  mcw_triangle_setup; u is clamped to [0, 1]. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_uniform_triangle_3d)(MCW_VEC2 u,
                                                                 MCW_FN(mcw_triangle) tri) {
    MCW_VEC2 b = MCW_FN(mcw_square_to_uniform_triangle)(u);
    MCW_T b2 = MCW_FN(mcw__triangle_b2)(u);
    MCW_VEC3 d = MCW_FN(mcw__add3)(MCW_FN(mcw__scale3)(tri.e1, b.y), MCW_FN(mcw__scale3)(tri.e2, b2));
    return MCW_FN(mcw__add3)(tri.p0, d);
}

/* Barycentric coordinates (b0, b1, b2) of x and its signed distance from the plane. */
static inline MCW_VEC4 MCW_FN(mcw__triangle_coords)(MCW_VEC3 x, MCW_FN(mcw_triangle) tri) {
    MCW_VEC3 d0 = MCW_FN(mcw__sub3)(x, tri.p0), d1 = MCW_FN(mcw__sub3)(x, tri.p1);
    MCW_VEC4 r;
    r.x = MCW_FN(mcw_dot)(d1, tri.g0);
    r.y = MCW_FN(mcw_dot)(d0, tri.g1);
    r.z = MCW_FN(mcw_dot)(d0, tri.g2);
    r.w = MCW_FN(mcw_dot)(d0, tri.normal);
    return r;
}

/** Density of mcw_square_to_uniform_triangle_3d per unit area: 1 / area for points of
 *  the triangle, else 0.  The support is widened by tol = 16 ulp of the largest vertex
 *  coordinate (the precision a point of the triangle can be stored to): a point counts
 *  when its distance from the plane is <= tol and each barycentric coordinate (from the
 *  edge functions, b_k = (x - base_k) . g_k) is >= -tol / height_k. */
static inline MCW_T MCW_FN(mcw_square_to_uniform_triangle_3d_pdf)(MCW_VEC3 x,
                                                                  MCW_FN(mcw_triangle) tri) {
    MCW_VEC4 c = MCW_FN(mcw__triangle_coords)(x, tri);
    int inside = MCW_FABS(c.w) <= tri.tol && c.x >= -tri.tol_b0 && c.y >= -tri.tol_b1 &&
                 c.z >= -tri.tol_b2;
    return inside ? tri.inv_area : (tri.inv_area == tri.inv_area ? MCW_R(0.0) : MCW_NAN);
}

/** Inverse of mcw_square_to_uniform_triangle_3d: the barycentrics (b0, b1) of x from the
 *  edge functions (b0 relative to p1, b1 relative to p0: solved in the triangle's own
 *  edge basis, no 1 - b1 - b2 cancellation), then the Heitz inverse
 *  (mcw_uniform_triangle_to_square); u in [0, 1 - ulp]^2.  A point off the plane is
 *  projected onto it along the normal; points outside the triangle clamp. */
static inline MCW_VEC2 MCW_FN(mcw_uniform_triangle_3d_to_square)(MCW_VEC3 x,
                                                                 MCW_FN(mcw_triangle) tri) {
    MCW_VEC4 c = MCW_FN(mcw__triangle_coords)(x, tri);
    /* A finite point far off (|x| ~ the largest finite) makes the edge functions +-Inf or
     * NaN (Inf - Inf), and the map then NaN (found by fuzzing): the barycentrics are
     * limited to [-L, L], L = 1 / sqrt(smallest normal), a NaN one (from overflow) to L,
     * which only moves points at least ~1e19 triangle sizes away (their u is clamped
     * anyway); subtracting z (0, or NaN for a non-finite x) keeps NaN for NaN input and
     * the sign of a zero. */
    const MCW_T L = 1 / MCW_SQRT_MIN;
    MCW_T z = x.x * 0 + x.y * 0 + x.z * 0;
    MCW_T bx = c.x < L ? c.x : L, by = c.y < L ? c.y : L;
    bx = bx > -L ? bx : -L;
    by = by > -L ? by : -L;
    return MCW_FN(mcw_uniform_triangle_to_square)(MCW_FN(mcw_make_vec2)(bx - z, by - z));
}

/* ================================================================== spherical triangles
 *
 * Arvo's map in the form used here (every formula below was checked against 40-digit
 * mpmath, and the errors measured in ulps; see python/mcwarp/_accuracy_triangle.py and
 * tests/test_triangle.py).  A, B, C are the unit vertex directions, omega the solid
 * angle, u.x the position along an arc from B and u.y the area fraction.
 *   1. C'' on the arc AC with solid angle(A, B, C'') = E = u.y omega.  With
 *      C'' = cos(psi) A + sin(psi) t_AC (t_AC the unit tangent at A towards C), Van
 *      Oosterom-Strackee for A, B, C'' is linear in tan(psi / 2); in the triangle's own
 *      angles (alpha at A, c the arc AB) it reads
 *          tan(psi / 2) = cot(c / 2) sin(E / 2) / sin(alpha - E / 2)
 *      (no square root, no spurious root, no tan blow-up; sin(alpha - E/2) > 0).
 *      C'' - A = sin(psi) t_AC - (1 - cos psi) A keeps full relative precision for tiny
 *      triangles, and C'' stays unit to an ulp when the arc AC is long (the chord point
 *      A + s (C - A) of Arvo's paper and of the usual closed forms passes near the
 *      origin then, and loses digits when normalised).  For u.y > 1/2 the same is done
 *      from C along the arc CA, with the complementary sub-triangle C B C'' of solid
 *      angle (1 - u.y) omega: u.y = 1 gives C'' = C exactly, and a short edge BC far
 *      from A keeps its precision.
 *   2. The direction d at B of the arc from B to C'', at the angle phi from the arc BA:
 *      for the sub-triangle A B C'' (angle alpha at A, side c = AB, solid angle E),
 *      Girard and the cosine rule for angles give
 *          tan(phi) = (cos alpha - cos(E - alpha)) / (sin(E - alpha) + sin(alpha) cos c),
 *      evaluated in half angles (see mcw_square_to_spherical_triangle); for u.y > 1/2
 *      from the arc BC, with C in A's role.  phi is well-conditioned in u even where
 *      C'' nears -B (triangles near 2 pi), where the plane through B and C'' would be set
 *      by C'' + B, a tiny difference, and amplify the rounding of C'' a hundredfold.
 *   3. P = cos(theta) B + sin(theta) d with 1 - cos(theta) = t = u.x t_max,
 *      t_max = 1 - B.C'' (|C'' - B|^2 / 2, or 2 - |C'' + B|^2 / 2 beyond the equator about
 *      B), sin(theta) = sqrt(t (2 - t)), evaluated as P = B + (sin(theta) d - t B): the
 *      offset from B, which is all a tiny triangle has, keeps its relative precision
 *      until the last addition.
 * The setup (mcw_spherical_triangle_setup) computes the solid angle, the edge normals and
 * the angles once, in fma-compensated arithmetic where cancellation would otherwise
 * decide the result; every per-sample quantity is O(1) after dividing by |T|, so
 * triangles of any solid angle down to ~16 times the smallest normal number are served,
 * in float32 as in float64.  Measured (tests/test_triangle.py, _accuracy_triangle.py):
 * solid angle and pdf <= 1.5 ulp on 8000 random triangles and on unit triangles at
 * distance 1 ... 1e5 (1e-10 sr), slivers of width 1e-9 and planes passing 1e-6 from the
 * eye; directions <= 2 ulp of 1 on the sweep rows, <= ~6.5 ulp on random families (where
 * the map's own conditioning reaches that); every sample within 3 ulp of the exact edges;
 * the inverse <= 4 ulp of u on the sweep rows short of its conditioning (~eps / h for a
 * triangle of angular size h, see mcw_spherical_triangle_to_square).
 * The inverse finds C'' where the great circle of B and w meets the arc AC, then the
 * sub-triangle's solid angle from psi, or by Girard where that formula cancels.
 */

/** A spherical triangle prepared for sampling by mcw_spherical_triangle_setup (all
 *  directions seen from the origin): the unit vertex directions, B - A and C - B computed
 *  from the unnormalised vertices without cancellation (a triangle of 1e-8 sr, edges of
 *  1e-4, keeps full relative precision in them where the rounded unit vectors would
 *  hold only ~eps absolute), accurate edge normals and angles, and the solid angle
 *  (read `omega`).  Prepare once per light and shading point, sample many times. */
typedef struct MCW_FN(mcw_spherical_triangle) {
    MCW_VEC3 a, b;       /* unit vertex directions A = p0 / |p0|, B = p1 / |p1| */
    MCW_VEC3 db;         /* B - A */
    MCW_VEC3 n_ab, n_bc, n_ca; /* unit inward normals of the edge great circles */
    MCW_VEC3 m;          /* A + B + C when the triangle lies in the hemisphere about it
                          * with a margin (the pdf then also asks w . m >= 0), else 0 */
    MCW_T omega;         /* the solid angle, in (0, 2 pi) */
    MCW_T inv_omega;     /* the pdf inside: 1 / omega */
    MCW_T half_turns;    /* omega / (4 pi): half the solid angle, in turns */
    /* C'' measured from V = A (index 0, u.y <= 1/2) or from V = C (index 1, along the
     * arc CA, with the complementary sub-triangle C B C''): V, the unit tangent at V
     * along the arc, V - B, and cot(c/2) with c the arc VB */
    MCW_VEC3 v_arc[2], t_arc[2], vb[2];
    MCW_T cot_half[2];
    MCW_T inv_t;         /* 1 / |T|, T = A.(B x C) */
    MCW_T sgn;           /* the sign of T: +1 for A, B, C counter-clockwise seen from outside */
    /* for the direction of the arc at B, measured from the arc BA (index 0, u.y <= 1/2)
     * or from the arc BC (index 1): the unit tangent at B along that arc, the inward
     * edge normal (tangent at B, across the arc), the sine and cosine of the triangle's
     * angle at A (resp. C), and sin^2(half the arc) / |T| */
    MCW_VEC3 tan_b[2], across_b[2];
    MCW_T sin_v[2], cos_v[2], kt[2];
    MCW_T angle_v[2];    /* the angles at A and at C (for Girard in the inverse) */
} MCW_FN(mcw_spherical_triangle);

/* B - A for unit A = p0 / r0, B = p1 / r1, from e = p1 - p0 without cancellation:
 * (e - A dr) / r1 = (e - B dr) / r0 with dr = r1 - r0 = e . (p0 + p1) / (r0 + r1), divided
 * by the larger radius, so that the error is ~eps |e| / max(r0, r1) <= 2 eps absolute and
 * relative to |B - A| for nearby vertices (a tiny triangle). */
static inline MCW_VEC3 MCW_FN(mcw__unit_difference)(MCW_VEC3 e, MCW_VEC3 p0, MCW_VEC3 p1,
                                                    MCW_VEC3 a, MCW_VEC3 b, MCW_T r0, MCW_T r1) {
    MCW_T dr = MCW_FN(mcw__div_ieee)(MCW_FN(mcw_dot)(e, MCW_FN(mcw__add3)(p0, p1)), r0 + r1);
    int far1 = r1 >= r0;
    MCW_VEC3 base = far1 ? a : b;
    return MCW_FN(mcw__scale3)(MCW_FN(mcw__sub3)(e, MCW_FN(mcw__scale3)(base, dr)), MCW_FN(mcw__div_ieee)(1, far1 ? r1 : r0));
}

/* p 2^e, exactly (each coordinate by ldexp: no overflow of 2^e itself). */
static inline MCW_VEC3 MCW_FN(mcw__ldexp3)(MCW_VEC3 p, int e) {
    return MCW_FN(mcw_make_vec3)(MCW_LDEXP(p.x, e), MCW_LDEXP(p.y, e), MCW_LDEXP(p.z, e));
}

/* |v| without underflow or overflow of the squares: the root of the squares of v scaled
 * by a power of two (exactly), scaled back; bit for bit sqrt(v.v) where that neither
 * under- nor overflows (an even power of two passes through the square root exactly).
 * 0 for v = 0. */
static inline MCW_T MCW_FN(mcw__norm3_scaled)(MCW_VEC3 v) {
    MCW_T m = MCW_FN(mcw__max_abs3)(v);
    int e = m > 0 && isfinite(m) ? MCW_ILOGB(m) : 0;
    return MCW_LDEXP(MCW_FN(mcw__norm3)(MCW_FN(mcw__ldexp3)(v, -e)), e);
}

/* Vertices whose largest coordinates differ by more than a factor 2^12 (float32) or
 * 2^26 (float64), about 1 / sqrt(eps), are scaled one by one (see
 * mcw_spherical_triangle_setup).  Within that spread the setup's compensated products
 * keep their precision; beyond it the first-order error terms of the triple product
 * (eps^2 |p_max|^2) outgrow the result, and products of short vertices underflow: pdf 0
 * at the samples from a 2^29 spread in float32, 2^70 in float64, NaN edge normals from
 * 2^35 / 2^380 (found by fuzz_warps). */
#if MCW_PREC == 32
#define MCW__SPH_TRI_SPREAD_MIN MCW_R(2.44140625e-04) /* 2^-12 */
#else
#define MCW__SPH_TRI_SPREAD_MIN MCW_R(1.4901161193847656e-08) /* 2^-26 */
#endif

/** Prepare a spherical triangle for sampling: the triangle with vertices p0, p1, p2
 *  as seen from the origin (the vertices need not be unit: pass the light's vertices
 *  minus the shading point).  Solid angle by J. Van Oosterom, J. Strackee, "The Solid
 *  Angle of a Plane Triangle", IEEE Trans. Biomed. Eng. 30(2), 1983, on the unnormalised
 *  vertices, tan(omega / 2) = |N| / D with
 *      N = p0 . ((p1 - p0) x (p2 - p0)),
 *      D = |p0||p1||p2| + (p0.p1)|p2| + (p0.p2)|p1| + (p1.p2)|p0|,
 *  N from the exact edges (TwoSum) and exact products (fma), so that distant triangles,
 *  slivers and planes passing near the origin keep full precision, and D in double-word
 *  arithmetic, whose terms cancel for triangles with long edges: omega to ~1.5 ulp for
 *  any triangle (normalising the vertices first would leave ~eps absolute in each, and
 *  the angle-sum forms lose everything below ~1e-4 sr in float32).  The edge normals come
 *  from fma-compensated cross products of the vertices (accurate for tiny edges and for
 *  edges near 180 degrees alike).  The vertices are first scaled by a power of two
 *  (exactly) so that no square overflows, and each on its own when their scales differ
 *  by more than MCW__SPH_TRI_SPREAD_MIN (the directions, hence the triangle, unchanged).  Both windings are accepted.  Returns MCW_OK,
 *  or MCW_ERR_PARAM - MCW__PID_triangle (the struct then holds NaN, so every function
 *  gives NaN) when: a coordinate is not finite or a vertex is the origin; omega is 0 or
 *  below 16 times the smallest normal number (vertices coplanar with the origin,
 *  collinear, or too far away); or the triangle is thinner than 32 ulp of angle (some
 *  vertex that close to the great circle of the opposite edge) while not lying in a
 *  hemisphere about A + B + C: within ulps of a hemisphere-filling great circle (2 pi -
 *  omega below ~2e-5 in float32, ~3e-14 in float64), or with two vertices within ~50 ulps
 *  of antipodal (an edge within ~6e-6 rad of 180 degrees in float32, ~1e-14 in float64),
 *  whose support the pdf's angular slack could not tell from its antipode.  Everything
 *  short of that is served (measured: every sample within 3 ulp of the exact edges). */
static inline int MCW_FN(mcw_spherical_triangle_setup)(MCW_VEC3 p0, MCW_VEC3 p1, MCW_VEC3 p2,
                                                       MCW_FN(mcw_spherical_triangle) *out) {
    MCW_T big, n0, n1, n2, r0, r1, r2, r012, trip, t, abs_t, sgn, vos_den, omega;
    MCW_T l_ab, l_bc, l_ca, l_max, mm, m_min;
    MCW_VEC3 e1, a, b, c, db, dbc, n_ab, n_bc, n_ca, m;
    int ok = MCW_FN(mcw__finite3)(p0) && MCW_FN(mcw__finite3)(p1) && MCW_FN(mcw__finite3)(p2);
    big = MCW_FN(mcw__max_abs3)(p0);
    big = MCW_FN(mcw__max_abs3)(p1) > big ? MCW_FN(mcw__max_abs3)(p1) : big;
    big = MCW_FN(mcw__max_abs3)(p2) > big ? MCW_FN(mcw__max_abs3)(p2) : big;
    ok = ok && big > 0;
    if (ok) {
        /* exact scaling: the largest coordinate in [1, 2) (ldexp of each coordinate, not
         * a product with 2^-e, which overflows when the largest is a denormal) */
        int e = MCW_ILOGB(big);
        MCW_T m0, m1, m2;
        p0 = MCW_FN(mcw__ldexp3)(p0, -e);
        p1 = MCW_FN(mcw__ldexp3)(p1, -e);
        p2 = MCW_FN(mcw__ldexp3)(p2, -e);
        /* vertices at distances more than 2^MCW__SPH_TRI_SPREAD apart: each scaled on its
         * own (the same directions, hence the same spherical triangle), so that no product
         * of a short vertex with another underflows (the cross products, the triple
         * product, D); nearer ones keep the common scale, whose exact edges give tiny
         * triangles their relative precision */
        m0 = MCW_FN(mcw__max_abs3)(p0);
        m1 = MCW_FN(mcw__max_abs3)(p1);
        m2 = MCW_FN(mcw__max_abs3)(p2);
        if (m0 > 0 && m1 > 0 && m2 > 0 &&
            (m0 < MCW__SPH_TRI_SPREAD_MIN || m1 < MCW__SPH_TRI_SPREAD_MIN || m2 < MCW__SPH_TRI_SPREAD_MIN)) {
            p0 = MCW_FN(mcw__ldexp3)(p0, -MCW_ILOGB(m0));
            p1 = MCW_FN(mcw__ldexp3)(p1, -MCW_ILOGB(m1));
            p2 = MCW_FN(mcw__ldexp3)(p2, -MCW_ILOGB(m2));
        }
    }
    {
        /* Van Oosterom-Strackee's denominator
         *   D = |p0||p1||p2| + (p0.p1)|p2| + (p0.p2)|p1| + (p1.p2)|p0|
         * in double-word arithmetic: its terms cancel for triangles with long edges */
        MCW_FN(mcw__dw) q0, q1, q2, s0, s1, s2, r12, d;
        s0 = MCW_FN(mcw__dw_norm)(p0, &q0);
        s1 = MCW_FN(mcw__dw_norm)(p1, &q1);
        s2 = MCW_FN(mcw__dw_norm)(p2, &q2);
        r12 = MCW_FN(mcw__dw_mul)(s1, s2);
        d = MCW_FN(mcw__dw_mul)(s0, r12);
        r012 = d.hi;
        d = MCW_FN(mcw__dw_add)(d, MCW_FN(mcw__dw_mul)(MCW_FN(mcw__dw_dot)(p0, p1), s2));
        d = MCW_FN(mcw__dw_add)(d, MCW_FN(mcw__dw_mul)(MCW_FN(mcw__dw_dot)(p0, p2), s1));
        d = MCW_FN(mcw__dw_add)(d, MCW_FN(mcw__dw_mul)(MCW_FN(mcw__dw_dot)(p1, p2), s0));
        vos_den = d.hi + d.lo;
        n0 = q0.hi;
        n1 = q1.hi;
        n2 = q2.hi;
        r0 = s0.hi;
        r1 = s1.hi;
        r2 = s2.hi;
    }
    ok = ok && n0 >= MCW_MIN_NORMAL && n1 >= MCW_MIN_NORMAL && n2 >= MCW_MIN_NORMAL;
    e1 = MCW_FN(mcw__sub3)(p1, p0);
    trip = MCW_FN(mcw__triple_acc)(p0, p1, p2);
    a = MCW_FN(mcw__scale3)(p0, MCW_FN(mcw__div_ieee)(1, r0));
    b = MCW_FN(mcw__scale3)(p1, MCW_FN(mcw__div_ieee)(1, r1));
    c = MCW_FN(mcw__scale3)(p2, MCW_FN(mcw__div_ieee)(1, r2));
    db = MCW_FN(mcw__unit_difference)(e1, p0, p1, a, b, r0, r1);
    /* C - B from p2 - p1 (not dC - dB, which loses the relative precision of a short
     * edge BC far from A) */
    dbc = MCW_FN(mcw__unit_difference)(MCW_FN(mcw__sub3)(p2, p1), p1, p2, b, c, r1, r2);
    t = MCW_FN(mcw__div_ieee)(trip, r012);
    sgn = t < 0 ? MCW_R(-1.0) : MCW_R(1.0);
    abs_t = MCW_FABS(t);
    omega = 2 * MCW_ATAN2(MCW_FABS(trip), vos_den);
    out->a = a;
    out->b = b;
    out->db = db;
    out->omega = omega;
    out->inv_omega = MCW_FN(mcw__div_ieee)(1, omega);
    out->half_turns = omega * MCW_INV_4PI;
    out->inv_t = MCW_FN(mcw__div_ieee)(1, abs_t);
    out->sgn = sgn;
    /* Edge normals from fma-compensated cross products of the (exact, scaled) vertices:
     * accurate to an ulp for tiny triangles and for edges near 180 degrees alike, where
     * A x dB from the rounded unit A would carry eps / sin(edge) of direction error.
     * l_xy = |X x Y| = sin of the arc XY. */
    n_ab = MCW_FN(mcw__cross3_acc)(p0, p1);
    n_bc = MCW_FN(mcw__cross3_acc)(p1, p2);
    n_ca = MCW_FN(mcw__cross3_acc)(p2, p0);
    l_ab = MCW_FN(mcw__norm3_scaled)(n_ab);
    l_bc = MCW_FN(mcw__norm3_scaled)(n_bc);
    l_ca = MCW_FN(mcw__norm3_scaled)(n_ca);
    out->n_ab = MCW_FN(mcw__scale3)(n_ab, MCW_FN(mcw__div_ieee)(sgn, l_ab));
    out->n_bc = MCW_FN(mcw__scale3)(n_bc, MCW_FN(mcw__div_ieee)(sgn, l_bc));
    out->n_ca = MCW_FN(mcw__scale3)(n_ca, MCW_FN(mcw__div_ieee)(sgn, l_ca));
    l_ab = MCW_FN(mcw__div_ieee)(l_ab, r0 * r1);
    l_bc = MCW_FN(mcw__div_ieee)(l_bc, r1 * r2);
    l_ca = MCW_FN(mcw__div_ieee)(l_ca, r2 * r0);
    {
        MCW_T q_ab = MCW_FN(mcw_dot)(db, db), q_bc = MCW_FN(mcw_dot)(dbc, dbc);
        /* the tangents along the arcs, from the normals: towards C at A, towards A at C,
         * towards A and towards C at B (unit, orthogonal to an ulp) */
        out->v_arc[0] = a;
        out->t_arc[0] = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(a, out->n_ca), sgn);
        out->vb[0] = MCW_FN(mcw__scale3)(db, MCW_R(-1.0));
        out->v_arc[1] = c;
        out->t_arc[1] = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(c, out->n_ca), -sgn);
        out->vb[1] = dbc;
        out->tan_b[0] = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(b, out->n_ab), sgn);
        out->tan_b[1] = MCW_FN(mcw__scale3)(MCW_FN(mcw__cross3)(out->n_bc, b), sgn);
        out->across_b[0] = out->n_ab;
        out->across_b[1] = out->n_bc;
        /* cot(c/2) = sin c / (1 - cos c) = 2 sin c / |dB|^2 for the arcs AB and CB */
        out->cot_half[0] = MCW_FN(mcw__div_ieee)(2 * l_ab, q_ab);
        out->cot_half[1] = MCW_FN(mcw__div_ieee)(2 * l_bc, q_bc);
        /* the angles at A and at C: sin from |T|, cos from the normals */
        out->sin_v[0] = MCW_FN(mcw__div_ieee)(abs_t, l_ab * l_ca);
        out->cos_v[0] = -MCW_FN(mcw_dot)(out->n_ab, out->n_ca);
        out->sin_v[1] = MCW_FN(mcw__div_ieee)(abs_t, l_bc * l_ca);
        out->cos_v[1] = -MCW_FN(mcw_dot)(out->n_bc, out->n_ca);
        out->angle_v[0] = MCW_ATAN2(out->sin_v[0], out->cos_v[0]);
        out->angle_v[1] = MCW_ATAN2(out->sin_v[1], out->cos_v[1]);
        out->kt[0] = MCW_R(0.25) * q_ab * out->inv_t;
        out->kt[1] = MCW_R(0.25) * q_bc * out->inv_t;
    }
    /* the hemisphere test: all three vertices at least 1/16 of |m| along m = A + B + C */
    l_max = l_ab > l_bc ? l_ab : l_bc;
    l_max = l_ca > l_max ? l_ca : l_max;
    m = MCW_FN(mcw__add3)(MCW_FN(mcw__add3)(a, b), c);
    mm = MCW_FN(mcw__norm3)(m);
    m_min = MCW_FN(mcw_dot)(m, a);
    m_min = MCW_FN(mcw_dot)(m, b) < m_min ? MCW_FN(mcw_dot)(m, b) : m_min;
    m_min = MCW_FN(mcw_dot)(m, c) < m_min ? MCW_FN(mcw_dot)(m, c) : m_min;
    out->m = m_min > MCW_R(0.0625) * mm ? m : MCW_FN(mcw_make_vec3)(0, 0, 0);
    /* validity: omega representable with a finite reciprocal and room below it for the
     * scaled equations, the sines of the angles at A and C at least sqrt(smallest
     * normal) (2^-63 / 2^-511: their products with the sub-triangle's half angle must
     * not underflow; a float32 sliver with angles of sine 6e-20 and 8e-20 gave NaN
     * samples, found by fuzzing), and, without the hemisphere test, every height above
     * 4 slacks */
    ok = ok && omega >= 16 * MCW_MIN_NORMAL && out->sin_v[0] >= MCW_SQRT_MIN &&
         out->sin_v[1] >= MCW_SQRT_MIN && isfinite(out->inv_t) &&
         isfinite(out->cot_half[0]) && isfinite(out->cot_half[1]) && isfinite(out->kt[0]) &&
         isfinite(out->kt[1]) && MCW_FN(mcw__finite3)(out->n_ab) && MCW_FN(mcw__finite3)(out->n_bc) &&
         MCW_FN(mcw__finite3)(out->n_ca) && isfinite(out->sin_v[0]) && isfinite(out->sin_v[1]) &&
         (m_min > MCW_R(0.0625) * mm || abs_t > 4 * MCW_SUPPORT_SLACK * l_max);
    if (!ok) {
        MCW_VEC3 nan3 = MCW_FN(mcw_make_vec3)(MCW_NAN, MCW_NAN, MCW_NAN);
        int k;
        out->a = out->b = out->db = nan3;
        out->n_ab = out->n_bc = out->n_ca = out->m = nan3;
        out->omega = out->inv_omega = out->half_turns = out->inv_t = out->sgn = MCW_NAN;
        for (k = 0; k < 2; ++k) {
            out->v_arc[k] = out->t_arc[k] = out->vb[k] = nan3;
            out->cot_half[k] = MCW_NAN;
            out->tan_b[k] = out->across_b[k] = nan3;
            out->sin_v[k] = out->cos_v[k] = out->kt[k] = out->angle_v[k] = MCW_NAN;
        }
        return (int)MCW_ERR_PARAM - (int)MCW__PID_triangle;
    }
    return MCW_OK;
}

/* Validate the 9 batch values p0, p1, p2 and prepare the spherical triangle (into a
 * copy: the caller's struct then never has its address taken by the out-of-line setup,
 * so that the compiler keeps it in registers and vectorises the batch loops). */
static inline int MCW_FN(mcw__param_triangle)(const MCW_T *in,
                                              MCW_FN(mcw_spherical_triangle) *out) {
    MCW_FN(mcw_spherical_triangle) tri;
    int st;
    if (!in) return 1;
    st = MCW_FN(mcw_spherical_triangle_setup)(MCW_FN(mcw__load3)(in), MCW_FN(mcw__load3)(in + 3),
                                              MCW_FN(mcw__load3)(in + 6), &tri);
    *out = tri;
    return st != MCW_OK;
}

/** Solid angle of a prepared spherical triangle (NaN if its setup failed). */
static inline MCW_T MCW_FN(mcw_spherical_triangle_solid_angle)(MCW_FN(mcw_spherical_triangle) tri) {
    return tri.omega;
}

/* Branch-free choice between the two entries of a struct array (vectorises, unlike an
 * index that differs between lanes). */
#define MCW__SEL(k, arr) ((k) ? (arr)[1] : (arr)[0])
static inline MCW_VEC3 MCW_FN(mcw__sel3)(int k, MCW_VEC3 a, MCW_VEC3 b) {
    return MCW_FN(mcw_make_vec3)(k ? b.x : a.x, k ? b.y : a.y, k ? b.z : a.z);
}

/* C'' - A for the point C'' = cos(psi) A + sin(psi) t_AC of the arc AC, given psi / 2 as
 * the direction of (x, y) (x > 0): sin(psi) = 2 x y / r^2, 1 - cos(psi) = 2 y^2 / r^2. */
static inline MCW_VEC3 MCW_FN(mcw__sph_tri_arc)(MCW_T x, MCW_T y, MCW_VEC3 v, MCW_VEC3 tv) {
    MCW_T r2 = x * x + y * y;
    MCW_T f = r2 > 0 ? 2 / r2 : MCW_R(0.0);
    return MCW_FN(mcw__sub3)(MCW_FN(mcw__scale3)(tv, f * x * y), MCW_FN(mcw__scale3)(v, f * y * y));
}

/* t_max = 1 - B.C'' and 2 - t_max = 1 + B.C'' from w = C'' - B, each from the shorter of
 * the vectors C'' - B, C'' + B, the other by 2 - it (so the two add up to 2). */
static inline void MCW_FN(mcw__sph_tri_tmax)(MCW_VEC3 w, MCW_FN(mcw_spherical_triangle) tri,
                                             MCW_T *t_max, MCW_T *two_minus_t_max) {
    MCW_VEC3 wp = MCW_FN(mcw__add3)(w, MCW_FN(mcw__scale3)(tri.b, 2)); /* C'' + B */
    MCW_T tm = MCW_R(0.5) * MCW_FN(mcw_dot)(w, w), tp = MCW_R(0.5) * MCW_FN(mcw_dot)(wp, wp);
    *t_max = tm <= 1 ? tm : 2 - tp;
    *two_minus_t_max = tm <= 1 ? 2 - tm : tp;
}

/** Uniform direction in a spherical triangle (density per unit solid angle 1 / omega,
 *  see mcw_square_to_spherical_triangle_pdf).  J. Arvo, "Stratified Sampling of
 *  Spherical Triangles", SIGGRAPH 1995, in the form described above this struct: u.y
 *  picks the sub-triangle A B C'' of solid angle u.y omega with C'' on the arc AC, u.x
 *  the point on the arc from B to C'' with 1 - cos(angle to B) = u.x (1 - B.C'') (the
 *  coordinates are swapped from Arvo's paper so that, as in every polar map here, u.x
 *  is the distance from the map's pole: u.x = 0 gives B for every u.y).  Accurate to
 *  an ulp or a few of 1 (the result is a unit vector in world coordinates) for triangles
 *  of any size, 1e-8 sr and far below, in float32 and float64, and up to near 2 pi; a
 *  triangle narrower than a few ulps of angle can only get rounded directions.  u is
 *  clamped to [0, 1]; u = (0, any), (1, 0), (1, 1) give B, A, C.  The triangle comes
 *  from mcw_spherical_triangle_setup. */
static inline MCW_VEC3 MCW_FN(mcw_square_to_spherical_triangle)(MCW_VEC2 u,
                                                                MCW_FN(mcw_spherical_triangle) tri) {
    MCW_T u_arc = MCW_FN(mcw__clamp01)(u.x), u_area = MCW_FN(mcw__clamp01)(u.y);
    int k = !(u_area <= MCW_R(0.5)); /* 1: the angle at B from the arc BC (NaN goes here) */
    MCW_T v = k ? 1 - u_area : u_area;
    MCW_T s1, c1, sd, t_max, two_minus_t_max, t, sin_t, st, num, den, big, r;
    MCW_VEC3 w, d, off;
    /* sin, cos of half the smaller sub-triangle's solid angle, v omega / 2 */
    MCW_FN(mcw_sincos_turns)(v * tri.half_turns, &s1, &c1);
    sd = MCW__SEL(k, tri.sin_v) * c1 - MCW__SEL(k, tri.cos_v) * s1; /* sin(alpha - E'/2) > 0 */
    /* C'' from V = A (or C): tan(psi / 2) = cot(c/2) sin(E'/2) / sin(alpha - E'/2) */
    w = MCW_FN(mcw__add3)(MCW_FN(mcw__sph_tri_arc)(sd, MCW__SEL(k, tri.cot_half) * s1, MCW_FN(mcw__sel3)(k, tri.v_arc[0], tri.v_arc[1]), MCW_FN(mcw__sel3)(k, tri.t_arc[0], tri.t_arc[1])),
                          MCW_FN(mcw__sel3)(k, tri.vb[0], tri.vb[1])); /* C'' - B = (C'' - V) + (V - B) */
    MCW_FN(mcw__sph_tri_tmax)(w, tri, &t_max, &two_minus_t_max);
    t = u_arc * t_max;
    sin_t = MCW_SQRT(t * (two_minus_t_max + (1 - u_arc) * t_max));
    /* the arc direction d at B, at the angle phi from the arc BA (k = 0) or BC (k = 1):
     * with V = A (or C), alpha the angle at V, c the arc VB and E' = v omega, tan(phi) =
     * num / den, both divided by 2 |T| (O(1) for tiny triangles; num >= 0):
     *   num = (sin(E'/2) / |T|) (sin(alpha) cos(E'/2) - cos(alpha) sin(E'/2))
     *   den = sin(alpha) (sin^2(c/2) - sin^2(E'/2)) / |T| - (sin(E'/2) / |T|) cos(E'/2) cos(alpha) */
    st = s1 * tri.inv_t;
    num = st * sd;
    den = MCW__SEL(k, tri.sin_v) * (MCW__SEL(k, tri.kt) - st * s1) - st * c1 * MCW__SEL(k, tri.cos_v);
    big = MCW_FABS(den) > num ? MCW_FABS(den) : num;
    num = big > 0 ? num / big : MCW_R(0.0);
    den = big > 0 ? den / big : MCW_R(1.0);
    r = 1 / MCW_SQRT(num * num + den * den);
    d = MCW_FN(mcw__add3)(MCW_FN(mcw__scale3)(MCW_FN(mcw__sel3)(k, tri.tan_b[0], tri.tan_b[1]), den * r),
                          MCW_FN(mcw__scale3)(MCW_FN(mcw__sel3)(k, tri.across_b[0], tri.across_b[1]), num * r));
    off = MCW_FN(mcw__sub3)(MCW_FN(mcw__scale3)(d, sin_t), MCW_FN(mcw__scale3)(tri.b, t));
    return MCW_FN(mcw__add3)(tri.b, off);
}

/** Density of mcw_square_to_spherical_triangle per unit solid angle: 1 / omega for
 *  directions in the triangle, else 0.  Inside means on the inner side of each edge's
 *  great circle to within an angular slack of 8 ulp of 1 (sin of the angle past the
 *  circle <= 8 eps, measured from the vertex offsets w - A and w - B, so rounding of
 *  the direction, ~eps absolute, never puts a sample outside) and, when the triangle
 *  lies in the hemisphere about m = A + B + C (see the struct), w . m >= 0, which keeps
 *  the slack from admitting the antipodal triangle of a tiny one.  w need not be unit. */
static inline MCW_T MCW_FN(mcw_square_to_spherical_triangle_pdf)(MCW_VEC3 w,
                                                                 MCW_FN(mcw_spherical_triangle) tri) {
    MCW_VEC3 wa = MCW_FN(mcw__sub3)(w, tri.a);
    MCW_VEC3 wb = MCW_FN(mcw__sub3)(wa, tri.db);
    int inside = MCW_FN(mcw_dot)(wa, tri.n_ab) >= -MCW_SUPPORT_SLACK &&
                 MCW_FN(mcw_dot)(wb, tri.n_bc) >= -MCW_SUPPORT_SLACK &&
                 MCW_FN(mcw_dot)(wa, tri.n_ca) >= -MCW_SUPPORT_SLACK &&
                 MCW_FN(mcw_dot)(w, tri.m) >= 0;
    return MCW_FN(mcw__unit_pdf)(w, inside ? tri.inv_omega : (tri.inv_omega == tri.inv_omega ? MCW_R(0.0) : MCW_NAN));
}

/* The solid angle E of the sub-triangle V B C'' (V = A for k = 0, C for k = 1) whose
 * third vertex C'' = cos(psi) V + sin(psi) t_V lies on the great circle of B and w,
 * n = B x w, with the oriented (cos psi, sin psi) ~ (x, y) (see the inverse); tw is the
 * tangent at B towards w.  Returns E / omega; *cv receives C'' - V.
 * tan(psi / 2) = y / (r + x) = cot(c/2) sin(E/2) / sin(alpha - E/2) (c the arc VB, alpha
 * the angle at V) gives E / 2 = atan2(y sin(alpha), cot(c/2) (r + x) + y cos(alpha)):
 * relative precision for small sub-triangles.  Its denominator cancels for angles near
 * pi and E near pi (triangles near 2 pi); where that would cost more than ~2 ulps, E
 * comes from Girard, E = alpha + phi + xi - pi, with the angles phi at B and xi at C''
 * by atan2 of tangent vectors (a few ulps absolute, and E is large there). */
static inline MCW_T MCW_FN(mcw__sph_tri_area)(MCW_T x, MCW_T y, int k, MCW_VEC3 tw, MCW_VEC3 n,
                                              MCW_FN(mcw_spherical_triangle) tri, MCW_VEC3 *cv) {
    MCW_T big = MCW_FABS(x) > MCW_FABS(y) ? MCW_FABS(x) : MCW_FABS(y), r, hx, num, d1, d2, den, e;
    /* scaled to O(1), so that no square underflows */
    x = big > 0 ? x / big : MCW_R(1.0);
    y = big > 0 ? y / big : MCW_R(0.0);
    r = MCW_SQRT(x * x + y * y);
    hx = r + x;
    *cv = MCW_FN(mcw__sph_tri_arc)(hx, y, tri.v_arc[k], tri.t_arc[k]);
    num = y * tri.sin_v[k];
    d1 = tri.cot_half[k] * hx;
    d2 = y * tri.cos_v[k];
    den = d1 + d2;
    e = 2 * MCW_ATAN2(num, den);
    if ((MCW_FABS(d1) + MCW_FABS(d2)) * MCW_FABS(num) > 2 * (num * num + den * den)) {
        /* at C'': the tangents towards V (along the arc AC) and back towards B along the
         * great circle of B and w, C'' x N (not from C'' - B, which is ill-determined when
         * C'' nears -B) */
        MCW_VEC3 c2 = MCW_FN(mcw__add3)(tri.v_arc[k], *cv);
        MCW_VEC3 tv = MCW_FN(mcw__sub3)(MCW_FN(mcw__scale3)(c2, MCW_R(0.5) * MCW_FN(mcw_dot)(*cv, *cv)), *cv);
        MCW_VEC3 tb = MCW_FN(mcw__cross3)(c2, n);
        MCW_T phi = MCW_ATAN2(MCW_FN(mcw_dot)(tw, tri.across_b[k]), MCW_FN(mcw_dot)(tw, tri.tan_b[k]));
        MCW_T xi = MCW_ATAN2(MCW_FN(mcw__norm3)(MCW_FN(mcw__cross3)(tv, tb)), MCW_FN(mcw_dot)(tv, tb));
        e = tri.angle_v[k] + phi + xi - MCW_PI;
    }
    return e * tri.inv_omega;
}

/** Inverse of mcw_square_to_spherical_triangle, u in [0, 1 - ulp]^2.  C'' is where the
 *  great circle through B and w meets the arc AC: with N = B x (w - B), C''.N = 0 gives
 *  tan(psi) = -A.N / t_AC.N (A.N = -(B - A).N); then u.y = E / omega with E the solid
 *  angle of A B C'' (tan(psi/2) tan(c/2) sin(alpha - E/2) = sin(E/2)), and u.x =
 *  (1 - B.w) / (1 - B.C''), 1 - B.w = |(w - B) x B|^2 / (1 + B.w) (no cancellation near
 *  B).  For u.y > 1/2 the same from C, with the complementary sub-triangle C B C'', so
 *  that C'' - B keeps its relative precision when B and C are close.  w should be unit;
 *  directions outside the triangle clamp, and w = B (any u.y) gives (0, 0).  The
 *  inverse of a small triangle is ill-conditioned in w: one ulp of 1 in w moves u by
 *  ~eps / h, h the angle from B (u.y; the triangle's angular size for both). */
static inline MCW_VEC2 MCW_FN(mcw_spherical_triangle_to_square)(MCW_VEC3 w,
                                                                MCW_FN(mcw_spherical_triangle) tri) {
    MCW_VEC3 wb = MCW_FN(mcw__sub3)(w, tri.b); /* w - B */
    MCW_VEC3 n = MCW_FN(mcw__cross3)(tri.b, wb);
    /* C''.N = 0 and the winding: (cos psi, sin psi) ~ sgn (-t_AC.N, A.N) from A, and
     * ~ sgn (t_CA.N, -C.N) from C, with A.N = (A - B).N, C.N = (C - B).N */
    MCW_T x0 = -tri.sgn * MCW_FN(mcw_dot)(tri.t_arc[0], n), y0 = tri.sgn * MCW_FN(mcw_dot)(tri.vb[0], n);
    MCW_T x1 = tri.sgn * MCW_FN(mcw_dot)(tri.t_arc[1], n), y1 = -tri.sgn * MCW_FN(mcw_dot)(tri.vb[1], n);
    MCW_VEC3 c0, c1, cb;
    MCW_T c = MCW_FN(mcw_dot)(w, tri.b), t, e0, e1, u_area, t_max, two_minus_t_max;
    MCW_VEC3 xb = MCW_FN(mcw__cross3)(wb, tri.b), tw;
    int k;
    t = c > 0 ? MCW_FN(mcw_dot)(xb, xb) / (1 + c) : 1 - c; /* 1 - B.w */
    tw = MCW_FN(mcw__add3)(wb, MCW_FN(mcw__scale3)(tri.b, t)); /* w - (B.w) B */
    e0 = MCW_FN(mcw__sph_tri_area)(x0, y0, 0, tw, n, tri, &c0);
    e1 = MCW_FN(mcw__sph_tri_area)(x1, y1, 1, tw, n, tri, &c1);
    k = !(e0 <= MCW_R(0.5));
    u_area = k ? 1 - e1 : e0;
    /* C'' - B = (C'' - V) + (V - B), chosen per component (an index k differing between
     * lanes would keep the struct in memory and the loop scalar) */
    cb = MCW_FN(mcw__add3)(MCW_FN(mcw__sel3)(k, c0, c1), MCW_FN(mcw__sel3)(k, tri.vb[0], tri.vb[1]));
    MCW_FN(mcw__sph_tri_tmax)(cb, tri, &t_max, &two_minus_t_max);
    (void)two_minus_t_max;
    return MCW_FN(mcw__unit_inv)(w, MCW_FN(mcw_make_vec2)(MCW_FN(mcw__clamp_open)(t_max > 0 ? t / t_max : MCW_R(0.0)),
                                 MCW_FN(mcw__clamp_open)(u_area)));
}

#undef MCW__SEL
#undef MCW__SPH_TRI_SPREAD_MIN
