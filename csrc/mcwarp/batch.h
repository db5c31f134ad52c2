/* mcwarp/batch.h -- the compiled batch API (link libmcwarp, or build csrc/<module>.c).
 *
 * For each registry warp (mcwarp/registry.h) and each precision:
 *     int mcw_<stem>_<f32|f64>_n(size_t n, const T *u, <params>, T *out);      forward
 *     int mcw_<stem>_pdf_<f32|f64>_n(size_t n, const T *x, <params>, T *out);  density
 *     int mcw_<inverse>_<f32|f64>_n(size_t n, const T *x, <params>, T *out);   inverse
 * and the point-set and rejection generators, which draw from a caller-owned
 * mcw_pcg32.  Every function returns an mcw_status (mcwarp/status.h).  Only the
 * modules a build selects are compiled in (see the Makefile's MODULES).
 */
#ifndef MCWARP_BATCH_H
#define MCWARP_BATCH_H

#include "mcwarp/common.h"
#include "mcwarp/impl/protos.h" /* the declarations, in extern "C" for C++ */
#endif /* MCWARP_BATCH_H */
