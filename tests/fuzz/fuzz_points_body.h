/* tests/fuzz/fuzz_points_body.h -- the point-set harness for one precision (included twice
 * by fuzz_points.c, inside impl/prec_begin.h / prec_end.h). */

#include "fuzz_values.h"

/* Every output of an OK call is in [0, 1). */
static void MCW_FN(fzp_check)(const char *name, int s, const MCW_T *out, size_t count,
                              size_t n, size_t d, uint64_t skip) {
    size_t i;
    if (!(s == MCW_OK || s == MCW_ERR_SIZE || s == MCW_ERR_NULL))
        FZ_FAIL("%s_f%d_n(n=%zu, d=%zu, skip=%llu): status %d", name, MCW_PREC, n, d,
                (unsigned long long)skip, s);
    if (s != MCW_OK || !out) return;
    for (i = 0; i < count; ++i)
        if (!(out[i] >= 0 && out[i] < 1))
            FZ_FAIL("%s_f%d_n(n=%zu, d=%zu, skip=%llu): out[%zu] = %g outside [0, 1)", name,
                    MCW_PREC, n, d, (unsigned long long)skip, i, (double)out[i]);
}

/* A skip at the interesting places: 0, small, around 2^32 - n, 2^64 - 1, or anything. */
static uint64_t MCW_FN(fzp_skip)(fz_in *in, size_t n) {
    unsigned m = fz_u8(in) % 6u;
    uint64_t r = fz_u8(in);
    switch (m) {
    case 0: return 0;
    case 1: return r;
    case 2: return UINT64_C(0x100000000) - n - 4 + r % 9u;
    case 3: return UINT64_MAX - r;
    case 4: return UINT64_C(0xffffffff) - r;
    default: return fz_u64(in);
    }
}

/* One case: a generator chosen by the input, n 0..64, d 0..70 (tables hold 64), a seed and
 * skip at their limits, outputs in buffers of exactly n * d reals (or NULL). */
static void MCW_FN(fzp_run)(fz_in *in) {
    unsigned which = fz_u8(in) % 9u, mode = fz_u8(in);
    size_t n = fz_u8(in) % 65u, d = fz_u8(in) % 71u, count;
    uint64_t skip = MCW_FN(fzp_skip)(in, n);
    uint32_t seed = fz_u32(in);
    int flag = (int)(fz_u8(in) % 3u) - (mode & 64u ? 1 : 0);
    mcw_pcg32 rng;
    MCW_T *out;
    uint64_t *cand;
    int s;
    mcw_pcg32_init(&rng, fz_u64(in), fz_u64(in));
    if (which == 2) d = 1 + d % 8u;         /* cmj: the pattern's dimension pairs */
    if (which == 3 || which == 7) d = 2;    /* pmj02, disk rejection: 2-D */
    if (which == 5) d = 1 + d % 9u;         /* jittered 2-D: nx = n, ny = d */
    count = which == 5 ? n * d * 2 : which == 4 ? n : n * d;
    out = mode < 16 ? NULL : (MCW_T *)fz_alloc(count, sizeof(MCW_T));
    switch (which) {
    case 0:
        s = MCW_FN_N(mcw_sobol)(n, d, skip, seed, flag, out);
        MCW_FN(fzp_check)("sobol", s, out, count, n, d, skip);
        if (s == MCW_OK && d > MCW_SOBOL_MAX_DIMS && n > 0) FZ_FAIL("sobol: d = %zu accepted", d);
        break;
    case 1:
        s = MCW_FN_N(mcw_halton)(n, d, skip, seed, flag, out);
        MCW_FN(fzp_check)("halton", s, out, count, n, d, skip);
        if (s == MCW_OK && d > MCW_HALTON_MAX_DIMS && n > 0) FZ_FAIL("halton: d = %zu accepted", d);
        break;
    case 2:
        s = MCW_FN_N(mcw_cmj)(n, d, skip, (uint32_t)(fz_u8(in) < 32 ? fz_u32(in) : fz_u8(in)), seed, out);
        MCW_FN(fzp_check)("cmj", s, out, count, n, d, skip);
        break;
    case 3:
        s = MCW_FN_N(mcw_pmj02)(n, skip, seed, out);
        MCW_FN(fzp_check)("pmj02", s, out, count, n, d, skip);
        break;
    case 4:
        s = MCW_FN_N(mcw_stratified_1d)(n, mode & 32u ? NULL : &rng, flag, out);
        MCW_FN(fzp_check)("stratified_1d", s, out, count, n, 1, 0);
        break;
    case 5:
        s = MCW_FN_N(mcw_jittered_2d)(n, d, mode & 32u ? NULL : &rng, flag, out);
        MCW_FN(fzp_check)("jittered_2d", s, out, count, n, d, 0);
        break;
    case 6:
        s = MCW_FN_N(mcw_latin_hypercube)(n, d, mode & 32u ? NULL : &rng, flag, out);
        MCW_FN(fzp_check)("latin_hypercube", s, out, count, n, d, 0);
        break;
    case 7: {
        size_t i;
        cand = mode & 128u ? NULL : (uint64_t *)fz_alloc(1, sizeof(uint64_t));
        s = MCW_FN_N(mcw_sample_uniform_disk_rejection)(n, mode & 32u ? NULL : &rng, out, cand);
        if (!(s == MCW_OK || s == MCW_ERR_NULL || s == MCW_ERR_SIZE))
            FZ_FAIL("sample_uniform_disk_rejection_f%d_n(n=%zu): status %d", MCW_PREC, n, s);
        for (i = 0; s == MCW_OK && out && i < n; ++i)
            if (!(out[2 * i] * out[2 * i] + out[2 * i + 1] * out[2 * i + 1] <= 1))
                FZ_FAIL("sample_uniform_disk_rejection_f%d_n: point %zu outside the disk", MCW_PREC, i);
        free(cand);
        break;
    }
    default: { /* frame_to_world / frame_to_local of arbitrary directions about an axis */
        MCW_T axis[3], *inp = (MCW_T *)fz_alloc(3 * n, sizeof(MCW_T)), *o3;
        size_t i;
        MCW_FN(fz_point)(in, axis, 3);
        for (i = 0; i < n; ++i) MCW_FN(fz_point)(in, inp + 3 * i, 3);
        o3 = (MCW_T *)fz_alloc(3 * n, sizeof(MCW_T));
        s = (mode & 1u ? MCW_FN_N(mcw_frame_to_world) : MCW_FN_N(mcw_frame_to_local))(n, inp, axis, o3);
        if (!(s == MCW_OK || s == MCW_ERR_INPUT || s == MCW_ERR_PARAM - MCW__PID_axis))
            FZ_FAIL("frame_to_%s_f%d_n(n=%zu): status %d", mode & 1u ? "world" : "local", MCW_PREC, n, s);
        free(inp);
        free(o3);
        break;
    }
    }
    free(out);
}
