/* bench/naive.h -- the textbook formulas, written plainly over libm, as a renderer would
 * type them in: the "naive" baseline of `make bench`.  Included once per precision by
 * bench/loops.c, inside a precision context (MCW_T, MCW_FN, MCW_R); libm is called by its
 * own names (NV_EXP = expf / exp ...), never through the kit, whose MCW_EXP is mcwarp's.
 *
 * Each loop takes the benchmark's parameter values (bench/params.h) prepared once, as a
 * renderer would keep a material's constants, and then walks the points.  They are
 * baselines for speed only: no guards beyond what the textbook writes (max(0, .) under
 * a square root), no nudging off the horizon, no input checks.  Where the textbook map
 * differs from mcwarp's (the triangle, the truncated exponential), the distribution is
 * the same and the comment says so.
 *
 * NAIVE_LIST(X) names every loop: X(name), the C name of the mcwarp function it stands
 * for (forward stem, <stem>_pdf, the inverse, or a function of MCW_FUNCTIONS).
 */

/* libm itself, never the precision kit's names (NV_EXP, NV_LOG, NV_ATAN2 ... are
 * mcwarp's own vectorisable functions). */
#if MCW_PREC == 32
#define NV_POW powf
#define NV_EXP expf
#define NV_LOG logf
#define NV_SIN sinf
#define NV_COS cosf
#define NV_ATAN2 atan2f
#define NV_ERF erff
#define NV_SQRT sqrtf
#define NV_FABS fabsf
#define NV_COPYSIGN copysignf
#else
#define NV_POW pow
#define NV_EXP exp
#define NV_LOG log
#define NV_SIN sin
#define NV_COS cos
#define NV_ATAN2 atan2
#define NV_ERF erf
#define NV_SQRT sqrt
#define NV_FABS fabs
#define NV_COPYSIGN copysign
#endif
#define NV_PI MCW_R(3.14159265358979323846)
#define NV_POS(x) MCW_FN(nv_pos)(x)
#define NV_IN const MCW_T *in = (const MCW_T *)in_
#define NV_OUT MCW_T *out = (MCW_T *)out_

static MCW_T MCW_FN(nv_pos)(MCW_T x) { return x > 0 ? x : 0; }

/* The benchmark's raw parameter values in this precision (filled by MCW_FN(nv_init)). */
static MCW_T MCW_FN(nv_exponent), MCW_FN(nv_half_angle), MCW_FN(nv_one_minus_cos),
    MCW_FN(nv_kappa), MCW_FN(nv_g), MCW_FN(nv_alpha), MCW_FN(nv_rate), MCW_FN(nv_x_max);
static MCW_T MCW_FN(nv_axis)[3], MCW_FN(nv_vertices)[9];

static void MCW_FN(nv_init)(void) {
    static const double exponent[] = MCWB_exponent, half_angle[] = MCWB_half_angle,
                        omc[] = MCWB_one_minus_cos, kappa[] = MCWB_kappa, g[] = MCWB_g,
                        alpha[] = MCWB_alpha, rate[] = MCWB_rate, x_max[] = MCWB_x_max,
                        axis[] = MCWB_axis, vertices[] = MCWB_vertices;
    int k;
    MCW_FN(nv_exponent) = (MCW_T)exponent[0];
    MCW_FN(nv_half_angle) = (MCW_T)half_angle[0];
    MCW_FN(nv_one_minus_cos) = (MCW_T)omc[0];
    MCW_FN(nv_kappa) = (MCW_T)kappa[0];
    MCW_FN(nv_g) = (MCW_T)g[0];
    MCW_FN(nv_alpha) = (MCW_T)alpha[0]; /* isotropic: alpha_x (the benchmark's alpha_y is equal) */
    MCW_FN(nv_rate) = (MCW_T)rate[0];
    MCW_FN(nv_x_max) = (MCW_T)x_max[0];
    for (k = 0; k < 3; ++k) MCW_FN(nv_axis)[k] = (MCW_T)axis[k];
    for (k = 0; k < 9; ++k) MCW_FN(nv_vertices)[k] = (MCW_T)vertices[k];
}

