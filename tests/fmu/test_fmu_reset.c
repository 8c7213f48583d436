/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2Reset brings back the start values of modelDescription.xml and the instantiated
 * state, from any state, and a run after it is the run of a fresh instance. */
#include "testkit.h"
#include "fmu_vars.h"

#include <math.h>
#include <string.h>

enum { STEPS = 100 };
static const double H = 0.1;
static fmu_api api;
static test_log lg;

static void run(fmi2Component c, double omega, double out[STEPS])
{
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    if (!isnan(omega)) CHECK(test_set(&api, c, "Omega", omega) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    for (int k = 0; k < STEPS; k++) {
        CHECK(api.DoStep(c, k * H, H, fmi2True) == fmi2OK);
        out[k] = test_get(&api, c, "theta");
    }
}

static void all_at_start(fmi2Component c)
{
    for (int i = 0; i < fmu_var_count; i++) {
        const fmu_var *v = &fmu_vars[i];
        if (v->causality != FMU_PARAMETER && v->causality != FMU_INPUT) continue;
        double x = test_get(&api, c, v->name);
        CHECK_MSG(x == v->start, "%s = %.17g after reset, start is %.17g", v->name, x, v->start);
    }
}

/* Changes every parameter to another valid value (as a set: ExitInitializationMode passes). */
static void change_everything(fmi2Component c)
{
    CHECK(test_set(&api, c, "R", 0.069) == fmi2OK);
    CHECK(test_set(&api, c, "W", 0.056) == fmi2OK);
    CHECK(test_set(&api, c, "d", 0.002) == fmi2OK);
    CHECK(test_set(&api, c, "theta1", 0.40) == fmi2OK);
    CHECK(test_set(&api, c, "theta2", 0.70) == fmi2OK);
    CHECK(test_set(&api, c, "I0", 0.3) == fmi2OK);
    CHECK(test_set(&api, c, "mu_w", 0.1) == fmi2OK);
    CHECK(test_set(&api, c, "theta_start", 0.62) == fmi2OK);
    CHECK(test_set(&api, c, "theta_0", 0.3) == fmi2OK);
    CHECK(test_set(&api, c, "g", 9.80665) == fmi2OK);
    CHECK(test_set(&api, c, "rho_b", 1600) == fmi2OK);
    CHECK(test_set(&api, c, "N", 100) == fmi2OK);
    CHECK(test_set(&api, c, "rtol", 1e-7) == fmi2OK);
    CHECK(test_set(&api, c, "u_reg", 2e-5) == fmi2OK);
    CHECK(test_set(&api, c, "max_steps", 10000) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", -0.04) == fmi2OK);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "reset");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);

    double fresh[STEPS], after[STEPS];
    fmi2Component ref = test_instantiate(&api, "reset", &cb, 0);
    run(ref, NAN, fresh);
    api.FreeInstance(ref);

    fmi2Component c = test_init_mode(&api, "reset", &cb);
    change_everything(c);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    for (int k = 0; k < 10; k++) CHECK(api.DoStep(c, k * H, H, fmi2True) == fmi2OK);

    /* from stepComplete */
    CHECK(api.Reset(c) == fmi2OK);
    CHECK(api.DoStep(c, 0.0, H, fmi2True) == fmi2Error); /* instantiated: not yet */
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    all_at_start(c);
    CHECK(test_get(&api, c, "theta") == fmu_param_var(DRUM_P_theta_0)->start);
    CHECK(test_get(&api, c, "avalanches") == 0);

    /* from initializationMode, with values changed, then a run equals the fresh run */
    change_everything(c);
    CHECK(api.Reset(c) == fmi2OK);
    run(c, NAN, after);
    CHECK(memcmp(fresh, after, sizeof fresh) == 0);

    /* from terminated */
    CHECK(api.Terminate(c) == fmi2OK);
    CHECK(api.Reset(c) == fmi2OK);
    run(c, NAN, after);
    CHECK(memcmp(fresh, after, sizeof fresh) == 0);

    /* the start time of a previous run does not survive either */
    CHECK(api.Reset(c) == fmi2OK);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 5.0, fmi2False, 0) == fmi2OK);
    CHECK(api.Reset(c) == fmi2OK);
    run(c, NAN, after);
    CHECK(memcmp(fresh, after, sizeof fresh) == 0);

    api.FreeInstance(c);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_reset");
}
