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

/* Whether long double arithmetic is wider than double (x87's 64-bit significand).  Under
 * valgrind it is not: memcheck's virtual CPU rounds x87 arithmetic to double, so the checks
 * against long double references (float64 accuracy) are skipped there, with a note. */
static inline int long_double_is_wide(void) {
    volatile long double one = 1.0L, tiny = 0x1p-60L;
    return sizeof(long double) > sizeof(double) && one + tiny != one;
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
