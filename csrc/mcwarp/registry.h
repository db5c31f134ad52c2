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
 * X(stem, module, dim_in, dim_out, params, has_inverse, inverse, measure, domain, doc, ref)
 *   stem      forward map; the pdf is <stem>_pdf, functions are mcw_<name>_f32/_f64 (scalar,
 *             static inline) and mcw_<name>_f32_n/_f64_n (batch, compiled)
 *   module    the header mcwarp/<module>.h and source csrc/<module>.c it lives in
 *   dim_in    dimension of the uniform sample u; dim_out of the warped point
 *   params    MCW_P_* list of shape parameters, in call order after the point
 *   has_inverse 1 or 0; inverse is the stem of the inverse map (ignored when 0)
 *   measure   length | area | solid_angle: the measure the pdf is a density in
 *   domain    where points land: interval [0, 1], symmetric_interval [-1, 1], half_line
 *             [0, x_max], line (the real line), square [0, 1]^2, symmetric_square
 *             [-1, 1]^2, plane, disk, triangle (barycentric: the reference triangle
 *             b0, b1 >= 0, b0 + b1 <= 1), triangle_3d (a triangle in space), sphere,
 *             hemisphere (z > 0)
 *   doc       one line: what it samples
 *   ref       the source of the formulas (paper or book, with section)
 */
#ifndef MCWARP_REGISTRY_H
#define MCWARP_REGISTRY_H

/* Shape parameters: P(id, name, size, shape, default, range).  The id makes the status
 * code of a parameter error (MCW_ERR_PARAM - id); size is the number of reals (1 is a
 * scalar, passed by value; larger ones are passed as `const T *`); shape is how Python
 * takes it ("" scalar, "3" a vector, "3x3" three points, "2*" two values or one number
 * standing for both); default is the value a Python
 * caller may omit ("" when required, "inf" ...); range says what is valid. */
#define MCW_PARAMS(P)                                                                  \
    P(0, exponent, 1, "", "", "finite and >= 0 (0 gives the uniform hemisphere)")      \
    P(1, axis, 3, "3", "", "three finite numbers, not all zero (normalised once per call)") \
    P(2, half_angle, 1, "", "",                                                    \
      "in radians, 0 < half_angle <= pi (and >= 2^-62 in float32, 2^-510 in float64)")                    \
    P(3, one_minus_cos, 1, "", "",                                                 \
      "1 - cos(half-angle), 0 < one_minus_cos <= 2 (and >= 2^-126 in float32, 2^-1022 in float64)")      \
    P(4, ends, 2, "2", "", "the density at 0 and at 1, any scale: finite, >= 0, not both 0") \
    P(5, corners, 4, "4", "",                                                          \
      "the density at (0,0), (1,0), (0,1), (1,1), any scale: finite, >= 0, not all 0") \
    P(6, rate, 1, "", "",                                                              \
      "in [2^-102, 2^126] in float32, [2^-969, 2^1022] in float64 (so the density at " \
      "every sample is a finite normal number); rate * x_max below eps^2 samples the " \
      "uniform limit")                                                                 \
    P(7, x_max, 1, "", "inf",                                                          \
      "truncation point, >= the smallest normal number (2^-126 / 2^-1022; inf: no "    \
      "truncation)")                                                                   \
    P(8, vertices, 9, "3x3", "",                                                       \
      "three finite points p0, p1, p2, not collinear (|e1 x e2| > 8 ulp of |e1| |e2|)") \
    P(9, triangle, 9, "3x3", "",                                                       \
      "three finite vertices relative to the viewpoint, spanning a solid angle > 0 "   \
      "(not within ulps of a hemisphere's great circle; the sines of the angles at "   \
      "the first and third vertex >= 2^-63 / 2^-511)")                                 \
    P(10, rectangle, 9, "3x3", "",                                                     \
      "corner, edge_x, edge_y relative to the viewpoint: finite, edges non-zero and "  \
      "perpendicular (|ex.ey| <= 1e-4 |ex||ey|), the viewpoint off the plane (height " \
      "and edges >= 2^-55 of the coordinates' scale in float32, 2^-503 in float64; "   \
      "solid angle >= 2^-100 sr / 2^-967 sr)")                                         \
    P(11, kappa, 1, "", "", "concentration, finite and >= 0 (0 gives the uniform sphere)") \
    P(12, g, 1, "", "", "mean cosine, -1 < g < 1 (g > 0 scatters forward, towards the axis)") \
    P(13, alpha, 2, "2*", "",                                                          \
      "roughness (alpha_x, alpha_y), each finite and in [1e-4, 1e4] (Python: one number " \
      "for an isotropic lobe)")                                                        \
    P(14, wi, 3, "3", "",                                                              \
      "view direction (towards the viewer), three finite numbers not all zero "        \
      "(normalised once per call); a view below the surface (z < 0) is taken as -wi")

