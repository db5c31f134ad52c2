/* csrc/profile.c -- compiled batch kernels of mcwarp/profile.h, generated from the registry. */
#include "mcwarp/profile.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_PROFILE
#include "mcwarp/impl/kernels.h"
