/* The glue shared by the foreign test FMUs of tests/fmus/<name>/ (plain C99 against the official
 * FMI 2.0 headers), as the Reference FMUs split it: fmu_glue.c implements every fmi2* function
 * once; a model file defines only its variables (struct Data), their defaults and get/set, its
 * derivatives, events and doStep, and describes itself in one `const Model model`. Both are
 * compiled into one shared object (the builders compile every .c file of tests/fmus/common with
 * those of the model), so `model` and the hooks stay internal to it (-fvisibility=hidden).
 *
 * What the glue does for every model:
 *   - fmi2Instantiate requires allocateMemory and freeMemory and keeps the host's callbacks
 *     *pointer*, not a copy (as FMUSDK-style FMUs and older OpenModelica runtimes do): a host must
 *     keep the struct alive and give both. It checks the GUID, and refuses fmi2ModelExchange for a
 *     model that is co_simulation_only.
 *   - FMU state get/set/free is a copy of the time, the terminated flag and the model's Data.
 *   - fmi2Reset restores time = 0, terminated = 0 and the model's defaults.
 *   - No call-sequence state machine, no serialization, no directional derivatives, no output
 *     derivatives; no Integer, Boolean or String variables (a call for n = 0 of them is fine).
 *   - fmi2GetRealStatus answers fmi2LastSuccessfulTime, fmi2GetBooleanStatus fmi2Terminated; the
 *     other status functions are not supported.
 *   - fmi2DoStep calls the model's do_step and, when it returns fmi2OK, sets time = t + h. */
#ifndef FMU_GLUE_H
#define FMU_GLUE_H

#include <stddef.h>

#include "fmi2Functions.h"

/* The model's variables, everything an FMU state copies besides time and terminated: each model
 * file defines struct Data. */
typedef struct Data Data;

typedef struct {
    const fmi2CallbackFunctions *cb; /* the host's struct, kept (not copied) */
    char *name;
    fmi2Boolean loggingOn;
    double time;
    int terminated; /* the model asked to end the simulation: fmi2GetBooleanStatus(fmi2Terminated) */
    Data *d;        /* in the same allocation as the instance */
} Instance;

#define LOG(c, status, category, ...)                                                           \
    do {                                                                                        \
        if ((c)->cb->logger) (c)->cb->logger((c)->cb->componentEnvironment, (c)->name, (status), \
                                           (category), __VA_ARGS__);                            \
    } while (0)
#define ERR(c, ...) LOG(c, fmi2Error, "logStatusError", __VA_ARGS__)

/* What a model's get_real / set_real answer for one value reference. */
typedef enum {
    MODEL_OK,
    MODEL_UNKNOWN_VR, /* the glue logs "unknown value reference" / "is not settable" */
    MODEL_ERROR       /* refused; the model has logged why */
} ModelStatus;

typedef struct {
    const char *name; /* in messages */
    const char *guid;
    size_t data_size; /* sizeof(Data) */
    int co_simulation_only;
    size_t n_states, n_event_indicators; /* Model Exchange */

    void (*defaults)(Data *d);            /* at fmi2Instantiate and fmi2Reset */
    void (*exit_initialization)(Data *d); /* optional: the states from their start values */
    ModelStatus (*get_real)(Instance *i, fmi2ValueReference vr, fmi2Real *value);
    ModelStatus (*set_real)(Instance *i, fmi2ValueReference vr, fmi2Real value);
    /* Optional (NULL: fmi2SetRealInputDerivatives is not supported): where the derivative of
     * order 1..max_input_order of input vr goes, NULL when vr is not an input. */
    fmi2Real *(*input_derivative)(Instance *i, fmi2ValueReference vr, int order);
    int max_input_order;
    /* Optional (NULL: fmi2GetRealOutputDerivatives is not supported): the first time derivative
     * of output vr now (inputs at their values at the end of the last step). */
    ModelStatus (*output_derivative)(Instance *i, fmi2ValueReference vr, fmi2Real *value);
    /* fmi2DoStep(t, h); i->time is the time before the step (the glue sets t + h after fmi2OK). */
    fmi2Status (*do_step)(Instance *i, fmi2Real t, fmi2Real h);

    /* Model Exchange (unused when co_simulation_only); x, dx hold n_states, z n_event_indicators. */
    void (*get_states)(const Data *d, fmi2Real x[]);
    void (*set_states)(Data *d, const fmi2Real x[]);
    void (*get_derivatives)(const Data *d, fmi2Real dx[]);
    void (*get_event_indicators)(const Data *d, fmi2Real z[]); /* optional when there are none */
    int (*event)(Instance *i); /* optional: in fmi2NewDiscreteStates; whether the states changed */
} Model;

extern const Model model; /* defined by the model file */

/* For a model's set_real: stores value in *dst when ok, else logs "fmi2SetReal: <name> must be
 * <rule>, not <value>" and refuses. */
ModelStatus set_checked(Instance *i, int ok, const char *name, const char *rule, fmi2Real value,
                        fmi2Real *dst);

/* Logs "fmi2DoStep: communicationStepSize must be > 0" and returns 0 unless h > 0. */
int step_size_ok(Instance *i, fmi2Real h);

#endif
