/* csrc/vmf.c -- compiled batch kernels of mcwarp/vmf.h, generated from the registry. */
#include "mcwarp/vmf.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_VMF
#include "mcwarp/impl/kernels.h"
