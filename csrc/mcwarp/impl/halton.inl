/* mcwarp/impl/halton.inl -- body of mcwarp/halton.h for one precision. */

/** Coordinate `dim` (< MCW_HALTON_MAX_DIMS) of Halton point `index` in [0, 1 - ulp],
 *  scrambled with `seed` if `scramble` is nonzero (mcw_halton_value rounded once). */
static inline MCW_T MCW_FN(mcw_halton)(uint64_t index, unsigned dim, uint32_t seed, int scramble) {
    return MCW_FN(mcw__clamp_open)((MCW_T)mcw_halton_value(index, dim, seed, scramble));
}
