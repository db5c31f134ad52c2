/* mcwarp/mis.h -- multiple importance sampling: balance and power heuristics, one-sample MIS.
 *
 * E. Veach and L. J. Guibas, "Optimally Combining Sampling Techniques for Monte Carlo
 * Rendering", SIGGRAPH 1995, and E. Veach, PhD thesis, Stanford 1997, ch. 9.  With k
 * strategies, strategy j drawing n_j samples from density p_j, a sample x of strategy i
 * gets the weight
 *     balance:  w_i(x) = n_i p_i(x) / sum_j n_j p_j(x)
 *     power:    w_i(x) = (n_i p_i(x))^beta / sum_j (n_j p_j(x))^beta    (beta = 2 usually;
 *               beta = 1 is the balance heuristic, beta = +Inf the maximum heuristic)
 * and the weights of one x over all strategies sum to 1.
 *
 * Robustness, the same in every function here (all of them go through one routine):
 *  - the products n_j p_j are formed as mantissa products and exponent sums (frexp) and
 *    scaled by a power of two so that the largest lies in [1/4, 1) (beta = 1, 2: exact,
 *    so pdfs 1 and 3 give exactly the weights 1/4 and 3/4) or, for other beta, divided
 *    by the largest, which becomes 1, before any power is taken: no overflow (1e38^2 in
 *    float32, 1e308 * 4 in float64) and no underflow of the leading terms;
 *  - the denominator is a compensated (Neumaier) sum, so in float64 the weights of one
 *    point sum to 1 within a few 1e-16 (each weight is one rounded division of exact-ish
 *    terms by a sum correct to about 1 ulp);
 *  - a strategy with n_j = 0 or p_j = 0 contributes nothing and gets weight 0, even if
 *    the other factor is +Inf;
 *  - if some p_j (with n_j > 0) is +Inf, the +Inf strategies share the weight in
 *    proportion to n_j^beta (the limit of equal rates) and all others get 0: no Inf/Inf;
 *  - if every term is 0 (all pdfs 0 at x), every weight is 0, not NaN.  A sample x drawn
 *    from strategy i always has p_i(x) > 0 (mcwarp's warps guarantee it), so this only
 *    happens when weights are asked for at a point no strategy can produce;
 *  - invalid input -- a NaN or negative pdf, a NaN, negative or infinite count, beta NaN
 *    or <= 0 -- gives NaN for every weight of that point (the batch forms in
 *    mcwarp/batch.h also return MCW_ERR_INPUT).
 *
 * Header-only: static inline functions in float32 (`_f32`) and float64 (`_f64`).  The
 * batch forms over n points x k strategies (row-major) are compiled in csrc/mis.c.
 */
#ifndef MCWARP_MIS_H
#define MCWARP_MIS_H

#include "mcwarp/common.h"
#ifdef __cplusplus
extern "C" {
#endif

#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/mis.inl"
#include "mcwarp/impl/prec_end.h"
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
#include "mcwarp/impl/mis.inl"
#include "mcwarp/impl/prec_end.h"

#ifdef __cplusplus
}
#endif
#endif /* MCWARP_MIS_H */
