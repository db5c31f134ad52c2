/* bench/loops_prec.h -- the inline, naive and parameter tables of one precision;
 * bench/loops.c includes it once per MCW_PREC. */
#include "mcwarp/impl/prec_begin.h"
MCW_PARAMS(MCWB_PSTATIC)
MCW_REGISTRY(MCWB_INLINE_WARP)
MCW_FUNCTIONS(MCWB_INLINE_FUNC)
#include "naive.h"
static int MCW_FN(init)(void) {
    int bad = 0;
    MCW_PARAMS(MCWB_PINIT)
    MCW_FN(nv_init)();
    return bad;
}
static const mcwb_loop MCW_FN(inline_rows)[] = {MCW_REGISTRY(MCWB_WARP_ROWS) MCW_FUNCTIONS(MCWB_FUNC_ROWS)};
static const mcwb_loop MCW_FN(naive_rows)[] = {NAIVE_LIST(MCWB_NAIVE_ROW)};
#include "mcwarp/impl/prec_end.h"

