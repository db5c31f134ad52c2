/* tests/fuzz/fuzz_warps.c -- libFuzzer harness over every batch entry point of the
 * registry (forward maps, pdfs, inverses of MCW_REGISTRY; functions of MCW_FUNCTIONS), in
 * both precisions.  Build and run: `make fuzz` (docs/robustness.md, "Fuzzing").
 *
 * The first byte picks the precision; fuzz_warps_body.h (once per precision) reads the
 * entry, the call's mode (n = 0 with NULL, NULL with n > 0, an n * dim overflow, or a real
 * call), n (0..64), the parameters and the input points from the rest, calls the kernel
 * with buffers of exactly the needed size and checks its status and outputs. */
#include "mcwarp/batch.h"

#include <float.h>
#include <math.h>

enum { FZ_FWD, FZ_PDF, FZ_INV, FZ_FUNC };
/* classes of input points (fuzz_warps_body.h, fz_classify) */
enum { FZ_GOOD, FZ_NONFINITE, FZ_NONUNIT, FZ_BADU };

#define FZ_BODY "fuzz_warps_body.h"
#define FZ_RUN fz_run
#include "fuzz_main.h"