/* The C type a parameter has in the scalar (inline) API, inside a precision context;
 * the batch kernels' validator mcw__param_<name>(in, &out) turns the batch argument
 * (a value, or `const T *`) into it, and returns nonzero when it is out of range. */
#define MCW__PTYPE_exponent MCW_T
#define MCW__PTYPE_axis MCW_VEC3
#define MCW__PTYPE_half_angle MCW_T
#define MCW__PTYPE_one_minus_cos MCW_T
#define MCW__PTYPE_ends MCW_VEC2
#define MCW__PTYPE_corners MCW_VEC4
#define MCW__PTYPE_rate MCW_T
#define MCW__PTYPE_x_max MCW_T
#define MCW__PTYPE_vertices MCW_FN(mcw_triangle)
#define MCW__PTYPE_triangle MCW_FN(mcw_spherical_triangle)
#define MCW__PTYPE_rectangle MCW_FN(mcw_spherical_rectangle)
#define MCW__PTYPE_kappa MCW_T
#define MCW__PTYPE_g MCW_T
#define MCW__PTYPE_alpha MCW_VEC2
#define MCW__PTYPE_wi MCW_VEC3

/* Parameter lists of the warps: PL(name, size) for each parameter, in order. */
#define MCW_P_NONE(PL)
#define MCW_P_EXPONENT(PL) PL(exponent, 1)
#define MCW_P_EXPONENT_AXIS(PL) PL(exponent, 1) PL(axis, 3)
#define MCW_P_HALF_ANGLE(PL) PL(half_angle, 1)
#define MCW_P_HALF_ANGLE_AXIS(PL) PL(half_angle, 1) PL(axis, 3)
#define MCW_P_ONE_MINUS_COS(PL) PL(one_minus_cos, 1)
#define MCW_P_ONE_MINUS_COS_AXIS(PL) PL(one_minus_cos, 1) PL(axis, 3)
#define MCW_P_ENDS(PL) PL(ends, 2)
#define MCW_P_CORNERS(PL) PL(corners, 4)
#define MCW_P_RATE_X_MAX(PL) PL(rate, 1) PL(x_max, 1)
#define MCW_P_VERTICES(PL) PL(vertices, 9)
#define MCW_P_TRIANGLE(PL) PL(triangle, 9)
#define MCW_P_RECTANGLE(PL) PL(rectangle, 9)
#define MCW_P_KAPPA(PL) PL(kappa, 1)
#define MCW_P_KAPPA_AXIS(PL) PL(kappa, 1) PL(axis, 3)
#define MCW_P_G(PL) PL(g, 1)
#define MCW_P_G_AXIS(PL) PL(g, 1) PL(axis, 3)
#define MCW_P_ALPHA(PL) PL(alpha, 2)
#define MCW_P_ALPHA_WI(PL) PL(alpha, 2) PL(wi, 3)

#define MCW_REGISTRY_DISK(X)                                                           \
    X(square_to_uniform_disk, disk, 2, 2, MCW_P_NONE, 1, uniform_disk_to_square, area, \
      disk, "uniform point on the unit disk, polar map (r = sqrt(u0))",                \
      "PBRT-v4, Pharr, Jakob & Humphreys 2023, Sec. A.5.1")                            \
    X(square_to_uniform_disk_concentric, disk, 2, 2, MCW_P_NONE, 1,                    \
      uniform_disk_to_square_concentric, area, disk,                                   \
      "uniform point on the unit disk, Shirley-Chiu concentric map",                   \
      "P. Shirley, K. Chiu, A Low Distortion Map Between Disk and Square, JGT 2(3), 1997")

