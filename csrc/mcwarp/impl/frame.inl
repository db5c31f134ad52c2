/* mcwarp/impl/frame.inl -- body of mcwarp/frame.h for one precision. */

/** Orthonormal frame about a unit normal n: branchless, continuous away from n.z = 0
 *  and exact near n = -z.  T. Duff, J. Burgess, P. Christensen, C. Hery, A. Kensler,
 *  M. Liani, R. Villemin, "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017
 *  (Listing 3; fixes the -z singularity of Frisvad 2012).  n must be unit length; the
 *  frame is (s, t, n), right-handed.  A non-unit n gives a non-orthonormal frame. */
static inline MCW_FRAME MCW_FN(mcw_frame_from_normal)(MCW_VEC3 n) {
    MCW_FRAME f;
    MCW_T sign = MCW_COPYSIGN(MCW_R(1.0), n.z);
    MCW_T a = -1 / (sign + n.z);
    MCW_T b = n.x * n.y * a;
    f.s = MCW_FN(mcw_make_vec3)(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    f.t = MCW_FN(mcw_make_vec3)(b, sign + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}

/** Local coordinates (v.x s + v.y t + v.z n) to world coordinates. */
static inline MCW_VEC3 MCW_FN(mcw_frame_to_world)(MCW_FRAME f, MCW_VEC3 v) {
    return MCW_FN(mcw_make_vec3)(v.x * f.s.x + v.y * f.t.x + v.z * f.n.x,
                            v.x * f.s.y + v.y * f.t.y + v.z * f.n.y,
                            v.x * f.s.z + v.y * f.t.z + v.z * f.n.z);
}

/** World coordinates to local coordinates (w.s, w.t, w.n). */
static inline MCW_VEC3 MCW_FN(mcw_frame_to_local)(MCW_FRAME f, MCW_VEC3 w) {
    return MCW_FN(mcw_make_vec3)(MCW_FN(mcw_dot)(w, f.s), MCW_FN(mcw_dot)(w, f.t),
                            MCW_FN(mcw_dot)(w, f.n));
}

/** 1 - cos(angle between w and the unit axis a), accurate when the angle is small.
 *  The dot product loses everything there (1 - w.a cancels), and |w - a|^2 / 2 is off
 *  by (|w|^2 - 1) / 2, a full ulp of 1 for a rounded unit vector.  Instead
 *  sin^2 = |(w - a) x a|^2 (w - a is exact for nearby vectors, and the cross product
 *  carries only relative error) and 1 - cos = sin^2 / (1 + cos).  For cos <= 0 it is
 *  1 - cos directly, which does not cancel.  Result in [0, 2] for unit inputs. */
static inline MCW_T MCW_FN(mcw_one_minus_cos)(MCW_VEC3 w, MCW_VEC3 a) {
    MCW_T c = MCW_FN(mcw_dot)(w, a);
    MCW_T dx = w.x - a.x, dy = w.y - a.y, dz = w.z - a.z;
    MCW_T cx = dy * a.z - dz * a.y, cy = dz * a.x - dx * a.z, cz = dx * a.y - dy * a.x;
    return c > 0 ? (cx * cx + cy * cy + cz * cz) / (1 + c) : 1 - c;
}

/* Validate an axis for the batch kernels: three finite numbers, not all zero; it is
 * normalised here, once per call.  Shared by every warp about an axis (phong, vmf, hg,
 * cone) and by the batch rotations of csrc/frame.c. */
static inline int MCW_FN(mcw__param_axis)(const MCW_T *in, MCW_VEC3 *out) {
#if MCW_PREC == 32
    const int lo = -50, up = 100;
#else
    const int lo = -450, up = 900;
#endif
    MCW_T len, x, y, z;
    if (!in) return 1;
    x = in[0], y = in[1], z = in[2];
    len = MCW_SQRT(x * x + y * y + z * z);
    /* A tiny axis (|a| < 2^-50 / 2^-450): its squares are denormal or 0 and len lost its
     * precision (fuzz_warps: float32 axis (6.7e-23, 1.7e-36, -3.8e-36) was "normalised"
     * to length 1.03, and the cone's samples were not unit).  Scaled by 2^100 / 2^900
     * first (exact); every other axis gives the same bits as before. */
    if (len < MCW_LDEXP(MCW_R(1.0), lo)) {
        x = MCW_LDEXP(x, up), y = MCW_LDEXP(y, up), z = MCW_LDEXP(z, up);
        len = MCW_SQRT(x * x + y * y + z * z);
    }
    if (!(len > 0 && isfinite(len))) return 1;
    *out = MCW_FN(mcw_make_vec3)(x / len, y / len, z / len);
    return 0;
}
