/* C ABI check of the FMU's shared library.
 *
 * Compile time: the official FMI 2.0 headers and the cbindgen header of our exports are
 * included together (a redeclaration with another signature is an error), and every export is
 * checked against the official fmi2XxxTYPE (compile with -Werror).
 *
 * Run time: abi_check LIB.so GUID RESOURCE_URI VR_POSITION1 VR_FIXED_PARAM
 *                    [GUID2 RESOURCE_URI2 VR_OUTPUT2 N_OUTPUT2 VR_FIXED_PARAM2]
 * dlopens the packaged library, exercises the functions (wrong GUID, a 10 s simulation,
 * FMU state get/set/serialize/deserialize, illegal calls, reset), then for each model given
 * (the second one is another model of the same library, e.g. FreeFloatingServicer with its URDF)
 * runs lifecycle loops: instantiate → initialize → steps → reset → steps → free, repeated,
 * leaving FMU states to fmi2FreeInstance, freeing from every state (stepComplete, terminated,
 * error), and several instances alive at once, interleaved and freed out of order; frees
 * everything and dlcloses. Meant to run under valgrind memcheck. Exit code 0 if every check
 * passed.
 *
 * Platform trace (docs/platforms.md): abi_check --trace LIB PLAN [STATE_IN]
 * runs every model of PLAN (written by build/tests/platforms.rs) through instantiate →
 * initialize → steps with inputs → get/set FMU state → serialize / deserialize → reset → free,
 * and prints every status and every output as the hex of its bits, so that the traces of the
 * linux64, win64 (Wine) and linux-aarch64 (QEMU) builds of this same file can be compared byte
 * for byte. With STATE_IN (the serialized states another platform printed) it also restores
 * those and continues from them. The same source compiles with gcc, x86_64-w64-mingw32-gcc and
 * aarch64-linux-gnu-gcc (LoadLibrary/GetProcAddress on Windows).
 */
#ifdef _WIN32
#include <windows.h>
typedef HMODULE LibHandle;
#define LIB_OPEN(path) LoadLibraryA(path)
#define LIB_SYM(lib, name) ((void *)GetProcAddress((lib), (name)))
#define LIB_CLOSE(lib) FreeLibrary(lib)
#define LIB_ERROR() "LoadLibrary failed"
#else
#include <dlfcn.h>
typedef void *LibHandle;
#define LIB_OPEN(path) dlopen((path), RTLD_NOW | RTLD_LOCAL)
#define LIB_SYM(lib, name) dlsym((lib), (name))
#define LIB_CLOSE(lib) dlclose(lib)
#define LIB_ERROR() dlerror()
#endif
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fmi2_exports.h"

#ifdef ABI_CHECK_MISMATCH
/* Used by the test that proves this check can fail: a declaration of another signature. */
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t);
#endif