#define MCW_REGISTRY_SPHERE(X)                                                         \
    X(square_to_uniform_sphere, sphere, 2, 3, MCW_P_NONE, 1, uniform_sphere_to_square, \
      solid_angle, sphere, "uniform direction on the unit sphere",                     \
      "PBRT-v4, Sec. A.5.2 (Archimedes' hat-box theorem)")                             \
    X(square_to_uniform_hemisphere, sphere, 2, 3, MCW_P_NONE, 1,                       \
      uniform_hemisphere_to_square, solid_angle, hemisphere,                           \
      "uniform direction on the upper hemisphere z > 0",                               \
      "PBRT-v4, Sec. A.5.2")                                                           \
    X(square_to_uniform_sphere_equal_area, sphere, 2, 3, MCW_P_NONE, 1,                \
      uniform_sphere_equal_area_to_square, solid_angle, sphere,                        \
      "uniform direction on the unit sphere, Clarberg's octahedral equal-area map",    \
      "P. Clarberg, Fast Equal-Area Mapping of the (Hemi)Sphere using SIMD, JGT 13(3), 2008; PBRT-v4 Sec. 3.8.3")

#define MCW_REGISTRY_COSINE(X)                                                         \
    X(square_to_cosine_hemisphere, cosine, 2, 3, MCW_P_NONE, 1,                        \
      cosine_hemisphere_to_square, solid_angle, hemisphere,                            \
      "cosine-weighted direction on the upper hemisphere (Malley's method)",           \
      "PBRT-v4, Sec. A.5.3 (Malley's method on the Shirley-Chiu concentric map)")

#define MCW_REGISTRY_PHONG(X)                                                          \
    X(square_to_phong_lobe, phong, 2, 3, MCW_P_EXPONENT, 1, phong_lobe_to_square,      \
      solid_angle, hemisphere, "direction from the normalised Phong lobe cos^n about +z", \
      "E. Lafortune, Y. Willems, Using the Modified Phong Reflectance Model for Physically Based Rendering, 1994") \
    X(square_to_phong_lobe_axis, phong, 2, 3, MCW_P_EXPONENT_AXIS, 1,                  \
      phong_lobe_axis_to_square, solid_angle, sphere,                                  \
      "direction from the normalised Phong lobe cos^n about a given axis",             \
      "Lafortune & Willems 1994; frame of T. Duff et al., Building an Orthonormal Basis, Revisited, JCGT 6(1), 2017")

#define MCW_REGISTRY_CONE(X)                                                           \
    X(square_to_uniform_cone, cone, 2, 3, MCW_P_HALF_ANGLE, 1, uniform_cone_to_square, \
      solid_angle, sphere, "uniform direction in a cone (spherical cap) about +z",     \
      "PBRT-v4, Sec. A.5.4 (SampleUniformCone), written in 1 - cos")                   \
    X(square_to_uniform_cap, cone, 2, 3, MCW_P_ONE_MINUS_COS, 1, uniform_cap_to_square, \
      solid_angle, sphere, "uniform direction in the cap 1 - cos(theta) <= t_max about +z", \
      "PBRT-v4, Sec. A.5.4 (SampleUniformCone), written in 1 - cos")                   \
    X(square_to_uniform_cone_axis, cone, 2, 3, MCW_P_HALF_ANGLE_AXIS, 1,               \
      uniform_cone_axis_to_square, solid_angle, sphere,                                \
      "uniform direction in a cone (spherical cap) about a given axis",                \
      "PBRT-v4, Sec. A.5.4, in 1 - cos; frame of T. Duff et al., Building an Orthonormal Basis, Revisited, JCGT 6(1), 2017") \
    X(square_to_uniform_cap_axis, cone, 2, 3, MCW_P_ONE_MINUS_COS_AXIS, 1,             \
      uniform_cap_axis_to_square, solid_angle, sphere,                                 \
      "uniform direction in the cap 1 - cos(theta) <= t_max about a given axis",       \
      "PBRT-v4, Sec. A.5.4, in 1 - cos; frame of Duff et al. 2017")

