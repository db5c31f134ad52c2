/* mcwarp/status.h -- status codes returned by every compiled (batch) function.
 *
 * Plain enum with no includes, so that it can also be read by the cffi build.
 * A parameter error carries the parameter's id (see MCW_PARAMS in registry.h):
 * status == MCW_ERR_PARAM - id, so one code names the offending argument.
 */
#ifndef MCWARP_STATUS_H
#define MCWARP_STATUS_H

enum mcw_status {
    MCW_OK = 0,            /* success */
    MCW_ERR_NULL = -1,     /* a required pointer was NULL while n > 0 */
    MCW_ERR_SIZE = -2,     /* a count is too large (n * dim overflows, or > 2^32 - 1 where stated) */
    MCW_ERR_INPUT = -3,    /* some input was non-finite (or, for forward maps, outside [0, 1];
                              for pdfs, inverses and functions of directions, not a unit
                              vector: | |w|^2 - 1 | > 2^-10, mcw_unit_tolerance()); every
                              output was still written, the bad ones are NaN, clamped, or
                              (a pdf or function at a non-unit direction) 0 */
    MCW_ERR_WEIGHTS = -4,  /* tables: a weight was negative, NaN or infinite */
    MCW_ERR_ZERO_SUM = -5, /* tables: every weight was zero (nothing to sample) */
    MCW_ERR_RANGE = -6,    /* tables: the interval [a, b] was empty, reversed, not finite or
                              too narrow for its bins (each >= 4 float spacings wide) */
    MCW_ERR_TABLE = -7,    /* tables: the memory is too small, misaligned, or not a table
                              of this kind and precision (wrong tag or size) */
    MCW_ERR_UNSUPPORTED = -8, /* mcw_isa_set: the instruction-set level is not available */
    MCW_ERR_PARAM = -16    /* MCW_ERR_PARAM - id: shape parameter number id is out of range */
};

#endif /* MCWARP_STATUS_H */
