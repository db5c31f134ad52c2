/* tests/fuzz/fuzz_points.c -- libFuzzer harness of the point sets (Sobol, Halton, CMJ,
 * pmj02, stratified, jittered, Latin hypercube, rejection disk) and the frame maps: n,
 * dimension, seed and skip at their limits, NULL outputs, in both precisions.  `make fuzz`
 * (docs/robustness.md, "Fuzzing"). */
#include "mcwarp/batch.h"

#include <float.h>
#include <math.h>

#include "fuzz_common.h"

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "fuzz_points_body.h"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "fuzz_points_body.h"
#include "mcwarp/impl/prec_end.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    fz_in in;
    in.p = data;
    in.n = size;
    if (fz_u8(&in) & 1u)
        fzp_run_f64(&in);
    else
        fzp_run_f32(&in);
    return 0;
}
