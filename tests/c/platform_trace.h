/* The platform trace of abi_check (included by abi_check.c; see there and docs/platforms.md).
 *
 * abi_check --trace LIB PLAN [STATE_IN]
 *
 * PLAN (whitespace-separated tokens, written by build/tests/platforms.rs):
 *   model NAME GUID URI STEPS H           H as the hex of the bits of the double
 *   outr N VR... / outi N VR... / outb N VR...   Real, Integer, Boolean outputs
 *   inr N VR...                           Real inputs
 *   phases P   then P rows of N input values (hex bits); row p is set before the steps
 *              [p*STEPS/P, (p+1)*STEPS/P)
 *   uris M     then M pairs "EXPECT URI": instantiate with URI, EXPECT 0 = no warning (the
 *              resources folder is used), 1 = a warning (the URI is refused, built-in defaults);
 *              URI NULL passes a NULL pointer, EMPTY an empty string
 *   end
 * STATE_IN: lines "state NAME SIZE HEX" (what another platform's trace printed).
 *
 * Prints one line per event: statuses as integers, outputs as hex bits, the serialized state as
 * hex bytes. Exit code 0 when every call that must succeed did and every in-process comparison
 * (replay after fmi2SetFMUstate, after deserialization, after fmi2Reset) was bit for bit.
 */

#define TRACE_MAX_VR 256
#define TRACE_MAX_PHASES 8
#define TRACE_MAX_URIS 16

typedef struct {
    char name[128], guid[128], uri[4096];
    unsigned steps;
    double h;
    fmi2ValueReference outr[TRACE_MAX_VR], outi[TRACE_MAX_VR], outb[TRACE_MAX_VR], inr[TRACE_MAX_VR];
    size_t n_outr, n_outi, n_outb, n_inr, n_phases, n_uris;
    double u[TRACE_MAX_PHASES][TRACE_MAX_VR];
    int uri_expect[TRACE_MAX_URIS];
    char uris[TRACE_MAX_URIS][4096];
} TracePlan;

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

static int read_token(FILE *f, char *buf, size_t size) {
    char fmt[16];
    snprintf(fmt, sizeof fmt, "%%%zus", size - 1);
    return fscanf(f, fmt, buf) == 1;
}

static int read_vrs(FILE *f, const char *what, fmi2ValueReference *vr, size_t *n) {
    char tok[64];
    unsigned long k;
    if (!read_token(f, tok, sizeof tok) || strcmp(tok, what) != 0) return 0;
    if (fscanf(f, "%lu", &k) != 1 || k > TRACE_MAX_VR) return 0;
    *n = k;
    for (size_t i = 0; i < k; i++) {
        unsigned long v;
        if (fscanf(f, "%lu", &v) != 1) return 0;
        vr[i] = (fmi2ValueReference)v;
    }
    return 1;
}

static int read_hex_double(FILE *f, double *d) {
    char tok[32];
    if (!read_token(f, tok, sizeof tok)) return 0;
    *d = bits_to_double(strtoull(tok, NULL, 16));
    return 1;
}

/* 1: a model read, 0: "end", -1: a malformed plan */
static int read_plan(FILE *f, TracePlan *p) {
    char tok[64];
    memset(p, 0, sizeof *p);
    if (!read_token(f, tok, sizeof tok)) return -1;
    if (strcmp(tok, "end") == 0) return 0;
    if (strcmp(tok, "model") != 0) return -1;
    if (!read_token(f, p->name, sizeof p->name) || !read_token(f, p->guid, sizeof p->guid) ||
        !read_token(f, p->uri, sizeof p->uri) || fscanf(f, "%u", &p->steps) != 1 || !read_hex_double(f, &p->h))
        return -1;
    if (!read_vrs(f, "outr", p->outr, &p->n_outr) || !read_vrs(f, "outi", p->outi, &p->n_outi) ||
        !read_vrs(f, "outb", p->outb, &p->n_outb) || !read_vrs(f, "inr", p->inr, &p->n_inr))
        return -1;
    if (!read_token(f, tok, sizeof tok) || strcmp(tok, "phases") != 0 || fscanf(f, "%zu", &p->n_phases) != 1 ||
        p->n_phases < 1 || p->n_phases > TRACE_MAX_PHASES)
        return -1;
    for (size_t r = 0; r < p->n_phases; r++)
        for (size_t i = 0; i < p->n_inr; i++)
            if (!read_hex_double(f, &p->u[r][i])) return -1;
    if (!read_token(f, tok, sizeof tok) || strcmp(tok, "uris") != 0 || fscanf(f, "%zu", &p->n_uris) != 1 ||
        p->n_uris > TRACE_MAX_URIS)
        return -1;
    for (size_t r = 0; r < p->n_uris; r++)
        if (fscanf(f, "%d", &p->uri_expect[r]) != 1 || !read_token(f, p->uris[r], sizeof p->uris[r])) return -1;
    return p->steps >= 2 ? 1 : -1;
}

