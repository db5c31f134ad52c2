/* mcwarp/impl/kernels.h -- instantiate the batch kernels of one module in both precisions.
 * A module source defines MCW__MODULE_REGISTRY (its MCW_REGISTRY_<MODULE> list) and
 * includes its header, mcwarp/batch.h and then this file. */
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__MODULE_REGISTRY(MCW__KERNELS)
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__MODULE_REGISTRY(MCW__KERNELS)
#include "mcwarp/impl/prec_end.h"
#undef MCW__MODULE_REGISTRY
