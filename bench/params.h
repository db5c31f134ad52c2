/* bench/params.h -- the shape-parameter values every benchmark row uses (C driver, Python
 * call and numpy rows alike: python -m mcwarp.bench reads them from the driver through
 * mcwb_param_value).  One value per entry of MCW_PARAMS; a parameter added to the
 * registry without a value here fails to compile. */
#ifndef MCWB_PARAMS_H
#define MCWB_PARAMS_H

#define MCWB_exponent {100.0}
#define MCWB_axis {0.36, 0.48, 0.8}
#define MCWB_half_angle {0.3}
#define MCWB_one_minus_cos {0.05}
#define MCWB_ends {0.25, 1.5}
#define MCWB_corners {0.5, 2.0, 1.0, 0.25}
#define MCWB_rate {2.0}
#define MCWB_x_max {3.0}
#define MCWB_vertices {0.2, -0.1, 1.0, 1.5, 0.3, 0.7, -0.4, 1.1, 0.9}
#define MCWB_triangle {0.2, -0.1, 1.0, 1.5, 0.3, 0.7, -0.4, 1.1, 0.9}
#define MCWB_rectangle {-0.5, -0.3, 1.2, 1.0, 0.0, 0.2, 0.0, 0.8, 0.0}
#define MCWB_kappa {15.0}
#define MCWB_g {0.6}
#define MCWB_alpha {0.3, 0.3}
#define MCWB_wi {0.6, 0.0, 0.8}

/* A loop over n points: in holds n * dim_in reals, out n * dim_out (the case's layout). */
typedef void (*mcwb_loop_fn)(size_t n, const void *in, void *out);

/* One loop of a variant table: the C name of the function it calls (mcw_<name>_f32 ...)
 * and its precision (32 or 64). */
typedef struct mcwb_loop {
    const char *name;
    int prec;
    mcwb_loop_fn fn;
} mcwb_loop;

#endif /* MCWB_PARAMS_H */