/* Every output of `p` now, into `row` (Reals, then Integers and Booleans as doubles); the
 * combined status of the three getters. */
static fmi2Status get_outputs(const Api *api, const TracePlan *p, fmi2Component c, double *row) {
    fmi2Integer iv[TRACE_MAX_VR];
    fmi2Boolean bv[TRACE_MAX_VR];
    fmi2Status s = fmi2OK, t;
    if (p->n_outr) {
        t = api->GetReal(c, p->outr, p->n_outr, row);
        if (t > s) s = t;
    }
    if (p->n_outi) {
        t = api->GetInteger(c, p->outi, p->n_outi, iv);
        if (t > s) s = t;
        for (size_t i = 0; i < p->n_outi; i++) row[p->n_outr + i] = (double)iv[i];
    }
    if (p->n_outb) {
        t = api->GetBoolean(c, p->outb, p->n_outb, bv);
        if (t > s) s = t;
        for (size_t i = 0; i < p->n_outb; i++) row[p->n_outr + p->n_outi + i] = (double)bv[i];
    }
    return s;
}

static size_t n_out(const TracePlan *p) { return p->n_outr + p->n_outi + p->n_outb; }

static void print_row(const char *tag, unsigned k, int status, const TracePlan *p, const double *row) {
    printf("%s %s %u %d", p->name, tag, k, status);
    for (size_t i = 0; i < n_out(p); i++) printf(" %016llx", double_bits(row[i]));
    printf("\n");
}

/* Steps [from, to) with the plan's inputs, from time from*h; row k of `rows` (if given) gets the
 * outputs after step k; `want` (if given) is compared bit for bit. Returns the number of rows that
 * differ from `want`, or -1 if a call failed. */
static int run_steps(const Api *api, const TracePlan *p, fmi2Component c, unsigned from, unsigned to, const char *tag,
                     double *rows, const double *want) {
    double row[3 * TRACE_MAX_VR];
    int differ = 0;
    /* the communication points as a master accumulates them: t += h from 0 */
    double t = 0.0;
    for (unsigned k = 0; k < from; k++) t += p->h;
    for (unsigned k = from; k < to; k++, t += p->h) {
        size_t phase = (size_t)k * p->n_phases / p->steps;
        fmi2Status s = p->n_inr ? api->SetReal(c, p->inr, p->n_inr, p->u[phase]) : fmi2OK;
        fmi2Status d = api->DoStep(c, t, p->h, fmi2True);
        if (d > s) s = d;
        fmi2Status g = get_outputs(api, p, c, row);
        if (g > s) s = g;
        print_row(tag, k, (int)s, p, row);
        CHECK(s == fmi2OK, "%s %s step %u: status %d", p->name, tag, k, (int)s);
        if (s != fmi2OK) return -1;
        if (rows) memcpy(rows + (size_t)k * n_out(p), row, n_out(p) * sizeof *row);
        if (want && memcmp(want + (size_t)k * n_out(p), row, n_out(p) * sizeof *row) != 0) differ++;
    }
    return differ;
}

