/* tests/c/test_select.c -- a library built from selected modules lists exactly those.
 * Usage: test_select [--count=N] MODULE...  (the modules the library was built with; N, if
 * given, the number of registry warps they hold, which may be 0 for modules of no warp). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mcwarp/batch.h"

int main(int argc, char **argv) {
    size_t i, n = mcw_registry_size();
    int failed = 0, k, first = 1;
    long count = -1;
    if (argc > 1 && strncmp(argv[1], "--count=", 8) == 0) count = atol(argv[1] + 8), first = 2;
    for (i = 0; i < n; ++i) {
        const mcw_registry_entry *e = mcw_registry_get(i);
        int wanted = 0;
        for (k = first; k < argc; ++k) wanted |= strcmp(e->module, argv[k]) == 0;
        if (!wanted) {
            printf("FAIL: %s (module %s) is in a build without it\n", e->stem, e->module);
            failed = 1;
        }
    }
    if (count >= 0 && (size_t)count != n) {
        printf("FAIL: %u warp(s) where %ld were expected\n", (unsigned)n, count);
        failed = 1;
    }
    if (count < 0 && n == 0) {
        printf("FAIL: the selected modules are missing from the registry\n");
        failed = 1;
    }
    printf("select: %u warp(s) in a build of", (unsigned)n);
    for (k = first; k < argc; ++k) printf(" %s", argv[k]);
    printf("%s\n", failed ? ": FAILED" : ": ok");
    return failed;
}
