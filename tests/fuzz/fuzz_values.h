/* tests/fuzz/fuzz_values.h -- reals of the working precision chosen by fuzz bytes, biased to
 * the interesting ones.  Included once per precision, inside impl/prec_begin.h /
 * prec_end.h (no include guard: the names carry the precision tag). */

#if MCW_PREC == 32
#define FZ_MAX FLT_MAX
#else
#define FZ_MAX DBL_MAX
#endif

/* The edge values: zeros, one and its neighbours, the smallest denormal and normal, the
 * largest finite, infinities, NaN, and ordinary values of several scales. */
#define FZ_NSPECIAL 40
static inline MCW_T MCW_FN(fz_special)(unsigned k) {
    const MCW_T denorm = MCW_MIN_NORMAL * MCW_EPS; /* 2^-149 / 2^-1074 */
    switch (k % FZ_NSPECIAL) {
    case 0: return 0;
    case 1: return -MCW_R(0.0);
    case 2: return 1;
    case 3: return -1;
    case 4: return MCW_R(0.5);
    case 5: return MCW_ONE_MINUS_EPS;          /* 1 - ulp */
    case 6: return 1 + MCW_EPS;                /* 1 + ulp */
    case 7: return -denorm;                    /* -ulp of 0 */
    case 8: return denorm;
    case 9: return MCW_MIN_NORMAL;
    case 10: return FZ_MAX;
    case 11: return -FZ_MAX;
    case 12: return (MCW_T)INFINITY;
    case 13: return -(MCW_T)INFINITY;
    case 14: return MCW_NAN;
    case 15: return -MCW_NAN;
    case 16: return MCW_R(1e-4);
    case 17: return MCW_R(1e4);
    case 18: return MCW_R(1e-8);
    case 19: return MCW_R(1e30);
    case 20: return MCW_R(1e-30);
    case 21: return 2;
    case 22: return MCW_PI;
    case 23: return MCW_R(0.999);
    case 24: return MCW_R(-0.5);
    case 25: return MCW_R(1e-3);
    case 26: return 100;
    case 27: return MCW_R(1e7);
    case 28: return MCW_EPS;                   /* ulp of 1 */
    case 29: return MCW_EPS / 2;               /* ulp below 1 */
    case 30: return 1 - MCW_R(1e-6);
    case 31: return -MCW_EPS;
    case 32: return MCW_SQRT_MIN;
    case 33: return MCW_R(0.25);
    case 34: return MCW_R(0.75);
    case 35: return -2;
    case 36: return MCW_R(-1e30);
    case 37: return MCW_PI_2;
    case 38: return MCW_R(1e-6);
    default: return MCW_R(1e5);
    }
}

/* A uniform real in [0, 1) from 32 bits (exactly representable: 24 or 32 bits). */
static inline MCW_T MCW_FN(fz_unit)(fz_in *in) {
    return (MCW_T)(fz_u32(in) >> (32 - MCW_U32_BITS)) * MCW_U32_SCALE;
}

/* One real: ordinary in [0, 1), an edge value, a raw bit pattern, a small integer, an
 * ordinary value of random scale and sign, or a few ulps from 0 or 1. */
static inline MCW_T MCW_FN(fz_value)(fz_in *in) {
    unsigned mode = fz_u8(in);
    if (mode < 96) return MCW_FN(fz_unit)(in);
    if (mode < 160) return MCW_FN(fz_special)(fz_u8(in));
    if (mode < 176) {
        MCW_T v;
        fz_bytes(in, &v, sizeof v);
        return v;
    }
    if (mode < 200) return (MCW_T)((int)(fz_u8(in) % 9u) - 4);
    if (mode < 232) {
        unsigned e = fz_u8(in);
        MCW_T v = MCW_LDEXP(MCW_FN(fz_unit)(in) + MCW_R(0.5), (int)(e % 80u) - 40);
        return e & 128u ? -v : v;
    }
    {
        unsigned k = fz_u8(in);
        MCW_T ulps = (MCW_T)(k & 15u) * MCW_EPS;
        switch ((k >> 4) & 3u) {
        case 0: return 1 - ulps / 2;
        case 1: return 1 + ulps;
        case 2: return ulps * MCW_MIN_NORMAL;
        default: return -ulps;
        }
    }
}

/* A point of dim reals; with some bytes asking for it, a 3-vector is normalised (so
 * directions near the unit sphere are common) or given a chosen length. */
static inline void MCW_FN(fz_point)(fz_in *in, MCW_T *v, int dim) {
    int k;
    unsigned mode = fz_u8(in);
    for (k = 0; k < dim; ++k) v[k] = MCW_FN(fz_value)(in);
    if (dim == 3 && mode < 160) {
        double len = sqrt((double)v[0] * (double)v[0] + (double)v[1] * (double)v[1] +
                          (double)v[2] * (double)v[2]);
        double want = mode < 128 ? 1.0 : (double)MCW_FN(fz_special)(fz_u8(in));
        if (len > 0 && len < (double)FZ_MAX && want == want && fabs(want) <= 1e30) {
            for (k = 0; k < 3; ++k) v[k] = (MCW_T)((double)v[k] / len * want);
        }
    }
}
#undef FZ_MAX