/* A frame about the (normalised) axis, Duff et al. 2017 as printed in the paper. */
typedef struct { MCW_T t[3], b[3], n[3]; } MCW_FN(nv_frame);
static MCW_FN(nv_frame) MCW_FN(nv_make_frame)(void) {
    MCW_FN(nv_frame) f;
    const MCW_T *a = MCW_FN(nv_axis);
    MCW_T len = NV_SQRT(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    MCW_T nx = a[0] / len, ny = a[1] / len, nz = a[2] / len;
    MCW_T sign = NV_COPYSIGN(MCW_R(1.0), nz);
    MCW_T p = MCW_R(-1.0) / (sign + nz), q = nx * ny * p;
    f.t[0] = MCW_R(1.0) + sign * nx * nx * p; f.t[1] = sign * q; f.t[2] = -sign * nx;
    f.b[0] = q; f.b[1] = sign + ny * ny * p; f.b[2] = -ny;
    f.n[0] = nx; f.n[1] = ny; f.n[2] = nz;
    return f;
}

/* The inverse's azimuth in [0, 1). */
static MCW_T MCW_FN(nv_azimuth)(MCW_T x, MCW_T y) {
    MCW_T phi = NV_ATAN2(y, x);
    if (phi < 0) phi += 2 * NV_PI;
    return phi / (2 * NV_PI);
}

/* A direction (s cos phi, s sin phi, c) in the frame f, stored at o. */
#define NV_STORE_DIR(o, s, c, phi)                                                          \
    do {                                                                                    \
        (o)[0] = (s) * NV_COS(phi); (o)[1] = (s) * NV_SIN(phi); (o)[2] = (c);              \
    } while (0)
#define NV_STORE_DIR_FRAME(o, f, s, c, phi)                                                  \
    do {                                                                                    \
        MCW_T lx_ = (s) * NV_COS(phi), ly_ = (s) * NV_SIN(phi), lz_ = (c);                 \
        (o)[0] = lx_ * (f).t[0] + ly_ * (f).b[0] + lz_ * (f).n[0];                           \
        (o)[1] = lx_ * (f).t[1] + ly_ * (f).b[1] + lz_ * (f).n[1];                           \
        (o)[2] = lx_ * (f).t[2] + ly_ * (f).b[2] + lz_ * (f).n[2];                           \
    } while (0)
#define NV_DOT3(p, v) ((p)[0] * (v)[0] + (p)[1] * (v)[1] + (p)[2] * (v)[2])

/* ---- disks: polar (r = sqrt(u0)) and Shirley's concentric map with its branches ---- */
static void MCW_FN(nv_square_to_uniform_disk)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T r = NV_SQRT(in[2 * i]), phi = 2 * NV_PI * in[2 * i + 1];
        out[2 * i] = r * NV_COS(phi);
        out[2 * i + 1] = r * NV_SIN(phi);
    }
}
static void MCW_FN(nv_square_to_uniform_disk_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[2 * i], y = in[2 * i + 1];
        out[i] = x * x + y * y <= 1 ? 1 / NV_PI : 0;
    }
}
static void MCW_FN(nv_uniform_disk_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[2 * i], y = in[2 * i + 1];
        out[2 * i] = x * x + y * y;
        out[2 * i + 1] = MCW_FN(nv_azimuth)(x, y);
    }
}
static void MCW_FN(nv_square_to_uniform_disk_concentric)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T a = 2 * in[2 * i] - 1, b = 2 * in[2 * i + 1] - 1, r, phi;
        if (a == 0 && b == 0) {
            r = 0;
            phi = 0;
        } else if (a * a > b * b) {
            r = a;
            phi = (NV_PI / 4) * (b / a);
        } else {
            r = b;
            phi = NV_PI / 2 - (NV_PI / 4) * (a / b);
        }
        out[2 * i] = r * NV_COS(phi);
        out[2 * i + 1] = r * NV_SIN(phi);
    }
}
static void MCW_FN(nv_square_to_uniform_disk_concentric_pdf)(size_t n, const void *in_, void *out_) {
    MCW_FN(nv_square_to_uniform_disk_pdf)(n, in_, out_);
}
/* Shirley & Chiu 1997's inverse, by octant of the angle. */
static void MCW_FN(nv_uniform_disk_to_square_concentric)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[2 * i], y = in[2 * i + 1];
        MCW_T r = NV_SQRT(x * x + y * y), phi = NV_ATAN2(y, x), a, b;
        if (phi < -NV_PI / 4) phi += 2 * NV_PI;
        if (phi < NV_PI / 4) {
            a = r;
            b = phi * a / (NV_PI / 4);
        } else if (phi < 3 * NV_PI / 4) {
            b = r;
            a = -(phi - NV_PI / 2) * b / (NV_PI / 4);
        } else if (phi < 5 * NV_PI / 4) {
            a = -r;
            b = (phi - NV_PI) * a / (NV_PI / 4);
        } else {
            b = -r;
            a = -(phi - 3 * NV_PI / 2) * b / (NV_PI / 4);
        }
        out[2 * i] = (a + 1) / 2;
        out[2 * i + 1] = (b + 1) / 2;
    }
}

