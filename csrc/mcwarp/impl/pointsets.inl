/* mcwarp/impl/pointsets.inl -- body of mcwarp/pointsets.h for one precision.
 *
 * Per-point formulas of the stratified point sets.  Positions are computed in double
 * and rounded once to the working precision, so the float32 and float64 sets of one
 * seed agree to rounding, and are clamped to [0, 1 - ulp] (rounding can otherwise
 * reach 1.0 in the last stratum).  The whole-set generators, which draw the jitter
 * from a caller-owned mcw_pcg32, are the batch functions in mcwarp/batch.h.
 */

/** Point i of n equal strata of [0, 1): (i + xi) / n, with xi in [0, 1) the offset in
 *  the stratum (0.5 for the centre, uniform random for jittered sampling). */
static inline MCW_T MCW_FN(mcw_stratified_1d)(size_t i, size_t n, double xi) {
    return MCW_FN(mcw__clamp_open)((MCW_T)(((double)i + xi) / (double)n));
}

/** Point i of an nx-by-ny jittered grid on [0, 1)^2, in row-major order (cell column
 *  i % nx, row i / nx), at offset (xi0, xi1) in [0, 1)^2 within its cell. */
static inline MCW_VEC2 MCW_FN(mcw_jittered_2d)(size_t i, size_t nx, size_t ny, double xi0,
                                               double xi1) {
    return MCW_FN(mcw_make_vec2)(MCW_FN(mcw_stratified_1d)(i % nx, nx, xi0),
                            MCW_FN(mcw_stratified_1d)(i / nx, ny, xi1));
}
