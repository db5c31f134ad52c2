/* csrc/frame.c -- batch rotations into and out of the Duff et al. frame of an axis
 * (mcwarp/frame.h): (n, 3) vectors, the axis normalised once per call.  Rotating the
 * +z forms of the warps, e.g. a cone about the direction to a light. */
#include "mcwarp/frame.h"
#include "mcwarp/batch.h"

#define MCW__FRAME_BATCH(name, op)                                                          \
    int MCW_FN_N(name)(size_t n, const MCW_T *in, const MCW_T *axis, MCW_T *out) {          \
        size_t i;                                                                           \
        MCW_VEC3 a;                                                                         \
        MCW_FRAME f;                                                                        \
        int bad = 0;                                                                        \
        if (MCW_FN(mcw__param_axis)(axis, &a)) return MCW_ERR_PARAM - MCW__PID_axis;        \
        if (n == 0) return MCW_OK;                                                          \
        if (!in || !out) return MCW_ERR_NULL;                                               \
        if (n > (size_t)-1 / 3u) return MCW_ERR_SIZE;                                       \
        f = MCW_FN(mcw_frame_from_normal)(a);                                               \
        for (i = 0; i < n; ++i) {                                                           \
            MCW_VEC3 v = MCW_FN(mcw__load3)(in + 3 * i);                                    \
            bad |= MCW_FN(mcw__bad_x3)(v);                                                  \
            MCW_FN(mcw__store3)(out + 3 * i, MCW_FN(op)(f, v));                             \
        }                                                                                   \
        return bad ? MCW_ERR_INPUT : MCW_OK;                                                \
    }

#ifndef MCW_NO_F32
#define MCW_PREC 32
#include "mcwarp/impl/prec_begin.h"
MCW__FRAME_BATCH(mcw_frame_to_world, mcw_frame_to_world)
MCW__FRAME_BATCH(mcw_frame_to_local, mcw_frame_to_local)
#include "mcwarp/impl/prec_end.h"
#endif
#ifndef MCW_NO_F64
#define MCW_PREC 64
#include "mcwarp/impl/prec_begin.h"
MCW__FRAME_BATCH(mcw_frame_to_world, mcw_frame_to_world)
MCW__FRAME_BATCH(mcw_frame_to_local, mcw_frame_to_local)
#include "mcwarp/impl/prec_end.h"
#endif
