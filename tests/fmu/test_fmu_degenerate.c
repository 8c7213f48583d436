/* SPDX-License-Identifier: BSD-2-Clause */
/* Parameters each inside its range whose arithmetic degenerates as a set: a radius so small
 * that the grid's second moment sum x_i^2 dx underflows (theta_dot = 0/0), a wall friction
 * mu_w / W that underflows to 0 (an infinite layer depth). fmi2ExitInitializationMode refuses
 * them with fmi2Error and a message naming the parameters, the instance stays in
 * initialization mode and takes a corrected value; no output is ever read as NaN or Inf with
 * fmi2OK, neither then nor at a radius just above the bound, stepped until the model gives up. */
#include "testkit.h"
#include "fmu_vars.h"

#include <float.h>
#include <math.h>
#include <string.h>

static fmu_api api;
static test_log lg;

/* Every output and local variable, read one by one: finite, or not fmi2OK. */
static int outputs_finite_or_refused(fmi2Component c, const char *when)
{
    int bad = 0;
    for (int i = 0; i < fmu_var_count; i++) {
        const fmu_var *v = &fmu_vars[i];
        if ((v->causality != FMU_OUTPUT && v->causality != FMU_LOCAL) || v->type != FMU_REAL) continue;
        fmi2Real x = 0.0;
        const fmi2Status st = api.GetReal(c, &v->vr, 1, &x);
        if (st == fmi2OK && !isfinite(x)) {
            fprintf(stderr, "%s: %s = %g returned with fmi2OK\n", when, v->name, x);
            bad++;
        }
    }
    CHECK_MSG(bad == 0, "%s: %d non-finite outputs with fmi2OK", when, bad);
    return bad == 0;
}

static void refused_at_exit(const fmi2CallbackFunctions *cb, const char *name, double value, const char *name2,
                            double value2, const char *needle)
{
    fmi2Component c = test_init_mode(&api, "degenerate", cb);
    CHECK(test_set(&api, c, "Omega", 0.1) == fmi2OK);
    CHECK(test_set(&api, c, name, value) == fmi2OK);
    if (name2) CHECK(test_set(&api, c, name2, value2) == fmi2OK);
    outputs_finite_or_refused(c, "initialization mode");
    const int errors = lg.errors;
    const fmi2Status st = api.ExitInitializationMode(c);
    CHECK_MSG(st == fmi2Error, "%s = %g: fmi2ExitInitializationMode returned %d", name, value, (int)st);
    CHECK_MSG(lg.errors == errors + 1 && strstr(lg.last, needle) && strstr(lg.last, name),
              "%s = %g: logged \"%s\", expected \"%s\"", name, value, lg.last, needle);
    /* still in initialization mode, with the values as set, and correctable */
    CHECK(test_get(&api, c, name) == value);
    const fmu_var *v = NULL;
    for (int i = 0; i < fmu_var_count; i++)
        if (strcmp(fmu_vars[i].name, name) == 0) v = &fmu_vars[i];
    CHECK(v && test_set(&api, c, name, v->start) == fmi2OK);
    if (st != fmi2Error) { /* the degenerate set went through: show what stepping it gives */
        for (int k = 0; k < 20 && api.DoStep(c, 0.1 * k, 0.1, fmi2True) <= fmi2Warning; k++)
            outputs_finite_or_refused(c, "stepping a degenerate set");
        outputs_finite_or_refused(c, "after the last step");
    } else {
        CHECK(api.ExitInitializationMode(c) == fmi2OK);
        CHECK(api.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK);
    }
    api.FreeInstance(c);
}

/* Just above the bound the set is accepted; whatever the steps return, no NaN passes as OK. */
static void above_the_bound(const fmi2CallbackFunctions *cb, double R)
{
    fmi2Component c = test_init_mode(&api, "degenerate", cb);
    CHECK(test_set(&api, c, "Omega", 0.1) == fmi2OK);
    CHECK(test_set(&api, c, "R", R) == fmi2OK);
    CHECK(test_set(&api, c, "W", R) == fmi2OK);
    CHECK_MSG(api.ExitInitializationMode(c) <= fmi2Warning, "R = %g refused at exit", R);
    outputs_finite_or_refused(c, "R just above the bound, at t = 0");
    fmi2Status st = fmi2OK;
    for (int k = 0; k < 20 && st <= fmi2Warning; k++) {
        st = api.DoStep(c, 0.1 * k, 0.1, fmi2True);
        outputs_finite_or_refused(c, "R just above the bound, stepping");
    }
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "degenerate");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    refused_at_exit(&cb, "R", 1e-110, NULL, 0.0, "underflows");
    refused_at_exit(&cb, "R", 1e-102, "N", 100000, "underflows");
    refused_at_exit(&cb, "mu_w", DBL_TRUE_MIN, NULL, 0.0, "underflows");
    above_the_bound(&cb, 1e-100);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_degenerate");
}
