/* csrc/registry.c -- the runtime registry table and the compiled PCG32 seeding.
 *
 * The table lists the warps compiled into this build.  A build of selected modules
 * defines MCW_SELECT_MODULES and MCW_HAVE_<MODULE> for each one it compiles (the
 * Makefile does this from MODULES); without MCW_SELECT_MODULES every module is listed.
 */
#include "mcwarp/batch.h"
#include "mcwarp/pcg32.h"

#include <stdlib.h>
#include <string.h>

#ifndef MCW_SELECT_MODULES
#define MCW_HAVE_DISK 1
#define MCW_HAVE_SPHERE 1
#define MCW_HAVE_COSINE 1
#define MCW_HAVE_PHONG 1
#define MCW_HAVE_CONE 1
#define MCW_HAVE_PROFILE 1
#define MCW_HAVE_TRIANGLE 1
#define MCW_HAVE_RECTANGLE 1
#define MCW_HAVE_VMF 1
#define MCW_HAVE_HG 1
#define MCW_HAVE_MICROFACET 1
#endif

#define MCW__PNAME(name, size) #name " "
#define MCW__PSIZE(name, size) #size " "
#define MCW__PCOUNT(name, size) +1
#define MCW__ENTRY(stem, module, din, dout, params, has_inv, inverse, measure, domain, doc, ref) \
    {#stem, #stem "_pdf", has_inv ? #inverse : NULL, #module, #measure, #domain, doc, ref,        \
     din, dout, 0 params(MCW__PCOUNT), "" params(MCW__PNAME), "" params(MCW__PSIZE)},

static const mcw_registry_entry mcw__registry[] = {
#if defined(MCW_HAVE_DISK) && MCW_HAVE_DISK
    MCW_REGISTRY_DISK(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_SPHERE) && MCW_HAVE_SPHERE
    MCW_REGISTRY_SPHERE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_COSINE) && MCW_HAVE_COSINE
    MCW_REGISTRY_COSINE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_PHONG) && MCW_HAVE_PHONG
    MCW_REGISTRY_PHONG(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_CONE) && MCW_HAVE_CONE
    MCW_REGISTRY_CONE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_PROFILE) && MCW_HAVE_PROFILE
    MCW_REGISTRY_PROFILE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_TRIANGLE) && MCW_HAVE_TRIANGLE
    MCW_REGISTRY_TRIANGLE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_RECTANGLE) && MCW_HAVE_RECTANGLE
    MCW_REGISTRY_RECTANGLE(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_VMF) && MCW_HAVE_VMF
    MCW_REGISTRY_VMF(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_HG) && MCW_HAVE_HG
    MCW_REGISTRY_HG(MCW__ENTRY)
#endif
#if defined(MCW_HAVE_MICROFACET) && MCW_HAVE_MICROFACET
    MCW_REGISTRY_MICROFACET(MCW__ENTRY)
#endif
    {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, 0, 0, 0, NULL, NULL} /* sentinel */
};

size_t mcw_registry_size(void) {
    return sizeof mcw__registry / sizeof mcw__registry[0] - 1;
}

const mcw_registry_entry *mcw_registry_get(size_t i) {
    return i < mcw_registry_size() ? &mcw__registry[i] : NULL;
}

