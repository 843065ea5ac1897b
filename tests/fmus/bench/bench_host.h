/* What the bare C hosts of the benchmarks share (bare_loop.c, cs_step_host.c): the FMI logger,
 * the Co-Simulation functions they call, looked up in the binary they dlopen, and a monotonic
 * clock. */
#ifndef EXOSIM_BENCH_HOST_H
#define EXOSIM_BENCH_HOST_H

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fmi2Functions.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)category;
    va_start(args, message);
    fprintf(stderr, "[%s %d] ", name ? name : "?", (int)status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

/* The FMI 2.0 functions the hosts call. */
typedef struct {
    void *lib;
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2SetRealTYPE *setReal;
    fmi2DoStepTYPE *doStep;
    fmi2GetRealTYPE *getReal;
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *freeInstance;
} Fmi2;

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

/* The functions of the FMU binary at `path`; exits with a message when it or one is missing. */
static Fmi2 load_fmi2(const char *path) {
    Fmi2 f;
    f.lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f.lib) {
        fprintf(stderr, "%s\n", dlerror());
        exit(2);
    }
    f.instantiate = (fmi2InstantiateTYPE *)sym(f.lib, "fmi2Instantiate");
    f.setupExperiment = (fmi2SetupExperimentTYPE *)sym(f.lib, "fmi2SetupExperiment");
    f.enterInitializationMode = (fmi2EnterInitializationModeTYPE *)sym(f.lib, "fmi2EnterInitializationMode");
    f.exitInitializationMode = (fmi2ExitInitializationModeTYPE *)sym(f.lib, "fmi2ExitInitializationMode");
    f.setReal = (fmi2SetRealTYPE *)sym(f.lib, "fmi2SetReal");
    f.doStep = (fmi2DoStepTYPE *)sym(f.lib, "fmi2DoStep");
    f.getReal = (fmi2GetRealTYPE *)sym(f.lib, "fmi2GetReal");
    f.terminate = (fmi2TerminateTYPE *)sym(f.lib, "fmi2Terminate");
    f.freeInstance = (fmi2FreeInstanceTYPE *)sym(f.lib, "fmi2FreeInstance");
    return f;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

#endif
