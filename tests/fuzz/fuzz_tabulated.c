/* tests/fuzz/fuzz_tabulated.c -- libFuzzer harness of the tabulated distributions
 * (csrc/tabulated.c, mcwarp/tabulated.h): builders of the piecewise-constant, piecewise-
 * linear, 2-D and alias tables from arbitrary weights (NaN, negative, zero-sum, huge),
 * sizes, memory sizes and alignments, then their samplers, pdfs, inverses and pmfs, in
 * both precisions.  `make fuzz` (docs/robustness.md, "Fuzzing"). */
#include "mcwarp/batch.h"

#include <float.h>
#include <math.h>

#define FZ_BODY "fuzz_tabulated_body.h"
#define FZ_RUN fzt_run
#include "fuzz_main.h"
