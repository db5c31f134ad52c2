/* examples/render.c -- a small direct-lighting renderer built on mcwarp's warps.
 *
 * The lecture's scene: a ground plane, a diffuse sphere, a glossy (Phong) sphere, a
 * rough-metal (GGX microfacet) sphere, two area lights (a sphere and a quad) and a sky.
 * Every pixel estimates the light reflected towards the camera at the first surface its
 * (pixel-centre) ray hits,
 *
 *     L_o(x, wo) = integral over the hemisphere of  f(wo, wi) L_in(x, wi) cos(theta_i) dwi,
 *
 * where L_in is a light's radiance if a ray from x along wi hits that light first, the
 * sky's if it escapes, and 0 if it hits other geometry (direct light only, no bounces).
 * The Monte Carlo estimator averages f L_in cos / p(wi) over directions wi drawn from a
 * density p; the strategies differ only in p, so every image converges to the same
 * picture, and the noise shows how well p follows the integrand:
 *
 *   uniform  p = 1 / (2 pi), the whole hemisphere ("no importance sampling");
 *   cosine   p = cos / pi: follows the cosine factor;
 *   brdf     p follows f cos: cosine on diffuse surfaces, the Phong lobe about the mirror
 *            direction on the glossy sphere ("with importance sampling"), the GGX normals
 *            visible from the camera, reflected, on the rough metal;
 *   light    each light's term by sampling its solid angle (the cone of directions the
 *            sphere subtends; the spherical rectangle of the quad), the sky's term by a
 *            brdf sample that counts only the sky: three rays per sample, each term
 *            estimated once;
 *   mis      the same three samples, but each light's term is taken from its own sample
 *            and from the brdf sample, weighted by the power heuristic (Veach 1995):
 *            the light sample wins for small lights and
 *            rough surfaces (the diffuse and metal spheres), the brdf sample for sharp
 *            lobes (the glossy sphere's reflection of the light).
 *
 * Every random number of pixel i comes from its own PCG32 stream (seed, stream i), so an
 * image does not depend on the number of threads.  Output: PFM (linear radiance) and PNG
 * or PPM (tone mapped: clamp, sRGB).  With --ref, the RMSE against a reference PFM.
 *
 * The mcwarp modules it uses, listed once (`make render` compiles it against the headers
 * of exactly these modules, so using another one is a compile error):
 * MODULES: sphere disk cosine phong cone frame mis microfacet profile rectangle
 */
#define _POSIX_C_SOURCE 200112L /* clock_gettime */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mcwarp/cone.h"       /* uniform in the cone of directions of a sphere light */
#include "mcwarp/cosine.h"     /* cosine-weighted hemisphere */
#include "mcwarp/frame.h"      /* local (normal = +z) <-> world */
#include "mcwarp/microfacet.h" /* GGX: D, G2, visible normals */
#include "mcwarp/mis.h"        /* power heuristic */
#include "mcwarp/pcg32.h"      /* random numbers, one stream per pixel */
#include "mcwarp/phong.h"      /* the Phong lobe about an axis */
#include "mcwarp/rectangle.h"  /* uniform in the solid angle of a quad light */
#include "mcwarp/sphere.h"     /* uniform hemisphere */

#define PI 3.14159265358979323846