/* ---- sphere and hemisphere: z from u0, the azimuth from u1 ---- */
static void MCW_FN(nv_square_to_uniform_sphere)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T z = 1 - 2 * in[2 * i], r = NV_SQRT(NV_POS(1 - z * z)), phi = 2 * NV_PI * in[2 * i + 1];
        NV_STORE_DIR(out + 3 * i, r, z, phi);
    }
}
static void MCW_FN(nv_square_to_uniform_sphere_pdf)(size_t n, const void *in_, void *out_) {
    NV_OUT; size_t i;
    (void)in_;
    for (i = 0; i < n; ++i) out[i] = 1 / (4 * NV_PI);
}
static void MCW_FN(nv_uniform_sphere_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        out[2 * i] = (1 - in[3 * i + 2]) / 2;
        out[2 * i + 1] = MCW_FN(nv_azimuth)(in[3 * i], in[3 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_uniform_hemisphere)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T z = in[2 * i], r = NV_SQRT(NV_POS(1 - z * z)), phi = 2 * NV_PI * in[2 * i + 1];
        NV_STORE_DIR(out + 3 * i, r, z, phi);
    }
}
static void MCW_FN(nv_square_to_uniform_hemisphere_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) out[i] = in[3 * i + 2] > 0 ? 1 / (2 * NV_PI) : 0;
}
static void MCW_FN(nv_uniform_hemisphere_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        out[2 * i] = in[3 * i + 2];
        out[2 * i + 1] = MCW_FN(nv_azimuth)(in[3 * i], in[3 * i + 1]);
    }
}

/* ---- cosine hemisphere, Malley's method on the polar disk: sqrt(u0), 2 pi u1, sqrt(1 - r^2) ---- */
static void MCW_FN(nv_square_to_cosine_hemisphere)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T r = NV_SQRT(in[2 * i]), phi = 2 * NV_PI * in[2 * i + 1];
        NV_STORE_DIR(out + 3 * i, r, NV_SQRT(NV_POS(1 - r * r)), phi);
    }
}
static void MCW_FN(nv_square_to_cosine_hemisphere_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T z = in[3 * i + 2];
        out[i] = z > 0 ? z / NV_PI : 0;
    }
}
static void MCW_FN(nv_cosine_hemisphere_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[3 * i], y = in[3 * i + 1];
        out[2 * i] = x * x + y * y;
        out[2 * i + 1] = MCW_FN(nv_azimuth)(x, y);
    }
}

