/* csrc/phong.c -- compiled batch kernels of mcwarp/phong.h, generated from the registry. */
#include "mcwarp/phong.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_PHONG
#include "mcwarp/impl/kernels.h"