#define MCW_REGISTRY_PROFILE(X)                                                        \
    X(interval_to_tent, profile, 1, 1, MCW_P_NONE, 1, tent_to_interval, length,        \
      symmetric_interval, "point of [-1, 1] from the tent density 1 - |x|",            \
      "Mitsuba 3, include/mitsuba/core/warp.h (interval_to_tent), in the form (1 - 2m)/(1 + sqrt(2m)), m = min(u, 1 - u)") \
    X(interval_to_linear, profile, 1, 1, MCW_P_ENDS, 1, linear_to_interval, length,    \
      interval, "point of [0, 1] from the linear density (1 - x) v0 + x v1",           \
      "Mitsuba 3, include/mitsuba/core/warp.h (interval_to_linear), in the branch-free form u (v0 + v1) / (v0 + sqrt(lerp(u, v0^2, v1^2)))") \
    X(interval_to_exponential, profile, 1, 1, MCW_P_RATE_X_MAX, 1,                     \
      exponential_to_interval, length, half_line,                                      \
      "point of [0, x_max] from the exponential density rate exp(-rate x), truncated at x_max", \
      "cdf inversion (e.g. L. Devroye, Non-Uniform Random Variate Generation, 1986, Ch. II, inversion method) in log1p/expm1 forms") \
    X(interval_to_std_normal, profile, 1, 1, MCW_P_NONE, 1, std_normal_to_interval,    \
      length, line, "point of the real line from the standard normal density",         \
      "M. J. Wichura, Algorithm AS 241: The Percentage Points of the Normal Distribution, Applied Statistics 37(3), 477-484, 1988 (PPND16)") \
    X(square_to_tent, profile, 2, 2, MCW_P_NONE, 1, tent_to_square, area,              \
      symmetric_square, "point of [-1, 1]^2 from the separable tent (1 - |x|)(1 - |y|)", \
      "Mitsuba 3, include/mitsuba/core/warp.h (square_to_tent)")                       \
    X(square_to_bilinear, profile, 2, 2, MCW_P_CORNERS, 1, bilinear_to_square, area,   \
      square, "point of [0, 1]^2 from the bilinear density through four corner values", \
      "Mitsuba 3, include/mitsuba/core/warp.h (square_to_bilinear): linear marginal in y, linear conditional in x") \
    X(square_to_std_normal, profile, 2, 2, MCW_P_NONE, 1, std_normal_to_square, area,  \
      plane, "point of the plane from the standard 2-D normal density (Box-Muller)",   \
      "G. E. P. Box, M. E. Muller, A Note on the Generation of Random Normal Deviates, Ann. Math. Statist. 29(2), 610-611, 1958")

#define MCW_REGISTRY_TRIANGLE(X)                                                       \
    X(square_to_uniform_triangle, triangle, 2, 2, MCW_P_NONE, 1, uniform_triangle_to_square, \
      area, triangle, "uniform point of the reference triangle, as barycentrics (b0, b1)", \
      "E. Heitz, A Low-Distortion Map Between Triangle and Square, 2019")              \
    X(square_to_uniform_triangle_3d, triangle, 2, 3, MCW_P_VERTICES, 1,                \
      uniform_triangle_3d_to_square, area, triangle_3d,                                \
      "uniform point of a triangle in space (Heitz's low-distortion map)",             \
      "E. Heitz, A Low-Distortion Map Between Triangle and Square, 2019")              \
    X(square_to_spherical_triangle, triangle, 2, 3, MCW_P_TRIANGLE, 1,                 \
      spherical_triangle_to_square, solid_angle, sphere,                               \
      "uniform direction in the solid angle of a triangle seen from the origin",       \
      "J. Arvo, Stratified Sampling of Spherical Triangles, SIGGRAPH 1995; solid angle: Van Oosterom & Strackee, IEEE TBME 30(2), 1983")

#define MCW_REGISTRY_RECTANGLE(X)                                                      \
    X(square_to_spherical_rectangle, rectangle, 2, 3, MCW_P_RECTANGLE, 1,              \
      spherical_rectangle_to_square, solid_angle, sphere,                              \
      "uniform direction in the solid angle of a rectangle (Urena's area-preserving map)", \
      "C. Urena, M. Fajardo, A. King, An Area-Preserving Parametrization for Spherical Rectangles, EGSR 2013 (CGF 32(4)); solid angle: A. Van Oosterom, J. Strackee, IEEE Trans. Biomed. Eng. 30(2), 1983")

