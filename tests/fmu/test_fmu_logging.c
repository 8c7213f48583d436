/* SPDX-License-Identifier: BSD-2-Clause */
/* Log categories: optional messages appear only for the categories switched on (at
 * instantiation or by fmi2SetDebugLogging), warnings and errors always. And a step the
 * solver cannot finish: fmi2Discard, state stepFailed, the last successful time reported. */
#include "testkit.h"

#include <math.h>
#include <string.h>

static fmu_api api;
static test_log lg;

static int count_category(const char *category)
{
    int n = 0;
    char key[64];
    snprintf(key, sizeof key, " %s: ", category);
    for (const char *p = lg.all; (p = strstr(p, key)); p++) n++;
    return n;
}

static void run_to(fmi2Component c, double *t, double t_end)
{
    for (; *t < t_end - 1e-9; *t += 0.25) CHECK(api.DoStep(c, *t, 0.25, fmi2True) == fmi2OK);
}

static void categories(const fmi2CallbackFunctions *cb)
{
    /* loggingOn = false: a normal run logs nothing at all. */
    fmi2Component c = test_init_mode(&api, "log", cb);
    CHECK(test_set(&api, c, "Omega", 0.05) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    double t = 0.0;
    test_log_clear(&lg);
    run_to(c, &t, 2.0); /* a release at about 1.7 s */
    CHECK_MSG(lg.count == 0, "logged with logging off:\n%s", lg.all);

    /* Errors still get through. */
    CHECK(api.DoStep(c, t + 1.0, 0.25, fmi2True) == fmi2Error);
    CHECK(lg.errors == 1 && count_category("logStatusError") == 1);

    /* Only the calls. */
    const char *calls = "logFmiCalls";
    CHECK(api.SetDebugLogging(c, fmi2True, 1, &calls) == fmi2OK);
    test_log_clear(&lg);
    run_to(c, &t, 3.0);
    CHECK(count_category("logFmiCalls") == 4 && lg.count == 4);
    CHECK(strstr(lg.all, "fmi2DoStep(currentCommunicationPoint = 2.5, communicationStepSize = 0.25)") != NULL);

    /* Events on, calls off: the pile stops and is released again within a few seconds. */
    const char *events = "logEvents";
    CHECK(api.SetDebugLogging(c, fmi2False, 1, &calls) == fmi2OK);
    CHECK(api.SetDebugLogging(c, fmi2True, 1, &events) == fmi2OK);
    test_log_clear(&lg);
    run_to(c, &t, 30.0);
    CHECK(count_category("logFmiCalls") == 0);
    CHECK_MSG(count_category("logEvents") >= 1 && count_category("logEvents") == lg.count, "%s", lg.all);

    /* logAll shows every category; all off again with nCategories = 0. */
    const char *all = "logAll";
    CHECK(api.SetDebugLogging(c, fmi2False, 0, NULL) == fmi2OK);
    CHECK(api.SetDebugLogging(c, fmi2True, 1, &all) == fmi2OK);
    test_log_clear(&lg);
    run_to(c, &t, 31.0);
    CHECK(count_category("logFmiCalls") == 4);
    CHECK(api.SetDebugLogging(c, fmi2False, 0, NULL) == fmi2OK);
    test_log_clear(&lg);
    run_to(c, &t, 32.0);
    CHECK(lg.count == 0);

    /* An unknown name rejects the whole call: logFmiCalls does not come on. */
    const char *mixed[] = {"logFmiCalls", "logEverything"};
    CHECK(api.SetDebugLogging(c, fmi2True, 2, mixed) == fmi2Error);
    test_log_clear(&lg);
    run_to(c, &t, 33.0);
    CHECK(lg.count == 0);

    /* loggingOn = true at instantiation: everything. */
    api.FreeInstance(c);
    test_log_clear(&lg);
    c = test_instantiate(&api, "log", cb, 1);
    CHECK(count_category("logFmiCalls") == 1);
    api.FreeInstance(c);
}

/* With one solver step allowed per communication step the first avalanche cannot be
 * integrated: the model gives up and the FMU reports fmi2Discard. */
static void discard(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_init_mode(&api, "log", cb);
    CHECK(test_set(&api, c, "max_steps", 1) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.05) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    fmi2Status st = fmi2OK;
    double t = 0.0;
    for (; t < 20.0 && st == fmi2OK; t += 0.25) st = api.DoStep(c, t, 0.25, fmi2True);
    /* An avalanche needs hundreds of CVODE steps (the first is released at 1.75 s at this
     * Omega): finishing every step means max_steps was not applied, and the rest of this
     * case would check nothing. */
    CHECK_MSG(st != fmi2OK, "every 0.25 s step to %g s finished with max_steps = 1: no discard exercised", t);
    if (st != fmi2OK) {
        t -= 0.25; /* the failed step began here */
        printf("test_fmu_logging: with max_steps = 1 the step from t = %g s returned %d: %s\n", t, (int)st, lg.last);
        CHECK_MSG(st == fmi2Discard, "DoStep returned %d", (int)st);
        CHECK(strstr(lg.last, "stopped at t =") != NULL);
        double last = -1.0;
        CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &last) == fmi2OK);
        CHECK(last >= t && last < t + 0.25);
        fmi2Boolean terminated = fmi2True;
        CHECK(api.GetBooleanStatus(c, fmi2Terminated, &terminated) == fmi2OK && !terminated);
        CHECK(isfinite(test_get(&api, c, "theta")));
        CHECK(api.DoStep(c, last, 0.25, fmi2True) == fmi2Error && strstr(lg.last, "stepFailed"));
        CHECK(api.Terminate(c) == fmi2OK);
    }
    api.FreeInstance(c);
}

/* A drum rate beyond the model's validity: the call that logs the warning returns
 * fmi2Warning (FMI 2.0: a logged warning goes with a warning status), once, and the
 * simulation goes on. */
static void validity(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_init_mode(&api, "log", cb);
    CHECK(test_set(&api, c, "Omega", 2.0) == fmi2OK);
    test_log_clear(&lg);
    CHECK(api.ExitInitializationMode(c) == fmi2Warning);
    CHECK_MSG(lg.warnings == 1 && strstr(lg.last, "Omega = 2") && strstr(lg.last, "validity"), "%s", lg.all);
    test_log_clear(&lg);
    CHECK(test_set(&api, c, "Omega", 2.5) == fmi2OK); /* still outside: not said again */
    CHECK(lg.warnings == 0);
    CHECK(test_set(&api, c, "Omega", 0.02) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 3.0) == fmi2Warning); /* left and came back: said again */
    CHECK(lg.warnings == 1);
    CHECK(api.DoStep(c, 0.0, 0.5, fmi2True) == fmi2OK);
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "log");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    categories(&cb);
    discard(&cb);
    validity(&cb);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_logging");
}
