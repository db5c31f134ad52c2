/* csrc/cone.c -- compiled batch kernels of mcwarp/cone.h, generated from the registry. */
#include "mcwarp/cone.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_CONE
#include "mcwarp/impl/kernels.h"