#define MCW_REGISTRY_VMF(X)                                                            \
    X(square_to_von_mises_fisher, vmf, 2, 3, MCW_P_KAPPA, 1, von_mises_fisher_to_square, \
      solid_angle, sphere, "direction from the von Mises-Fisher distribution about +z", \
      "W. Jakob, Numerically stable sampling of the von Mises-Fisher distribution on S^2, 2012 (inverse cdf in 1 - cos)") \
    X(square_to_von_mises_fisher_axis, vmf, 2, 3, MCW_P_KAPPA_AXIS, 1,                 \
      von_mises_fisher_axis_to_square, solid_angle, sphere,                            \
      "direction from the von Mises-Fisher distribution about a given axis",           \
      "Jakob 2012; frame of T. Duff et al., Building an Orthonormal Basis, Revisited, JCGT 6(1), 2017")

#define MCW_REGISTRY_HG(X)                                                             \
    X(square_to_henyey_greenstein, hg, 2, 3, MCW_P_G, 1, henyey_greenstein_to_square,  \
      solid_angle, sphere,                                                             \
      "direction from the Henyey-Greenstein phase function about +z, the direction of propagation (g > 0 forward)", \
      "L. G. Henyey, J. L. Greenstein, Diffuse radiation in the Galaxy, ApJ 93, 1941; inverse cdf as in PBRT-v4 Sec. 11.3.1, in 1 -+ cos") \
    X(square_to_henyey_greenstein_axis, hg, 2, 3, MCW_P_G_AXIS, 1,                     \
      henyey_greenstein_axis_to_square, solid_angle, sphere,                           \
      "direction from the Henyey-Greenstein phase function about a given direction of propagation", \
      "Henyey & Greenstein 1941; frame of T. Duff et al., Building an Orthonormal Basis, Revisited, JCGT 6(1), 2017")

/* Microfacet lobes (mcwarp/microfacet.h): normals m on the upper hemisphere, one block
 * per distribution. */
#define MCW_REGISTRY_GGX(X)                                                            \
    X(square_to_ggx, microfacet, 2, 3, MCW_P_ALPHA, 1, ggx_to_square, solid_angle, hemisphere, \
      "normal from the GGX (Trowbridge-Reitz) distribution, density D(m) cos(theta_m)", \
      "B. Walter et al., Microfacet Models for Refraction through Rough Surfaces, EGSR 2007, eq. 35-36; anisotropic by the stretch of E. Heitz, JCGT 3(2), 2014") \
    X(square_to_ggx_visible, microfacet, 2, 3, MCW_P_ALPHA_WI, 1, ggx_visible_to_square, \
      solid_angle, hemisphere,                                                         \
      "normal from the GGX distribution of normals visible from wi, density G1(wi) max(0, wi.m) D(m) / wi.z", \
      "J. Dupuy, A. Benyoub, Sampling Visible GGX Normals with Spherical Caps, HPG 2023 (CGF 42(8)); E. Heitz, Sampling the GGX Distribution of Visible Normals, JCGT 7(4), 2018") \
    X(square_to_ggx_visible_bounded, microfacet, 2, 3, MCW_P_ALPHA_WI, 1,              \
      ggx_visible_bounded_to_square, solid_angle, hemisphere,                          \
      "normal from the bounded GGX visible-normal distribution for reflections (smaller spherical cap)", \
      "K. Eto, Y. Tokuyoshi, Bounded VNDF Sampling for Smith-GGX Reflections, SIGGRAPH Asia 2023 Technical Communications, Listings 1-2, eq. 5-8") \
    X(square_to_blinn_phong, microfacet, 2, 3, MCW_P_EXPONENT, 1, blinn_phong_to_square, \
      solid_angle, hemisphere,                                                         \
      "normal from the Blinn-Phong distribution (n + 2)/(2 pi) cos^n, density D(m) cos(theta_m)", \
      "J. Blinn, Models of Light Reflection for Computer Synthesized Pictures, SIGGRAPH 1977; normalised and sampled as B. Walter et al., EGSR 2007, eq. 30-32")
#define MCW_REGISTRY_BECKMANN(X)                                                       \
    X(square_to_beckmann, microfacet, 2, 3, MCW_P_ALPHA, 1, beckmann_to_square, solid_angle, \
      hemisphere, "microfacet normal from the Beckmann distribution, density D(m) cos(theta_m)", \
      "B. Walter et al., Microfacet Models for Refraction through Rough Surfaces, EGSR 2007, eqs. 25, 28-29, in slopes; anisotropic: E. Heitz, JCGT 3(2), 2014") \
    X(square_to_beckmann_visible, microfacet, 2, 3, MCW_P_ALPHA_WI, 1, beckmann_visible_to_square, \
      solid_angle, hemisphere, "microfacet normal from the Beckmann distribution of normals visible from wi", \
      "E. Heitz, E. d'Eon, Importance Sampling Microfacet-Based BSDFs using the Distribution of Visible Normals, EGSR 2014; slope cdf inverted numerically as in W. Jakob, An Improved Visible Normal Sampling Routine for the Beckmann Distribution, 2014")