/* ---- Phong lobe: cos = u0^(1/(n+1)) (powf), pdf (n+1)/(2 pi) cos^n ---- */
static void MCW_FN(nv_square_to_phong_lobe)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = 1 / (MCW_FN(nv_exponent) + 1);
    for (i = 0; i < n; ++i) {
        MCW_T c = NV_POW(in[2 * i], e), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_phong_lobe_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent), k = (e + 1) / (2 * NV_PI);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2];
        out[i] = c > 0 ? k * NV_POW(c, e) : 0;
    }
}
static void MCW_FN(nv_phong_lobe_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent) + 1;
    for (i = 0; i < n; ++i) {
        out[2 * i] = NV_POW(in[3 * i + 2], e);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(in[3 * i], in[3 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_phong_lobe_axis)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = 1 / (MCW_FN(nv_exponent) + 1);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        MCW_T c = NV_POW(in[2 * i], e), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR_FRAME(out + 3 * i, f, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_phong_lobe_axis_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent), k = (e + 1) / (2 * NV_PI);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        MCW_T c = NV_DOT3(in + 3 * i, f.n);
        out[i] = c > 0 ? k * NV_POW(c, e) : 0;
    }
}
static void MCW_FN(nv_phong_lobe_axis_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent) + 1;
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        out[2 * i] = NV_POW(NV_DOT3(w, f.n), e);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(NV_DOT3(w, f.t), NV_DOT3(w, f.b));
    }
}

/* ---- cones and caps: cos = 1 - u0 (1 - cos_max) (PBRT's SampleUniformCone) ---- */
#define NV_CONE(name, setup, framed)                                                         \
    static void MCW_FN(nv_square_to_##name)(size_t n, const void *in_, void *out_) {        \
        NV_IN; NV_OUT; size_t i;                                                            \
        MCW_T cos_max = setup;                                                              \
        MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();                                       \
        (void)f;                                                                            \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_T c = 1 - in[2 * i] * (1 - cos_max), s = NV_SQRT(NV_POS(1 - c * c));      \
            if (framed) NV_STORE_DIR_FRAME(out + 3 * i, f, s, c, 2 * NV_PI * in[2 * i + 1]); \
            else NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);                 \
        }                                                                                   \
    }                                                                                       \
    static void MCW_FN(nv_square_to_##name##_pdf)(size_t n, const void *in_, void *out_) {  \
        NV_IN; NV_OUT; size_t i;                                                            \
        MCW_T cos_max = setup, p = 1 / (2 * NV_PI * (1 - cos_max));                         \
        MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();                                       \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_T c = framed ? NV_DOT3(in + 3 * i, f.n) : in[3 * i + 2];                    \
            out[i] = c >= cos_max ? p : 0;                                                  \
        }                                                                                   \
    }                                                                                       \
    static void MCW_FN(nv_##name##_to_square)(size_t n, const void *in_, void *out_) {      \
        NV_IN; NV_OUT; size_t i;                                                            \
        MCW_T cos_max = setup;                                                              \
        MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();                                       \
        for (i = 0; i < n; ++i) {                                                           \
            const MCW_T *w = in + 3 * i;                                                    \
            MCW_T c = framed ? NV_DOT3(w, f.n) : w[2];                                      \
            out[2 * i] = (1 - c) / (1 - cos_max);                                           \
            out[2 * i + 1] = framed ? MCW_FN(nv_azimuth)(NV_DOT3(w, f.t), NV_DOT3(w, f.b))  \
                                    : MCW_FN(nv_azimuth)(w[0], w[1]);                       \
        }                                                                                   \
    }
NV_CONE(uniform_cone, NV_COS(MCW_FN(nv_half_angle)), 0)
NV_CONE(uniform_cone_axis, NV_COS(MCW_FN(nv_half_angle)), 1)
NV_CONE(uniform_cap, 1 - MCW_FN(nv_one_minus_cos), 0)
NV_CONE(uniform_cap_axis, 1 - MCW_FN(nv_one_minus_cos), 1)

