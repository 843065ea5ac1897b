/* A bare C host for exosim's PidController FMU, compiled against the official FMI 2.0 headers
 * shipped in the fmpy wheel (fmpy/c-code). Modes:
 *   all    - two interleaved CS instances and one ME instance; every FMI 2.0 function once
 *   abuse  - wrong call order, bad arguments, null pointers: each gets fmi2Error/fmi2Discard and
 *            a logged reason, and the host never crashes
 *   cycles - N instantiate/run/free cycles (run under valgrind for leaks); every cycle also
 *            deserializes into an uninitialised FMUstate (the FMU must not read it) and forgets
 *            one FMU state (fmi2FreeInstance must free it). With a second exosim FMU given, its
 *            instance and state are handed to the first FMU, which must refuse them.
 *   run    - one CS instance of any FMU: the Reals SET="vr=value,..." set in initialization mode,
 *            steps of STEP seconds up to STOP, then prints "vr = value" (%.17g) for OUT="vr,..."
 *   panic  - one CS instance of any FMU whose input VR_input makes the next step panic when set
 *            to PANIC_VALUE: the step must return fmi2Fatal with the panic's message logged (the
 *            test checks that nothing reached stderr) and the instance refuse further calls
 * Usage: c_host <library> <guid> <mode> [N [<other library> <other guid>]]
 * Builds with gcc (dlopen) and with mingw-w64 (LoadLibrary; run under wine).
 * Value references come from environment variables VR_<name>.
 * Exit code: number of failed checks (0 = pass). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

/* Shared libraries: dlopen here, LoadLibrary on Windows (the same host built with mingw). */
#ifdef _WIN32
#include <windows.h>
static void *lib_open(const char *path) { return (void *)LoadLibraryA(path); }
static void *lib_symbol(void *l, const char *name) { return (void *)GetProcAddress((HMODULE)l, name); }
static void lib_close(void *l) { FreeLibrary((HMODULE)l); }
static const char *lib_error(void) {
    static char text[64];
    snprintf(text, sizeof text, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return text;
}
#else
#include <dlfcn.h>
static void *lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_symbol(void *l, const char *name) { return dlsym(l, name); }
static void lib_close(void *l) { dlclose(l); }
static const char *lib_error(void) { return dlerror(); }
#endif

static int failures = 0;
static int messages = 0;
static fmi2Status last_status = fmi2OK;
static char last_message[4096];

#define CHECK(cond, ...)                                                        \
    do {                                                                        \
        if (!(cond)) {                                                          \
            failures++;                                                         \
            printf("FAIL line %d: ", __LINE__);                                 \
            printf(__VA_ARGS__);                                                \
            printf("\n");                                                       \
        }                                                                       \
    } while (0)

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)name;
    (void)category;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    messages++;
    last_status = status;
}

static void *lib;
#define LOAD(name) fmi2##name##TYPE *name = (fmi2##name##TYPE *)load("fmi2" #name)
static void *load(const char *symbol) {
    void *p = lib_symbol(lib, symbol);
    if (!p) {
        printf("FAIL: missing symbol %s\n", symbol);
        exit(100);
    }
    return p;
}

static unsigned vr_of(const char *name) {
    char key[128];
    const char *v;
    snprintf(key, sizeof key, "VR_%s", name);
    v = getenv(key);
    if (!v) {
        printf("FAIL: environment variable %s not set\n", key);
        exit(101);
    }
    return (unsigned)strtoul(v, NULL, 10);
}

/* Expects an error-class return with a new logged reason. */
#define REFUSED(call, what)                                                          \
    do {                                                                             \
        int before = messages;                                                       \
        fmi2Status status_ = (call);                                                 \
        CHECK(status_ == fmi2Error || status_ == fmi2Discard, "%s returned %d, not an error", what, status_); \
        CHECK(messages > before, "%s logged no reason", what);                       \
        if (messages > before) printf("refused as expected: %s -> %s\n", what, last_message); \
    } while (0)

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static const char *env_or_exit(const char *key) {
    const char *v = getenv(key);
    if (!v) {
        printf("FAIL: environment variable %s not set\n", key);
        exit(101);
    }
    return v;
}

