/* C ABI check of the FMI 3.0 functions of the FMU's shared library (build/tests/c_abi.rs).
 *
 * Compile and link time: the official fmi3Functions.h of the installed fmpy declares every
 * function with its official fmi3XxxTYPE; this program takes the address of each of the 75 as a
 * pointer of that type and is linked against the library itself, so a function the library does
 * not export does not link. (That each export has the official type is checked on the Rust side:
 * the const block of src/fmi3/exports.rs assigns each to the bindgen of the same header.)
 *
 * Run time: abi_check3 TT_TOKEN TT_RESOURCES VR_GRASP_POSITION VR_TUMBLE_RATE SERVICER_TOKEN
 *                      VR_GRASP VR_Q [--no-servicer]
 * (TT_RESOURCES a native path with a trailing separator, as FMI 3.0 passes it). Exercises
 * instantiate (eventModeUsed refused, wrong token, Model Exchange refused), initialization,
 * steps and their out-arguments, arrays and nValues, fmi3Boolean as one byte (a byte of 2 is
 * true), FMU states, the functions that do not apply, NULL arguments. Meant to run under
 * valgrind memcheck (with --no-servicer, which skips the servicer's part: valgrind makes its
 * instantiation slow, and the FMI 2.0 check runs it under valgrind already). Prints "N checks, F failed"; exit code 0 if every check passed.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#ifdef ABI_CHECK_MISMATCH
/* Used by the test that proves this check can fail: a declaration of another signature. */
fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t);
#endif

#define ADDRESS(f) (const void *)(f##TYPE *)&f,
static const void *const ALL[] = {
    ADDRESS(fmi3GetVersion) ADDRESS(fmi3SetDebugLogging) ADDRESS(fmi3InstantiateModelExchange)
    ADDRESS(fmi3InstantiateCoSimulation) ADDRESS(fmi3InstantiateScheduledExecution) ADDRESS(fmi3FreeInstance)
    ADDRESS(fmi3EnterInitializationMode) ADDRESS(fmi3ExitInitializationMode) ADDRESS(fmi3EnterEventMode)
    ADDRESS(fmi3Terminate) ADDRESS(fmi3Reset) ADDRESS(fmi3GetFloat32) ADDRESS(fmi3GetFloat64) ADDRESS(fmi3GetInt8)
    ADDRESS(fmi3GetUInt8) ADDRESS(fmi3GetInt16) ADDRESS(fmi3GetUInt16) ADDRESS(fmi3GetInt32) ADDRESS(fmi3GetUInt32)
    ADDRESS(fmi3GetInt64) ADDRESS(fmi3GetUInt64) ADDRESS(fmi3GetBoolean) ADDRESS(fmi3GetString)
    ADDRESS(fmi3GetBinary) ADDRESS(fmi3GetClock) ADDRESS(fmi3SetFloat32) ADDRESS(fmi3SetFloat64)
    ADDRESS(fmi3SetInt8) ADDRESS(fmi3SetUInt8) ADDRESS(fmi3SetInt16) ADDRESS(fmi3SetUInt16) ADDRESS(fmi3SetInt32)
    ADDRESS(fmi3SetUInt32) ADDRESS(fmi3SetInt64) ADDRESS(fmi3SetUInt64) ADDRESS(fmi3SetBoolean)
    ADDRESS(fmi3SetString) ADDRESS(fmi3SetBinary) ADDRESS(fmi3SetClock) ADDRESS(fmi3GetNumberOfVariableDependencies)
    ADDRESS(fmi3GetVariableDependencies) ADDRESS(fmi3GetFMUState) ADDRESS(fmi3SetFMUState)
    ADDRESS(fmi3FreeFMUState) ADDRESS(fmi3SerializedFMUStateSize) ADDRESS(fmi3SerializeFMUState)
    ADDRESS(fmi3DeserializeFMUState) ADDRESS(fmi3GetDirectionalDerivative) ADDRESS(fmi3GetAdjointDerivative)
    ADDRESS(fmi3EnterConfigurationMode) ADDRESS(fmi3ExitConfigurationMode) ADDRESS(fmi3GetIntervalDecimal)
    ADDRESS(fmi3GetIntervalFraction) ADDRESS(fmi3GetShiftDecimal) ADDRESS(fmi3GetShiftFraction)
    ADDRESS(fmi3SetIntervalDecimal) ADDRESS(fmi3SetIntervalFraction) ADDRESS(fmi3SetShiftDecimal)
    ADDRESS(fmi3SetShiftFraction) ADDRESS(fmi3EvaluateDiscreteStates) ADDRESS(fmi3UpdateDiscreteStates)
    ADDRESS(fmi3EnterContinuousTimeMode) ADDRESS(fmi3CompletedIntegratorStep) ADDRESS(fmi3SetTime)
    ADDRESS(fmi3SetContinuousStates) ADDRESS(fmi3GetContinuousStateDerivatives) ADDRESS(fmi3GetEventIndicators)
    ADDRESS(fmi3GetContinuousStates) ADDRESS(fmi3GetNominalsOfContinuousStates)
    ADDRESS(fmi3GetNumberOfEventIndicators) ADDRESS(fmi3GetNumberOfContinuousStates) ADDRESS(fmi3EnterStepMode)
    ADDRESS(fmi3GetOutputDerivatives) ADDRESS(fmi3DoStep) ADDRESS(fmi3ActivateModelPartition)};

