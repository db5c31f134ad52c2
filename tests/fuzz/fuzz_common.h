/* tests/fuzz/fuzz_common.h -- the byte reader and the failure report shared by the
 * libFuzzer harnesses of tests/fuzz/ (see docs/robustness.md, "Fuzzing").
 *
 * A harness reads its choices (entry, n, parameters, inputs) from the fuzz input with
 * the fz_* readers; past the end of the input every read gives 0, so every input, even
 * the empty one, is a complete test case.  A violated check prints what was called and
 * aborts, which libFuzzer reports as a crash and saves as a reproducer. */
#ifndef MCWARP_FUZZ_COMMON_H
#define MCWARP_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct fz_in {
    const uint8_t *p;
    size_t n;
} fz_in;

static inline unsigned fz_u8(fz_in *in) {
    if (in->n == 0) return 0;
    in->n--;
    return *in->p++;
}
static inline uint32_t fz_u32(fz_in *in) {
    uint32_t v = 0;
    int k;
    for (k = 0; k < 4; ++k) v = (v << 8) | (uint32_t)fz_u8(in);
    return v;
}
static inline uint64_t fz_u64(fz_in *in) {
    uint64_t hi = fz_u32(in);
    return (hi << 32) | fz_u32(in);
}
/* k bytes into dst (zeros past the end of the input). */
static inline void fz_bytes(fz_in *in, void *dst, size_t k) {
    unsigned char *d = (unsigned char *)dst;
    size_t i;
    for (i = 0; i < k; ++i) d[i] = (unsigned char)fz_u8(in);
}

/* Exactly `count` elements of `size` bytes, so that AddressSanitizer sees any access past
 * the end; malloc(0) returns a live zero-byte block under ASan, also checked. */
static inline void *fz_alloc(size_t count, size_t size) {
    void *p = malloc(count * size);
    if (!p && count * size != 0) abort();
    return p;
}

#include <stdarg.h>

/* A violated check: print it and abort (libFuzzer saves the input).  With the environment
 * variable MCWARP_FUZZ_SURVEY set, print each distinct violation (by check and entry
 * point) once and go on: a survey of everything a run finds, not one crash at a time. */
static void fz_fail(const char *file, int line, const char *fmt, ...) {
    static char seen[256][96];
    static int nseen = 0;
    char msg[512], key[96];
    va_list ap;
    int i;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (!getenv("MCWARP_FUZZ_SURVEY")) {
        fprintf(stderr, "mcwarp fuzz violation (%s:%d): %s\n", file, line, msg);
        abort();
    }
    snprintf(key, sizeof key, "%d %.80s", line, msg);
    for (i = 0; key[i]; ++i)
        if (key[i] == '(') key[i] = 0;
    for (i = 0; i < nseen; ++i)
        if (!strcmp(seen[i], key)) return;
    if (nseen < 256) strcpy(seen[nseen++], key);
    fprintf(stderr, "mcwarp fuzz violation (%s:%d): %s\n", file, line, msg);
}
#define FZ_FAIL(...) fz_fail(__FILE__, __LINE__, __VA_ARGS__)

#endif /* MCWARP_FUZZ_COMMON_H */
