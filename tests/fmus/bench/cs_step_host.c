/* The co-simulation step of the `cs_step` bench's C ABI rows, run on a shipped FMU binary (the
 * cdylib a user's tool loads) by a bare C host: set the inputs, fmi2DoStep (H = 1 ms), read one
 * output, `steps` times; best of `reps` repetitions, each on a fresh instance. The inputs are the
 * bench's motions (tests/common/motions.rs), read from a table of one 2 s period as the bench does.
 * Usage: cs_step_host <lib.so> <pid|cylinder> <guid> <vr_in1,vr_in2[,vr_in3]> <vr_out>
 *                     [param_vr=value,... or - for none] [steps = 100000] [reps = 5]
 * Prints: cdylib <model>: <us> us per step (best of <reps> x <steps>), last output <y>
 * The best of the repetitions, each a fresh instance: criterion's rows report the median of
 * samples on one long-lived instance instead.
 * Build and run: bash ci/bench_cdylib.sh (gcc with cs_step_host.flags: -O2 -fno-builtin, so that
 * the table's sin and cos are the C library's; it also builds the FMU binaries and passes the GUIDs
 * and value references from modelDescription/). */
#include <math.h>
#include <string.h>

#include "bench_host.h"

#define H 1e-3
#define ROWS 2000
#define TWO_PI 6.283185307179586

/* A value reference or a count: the whole of `text` a decimal integer in [min, max], else exit. */
static long integer(const char *text, long min, long max, const char *what) {
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < min || v > max) {
        fprintf(stderr, "%s = \"%s\" is not an integer in [%ld, %ld]\n", what, text, min, max);
        exit(2);
    }
    return v;
}

/* The bench's inputs at time t: PID setpoint sin(2 pi t) and measurement 0.1; cylinder valve
 * command 0.5 sin(4 pi t), rod position 25 mm + 10 mm sin(2 pi t) and its velocity. */
static int motion(const char *model, double t, double *u) {
    if (strcmp(model, "pid") == 0) {
        u[0] = sin(TWO_PI * t);
        u[1] = 0.1;
        return 2;
    }
    if (strcmp(model, "cylinder") == 0) {
        u[0] = 0.5 * sin(2 * TWO_PI * t);
        u[1] = 0.025 + 0.01 * sin(TWO_PI * t);
        u[2] = 0.01 * TWO_PI * cos(TWO_PI * t);
        return 3;
    }
    return 0;
}

int main(int argc, char **argv) {
    Fmi2 fmi;
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    static double table[ROWS][3];
    fmi2ValueReference inputs[3], output, param_vrs[16];
    double param_values[16], best = 1e300, y = 0;
    int n_inputs = 0, n_params = 0, steps, reps, k, r, s, row;
    char *list, *item;

    if (argc < 6) {
        fprintf(stderr, "usage: %s <lib.so> <pid|cylinder> <guid> <vr_in,...> <vr_out> [vr=value,... or -] "
                "[steps] [reps]\n", argv[0]);
        return 2;
    }
    for (list = argv[4], item = strtok(list, ","); item; item = strtok(NULL, ",")) {
        if (n_inputs == 3) {
            fprintf(stderr, "more than 3 inputs\n");
            return 2;
        }
        inputs[n_inputs++] = (fmi2ValueReference)integer(item, 0, 0xffffffffL, "input value reference");
    }
    output = (fmi2ValueReference)integer(argv[5], 0, 0xffffffffL, "output value reference");
    if (argc > 6 && strcmp(argv[6], "-") != 0)
        for (item = strtok(argv[6], ","); item; item = strtok(NULL, ",")) {
            char *eq = strchr(item, '='), *end;
            if (!eq || n_params == 16) {
                fprintf(stderr, "parameter %s is not vr=value, or more than 16 parameters\n", item);
                return 2;
            }
            *eq = '\0';
            param_vrs[n_params] = (fmi2ValueReference)integer(item, 0, 0xffffffffL, "parameter value reference");
            param_values[n_params] = strtod(eq + 1, &end);
            if (end == eq + 1 || *end != '\0') {
                fprintf(stderr, "parameter value \"%s\" is not a number\n", eq + 1);
                return 2;
            }
            n_params++;
        }
    steps = argc > 7 ? (int)integer(argv[7], 1, 1000000000L, "steps") : 100000;
    reps = argc > 8 ? (int)integer(argv[8], 1, 1000, "reps") : 5;
    for (k = 0; k < ROWS; k++)
        if (n_inputs == 0 || motion(argv[2], k * H, table[k]) != n_inputs) {
            fprintf(stderr, "model %s does not take %d inputs (pid takes 2, cylinder 3)\n", argv[2], n_inputs);
            return 2;
        }
    fmi = load_fmi2(argv[1]);

    for (r = 0; r < reps; r++) {
        double t0, dt;
        fmi2Component c = fmi.instantiate(argv[2], fmi2CoSimulation, argv[3], NULL, &cb, fmi2False, fmi2False);
        if (!c || fmi.setupExperiment(c, fmi2False, 0, 0, fmi2False, 0) != fmi2OK ||
            (n_params && fmi.setReal(c, param_vrs, n_params, param_values) != fmi2OK) ||
            fmi.setReal(c, inputs, n_inputs, table[0]) != fmi2OK || fmi.enterInitializationMode(c) != fmi2OK ||
            fmi.exitInitializationMode(c) != fmi2OK) {
            fprintf(stderr, "cannot instantiate/initialize %s\n", argv[2]);
            return 1;
        }
        t0 = now();
        for (s = 0, row = 0; s < steps; s++, row = row + 1 == ROWS ? 0 : row + 1) {
            if (fmi.setReal(c, inputs, n_inputs, table[row]) != fmi2OK || fmi.doStep(c, s * H, H, fmi2True) != fmi2OK ||
                fmi.getReal(c, &output, 1, &y) != fmi2OK) {
                fprintf(stderr, "the step at t = %g failed\n", s * H);
                return 1;
            }
        }
        dt = (now() - t0) / steps;
        if (dt < best) best = dt;
        fmi.freeInstance(c);
    }
    if (!isfinite(y)) return 1;
    printf("cdylib %s: %.3f us per step (best of %d x %d), last output %.17g\n", argv[2], best * 1e6, reps, steps, y);
    dlclose(fmi.lib);
    return 0;
}
