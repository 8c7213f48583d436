/* SPDX-License-Identifier: BSD-2-Clause */
/* max_steps bounds the integrator work of one fmi2DoStep, whichever integrator runs. A step of
 * 1e6 s while the pile flows (Omega = 0.3 rad/s from rest: continuous flow from 0.29 s) would
 * take about 1e9 projection steps; with max_steps = 20000 it must return fmi2Discard after at most 20000
 * (the steps output grows by at most max_steps; a step counted by the integrator is the unit of
 * the bound, so nothing else is allowed), with fmi2LastSuccessfulTime at the point reached,
 * strictly after the step's start and before its end, and the outputs finite there. The
 * master then goes on as FMI 2.0 has it after a discard (fmi2DoStep is not allowed in
 * stepFailed): it restores the state it saved before the step and retries with smaller steps,
 * 0.1 s, which must be accepted. Checked with
 * solver = projection and with solver = cvode; CVODE crosses 1e6 s of the steady flow in
 * about 3000 steps (measured 2978, fmi2OK), so it gets max_steps = 1000. Counted, not timed: the wall time is printed
 * for information only. */
#include "testkit.h"

#include <math.h>
#include <time.h>

static fmu_api api;
static test_log lg;

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void run(int solver, int max_steps)
{
    static const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    test_log_init(&lg, "max_steps");
    fmi2Component c = test_init_mode(&api, "max_steps", &cb);
    CHECK(c != NULL);
    if (!c) return;
    CHECK(test_set(&api, c, "Omega", 0.3) == fmi2OK);
    CHECK(test_set(&api, c, "solver", solver) == fmi2OK);
    CHECK(test_set(&api, c, "max_steps", max_steps) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    double t = 0.0;
    for (int k = 0; k < 20; k++, t += 0.1) CHECK(api.DoStep(c, t, 0.1, fmi2True) == fmi2OK);
    const double steps0 = test_get(&api, c, "steps");
    CHECK(test_get(&api, c, "flowing") == 1.0);
    fmi2FMUstate before = NULL;
    CHECK(api.GetFMUstate(c, &before) == fmi2OK);
    const double w0 = wall();
    const fmi2Status st = api.DoStep(c, t, 1e6, fmi2True);
    const double w1 = wall();
    fmi2Real reached = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &reached) == fmi2OK);
    const double grew = test_get(&api, c, "steps") - steps0, theta = test_get(&api, c, "theta");
    const int ok =
        st == fmi2Discard && grew >= 1 && grew <= max_steps && reached > t && reached < t + 1e6 && isfinite(theta);
    printf("%s: solver %d: DoStep(%g, 1e6) returned %d (want %d, discard) after %.0f steps (max_steps %d), "
           "reached t = %.9g s, theta = %.6f rad, %.3f s wall\n",
           ok ? "ok" : "FAIL", solver, t, (int)st, (int)fmi2Discard, grew, max_steps, reached, theta, w1 - w0);
    if (!ok) test_failures++;
    /* back to the step's start, and on with smaller steps */
    CHECK(api.SetFMUstate(c, before) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &before) == fmi2OK);
    double tt = t;
    int good = 1;
    for (int k = 0; k < 10 && good; k++, tt += 0.1) good = api.DoStep(c, tt, 0.1, fmi2True) == fmi2OK;
    fmi2Real after = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &after) == fmi2OK);
    printf("%s: solver %d: restored, 10 steps of 0.1 s %s, t = %.9g s%s%s\n", good ? "ok" : "FAIL", solver,
           good ? "accepted" : "REFUSED", after, good ? "" : ": ", good ? "" : lg.last);
    if (!good) test_failures++;
    api.Terminate(c);
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc < 2 || fmu_api_load(&api, argv[1])) return 2;
    run(2, 20000);
    run(3, 1000);
    return test_done("test_fmu_max_steps");
}
