/* csrc/hg.c -- compiled batch kernels of mcwarp/hg.h, generated from the registry. */
#include "mcwarp/hg.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_HG
#include "mcwarp/impl/kernels.h"
