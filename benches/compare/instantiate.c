/* The time of fmi2Instantiate and of fmi2Reset, timed from C (benches/instantiate.sh): one loaded
 * library, N instances of one model, each instantiated, reset once and freed.
 *
 *   instantiate LIB.so GUID RESOURCE_URI N [LIB2.so]
 *
 * Prints the median and the minimum of N instantiations and of N resets, in µs. With LIB2.so the
 * two libraries are timed alternately, instance by instance, in the same run, and the ratios of
 * the medians are printed (the machine's noise hits both alike). Under callgrind, N = 1 and the
 * toggles --instr-atstart=no with CALLGRIND_TOGGLE are not needed: compare the instructions of
 * fmi2Instantiate and fmi2Reset inclusive (callgrind_annotate --inclusive=yes). Exit code 1 if a
 * call fails.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "driver.h"

struct api {
    fmi2InstantiateTYPE *Instantiate;
    fmi2ResetTYPE *Reset;
    fmi2FreeInstanceTYPE *FreeInstance;
};

static int load(const char *path, struct api *a) {
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    a->Instantiate = (fmi2InstantiateTYPE *)dlsym(lib, "fmi2Instantiate");
    a->Reset = (fmi2ResetTYPE *)dlsym(lib, "fmi2Reset");
    a->FreeInstance = (fmi2FreeInstanceTYPE *)dlsym(lib, "fmi2FreeInstance");
    if (!a->Instantiate || !a->Reset || !a->FreeInstance) {
        fprintf(stderr, "%s: missing FMI 2.0 export\n", path);
        return 1;
    }
    return 0;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, long n) {
    qsort(v, n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* One instance: instantiate, reset, free; the two times in µs. */
static int once(const struct api *a, const char *guid, const char *uri, const fmi2CallbackFunctions *cb, double *ti,
                double *tr) {
    double t0 = now();
    fmi2Component c = a->Instantiate("bench", fmi2CoSimulation, guid, uri, cb, fmi2False, fmi2False);
    double t1 = now();
    if (!c) return 1;
    fmi2Status s = a->Reset(c);
    double t2 = now();
    a->FreeInstance(c);
    *ti = 1e6 * (t1 - t0);
    *tr = 1e6 * (t2 - t1);
    return s != fmi2OK;
}

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: instantiate LIB.so GUID RESOURCE_URI N [LIB2.so]\n");
        return 2;
    }
    int n_libs = argc > 5 ? 2 : 1;
    struct api api[2];
    for (int k = 0; k < n_libs; k++)
        if (load(argv[1 + 4 * k], &api[k])) return 1;
    const char *guid = argv[2], *uri = argv[3];
    long n = atol(argv[4]);
    if (n < 1) n = 1;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    double *t[2][2];
    for (int k = 0; k < n_libs; k++)
        for (int j = 0; j < 2; j++) t[k][j] = malloc(n * sizeof(double));
    for (long i = 0; i < n; i++)
        for (int k = 0; k < n_libs; k++)
            if (once(&api[k], guid, uri, &cb, &t[k][0][i], &t[k][1][i])) {
                fprintf(stderr, "%s: a call failed\n", argv[1 + 4 * k]);
                return 1;
            }
    double med[2][2];
    for (int k = 0; k < n_libs; k++) {
        med[k][0] = median(t[k][0], n);
        med[k][1] = median(t[k][1], n);
        printf("%s: fmi2Instantiate median %.1f us (min %.1f), fmi2Reset median %.1f us (min %.1f), %ld instances\n",
               argv[1 + 4 * k], med[k][0], t[k][0][0], med[k][1], t[k][1][0], n);
    }
    if (n_libs == 2)
        printf("ratio of the medians, second/first: fmi2Instantiate %.3g, fmi2Reset %.3g\n", med[1][0] / med[0][0],
               med[1][1] / med[0][1]);
    for (int k = 0; k < n_libs; k++)
        for (int j = 0; j < 2; j++) free(t[k][j]);
    return 0;
}