static int checks = 0, failed = 0;
#define CHECK(cond)                                                          \
    do {                                                                     \
        checks++;                                                            \
        if (!(cond)) {                                                       \
            failed++;                                                        \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                    \
    } while (0)

/* The last message logged, for the checks that the refusals say why. */
static char last_message[4096];
static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    (void)status;
    (void)category;
    snprintf(last_message, sizeof last_message, "%s", message);
}

static fmi3Instance co_simulation(const char *token, const char *resources, fmi3Boolean event_mode) {
    return fmi3InstantiateCoSimulation("abi3", token, resources, fmi3False, fmi3False, event_mode, fmi3True, NULL, 0,
                                       NULL, log_message, NULL);
}

int main(int argc, char **argv) {
    if (argc != 8 && argc != 9) {
        fprintf(stderr, "usage: abi_check3 TT_TOKEN TT_RESOURCES VR_GRASP_POSITION VR_TUMBLE_RATE "
                        "SERVICER_TOKEN VR_GRASP VR_Q\n");
        return 2;
    }
    const char *token = argv[1], *resources = argv[2], *servicer_token = argv[5];
    fmi3ValueReference vr_position = (fmi3ValueReference)strtoul(argv[3], NULL, 10);
    fmi3ValueReference vr_rate = (fmi3ValueReference)strtoul(argv[4], NULL, 10);
    fmi3ValueReference vr_grasp = (fmi3ValueReference)strtoul(argv[6], NULL, 10);
    fmi3ValueReference vr_q = (fmi3ValueReference)strtoul(argv[7], NULL, 10);
    size_t n_functions = sizeof ALL / sizeof ALL[0];
    for (size_t i = 0; i < n_functions; i++) CHECK(ALL[i] != NULL);
    CHECK(strcmp(fmi3GetVersion(), fmi3Version) == 0);
    CHECK(sizeof(fmi3Boolean) == 1);

    /* instantiation: refused with a reason, then accepted */
    CHECK(co_simulation(token, resources, fmi3True) == NULL);
    CHECK(strstr(last_message, "eventModeUsed") != NULL);
    CHECK(co_simulation("{not-a-token}", resources, fmi3False) == NULL);
    CHECK(strstr(last_message, "unknown instantiationToken") != NULL);
    CHECK(fmi3InstantiateModelExchange("me", token, resources, fmi3False, fmi3False, NULL, log_message) == NULL);
    CHECK(strstr(last_message, "Co-Simulation only") != NULL);
    CHECK(fmi3InstantiateScheduledExecution("se", token, resources, fmi3False, fmi3False, NULL, log_message, NULL,
                                            NULL, NULL) == NULL);
    CHECK(fmi3InstantiateCoSimulation(NULL, token, resources, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                      NULL, log_message, NULL) == NULL);
    fmi3Instance c = co_simulation(token, resources, fmi3False);
    CHECK(c != NULL);
    if (!c) goto done;

    /* NULL instance and unsupported functions */
    fmi3Boolean ehn = fmi3True, term = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    CHECK(fmi3DoStep(NULL, 0.0, 0.01, fmi3False, &ehn, &term, &early, &last) == fmi3Error);
    CHECK(fmi3EnterEventMode(c) == fmi3Error);
    CHECK(strstr(last_message, "no event mode") != NULL);
    CHECK(fmi3Reset(c) == fmi3OK);
    CHECK(fmi3SetTime(c, 1.0) == fmi3Error);
    CHECK(fmi3Reset(c) == fmi3OK);
    fmi3Clock clock = fmi3False;
    CHECK(fmi3GetClock(c, &vr_rate, 1, &clock) == fmi3Error);
    CHECK(fmi3Reset(c) == fmi3OK);
    fmi3Float32 f32 = 0;
    CHECK(fmi3SetFloat32(c, NULL, 0, NULL, 0) == fmi3OK);
    CHECK(fmi3SetFloat32(c, &vr_rate, 1, &f32, 1) == fmi3Error);
    CHECK(strstr(last_message, "no Float32 variable") != NULL);
    CHECK(fmi3Reset(c) == fmi3OK);

    /* initialization and steps */
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 10.0) == fmi3OK);
    fmi3Float64 rate = 0.3;
    CHECK(fmi3SetFloat64(c, &vr_rate, 1, &rate, 1) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    fmi3Float64 position[3] = {NAN, NAN, NAN}, t = 0.0, h = 0.01;
    CHECK(fmi3GetFloat64(c, &vr_position, 1, position, 3) == fmi3OK);
    CHECK(isfinite(position[0]) && isfinite(position[1]) && isfinite(position[2]));
    CHECK(fmi3GetFloat64(c, &vr_position, 1, position, 2) == fmi3Error);
    CHECK(strstr(last_message, "nValues = 2") != NULL);
    CHECK(fmi3Reset(c) == fmi3OK);
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    int steps_ok = 1;
    for (int k = 0; k < 30; k++) {
        ehn = term = early = fmi3True;
        if (fmi3DoStep(c, t, h, fmi3True, &ehn, &term, &early, &last) != fmi3OK || ehn || term || early ||
            last != t + h) {
            steps_ok = 0;
        }
        t += h;
    }
    CHECK(steps_ok);
    CHECK(fmi3DoStep(c, t, h, fmi3False, NULL, &term, &early, &last) == fmi3Error);
    CHECK(strstr(last_message, "eventHandlingNeeded is NULL") != NULL);
    CHECK(fmi3Reset(c) == fmi3OK);
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    t = 0.0;

    /* FMU state: get, step, set, serialize, deserialize */
    fmi3FMUState s = NULL, s2 = NULL;
    CHECK(fmi3GetFMUState(c, &s) == fmi3OK && s != NULL);
    fmi3Float64 before[3], after[3], again[3];
    CHECK(fmi3DoStep(c, t, h, fmi3False, &ehn, &term, &early, &last) == fmi3OK);
    CHECK(fmi3GetFloat64(c, &vr_position, 1, before, 3) == fmi3OK);
    CHECK(fmi3SetFMUState(c, s) == fmi3OK);
    CHECK(fmi3DoStep(c, t, h, fmi3False, &ehn, &term, &early, &last) == fmi3OK);
    CHECK(fmi3GetFloat64(c, &vr_position, 1, after, 3) == fmi3OK);
    CHECK(memcmp(before, after, sizeof before) == 0);
    size_t size = 0;
    CHECK(fmi3SerializedFMUStateSize(c, s, &size) == fmi3OK && size > 0);
    fmi3Byte *bytes = malloc(size);
    CHECK(fmi3SerializeFMUState(c, s, bytes, size) == fmi3OK);
    CHECK(fmi3DeserializeFMUState(c, bytes, size, &s2) == fmi3OK && s2 != NULL);
    CHECK(fmi3SetFMUState(c, s2) == fmi3OK);
    CHECK(fmi3DoStep(c, t, h, fmi3False, &ehn, &term, &early, &last) == fmi3OK);
    CHECK(fmi3GetFloat64(c, &vr_position, 1, again, 3) == fmi3OK);
    CHECK(memcmp(before, again, sizeof before) == 0);
    bytes[size / 2] ^= 0x5a;
    fmi3FMUState s3 = NULL;
    CHECK(fmi3DeserializeFMUState(c, bytes, size, &s3) == fmi3Error && s3 == NULL);
    CHECK(fmi3SetFMUState(c, s2) == fmi3OK);
    free(bytes);
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && s == NULL);
    CHECK(fmi3FreeFMUState(c, &s2) == fmi3OK);
    CHECK(fmi3Terminate(c) == fmi3OK);
    fmi3FreeInstance(c);

    /* the servicer without resources (its built-in URDF): a Boolean input as one byte */
    int servicer = argc == 8;
    fmi3Instance v = servicer ? co_simulation(servicer_token, NULL, fmi3False) : NULL;
    CHECK(v != NULL || !servicer);
    if (v) {
        CHECK(fmi3EnterInitializationMode(v, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
        unsigned char two = 2; /* a C caller may hand any byte in a bool */
        fmi3Boolean flag;
        memcpy(&flag, &two, 1);
        CHECK(fmi3SetBoolean(v, &vr_grasp, 1, &flag, 1) == fmi3OK);
        unsigned char got = 7;
        CHECK(fmi3GetBoolean(v, &vr_grasp, 1, (fmi3Boolean *)&got, 1) == fmi3OK);
        CHECK(got == 1);
        CHECK(fmi3ExitInitializationMode(v) == fmi3OK);
        fmi3Float64 q[7];
        CHECK(fmi3GetFloat64(v, &vr_q, 1, q, 7) == fmi3OK);
        CHECK(isfinite(q[6]));
        CHECK(fmi3DoStep(v, 0.0, 1e-3, fmi3False, &ehn, &term, &early, &last) == fmi3OK && last == 1e-3);
        fmi3FreeInstance(v);
    }
    fmi3FreeInstance(NULL);

done:
    printf("%zu FMI 3.0 functions linked, %d checks, %d failed\n", n_functions, checks, failed);
    return failed == 0 ? 0 : 1;
}
