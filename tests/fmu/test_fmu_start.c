/* SPDX-License-Identifier: BSD-2-Clause */
/* The parameter start through the FMI API (the model's side is tests/model/test_start_steady.c):
 * start = 2 (steady) begins in steady continuous flow at the Omega set before the first doStep,
 * at fmi2ExitInitializationMode already, so that the initial outputs a master reads are the
 * steady ones; at Omega = 0 a warning and a start from rest; where no steady angle exists an
 * error that names Omega, after which fmi2Reset makes the instance usable again.
 *
 * Tolerances: flux at x = 0 of the discrete steady state is Omega R^2 / 2 to the rounding of an
 * N-term sum (1e-14 relative, as in the model test); over 2 s of steps the outputs stay within
 * rtol |y| (CVODE holds a fixed point of its right-hand side to its tolerance, default 1e-6). */
#include "fmu_vars.h"
#include "testkit.h"

#include <math.h>
#include <string.h>

static fmu_api api;
static test_log lg;

static fmi2Status set_int(fmi2Component c, const char *name, int v)
{
    const fmi2ValueReference vr = test_vr(name);
    return api.SetInteger(c, &vr, 1, &v);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "start");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    const double R = fmu_param_var(DRUM_P_R)->start, rtol = 1e-6;

    /* steady at 0.3 rad/s */
    fmi2Component c = test_init_mode(&api, "start", &cb);
    CHECK(set_int(c, "start", 2) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.3) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    const double th0 = test_get(&api, c, "theta"), q0 = test_get(&api, c, "flux"), T0 = test_get(&api, c, "torque");
    CHECK(test_get(&api, c, "flowing") == 1.0);
    CHECK_MSG(fabs(q0 / (0.3 * R * R / 2.0) - 1.0) <= 1e-14, "flux %.17g at the start", q0);
    printf("start = steady, Omega = 0.3 rad/s: theta %.12f deg, flux %.17g m2/s, torque %.12g N m at t = 0\n",
           th0 * 180.0 / M_PI, q0, T0);
    double worst = 0.0;
    for (int k = 0; k < 20; k++) {
        CHECK(api.DoStep(c, 0.1 * k, 0.1, fmi2True) == fmi2OK);
        worst = fmax(worst, fabs(test_get(&api, c, "theta") - th0) / (rtol * fabs(th0)));
        worst = fmax(worst, fabs(test_get(&api, c, "torque") - T0) / (rtol * fabs(T0)));
    }
    printf("over 2 s: within %.3g rtol |y| (allowed 1)\n", worst);
    CHECK(worst <= 1.0);

    /* Reset re-arms it; an Omega set after fmi2ExitInitializationMode but before the first
     * doStep is the initial one */
    CHECK(api.Reset(c) == fmi2OK);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(set_int(c, "start", 2) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.1) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.3) == fmi2OK);
    CHECK_MSG(test_get(&api, c, "theta") == th0, "theta %.17g after Omega = 0.3 at t = 0, expected %.17g",
              test_get(&api, c, "theta"), th0);
    CHECK(api.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK);
    api.FreeInstance(c);

    /* Omega = 0: a warning, the pile at rest */
    c = test_init_mode(&api, "start", &cb);
    CHECK(set_int(c, "start", 2) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.0) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2Warning);
    CHECK_MSG(strstr(lg.all, "start = steady at Omega = 0 rad/s") != NULL, "no warning naming Omega = 0: %s", lg.last);
    CHECK(test_get(&api, c, "flowing") == 0.0);
    CHECK(api.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK);
    api.FreeInstance(c);

    /* no steady angle below 86 deg: an error naming Omega, and Reset recovers */
    test_log_clear(&lg);
    c = test_init_mode(&api, "start", &cb);
    CHECK(set_int(c, "start", 2) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 1e4) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2Error);
    CHECK_MSG(strstr(lg.all, "no steady continuous flow at Omega = 10000 rad/s") != NULL, "message: %s", lg.all);
    CHECK(api.Reset(c) == fmi2OK);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(set_int(c, "start", 2) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.3) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    CHECK(test_get(&api, c, "theta") == th0);
    api.FreeInstance(c);
    fmu_api_unload(&api);
    return test_done("start");
}