typedef mcw_vec3_f64 vec3;
static vec3 v3(double x, double y, double z) { return mcw_make_vec3_f64(x, y, z); }
static vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3 mul(vec3 a, vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static vec3 scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static double dot(vec3 a, vec3 b) { return mcw_dot_f64(a, b); }
static vec3 normalize(vec3 a) { return scale(a, 1.0 / sqrt(dot(a, a))); }

/* ------------------------------------------------------------------ the scene */
enum { MAT_DIFFUSE, MAT_PHONG, MAT_METAL, MAT_LIGHT };
typedef struct { vec3 centre; double radius; int material; vec3 colour; } sphere;

#define N_SPHERES 4
#define LIGHT 3                /* index of the sphere light */
#define PHONG_EXPONENT 400.0   /* cos^n lobe of the glossy sphere */
#define METAL_ALPHA 0.3        /* GGX roughness of the metal sphere */
static const sphere spheres[N_SPHERES] = {
    {{-1.9, 0.8, 0.0}, 0.8, MAT_DIFFUSE, {0.75, 0.28, 0.22}}, /* albedo */
    {{0.0, 0.8, 0.0}, 0.8, MAT_PHONG, {0.9, 0.9, 0.9}},       /* specular colour */
    {{1.9, 0.8, 0.0}, 0.8, MAT_METAL, {0.95, 0.64, 0.54}},    /* Fresnel F0 (copper) */
    {{-0.9, 3.3, 2.2}, 0.45, MAT_LIGHT, {60.0, 54.0, 44.0}},  /* emitted radiance */
};

/* The quad light: a rectangle at height QUAD_Y, edges along x and z (trace() assumes
 * so), emitting downwards only. */
#define QUAD_Y 3.6
static const vec3 quad_corner = {0.6, QUAD_Y, -1.2}, quad_ex = {1.6, 0.0, 0.0}, quad_ey = {0.0, 0.0, 1.0};
static const vec3 quad_radiance = {12.0, 15.0, 20.0};

typedef struct { int sky; } scene; /* "full": sky on; "area": the area lights alone */

/* The sky: a vertical gradient above the horizon (every ray below it hits the ground). */
static vec3 sky_radiance(const scene *sc, vec3 w) {
    double t = w.y > 0 ? w.y : 0;
    if (!sc->sky) return v3(0, 0, 0);
    return add(scale(v3(0.55, 0.62, 0.75), 1 - t), scale(v3(0.12, 0.22, 0.55), t));
}

/* Ground albedo: a checkerboard of unit squares. */
static vec3 ground_albedo(vec3 p) {
    int k = ((int)floor(p.x) + (int)floor(p.z)) & 1;
    return k ? v3(0.55, 0.55, 0.55) : v3(0.3, 0.3, 0.3);
}

#define GROUND N_SPHERES
#define QUAD (N_SPHERES + 1)
typedef struct { double t; int id; } hit; /* id: a sphere's index, GROUND, QUAD, -1 = none */

/* Nearest intersection of the ray o + t d (|d| = 1) with t > 0. */
static hit trace(vec3 o, vec3 d) {
    hit h;
    int i;
    h.t = HUGE_VAL; h.id = -1;
    if (d.y < 0) { h.t = -o.y / d.y; h.id = GROUND; } /* the ground plane y = 0 */
    if (d.y != 0 && (QUAD_Y - o.y) / d.y > 1e-9) {     /* the quad */
        double t = (QUAD_Y - o.y) / d.y, x = o.x + t * d.x - quad_corner.x, z = o.z + t * d.z - quad_corner.z;
        if (x >= 0 && x <= quad_ex.x && z >= 0 && z <= quad_ey.z && t < h.t) { h.t = t; h.id = QUAD; }
    }
    for (i = 0; i < N_SPHERES; ++i) {
        vec3 oc = sub(o, spheres[i].centre);
        double b = dot(oc, d), c = dot(oc, oc) - spheres[i].radius * spheres[i].radius;
        double disc = b * b - c, t;
        if (disc < 0) continue;
        t = -b - sqrt(disc);
        if (t <= 1e-9) t = -b + sqrt(disc); /* the origin is inside or on the sphere */
        if (t > 1e-9 && t < h.t) { h.t = t; h.id = i; }
    }
    return h;
}

/* ------------------------------------------------------------------ the BRDFs */
typedef struct {
    vec3 p, n;        /* point (already nudged off the surface) and unit normal */
    mcw_frame_f64 frame;
    int material;
    vec3 colour;      /* diffuse albedo or Phong specular colour */
    vec3 mirror;      /* the mirror direction of wo, the Phong lobe's axis */
    vec3 wo_local;    /* towards the camera, in the frame (the microfacet view) */
    vec3 cone_axis;   /* the cone of directions to the sphere light ... */
    double cone_omc;  /* ... and 1 - cos of its half-angle */
    mcw_spherical_rectangle_f64 quad; /* the quad light as seen from p */
    int quad_ok;      /* 0 if p is not below the quad (nothing to sample) */
} surface;

/* f(wo, wi) for wi above the surface.  Phong (normalised, Lafortune and Willems 1994):
 * f = ks (n + 2) / (2 pi) cos^n(alpha), alpha the angle between wi and the mirror
 * direction; written as ks (n + 2)/(n + 1) times the lobe's own pdf (n + 1)/(2 pi) cos^n. */
static vec3 brdf(const surface *s, vec3 wi) {
    if (s->material == MAT_DIFFUSE) return scale(s->colour, 1 / PI);
    if (s->material == MAT_METAL) {
        /* Cook-Torrance: D(m) G2 F / (4 cos_o cos_i), m the half vector (Walter et al.
         * 2007), F Schlick's approximation.  mcwarp's microfacet "wi" is the view. */
        mcw_vec2_f64 a = {METAL_ALPHA, METAL_ALPHA};
        vec3 l = mcw_frame_to_local_f64(s->frame, wi), v = s->wo_local, m = normalize(add(l, v));
        double c = 1 - dot(l, m), c5 = c * c * c * c * c;
        vec3 fresnel = add(s->colour, scale(sub(v3(1, 1, 1), s->colour), c5));
        if (l.z <= 0 || v.z <= 0) return v3(0, 0, 0);
        return scale(fresnel, mcw_ggx_d_f64(m, a) * mcw_ggx_g2_f64(v, a, l) / (4 * l.z * v.z));
    }
    return scale(s->colour, (PHONG_EXPONENT + 2) / (PHONG_EXPONENT + 1) *
                            mcw_square_to_phong_lobe_axis_pdf_f64(wi, PHONG_EXPONENT, s->mirror));
}

/* A direction from the density that follows f cos, and that density (solid angle). */
static vec3 sample_brdf(const surface *s, mcw_vec2_f64 u) {
    if (s->material == MAT_DIFFUSE)
        return mcw_frame_to_world_f64(s->frame, mcw_square_to_cosine_hemisphere_f64(u));
    if (s->material == MAT_METAL) { /* a visible normal m, and the view reflected about it */
        mcw_vec2_f64 a = {METAL_ALPHA, METAL_ALPHA};
        vec3 v = s->wo_local, m = mcw_square_to_ggx_visible_f64(u, a, v);
        return mcw_frame_to_world_f64(s->frame, sub(scale(m, 2 * dot(v, m)), v));
    }
    return mcw_square_to_phong_lobe_axis_f64(u, PHONG_EXPONENT, s->mirror);
}
static double pdf_brdf(const surface *s, vec3 wi) {
    if (s->material == MAT_DIFFUSE)
        return mcw_square_to_cosine_hemisphere_pdf_f64(mcw_frame_to_local_f64(s->frame, wi));
    if (s->material == MAT_METAL) {
        mcw_vec2_f64 a = {METAL_ALPHA, METAL_ALPHA};
        return mcw_ggx_visible_reflect_pdf_f64(mcw_frame_to_local_f64(s->frame, wi), a, s->wo_local);
    }
    return mcw_square_to_phong_lobe_axis_pdf_f64(wi, PHONG_EXPONENT, s->mirror);
}

/* ------------------------------------------------------------------ the lights */
enum { NO_LIGHT, SPHERE_LIGHT, QUAD_LIGHT };

/* Prepared once per shading point, sampled spp times.  The sphere: the cone of directions
 * from p, its axis and 1 - cos(half-angle) from sin^2 = (r/d)^2 as sin^2 / (1 + cos),
 * which does not cancel for a far light.  The quad: its spherical rectangle from p (Urena
 * et al. 2013); refused (status) if p is in its plane. */
static void prepare_lights(surface *s) {
    vec3 to = sub(spheres[LIGHT].centre, s->p);
    double d2 = dot(to, to), s2 = spheres[LIGHT].radius * spheres[LIGHT].radius / d2;
    s->cone_axis = scale(to, 1 / sqrt(d2));
    s->cone_omc = s2 / (1 + sqrt(1 - s2));
    s->quad_ok = s->p.y < QUAD_Y &&
                 mcw_spherical_rectangle_setup_f64(sub(quad_corner, s->p), quad_ex, quad_ey, &s->quad) == MCW_OK;
}

/* A direction towards light k, uniform in its solid angle, and that density. */
static vec3 sample_light(const surface *s, int k, mcw_vec2_f64 u) {
    if (k == SPHERE_LIGHT) return mcw_square_to_uniform_cap_axis_f64(u, s->cone_omc, s->cone_axis);
    return mcw_square_to_spherical_rectangle_f64(u, s->quad);
}
static double pdf_light(const surface *s, int k, vec3 wi) {
    if (k == SPHERE_LIGHT) return mcw_square_to_uniform_cap_axis_pdf_f64(wi, s->cone_omc, s->cone_axis);
    return s->quad_ok ? mcw_square_to_spherical_rectangle_pdf_f64(wi, s->quad) : 0;
}

/* ------------------------------------------------------------------ the estimators */
enum { S_UNIFORM, S_COSINE, S_BRDF, S_LIGHT, S_MIS, N_STRATEGIES };
static const char *strategy_names[N_STRATEGIES] = {"uniform", "cosine", "brdf", "light", "mis"};

/* The radiance arriving along the ray p + t wi; *light says which light it came from. */
static vec3 incoming(const scene *sc, vec3 p, vec3 wi, int *light) {
    hit h = trace(p, wi);
    *light = h.id == LIGHT ? SPHERE_LIGHT : h.id == QUAD && wi.y > 0 ? QUAD_LIGHT : NO_LIGHT;
    if (*light == SPHERE_LIGHT) return spheres[LIGHT].colour;
    if (*light == QUAD_LIGHT) return quad_radiance;
    return h.id < 0 ? sky_radiance(sc, wi) : v3(0, 0, 0);
}

static mcw_vec2_f64 next2(mcw_pcg32 *rng) {
    mcw_vec2_f64 u;
    u.x = mcw_pcg32_next_f64(rng); /* two statements: the order of two calls in one */
    u.y = mcw_pcg32_next_f64(rng); /* initialiser is unspecified in C */
    return u;
}

/* One sample of f L_in cos / p at the surface s, for the given strategy. */
static vec3 estimate(const scene *sc, const surface *s, int strategy, mcw_pcg32 *rng) {
    vec3 result = v3(0, 0, 0), wi, li;
    double p, c;
    int on_light;
    if (strategy == S_UNIFORM || strategy == S_COSINE || strategy == S_BRDF) {
        mcw_vec2_f64 u = next2(rng);
        if (strategy == S_UNIFORM) {
            wi = mcw_frame_to_world_f64(s->frame, mcw_square_to_uniform_hemisphere_f64(u));
            p = 1 / (2 * PI);
        } else if (strategy == S_COSINE) {
            mcw_vec3_f64 local = mcw_square_to_cosine_hemisphere_f64(u);
            wi = mcw_frame_to_world_f64(s->frame, local);
            p = mcw_square_to_cosine_hemisphere_pdf_f64(local);
        } else {
            wi = sample_brdf(s, u);
            p = pdf_brdf(s, wi);
        }
        c = dot(wi, s->n);
        if (c <= 0) return result; /* a lobe sample below the surface: f cos = 0 */
        li = incoming(sc, s->p, wi, &on_light);
        return scale(mul(brdf(s, wi), li), c / p);
    }
    /* S_LIGHT and S_MIS: one sample of each light, one of the brdf. */
    {
        int k;
        double pb;
        for (k = SPHERE_LIGHT; k <= QUAD_LIGHT; ++k) {
            mcw_vec2_f64 u = next2(rng); /* drawn even if unused: streams stay aligned */
            double pl;
            if (k == QUAD_LIGHT && !s->quad_ok) continue;
            wi = sample_light(s, k, u);
            pl = pdf_light(s, k, wi);
            c = dot(wi, s->n);
            if (c <= 0) continue;
            li = incoming(sc, s->p, wi, &on_light);
            if (on_light == k) { /* not hidden by other geometry */
                double w = strategy == S_MIS ? mcw_power_heuristic2_f64(1, pl, 1, pdf_brdf(s, wi)) : 1;
                result = add(result, scale(mul(brdf(s, wi), li), w * c / pl));
            }
        }
        if (!sc->sky && strategy == S_LIGHT) return result; /* nothing left for it to find */
        wi = sample_brdf(s, next2(rng));
        pb = pdf_brdf(s, wi);
        c = dot(wi, s->n);
        if (c > 0) {
            li = incoming(sc, s->p, wi, &on_light);
            if (on_light != NO_LIGHT) { /* a light's term: its own sample's alone, or MIS */
                double w = strategy == S_MIS ? mcw_power_heuristic2_f64(1, pb, 1, pdf_light(s, on_light, wi)) : 0;
                li = scale(li, w);
            }
            result = add(result, scale(mul(brdf(s, wi), li), c / pb)); /* and the sky's term */
        }
        return result;
    }
}

/* ------------------------------------------------------------------ camera and pixels */
typedef struct {
    const scene *sc;
    int width, height, spp, strategy, threads, index;
    unsigned long long seed;
    float *image; /* width * height * 3, row 0 at the top */
} job;

static vec3 camera_ray(const job *jb, int x, int y) {
    const vec3 eye = {0.0, 1.7, 6.8}, look = {0.0, 0.9, 0.0};
    const double tan_half = tan(0.5 * 38.0 * PI / 180.0); /* vertical field of view 38 deg */
    vec3 fwd = normalize(sub(look, eye)), right = normalize(v3(-fwd.z, 0, fwd.x));
    vec3 up = v3(right.y * fwd.z - right.z * fwd.y, right.z * fwd.x - right.x * fwd.z,
                 right.x * fwd.y - right.y * fwd.x);
    double sx = (2 * (x + 0.5) / jb->width - 1) * tan_half * jb->width / jb->height;
    double sy = (1 - 2 * (y + 0.5) / jb->height) * tan_half;
    return normalize(add(fwd, add(scale(right, sx), scale(up, sy))));
}

static vec3 render_pixel(const job *jb, int x, int y) {
    const vec3 eye = {0.0, 1.7, 6.8};
    vec3 d = camera_ray(jb, x, y), sum = v3(0, 0, 0);
    hit h = trace(eye, d);
    surface s;
    mcw_pcg32 rng;
    int i;
    if (h.id < 0) return sky_radiance(jb->sc, d);
    if (h.id == LIGHT) return spheres[LIGHT].colour;
    if (h.id == QUAD) return d.y > 0 ? quad_radiance : v3(0, 0, 0);
    s.p = add(eye, scale(d, h.t));
    if (h.id == GROUND) {
        s.n = v3(0, 1, 0); s.material = MAT_DIFFUSE; s.colour = ground_albedo(s.p);
    } else {
        s.n = normalize(sub(s.p, spheres[h.id].centre));
        s.material = spheres[h.id].material; s.colour = spheres[h.id].colour;
    }
    s.p = add(s.p, scale(s.n, 1e-7)); /* off the surface, so secondary rays miss it */
    s.frame = mcw_frame_from_normal_f64(s.n);
    s.mirror = normalize(sub(scale(s.n, 2 * dot(s.n, scale(d, -1))), scale(d, -1)));
    s.wo_local = mcw_frame_to_local_f64(s.frame, scale(d, -1));
    prepare_lights(&s);
    /* This pixel's own stream: the result depends on (seed, pixel) only. */
    mcw_pcg32_seed(&rng, jb->seed, (unsigned long long)y * (unsigned)jb->width + (unsigned)x);
    for (i = 0; i < jb->spp; ++i) sum = add(sum, estimate(jb->sc, &s, jb->strategy, &rng));
    return scale(sum, 1.0 / jb->spp);
}

static void *render_rows(void *arg) {
    const job *jb = (const job *)arg;
    int x, y;
    for (y = jb->index; y < jb->height; y += jb->threads) /* rows interleaved by thread */
        for (x = 0; x < jb->width; ++x) {
            vec3 c = render_pixel(jb, x, y);
            float *px = jb->image + 3 * ((size_t)y * jb->width + x);
            px[0] = (float)c.x; px[1] = (float)c.y; px[2] = (float)c.z;
        }
    return NULL;
}

/* ------------------------------------------------------------------ image files */
static int write_pfm(const char *path, const float *img, int w, int h) {
    FILE *f = fopen(path, "wb");
    int x, y, k, b;
    if (!f) return -1;
    fprintf(f, "PF\n%d %d\n-1.0\n", w, h); /* -1: little-endian; rows bottom to top */
    for (y = h - 1; y >= 0; --y)
        for (x = 0; x < 3 * w; ++x) {
            uint32_t bits;
            memcpy(&bits, &img[3 * (size_t)y * w + x], 4);
            for (k = 0, b = 0; k < 4; ++k, b += 8) fputc((int)((bits >> b) & 255u), f);
        }
    return fclose(f);
}

static float *read_pfm(const char *path, int w, int h) {
    FILE *f = fopen(path, "rb");
    int fw, fh, x, y, k;
    double sc;
    float *img;
    if (!f) return NULL;
    if (fscanf(f, "PF %d %d %lf", &fw, &fh, &sc) != 3 || fw != w || fh != h || sc >= 0 ||
        fgetc(f) != '\n' || !(img = (float *)malloc(sizeof(float) * 3 * (size_t)w * h))) {
        fclose(f);
        return NULL;
    }
    for (y = h - 1; y >= 0; --y)
        for (x = 0; x < 3 * w; ++x) {
            uint32_t bits = 0;
            for (k = 0; k < 4; ++k) bits |= (uint32_t)(fgetc(f) & 255) << (8 * k);
            memcpy(&img[3 * (size_t)y * w + x], &bits, 4);
        }
    fclose(f);
    return img;
}

/* Tone mapping: clamp to [0, 1] and the sRGB transfer curve, 8 bits. */
static unsigned char to_srgb8(float v) {
    double c = v > 0 ? (v < 1 ? (double)v : 1.0) : 0.0;
    c = c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
    return (unsigned char)(255 * c + 0.5);
}

static uint32_t crc_table[256];
static uint32_t crc32_update(uint32_t crc, const unsigned char *p, size_t n) {
    size_t i;
    if (!crc_table[1]) {
        uint32_t c, k, j;
        for (k = 0; k < 256; ++k) {
            for (c = k, j = 0; j < 8; ++j) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            crc_table[k] = c;
        }
    }
    for (i = 0; i < n; ++i) crc = crc_table[(crc ^ p[i]) & 255u] ^ (crc >> 8);
    return crc;
}
static void put32(unsigned char *p, uint32_t v) {
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8); p[3] = (unsigned char)v;
}
static void png_chunk(FILE *f, const char *type, const unsigned char *data, size_t n) {
    unsigned char hdr[8], crc[4];
    put32(hdr, (uint32_t)n); memcpy(hdr + 4, type, 4);
    fwrite(hdr, 1, 8, f);
    if (n) fwrite(data, 1, n, f);
    put32(crc, crc32_update(crc32_update(0xFFFFFFFFu, hdr + 4, 4), data, n) ^ 0xFFFFFFFFu);
    fwrite(crc, 1, 4, f);
}

