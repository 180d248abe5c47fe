/* What the C drivers over the FMU library share (benches/compare/period.c, instantiate.c,
 * benches/deadline/deadline.c): the FMI 2.0 types, a logger that prints only discards, errors
 * and fatals, and a monotonic clock in seconds (a vDSO call, no system call). */
#ifndef FFS_BENCH_DRIVER_H
#define FFS_BENCH_DRIVER_H

#include <stdio.h>
#include <time.h>

#include "../../tests/c/fmi2/fmi2Functions.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    (void)name;
    (void)category;
    if (status >= fmi2Discard) fprintf(stderr, "%s\n", message);
}

static inline double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

#endif