/* ---- von Mises-Fisher (Jakob 2012's formula, without its 1 - cos rewriting) ---- */
static void MCW_FN(nv_square_to_von_mises_fisher)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), e = NV_EXP(-2 * k);
    for (i = 0; i < n; ++i) {
        MCW_T u = in[2 * i], c = 1 + NV_LOG(u + (1 - u) * e) / k, s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_von_mises_fisher_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), norm = k / (2 * NV_PI * (1 - NV_EXP(-2 * k)));
    for (i = 0; i < n; ++i) out[i] = norm * NV_EXP(k * (in[3 * i + 2] - 1));
}

/* ---- Henyey-Greenstein (PBRT-v3's inverse cdf; g > 0 scatters towards +z) ---- */
static void MCW_FN(nv_square_to_henyey_greenstein)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    for (i = 0; i < n; ++i) {
        MCW_T sq = (1 - g * g) / (1 + g - 2 * g * in[2 * i]);
        MCW_T c = (1 + g * g - sq * sq) / (2 * g), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_henyey_greenstein_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    for (i = 0; i < n; ++i) {
        MCW_T d = 1 + g * g - 2 * g * in[3 * i + 2];
        out[i] = (1 - g * g) / (4 * NV_PI * d * NV_SQRT(d));
    }
}

/* ---- microfacet normals (Walter et al. 2007), isotropic alpha ---- */
static void MCW_FN(nv_square_to_ggx)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T u = in[2 * i], t2 = a2 * u / (1 - u);
        MCW_T c = 1 / NV_SQRT(1 + t2), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_ggx_d)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2], d = (a2 - 1) * c * c + 1;
        out[i] = c > 0 ? a2 / (NV_PI * d * d) : 0;
    }
}
static void MCW_FN(nv_square_to_ggx_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2], d = (a2 - 1) * c * c + 1;
        out[i] = c > 0 ? a2 * c / (NV_PI * d * d) : 0;
    }
}
static void MCW_FN(nv_ggx_g1)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2], c2 = c * c, t2 = (1 - c2) / c2;
        out[i] = 2 / (1 + NV_SQRT(1 + a2 * t2));
    }
}
static void MCW_FN(nv_square_to_beckmann)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T t2 = -a2 * NV_LOG(1 - in[2 * i]);
        MCW_T c = 1 / NV_SQRT(1 + t2), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_beckmann_d)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2], c2 = c * c;
        out[i] = c > 0 ? NV_EXP(-(1 - c2) / (c2 * a2)) / (NV_PI * a2 * c2 * c2) : 0;
    }
}
static void MCW_FN(nv_square_to_beckmann_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2], c2 = c * c;
        out[i] = c > 0 ? NV_EXP(-(1 - c2) / (c2 * a2)) / (NV_PI * a2 * c2 * c) : 0;
    }
}
static void MCW_FN(nv_square_to_blinn_phong)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = 1 / (MCW_FN(nv_exponent) + 2);
    for (i = 0; i < n; ++i) {
        MCW_T c = NV_POW(in[2 * i], e), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR(out + 3 * i, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_blinn_phong_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent), k = (e + 2) / (2 * NV_PI);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2];
        out[i] = c > 0 ? k * NV_POW(c, e + 1) : 0;
    }
}