#define SAME_TYPE(f) \
    _Static_assert(__builtin_types_compatible_p(__typeof__(&f), f##TYPE *), #f " does not have the type " #f "TYPE");

SAME_TYPE(fmi2GetTypesPlatform)
SAME_TYPE(fmi2GetVersion)
SAME_TYPE(fmi2SetDebugLogging)
SAME_TYPE(fmi2Instantiate)
SAME_TYPE(fmi2FreeInstance)
SAME_TYPE(fmi2SetupExperiment)
SAME_TYPE(fmi2EnterInitializationMode)
SAME_TYPE(fmi2ExitInitializationMode)
SAME_TYPE(fmi2Terminate)
SAME_TYPE(fmi2Reset)
SAME_TYPE(fmi2GetReal)
SAME_TYPE(fmi2GetInteger)
SAME_TYPE(fmi2GetBoolean)
SAME_TYPE(fmi2GetString)
SAME_TYPE(fmi2SetReal)
SAME_TYPE(fmi2SetInteger)
SAME_TYPE(fmi2SetBoolean)
SAME_TYPE(fmi2SetString)
SAME_TYPE(fmi2GetFMUstate)
SAME_TYPE(fmi2SetFMUstate)
SAME_TYPE(fmi2FreeFMUstate)
SAME_TYPE(fmi2SerializedFMUstateSize)
SAME_TYPE(fmi2SerializeFMUstate)
SAME_TYPE(fmi2DeSerializeFMUstate)
SAME_TYPE(fmi2GetDirectionalDerivative)
SAME_TYPE(fmi2SetRealInputDerivatives)
SAME_TYPE(fmi2GetRealOutputDerivatives)
SAME_TYPE(fmi2DoStep)
SAME_TYPE(fmi2CancelStep)
SAME_TYPE(fmi2GetStatus)
SAME_TYPE(fmi2GetRealStatus)
SAME_TYPE(fmi2GetIntegerStatus)
SAME_TYPE(fmi2GetBooleanStatus)
SAME_TYPE(fmi2GetStringStatus)

/* Function pointers loaded with dlsym, typed by the official header. */
typedef struct {
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *GetRealOutputDerivatives;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetIntegerStatusTYPE *GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetStringStatusTYPE *GetStringStatus;
} Api;

static int failures = 0, checks = 0, errors_logged = 0, warnings_logged = 0, quiet_logger = 0;

#define CHECK(cond, ...)                                   \
    do {                                                   \
        checks++;                                          \
        if (!(cond)) {                                     \
            failures++;                                    \
            fprintf(stderr, "FAILED %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                  \
            fprintf(stderr, "\n");                         \
        }                                                  \
    } while (0)

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    va_list ap;
    va_start(ap, message);
    char buf[2048];
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (status >= fmi2Error) errors_logged++;
    if (status == fmi2Warning) warnings_logged++;
    if (quiet_logger && status < fmi2Warning) return;
    fprintf(stderr, "  [%s %s %d] %s\n", name ? name : "?", category ? category : "?", (int)status, buf);
}

static void *load(LibHandle lib, const char *name) {
    void *p = LIB_SYM(lib, name);
    CHECK(p != NULL, "dlsym(%s) failed", name);
    return p;
}

#define LOAD(f) api.f = (fmi2##f##TYPE *)load(lib, "fmi2" #f)

/* One model of the library for the lifecycle loops: what to instantiate, which outputs to read,
 * and a fixed parameter to give each instance its own value. */
typedef struct {
    const char *guid, *resources;
    fmi2ValueReference out[16];
    size_t n_out;
    fmi2ValueReference param;
} Model;

/* Initialize `c` with `param` = value, run `steps` steps of h, read the outputs into `out`. */
static int init_and_run(const Api *api, const Model *m, fmi2Component c, double value, int steps, double h,
                        fmi2Real *out) {
    int ok = api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK;
    ok = ok && api->EnterInitializationMode(c) == fmi2OK;
    ok = ok && api->SetReal(c, &m->param, 1, &value) == fmi2OK;
    ok = ok && api->ExitInitializationMode(c) == fmi2OK;
    double t = 0.0;
    for (int k = 0; ok && k < steps; k++) {
        ok = api->DoStep(c, t, h, fmi2True) == fmi2OK;
        t += h;
    }
    ok = ok && api->GetReal(c, m->out, m->n_out, out) == fmi2OK;
    for (size_t i = 0; ok && i < m->n_out; i++) ok = isfinite(out[i]);
    return ok;
}

/* The reference: a fresh instance alone, freed at once. */
static int solo(const Api *api, const Model *m, fmi2CallbackFunctions *cb, double value, int steps, double h,
                fmi2Real *out) {
    fmi2Component c = api->Instantiate("solo", fmi2CoSimulation, m->guid, m->resources, cb, fmi2False, fmi2False);
    if (!c) return 0;
    int ok = init_and_run(api, m, c, value, steps, h, out);
    api->FreeInstance(c);
    return ok;
}

/* Instantiate → init → steps → reset → init → steps → free, `rounds` times, every round
 * reproducing the solo run bit for bit, ending in a different state each round; then
 * `alive` instances at once, interleaved, freed out of order. */
static void lifecycle_loops(const Api *api, const Model *m, fmi2CallbackFunctions *cb, int rounds, int steps,
                            double h) {
    fmi2Real want[16], got[16];
    CHECK(m->n_out <= 16, "too many outputs");
    CHECK(solo(api, m, cb, 0.25, steps, h, want), "%s: solo run", m->guid);
    for (int r = 0; r < rounds; r++) {
        fmi2Component c = api->Instantiate("loop", fmi2CoSimulation, m->guid, m->resources, cb, fmi2False, fmi2False);
        CHECK(c != NULL, "%s: instantiate round %d", m->guid, r);
        if (!c) return;
        CHECK(init_and_run(api, m, c, 0.25, steps, h, got) && memcmp(got, want, m->n_out * sizeof *got) == 0,
              "%s: round %d, first run", m->guid, r);
        fmi2FMUstate s = NULL;
        CHECK(api->GetFMUstate(c, &s) == fmi2OK && s != NULL, "GetFMUstate");
        CHECK(api->Reset(c) == fmi2OK, "Reset round %d", r);
        CHECK(init_and_run(api, m, c, 0.25, steps, h, got) && memcmp(got, want, m->n_out * sizeof *got) == 0,
              "%s: round %d, after fmi2Reset the run is the same bit for bit", m->guid, r);
        CHECK(api->SetFMUstate(c, s) == fmi2OK, "SetFMUstate round %d", r);
        CHECK(api->GetReal(c, m->out, m->n_out, got) == fmi2OK && memcmp(got, want, m->n_out * sizeof *got) == 0,
              "%s: round %d, the state saved before the reset", m->guid, r);
        switch (r % 4) {
            case 0: /* free the state, then the instance from stepComplete */
                CHECK(api->FreeFMUstate(c, &s) == fmi2OK && s == NULL, "FreeFMUstate");
                break;
            case 1: /* leave the state to fmi2FreeInstance, free from terminated */
                CHECK(api->Terminate(c) == fmi2OK, "Terminate");
                break;
            case 2: /* free from the error state */
                CHECK(api->DoStep(c, 1e9, h, fmi2True) == fmi2Error, "a wrong communication point is an error");
                break;
            default: /* reset once more and free from instantiated, with the state still alive */
                CHECK(api->Reset(c) == fmi2OK, "Reset");
                break;
        }
        api->FreeInstance(c);
    }

    /* several instances alive at once, each with its own parameter, interleaved */
    enum { ALIVE = 4 };
    fmi2Component cs[ALIVE];
    fmi2Real solo_out[ALIVE][16], out[16];
    double values[ALIVE] = {0.0, 0.1, 0.2, 0.3};
    char name[32];
    for (int i = 0; i < ALIVE; i++) {
        CHECK(solo(api, m, cb, values[i], steps, h, solo_out[i]), "solo %d", i);
        snprintf(name, sizeof name, "alive %d", i);
        cs[i] = api->Instantiate(name, fmi2CoSimulation, m->guid, m->resources, cb, fmi2False, fmi2False);
        CHECK(cs[i] != NULL, "instantiate %d", i);
        if (!cs[i]) return;
    }
    for (int i = 0; i < ALIVE; i++) {
        CHECK(api->SetupExperiment(cs[i], fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup %d", i);
        CHECK(api->EnterInitializationMode(cs[i]) == fmi2OK, "enter %d", i);
        CHECK(api->SetReal(cs[i], &m->param, 1, &values[i]) == fmi2OK, "set %d", i);
        CHECK(api->ExitInitializationMode(cs[i]) == fmi2OK, "exit %d", i);
    }
    double t = 0.0;
    for (int k = 0; k < steps; k++) {
        for (int i = 0; i < ALIVE; i++) CHECK(api->DoStep(cs[i], t, h, fmi2True) == fmi2OK, "step %d of %d", k, i);
        t += h;
    }
    CHECK(memcmp(solo_out[0], solo_out[1], m->n_out * sizeof(fmi2Real)) != 0, "%s: the parameter matters", m->guid);
    int order[ALIVE] = {2, 0, 3, 1};
    for (int j = 0; j < ALIVE; j++) {
        int i = order[j];
        CHECK(api->GetReal(cs[i], m->out, m->n_out, out) == fmi2OK &&
                  memcmp(out, solo_out[i], m->n_out * sizeof(fmi2Real)) == 0,
              "%s: instance %d alive beside others equals its solo run", m->guid, i);
        fmi2FMUstate s = NULL;
        CHECK(api->GetFMUstate(cs[i], &s) == fmi2OK, "GetFMUstate %d (left to FreeInstance)", i);
        api->FreeInstance(cs[i]);
    }
}

static void load_api(LibHandle lib, Api *out) {
    Api api;
    LOAD(GetTypesPlatform); LOAD(GetVersion); LOAD(SetDebugLogging); LOAD(Instantiate); LOAD(FreeInstance);
    LOAD(SetupExperiment); LOAD(EnterInitializationMode); LOAD(ExitInitializationMode); LOAD(Terminate);
    LOAD(Reset); LOAD(GetReal); LOAD(GetInteger); LOAD(GetBoolean); LOAD(GetString); LOAD(SetReal);
    LOAD(SetInteger); LOAD(SetBoolean); LOAD(SetString); LOAD(GetFMUstate); LOAD(SetFMUstate);
    LOAD(FreeFMUstate); LOAD(SerializedFMUstateSize); LOAD(SerializeFMUstate); LOAD(DeSerializeFMUstate);
    LOAD(GetDirectionalDerivative); LOAD(SetRealInputDerivatives); LOAD(GetRealOutputDerivatives);
    LOAD(DoStep); LOAD(CancelStep); LOAD(GetStatus); LOAD(GetRealStatus); LOAD(GetIntegerStatus);
    LOAD(GetBooleanStatus); LOAD(GetStringStatus);
    *out = api;
}

#include "platform_trace.h"

int main(int argc, char **argv) {
    if (argc >= 4 && strcmp(argv[1], "--trace") == 0) return platform_trace(argc - 2, argv + 2);
    if (argc != 6 && argc != 11) {
        fprintf(stderr,
                "usage: %s LIB.so GUID RESOURCE_URI VR_POSITION1 VR_FIXED_PARAM "
                "[GUID2 RESOURCE_URI2 VR_OUTPUT2 N_OUTPUT2 VR_FIXED_PARAM2]\n",
                argv[0]);
        return 2;
    }
    const char *guid = argv[2], *resources = argv[3];
    fmi2ValueReference vr_pos = (fmi2ValueReference)strtoul(argv[4], NULL, 10);
    fmi2ValueReference vr_fixed = (fmi2ValueReference)strtoul(argv[5], NULL, 10);

    LibHandle lib = LIB_OPEN(argv[1]);
    if (!lib) {
        fprintf(stderr, "dlopen(%s): %s\n", argv[1], LIB_ERROR());
        return 1;
    }
    Api api;
    load_api(lib, &api);
    if (failures) return 1;

    CHECK(strcmp(api.GetVersion(), fmi2Version) == 0, "version %s", api.GetVersion());
    CHECK(strcmp(api.GetTypesPlatform(), fmi2TypesPlatform) == 0, "types platform %s", api.GetTypesPlatform());

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};

    /* wrong GUID → NULL with a message */
    int before = errors_logged;
    fmi2Component bad = api.Instantiate("bad", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", resources, &cb,
                                        fmi2False, fmi2False);
    CHECK(bad == NULL, "wrong GUID must give NULL");
    CHECK(errors_logged == before + 1, "wrong GUID must log one error");
    CHECK(api.Instantiate("me", fmi2ModelExchange, guid, resources, &cb, fmi2False, fmi2False) == NULL,
          "Model Exchange must be refused");
    CHECK(api.Instantiate("nocb", fmi2CoSimulation, guid, resources, NULL, fmi2False, fmi2False) == NULL,
          "NULL callbacks must be refused");

    fmi2Component c = api.Instantiate("abi", fmi2CoSimulation, guid, resources, &cb, fmi2False, fmi2True);
    CHECK(c != NULL, "instantiate");
    if (!c) return 1;
    fmi2String cats[] = {"logEvents", "logWarnings", "logErrors"};
    CHECK(api.SetDebugLogging(c, fmi2True, 3, cats) == fmi2OK, "SetDebugLogging");
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0) == fmi2OK, "SetupExperiment");
    CHECK(api.EnterInitializationMode(c) == fmi2OK, "EnterInitializationMode");
    CHECK(api.ExitInitializationMode(c) == fmi2OK, "ExitInitializationMode");

    fmi2ValueReference vrs[3] = {vr_pos, vr_pos + 1, vr_pos + 2};
    fmi2Real pos[3], first[3] = {0}, saved_next[3] = {0};
    fmi2FMUstate state = NULL;
    double t = 0.0, h = 0.01, t_saved = 0.0;
    for (int k = 0; k < 1000; k++) {
        if (k == 500) {
            CHECK(api.GetFMUstate(c, &state) == fmi2OK && state != NULL, "GetFMUstate");
            t_saved = t;
        }
        CHECK(api.DoStep(c, t, h, fmi2True) == fmi2OK, "DoStep %d", k);
        t += h;
        CHECK(api.GetReal(c, vrs, 3, pos) == fmi2OK, "GetReal");
        CHECK(isfinite(pos[0]) && isfinite(pos[1]) && isfinite(pos[2]), "finite outputs");
        if (k == 0) memcpy(first, pos, sizeof pos);
        if (k == 500) memcpy(saved_next, pos, sizeof pos);
    }
    CHECK(first[0] != pos[0] || first[1] != pos[1] || first[2] != pos[2], "the target moved");

    /* serialize → deserialize → set → the next step gives the same bits */
    size_t size = 0;
    CHECK(api.SerializedFMUstateSize(c, state, &size) == fmi2OK && size > 0, "SerializedFMUstateSize");
    fmi2Byte *bytes = malloc(size);
    CHECK(api.SerializeFMUstate(c, state, bytes, size) == fmi2OK, "SerializeFMUstate");
    fmi2FMUstate copy = NULL;
    CHECK(api.DeSerializeFMUstate(c, bytes, size, &copy) == fmi2OK && copy != NULL, "DeSerializeFMUstate");
    CHECK(api.SetFMUstate(c, copy) == fmi2OK, "SetFMUstate");
    CHECK(api.DoStep(c, t_saved, h, fmi2True) == fmi2OK, "DoStep after SetFMUstate");
    CHECK(api.GetReal(c, vrs, 3, pos) == fmi2OK && memcmp(pos, saved_next, sizeof pos) == 0,
          "restored state continues bit for bit");
    /* a corrupted buffer is rejected */
    bytes[size / 2] ^= 0x5a;
    fmi2FMUstate broken = NULL;
    CHECK(api.DeSerializeFMUstate(c, bytes, size, &broken) == fmi2Error && broken == NULL, "corrupted state rejected");
    CHECK(api.SetFMUstate(c, state) == fmi2OK, "SetFMUstate recovers from the error");
    free(bytes);
    CHECK(api.FreeFMUstate(c, &copy) == fmi2OK && copy == NULL, "FreeFMUstate");
    /* `state` is deliberately not freed: fmi2FreeInstance must free it (valgrind checks) */

    /* illegal calls: errors, never crashes */
    CHECK(api.GetReal(c, NULL, 1, pos) == fmi2Error, "NULL vr");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.DoStep(c, 0.0, h, fmi2True) == fmi2Error, "DoStep before initialization");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK, "init again");
    fmi2Real nan_value = NAN;
    CHECK(api.SetReal(c, &vr_fixed, 1, &nan_value) == fmi2Error, "NaN / fixed parameter after init");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.SetReal(c, &vr_fixed, 1, &nan_value) == fmi2Error, "NaN rejected");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    fmi2ValueReference nowhere = 1000000;
    CHECK(api.EnterInitializationMode(c) == fmi2OK, "EnterInitializationMode");
    CHECK(api.GetReal(c, &nowhere, 1, pos) == fmi2Error, "bad value reference");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK, "init again");
    CHECK(api.DoStep(c, 0.0, -1.0, fmi2True) == fmi2Error, "negative step");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK, "init again");
    CHECK(api.GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, NULL) == fmi2Error, "no directional derivatives");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK, "init again");
    CHECK(api.CancelStep(c) == fmi2Error, "CancelStep without an asynchronous step");
    CHECK(api.Reset(c) == fmi2OK, "Reset");
    CHECK(api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK, "init again");
    CHECK(api.DoStep(c, 0.0, 0.5, fmi2False) == fmi2OK, "DoStep");
    fmi2Real last = -1.0;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &last) == fmi2OK && last == 0.5, "last successful time %g", last);
    fmi2Boolean terminated = 1;
    CHECK(api.GetBooleanStatus(c, fmi2Terminated, &terminated) == fmi2OK && terminated == fmi2False, "terminated status");
    fmi2Status st;
    CHECK(api.GetStatus(c, fmi2DoStepStatus, &st) == fmi2Discard, "DoStepStatus unavailable (never pending)");
    CHECK(api.Terminate(c) == fmi2OK, "Terminate");
    api.FreeInstance(c);
    api.FreeInstance(NULL); /* allowed, ignored */

    /* two instances at once */
    fmi2Component a = api.Instantiate("a", fmi2CoSimulation, guid, resources, &cb, fmi2False, fmi2False);
    fmi2Component b = api.Instantiate("b", fmi2CoSimulation, guid, resources, &cb, fmi2False, fmi2False);
    CHECK(a && b && a != b, "two instances");
    CHECK(api.EnterInitializationMode(a) == fmi2OK && api.ExitInitializationMode(a) == fmi2OK, "a init");
    CHECK(api.EnterInitializationMode(b) == fmi2OK && api.ExitInitializationMode(b) == fmi2OK, "b init");
    CHECK(api.DoStep(a, 0.0, 1.0, fmi2True) == fmi2OK, "a step");
    fmi2Real pa[3], pb[3];
    CHECK(api.GetReal(a, vrs, 3, pa) == fmi2OK && api.GetReal(b, vrs, 3, pb) == fmi2OK, "get a, b");
    CHECK(memcmp(pa, pb, sizeof pa) != 0, "b is not moved by a's step");
    api.FreeInstance(a);
    api.FreeInstance(b);

    /* lifecycle loops: this model, then the second one if given */
    Model tumbling = {guid, resources, {vr_pos, vr_pos + 1, vr_pos + 2}, 3, vr_fixed};
    lifecycle_loops(&api, &tumbling, &cb, 8, 100, 0.01);
    if (argc == 11) {
        Model second = {argv[6], argv[7], {0}, 0, (fmi2ValueReference)strtoul(argv[10], NULL, 10)};
        second.n_out = (size_t)strtoul(argv[9], NULL, 10);
        fmi2ValueReference vr0 = (fmi2ValueReference)strtoul(argv[8], NULL, 10);
        for (size_t i = 0; i < second.n_out && i < 16; i++) second.out[i] = vr0 + (fmi2ValueReference)i;
        lifecycle_loops(&api, &second, &cb, 4, 20, 1e-3);
    }
    printf("abi_check: lifecycle loops on %d models\n", argc == 11 ? 2 : 1);

    LIB_CLOSE(lib);
    printf("abi_check: %d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
