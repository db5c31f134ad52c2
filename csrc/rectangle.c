/* csrc/rectangle.c -- compiled batch kernels of mcwarp/rectangle.h, generated from the registry. */
#include "mcwarp/rectangle.h"
#include "mcwarp/batch.h"

#define MCW__MODULE_REGISTRY MCW_REGISTRY_RECTANGLE
#include "mcwarp/impl/kernels.h"
