/* csrc/triangle.c -- compiled batch kernels of mcwarp/triangle.h, generated from the registry. */
#include "mcwarp/triangle.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_TRIANGLE
#include "mcwarp/impl/kernels.h"