#define MCW_REGISTRY_MICROFACET(X)                                                     \
    MCW_REGISTRY_GGX(X)                                                                \
    MCW_REGISTRY_BECKMANN(X)

/* The whole registry, module by module. */
#define MCW_REGISTRY(X)                                                                \
    MCW_REGISTRY_DISK(X)                                                               \
    MCW_REGISTRY_SPHERE(X)                                                             \
    MCW_REGISTRY_COSINE(X)                                                             \
    MCW_REGISTRY_PHONG(X)                                                              \
    MCW_REGISTRY_CONE(X)                                                               \
    MCW_REGISTRY_PROFILE(X)                                                            \
    MCW_REGISTRY_TRIANGLE(X)                                                           \
    MCW_REGISTRY_RECTANGLE(X)                                                          \
    MCW_REGISTRY_VMF(X)                                                                \
    MCW_REGISTRY_HG(X)                                                                 \
    MCW_REGISTRY_MICROFACET(X)

/* Functions that are not warps: a real-valued function of a point, with the same shape
 * parameters as the warps (a microfacet distribution D(m), Smith's Lambda, G1, G2, the
 * pdf of a reflected direction).
 *
 * F(name, module, dim_in, params, doc, ref)
 *   name      mcw_<name>_f32/_f64 (scalar, static inline: MCW_T f(VEC x, params)) and
 *             mcw_<name>_f32_n/_f64_n (batch: n points of dim_in values in, n values out)
 *   module, params, doc, ref  as for the warps */
#define MCW_FUNCTIONS_GGX(F)                                                           \
    F(ggx_d, microfacet, 3, MCW_P_ALPHA,                                               \
      "GGX (Trowbridge-Reitz) normal distribution D(m), per unit solid angle of m",    \
      "B. Walter et al., Microfacet Models for Refraction through Rough Surfaces, EGSR 2007, eq. 33; anisotropic: E. Heitz, JCGT 3(2), 2014, eq. 85") \
    F(ggx_lambda, microfacet, 3, MCW_P_ALPHA,                                          \
      "Smith's Lambda(w) of GGX (symmetric in w.z, finite at the horizon)",            \
      "E. Heitz, Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs, JCGT 3(2), 2014, eq. 86") \
    F(ggx_g1, microfacet, 3, MCW_P_ALPHA,                                              \
      "Smith's masking function G1(w) = 1 / (1 + Lambda(w)) of GGX",                   \
      "E. Heitz, JCGT 3(2), 2014, eq. 43 and 86")                                      \
    F(ggx_g2, microfacet, 3, MCW_P_ALPHA_WI,                                           \
      "height-correlated Smith masking-shadowing G2(wo, wi) = 1 / (1 + Lambda(wo) + Lambda(wi)) of GGX", \
      "E. Heitz, JCGT 3(2), 2014, eq. 99")                                             \
    F(ggx_visible_reflect_pdf, microfacet, 3, MCW_P_ALPHA_WI,                          \
      "density per solid angle of wo = reflect(wi, m), m from the GGX visible normals", \
      "E. Heitz, JCGT 7(4), 2018, eq. 2; B. Walter et al., EGSR 2007, eq. 14")         \
    F(ggx_visible_bounded_reflect_pdf, microfacet, 3, MCW_P_ALPHA_WI,                  \
      "density per solid angle of wo = reflect(wi, m), m from the bounded GGX visible normals", \
      "K. Eto, Y. Tokuyoshi, SIGGRAPH Asia 2023 Technical Communications, Listing 2, eq. 8") \
    F(blinn_phong_d, microfacet, 3, MCW_P_EXPONENT,                                    \
      "Blinn-Phong half-vector distribution D(m) = (n + 2)/(2 pi) cos^n(theta_m)",     \
      "J. Blinn, SIGGRAPH 1977; normalisation: B. Walter et al., EGSR 2007, eq. 30")
