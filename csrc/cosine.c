/* csrc/cosine.c -- compiled batch kernels of mcwarp/cosine.h, generated from the registry. */
#include "mcwarp/cosine.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_COSINE
#include "mcwarp/impl/kernels.h"