/* PNG, dependency-free: the zlib stream holds "stored" (uncompressed) deflate blocks. */
static int write_png(const char *path, const float *img, int w, int h) {
    size_t raw_n = (size_t)h * (3 * (size_t)w + 1), blocks = raw_n / 65535 + 1, i, z = 0;
    unsigned char *raw = (unsigned char *)malloc(raw_n), *zl = (unsigned char *)malloc(raw_n + 5 * blocks + 6);
    unsigned char ihdr[13] = {0};
    uint32_t a = 1, b = 0;
    FILE *f = fopen(path, "wb");
    int x, y;
    if (!f || !raw || !zl) { if (f) fclose(f); free(raw); free(zl); return -1; }
    for (y = 0; y < h; ++y) {
        unsigned char *row = raw + (size_t)y * (3 * (size_t)w + 1);
        row[0] = 0; /* filter: none */
        for (x = 0; x < 3 * w; ++x) row[1 + x] = to_srgb8(img[3 * (size_t)y * w + x]);
    }
    zl[z++] = 0x78; zl[z++] = 0x01;
    for (i = 0; i < raw_n || i == 0; i += 65535) {
        size_t n = raw_n - i < 65535 ? raw_n - i : 65535;
        zl[z++] = (unsigned char)(i + n == raw_n); /* BFINAL, BTYPE = 00 */
        zl[z++] = (unsigned char)(n & 255); zl[z++] = (unsigned char)(n >> 8);
        zl[z++] = (unsigned char)(~n & 255); zl[z++] = (unsigned char)((~n >> 8) & 255);
        memcpy(zl + z, raw + i, n); z += n;
        if (n == 0) break;
    }
    for (i = 0; i < raw_n; ++i) { a = (a + raw[i]) % 65521u; b = (b + a) % 65521u; }
    put32(zl + z, (b << 16) | a); z += 4;
    put32(ihdr, (uint32_t)w); put32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8; ihdr[9] = 2; /* 8 bits, RGB */
    fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
    png_chunk(f, "IHDR", ihdr, 13);
    png_chunk(f, "IDAT", zl, z);
    png_chunk(f, "IEND", NULL, 0);
    free(raw); free(zl);
    return fclose(f);
}

