/* tests/fuzz/fuzz_tabulated.c -- libFuzzer harness of the tabulated distributions
 * (csrc/tabulated.c, mcwarp/tabulated.h): builders of the piecewise-constant, piecewise-
 * linear, 2-D and alias tables from arbitrary weights (NaN, negative, zero-sum, huge),
 * sizes, memory sizes and alignments, then their samplers, pdfs, inverses and pmfs, in
 * both precisions.  `make fuzz` (docs/robustness.md, "Fuzzing"). */
#include "mcwarp/batch.h"

#include <float.h>
#include <math.h>

#include "fuzz_common.h"

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "fuzz_tabulated_body.h"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "fuzz_tabulated_body.h"
#include "mcwarp/impl/prec_end.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    fz_in in;
    in.p = data;
    in.n = size;
    if (fz_u8(&in) & 1u)
        fzt_run_f64(&in);
    else
        fzt_run_f32(&in);
    return 0;
}
