/* Lag: a first-order lag for the master's coupling tests. A foreign FMI 2.0 FMU (Model Exchange
 * and Co-Simulation in one binary) in plain C against the official headers:
 *
 *   der(x) = (u - x)/T,  x(0) = x0     (T = 0.05 s, x0 = 0)
 *
 * Input u, output x (the state: no direct feedthrough). Co-Simulation: EXACT over each
 * fmi2DoStep(t, h) with u(t + s) = u + du*s, where du is the order-1 input derivative of u (0 when
 * none was set for this step). With u held (du = 0):
 *   x(h) = u + (x - u) e^{-h/T}.
 * For the ramp, x_p(s) = u + du*(s - T) is a particular solution (x_p' = du and
 * (u + du*s - x_p)/T = du*T/T = du), the homogeneous one is C e^{-s/T}, and x(0) = x fixes
 * C = x - x_p(0) = x - u + du*T:
 *   x(h) = u + du*(h - T) + (x - u + du*T) e^{-h/T}.
 * Evaluated in the equal form (Duhamel's integral; no cancellation for h << T), z = h/T:
 *   x(h) = x e^{-z} + z (u phi_1(z) + du h phi_2(z))
 * (phi_k below; z phi_1(z) = 1 - e^{-z}, z^2 phi_2(z) = z - 1 + e^{-z}). Input derivatives hold
 * for the next fmi2DoStep only: it resets them to 0, so the order of fmi2SetReal and
 * fmi2SetRealInputDerivatives before a step does not matter.
 *
 * The fmi2* functions are the shared glue of ../common/fmu_glue.c (what it does and does not:
 * fmu_glue.h); this file is the model. Setting x0 also sets x.
 *
 * Value references (ModelVariables index = value reference + 1):
 *   0 x, 1 der(x), 2 u, 3 T, 4 x0
 * No independent variable "time" is declared: libcosim's FMI Library logs an error for it. */
#include <math.h>

#include "../common/fmu_glue.h"
#include "../common/phis.h"

enum { VR_X, VR_DER_X, VR_U, VR_T, VR_X0, N_VR };

struct Data {
    double x, u, du, T, x0;
};

static void defaults(Data *d) {
    d->T = 0.05;
    d->x0 = 0;
    d->x = d->x0;
    d->u = 0;
    d->du = 0;
}

static void exit_initialization(Data *d) { d->x = d->x0; }

static double der_x(const Data *d) { return (d->u - d->x) / d->T; }

static ModelStatus get_real(Instance *i, fmi2ValueReference vr, fmi2Real *value) {
    const Data *d = i->d;
    switch (vr) {
    case VR_X: *value = d->x; break;
    case VR_DER_X: *value = der_x(d); break;
    case VR_U: *value = d->u; break;
    case VR_T: *value = d->T; break;
    case VR_X0: *value = d->x0; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

static ModelStatus set_real(Instance *i, fmi2ValueReference vr, fmi2Real value) {
    Data *d = i->d;
    switch (vr) {
    case VR_U: d->u = value; break;
    case VR_T: return set_checked(i, value > 0, "T", "> 0", value, &d->T);
    case VR_X0: d->x = d->x0 = value; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

/* The only input: u (value reference 2). */
static fmi2Real *input_derivative(Instance *i, fmi2ValueReference vr, int order) {
    return vr == VR_U && order == 1 ? &i->d->du : NULL;
}

static void get_states(const Data *d, fmi2Real x[]) { x[0] = d->x; }
static void set_states(Data *d, const fmi2Real x[]) { d->x = x[0]; }
static void get_derivatives(const Data *d, fmi2Real dx[]) { dx[0] = der_x(d); }

static fmi2Status do_step(Instance *i, fmi2Real t, fmi2Real h) {
    Data *d = i->d;
    const double z = h / d->T;
    double phi[PHIS];
    (void)t;
    if (!step_size_ok(i, h)) return fmi2Error;
    phis(z, phi);
    d->x = d->x * exp(-z) + z * (d->u * phi[0] + d->du * h * phi[1]);
    d->du = 0;
    return fmi2OK;
}

const Model model = {
    .name = "Lag",
    .guid = "{1e2df8a3-e81b-47cb-b617-99e2c85db5a0}",
    .data_size = sizeof(Data),
    .n_states = 1,
    .defaults = defaults,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .set_real = set_real,
    .input_derivative = input_derivative,
    .max_input_order = 1,
    .do_step = do_step,
    .get_states = get_states,
    .set_states = set_states,
    .get_derivatives = get_derivatives,
};
