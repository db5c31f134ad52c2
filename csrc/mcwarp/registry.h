/* mcwarp/registry.h -- the one list of warps.
 *
 * Every warp is one line of an X-macro.  The list drives the compiled batch kernels
 * (csrc/<module>.c), their prototypes (mcwarp/batch.h), the cffi declarations, the runtime
 * table that Python reads (mcw_registry_get), the Python functions and their
 * docstrings, and the parametrised tests in C and Python.  Adding a warp means writing
 * its three scalar functions (forward, pdf, inverse) in its module and adding one line
 * here; nothing else is kept by hand.  This file has no includes, so the cffi build can
 * expand it with the bare preprocessor.
 *
 * X(stem, module, dim_in, dim_out, params, has_inverse, inverse, measure, domain, doc)
 *   stem      forward map; the pdf is <stem>_pdf, functions are mcw_<name>_f32/_f64 (scalar,
 *             static inline) and mcw_<name>_f32_n/_f64_n (batch, compiled)
 *   module    the header mcwarp/<module>.h and source csrc/<module>.c it lives in
 *   dim_in    dimension of the uniform sample u; dim_out of the warped point
 *   params    MCW_P_* list of shape parameters, in call order after the point
 *   has_inverse 1 or 0; inverse is the stem of the inverse map (ignored when 0)
 *   measure   area | solid_angle: the measure the pdf is a density in
 *   domain    disk | sphere | hemisphere | square | interval: where points land
 *   doc       one line: what it samples
 */
#ifndef MCWARP_REGISTRY_H
#define MCWARP_REGISTRY_H

/* Shape parameters: P(id, name, size, range).  The id makes the status code of a
 * parameter error (MCW_ERR_PARAM - id); size 1 is a scalar, 3 a vector. */
#define MCW_PARAMS(P)                                                                  \
    P(0, exponent, 1, "finite and >= 0 (0 gives the uniform hemisphere)")              \
    P(1, axis, 3, "three finite numbers, not all zero (normalised once per call)")    \
    P(2, half_angle, 1, "in radians, 0 < half_angle <= pi")                           \
    P(3, one_minus_cos, 1, "1 - cos(half-angle), 0 < one_minus_cos <= 2")

/* Parameter lists of the warps: PL(name, size) for each parameter, in order. */
#define MCW_P_NONE(PL)
#define MCW_P_EXPONENT(PL) PL(exponent, 1)
#define MCW_P_EXPONENT_AXIS(PL) PL(exponent, 1) PL(axis, 3)
#define MCW_P_HALF_ANGLE(PL) PL(half_angle, 1)
#define MCW_P_ONE_MINUS_COS(PL) PL(one_minus_cos, 1)

#define MCW_REGISTRY_DISK(X)                                                           \
    X(square_to_uniform_disk, disk, 2, 2, MCW_P_NONE, 1, uniform_disk_to_square, area,   \
      disk, "uniform point on the unit disk, polar map (r = sqrt(u0))")                 \
    X(square_to_uniform_disk_concentric, disk, 2, 2, MCW_P_NONE, 1,                      \
      uniform_disk_to_square_concentric, area, disk,                                     \
      "uniform point on the unit disk, Shirley-Chiu concentric map")

#define MCW_REGISTRY_SPHERE(X)                                                         \
    X(square_to_uniform_sphere, sphere, 2, 3, MCW_P_NONE, 1, uniform_sphere_to_square,   \
      solid_angle, sphere, "uniform direction on the unit sphere")                      \
    X(square_to_uniform_hemisphere, sphere, 2, 3, MCW_P_NONE, 1,                         \
      uniform_hemisphere_to_square, solid_angle, hemisphere,                             \
      "uniform direction on the upper hemisphere z > 0")

#define MCW_REGISTRY_COSINE(X)                                                         \
    X(square_to_cosine_hemisphere, cosine, 2, 3, MCW_P_NONE, 1,                          \
      cosine_hemisphere_to_square, solid_angle, hemisphere,                              \
      "cosine-weighted direction on the upper hemisphere (Malley's method)")

#define MCW_REGISTRY_PHONG(X)                                                          \
    X(square_to_phong_lobe, phong, 2, 3, MCW_P_EXPONENT, 1, phong_lobe_to_square,        \
      solid_angle, hemisphere, "direction from the normalised Phong lobe cos^n about +z") \
    X(square_to_phong_lobe_axis, phong, 2, 3, MCW_P_EXPONENT_AXIS, 1,                    \
      phong_lobe_axis_to_square, solid_angle, sphere,                                    \
      "direction from the normalised Phong lobe cos^n about a given axis")

#define MCW_REGISTRY_CONE(X)                                                           \
    X(square_to_uniform_cone, cone, 2, 3, MCW_P_HALF_ANGLE, 1, uniform_cone_to_square,   \
      solid_angle, sphere, "uniform direction in a cone (spherical cap) about +z")         \
    X(square_to_uniform_cap, cone, 2, 3, MCW_P_ONE_MINUS_COS, 1, uniform_cap_to_square,   \
      solid_angle, sphere, "uniform direction in the cap 1 - cos(theta) <= t_max about +z")

/* The whole registry, module by module. */
#define MCW_REGISTRY(X)                                                                \
    MCW_REGISTRY_DISK(X)                                                               \
    MCW_REGISTRY_SPHERE(X)                                                             \
    MCW_REGISTRY_COSINE(X)                                                             \
    MCW_REGISTRY_PHONG(X)                                                              \
    MCW_REGISTRY_CONE(X)

/* Parameter ids as enum constants, MCW__PID_<name>. */
#define MCW__PID_ENUM(id, name, size, range) MCW__PID_##name = id,
enum mcw__param_id { MCW_PARAMS(MCW__PID_ENUM) MCW__PID_COUNT };
#undef MCW__PID_ENUM

/** One warp as the compiled library describes it (see mcw_registry_get). */
typedef struct mcw_registry_entry {
    const char *stem;        /* forward map, e.g. "square_to_cosine_hemisphere" */
    const char *pdf;         /* its density, "<stem>_pdf" */
    const char *inverse;     /* the inverse map's stem, or NULL if there is none */
    const char *module;      /* "cosine": mcwarp/cosine.h, csrc/cosine.c */
    const char *measure;     /* "area" or "solid_angle" */
    const char *domain;      /* "disk", "sphere", "hemisphere", "square", "interval" */
    const char *doc;         /* one line: what it samples */
    int dim_in, dim_out;     /* dimension of u and of the warped point */
    int n_params;            /* number of shape parameters */
    const char *param_names; /* space-separated, in call order, e.g. "exponent axis" */
    const char *param_sizes; /* space-separated sizes, e.g. "1 3" */
} mcw_registry_entry;

/** One shape parameter: its id (status code MCW_ERR_PARAM - id), size and valid range. */
typedef struct mcw_param_info {
    int id;
    const char *name;
    int size;
    const char *range;
} mcw_param_info;

#endif /* MCWARP_REGISTRY_H */
