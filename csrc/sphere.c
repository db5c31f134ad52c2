/* csrc/sphere.c -- compiled batch kernels of mcwarp/sphere.h, generated from the registry. */
#include "mcwarp/sphere.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_SPHERE
#include "mcwarp/impl/kernels.h"
