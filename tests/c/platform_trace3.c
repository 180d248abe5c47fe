/* The FMI 3.0 platform trace (build/tests/platforms/fmi3.rs, docs/platforms.md): the scenario of
 * abi_check --trace (tests/c/platform_trace.h) through the fmi3* API of the same library, taken
 * from the FMI 3.0 FMU's platform folder (binaries/x86_64-linux, x86_64-windows, aarch64-linux).
 *
 *   platform_trace3 LIB PLAN [STATE_IN]
 *
 * PLAN (whitespace-separated tokens, written by build/tests/platforms/fmi3.rs):
 *   model NAME TOKEN STEPS H              H as the hex of the bits of the double
 *   resources PATH                        the rest of the line: a native path with a trailing
 *                                         separator (it may hold spaces), as FMI 3.0 passes it
 *   outr NVR NVAL VR... / outi ... / outb ...   Float64, Int64, Boolean outputs (arrays count
 *                                         NVAL values in all)
 *   inr NVR NVAL VR...                    Float64 inputs
 *   phases P   then P rows of NVAL input values (hex bits), row p set before the steps
 *              [p*STEPS/P, (p+1)*STEPS/P)
 *   end
 * STATE_IN: lines "state NAME SIZE HEX" (what another platform's trace printed).
 *
 * Prints the lines of the FMI 2.0 trace in the same form (outputs as hex bits; Int64 and
 * Boolean values as doubles), so that the rows compare with the FMI 2.0 trace as well. The same
 * source compiles with gcc, x86_64-w64-mingw32-gcc and aarch64-linux-gnu-gcc, against fmpy's
 * official fmi3Functions.h. Exit code 0 when every call that must succeed did and every replay
 * (after fmi3SetFMUState, after deserialization, from STATE_IN, after fmi3Reset) was bit for bit.
 */
#ifdef _WIN32
#include <windows.h>
typedef HMODULE LibHandle;
#define LIB_OPEN(path) LoadLibraryA(path)
#define LIB_SYM(lib, name) ((void *)GetProcAddress((lib), (name)))
#define LIB_CLOSE(lib) FreeLibrary(lib)
#else
#include <dlfcn.h>
typedef void *LibHandle;
#define LIB_OPEN(path) dlopen((path), RTLD_NOW | RTLD_LOCAL)
#define LIB_SYM(lib, name) dlsym((lib), (name))
#define LIB_CLOSE(lib) dlclose(lib)
#endif
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

static int failures = 0, checks = 0, warnings_logged = 0;
#define CHECK(cond, ...)              \
    do {                              \
        checks++;                     \
        if (!(cond)) {                \
            failures++;               \
            fprintf(stderr, "FAILED: "); \
            fprintf(stderr, __VA_ARGS__); \
            fprintf(stderr, "\n");    \
        }                             \
    } while (0)

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    if (status == fmi3Warning) warnings_logged++;
    if (status >= fmi3Warning) fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

