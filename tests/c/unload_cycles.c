/* Load and unload cycles of the FMU's shared library (build/tests/unload_cycles.rs).
 *
 *   unload_cycles LIB.so CYCLES GUID RESOURCE_URI [GUID RESOURCE_URI ...]
 *
 * Each cycle dlopens the library, instantiates one instance of one of the models given (by
 * GUID, in turn: cycle k the model k mod their number), resets and frees it, and dlcloses the
 * library; then dlopen(RTLD_NOLOAD) must return NULL: the
 * library was unmapped, which it is not if anything still holds it (a thread-local destructor,
 * a leaked reference). The resident set size is read after cycle 10 and after the last one, and
 * printed as "rss after 10 cycles: A kB, after N: B kB, growth: C kB": what the library leaves
 * behind at unload (memory it allocated and did not free) grows it. Exit code 0 if every call
 * succeeded and every dlclose unmapped the library. Meant to also run under valgrind memcheck
 * (fewer cycles).
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2/fmi2Functions.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    (void)name;
    (void)category;
    if (status >= fmi2Warning) fprintf(stderr, "%s\n", message);
}

/* VmRSS of this process in kB, or -1. */
static long rss_kb(void) {
    FILE *f = fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long kb = -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmRSS:", 6) == 0) kb = atol(line + 6);
    fclose(f);
    return kb;
}

int main(int argc, char **argv) {
    if (argc < 5 || argc % 2 == 0) {
        fprintf(stderr, "usage: unload_cycles LIB.so CYCLES GUID RESOURCE_URI [GUID RESOURCE_URI ...]\n");
        return 2;
    }
    const char *path = argv[1];
    long cycles = atol(argv[2]);
    int n_models = (argc - 3) / 2;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    long rss10 = -1, rss_end = -1;
    for (long k = 1; k <= cycles; k++) {
        void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            fprintf(stderr, "cycle %ld: %s\n", k, dlerror());
            return 1;
        }
        fmi2InstantiateTYPE *Instantiate = (fmi2InstantiateTYPE *)dlsym(lib, "fmi2Instantiate");
        fmi2ResetTYPE *Reset = (fmi2ResetTYPE *)dlsym(lib, "fmi2Reset");
        fmi2FreeInstanceTYPE *FreeInstance = (fmi2FreeInstanceTYPE *)dlsym(lib, "fmi2FreeInstance");
        if (!Instantiate || !Reset || !FreeInstance) {
            fprintf(stderr, "cycle %ld: missing FMI 2.0 export\n", k);
            return 1;
        }
        {
            int m = (int)(k % n_models);
            const char *guid = argv[3 + 2 * m], *uri = argv[4 + 2 * m];
            fmi2Component c = Instantiate("cycle", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
            if (!c) {
                fprintf(stderr, "cycle %ld: fmi2Instantiate of %s failed\n", k, guid);
                return 1;
            }
            if (Reset(c) != fmi2OK) {
                fprintf(stderr, "cycle %ld: fmi2Reset of %s failed\n", k, guid);
                return 1;
            }
            FreeInstance(c);
        }
        if (dlclose(lib) != 0) {
            fprintf(stderr, "cycle %ld: dlclose: %s\n", k, dlerror());
            return 1;
        }
        void *still = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
        if (still) {
            fprintf(stderr, "cycle %ld: the library is still mapped after dlclose\n", k);
            dlclose(still);
            return 1;
        }
        if (k == 10) rss10 = rss_kb();
        if (k == cycles) rss_end = rss_kb();
    }
    printf("%ld cycles over %d models, the library unmapped after each dlclose\n", cycles, n_models);
    if (cycles >= 10)
        printf("rss after 10 cycles: %ld kB, after %ld: %ld kB, growth: %ld kB\n", rss10, cycles, rss_end,
               rss_end - rss10);
    return 0;
}
