/* The floor of a co-simulation master's per-step cost: a bare C loop over N Dahlquist CS
 * instances (dlopen'ed), each step fmi2DoStep on every instance and then fmi2GetReal of x on
 * every instance, H = 1e-3. Nothing is connected. Best of 7 repetitions, each on fresh instances.
 * Usage: bare_loop <Dahlquist.so> <instances> [steps = 100000] [guid]
 * Prints: bare_c instances=N steps=S ns_per_fmu_step=X
 * Build: gcc -std=c99 -D_POSIX_C_SOURCE=200809L -O2 -Wall -Wextra -Werror -I<fmpy/c-code>
 *        bare_loop.c -o bare_loop -ldl */
#include "bench_host.h"

#define DAHLQUIST_GUID "{a5f2520a-4b53-4ebd-8c10-df7db49a4e85}" /* tests/fmus/Dahlquist */
#define VR_X 0
#define H 1e-3

int main(int argc, char **argv) {
    Fmi2 fmi;
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    const fmi2ValueReference vr = VR_X;
    fmi2Component c[64];
    double best = 1e300, sum = 0;
    int n, steps, rep, i, s;
    const char *guid;

    if (argc < 3) {
        fprintf(stderr, "usage: %s <Dahlquist.so> <instances> [steps] [guid]\n", argv[0]);
        return 2;
    }
    n = atoi(argv[2]);
    steps = argc > 3 ? atoi(argv[3]) : 100000;
    guid = argc > 4 ? argv[4] : DAHLQUIST_GUID;
    if (n < 1 || n > 64 || steps < 1) {
        fprintf(stderr, "instances must be 1..64 and steps >= 1\n");
        return 2;
    }
    fmi = load_fmi2(argv[1]);

    for (rep = 0; rep < 7; rep++) {
        double t0, dt;
        for (i = 0; i < n; i++) {
            char name[16];
            snprintf(name, sizeof name, "d%d", i);
            c[i] = fmi.instantiate(name, fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False);
            if (!c[i] || fmi.setupExperiment(c[i], fmi2False, 0, 0, fmi2False, 0) != fmi2OK ||
                fmi.enterInitializationMode(c[i]) != fmi2OK || fmi.exitInitializationMode(c[i]) != fmi2OK) {
                fprintf(stderr, "cannot instantiate/initialize instance %d\n", i);
                return 1;
            }
        }
        t0 = now();
        for (s = 0; s < steps; s++) {
            const double t = s * H;
            for (i = 0; i < n; i++)
                if (fmi.doStep(c[i], t, H, fmi2True) != fmi2OK) {
                    fprintf(stderr, "fmi2DoStep failed at t = %g\n", t);
                    return 1;
                }
            for (i = 0; i < n; i++) {
                double x;
                fmi.getReal(c[i], &vr, 1, &x);
                sum += x;
            }
        }
        dt = now() - t0;
        if (dt < best) best = dt;
        for (i = 0; i < n; i++) {
            fmi.terminate(c[i]);
            fmi.freeInstance(c[i]);
        }
    }
    /* sum keeps the getReal calls observable; every x is in (0, 1] */
    if (!(sum > 0)) return 1;
    printf("bare_c instances=%d steps=%d ns_per_fmu_step=%.1f\n", n, steps, best * 1e9 / ((double)steps * n));
    dlclose(fmi.lib);
    return 0;
}
