/* mcwarp/impl/sobol.inl -- body of mcwarp/sobol.h for one precision. */

/* A 32-bit fixed-point fraction as a value in [0, 1 - ulp] (its top 24 / 32 bits). */
static inline MCW_T MCW_FN(mcw__unit_from_u32)(uint32_t x) {
    return (MCW_T)(x >> (32 - MCW_U32_BITS)) * MCW_U32_SCALE;
}

/** Coordinate `dim` (< MCW_SOBOL_MAX_DIMS) of Sobol point `index` in [0, 1): Owen-scrambled
 *  with sequence `seed` if `scramble` is nonzero, else the plain Joe-Kuo Sobol point. */
static inline MCW_T MCW_FN(mcw_sobol)(uint32_t index, unsigned dim, uint32_t seed, int scramble) {
    return MCW_FN(mcw__unit_from_u32)(scramble ? mcw_sobol_owen_u32(index, dim, seed)
                                               : mcw_sobol_u32(index, dim));
}