/* ---- profiles ---- */
static void MCW_FN(nv_interval_to_tent)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T u = in[i];
        out[i] = u < MCW_R(0.5) ? NV_SQRT(2 * u) - 1 : 1 - NV_SQRT(2 - 2 * u);
    }
}
static void MCW_FN(nv_interval_to_tent_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) out[i] = NV_POS(1 - NV_FABS(in[i]));
}
/* -log(1 - u (1 - e^(-rate x_max))) / rate: the same truncated density, in log, not log1p. */
static void MCW_FN(nv_interval_to_exponential)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T r = MCW_FN(nv_rate), m = 1 - NV_EXP(-r * MCW_FN(nv_x_max));
    for (i = 0; i < n; ++i) out[i] = -NV_LOG(1 - in[i] * m) / r;
}
static void MCW_FN(nv_interval_to_exponential_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T r = MCW_FN(nv_rate), xm = MCW_FN(nv_x_max), k = r / (1 - NV_EXP(-r * xm));
    for (i = 0; i < n; ++i) {
        MCW_T x = in[i];
        out[i] = x >= 0 && x <= xm ? k * NV_EXP(-r * x) : 0;
    }
}
static void MCW_FN(nv_interval_to_std_normal_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = 1 / NV_SQRT(2 * NV_PI);
    for (i = 0; i < n; ++i) out[i] = k * NV_EXP(-in[i] * in[i] / 2);
}
/* Box-Muller. */
static void MCW_FN(nv_square_to_std_normal)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T r = NV_SQRT(-2 * NV_LOG(1 - in[2 * i])), phi = 2 * NV_PI * in[2 * i + 1];
        out[2 * i] = r * NV_COS(phi);
        out[2 * i + 1] = r * NV_SIN(phi);
    }
}
static void MCW_FN(nv_square_to_std_normal_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[2 * i], y = in[2 * i + 1];
        out[i] = NV_EXP(-(x * x + y * y) / 2) / (2 * NV_PI);
    }
}

/* ---- triangles: the square-root map b0 = 1 - sqrt(u0), b1 = u1 sqrt(u0) (the same uniform
 * density as Heitz's map, another parametrisation) ---- */
static void MCW_FN(nv_square_to_uniform_triangle)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T s = NV_SQRT(in[2 * i]);
        out[2 * i] = 1 - s;
        out[2 * i + 1] = in[2 * i + 1] * s;
    }
}
static void MCW_FN(nv_square_to_uniform_triangle_3d)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    const MCW_T *v = MCW_FN(nv_vertices);
    for (i = 0; i < n; ++i) {
        MCW_T s = NV_SQRT(in[2 * i]), b0 = 1 - s, b1 = in[2 * i + 1] * s, b2 = 1 - b0 - b1;
        int k;
        for (k = 0; k < 3; ++k) out[3 * i + k] = b0 * v[k] + b1 * v[3 + k] + b2 * v[6 + k];
    }
}

