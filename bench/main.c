/* bench/main.c -- the C driver of bench/bench.c from the command line (build/bench/mcwbench).
 *
 *   mcwbench list                       the cases, one JSON object a line
 *   mcwbench time NAME PREC N VARIANT [THREADS [REPEATS [LEVEL]]]
 *                                       ns per point of one variant (batch, inline_o2, ...,
 *                                       copy, copy_ref): one JSON line with the median,
 *                                       min and max of REPEATS timings of >= 20 ms each
 *   mcwbench loop NAME PREC N VARIANT SECONDS
 *                                       runs one variant for about SECONDS (for perf record)
 *
 * python -m mcwarp.bench drives the same code through libmcwbench.so, interleaving the C
 * variants with the Python ones; this program is for C users and profilers.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int mcwb_init(void);
int mcwb_case_count(void);
const char *mcwb_case_json(int i);
int mcwb_case_find(const char *name, int prec);
int mcwb_variant_count(void);
const char *mcwb_variant_name(int v);
int mcwb_prepare(int i, size_t n);
int mcwb_has_variant(int i, int v);
int mcwb_set_threads(int t);
int mcwb_isa_set(int level);
const char *mcwb_isa_name(int level);
int mcwb_isa_get(void);
double mcwb_time(int v, int threads, long inner);

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int variant(const char *name) {
    int v;
    for (v = 0; v < mcwb_variant_count(); ++v)
        if (strcmp(mcwb_variant_name(v), name) == 0) return v;
    return -1;
}

int main(int argc, char **argv) {
    int i, v, threads = 1, repeats = 7, st, r;
    size_t n;
    long inner = 1;
    double t, ts[101];
    if (mcwb_init() != 0) {
        fprintf(stderr, "mcwbench: a benchmark parameter value is refused by its validator\n");
        return 1;
    }
    if (argc >= 2 && strcmp(argv[1], "list") == 0) {
        for (i = 0; i < mcwb_case_count(); ++i) printf("%s\n", mcwb_case_json(i));
        return 0;
    }
    if (argc < 6 || (strcmp(argv[1], "time") != 0 && strcmp(argv[1], "loop") != 0)) {
        fprintf(stderr, "usage: mcwbench list | time NAME PREC N VARIANT [THREADS [REPEATS [LEVEL]]]"
                        " | loop NAME PREC N VARIANT SECONDS\n");
        return 2;
    }
    i = mcwb_case_find(argv[2], atoi(argv[3]));
    n = (size_t)strtod(argv[4], NULL);
    v = variant(argv[5]);
    if (i < 0 || v < 0 || !mcwb_has_variant(i, v)) {
        fprintf(stderr, "mcwbench: no case %s (prec %s) with variant %s\n", argv[2], argv[3], argv[5]);
        return 2;
    }
    if (strcmp(argv[1], "time") == 0) {
        if (argc > 6) threads = atoi(argv[6]);
        if (argc > 7) repeats = atoi(argv[7]);
        if (argc > 8 && mcwb_isa_set(atoi(argv[8])) != 0) {
            fprintf(stderr, "mcwbench: ISA level %s is not supported here\n", argv[8]);
            return 2;
        }
    }
    if (repeats < 1) repeats = 1;
    if (repeats > 101) repeats = 101;
    if (mcwb_set_threads(threads) != threads) return 1;
    st = mcwb_prepare(i, n);
    if (st != 0) fprintf(stderr, "mcwbench: the batch call returned status %d\n", st);
    t = mcwb_time(v, threads, 1);
    if (strcmp(argv[1], "loop") == 0) {
        double seconds = strtod(argv[6], NULL);
        inner = t > 0 ? (long)(seconds / t) + 1 : 1;
        mcwb_time(v, threads, inner);
        return 0;
    }
    inner = t > 0 ? (long)(0.02 / t) + 1 : 1;
    for (r = 0; r < repeats; ++r) ts[r] = mcwb_time(v, threads, inner) / ((double)inner * (double)n) * 1e9;
    qsort(ts, (size_t)repeats, sizeof ts[0], cmp);
    printf("{\"name\": \"%s\", \"prec\": %s, \"n\": %zu, \"variant\": \"%s\", \"threads\": %d, "
           "\"isa\": \"%s\", \"ns_median\": %.4f, \"ns_min\": %.4f, \"ns_max\": %.4f, \"repeats\": %d}\n",
           argv[2], argv[3], n, argv[5], threads, mcwb_isa_name(mcwb_isa_get()), ts[repeats / 2], ts[0],
           ts[repeats - 1], repeats);
    return 0;
}
