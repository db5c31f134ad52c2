/* mcwarp/impl/batch_macros.h -- macros that turn registry lines into batch prototypes and
 * kernels.  Expanded inside a precision context (impl/prec_begin.h).  No includes.
 *
 * Every batch function has the form
 *     int mcw_<name>_<f32|f64>_n(size_t n, const T *in, <params>, T *out)
 * with in of n * dim_in (forward) or n * dim_out (pdf, inverse) values, row-major, and
 * out of n * dim_out, n, or n * dim_in values.  Scalar parameters are passed by value,
 * vector parameters (2, 3, 4 or 9 values) as a pointer.  The return value is an mcw_status:
 * parameters are checked first (nothing is written if one is out of range), then the
 * pointers; every output is then written, and MCW_ERR_INPUT reports that some input
 * was non-finite (or outside [0, 1] for a forward map, or, for the pdf and inverse of a
 * warp whose points are directions and for a function of a 3-D point, not a unit vector:
 * | |w|^2 - 1 | > 2^-10).
 */
#ifndef MCWARP_BATCH_MACROS_H
#define MCWARP_BATCH_MACROS_H

#define MCW__CAT(a, b) MCW__CAT_(a, b)
#define MCW__CAT_(a, b) a##b
#define MCW__IF_0(x)
#define MCW__IF_1(x) x

/* Types, loads, stores and input checks by dimension. */
#define MCW__VEC_1 MCW_T
#define MCW__VEC_2 MCW_VEC2
#define MCW__VEC_3 MCW_VEC3
#define MCW__LOAD_1 MCW_FN(mcw__load1)
#define MCW__LOAD_2 MCW_FN(mcw__load2)
#define MCW__LOAD_3 MCW_FN(mcw__load3)
#define MCW__STORE_1 MCW_FN(mcw__store1)
#define MCW__STORE_2 MCW_FN(mcw__store2)
#define MCW__STORE_3 MCW_FN(mcw__store3)
#define MCW__BADU_1 MCW_FN(mcw__bad_u1)
#define MCW__BADU_2 MCW_FN(mcw__bad_u2)
#define MCW__BADX_1 MCW_FN(mcw__bad_x1)
#define MCW__BADX_2 MCW_FN(mcw__bad_x2)
#define MCW__BADX_3 MCW_FN(mcw__bad_x3)
/* Points of a warp's pdf and inverse, by the registry's domain: directions (sphere,
 * hemisphere) must also be unit vectors (mcw__bad_dir3, impl/common.inl). */
#define MCW__BADD_3 MCW_FN(mcw__bad_dir3)
#define MCW__BADP_sphere MCW__BADD_
#define MCW__BADP_hemisphere MCW__BADD_
#define MCW__BADP_interval MCW__BADX_
#define MCW__BADP_symmetric_interval MCW__BADX_
#define MCW__BADP_half_line MCW__BADX_
#define MCW__BADP_line MCW__BADX_
#define MCW__BADP_square MCW__BADX_
#define MCW__BADP_symmetric_square MCW__BADX_
#define MCW__BADP_plane MCW__BADX_
#define MCW__BADP_disk MCW__BADX_
#define MCW__BADP_triangle MCW__BADX_
#define MCW__BADP_triangle_3d MCW__BADX_

/* A parameter in a batch signature: scalars by value, vectors as const T *. */
#define MCW__PDECL(name, size) , MCW__CAT(MCW__PDECL_, size)(name)
#define MCW__PDECL_1(name) MCW_T name
#define MCW__PDECL_2(name) const MCW_T *name
#define MCW__PDECL_3(name) const MCW_T *name
#define MCW__PDECL_4(name) const MCW_T *name
#define MCW__PDECL_9(name) const MCW_T *name