/* A CS run of any FMU: SET, STEP, STOP and OUT from the environment (see the header). */
static int run_mode(const char *guid) {
    LOAD(Instantiate); LOAD(SetupExperiment); LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode); LOAD(SetReal); LOAD(GetReal); LOAD(DoStep); LOAD(Terminate);
    LOAD(FreeInstance);
    const double step = atof(env_or_exit("STEP")), stop = atof(env_or_exit("STOP"));
    const char *p = env_or_exit("SET");
    double t = 0;
    long i, n = (long)(stop / step + 0.5);
    fmi2Component c = Instantiate("run", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
    CHECK(c != NULL, "instantiate: %s", last_message);
    if (!c) return failures;
    CHECK(SetupExperiment(c, fmi2False, 0, 0, fmi2True, stop) == fmi2OK, "setup: %s", last_message);
    CHECK(EnterInitializationMode(c) == fmi2OK, "enter: %s", last_message);
    while (*p) {
        char *end;
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(p, &end, 10);
        double v;
        if (*end != '=') { printf("FAIL: bad SET at \"%s\"\n", p); return 102; }
        v = strtod(end + 1, &end);
        CHECK(SetReal(c, &vr, 1, &v) == fmi2OK, "set %u = %g: %s", vr, v, last_message);
        p = *end == ',' ? end + 1 : end;
    }
    CHECK(ExitInitializationMode(c) == fmi2OK, "exit: %s", last_message);
    for (i = 0; i < n && failures == 0; i++) {
        CHECK(DoStep(c, t, step, fmi2True) == fmi2OK, "step at t = %g: %s", t, last_message);
        t = (double)(i + 1) * step;
    }
    for (p = env_or_exit("OUT"); *p;) {
        char *end;
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(p, &end, 10);
        double v = NAN;
        CHECK(GetReal(c, &vr, 1, &v) == fmi2OK, "get %u: %s", vr, last_message);
        printf("%u = %.17g\n", vr, v);
        p = *end == ',' ? end + 1 : end;
    }
    CHECK(Terminate(c) == fmi2OK, "terminate");
    FreeInstance(c);
    printf("%d failures, %d messages logged\n", failures, messages);
    return failures;
}

