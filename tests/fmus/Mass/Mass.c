/* Mass: a body owning inertia, with internal viscous damping, for the master's coupling tests. A
 * foreign FMI 2.0 FMU (Model Exchange and Co-Simulation in one binary) in plain C against the
 * official headers:
 *
 *   m*der(v) = F - c*v,  der(x) = v,  x(0) = x0, v(0) = v0
 *
 * m = 20 kg and c = 2000 N.s/m = 2*0.05*sqrt(2e7*20): with the Spring's k = 2e7 N/m that is the
 * damping ratio zeta = c/(2*sqrt(k*m)) = 0.05.
 *
 * Co-Simulation: EXACT integration of each fmi2DoStep(t, h) with the input
 * F(t + s) = F + dF s + d2F s^2/2 + d3F s^3/6, 0 <= s <= h, where dF, d2F, d3F are the input
 * derivatives of F of orders 1 to 3 (fmi2SetRealInputDerivatives; 0 when none was set for this
 * step). With a = c/m, v_inf = F/c (dF = 0) the closed form is
 *   v(h) = v_inf + (v0 - v_inf) e^{-a h},
 *   x(h) = x0 + v_inf h + (v0 - v_inf)(1 - e^{-a h})/a,
 * and with c = 0 its limit v0 + F h/m, x0 + v0 h + F h^2/(2m). Both, and the ramp, are evaluated
 * in the equal form (Duhamel's integral; no cancellation as c -> 0, c = 0 included):
 *   v(h) = v0 e^{-a h} + (F/m) h phi_1(a h) + (dF/m) h^2 phi_2(a h) + (d2F/m) h^3 phi_3(a h)
 *          + (d3F/m) h^4 phi_4(a h)
 *   x(h) = x0 + v0 h phi_1(a h) + (F/m) h^2 phi_2(a h) + (dF/m) h^3 phi_3(a h)
 *          + (d2F/m) h^4 phi_4(a h) + (d3F/m) h^5 phi_5(a h)
 * (phi_k below). Output derivatives (order 1): der(x) = v and der(v) = (F_end - c v)/m, with F_end
 * the input at the end of the last step (F(t + h) of its polynomial). With F = 0 and dF = 0 a step is v := v e^{-a h}: v(t) = v0 e^{-c t/m} to rounding.
 * Input derivatives hold for the next fmi2DoStep only: it resets them to 0 (an input set later with
 * fmi2SetReal alone is then held constant), so the order of fmi2SetReal and
 * fmi2SetRealInputDerivatives before a step does not matter.
 *
 * The fmi2* functions are the shared glue of ../common/fmu_glue.c (what it does and does not:
 * fmu_glue.h); this file is the model. An FMU state copies the states, inputs, input derivatives,
 * parameters and time. Setting x0 (v0) also sets x (v), so the initial unknowns read in
 * Initialization Mode are right.
 *
 * Value references (ModelVariables index = value reference + 1):
 *   0 x, 1 der(x), 2 v, 3 der(v), 4 F, 5 m, 6 c, 7 x0, 8 v0
 * No independent variable "time" is declared: libcosim's FMI Library logs an error for it. */
#include <math.h>

#include "../common/fmu_glue.h"
#include "../common/phis.h"

enum { VR_X, VR_DER_X, VR_V, VR_DER_V, VR_F, VR_M, VR_C, VR_X0, VR_V0, N_VR };

struct Data {
    double x, v, F, dF, d2F, d3F, F_end, m, c, x0, v0;
};

static void defaults(Data *d) {
    d->m = 20;
    d->c = 2000.0;
    d->x0 = 0;
    d->v0 = 0.1;
    d->x = d->x0;
    d->v = d->v0;
    d->F = d->F_end = 0;
    d->dF = d->d2F = d->d3F = 0;
}

static void exit_initialization(Data *d) {
    d->x = d->x0;
    d->v = d->v0;
}

static double der_v(const Data *d) { return (d->F - d->c * d->v) / d->m; }

static ModelStatus get_real(Instance *i, fmi2ValueReference vr, fmi2Real *value) {
    const Data *d = i->d;
    switch (vr) {
    case VR_X: *value = d->x; break;
    case VR_DER_X: *value = d->v; break;
    case VR_V: *value = d->v; break;
    case VR_DER_V: *value = der_v(d); break;
    case VR_F: *value = d->F; break;
    case VR_M: *value = d->m; break;
    case VR_C: *value = d->c; break;
    case VR_X0: *value = d->x0; break;
    case VR_V0: *value = d->v0; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

static ModelStatus set_real(Instance *i, fmi2ValueReference vr, fmi2Real value) {
    Data *d = i->d;
    switch (vr) {
    case VR_F: d->F = d->F_end = value; break;
    case VR_M: return set_checked(i, value > 0, "m", "> 0", value, &d->m);
    case VR_C: return set_checked(i, value >= 0, "c", ">= 0", value, &d->c);
    case VR_X0: d->x = d->x0 = value; break;
    case VR_V0: d->v = d->v0 = value; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

/* The only input with derivatives: F (value reference 4), orders 1 to 3. */
static fmi2Real *input_derivative(Instance *i, fmi2ValueReference vr, int order) {
    fmi2Real *ders[] = {&i->d->dF, &i->d->d2F, &i->d->d3F};
    return vr == VR_F && order >= 1 && order <= 3 ? ders[order - 1] : NULL;
}

static ModelStatus output_derivative(Instance *i, fmi2ValueReference vr, fmi2Real *value) {
    const Data *d = i->d;
    switch (vr) {
    case VR_X: *value = d->v; break;
    case VR_V: *value = (d->F_end - d->c * d->v) / d->m; break;
    default: return MODEL_UNKNOWN_VR;
    }
    return MODEL_OK;
}

static void get_states(const Data *d, fmi2Real x[]) {
    x[0] = d->x;
    x[1] = d->v;
}
static void set_states(Data *d, const fmi2Real x[]) {
    d->x = x[0];
    d->v = x[1];
}
static void get_derivatives(const Data *d, fmi2Real dx[]) {
    dx[0] = d->v;
    dx[1] = der_v(d);
}

static fmi2Status do_step(Instance *i, fmi2Real t, fmi2Real h) {
    Data *d = i->d;
    const double a = d->c / d->m, f0 = d->F / d->m, f1 = d->dF / d->m, f2 = d->d2F / d->m,
                 f3 = d->d3F / d->m;
    double phi[PHIS], x, v;
    (void)t;
    if (!step_size_ok(i, h)) return fmi2Error;
    phis(a * h, phi);
    x = d->x + h * (d->v * phi[0] + h * (f0 * phi[1] + h * (f1 * phi[2] + h * (f2 * phi[3] + h * f3 * phi[4]))));
    v = d->v * exp(-a * h) + h * (f0 * phi[0] + h * (f1 * phi[1] + h * (f2 * phi[2] + h * f3 * phi[3])));
    d->x = x;
    d->v = v;
    d->F_end = d->F + h * (d->dF + h * (d->d2F / 2 + h * d->d3F / 6));
    d->dF = d->d2F = d->d3F = 0;
    return fmi2OK;
}

const Model model = {
    .name = "Mass",
    .guid = "{57b3a490-0440-410b-b9d9-b85e7a3491a2}",
    .data_size = sizeof(Data),
    .n_states = 2,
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
