/* mcwarp/impl/protos.h -- prototypes of the compiled library, expanded from the registry.
 * Included by mcwarp/batch.h after mcwarp/common.h; the cffi build runs the bare
 * preprocessor over this file (it includes no system header) to get its declarations. */
#ifndef MCWARP_PROTOS_H
#define MCWARP_PROTOS_H

#include "mcwarp/status.h"
#include "mcwarp/impl/pcg32_type.h"
#include "mcwarp/registry.h"
#include "mcwarp/impl/batch_macros.h"
#include "mcwarp/impl/limits.h"
#include "mcwarp/impl/tabulated_protos.h"
#include "mcwarp/impl/welford_type.h"
#include "mcwarp/impl/mis_protos.h"
#include "mcwarp/impl/estimator_protos.h"
#include "mcwarp/impl/multijitter_protos.h"

/* C linkage for C++ callers (the cffi build sees no __cplusplus). */
#ifdef __cplusplus
extern "C" {
#endif

/** Instruction-set levels of the batch kernels.  Every level computes the same bits; a
 *  level is only faster.  The level in use is chosen once per process, at the first
 *  batch call: the environment variable MCWARP_ISA (portable, sse2 (= portable), avx2 or
 *  avx512) if set and supported by this CPU, else the best level the CPU supports.
 *  mcw_isa_set changes it for later calls (set it before starting threads: a call in
 *  flight keeps the level it read). */
enum mcw_isa { MCW_ISA_PORTABLE = 0, MCW_ISA_AVX2 = 1, MCW_ISA_AVX512 = 2, MCW_ISA_COUNT = 3 };
/** Nonzero if `level` is compiled into this build and this CPU runs it. */
int mcw_isa_supported(int level);
/** The level the batch kernels use now. */
int mcw_isa_get(void);
/** Use `level` from now on: MCW_OK, or MCW_ERR_UNSUPPORTED (the level unchanged). */
int mcw_isa_set(int level);
/** "portable", "avx2", "avx512", or NULL for a level that does not exist. */
const char *mcw_isa_name(int level);
/** The tolerance on | |w|^2 - 1 | of direction arguments (2^-10; MCW_UNIT_TOLERANCE in
 *  mcwarp/common.h): beyond it a direction pdf is 0, an inverse NaN, and the batch kernel
 *  returns MCW_ERR_INPUT. */
double mcw_unit_tolerance(void);
/* The level in use (mcw_isa_get without the public name; the kernels call it). */
int mcw__isa_level(void);

/** The table sizes, visible to bindings. */
enum mcw_limits { MCW_SOBOL_DIMENSIONS = MCW_SOBOL_MAX_DIMS, MCW_HALTON_DIMENSIONS = MCW_HALTON_MAX_DIMS };

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(MCW__PROTOS)
MCW_FUNCTIONS(MCW__FPROTOS)
MCW__EXTRA_PROTOS
MCW__TABULATED_PROTOS
MCW__MIS_PROTOS
MCW__ESTIMATOR_PROTOS
MCW__MULTIJITTER_PROTOS
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW_REGISTRY(MCW__PROTOS)
MCW_FUNCTIONS(MCW__FPROTOS)
MCW__EXTRA_PROTOS
MCW__TABULATED_PROTOS
MCW__MIS_PROTOS
MCW__ESTIMATOR_PROTOS
MCW__MULTIJITTER_PROTOS
#include "mcwarp/impl/prec_end.h"
#endif

MCW__ESTIMATOR_PROTOS_ONCE

/** The library's version, "MAJOR.MINOR.PATCH" (MCW_VERSION_STRING when it was compiled). */
const char *mcw_version(void);
/** A sentence explaining a status code (mcwarp/status.h): for MCW_ERR_PARAM - id it names
 *  parameter id and its valid range.  Unknown codes get a generic sentence; never NULL. */
const char *mcw_status_string(int status);

/** Seed a generator (the compiled twin of the inline mcw_pcg32_seed). */
void mcw_pcg32_init(mcw_pcg32 *rng, uint64_t seed, uint64_t stream);

/** The warps compiled into this library: mcw_registry_get(i) for i < mcw_registry_size(). */
size_t mcw_registry_size(void);
const mcw_registry_entry *mcw_registry_get(size_t i);

/** The functions that are not warps (MCW_FUNCTIONS) compiled into this library:
 *  mcw_function_get(i) for i < mcw_function_count(). */
size_t mcw_function_count(void);
const mcw_function_entry *mcw_function_get(size_t i);

/** The shape parameters (MCW_PARAMS): mcw_param_get(i) for i < mcw_param_count(). */
size_t mcw_param_count(void);
const mcw_param_info *mcw_param_get(size_t i);

#ifdef __cplusplus
}
#endif

#endif /* MCWARP_PROTOS_H */