#define MCW_FUNCTIONS_BECKMANN(F)                                                      \
    F(beckmann_d, microfacet, 3, MCW_P_ALPHA,                                          \
      "Beckmann normal distribution D(m), per unit solid angle of m",                  \
      "B. Walter et al., Microfacet Models for Refraction through Rough Surfaces, EGSR 2007, eq. 25; anisotropic: E. Heitz, JCGT 3(2), 2014, eq. 82") \
    F(beckmann_lambda, microfacet, 3, MCW_P_ALPHA,                                     \
      "Smith's Lambda(w) of the Beckmann distribution",                                \
      "Walter et al. 2007, eq. 27; anisotropic: E. Heitz, JCGT 3(2), 2014, eq. 83 and Sec. 5.3") \
    F(beckmann_g1, microfacet, 3, MCW_P_ALPHA,                                         \
      "Smith masking G1(w) = 1 / (1 + Lambda(w)) of the Beckmann distribution",        \
      "Walter et al. 2007, eq. 27; E. Heitz, JCGT 3(2), 2014, eq. 43")                 \
    F(beckmann_g2, microfacet, 3, MCW_P_ALPHA_WI,                                      \
      "height-correlated Smith masking-shadowing G2(wo, wi) = 1 / (1 + Lambda(wo) + Lambda(wi)) of the Beckmann distribution", \
      "E. Heitz, Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs, JCGT 3(2), 2014, eq. 99") \
    F(beckmann_visible_reflect_pdf, microfacet, 3, MCW_P_ALPHA_WI,                     \
      "density per unit solid angle of wo = reflect(wi, m), m from square_to_beckmann_visible", \
      "E. Heitz, E. d'Eon, EGSR 2014, Sec. 4: D_wi(m) / (4 |wo.m|); Walter et al. 2007, eq. 14")
#define MCW_FUNCTIONS_MICROFACET(F)                                                    \
    MCW_FUNCTIONS_GGX(F)                                                               \
    MCW_FUNCTIONS_BECKMANN(F)

#define MCW_FUNCTIONS(F) MCW_FUNCTIONS_MICROFACET(F)

/* Parameter ids as enum constants, MCW__PID_<name>. */
#define MCW__PID_ENUM(id, name, size, shape, dflt, range) MCW__PID_##name = id,
enum mcw__param_id { MCW_PARAMS(MCW__PID_ENUM) MCW__PID_COUNT };
#undef MCW__PID_ENUM

/** One warp as the compiled library describes it (see mcw_registry_get). */
typedef struct mcw_registry_entry {
    const char *stem;        /* forward map, e.g. "square_to_cosine_hemisphere" */
    const char *pdf;         /* its density, "<stem>_pdf" */
    const char *inverse;     /* the inverse map's stem, or NULL if there is none */
    const char *module;      /* "cosine": mcwarp/cosine.h, csrc/cosine.c */
    const char *measure;     /* "length", "area" or "solid_angle" */
    const char *domain;      /* where points land, e.g. "disk", "sphere", "line" (see above) */
    const char *doc;         /* one line: what it samples */
    const char *ref;         /* the source of its formulas */
    int dim_in, dim_out;     /* dimension of u and of the warped point */
    int n_params;            /* number of shape parameters */
    const char *param_names; /* space-separated, in call order, e.g. "exponent axis" */
    const char *param_sizes; /* space-separated sizes, e.g. "1 3" */
} mcw_registry_entry;

/** One function that is not a warp (see MCW_FUNCTIONS and mcw_function_get). */
typedef struct mcw_function_entry {
    const char *name;        /* e.g. "ggx_d" */
    const char *module;      /* "microfacet": mcwarp/microfacet.h, csrc/microfacet.c */
    const char *doc;         /* one line: what it computes */
    const char *ref;         /* the source of its formulas */
    int dim_in;              /* dimension of its point argument */
    int n_params;            /* number of shape parameters */
    const char *param_names; /* space-separated, in call order */
    const char *param_sizes; /* space-separated sizes */
} mcw_function_entry;

/** One shape parameter: its id (status code MCW_ERR_PARAM - id), size, Python shape,
 *  default ("" if required) and valid range. */
typedef struct mcw_param_info {
    int id;
    const char *name;
    int size;
    const char *shape;
    const char *default_value;
    const char *range;
} mcw_param_info;

#endif /* MCWARP_REGISTRY_H */
