/* The fmi2* functions of the foreign test FMUs, once for all of them: see fmu_glue.h. */
#include <string.h>

#include "fmu_glue.h"

/* The instance and its Data are one allocation, as are an FMU state's head and its Data copy; the
 * Data starts at a multiple of 16 bytes (allocateMemory is calloc-like: aligned for any type). */
#define ALIGNED(n) (((n) + 15) / 16 * 16)
#define DATA_OFFSET ALIGNED(sizeof(Instance))

typedef struct {
    double time;
    int terminated;
} StateHead;
#define STATE_DATA_OFFSET ALIGNED(sizeof(StateHead))

static void reset(Instance *i) {
    i->time = 0;
    i->terminated = 0;
    model.defaults(i->d);
}

int step_size_ok(Instance *i, fmi2Real h) {
    if (h > 0) return 1;
    ERR(i, "fmi2DoStep: communicationStepSize must be > 0, not %g", h);
    return 0;
}

ModelStatus set_checked(Instance *i, int ok, const char *name, const char *rule, fmi2Real value,
                        fmi2Real *dst) {
    if (!ok) {
        ERR(i, "fmi2SetReal: %s must be %s, not %g", name, rule, value);
        return MODEL_ERROR;
    }
    *dst = value;
    return MODEL_OK;
}

static fmi2Status unsupported(fmi2Component c, const char *fn) {
    ERR((Instance *)c, "%s: not supported by this FMU", fn);
    return fmi2Error;
}

/* A Model Exchange array call with n != the model's count (what: "nx" or "nz"). */
static fmi2Status wrong_count(fmi2Component c, const char *fn, const char *what, size_t n) {
    ERR((Instance *)c, "%s with %s != %u: not supported by this FMU", fn, what, (unsigned)n);
    return fmi2Error;
}

/* ---- common functions ---- */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)n;
    (void)cats;
    ((Instance *)c)->loggingOn = on;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean loggingOn) {
    Instance *c;
    (void)resources;
    (void)visible;
    if (!cb || !name) return NULL;
    if (!cb->allocateMemory || !cb->freeMemory) {
        if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
                                   "fmi2Instantiate: %s", "allocateMemory and freeMemory are required");
        return NULL;
    }
    if (!guid || strcmp(guid, model.guid) != 0) {
        if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
                                   "fmi2Instantiate: wrong GUID %s, expected %s", guid ? guid : "(null)",
                                   model.guid);
        return NULL;
    }
    if (model.co_simulation_only && type != fmi2CoSimulation) {
        if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
                                   "fmi2Instantiate: %s supports Co-Simulation only", model.name);
        return NULL;
    }
    c = cb->allocateMemory(DATA_OFFSET + model.data_size, 1);
    if (!c) return NULL;
    c->cb = cb;
    c->name = cb->allocateMemory(strlen(name) + 1, 1);
    if (!c->name) {
        cb->freeMemory(c);
        return NULL;
    }
    strcpy(c->name, name);
    c->loggingOn = loggingOn;
    c->d = (Data *)((char *)c + DATA_OFFSET);
    reset(c);
    return c;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *i = c;
    const fmi2CallbackFunctions *cb;
    if (!i) return;
    cb = i->cb;
    cb->freeMemory(i->name);
    cb->freeMemory(i);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDefined, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDefined, fmi2Real stop) {
    (void)tolDefined;
    (void)tol;
    (void)stopDefined;
    (void)stop;
    ((Instance *)c)->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    (void)c;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    if (model.exit_initialization) model.exit_initialization(((Instance *)c)->d);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    (void)c;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    reset(c);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Instance *i = c;
    size_t j;
    for (j = 0; j < n; j++) {
        switch (model.get_real(i, vr[j], &value[j])) {
        case MODEL_OK: break;
        case MODEL_UNKNOWN_VR:
            ERR(i, "fmi2GetReal: unknown value reference %u", (unsigned)vr[j]);
            return fmi2Error;
        default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Instance *i = c;
    size_t j;
    for (j = 0; j < n; j++) {
        switch (model.set_real(i, vr[j], value[j])) {
        case MODEL_OK: break;
        case MODEL_UNKNOWN_VR:
            ERR(i, "fmi2SetReal: value reference %u is not settable", (unsigned)vr[j]);
            return fmi2Error;
        default: return fmi2Error;
        }
    }
    return fmi2OK;
}

static fmi2Status no_variables(Instance *i, const char *fn, size_t n) {
    if (n == 0) return fmi2OK;
    ERR(i, "%s: the model has no variables of this type", fn);
    return fmi2Error;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2GetInteger", n);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2GetBoolean", n);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2GetString", n);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2SetInteger", n);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2SetBoolean", n);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)vr; (void)v;
    return no_variables(c, "fmi2SetString", n);
}

