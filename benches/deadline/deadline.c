/* The worst case of one 1 ms fmi2DoStep of the servicer's default closed loop (benches/deadline.sh,
 * docs/realtime.md), called from C over the shared library with logging off.
 *
 *   deadline LIB.so GUID RESOURCE_URI MODE STEPS [GRASP_STEP] [--rt]
 *
 * The loop runs STEPS consecutive steps of 1 ms. Every RESTART steps (8 s, the built-in manoeuvre,
 * as benches/kernels.rs restarts it) the FMU state saved after initialization is restored and
 * the clock goes back with it; the restore is outside the timed call. With GRASP_STEP > 0 the
 * input `grasp` turns true before that step (the capture: the default payload becomes fixed to
 * the flange) and the loop is not restarted after it.
 *
 * MODE
 *   wall       per-step wall time (CLOCK_MONOTONIC, a vDSO call, no system call): median, p99,
 *              p99.9, p99.99 and max after a warm-up of WARMUP steps; minor and major page faults
 *              of the timed part; heap calls made inside fmi2DoStep (this program's malloc
 *              family, which the library binds to, counts them).
 *   callgrind  under valgrind --tool=callgrind --collect-atstart=no: collection is on inside
 *              fmi2DoStep only and the counts are dumped after every step, one part per step.
 *   syscalls   writes marker lines to stderr before and after the steps and around each
 *              restore, for strace: the system calls between the step markers and outside the
 *              restore markers are those of fmi2DoStep.
 *
 * --rt: mlockall(MCL_CURRENT | MCL_FUTURE) and SCHED_FIFO priority 80 before the loop, each
 * reported as granted or refused (docs/realtime.md).
 *
 * Exit code 1 if a call fails, 2 on bad arguments.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>
#include <valgrind/callgrind.h>

#include "../compare/driver.h"

enum { RESTART = 8000, WARMUP = 10000 };
static const fmi2ValueReference GRASP_VR = 254; /* `grasp`, docs/interface.md */

/* Heap calls inside fmi2DoStep: the library's allocator is the system one, whose symbols resolve
 * to these (the program is linked with -rdynamic). */
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void *__libc_memalign(size_t, size_t);
extern void __libc_free(void *);
static volatile int counting;
static long heap_calls;

void *malloc(size_t n) {
    if (counting) heap_calls++;
    return __libc_malloc(n);
}
void *calloc(size_t k, size_t n) {
    if (counting) heap_calls++;
    return __libc_calloc(k, n);
}
void *realloc(void *p, size_t n) {
    if (counting) heap_calls++;
    return __libc_realloc(p, n);
}
void free(void *p) {
    if (counting && p) heap_calls++;
    __libc_free(p);
}
int posix_memalign(void **p, size_t a, size_t n) {
    if (counting) heap_calls++;
    *p = __libc_memalign(a, n);
    return *p ? 0 : 12; /* ENOMEM */
}
void *aligned_alloc(size_t a, size_t n) {
    if (counting) heap_calls++;
    return __libc_memalign(a, n);
}

static long long now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

static int by_value(const void *a, const void *b) {
    long long x = *(const long long *)a, y = *(const long long *)b;
    return (x > y) - (x < y);
}