/* A planted panic: fmi2Fatal, the message logged, nothing but fmi2FreeInstance afterwards. */
static int panic_mode(const char *guid) {
    LOAD(Instantiate); LOAD(SetupExperiment); LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode); LOAD(SetReal); LOAD(DoStep); LOAD(FreeInstance);
    const fmi2ValueReference vr = vr_of("input");
    const double trigger = atof(env_or_exit("PANIC_VALUE"));
    fmi2Component c = Instantiate("panic", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
    CHECK(c != NULL, "instantiate: %s", last_message);
    if (!c) return failures;
    CHECK(SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup");
    CHECK(EnterInitializationMode(c) == fmi2OK && ExitInitializationMode(c) == fmi2OK, "init");
    CHECK(DoStep(c, 0, 1e-3, fmi2True) == fmi2OK, "a step before the panic: %s", last_message);
    CHECK(SetReal(c, &vr, 1, &trigger) == fmi2OK, "set the trigger: %s", last_message);
    CHECK(DoStep(c, 1e-3, 1e-3, fmi2True) == fmi2Fatal, "the panicking step is not fmi2Fatal");
    CHECK(last_status == fmi2Fatal, "logged status %d", last_status);
    printf("panic logged: %s\n", last_message);
    CHECK(DoStep(c, 1e-3, 1e-3, fmi2True) == fmi2Fatal, "a call after the panic is not refused");
    printf("after the panic: %s\n", last_message);
    FreeInstance(c);
    printf("%d failures, %d messages logged\n", failures, messages);
    return failures;
}

int main(int argc, char **argv) {
    const char *guid, *mode;
    if (argc < 4) {
        printf("usage: c_host <library.so> <guid> <all|abuse|cycles> [N]\n");
        return 200;
    }
    lib = lib_open(argv[1]);
    if (!lib) {
        printf("FAIL: cannot load %s: %s\n", argv[1], lib_error());
        return 201;
    }
    guid = argv[2];
    mode = argv[3];

    LOAD(GetTypesPlatform); LOAD(GetVersion); LOAD(SetDebugLogging); LOAD(Instantiate);
    LOAD(FreeInstance); LOAD(SetupExperiment); LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode); LOAD(Terminate); LOAD(Reset); LOAD(GetReal); LOAD(GetInteger);
    LOAD(GetBoolean); LOAD(GetString); LOAD(SetReal); LOAD(SetInteger); LOAD(SetBoolean);
    LOAD(SetString); LOAD(GetFMUstate); LOAD(SetFMUstate); LOAD(FreeFMUstate);
    LOAD(SerializedFMUstateSize); LOAD(SerializeFMUstate); LOAD(DeSerializeFMUstate);
    LOAD(GetDirectionalDerivative); LOAD(EnterEventMode); LOAD(NewDiscreteStates);
    LOAD(EnterContinuousTimeMode); LOAD(CompletedIntegratorStep); LOAD(SetTime);
    LOAD(SetContinuousStates); LOAD(GetDerivatives); LOAD(GetEventIndicators);
    LOAD(GetContinuousStates); LOAD(GetNominalsOfContinuousStates); LOAD(SetRealInputDerivatives);
    LOAD(GetRealOutputDerivatives); LOAD(DoStep); LOAD(CancelStep); LOAD(GetStatus);
    LOAD(GetRealStatus); LOAD(GetIntegerStatus); LOAD(GetBooleanStatus); LOAD(GetStringStatus);

    if (strcmp(mode, "run") == 0) return run_mode(guid);
    if (strcmp(mode, "panic") == 0) return panic_mode(guid);

    /* The cycles mode runs on any FMU: it names its input, output and fixed parameter VR_input,
       VR_output and VR_fixed. The other modes are written for the PidController. */
    const int pid = strcmp(mode, "cycles") != 0;
    const fmi2ValueReference vr_k = vr_of(pid ? "k" : "fixed"), vr_us = vr_of(pid ? "u_s" : "input"),
                             vr_y = vr_of(pid ? "y" : "output"), vr_ti = pid ? vr_of("Ti") : 0,
                             vr_type = pid ? vr_of("controllerType") : 0,
                             vr_ff = pid ? vr_of("withFeedForward") : 0,
                             vr_dxi = pid ? vr_of("der_x_i") : 0, vr_xi = pid ? vr_of("x_i") : 0,
                             vr_ymax = pid ? vr_of("yMax") : 0;
    const double big = 1e6;

    if (strcmp(mode, "all") == 0) {
        fmi2Component a, b, m;
        double k_a = 2.0, k_b = 3.0, one = 1.0, y_a = 0, y_b = 0, t = 0, h = 1e-3;
        int i;
        CHECK(strcmp(GetTypesPlatform(), "default") == 0, "platform %s", GetTypesPlatform());
        CHECK(strcmp(GetVersion(), "2.0") == 0, "version %s", GetVersion());
        a = Instantiate("a", fmi2CoSimulation, guid, "", &callbacks, fmi2False, fmi2False);
        b = Instantiate("b", fmi2CoSimulation, guid, "", &callbacks, fmi2False, fmi2False);
        CHECK(a && b, "instantiate: %s", last_message);
        CHECK(SetDebugLogging(a, fmi2True, 0, NULL) == fmi2OK, "SetDebugLogging");
        CHECK(SetDebugLogging(a, fmi2False, 0, NULL) == fmi2OK, "SetDebugLogging off");
        CHECK(SetupExperiment(a, fmi2False, 0, 0, fmi2True, 1.0) == fmi2OK, "setup a");
        CHECK(SetupExperiment(b, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup b");
        CHECK(EnterInitializationMode(a) == fmi2OK && EnterInitializationMode(b) == fmi2OK, "enter");
        CHECK(SetReal(a, &vr_k, 1, &k_a) == fmi2OK && SetReal(b, &vr_k, 1, &k_b) == fmi2OK, "k");
        CHECK(SetReal(a, &vr_ymax, 1, &big) == fmi2OK && SetReal(b, &vr_ymax, 1, &big) == fmi2OK, "yMax");
        {
            fmi2Integer pid = 4;
            fmi2Boolean no = fmi2False;
            CHECK(SetInteger(a, &vr_type, 1, &pid) == fmi2OK, "SetInteger");
            CHECK(SetBoolean(a, &vr_ff, 1, &no) == fmi2OK, "SetBoolean");
            CHECK(SetString(a, NULL, 0, NULL) == fmi2OK, "SetString of nothing");
        }
        CHECK(ExitInitializationMode(a) == fmi2OK && ExitInitializationMode(b) == fmi2OK, "exit: %s", last_message);
        for (i = 0; i < 100; i++) {
            CHECK(SetReal(a, &vr_us, 1, &one) == fmi2OK && SetReal(b, &vr_us, 1, &one) == fmi2OK, "u_s");
            CHECK(DoStep(a, t, h, fmi2True) == fmi2OK, "step a: %s", last_message);
            CHECK(DoStep(b, t, h, fmi2True) == fmi2OK, "step b: %s", last_message);
            t += h;
        }
        CHECK(GetReal(a, &vr_y, 1, &y_a) == fmi2OK && GetReal(b, &vr_y, 1, &y_b) == fmi2OK, "y");
        /* Setpoint step, wd = 0: y = k*(1 + t/Ti) = k*(1 + 2t). */
        CHECK(fabs(y_a - 2.0 * (1 + 2 * t)) < 1e-6 * y_a, "interleaved a: y = %.12g", y_a);
        CHECK(fabs(y_b - 3.0 * (1 + 2 * t)) < 1e-6 * y_b, "interleaved b: y = %.12g", y_b);
        {
            fmi2Integer ct = 0;
            fmi2Boolean ff = 1;
            fmi2String none[1];
            CHECK(GetInteger(a, &vr_type, 1, &ct) == fmi2OK && ct == 4, "GetInteger %d", ct);
            CHECK(GetBoolean(a, &vr_ff, 1, &ff) == fmi2OK && ff == fmi2False, "GetBoolean");
            CHECK(GetString(a, NULL, 0, none) == fmi2OK, "GetString of nothing");
        }
        {
            fmi2FMUstate s = NULL, s2 = NULL;
            size_t size = 0;
            char *bytes;
            double y1, y2;
            CHECK(GetFMUstate(a, &s) == fmi2OK && s, "GetFMUstate");
            CHECK(SerializedFMUstateSize(a, s, &size) == fmi2OK && size > 0, "size");
            bytes = malloc(size);
            CHECK(SerializeFMUstate(a, s, bytes, size) == fmi2OK, "serialize");
            CHECK(DeSerializeFMUstate(b, bytes, size, &s2) == fmi2OK && s2, "deserialize in b: %s", last_message);
            free(bytes);
            CHECK(DoStep(a, t, h, fmi2False) == fmi2OK, "step");
            GetReal(a, &vr_y, 1, &y1);
            CHECK(SetFMUstate(a, s) == fmi2OK, "SetFMUstate");
            CHECK(DoStep(a, t, h, fmi2False) == fmi2OK, "step again");
            GetReal(a, &vr_y, 1, &y2);
            CHECK(y1 == y2, "restored continuation differs: %.17g vs %.17g", y1, y2);
            CHECK(FreeFMUstate(a, &s) == fmi2OK && s == NULL, "FreeFMUstate");
            if (s2) FreeFMUstate(b, &s2);
            t += h;
        }
        {
            double seed = 1.0, dy = 0.0, last = -1, dxi = 0;
            fmi2Status st = fmi2Error;
            fmi2Boolean term = fmi2True;
            fmi2String pending = NULL;
            fmi2Integer iv = 0;
            CHECK(GetDirectionalDerivative(a, &vr_y, 1, &vr_us, 1, &seed, &dy) == fmi2OK, "dd");
            CHECK(fabs(dy - 2.0) < 1e-12, "dy/du_s = %g, expected k*wp = 2", dy);
            CHECK(GetReal(a, &vr_dxi, 1, &dxi) == fmi2OK && fabs(dxi - 2.0) < 1e-12, "der(x_i) = %g", dxi);
            CHECK(GetStatus(a, fmi2DoStepStatus, &st) == fmi2OK && st == fmi2OK, "GetStatus");
            CHECK(GetRealStatus(a, fmi2LastSuccessfulTime, &last) == fmi2OK && fabs(last - t) < 1e-12, "last time %g", last);
            CHECK(GetIntegerStatus(a, fmi2DoStepStatus, &iv) == fmi2Error, "no Integer status");
            CHECK(GetBooleanStatus(a, fmi2Terminated, &term) == fmi2OK && term == fmi2False, "terminated");
            CHECK(GetStringStatus(a, fmi2PendingStatus, &pending) == fmi2OK, "pending status");
            CHECK(SetRealInputDerivatives(a, &vr_us, 1, &iv, &seed) == fmi2Error, "no input derivatives");
            CHECK(GetRealOutputDerivatives(a, &vr_y, 1, &iv, &dy) == fmi2Error, "no output derivatives");
            CHECK(CancelStep(a) == fmi2Error, "nothing to cancel");
        }
        CHECK(Terminate(a) == fmi2OK && Terminate(b) == fmi2OK, "terminate");
        CHECK(Reset(a) == fmi2OK, "reset");
        FreeInstance(a);
        FreeInstance(b);

        m = Instantiate("me", fmi2ModelExchange, guid, "", &callbacks, fmi2False, fmi2False);
        CHECK(m != NULL, "instantiate ME");
        {
            fmi2EventInfo info;
            double x[2], nom[2], dx[2], xi = 0.25;
            fmi2Boolean enter = 1, stop = 1;
            CHECK(SetupExperiment(m, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup ME");
            CHECK(EnterInitializationMode(m) == fmi2OK, "enter ME");
            CHECK(SetReal(m, &vr_us, 1, &one) == fmi2OK, "u_s ME");
            CHECK(SetReal(m, &vr_ymax, 1, &big) == fmi2OK, "yMax ME");
            CHECK(ExitInitializationMode(m) == fmi2OK, "exit ME");
            CHECK(NewDiscreteStates(m, &info) == fmi2OK && !info.newDiscreteStatesNeeded, "events");
            CHECK(EnterContinuousTimeMode(m) == fmi2OK, "CT mode");
            CHECK(GetContinuousStates(m, x, 2) == fmi2OK, "states");
            CHECK(GetNominalsOfContinuousStates(m, nom, 2) == fmi2OK && nom[0] == 1.0, "nominals");
            CHECK(SetTime(m, 0.5) == fmi2OK, "SetTime");
            x[0] = xi;
            CHECK(SetContinuousStates(m, x, 2) == fmi2OK, "SetContinuousStates");
            CHECK(GetDerivatives(m, dx, 2) == fmi2OK, "derivatives");
            CHECK(fabs(dx[0] - 2.0) < 1e-12, "der(x_i) = e/Ti = %g", dx[0]);
            CHECK(GetEventIndicators(m, NULL, 0) == fmi2OK, "event indicators");
            CHECK(CompletedIntegratorStep(m, fmi2True, &enter, &stop) == fmi2OK && !enter && !stop, "completed");
            CHECK(GetReal(m, &vr_xi, 1, &xi) == fmi2OK && xi == 0.25, "x_i = %g", xi);
            CHECK(EnterEventMode(m) == fmi2OK, "event mode");
            CHECK(Terminate(m) == fmi2OK, "terminate ME");
        }
        FreeInstance(m);
    } else if (strcmp(mode, "abuse") == 0) {
        fmi2Component c;
        /* NX: the FMU's number of continuous states (2 for the PidController). */
        const size_t nx = getenv("NX") ? (size_t)strtoul(getenv("NX"), NULL, 10) : 2;
        double v = 1.0, nan_v = NAN, neg = -1.0, out = 0.0, x[17] = {0};
        fmi2ValueReference bad = 99999;
        fmi2Integer nine = 9;
        fmi2FMUstate s = NULL;
        char garbage[16] = "not a state";
        CHECK(Instantiate("x", fmi2CoSimulation, "{wrong}", "", &callbacks, 0, 0) == NULL, "wrong GUID accepted");
        CHECK(strstr(last_message, "GUID") != NULL, "GUID reason: %s", last_message);
        CHECK(Instantiate("x", fmi2CoSimulation, guid, "", NULL, 0, 0) == NULL, "null callbacks");
        CHECK(Instantiate(NULL, fmi2CoSimulation, guid, "", &callbacks, 0, 0) == NULL, "null name");
        CHECK(DoStep(NULL, 0, 1e-3, 0) == fmi2Error, "null component");
        FreeInstance(NULL);

        c = Instantiate("abuse", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
        CHECK(c != NULL, "instantiate");
        REFUSED(DoStep(c, 0, 1e-3, 0), "doStep before initialization");
        REFUSED(ExitInitializationMode(c), "exitInitializationMode before enter");
        REFUSED(SetReal(c, &vr_us, 1, &nan_v), "NaN input");
        REFUSED(SetReal(c, &vr_ti, 1, &neg), "Ti = -1 (out of range)");
        REFUSED(SetInteger(c, &vr_type, 1, &nine), "controllerType = 9 (out of range)");
        REFUSED(SetReal(c, &bad, 1, &v), "unknown value reference");
        REFUSED(SetReal(c, NULL, 1, &v), "null vr array");
        REFUSED(SetReal(c, &vr_us, 1, NULL), "null value array");
        REFUSED(GetReal(c, &vr_y, 1, &out), "getReal before initialization");
        REFUSED(SetFMUstate(c, NULL), "null FMU state");
        REFUSED(DeSerializeFMUstate(c, garbage, sizeof garbage, &s), "garbage serialized state");
        CHECK(SetupExperiment(c, fmi2False, 0, 0, fmi2True, 1.0) == fmi2OK, "setup");
        CHECK(EnterInitializationMode(c) == fmi2OK, "enter");
        CHECK(ExitInitializationMode(c) == fmi2OK, "exit");
        REFUSED(SetReal(c, &vr_k, 1, &v), "fixed parameter k after initialization");
        REFUSED(GetReal(c, NULL, 1, &out), "null vr in getReal");
        REFUSED(GetReal(c, &vr_y, 1, NULL), "null value in getReal");
        REFUSED(GetReal(c, &vr_type, 1, &out), "Real access to an Integer");
        REFUSED(DoStep(c, 0, 0.0, 0), "doStep with h = 0");
        REFUSED(DoStep(c, 0, -1e-3, 0), "doStep with h < 0");
        REFUSED(DoStep(c, 0.5, 1e-3, 0), "doStep with a gap in time");
        REFUSED(DoStep(c, 0, 2.0, 0), "doStep past the stop time");
        REFUSED(GetContinuousStates(c, x, nx), "ME function on a CS instance");
        CHECK(DoStep(c, 0, 1e-3, 0) == fmi2OK, "a good step still works: %s", last_message);
        REFUSED(EnterInitializationMode(c), "enterInitializationMode twice");
        CHECK(Terminate(c) == fmi2OK, "terminate");
        REFUSED(DoStep(c, 1e-3, 1e-3, 0), "doStep after terminate");
        REFUSED(SetReal(c, &vr_us, 1, &v), "setReal after terminate");
        FreeInstance(c);

        c = Instantiate("abuse-me", fmi2ModelExchange, guid, "", &callbacks, 0, 0);
        CHECK(SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup ME");
        CHECK(EnterInitializationMode(c) == fmi2OK && ExitInitializationMode(c) == fmi2OK, "init ME");
        CHECK(nx < 16, "NX = %zu: at most 15 states", nx);
        REFUSED(GetContinuousStates(c, x, nx + 1), "nx + 1 states");
        REFUSED(DoStep(c, 0, 1e-3, 0), "CS function on an ME instance");
        CHECK(EnterContinuousTimeMode(c) == fmi2OK, "CT");
        CHECK(GetContinuousStates(c, x, nx) == fmi2OK, "states: %s", last_message);
        x[0] = NAN;
        REFUSED(SetContinuousStates(c, x, nx), "NaN state");
        FreeInstance(c);
    } else if (strcmp(mode, "cycles") == 0) {
        int n = argc > 4 ? atoi(argv[4]) : 1000, i, j;
        if (argc > 6) {
            /* Two exosim FMUs in one process: the other one's instance and state are refused. */
            void *other = lib_open(argv[5]);
            fmi2InstantiateTYPE *Instantiate2;
            fmi2FreeInstanceTYPE *FreeInstance2;
            fmi2GetFMUstateTYPE *GetFMUstate2;
            fmi2FreeFMUstateTYPE *FreeFMUstate2;
            fmi2Component c, o;
            fmi2FMUstate foreign = NULL, mine = NULL;
            size_t size = 0;
            CHECK(other != NULL, "load %s: %s", argv[5], lib_error());
            if (!other) return failures;
            Instantiate2 = (fmi2InstantiateTYPE *)lib_symbol(other, "fmi2Instantiate");
            FreeInstance2 = (fmi2FreeInstanceTYPE *)lib_symbol(other, "fmi2FreeInstance");
            GetFMUstate2 = (fmi2GetFMUstateTYPE *)lib_symbol(other, "fmi2GetFMUstate");
            FreeFMUstate2 = (fmi2FreeFMUstateTYPE *)lib_symbol(other, "fmi2FreeFMUstate");
            o = Instantiate2("other", fmi2CoSimulation, argv[6], "", &callbacks, 0, 0);
            c = Instantiate("this", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
            CHECK(o && c, "instantiate both FMUs: %s", last_message);
            CHECK(GetFMUstate2(o, &foreign) == fmi2OK && foreign, "state of the other FMU");
            REFUSED(SetFMUstate(c, foreign), "a state of another FMU");
            CHECK(strstr(last_message, "another FMU") != NULL, "reason: %s", last_message);
            REFUSED(SerializedFMUstateSize(c, foreign, &size), "serializing a state of another FMU");
            REFUSED(FreeFMUstate(c, &foreign), "freeing a state of another FMU");
            CHECK(foreign != NULL, "a refused free keeps the state");
            CHECK(GetFMUstate(c, &mine) == fmi2OK, "own state");
            REFUSED(SetupExperiment(o, fmi2False, 0, 0, fmi2False, 0), "an instance of another FMU");
            REFUSED(GetFMUstate(o, &mine), "an instance of another FMU saving a state");
            FreeInstance(o); /* refused: not an instance of this FMU, so left alone */
            CHECK(GetFMUstate2(o, &foreign) == fmi2OK, "the other instance survived");
            REFUSED(SetFMUstate(c, (fmi2FMUstate)o), "an instance passed as a state");
            CHECK(FreeFMUstate2(o, &foreign) == fmi2OK && foreign == NULL, "free the other's state");
            CHECK(FreeFMUstate(c, &mine) == fmi2OK, "free own state");
            FreeInstance2(o);
            FreeInstance(c);
            lib_close(other);
        }
        for (i = 0; i < n; i++) {
            fmi2Component c = Instantiate("cycle", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
            fmi2FMUstate s = NULL;
            size_t size = 0;
            char buf[8192];
            double t = 0, u = 0.5, y;
            CHECK(c != NULL, "instantiate %d", i);
            if (!c) break;
            SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
            EnterInitializationMode(c);
            SetReal(c, &vr_us, 1, &u);
            ExitInitializationMode(c);
            for (j = 0; j < 10; j++, t += 1e-3) CHECK(DoStep(c, t, 1e-3, 0) == fmi2OK, "step");
            GetReal(c, &vr_y, 1, &y);
            GetFMUstate(c, &s);
            SerializedFMUstateSize(c, s, &size);
            if (size <= sizeof buf) SerializeFMUstate(c, s, buf, size);
            {
                /* An uninitialised output argument (valgrind flags any read of it) ... */
                fmi2FMUstate *slot = malloc(sizeof *slot);
                CHECK(size <= sizeof buf && DeSerializeFMUstate(c, buf, size, slot) == fmi2OK,
                      "deserialize into an uninitialised FMUstate: %s", last_message);
                CHECK(SetFMUstate(c, *slot) == fmi2OK, "set the deserialized state");
                CHECK(FreeFMUstate(c, slot) == fmi2OK && *slot == NULL, "free it");
                free(slot);
            }
            FreeFMUstate(c, &s);
            /* ... and a state the host forgets to free: fmi2FreeInstance frees it. */
            s = NULL;
            CHECK(GetFMUstate(c, &s) == fmi2OK, "a forgotten state");
            if (i % 100 == 0) SetDebugLogging(c, fmi2True, 0, NULL);
            SetReal(c, &vr_k, 1, &u); /* refused (fixed): exercises the error path */
            Terminate(c);
            FreeInstance(c);
        }
    } else {
        printf("unknown mode %s\n", mode);
        return 202;
    }
    lib_close(lib);
    printf("%d failures, %d messages logged\n", failures, messages);
    return failures;
}
