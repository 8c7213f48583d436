/* SPDX-License-Identifier: BSD-2-Clause */
/* ModelStructure/Outputs declares that of the outputs only theta_dot depends on the input Omega
 * directly, with the constant factor 1 (theta_dot = Omega - F / M2, docs/model.md section 3);
 * theta, flux, torque, flowing, avalanches, theta_stop, depth and inertia follow from the state
 * alone. A master that looks for algebraic loops relies on it, so this holds the FMU to it: from
 * one saved state (fmi2GetFMUstate), Omega is set to a and the outputs read, then the state is
 * restored, Omega set to b and the outputs read again, with no doStep between. The state-only
 * outputs must agree to the bit; theta_dot must differ by a - b, up to the rounding of
 * Omega - F / M2 (one subtraction each, so within 2 ulp of the larger of |a|, |b|, |theta_dot|).
 *
 * Three states: at rest; mid-avalanche inside a step of the projection stepper, where a change
 * of Omega first settles the step to the current time with the old rate (src/drum.c,
 * drum_set_omega), the same for any new value; and continuous flow under CVODE. a and b both
 * differ from the Omega of the run, so both readings see the same settling, whose own size (the
 * outputs after a change against before it, the interpolation error of the step) is printed. */
#include "testkit.h"

#include <float.h>
#include <math.h>

static fmu_api api;
static test_log lg;

static const char *const state_only[] = {"theta",      "flux",       "torque", "flowing",
                                         "avalanches", "theta_stop", "depth",  "inertia"};
enum { NS = sizeof state_only / sizeof state_only[0] };

static void read_all(fmi2Component c, double y[NS], double *theta_dot)
{
    for (int i = 0; i < NS; i++) y[i] = test_get(&api, c, state_only[i]);
    *theta_dot = test_get(&api, c, "theta_dot");
}

static void probe(fmi2Component c, const char *what, double omega_run)
{
    double y0[NS], ya[NS], yb[NS], td0, tda, tdb;
    read_all(c, y0, &td0);
    fmi2FMUstate st = NULL;
    CHECK(api.GetFMUstate(c, &st) == fmi2OK);
    const double a = 1.5 * omega_run + 0.01, b = 0.5 * omega_run - 0.02;
    CHECK(test_set(&api, c, "Omega", a) == fmi2OK);
    read_all(c, ya, &tda);
    CHECK(api.SetFMUstate(c, st) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", b) == fmi2OK);
    read_all(c, yb, &tdb);
    double settle = 0.0;
    for (int i = 0; i < NS; i++) {
        CHECK_MSG(ya[i] == yb[i], "%s: %s = %.17g with Omega = %g but %.17g with Omega = %g", what, state_only[i],
                  ya[i], a, yb[i], b);
        if (y0[i] != 0.0) settle = fmax(settle, fabs(ya[i] / y0[i] - 1.0));
    }
    const double scale = fmax(fmax(fabs(a), fabs(b)), fmax(fabs(tda), fabs(tdb)));
    const double off = fabs((tda - tdb) - (a - b));
    CHECK_MSG(off <= 2.0 * DBL_EPSILON * scale, "%s: theta_dot moved by %.17g for an Omega step of %.17g", what,
              tda - tdb, a - b);
    printf("%s: theta_dot %.6g -> %.6g for Omega %.6g -> %.6g (off %.2e); state-only outputs identical; "
           "a change of Omega itself moved them by %.2e relative\n",
           what, tda, tdb, a, b, off, settle);
    CHECK(api.SetFMUstate(c, st) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", omega_run) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &st) == fmi2OK);
}

static void run_to(fmi2Component c, double *t, double t_end, double h)
{
    while (*t < t_end - 1e-12) {
        CHECK(api.DoStep(c, *t, h, fmi2True) == fmi2OK);
        *t += h;
    }
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "feedthrough");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);

    /* at rest, then mid-avalanche: release at 0.0873 / 0.02 = 4.36 s, flowing for 0.53 s */
    fmi2Component c = test_init_mode(&api, "feedthrough", &cb);
    CHECK(c != NULL);
    CHECK(test_set(&api, c, "Omega", 0.02) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    double t = 0.0;
    run_to(c, &t, 1.0, 0.01);
    CHECK(test_get(&api, c, "flowing") == 0.0);
    probe(c, "at rest", 0.02);
    run_to(c, &t, 4.6, 0.001);
    CHECK(test_get(&api, c, "flowing") == 1.0);
    probe(c, "avalanche (projection)", 0.02);
    api.FreeInstance(c);

    /* continuous flow at 0.3 rad/s, CVODE after the dwell */
    c = test_init_mode(&api, "feedthrough", &cb);
    CHECK(test_set(&api, c, "Omega", 0.3) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    t = 0.0;
    run_to(c, &t, 20.0, 0.05);
    CHECK(test_get(&api, c, "flowing") == 1.0);
    probe(c, "continuous flow (cvode)", 0.3);
    api.FreeInstance(c);
    fmu_api_unload(&api);
    return test_done("feedthrough");
}