#define LOAD(name)                                                           \
    fmi2##name##TYPE *name = (fmi2##name##TYPE *)dlsym(lib, "fmi2" #name); \
    if (!name) {                                                             \
        fprintf(stderr, "missing export fmi2" #name "\n");                 \
        return 1;                                                            \
    }

static void realtime(void) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
        printf("rt: mlockall granted\n");
    else
        perror("rt: mlockall refused");
    struct sched_param p = {.sched_priority = 80};
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0)
        printf("rt: SCHED_FIFO 80 granted\n");
    else
        perror("rt: SCHED_FIFO refused");
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: deadline LIB.so GUID RESOURCE_URI wall|callgrind|syscalls STEPS [GRASP_STEP] [--rt]\n");
        return 2;
    }
    const char *mode = argv[4];
    long steps = atol(argv[5]);
    long grasp_step = argc > 6 && argv[6][0] != '-' ? atol(argv[6]) : 0;
    int rt = !strcmp(argv[argc - 1], "--rt");
    int wall = !strcmp(mode, "wall"), cg = !strcmp(mode, "callgrind"), sys = !strcmp(mode, "syscalls");
    if (!(wall || cg || sys) || steps <= 0 || (wall && steps <= WARMUP)) return 2;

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
    LOAD(SetBoolean);
    LOAD(GetFMUstate);
    LOAD(SetFMUstate);
    LOAD(FreeInstance);

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    counting = 1;
    fmi2Component c = Instantiate("deadline", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, fmi2False);
    counting = 0;
    if (!c) return 1;
    /* The counter's own check: instantiation allocates, so a zero here would mean the library's
     * allocator does not reach this program's malloc and the count below means nothing. */
    long instantiate_heap_calls = heap_calls;
    heap_calls = 0;
    if (SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK || EnterInitializationMode(c) != fmi2OK ||
        ExitInitializationMode(c) != fmi2OK)
        return 1;
    fmi2FMUstate start = NULL;
    if (GetFMUstate(c, &start) != fmi2OK) return 1;

    long long *ns = wall ? malloc(sizeof(long long) * (size_t)steps) : NULL;
    if (wall && !ns) return 1;
    /* Touch every page of the timing array now: its first writes in the loop would otherwise be
     * page faults of this program, counted against the steps. Not with zeros: the compiler turns
     * malloc + memset(0) into calloc, which leaves fresh pages untouched. */
    if (wall) memset(ns, 0xff, sizeof(long long) * (size_t)steps);
    if (rt) realtime();
    const double h = 1e-3;
    long k_run = 0; /* steps since the last restart */
    int grasped = 0;
    long restore_faults = 0; /* minor page faults inside the restores after the warm-up */
    struct rusage r0, r1;
    if (sys) fprintf(stderr, "deadline: steps begin\n");
    for (long k = 0; k < steps; k++) {
        if (!grasped && k_run == RESTART) {
            struct rusage a, b;
            if (wall) getrusage(RUSAGE_SELF, &a);
            if (sys) fprintf(stderr, "deadline: restore begin\n");
            if (SetFMUstate(c, start) != fmi2OK) return 1;
            if (sys) fprintf(stderr, "deadline: restore end\n");
            if (wall && k > WARMUP) {
                getrusage(RUSAGE_SELF, &b);
                restore_faults += b.ru_minflt - a.ru_minflt;
            }
            k_run = 0;
        }
        if (grasp_step > 0 && k == grasp_step) {
            fmi2Boolean on = fmi2True;
            if (SetBoolean(c, &GRASP_VR, 1, &on) != fmi2OK) return 1;
            grasped = 1;
        }
        if (wall && k == WARMUP) getrusage(RUSAGE_SELF, &r0);
        fmi2Status s;
        if (cg) {
            CALLGRIND_TOGGLE_COLLECT;
            s = DoStep(c, k_run * h, h, fmi2True);
            CALLGRIND_TOGGLE_COLLECT;
            CALLGRIND_DUMP_STATS;
        } else {
            long long t0 = now_ns();
            counting = 1;
            s = DoStep(c, k_run * h, h, fmi2True);
            counting = 0;
            if (wall) ns[k] = now_ns() - t0;
        }
        if (s != fmi2OK) {
            fprintf(stderr, "fmi2DoStep failed at step %ld\n", k);
            return 1;
        }
        k_run++;
    }
    if (sys) fprintf(stderr, "deadline: steps end\n");
    if (wall) {
        getrusage(RUSAGE_SELF, &r1);
        long n = steps - WARMUP;
        long long grasp_ns = grasp_step > 0 && grasp_step < steps ? ns[grasp_step] : -1;
        qsort(ns + WARMUP, (size_t)n, sizeof(long long), by_value);
        long long *t = ns + WARMUP;
#define AT(p) (t[(long)((double)(p) * (double)(n - 1))] / 1e3)
        printf("steps %ld after a warm-up of %d\n", n, WARMUP);
        printf("wall us: median %.2f p99 %.2f p99.9 %.2f p99.99 %.2f max %.2f\n", AT(0.5), AT(0.99), AT(0.999),
               AT(0.9999), t[n - 1] / 1e3);
        if (grasp_ns >= 0) printf("grasp step wall us: %.2f\n", grasp_ns / 1e3);
        printf("page faults after warm-up: minor %ld (%ld of them in the restores) major %ld\n",
               r1.ru_minflt - r0.ru_minflt, restore_faults, r1.ru_majflt - r0.ru_majflt);
    }
    if (!cg) {
        printf("heap calls: in fmi2Instantiate %ld (the counter's check), in %ld fmi2DoStep %ld\n",
               instantiate_heap_calls, steps, heap_calls);
    }
    FreeInstance(c);
    free(ns);
    dlclose(lib);
    return 0;
}