/* ---- FMU state: a copy of time, terminated and the Data ---- */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    Instance *i = c;
    StateHead *head;
    if (!state) return fmi2Error;
    if (!*state) *state = i->cb->allocateMemory(STATE_DATA_OFFSET + model.data_size, 1);
    if (!*state) return fmi2Error;
    head = *state;
    head->time = i->time;
    head->terminated = i->terminated;
    memcpy((char *)*state + STATE_DATA_OFFSET, i->d, model.data_size);
    return fmi2OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    Instance *i = c;
    const StateHead *head = state;
    if (!state) {
        ERR(i, "fmi2SetFMUstate: %s", "null state");
        return fmi2Error;
    }
    i->time = head->time;
    i->terminated = head->terminated;
    memcpy(i->d, (const char *)state + STATE_DATA_OFFSET, model.data_size);
    return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    if (state && *state) {
        ((Instance *)c)->cb->freeMemory(*state);
        *state = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s; (void)n;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s; (void)b; (void)n;
    return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)b; (void)n; (void)s;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                        fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

/* ---- Model Exchange ---- */
fmi2Status fmi2EnterEventMode(fmi2Component c) {
    (void)c;
    return fmi2OK;
}
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    info->valuesOfContinuousStatesChanged = model.event && model.event(c) ? fmi2True : fmi2False;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0;
    return fmi2OK;
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    (void)c;
    return fmi2OK;
}
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    (void)c;
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    ((Instance *)c)->time = time;
    return fmi2OK;
}
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    if (nx != model.n_states) return wrong_count(c, "fmi2SetContinuousStates", "nx", model.n_states);
    if (nx > 0) model.set_states(((Instance *)c)->d, x);
    return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t nx) {
    if (nx != model.n_states) return wrong_count(c, "fmi2GetDerivatives", "nx", model.n_states);
    if (nx > 0) model.get_derivatives(((Instance *)c)->d, dx);
    return fmi2OK;
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t nz) {
    if (nz != model.n_event_indicators)
        return wrong_count(c, "fmi2GetEventIndicators", "nz", model.n_event_indicators);
    if (nz > 0) model.get_event_indicators(((Instance *)c)->d, z);
    return fmi2OK;
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    if (nx != model.n_states) return wrong_count(c, "fmi2GetContinuousStates", "nx", model.n_states);
    if (nx > 0) model.get_states(((Instance *)c)->d, x);
    return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    size_t j;
    if (nx != model.n_states)
        return wrong_count(c, "fmi2GetNominalsOfContinuousStates", "nx", model.n_states);
    for (j = 0; j < nx; j++) x[j] = 1;
    return fmi2OK;
}

/* ---- Co-Simulation ---- */
/* Input derivatives (orders 1..max_input_order) for the next fmi2DoStep; all or nothing. */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    Instance *i = c;
    size_t j;
    if (!model.input_derivative) return unsupported(c, "fmi2SetRealInputDerivatives");
    for (j = 0; j < n; j++) {
        if (!model.input_derivative(i, vr[j], 1)) {
            ERR(i, "fmi2SetRealInputDerivatives: value reference %u is not an input", (unsigned)vr[j]);
            return fmi2Error;
        }
        if (order[j] < 1 || order[j] > model.max_input_order) {
            if (model.max_input_order == 1)
                ERR(i, "fmi2SetRealInputDerivatives: order %d of value reference %u is not supported (only 1)",
                    (int)order[j], (unsigned)vr[j]);
            else
                ERR(i, "fmi2SetRealInputDerivatives: order %d of value reference %u is not supported (1 to %d)",
                    (int)order[j], (unsigned)vr[j], model.max_input_order);
            return fmi2Error;
        }
    }
    for (j = 0; j < n; j++) *model.input_derivative(i, vr[j], (int)order[j]) = value[j];
    return fmi2OK;
}
/* First derivatives of outputs (order 1 only; maxOutputDerivativeOrder="1"). */
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[]) {
    Instance *i = c;
    size_t j;
    if (!model.output_derivative) return unsupported(c, "fmi2GetRealOutputDerivatives");
    for (j = 0; j < n; j++) {
        if (order[j] != 1) {
            ERR(i, "fmi2GetRealOutputDerivatives: order %d of value reference %u is not supported (only 1)",
                (int)order[j], (unsigned)vr[j]);
            return fmi2Error;
        }
        if (model.output_derivative(i, vr[j], &value[j]) != MODEL_OK) {
            ERR(i, "fmi2GetRealOutputDerivatives: value reference %u is not an output", (unsigned)vr[j]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *i = c;
    const fmi2Status status = model.do_step(i, t, h);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (status == fmi2OK) i->time = t + h;
    return status;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return unsupported(c, "fmi2GetStatus");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    if (s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus for this status kind");
    *value = ((Instance *)c)->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s; (void)value;
    return unsupported(c, "fmi2GetIntegerStatus");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    if (s != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus for this status kind");
    *value = ((Instance *)c)->terminated ? fmi2True : fmi2False;
    return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s; (void)value;
    return unsupported(c, "fmi2GetStringStatus");
}
