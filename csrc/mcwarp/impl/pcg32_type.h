/* mcwarp/impl/pcg32_type.h -- the PCG32 state (no includes: also read by the cffi build). */
#ifndef MCWARP_PCG32_TYPE_H
#define MCWARP_PCG32_TYPE_H
/** PCG32 (XSH-RR, 64-bit state) generator state; owned by the caller, no globals. */
typedef struct mcw_pcg32 {
    uint64_t state; /* current state */
    uint64_t inc;   /* stream increment, always odd */
} mcw_pcg32;
#endif