/* ---- inverses and densities of the lobes (the same textbook formulas, solved for u) ---- */
static void MCW_FN(nv_ggx_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        MCW_T z2 = w[2] * w[2], t2 = (1 - z2) / z2;
        out[2 * i] = t2 / (a2 + t2);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(w[0], w[1]);
    }
}
static void MCW_FN(nv_ggx_lambda)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T z2 = in[3 * i + 2] * in[3 * i + 2], t2 = (1 - z2) / z2;
        out[i] = (NV_SQRT(1 + a2 * t2) - 1) / 2;
    }
}
static void MCW_FN(nv_beckmann_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T a2 = MCW_FN(nv_alpha) * MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        MCW_T z2 = w[2] * w[2], t2 = (1 - z2) / z2;
        out[2 * i] = 1 - NV_EXP(-t2 / a2);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(w[0], w[1]);
    }
}
/* Walter et al. 2007, eq. 27 with erf, not its rational approximation. */
static void MCW_FN(nv_beckmann_lambda)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T alpha = MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T z = NV_FABS(in[3 * i + 2]), s = NV_SQRT(NV_POS(1 - z * z)), a = z / (alpha * s);
        out[i] = (NV_ERF(a) - 1) / 2 + NV_EXP(-a * a) / (2 * a * NV_SQRT(NV_PI));
    }
}
static void MCW_FN(nv_beckmann_g1)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T alpha = MCW_FN(nv_alpha);
    for (i = 0; i < n; ++i) {
        MCW_T z = NV_FABS(in[3 * i + 2]), s = NV_SQRT(NV_POS(1 - z * z)), a = z / (alpha * s);
        out[i] = 1 / (1 + (NV_ERF(a) - 1) / 2 + NV_EXP(-a * a) / (2 * a * NV_SQRT(NV_PI)));
    }
}
static void MCW_FN(nv_blinn_phong_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent) + 2;
    for (i = 0; i < n; ++i) {
        out[2 * i] = NV_POW(in[3 * i + 2], e);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(in[3 * i], in[3 * i + 1]);
    }
}
static void MCW_FN(nv_blinn_phong_d)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T e = MCW_FN(nv_exponent), k = (e + 2) / (2 * NV_PI);
    for (i = 0; i < n; ++i) {
        MCW_T c = in[3 * i + 2];
        out[i] = c > 0 ? k * NV_POW(c, e) : 0;
    }
}
static void MCW_FN(nv_von_mises_fisher_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), e = NV_EXP(-2 * k);
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        out[2 * i] = (NV_EXP(k * (w[2] - 1)) - e) / (1 - e);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(w[0], w[1]);
    }
}
static void MCW_FN(nv_square_to_von_mises_fisher_axis)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), e = NV_EXP(-2 * k);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        MCW_T u = in[2 * i], c = 1 + NV_LOG(u + (1 - u) * e) / k, s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR_FRAME(out + 3 * i, f, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_von_mises_fisher_axis_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), norm = k / (2 * NV_PI * (1 - NV_EXP(-2 * k)));
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) out[i] = norm * NV_EXP(k * (NV_DOT3(in + 3 * i, f.n) - 1));
}
static void MCW_FN(nv_von_mises_fisher_axis_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T k = MCW_FN(nv_kappa), e = NV_EXP(-2 * k);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        out[2 * i] = (NV_EXP(k * (NV_DOT3(w, f.n) - 1)) - e) / (1 - e);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(NV_DOT3(w, f.t), NV_DOT3(w, f.b));
    }
}
/* u from cos: sq = sqrt(1 + g^2 - 2 g cos) = (1 - g^2) / (1 + g - 2 g u). */
static void MCW_FN(nv_henyey_greenstein_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        MCW_T sq = NV_SQRT(1 + g * g - 2 * g * w[2]);
        out[2 * i] = (1 + g - (1 - g * g) / sq) / (2 * g);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(w[0], w[1]);
    }
}
static void MCW_FN(nv_square_to_henyey_greenstein_axis)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        MCW_T sq = (1 - g * g) / (1 + g - 2 * g * in[2 * i]);
        MCW_T c = (1 + g * g - sq * sq) / (2 * g), s = NV_SQRT(NV_POS(1 - c * c));
        NV_STORE_DIR_FRAME(out + 3 * i, f, s, c, 2 * NV_PI * in[2 * i + 1]);
    }
}
static void MCW_FN(nv_square_to_henyey_greenstein_axis_pdf)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        MCW_T d = 1 + g * g - 2 * g * NV_DOT3(in + 3 * i, f.n);
        out[i] = (1 - g * g) / (4 * NV_PI * d * NV_SQRT(d));
    }
}
static void MCW_FN(nv_henyey_greenstein_axis_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T g = MCW_FN(nv_g);
    MCW_FN(nv_frame) f = MCW_FN(nv_make_frame)();
    for (i = 0; i < n; ++i) {
        const MCW_T *w = in + 3 * i;
        MCW_T sq = NV_SQRT(1 + g * g - 2 * g * NV_DOT3(w, f.n));
        out[2 * i] = (1 + g - (1 - g * g) / sq) / (2 * g);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(NV_DOT3(w, f.t), NV_DOT3(w, f.b));
    }
}
static void MCW_FN(nv_exponential_to_interval)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    MCW_T r = MCW_FN(nv_rate), m = 1 - NV_EXP(-r * MCW_FN(nv_x_max));
    for (i = 0; i < n; ++i) out[i] = (1 - NV_EXP(-r * in[i])) / m;
}
static void MCW_FN(nv_tent_to_interval)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[i];
        out[i] = x < 0 ? (x + 1) * (x + 1) / 2 : 1 - (1 - x) * (1 - x) / 2;
    }
}
static void MCW_FN(nv_std_normal_to_square)(size_t n, const void *in_, void *out_) {
    NV_IN; NV_OUT; size_t i;
    for (i = 0; i < n; ++i) {
        MCW_T x = in[2 * i], y = in[2 * i + 1];
        out[2 * i] = 1 - NV_EXP(-(x * x + y * y) / 2);
        out[2 * i + 1] = MCW_FN(nv_azimuth)(x, y);
    }
}

