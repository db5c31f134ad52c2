/* tests/fuzz/fuzz_main.h -- the part every libFuzzer harness of tests/fuzz/ shares: its
 * body FZ_BODY (a header written once per precision with the kit of impl/prec_begin.h)
 * compiled for float32 and float64, and the entry point, whose first byte's low bit picks
 * the precision of FZ_RUN_f32 / FZ_RUN_f64 for the rest of the input.  A harness defines
 * FZ_BODY (a quoted file name) and FZ_RUN (its run function's stem), then includes this. */
#include "fuzz_common.h"

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include FZ_BODY
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include FZ_BODY
#include "mcwarp/impl/prec_end.h"

#define FZ__CAT(a, b) a##b
#define FZ__RUN(stem, prec) FZ__CAT(stem, prec)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    fz_in in;
    in.p = data;
    in.n = size;
    if (fz_u8(&in) & 1u)
        FZ__RUN(FZ_RUN, _f64)(&in);
    else
        FZ__RUN(FZ_RUN, _f32)(&in);
    return 0;
}