#define MCW__FENTRY(name, module, din, params, doc, ref) \
    {#name, #module, doc, ref, din, 0 params(MCW__PCOUNT), "" params(MCW__PNAME), "" params(MCW__PSIZE)},

static const mcw_function_entry mcw__functions[] = {
#if defined(MCW_HAVE_MICROFACET) && MCW_HAVE_MICROFACET
    MCW_FUNCTIONS_MICROFACET(MCW__FENTRY)
#endif
    {NULL, NULL, NULL, NULL, 0, 0, NULL, NULL} /* sentinel */
};

size_t mcw_function_count(void) {
    return sizeof mcw__functions / sizeof mcw__functions[0] - 1;
}

const mcw_function_entry *mcw_function_get(size_t i) {
    return i < mcw_function_count() ? &mcw__functions[i] : NULL;
}

#define MCW__PINFO(id, name, size, shape, dflt, range) {id, #name, size, shape, dflt, range},
static const mcw_param_info mcw__params[] = {MCW_PARAMS(MCW__PINFO)};

size_t mcw_param_count(void) {
    return sizeof mcw__params / sizeof mcw__params[0];
}

const mcw_param_info *mcw_param_get(size_t i) {
    return i < mcw_param_count() ? &mcw__params[i] : NULL;
}

void mcw_pcg32_init(mcw_pcg32 *rng, uint64_t seed, uint64_t stream) {
    if (rng) mcw_pcg32_seed(rng, seed, stream);
}

/* ---- Instruction-set dispatch (see enum mcw_isa in mcwarp/impl/protos.h). ----
 * The level is a process-wide setting read by every batch call; it changes which
 * compiled copy of a block function runs, never a result. */
static const char *const mcw__isa_names[MCW_ISA_COUNT] = {"portable", "avx2", "avx512"};

int mcw_isa_supported(int level) {
    if (level == MCW_ISA_PORTABLE) return 1;
#if MCW__DISPATCH
    __builtin_cpu_init();
    if (level == MCW_ISA_AVX2) return __builtin_cpu_supports("avx2") != 0;
    if (level == MCW_ISA_AVX512)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
#endif
    return 0;
}

const char *mcw_isa_name(int level) {
    return level >= 0 && level < MCW_ISA_COUNT ? mcw__isa_names[level] : NULL;
}

#if defined(__GNUC__) || defined(__clang__)
#define MCW__LOAD_LEVEL(p) __atomic_load_n(p, __ATOMIC_RELAXED)
#define MCW__STORE_LEVEL(p, v) __atomic_store_n(p, v, __ATOMIC_RELAXED)
#else
#define MCW__LOAD_LEVEL(p) (*(p))
#define MCW__STORE_LEVEL(p, v) (*(p) = (v))
#endif
static int mcw__isa_current = -1; /* -1: not chosen yet */

/* The best supported level, or MCWARP_ISA's if it names a supported one. */
static int mcw__isa_choose(void) {
    const char *want = getenv("MCWARP_ISA");
    int level;
    if (want) {
        if (strcmp(want, "sse2") == 0) return MCW_ISA_PORTABLE;
        for (level = 0; level < MCW_ISA_COUNT; ++level)
            if (strcmp(want, mcw__isa_names[level]) == 0 && mcw_isa_supported(level)) return level;
    }
    for (level = MCW_ISA_COUNT - 1; level > 0; --level)
        if (mcw_isa_supported(level)) return level;
    return MCW_ISA_PORTABLE;
}

int mcw__isa_level(void) {
    int level = MCW__LOAD_LEVEL(&mcw__isa_current);
    if (level < 0) {
        level = mcw__isa_choose(); /* racing first calls all choose the same level */
        MCW__STORE_LEVEL(&mcw__isa_current, level);
    }
    return level;
}

int mcw_isa_get(void) { return mcw__isa_level(); }

double mcw_unit_tolerance(void) { return MCW_UNIT_TOLERANCE; }

int mcw_isa_set(int level) {
    if (!(level >= 0 && level < MCW_ISA_COUNT) || !mcw_isa_supported(level))
        return MCW_ERR_UNSUPPORTED;
    MCW__STORE_LEVEL(&mcw__isa_current, level);
    return MCW_OK;
}

/* ---- Version and status strings. ---- */
const char *mcw_version(void) { return MCW_VERSION_STRING; }

/* One sentence per parameter error, built at compile time from MCW_PARAMS. */
#define MCW__PSTATUS(id, name, size, shape, dflt, range) \
    "parameter '" #name "' is out of range: it must be " range,
static const char *const mcw__param_status[] = {MCW_PARAMS(MCW__PSTATUS)};

const char *mcw_status_string(int status) {
    switch (status) {
    case MCW_OK: return "success";
    case MCW_ERR_NULL: return "a required pointer was NULL while n > 0";
    case MCW_ERR_SIZE:
        return "a count is too large (n times the dimension overflows, or it exceeds a stated limit)";
    case MCW_ERR_INPUT:
        return "some input was non-finite or, for a forward map, outside [0, 1]; every output was "
               "written, the bad ones are NaN or clamped";
    case MCW_ERR_WEIGHTS: return "table: a weight was negative, NaN or infinite";
    case MCW_ERR_ZERO_SUM: return "table: every weight was zero, so there is nothing to sample";
    case MCW_ERR_RANGE: return "table: the interval [a, b] was empty, reversed, not finite or too narrow for its bins";
    case MCW_ERR_TABLE:
        return "table: the memory is too small or misaligned, or holds no table of this kind "
               "and precision";
    case MCW_ERR_UNSUPPORTED: return "the instruction-set level is not available on this CPU or build";
    default: break;
    }
    if (status <= MCW_ERR_PARAM && status > MCW_ERR_PARAM - (int)mcw_param_count())
        return mcw__param_status[MCW_ERR_PARAM - status];
    return "unknown mcwarp status code";
}