#define API(f) f##TYPE *f
typedef struct {
    API(fmi3GetVersion); API(fmi3InstantiateCoSimulation); API(fmi3FreeInstance);
    API(fmi3EnterInitializationMode); API(fmi3ExitInitializationMode); API(fmi3Terminate); API(fmi3Reset);
    API(fmi3GetFloat64); API(fmi3GetInt64); API(fmi3GetBoolean); API(fmi3SetFloat64); API(fmi3DoStep);
    API(fmi3GetFMUState); API(fmi3SetFMUState); API(fmi3FreeFMUState); API(fmi3SerializedFMUStateSize);
    API(fmi3SerializeFMUState); API(fmi3DeserializeFMUState);
} Api;
#define LOAD(f)                                                         \
    do {                                                                \
        api->f = (f##TYPE *)(uintptr_t)LIB_SYM(lib, #f);                \
        CHECK(api->f != NULL, "no export %s", #f);                      \
    } while (0)

static void load_api(LibHandle lib, Api *api) {
    LOAD(fmi3GetVersion); LOAD(fmi3InstantiateCoSimulation); LOAD(fmi3FreeInstance);
    LOAD(fmi3EnterInitializationMode); LOAD(fmi3ExitInitializationMode); LOAD(fmi3Terminate); LOAD(fmi3Reset);
    LOAD(fmi3GetFloat64); LOAD(fmi3GetInt64); LOAD(fmi3GetBoolean); LOAD(fmi3SetFloat64); LOAD(fmi3DoStep);
    LOAD(fmi3GetFMUState); LOAD(fmi3SetFMUState); LOAD(fmi3FreeFMUState); LOAD(fmi3SerializedFMUStateSize);
    LOAD(fmi3SerializeFMUState); LOAD(fmi3DeserializeFMUState);
}

#define MAX_VR 256
#define MAX_VAL 512
#define MAX_PHASES 8

typedef struct {
    fmi3ValueReference vr[MAX_VR];
    size_t n_vr, n_val;
} Vrs;

typedef struct {
    char name[128], token[128], resources[4096];
    unsigned steps;
    double h;
    Vrs outr, outi, outb, inr;
    size_t n_phases;
    double u[MAX_PHASES][MAX_VAL];
} Plan;

static double bits_to_double(unsigned long long u) {
    double d;
    uint64_t b = (uint64_t)u;
    memcpy(&d, &b, sizeof d);
    return d;
}

static unsigned long long double_bits(double d) {
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return (unsigned long long)b;
}

static int token(FILE *f, char *buf, size_t size) {
    char fmt[16];
    snprintf(fmt, sizeof fmt, "%%%zus", size - 1);
    return fscanf(f, fmt, buf) == 1;
}

static int read_vrs(FILE *f, const char *what, Vrs *v) {
    char tok[64];
    if (!token(f, tok, sizeof tok) || strcmp(tok, what) != 0) return 0;
    if (fscanf(f, "%zu %zu", &v->n_vr, &v->n_val) != 2 || v->n_vr > MAX_VR || v->n_val > MAX_VAL) return 0;
    for (size_t i = 0; i < v->n_vr; i++) {
        unsigned long x;
        if (fscanf(f, "%lu", &x) != 1) return 0;
        v->vr[i] = (fmi3ValueReference)x;
    }
    return 1;
}

static int read_hex_double(FILE *f, double *d) {
    char tok[32];
    if (!token(f, tok, sizeof tok)) return 0;
    *d = bits_to_double(strtoull(tok, NULL, 16));
    return 1;
}

/* 1: a model read, 0: "end", -1: a malformed plan */
static int read_plan(FILE *f, Plan *p) {
    char tok[64];
    memset(p, 0, sizeof *p);
    if (!token(f, tok, sizeof tok)) return -1;
    if (strcmp(tok, "end") == 0) return 0;
    if (strcmp(tok, "model") != 0 || !token(f, p->name, sizeof p->name) || !token(f, p->token, sizeof p->token) ||
        fscanf(f, "%u", &p->steps) != 1 || !read_hex_double(f, &p->h))
        return -1;
    if (!token(f, tok, sizeof tok) || strcmp(tok, "resources") != 0 || fgetc(f) != ' ' ||
        !fgets(p->resources, sizeof p->resources, f))
        return -1;
    p->resources[strcspn(p->resources, "\r\n")] = '\0';
    if (!read_vrs(f, "outr", &p->outr) || !read_vrs(f, "outi", &p->outi) || !read_vrs(f, "outb", &p->outb) ||
        !read_vrs(f, "inr", &p->inr))
        return -1;
    if (!token(f, tok, sizeof tok) || strcmp(tok, "phases") != 0 || fscanf(f, "%zu", &p->n_phases) != 1 ||
        p->n_phases < 1 || p->n_phases > MAX_PHASES)
        return -1;
    for (size_t r = 0; r < p->n_phases; r++)
        for (size_t i = 0; i < p->inr.n_val; i++)
            if (!read_hex_double(f, &p->u[r][i])) return -1;
    return p->steps >= 2 ? 1 : -1;
}

static size_t n_out(const Plan *p) { return p->outr.n_val + p->outi.n_val + p->outb.n_val; }

static fmi3Status worst(fmi3Status a, fmi3Status b) { return a > b ? a : b; }

/* Every output now, into `row` (Float64s, then Int64s and Booleans as doubles). */
static fmi3Status get_outputs(const Api *api, const Plan *p, fmi3Instance c, double *row) {
    fmi3Int64 iv[MAX_VAL];
    fmi3Boolean bv[MAX_VAL];
    fmi3Status s = fmi3OK;
    if (p->outr.n_vr) s = worst(s, api->fmi3GetFloat64(c, p->outr.vr, p->outr.n_vr, row, p->outr.n_val));
    if (p->outi.n_vr) {
        s = worst(s, api->fmi3GetInt64(c, p->outi.vr, p->outi.n_vr, iv, p->outi.n_val));
        for (size_t i = 0; i < p->outi.n_val; i++) row[p->outr.n_val + i] = (double)iv[i];
    }
    if (p->outb.n_vr) {
        s = worst(s, api->fmi3GetBoolean(c, p->outb.vr, p->outb.n_vr, bv, p->outb.n_val));
        for (size_t i = 0; i < p->outb.n_val; i++) row[p->outr.n_val + p->outi.n_val + i] = bv[i] ? 1.0 : 0.0;
    }
    return s;
}

static void print_row(const char *tag, unsigned k, int status, const Plan *p, const double *row) {
    printf("%s %s %u %d", p->name, tag, k, status);
    for (size_t i = 0; i < n_out(p); i++) printf(" %016llx", double_bits(row[i]));
    printf("\n");
}

/* Steps [from, to) with the plan's inputs; as run_steps of platform_trace.h. */
static int run_steps(const Api *api, const Plan *p, fmi3Instance c, unsigned from, unsigned to, const char *tag,
                     double *rows, const double *want) {
    double row[MAX_VAL * 3];
    int differ = 0;
    double t = 0.0;
    for (unsigned k = 0; k < from; k++) t += p->h;
    for (unsigned k = from; k < to; k++, t += p->h) {
        size_t phase = (size_t)k * p->n_phases / p->steps;
        fmi3Status s = p->inr.n_vr ? api->fmi3SetFloat64(c, p->inr.vr, p->inr.n_vr, p->u[phase], p->inr.n_val) : fmi3OK;
        fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
        fmi3Float64 last = 0.0;
        s = worst(s, api->fmi3DoStep(c, t, p->h, fmi3True, &event, &terminate, &early, &last));
        s = worst(s, get_outputs(api, p, c, row));
        print_row(tag, k, (int)s, p, row);
        CHECK(s == fmi3OK && !terminate && !early, "%s %s step %u: status %d", p->name, tag, k, (int)s);
        if (s != fmi3OK) return -1;
        if (rows) memcpy(rows + (size_t)k * n_out(p), row, n_out(p) * sizeof *row);
        if (want && memcmp(want + (size_t)k * n_out(p), row, n_out(p) * sizeof *row) != 0) differ++;
    }
    return differ;
}

static int init(const Api *api, fmi3Instance c) {
    return api->fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK &&
           api->fmi3ExitInitializationMode(c) == fmi3OK;
}

/* The serialized state of `name` in STATE_IN, malloc'ed, or NULL. */
static fmi3Byte *foreign_state(const char *path, const char *name, size_t *size) {
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    char tag[16], model[128];
    size_t n;
    fmi3Byte *out = NULL;
    while (!out && fscanf(f, "%15s %127s %zu", tag, model, &n) == 3) {
        fmi3Byte *b = malloc(n ? n : 1);
        unsigned v;
        for (size_t i = 0; i < n; i++) {
            if (fscanf(f, "%2x", &v) != 1) {
                free(b);
                fclose(f);
                return NULL;
            }
            b[i] = (fmi3Byte)v;
        }
        if (strcmp(tag, "state") == 0 && strcmp(model, name) == 0) {
            out = b;
            *size = n;
        } else {
            free(b);
        }
    }
    fclose(f);
    return out;
}

static void trace_model(const Api *api, const Plan *p, const char *state_in) {
    size_t no = n_out(p);
    double *first = calloc((size_t)p->steps * no + 1, sizeof(double));
    double row[MAX_VAL * 3];
    unsigned half = p->steps / 2;
    int before = warnings_logged;
    fmi3Instance c = api->fmi3InstantiateCoSimulation(p->name, p->token, p->resources, fmi3False, fmi3False,
                                                      fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    printf("%s instantiate %d\n", p->name, c != NULL);
    CHECK(c != NULL && warnings_logged == before, "%s: instantiate (resources %s) without a warning", p->name,
          p->resources);
    if (!c) {
        free(first);
        return;
    }
    CHECK(init(api, c), "%s: initialize", p->name);
    print_row("init", 0, (int)get_outputs(api, p, c, row), p, row);

    fmi3FMUState st = NULL;
    int ok = run_steps(api, p, c, 0, half, "step", first, NULL) >= 0;
    CHECK(api->fmi3GetFMUState(c, &st) == fmi3OK && st != NULL, "%s: GetFMUState", p->name);
    size_t size = 0;
    CHECK(api->fmi3SerializedFMUStateSize(c, st, &size) == fmi3OK && size > 0, "%s: SerializedFMUStateSize",
          p->name);
    fmi3Byte *bytes = malloc(size ? size : 1);
    CHECK(api->fmi3SerializeFMUState(c, st, bytes, size) == fmi3OK, "%s: SerializeFMUState", p->name);
    printf("state %s %zu ", p->name, size);
    for (size_t i = 0; i < size; i++) printf("%02x", (unsigned)bytes[i]);
    printf("\n");
    ok = ok && run_steps(api, p, c, half, p->steps, "step", first, NULL) >= 0;

    fmi3Status s = api->fmi3SetFMUState(c, st);
    printf("%s setstate 0 %d\n", p->name, (int)s);
    CHECK(s == fmi3OK, "%s: SetFMUState", p->name);
    int d = run_steps(api, p, c, half, p->steps, "replay", NULL, first);
    CHECK(ok && d == 0, "%s: after fmi3SetFMUState the second half repeats bit for bit (%d rows)", p->name, d);

    fmi3FMUState copy = NULL;
    s = api->fmi3DeserializeFMUState(c, bytes, size, &copy);
    printf("%s deserialize 0 %d\n", p->name, (int)s);
    CHECK(s == fmi3OK && copy != NULL, "%s: DeserializeFMUState", p->name);
    CHECK(api->fmi3SetFMUState(c, copy) == fmi3OK, "%s: SetFMUState(deserialized)", p->name);
    d = run_steps(api, p, c, half, p->steps, "replay2", NULL, first);
    CHECK(d == 0, "%s: from the deserialized state the second half repeats bit for bit (%d rows)", p->name, d);

    if (state_in) {
        size_t fsize = 0;
        fmi3Byte *fb = foreign_state(state_in, p->name, &fsize);
        CHECK(fb != NULL, "%s: no state in %s", p->name, state_in);
        if (fb) {
            fmi3FMUState fst = NULL;
            s = api->fmi3DeserializeFMUState(c, fb, fsize, &fst);
            printf("%s foreign %zu %d %s\n", p->name, fsize, (int)s,
                   fsize == size && memcmp(fb, bytes, size) == 0 ? "same-bytes" : "other-bytes");
            CHECK(s == fmi3OK && fst != NULL, "%s: DeserializeFMUState of the foreign state", p->name);
            if (s == fmi3OK && fst) {
                CHECK(api->fmi3SetFMUState(c, fst) == fmi3OK, "%s: SetFMUState(foreign)", p->name);
                d = run_steps(api, p, c, half, p->steps, "foreign", NULL, first);
                CHECK(d == 0, "%s: from the foreign state the second half repeats bit for bit (%d rows)", p->name, d);
                CHECK(api->fmi3FreeFMUState(c, &fst) == fmi3OK, "%s: FreeFMUState(foreign)", p->name);
            }
            free(fb);
        }
    }

    s = api->fmi3Reset(c);
    printf("%s reset 0 %d\n", p->name, (int)s);
    CHECK(s == fmi3OK && init(api, c), "%s: Reset and initialize again", p->name);
    d = run_steps(api, p, c, 0, half, "rerun", NULL, first);
    CHECK(d == 0, "%s: after fmi3Reset the first half repeats bit for bit (%d rows)", p->name, d);

    CHECK(api->fmi3FreeFMUState(c, &copy) == fmi3OK && copy == NULL, "%s: FreeFMUState", p->name);
    CHECK(api->fmi3Terminate(c) == fmi3OK, "%s: Terminate", p->name);
    api->fmi3FreeInstance(c); /* st is left to fmi3FreeInstance */
    printf("%s free 0 0\n", p->name);
    free(bytes);
    free(first);
}

int main(int argc, char **argv) {
    if (argc != 3 && argc != 4) {
        fprintf(stderr, "usage: %s LIB PLAN [STATE_IN]\n", argv[0]);
        return 2;
    }
    LibHandle lib = LIB_OPEN(argv[1]);
    if (!lib) {
        fprintf(stderr, "loading %s failed\n", argv[1]);
        return 1;
    }
    static Api api;
    load_api(lib, &api);
    if (failures) return 1;
    printf("platform fmi3 %s\n", api.fmi3GetVersion());
    FILE *f = fopen(argv[2], "r");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", argv[2]);
        return 1;
    }
    static Plan plan;
    int r, models = 0;
    while ((r = read_plan(f, &plan)) == 1) {
        trace_model(&api, &plan, argc == 4 ? argv[3] : NULL);
        models++;
    }
    fclose(f);
    CHECK(r == 0, "malformed plan %s after %d models", argv[2], models);
    LIB_CLOSE(lib);
    printf("trace: %d models, %d checks, %d failed\n", models, checks, failures);
    return failures ? 1 : 0;
}
