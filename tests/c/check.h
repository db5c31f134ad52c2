/* tests/c/check.h -- the pass/fail counters every C test program shares: check(ok, what,
 * name) counts a result and prints a line per failure; main prints passed/failed. */
#ifndef MCWARP_TEST_CHECK_H
#define MCWARP_TEST_CHECK_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int passed, failed;

/* The reduced mode of the large accuracy sweeps (MCWARP_TEST_QUICK=1, set by make sanitize
 * and make valgrind, where every point costs 10-50 times more): every case and range is
 * kept, with the points per case divided by the factor this returns (1 otherwise).  The
 * errors asserted are maxima over the points, so fewer points cannot make a bound fail. */
static inline long test_quick(void) {
    const char *q = getenv("MCWARP_TEST_QUICK");
    return q && *q && strcmp(q, "0") != 0 ? 64 : 1;
}

static void check(int ok, const char *what, const char *name) {
    if (ok) {
        ++passed;
    } else {
        ++failed;
        printf("FAIL %s: %s\n", name, what);
    }
}

#endif /* MCWARP_TEST_CHECK_H */
