/* tests/c/test_params.h -- the valid test value of every registry parameter (MCW_PARAMS in
 * csrc/mcwarp/registry.h), as doubles, and PVAL_size: a parameter as the batch API takes it
 * (a value for size 1, else a pointer).  One table for test_core.c, test_edges.c and
 * test_threads.c: a new parameter gets its test value here once. */
#ifndef MCW_TEST_PARAMS_H
#define MCW_TEST_PARAMS_H

#define TEST_exponent {20.0}
#define TEST_axis {0.36, 0.48, 0.8}
#define TEST_half_angle {0.3}
#define TEST_one_minus_cos {0.05}
#define TEST_ends {0.25, 1.5}
#define TEST_corners {0.5, 2.0, 1.0, 0.25}
#define TEST_rate {2.0}
#define TEST_x_max {3.0}
#define TEST_vertices {0.2, -0.1, 1.0, 1.5, 0.3, 0.7, -0.4, 1.1, 0.9}
#define TEST_triangle {0.2, -0.1, 1.0, 1.5, 0.3, 0.7, -0.4, 1.1, 0.9}
#define TEST_rectangle {-0.5, -0.3, 1.2, 1.0, 0.0, 0.2, 0.0, 0.8, 0.0}
#define TEST_kappa {15.0}
#define TEST_g {0.6}
#define TEST_alpha {0.3, 0.05}
#define TEST_wi {0.6, 0.0, 0.8}

#define PVAL_1(buf) (buf)[0]
#define PVAL_2(buf) (buf)
#define PVAL_3(buf) (buf)
#define PVAL_4(buf) (buf)
#define PVAL_9(buf) (buf)

#endif /* MCW_TEST_PARAMS_H */