#define NAIVE_LIST(X)                                                                       \
    X(square_to_uniform_disk) X(square_to_uniform_disk_pdf) X(uniform_disk_to_square)       \
    X(square_to_uniform_disk_concentric) X(square_to_uniform_disk_concentric_pdf)           \
    X(uniform_disk_to_square_concentric)                                                    \
    X(square_to_uniform_sphere) X(square_to_uniform_sphere_pdf) X(uniform_sphere_to_square) \
    X(square_to_uniform_hemisphere) X(square_to_uniform_hemisphere_pdf)                     \
    X(uniform_hemisphere_to_square)                                                         \
    X(square_to_cosine_hemisphere) X(square_to_cosine_hemisphere_pdf)                       \
    X(cosine_hemisphere_to_square)                                                          \
    X(square_to_phong_lobe) X(square_to_phong_lobe_pdf) X(phong_lobe_to_square)             \
    X(square_to_phong_lobe_axis) X(square_to_phong_lobe_axis_pdf) X(phong_lobe_axis_to_square) \
    X(square_to_uniform_cone) X(square_to_uniform_cone_pdf) X(uniform_cone_to_square)       \
    X(square_to_uniform_cone_axis) X(square_to_uniform_cone_axis_pdf)                       \
    X(uniform_cone_axis_to_square)                                                          \
    X(square_to_uniform_cap) X(square_to_uniform_cap_pdf) X(uniform_cap_to_square)          \
    X(square_to_uniform_cap_axis) X(square_to_uniform_cap_axis_pdf) X(uniform_cap_axis_to_square) \
    X(square_to_von_mises_fisher) X(square_to_von_mises_fisher_pdf)                         \
    X(square_to_henyey_greenstein) X(square_to_henyey_greenstein_pdf)                       \
    X(square_to_ggx) X(square_to_ggx_pdf) X(ggx_d) X(ggx_g1)                                \
    X(square_to_beckmann) X(square_to_beckmann_pdf) X(beckmann_d)                           \
    X(square_to_blinn_phong) X(square_to_blinn_phong_pdf)                                   \
    X(interval_to_tent) X(interval_to_tent_pdf)                                             \
    X(interval_to_exponential) X(interval_to_exponential_pdf) X(interval_to_std_normal_pdf) \
    X(square_to_std_normal) X(square_to_std_normal_pdf)                                     \
    X(square_to_uniform_triangle) X(square_to_uniform_triangle_3d)                         \
    X(ggx_to_square) X(ggx_lambda) X(beckmann_to_square) X(beckmann_lambda) X(beckmann_g1)  \
    X(blinn_phong_to_square) X(blinn_phong_d) X(von_mises_fisher_to_square)                 \
    X(square_to_von_mises_fisher_axis) X(square_to_von_mises_fisher_axis_pdf)               \
    X(von_mises_fisher_axis_to_square) X(henyey_greenstein_to_square)                       \
    X(square_to_henyey_greenstein_axis) X(square_to_henyey_greenstein_axis_pdf)             \
    X(henyey_greenstein_axis_to_square) X(exponential_to_interval) X(tent_to_interval)      \
    X(std_normal_to_square)

#undef NV_POW
#undef NV_EXP
#undef NV_LOG
#undef NV_SIN
#undef NV_COS
#undef NV_ATAN2
#undef NV_ERF
#undef NV_SQRT
#undef NV_FABS
#undef NV_COPYSIGN
#undef NV_PI
#undef NV_POS
#undef NV_IN
#undef NV_OUT
#undef NV_STORE_DIR
#undef NV_STORE_DIR_FRAME
#undef NV_DOT3
#undef NV_CONE