static int write_ppm(const char *path, const float *img, int w, int h) {
    FILE *f = fopen(path, "wb");
    size_t i;
    if (!f) return -1;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (i = 0; i < 3 * (size_t)w * h; ++i) fputc(to_srgb8(img[i]), f);
    return fclose(f);
}

/* ------------------------------------------------------------------ main */
static void usage(void) {
    fprintf(stderr,
            "usage: render [--strategy uniform|cosine|brdf|light|mis] [--scene full|area]\n"
            "              [--spp N] [--seed S] [--threads T] [--width W] [--height H]\n"
            "              [--pfm out.pfm] [--png out.png] [--ppm out.ppm] [--ref ref.pfm]\n"
            "Prints one JSON line: the settings, the render's wall and CPU time in seconds and,\n"
            "with --ref, "
            "the RMSE of the linear image against the reference.\n");
}

int main(int argc, char **argv) {
    scene sc = {1};
    job jb;
    const char *pfm = NULL, *png = NULL, *ppm = NULL, *ref = NULL;
    pthread_t tids[64];
    job jobs[64];
    struct timespec t0, t1, c0, c1;
    double seconds, cpu_seconds, rmse = -1;
    int i;
    memset(&jb, 0, sizeof jb);
    jb.width = 160; jb.height = 120; jb.spp = 16; jb.strategy = S_MIS; jb.threads = 2; jb.seed = 1;
    for (i = 1; i < argc; ++i) {
        const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int k;
        if (!strcmp(o, "--help")) { usage(); return 0; }
        if (!v) { usage(); return 2; }
        ++i;
        if (!strcmp(o, "--strategy")) {
            for (k = 0; k < N_STRATEGIES && strcmp(v, strategy_names[k]); ++k) {}
            if (k == N_STRATEGIES) { fprintf(stderr, "render: unknown strategy %s\n", v); return 2; }
            jb.strategy = k;
        } else if (!strcmp(o, "--scene")) {
            if (strcmp(v, "full") && strcmp(v, "area")) { fprintf(stderr, "render: unknown scene %s\n", v); return 2; }
            sc.sky = !strcmp(v, "full");
        } else if (!strcmp(o, "--spp")) jb.spp = atoi(v);
        else if (!strcmp(o, "--seed")) jb.seed = strtoull(v, NULL, 10);
        else if (!strcmp(o, "--threads")) jb.threads = atoi(v);
        else if (!strcmp(o, "--width")) jb.width = atoi(v);
        else if (!strcmp(o, "--height")) jb.height = atoi(v);
        else if (!strcmp(o, "--pfm")) pfm = v;
        else if (!strcmp(o, "--png")) png = v;
        else if (!strcmp(o, "--ppm")) ppm = v;
        else if (!strcmp(o, "--ref")) ref = v;
        else { fprintf(stderr, "render: unknown option %s\n", o); usage(); return 2; }
    }
    if (jb.spp < 1 || jb.threads < 1 || jb.threads > 64 || jb.width < 1 || jb.height < 1 ||
        jb.width > 16384 || jb.height > 16384) {
        fprintf(stderr, "render: need spp >= 1, 1 <= threads <= 64, 1 <= width, height <= 16384\n");
        return 2;
    }
    jb.sc = &sc;
    jb.image = (float *)malloc(sizeof(float) * 3 * (size_t)jb.width * jb.height);
    if (!jb.image) return 1;

    clock_gettime(CLOCK_MONOTONIC, &t0);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0); /* all threads' CPU time: fair on a busy machine */
    for (i = 0; i < jb.threads; ++i) {
        jobs[i] = jb; jobs[i].index = i;
        if (pthread_create(&tids[i], NULL, render_rows, &jobs[i])) { fprintf(stderr, "render: pthread_create\n"); return 1; }
    }
    for (i = 0; i < jb.threads; ++i) pthread_join(tids[i], NULL);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    cpu_seconds = (double)(c1.tv_sec - c0.tv_sec) + 1e-9 * (double)(c1.tv_nsec - c0.tv_nsec);

    if (ref) {
        float *r = read_pfm(ref, jb.width, jb.height);
        double s = 0;
        size_t k, n = 3 * (size_t)jb.width * jb.height;
        if (!r) { fprintf(stderr, "render: cannot read a %dx%d PFM from %s\n", jb.width, jb.height, ref); return 1; }
        for (k = 0; k < n; ++k) {
            double e = (double)jb.image[k] - (double)r[k];
            s += e * e;
        }
        rmse = sqrt(s / (double)n);
        free(r);
    }
    if ((pfm && write_pfm(pfm, jb.image, jb.width, jb.height)) ||
        (png && write_png(png, jb.image, jb.width, jb.height)) ||
        (ppm && write_ppm(ppm, jb.image, jb.width, jb.height))) {
        fprintf(stderr, "render: cannot write an output file\n");
        return 1;
    }
    printf("{\"scene\": \"%s\", \"strategy\": \"%s\", \"spp\": %d, \"seed\": %llu, \"width\": %d, "
           "\"height\": %d, \"threads\": %d, \"seconds\": %.6f, \"cpu_seconds\": %.6f",
           sc.sky ? "full" : "area", strategy_names[jb.strategy], jb.spp, jb.seed, jb.width,
           jb.height, jb.threads, seconds, cpu_seconds);
    if (ref) printf(", \"rmse\": %.9g", rmse);
    printf("}\n");
    free(jb.image);
    return 0;
}
