/* tests/fuzz/fuzz_points.c -- libFuzzer harness of the point sets (Sobol, Halton, CMJ,
 * pmj02, stratified, jittered, Latin hypercube, rejection disk) and the frame maps: n,
 * dimension, seed and skip at their limits, NULL outputs, in both precisions.  `make fuzz`
 * (docs/robustness.md, "Fuzzing"). */
#include "mcwarp/batch.h"

#include <float.h>
#include <math.h>

#define FZ_BODY "fuzz_points_body.h"
#define FZ_RUN fzp_run
#include "fuzz_main.h"