static int init(const Api *api, fmi2Component c) {
    return api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
           api->EnterInitializationMode(c) == fmi2OK && api->ExitInitializationMode(c) == fmi2OK;
}

/* The serialized state of `name` in STATE_IN, malloc'ed, or NULL. */
static fmi2Byte *foreign_state(const char *path, const char *name, size_t *size) {
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    char tag[16], model[128];
    size_t n;
    fmi2Byte *out = NULL;
    while (fscanf(f, "%15s %127s %zu", tag, model, &n) == 3) {
        fmi2Byte *b = malloc(n ? n : 1);
        for (size_t i = 0; i < n; i++) {
            unsigned v;
            if (fscanf(f, "%2x", &v) != 1) {
                free(b);
                fclose(f);
                return NULL;
            }
            b[i] = (fmi2Byte)v;
        }
        if (strcmp(tag, "state") == 0 && strcmp(model, name) == 0) {
            out = b;
            *size = n;
            break;
        }
        free(b);
    }
    fclose(f);
    return out;
}

static void trace_model(const Api *api, const TracePlan *p, fmi2CallbackFunctions *cb, const char *state_in) {
    size_t no = n_out(p);
    double *first = calloc((size_t)p->steps * no + 1, sizeof(double));
    double row[3 * TRACE_MAX_VR];
    unsigned half = p->steps / 2;
    quiet_logger = 1;

    fmi2Component c = api->Instantiate(p->name, fmi2CoSimulation, p->guid, p->uri, cb, fmi2False, fmi2False);
    printf("%s instantiate %d\n", p->name, c != NULL);
    CHECK(c != NULL, "%s: instantiate", p->name);
    if (!c) {
        free(first);
        return;
    }
    CHECK(init(api, c), "%s: initialize", p->name);
    fmi2Status s = get_outputs(api, p, c, row);
    print_row("init", 0, (int)s, p, row);

    /* first half, then the state, then the second half */
    fmi2FMUstate st = NULL;
    int ok = run_steps(api, p, c, 0, half, "step", first, NULL) >= 0;
    CHECK(api->GetFMUstate(c, &st) == fmi2OK && st != NULL, "%s: GetFMUstate", p->name);
    size_t size = 0;
    CHECK(api->SerializedFMUstateSize(c, st, &size) == fmi2OK && size > 0, "%s: SerializedFMUstateSize", p->name);
    fmi2Byte *bytes = malloc(size ? size : 1);
    CHECK(api->SerializeFMUstate(c, st, bytes, size) == fmi2OK, "%s: SerializeFMUstate", p->name);
    printf("state %s %zu ", p->name, size);
    for (size_t i = 0; i < size; i++) printf("%02x", (unsigned)(unsigned char)bytes[i]);
    printf("\n");
    ok = ok && run_steps(api, p, c, half, p->steps, "step", first, NULL) >= 0;

    /* back to the saved state: the second half again, bit for bit */
    s = api->SetFMUstate(c, st);
    printf("%s setstate 0 %d\n", p->name, (int)s);
    CHECK(s == fmi2OK, "%s: SetFMUstate", p->name);
    int d = run_steps(api, p, c, half, p->steps, "replay", NULL, first);
    CHECK(ok && d == 0, "%s: after fmi2SetFMUstate the second half repeats bit for bit (%d rows differ)", p->name, d);

    /* serialized → deserialized → set: the same */
    fmi2FMUstate copy = NULL;
    s = api->DeSerializeFMUstate(c, bytes, size, &copy);
    printf("%s deserialize 0 %d\n", p->name, (int)s);
    CHECK(s == fmi2OK && copy != NULL, "%s: DeSerializeFMUstate", p->name);
    CHECK(api->SetFMUstate(c, copy) == fmi2OK, "%s: SetFMUstate(deserialized)", p->name);
    d = run_steps(api, p, c, half, p->steps, "replay2", NULL, first);
    CHECK(d == 0, "%s: from the deserialized state the second half repeats bit for bit (%d rows differ)", p->name, d);

    /* a state serialized by another platform's build of the library */
    if (state_in) {
        size_t fsize = 0;
        fmi2Byte *fb = foreign_state(state_in, p->name, &fsize);
        CHECK(fb != NULL, "%s: no state in %s", p->name, state_in);
        if (fb) {
            fmi2FMUstate fst = NULL;
            s = api->DeSerializeFMUstate(c, fb, fsize, &fst);
            printf("%s foreign %zu %d %s\n", p->name, fsize,
                   (int)s, fsize == size && memcmp(fb, bytes, size) == 0 ? "same-bytes" : "other-bytes");
            CHECK(s == fmi2OK && fst != NULL, "%s: DeSerializeFMUstate of the foreign state", p->name);
            if (s == fmi2OK && fst) {
                CHECK(api->SetFMUstate(c, fst) == fmi2OK, "%s: SetFMUstate(foreign)", p->name);
                d = run_steps(api, p, c, half, p->steps, "foreign", NULL, first);
                CHECK(d == 0, "%s: from the foreign state the second half repeats bit for bit (%d rows)", p->name, d);
                CHECK(api->FreeFMUstate(c, &fst) == fmi2OK, "%s: FreeFMUstate(foreign)", p->name);
            }
            free(fb);
        }
    }

    /* reset: the first half again from the start */
    s = api->Reset(c);
    printf("%s reset 0 %d\n", p->name, (int)s);
    CHECK(s == fmi2OK && init(api, c), "%s: Reset and initialize again", p->name);
    d = run_steps(api, p, c, 0, half, "rerun", NULL, first);
    CHECK(d == 0, "%s: after fmi2Reset the first half repeats bit for bit (%d rows differ)", p->name, d);

    CHECK(api->FreeFMUstate(c, &copy) == fmi2OK && copy == NULL, "%s: FreeFMUstate", p->name);
    CHECK(api->Terminate(c) == fmi2OK, "%s: Terminate", p->name);
    api->FreeInstance(c); /* st is left to fmi2FreeInstance */
    printf("%s free 0 0\n", p->name);
    free(bytes);

    /* resource locations as importers send them */
    for (size_t r = 0; r < p->n_uris; r++) {
        int before = warnings_logged;
        /* NULL and EMPTY stand for a missing location and an empty string */
        const char *uri = strcmp(p->uris[r], "NULL") == 0 ? NULL : strcmp(p->uris[r], "EMPTY") == 0 ? "" : p->uris[r];
        fmi2Component u = api->Instantiate("uri", fmi2CoSimulation, p->guid, uri, cb, fmi2False, fmi2False);
        int warned = warnings_logged > before;
        printf("%s uri %d %d %d %s\n", p->name, p->uri_expect[r], warned, u != NULL, p->uris[r]);
        CHECK(u != NULL && warned == p->uri_expect[r], "%s: resource URI %s: expected %s", p->name, p->uris[r],
              p->uri_expect[r] ? "a warning" : "no warning");
        if (u) api->FreeInstance(u);
    }
    quiet_logger = 0;
    free(first);
}

static int platform_trace(int argc, char **argv) {
    const char *lib_path = argv[0], *plan_path = argv[1], *state_in = argc >= 3 ? argv[2] : NULL;
    LibHandle lib = LIB_OPEN(lib_path);
    if (!lib) {
        fprintf(stderr, "loading %s: %s\n", lib_path, LIB_ERROR());
        return 1;
    }
    Api api;
    load_api(lib, &api);
    if (failures) return 1;
    printf("platform %s %s\n", api.GetTypesPlatform(), api.GetVersion());
    FILE *f = fopen(plan_path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", plan_path);
        return 1;
    }
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    static TracePlan plan;
    int r, models = 0;
    while ((r = read_plan(f, &plan)) == 1) {
        trace_model(&api, &plan, &cb, state_in);
        models++;
    }
    fclose(f);
    CHECK(r == 0, "malformed plan %s after %d models", plan_path, models);
    LIB_CLOSE(lib);
    printf("trace: %d models, %d checks, %d failed\n", models, checks, failures);
    return failures ? 1 : 0;
}
