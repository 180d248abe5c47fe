/* The time of fmi3InstantiateCoSimulation and of fmi3Reset, timed from C (benches/instantiate.sh
 * --fmi3): one loaded library, N instances of one model, each instantiated, reset once and freed.
 *
 *   instantiate3 LIB.so TOKEN RESOURCE_PATH N
 *
 * Prints the median and the minimum of the N instantiations and resets, in µs. Exit code 1 if a
 * call fails.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fmi3FunctionTypes.h"

static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    (void)category;
    if (status >= fmi3Discard) fprintf(stderr, "%s\n", message);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: instantiate3 LIB.so TOKEN RESOURCE_PATH N\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    fmi3InstantiateCoSimulationTYPE *instantiate = (fmi3InstantiateCoSimulationTYPE *)dlsym(lib, "fmi3InstantiateCoSimulation");
    fmi3ResetTYPE *reset = (fmi3ResetTYPE *)dlsym(lib, "fmi3Reset");
    fmi3FreeInstanceTYPE *free_instance = (fmi3FreeInstanceTYPE *)dlsym(lib, "fmi3FreeInstance");
    if (!instantiate || !reset || !free_instance) {
        fprintf(stderr, "%s: missing FMI 3.0 export\n", argv[1]);
        return 1;
    }
    long n = atol(argv[4]);
    if (n < 1) n = 1;
    double *ti = malloc(n * sizeof(double)), *tr = malloc(n * sizeof(double));
    double first = 0.0;
    for (long i = 0; i < n; i++) {
        double t0 = now();
        fmi3Instance c = instantiate("bench", argv[2], argv[3], fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                     NULL, log_message, NULL);
        double t1 = now();
        if (!c) return 1;
        fmi3Status s = reset(c);
        double t2 = now();
        free_instance(c);
        if (s != fmi3OK) return 1;
        ti[i] = 1e6 * (t1 - t0);
        tr[i] = 1e6 * (t2 - t1);
        if (i == 0) first = ti[0];
    }
    qsort(ti, n, sizeof *ti, cmp);
    qsort(tr, n, sizeof *tr, cmp);
    printf("%s: fmi3InstantiateCoSimulation median %.1f us (min %.1f, first %.1f: the once-per-load work), "
           "fmi3Reset median %.1f us (min %.1f), %ld instances\n",
           argv[1], ti[n / 2], ti[0], first, tr[n / 2], tr[0], n);
    free(ti);
    free(tr);
    return 0;
}
