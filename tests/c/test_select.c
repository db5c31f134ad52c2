/* tests/c/test_select.c -- a library built from selected modules lists exactly those.
 * Usage: test_select MODULE...  (the modules the library was built with). */
#include <stdio.h>
#include <string.h>

#include "mcwarp/batch.h"

int main(int argc, char **argv) {
    size_t i, n = mcw_registry_size();
    int failed = 0, k;
    for (i = 0; i < n; ++i) {
        const mcw_registry_entry *e = mcw_registry_get(i);
        int wanted = 0;
        for (k = 1; k < argc; ++k) wanted |= strcmp(e->module, argv[k]) == 0;
        if (!wanted) {
            printf("FAIL: %s (module %s) is in a build without it\n", e->stem, e->module);
            failed = 1;
        }
    }
    if (n == 0) {
        printf("FAIL: the selected modules are missing from the registry\n");
        failed = 1;
    }
    printf("select: %u warp(s) in a build of", (unsigned)n);
    for (k = 1; k < argc; ++k) printf(" %s", argv[k]);
    printf("%s\n", failed ? ": FAILED" : ": ok");
    return failed;
}
