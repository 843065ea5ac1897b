/* Spring: a stiff force element with a state, like an oil column, for the master's coupling
 * tests. A foreign FMI 2.0 FMU (Model Exchange and Co-Simulation in one binary) in plain C against
 * the official headers:
 *
 *   der(F) = -k*v,  F(0) = F0         (no damping; k = 2e7 N/m)
 *
 * Inputs x [m] and v [m/s] (the Mass's outputs), output F [N], the state: no direct feedthrough
 * (ModelStructure/Outputs lists only the state F, no input). The position x is accepted (so both
 * outputs of a Mass can be connected) but does not enter the model; the force is the integral of
 * -k*v. Co-Simulation: EXACT over each fmi2DoStep(t, h) with
 * v(t + s) = v + dv s + d2v s^2/2 + d3v s^3/6, where dv, d2v, d3v are the input derivatives of v
 * of orders 1 to 3 (0 when none was set for this step):
 *   F(h) = F - k*(v h + dv h^2/2 + d2v h^3/6 + d3v h^4/24)
 * Output derivative (order 1): der(F) = -k v_end, v_end the input at the end of the last step.
 * Input derivatives (of x or v; those of x are ignored) hold for the next fmi2DoStep only: it
 * resets them to 0, so the order of fmi2SetReal and fmi2SetRealInputDerivatives before a step does
 * not matter.
 *
 * The fmi2* functions are the shared glue of ../common/fmu_glue.c (what it does and does not:
 * fmu_glue.h); this file is the model. Setting F0 also sets F.
 *
 * Value references (ModelVariables index = value reference + 1):
 *   0 F, 1 der(F), 2 x, 3 v, 4 k, 5 F0
 * No independent variable "time" is declared: libcosim's FMI Library logs an error for it. */
#include <math.h>

#include "../common/fmu_glue.h"

enum { VR_F, VR_DER_F, VR_X, VR_V, VR_K, VR_F0, N_VR };

struct Data {
    double F, x, v, v_end, dx[3], dv[3], k, F0;
};

static void defaults(Data *d) {
    d->k = 2e7;
    d->F0 = 0;
    d->F = d->F0;
    d->x = d->v = d->v_end = 0;
    d->dx[0] = d->dx[1] = d->dx[2] = d->dv[0] = d->dv[1] = d->dv[2] = 0;
}

static void exit_initialization(Data *d) { d->F = d->F0; }

static double der_F(const Data *d) { return -d->k * d->v; }

static ModelStatus get_real(Instance *i, fmi2ValueReference vr, fmi2Real *value) {
    const Data *d = i->d;
    switch (vr) {
    case VR_F: *value = d->F; break;
    case VR_DER_F: *value = der_F(d); break;
    case VR_X: *value = d->x; break;
    case VR_V: *value = d->v; break;
    case VR_K: *value = d->k; break;
    case VR_F0: *value = d->F0; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

static ModelStatus set_real(Instance *i, fmi2ValueReference vr, fmi2Real value) {
    Data *d = i->d;
    switch (vr) {
    case VR_X: d->x = value; break;
    case VR_V: d->v = d->v_end = value; break;
    case VR_K: d->k = value; break;
    case VR_F0: d->F = d->F0 = value; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

/* The inputs x and v (value references 2 and 3), orders 1 to 3; those of x are accepted and
 * ignored. */
static fmi2Real *input_derivative(Instance *i, fmi2ValueReference vr, int order) {
    if (order < 1 || order > 3) return NULL;
    switch (vr) {
    case VR_X: return &i->d->dx[order - 1];
    case VR_V: return &i->d->dv[order - 1];
    default: return NULL;
    }
}

static ModelStatus output_derivative(Instance *i, fmi2ValueReference vr, fmi2Real *value) {
    if (vr != VR_F) return MODEL_UNKNOWN_VR;
    *value = -i->d->k * i->d->v_end;
    return MODEL_OK;
}

static void get_states(const Data *d, fmi2Real x[]) { x[0] = d->F; }
static void set_states(Data *d, const fmi2Real x[]) { d->F = x[0]; }
static void get_derivatives(const Data *d, fmi2Real dx[]) { dx[0] = der_F(d); }

static fmi2Status do_step(Instance *i, fmi2Real t, fmi2Real h) {
    Data *d = i->d;
    (void)t;
    const double *dv = d->dv;
    if (!step_size_ok(i, h)) return fmi2Error;
    d->F -= d->k * h * (d->v + h * (dv[0] / 2 + h * (dv[1] / 6 + h * dv[2] / 24)));
    d->v_end = d->v + h * (dv[0] + h * (dv[1] / 2 + h * dv[2] / 6));
    d->dx[0] = d->dx[1] = d->dx[2] = d->dv[0] = d->dv[1] = d->dv[2] = 0;
    return fmi2OK;
}

const Model model = {
    .name = "Spring",
    .guid = "{49009e9b-8c4f-4d3c-9e2b-0f6d8b1a7c53}",
    .data_size = sizeof(Data),
    .n_states = 1,
    .defaults = defaults,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .set_real = set_real,
    .input_derivative = input_derivative,
    .max_input_order = 3,
    .output_derivative = output_derivative,
    .do_step = do_step,
    .get_states = get_states,
    .set_states = set_states,
    .get_derivatives = get_derivatives,
};