/* Prototypes of one registry line. */
#define MCW__PROTO(fname, params) int fname(size_t n, const MCW_T *in params(MCW__PDECL), MCW_T *out)
#define MCW__PROTOS(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    MCW__PROTO(MCW_FN_N(mcw_##stem), params);                                                 \
    MCW__PROTO(MCW_FN_N(mcw_##stem##_pdf), params);                                           \
    MCW__CAT(MCW__IF_, has_inv)(MCW__PROTO(MCW_FN_N(mcw_##inverse), params);)

/* Batch functions that are not warps (they draw from a caller-owned mcw_pcg32). */
#define MCW__EXTRA_PROTOS                                                                    \
    int MCW_FN_N(mcw_sample_uniform_disk_rejection)(size_t n, mcw_pcg32 *rng, MCW_T *out,    \
                                                   uint64_t *candidates);                    \
    int MCW_FN_N(mcw_stratified_1d)(size_t n, mcw_pcg32 *rng, int jitter, MCW_T *out);       \
    int MCW_FN_N(mcw_jittered_2d)(size_t nx, size_t ny, mcw_pcg32 *rng, int jitter,          \
                                  MCW_T *out);                                               \
    int MCW_FN_N(mcw_latin_hypercube)(size_t n, size_t d, mcw_pcg32 *rng, int jitter,        \
                                      MCW_T *out);                                           \
    int MCW_FN_N(mcw_sobol)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble,  \
                            MCW_T *out);                                                     \
    int MCW_FN_N(mcw_halton)(size_t n, size_t d, uint64_t skip, uint32_t seed, int scramble, \
                             MCW_T *out);                                                    \
    int MCW_FN_N(mcw_frame_to_world)(size_t n, const MCW_T *in, const MCW_T *axis, MCW_T *out); \
    int MCW_FN_N(mcw_frame_to_local)(size_t n, const MCW_T *in, const MCW_T *axis, MCW_T *out);

/* Kernel bodies.  The public function checks the parameters (converting each to a local
 * name_v), then the pointers and the size, then hands blocks of MCW__BLOCK points to a
 * block function.  A block function deinterleaves its points into structure-of-arrays
 * scratch (a0, a1, ... on the stack, in L1), runs the scalar inline function over them
 * in one flat loop that the compiler vectorises (the bodies are branch-free), and
 * interleaves the results back.  It is compiled once per instruction-set level
 * (MCW__ISA_VARIANTS: portable, and AVX2 / AVX-512 on x86-64 with GCC or Clang); the
 * level is chosen once per process (mcw_isa_get) and every level returns the same bits,
 * since the bodies are IEEE operations without contraction, identical lane by lane. */
/* 128 points a block: with 256, a block's output left as one burst of non-temporal stores
 * (3 KiB for (n, 3) floats) that filled the write-combining buffers and stalled the
 * computation of the next block; at 128 the stores drain while it runs (f32 cosine map at
 * N = 1e7: 1.82 -> 1.51 ns, uniform hemisphere 1.60 -> 1.31; in cache a little faster too). */
#ifndef MCW__BLOCK
#define MCW__BLOCK 128
#endif
/* The bad-input flag of a block is an integer as wide as MCW_T, so that its OR reduction
 * vectorises alongside the body (a 32-bit flag beside 64-bit lanes does not, on SSE2). */
#define MCW__FLAG MCW__CAT(MCW__FLAG_, MCW_PREC)
#define MCW__FLAG_32 int32_t
#define MCW__FLAG_64 int64_t

#define MCW__PLOCAL(name, size)                                                              \
    MCW__CAT(MCW__PTYPE_, name) name##_v;                                                    \
    if (MCW_FN(mcw__param_##name)(name, &name##_v)) return MCW_ERR_PARAM - MCW__PID_##name;
#define MCW__PARG(name, size) , name##_v
#define MCW__PVDECL(name, size) , MCW__CAT(MCW__PTYPE_, name) name##_v

/* Structure-of-arrays scratch of one block, by dimension: declare, fill from an
 * interleaved array, read a point, write a point, write back to an interleaved array. */
#define MCW__SOA_1(p) MCW_T p##0[MCW__BLOCK];
#define MCW__SOA_2(p) MCW_T p##0[MCW__BLOCK], p##1[MCW__BLOCK];
#define MCW__SOA_3(p) MCW_T p##0[MCW__BLOCK], p##1[MCW__BLOCK], p##2[MCW__BLOCK];
#define MCW__DEAL_1(sfx, p, src, m) MCW__HNAME(mcw__deal1, sfx)(m, src, p##0);
#define MCW__DEAL_2(sfx, p, src, m) MCW__HNAME(mcw__deal2, sfx)(m, src, p##0, p##1);
#define MCW__DEAL_3(sfx, p, src, m) MCW__HNAME(mcw__deal3, sfx)(m, src, p##0, p##1, p##2);
#define MCW__GET_1(p) p##0[j]
#define MCW__GET_2(p) MCW_FN(mcw_make_vec2)(p##0[j], p##1[j])
#define MCW__GET_3(p) MCW_FN(mcw_make_vec3)(p##0[j], p##1[j], p##2[j])
#define MCW__PUT_1(p, v) p##0[j] = (v);
#define MCW__PUT_2(p, v) { MCW_VEC2 r_ = (v); p##0[j] = r_.x; p##1[j] = r_.y; }
#define MCW__PUT_3(p, v) { MCW_VEC3 r_ = (v); p##0[j] = r_.x; p##1[j] = r_.y; p##2[j] = r_.z; }
#define MCW__JOIN_1(sfx, p, dst, m) MCW__HNAME(mcw__join1, sfx)(m, p##0, dst);
#define MCW__JOIN_2(sfx, p, dst, m) MCW__HNAME(mcw__join2, sfx)(m, p##0, p##1, dst);
#define MCW__JOIN_3(sfx, p, dst, m) MCW__HNAME(mcw__join3, sfx)(m, p##0, p##1, p##2, dst);

#define MCW__HNAME(base, sfx) MCW__CAT(MCW__CAT(base, sfx), MCW__CAT(_f, MCW_PREC))
/* The deinterleave / interleave helpers of one level (defined by impl/kernels.h in each
 * precision): separate functions, so the compiler's report shows each loop on its own.
 * (The joins' sources are not const: GCC would warn that the scratch may be unset, not
 * seeing that only the m entries the body wrote are read.) */
#define MCW__SOA_HELPERS(sfx, attr, args)                                                    \
    static MCW__UNUSED attr void MCW__HNAME(mcw__deal1, sfx)(                               \
        size_t m, const MCW_T *restrict s, MCW_T *restrict p0) {                             \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) p0[j] = s[j];                                                \
    }                                                                                        \
    static MCW__UNUSED attr void MCW__HNAME(mcw__deal2, sfx)(                               \
        size_t m, const MCW_T *restrict s, MCW_T *restrict p0, MCW_T *restrict p1) {         \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) { p0[j] = s[2 * j]; p1[j] = s[2 * j + 1]; }                  \
    }                                                                                        \
    static MCW__UNUSED attr void MCW__HNAME(mcw__deal3, sfx)(                               \
        size_t m, const MCW_T *restrict s, MCW_T *restrict p0, MCW_T *restrict p1,           \
        MCW_T *restrict p2) {                                                                \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) { p0[j] = s[3 * j]; p1[j] = s[3 * j + 1]; p2[j] = s[3 * j + 2]; } \
    }                                                                                        \
    static MCW__UNUSED attr void MCW__HNAME(mcw__join1, sfx)(                               \
        size_t m, MCW_T *restrict p0, MCW_T *restrict d) {                             \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) d[j] = p0[j];                                                \
    }                                                                                        \
    static MCW__UNUSED attr void MCW__HNAME(mcw__join2, sfx)(                               \
        size_t m, MCW_T *restrict p0, MCW_T *restrict p1, MCW_T *restrict d) {   \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) { d[2 * j] = p0[j]; d[2 * j + 1] = p1[j]; }                  \
    }                                                                                        \
    static MCW__UNUSED attr void MCW__HNAME(mcw__join3, sfx)(                               \
        size_t m, MCW_T *restrict p0, MCW_T *restrict p1,                        \
        MCW_T *restrict p2, MCW_T *restrict d) {                                       \
        size_t j;                                                                            \
        for (j = 0; j < m; ++j) { d[3 * j] = p0[j]; d[3 * j + 1] = p1[j]; d[3 * j + 2] = p2[j]; } \
    }

/* Instruction-set levels: MCW__ISA_VARIANTS(V, args) expands V(suffix, attribute, args)
 * once per level compiled in; MCW__PICK(fname) is the block function of the level in use. */
#if !defined(MCW_NO_DISPATCH) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MCW__DISPATCH 1
#if defined(__clang__)
#define MCW__ATTR_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw")))
#else
#define MCW__ATTR_AVX512                                                                     \
    __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,prefer-vector-width=512")))
#endif
#define MCW__ATTR_AVX2 __attribute__((target("avx2")))
#define MCW__ISA_VARIANTS(V, args)                                                           \
    V(_portable, MCW__NOINLINE, args) V(_avx2, MCW__NOINLINE MCW__ATTR_AVX2, args)           \
    V(_avx512, MCW__NOINLINE MCW__ATTR_AVX512, args)
/* A block function inlines everything it calls (flatten): the scalar body with its
 * elementary functions must sit in the loop for the loop to vectorise, whatever the
 * compiler's inlining limits. */
#define MCW__BLOCK_ATTR MCW__FLATTEN
#define MCW__PICK(fname)                                                                     \
    (isa == MCW_ISA_AVX512 ? MCW__CAT(fname, _blk_avx512)                                    \
                           : isa == MCW_ISA_AVX2 ? MCW__CAT(fname, _blk_avx2)                \
                                                 : MCW__CAT(fname, _blk_portable))
#else
#define MCW__BLOCK_ATTR MCW__FLATTEN
#define MCW__DISPATCH 0
#define MCW__ISA_VARIANTS(V, args) V(_portable, MCW__NOINLINE, args)
#define MCW__PICK(fname) MCW__CAT(fname, _blk_portable)
#endif
/* Outputs of at least MCW__STREAM_BYTES are written with non-temporal (streaming)
 * stores on x86-64 (impl/kernels.h defines mcw__stream_<level>): a large output would
 * only evict the cache, and streaming skips the read-for-ownership of every line. */
#ifndef MCW__STREAM_BYTES
#define MCW__STREAM_BYTES ((size_t)4 << 20)
#endif
#if MCW__DISPATCH
#define MCW__STREAMS 1
#define MCW__STREAM_FENCE() __builtin_ia32_sfence()
#else
#define MCW__STREAMS 0
#define MCW__STREAM_FENCE() ((void)0)
#define mcw__stream_portable(dst, src, bytes) ((void)0)
#endif
#if defined(__GNUC__) || defined(__clang__)
#define MCW__NOINLINE __attribute__((noinline))
#define MCW__UNUSED __attribute__((unused))
#define MCW__FLATTEN __attribute__((flatten))
#else
#define MCW__FLATTEN
#define MCW__UNUSED
#define MCW__NOINLINE
#endif

/* One block function: m <= MCW__BLOCK points from src to dst; nonzero if an input was bad. */
#define MCW__STRIP(...) __VA_ARGS__
#define MCW__CALL(macro, args) macro args
#define MCW__BLOCKFN(sfx, attr, args) MCW__CALL(MCW__BLOCKFN_, (sfx, attr, MCW__STRIP args))
#define MCW__BLOCKFN_(sfx, attr, fname, dim_a, dim_b, params, scalar, bad)                   \
    static MCW__BLOCK_ATTR attr int MCW__CAT(fname, MCW__CAT(_blk, sfx))(size_t m, const MCW_T *src, \
                                                        MCW_T *dst,                          \
                                                        int stream params(MCW__PVDECL)) {     \
        size_t j;                                                                            \
        MCW__FLAG bad_input = 0;                                                             \
        MCW__CAT(MCW__SOA_, dim_a)(a) MCW__CAT(MCW__SOA_, dim_b)(b)                          \
        MCW__CAT(MCW__DEAL_, dim_a)(sfx, a, src, m)                                          \
        for (j = 0; j < m; ++j) {                                                            \
            MCW__CAT(MCW__VEC_, dim_a) x = MCW__CAT(MCW__GET_, dim_a)(a);                    \
            bad_input |= (MCW__FLAG)MCW__CAT(bad, dim_a)(x);                                 \
            MCW__CAT(MCW__PUT_, dim_b)(b, scalar(x params(MCW__PARG)))                       \
        }                                                                                    \
        if (MCW__STREAMS && stream) {                                                        \
            MCW_T joined[dim_b * MCW__BLOCK];                                                \
            MCW__CAT(MCW__JOIN_, dim_b)(sfx, b, joined, m)                                   \
            MCW__CAT(mcw__stream, sfx)(dst, joined, sizeof(MCW_T) * dim_b * m);              \
        } else {                                                                             \
            MCW__CAT(MCW__JOIN_, dim_b)(sfx, b, dst, m)                                      \
        }                                                                                    \
        return bad_input != 0;                                                               \
    }

#define MCW__KERNEL(fname, dim_a, dim_b, params, scalar, bad)                                \
    MCW__ISA_VARIANTS(MCW__BLOCKFN, (fname, dim_a, dim_b, params, scalar, bad))              \
    int fname(size_t n, const MCW_T *in params(MCW__PDECL), MCW_T *out) {                    \
        size_t i;                                                                            \
        int bad_input = 0, isa, stream;                                                      \
        int (*block)(size_t, const MCW_T *, MCW_T *, int params(MCW__PVDECL));               \
        params(MCW__PLOCAL)                                                                  \
        if (n == 0) return MCW_OK;                                                           \
        if (!in || !out) return MCW_ERR_NULL;                                                \
        /* n * 3 * sizeof(T), the bytes of the widest array, must fit in a size_t */        \
        if (n > (size_t)-1 / (3u * sizeof(MCW_T))) return MCW_ERR_SIZE;                      \
        isa = mcw__isa_level();                                                              \
        (void)isa;                                                                           \
        block = MCW__PICK(fname);                                                            \
        stream = n * dim_b * sizeof(MCW_T) >= MCW__STREAM_BYTES;                             \
        for (i = 0; i < n; i += MCW__BLOCK) {                                                \
            size_t m = n - i < MCW__BLOCK ? n - i : MCW__BLOCK;                              \
            bad_input |= block(m, in + (size_t)dim_a * i, out + (size_t)dim_b * i,           \
                               stream params(MCW__PARG));                                    \
        }                                                                                    \
        if (stream) MCW__STREAM_FENCE();                                                     \
        return bad_input ? MCW_ERR_INPUT : MCW_OK;                                           \
    }

#define MCW__KERNELS(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    MCW__KERNEL(MCW_FN_N(mcw_##stem), din, dout, params, MCW_FN(mcw_##stem), MCW__BADU_)      \
    MCW__KERNEL(MCW_FN_N(mcw_##stem##_pdf), dout, 1, params, MCW_FN(mcw_##stem##_pdf),        \
                MCW__BADP_##domain)                                                          \
    MCW__CAT(MCW__IF_, has_inv)(MCW__KERNEL(MCW_FN_N(mcw_##inverse), dout, din, params,       \
                                            MCW_FN(mcw_##inverse), MCW__BADP_##domain))

/* Functions that are not warps (MCW_FUNCTIONS): n points in, n values out. */
#define MCW__FPROTOS(name, module, din, params, doc, ref) MCW__PROTO(MCW_FN_N(mcw_##name), params);
/* A function whose point is 3-D takes a direction (m, w or wo): the batch kernel applies
 * the warps' rule to it (impl/common.inl): | |w|^2 - 1 | > 2^-10 gives the value 0 and
 * MCW_ERR_INPUT (mcw__bad_dir3), by a bit-exact per-point select (mcw__unit_pdf), so unit
 * directions give the scalar function's bits.  The scalar inline functions take their
 * directions as given (the library's own bodies call them on computed vectors). */
#define MCW__FBAD_1 MCW__BADX_1
#define MCW__FBAD_2 MCW__BADX_2
#define MCW__FBAD_3 MCW__BADD_3
#define MCW__FVAL_1(name, params) MCW_FN(mcw_##name)
#define MCW__FVAL_2(name, params) MCW_FN(mcw_##name)
#define MCW__FVAL_3(name, params) MCW_FN(mcw__unitfn_##name)
#define MCW__FWRAP_1(name, params)
#define MCW__FWRAP_2(name, params)
#define MCW__FWRAP_3(name, params)                                                           \
    static inline MCW_T MCW_FN(mcw__unitfn_##name)(MCW_VEC3 w params(MCW__PVDECL)) {         \
        return MCW_FN(mcw__unit_pdf)(w, MCW_FN(mcw_##name)(w params(MCW__PARG)));            \
    }
#define MCW__FKERNELS(name, module, din, params, doc, ref)                                   \
    MCW__CAT(MCW__FWRAP_, din)(name, params)                                                 \
    MCW__KERNEL(MCW_FN_N(mcw_##name), din, 1, params, MCW__CAT(MCW__FVAL_, din)(name, params), \
                MCW__FBAD_)

#endif /* MCWARP_BATCH_MACROS_H */
