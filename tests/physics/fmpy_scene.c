/* SPDX-License-Identifier: BSD-2-Clause */
/* The host side of test_phys_fmpy.py: runs an Omega(t) scene through fmu_testkit exactly as
 * fmpy 0.3.32's simulate_fmu runs a co-simulation FMU, and writes time, the Omega applied
 * during the step that ends at that time, and the outputs, one row per communication point.
 *
 * What is replicated (fmpy/simulation.py, simulateCS and Input):
 *  - SetupExperiment(toleranceDefined = false, startTime, stopTimeDefined = true, stopTime),
 *    EnterInitializationMode, inputs applied at startTime, ExitInitializationMode;
 *  - the time grid t_n = start + n * interval (not an accumulated sum), step t_{n+1} - t_n,
 *    currentCommunicationPoint t_n;
 *  - before each step, Input.apply(t_n, after_event = True): searchsorted(side = left) on the
 *    table's times, hold the first/last value outside the table, at a repeated time row
 *    (math.isclose, rel_tol 1e-9) the value after the event, otherwise linear interpolation
 *    computed as fmpy does: w0 = (t1 - t)/(t1 - t0), w1 = 1 - w0, v = w0 v0 + w1 v1 (built with
 *    -ffp-contract=off, so no fused multiply-add where numpy has none).
 * The model rebuilds its solver whenever Omega's value changes, so an input that differed
 * in the last bit would show; the Python side compares the Omega columns bit for bit.
 *
 * Usage: fmpy_scene RotatingDrum.so out.csv start stop interval t0:v0 t1:v1 ... */
#include "phys.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_ROWS = 64 };
static double tt[MAX_ROWS], vv[MAX_ROWS];
static int nrows;

static int isclose(double a, double b) { return a == b || fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)); }

static double input_at(double time)
{
    if (nrows < 2) return vv[0];
    int i0 = 0; /* numpy.searchsorted, side = left: first index with t[i] >= time */
    while (i0 < nrows && tt[i0] < time) i0++;
    if (i0 == 0) return vv[0];
    if (i0 == nrows) return vv[nrows - 1];
    if (isclose(time, tt[i0]) && i0 < nrows - 1 && isclose(tt[i0], tt[i0 + 1])) {
        while (i0 < nrows - 1 && isclose(tt[i0], tt[i0 + 1])) i0++; /* after_event */
        return vv[i0];
    }
    i0 -= 1;
    const double t0 = tt[i0], t1 = tt[i0 + 1];
    const double w0 = (t1 - time) / (t1 - t0);
    const double w1 = 1.0 - w0;
    return w0 * vv[i0] + w1 * vv[i0 + 1];
}

int main(int argc, char **argv)
{
    if (argc < 7) {
        fprintf(stderr, "usage: %s RotatingDrum.so out.csv start stop interval t:v...\n", argv[0]);
        return 2;
    }
    fmu_api api;
    if (fmu_api_load(&api, argv[1])) return 2;
    const double start = atof(argv[3]), stop = atof(argv[4]), interval = atof(argv[5]);
    for (int i = 6; i < argc && nrows < MAX_ROWS; i++) {
        char *colon = strchr(argv[i], ':');
        if (!colon) return 2;
        tt[nrows] = strtod(argv[i], NULL);
        vv[nrows++] = strtod(colon + 1, NULL);
    }
    FILE *out = fopen(argv[2], "w");
    if (!out) return 2;
    static test_log lg;
    test_log_init(&lg, "fmpy_scene");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    fmi2Component c = test_instantiate(&api, "fmpy_scene", &cb, 0);
    CHECK(c != NULL);
    if (!c) return test_done("fmpy_scene");
    const fmi2ValueReference vr_omega = test_vr("Omega");
    const char *names[] = {"theta", "theta_dot", "flux", "flowing", "avalanches"};
    enum { NOUT = 5 };
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, start, fmi2True, stop) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    double om = input_at(start);
    CHECK(api.SetReal(c, &vr_omega, 1, &om) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);

    fprintf(out, "time,Omega");
    for (int i = 0; i < NOUT; i++) fprintf(out, ",%s", names[i]);
    fputc('\n', out);
    double time = start;
    long n_steps = 0;
    for (;;) {
        /* one row: Omega as the FMU holds it (fmpy's recorder reads it the same way) */
        double omega_now = test_get(&api, c, "Omega");
        fprintf(out, "%.17g,%.17g", time, omega_now);
        for (int i = 0; i < NOUT; i++) fprintf(out, ",%.17g", test_get(&api, c, names[i]));
        fputc('\n', out);
        if (time > stop || isclose(time, stop)) break;
        const double next = start + (double)(n_steps + 1) * interval;
        om = input_at(time);
        CHECK(api.SetReal(c, &vr_omega, 1, &om) == fmi2OK);
        fmi2Status st = api.DoStep(c, time, next - time, fmi2True);
        CHECK_MSG(st == fmi2OK, "DoStep(%.17g) returned %d: %s", time, (int)st, lg.last);
        if (st != fmi2OK) break;
        time = next;
        n_steps++;
    }
    fclose(out);
    CHECK_MSG(lg.errors == 0, "the FMU logged %d errors: %s", lg.errors, lg.last);
    api.Terminate(c);
    api.FreeInstance(c);
    fmu_api_unload(&api);
    return test_done("fmpy_scene");
}
