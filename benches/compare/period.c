/* The control period of a servicer FMU, timed from C (benches/sizes.py): one fmi2DoStep of 1 ms
 * (controller + plant + the boundary's checks), no importer in between.
 *
 *   period LIB.so GUID RESOURCE_URI STEPS ROUNDS [VR:KIND:VALUE ...]
 *
 * KIND is r (Real), i (Integer) or b (Boolean); the values are set before initialization. Each
 * round instantiates, initializes, runs STEPS steps of 1 ms and frees; the time of every block of
 * 1000 steps is taken and the fastest block of all rounds is printed as µs per step (the least
 * disturbed, as the kernel benchmarks report). Exit code 1 if a call fails.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "driver.h"

#define LOAD(name) fmi2##name##TYPE *name = (fmi2##name##TYPE *)dlsym(lib, "fmi2" #name)

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: period LIB.so GUID RESOURCE_URI STEPS ROUNDS [VR:KIND:VALUE ...]\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    LOAD(Instantiate);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(DoStep);
    LOAD(SetReal);
    LOAD(SetInteger);
    LOAD(SetBoolean);
    LOAD(FreeInstance);
    if (!Instantiate || !SetupExperiment || !EnterInitializationMode || !ExitInitializationMode || !DoStep ||
        !SetReal || !SetInteger || !SetBoolean || !FreeInstance) {
        fprintf(stderr, "missing FMI 2.0 export\n");
        return 1;
    }
    long steps = atol(argv[4]), rounds = atol(argv[5]);
    const double h = 1e-3;
    double best = 1e30;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    for (long r = 0; r < rounds; r++) {
        fmi2Component c = Instantiate("period", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, fmi2False);
        if (!c) return 1;
        for (int a = 6; a < argc; a++) {
            unsigned vr;
            char kind;
            double v;
            if (sscanf(argv[a], "%u:%c:%lf", &vr, &kind, &v) != 3) return 2;
            fmi2ValueReference ref = vr;
            fmi2Status s;
            if (kind == 'r') {
                fmi2Real x = v;
                s = SetReal(c, &ref, 1, &x);
            } else if (kind == 'i') {
                fmi2Integer x = (fmi2Integer)v;
                s = SetInteger(c, &ref, 1, &x);
            } else {
                fmi2Boolean x = v != 0.0;
                s = SetBoolean(c, &ref, 1, &x);
            }
            if (s != fmi2OK) return 1;
        }
        if (SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK || EnterInitializationMode(c) != fmi2OK ||
            ExitInitializationMode(c) != fmi2OK)
            return 1;
        double t0 = now();
        for (long k = 0; k < steps; k++) {
            if (DoStep(c, k * h, h, fmi2True) != fmi2OK) return 1;
            if ((k + 1) % 1000 == 0) {
                double t1 = now();
                if (t1 - t0 < best) best = t1 - t0;
                t0 = t1;
            }
        }
        FreeInstance(c);
    }
    printf("%.4f\n", best / 1000 * 1e6);
    dlclose(lib);
    return 0;
}
