/* SPDX-License-Identifier: BSD-2-Clause */
/* A logger that calls back into the instance whose call it is reporting on. While an fmi2
 * call is in progress on an instance, every call that would change it (step, terminate, reset,
 * setters, setting or making FMU states, set-up and initialization) is refused with fmi2Error
 * and a message, and the outer call ends as if nothing had been tried: a step still ends where
 * it was asked to, on the trajectory of an instance nobody disturbed. Getters answer.
 * fmi2FreeInstance from inside the logger is carried out when the outer call returns, and the
 * instance refuses everything until then. A logger that calls back on every message, the
 * refusals included, does not recurse without end. */
#include "testkit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static fmu_api api;
static test_log lg;

enum { NONE, NESTED_CALLS, NESTED_RESET, NESTED_FREE, STORM };
static int action;          /* what the logger does on the trigger message */
static const char *trigger; /* a substring of the message that triggers it, once */
static fmi2Component target;
static fmi2FMUstate saved;
static unsigned char *saved_bytes;
static size_t saved_len;
static int storm_calls;

/* What the nested calls returned, checked after the outer call. */
static struct {
    int done;
    fmi2Status step, terminate, set_omega, set_n, setup, enter, exit_init, set_state, deserialize, get_state,
        free_state, reset, get_theta, get_time, after_free;
    double theta;
    char reset_msg[2048];
} seen;

static void reentering_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                              fmi2String message, ...)
{
    test_logger(env, name, status, category, message);
    if (action == STORM) {
        if (++storm_calls < 100000) (void)api.DoStep(target, 0.0, 0.01, fmi2True);
        return;
    }
    if (action == NONE || seen.done || !strstr(message, trigger)) return;
    seen.done = 1;
    fmi2Component c = target;
    const fmi2ValueReference omega = test_vr("Omega"), theta = test_vr("theta"), n = test_vr("N");
    const fmi2Real w = 0.05;
    const fmi2Integer cells = 100;
    if (action == NESTED_CALLS) {
        fmi2Real t = NAN;
        seen.get_time = api.GetRealStatus(c, fmi2LastSuccessfulTime, &t);
        seen.step = api.DoStep(c, t, 0.01, fmi2True);
        seen.terminate = api.Terminate(c);
        seen.set_omega = api.SetReal(c, &omega, 1, &w);
        seen.set_n = api.SetInteger(c, &n, 1, &cells);
        seen.setup = api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        seen.enter = api.EnterInitializationMode(c);
        seen.exit_init = api.ExitInitializationMode(c);
        seen.set_state = api.SetFMUstate(c, saved);
        fmi2FMUstate from_bytes = NULL, taken = NULL;
        seen.deserialize = api.DeSerializeFMUstate(c, (const fmi2Byte *)saved_bytes, saved_len, &from_bytes);
        seen.get_state = api.GetFMUstate(c, &taken);
        seen.free_state = api.FreeFMUstate(c, &saved);
        seen.get_theta = api.GetReal(c, &theta, 1, &seen.theta);
    } else if (action == NESTED_RESET) {
        seen.reset = api.Reset(c);
        memcpy(seen.reset_msg, lg.last, sizeof seen.reset_msg);
        seen.get_theta = api.GetReal(c, &theta, 1, &seen.theta);
    } else if (action == NESTED_FREE) {
        api.FreeInstance(c);
        api.FreeInstance(c); /* twice: still only once */
        seen.after_free = api.GetReal(c, &theta, 1, &seen.theta);
    }
}

static fmi2Component stepping(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_instantiate(&api, "reentry", cb, 1);
    CHECK(c != NULL);
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.1) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    return c;
}

/* A step of 0.88 s from t = 0 at 0.1 rad/s: the release (theta 30 -> 35 deg) at 0.87 s is
 * logged inside it, while the model is advancing. */
static const double T_STEP = 0.88;

static double theta_of_undisturbed(const fmi2CallbackFunctions *cb)
{
    action = NONE;
    fmi2Component c = stepping(cb);
    CHECK(api.DoStep(c, 0.0, T_STEP, fmi2True) == fmi2OK);
    const double theta = test_get(&api, c, "theta");
    api.FreeInstance(c);
    return theta;
}

static void outer_step_unharmed(fmi2Component c, fmi2Status st, double theta_ref)
{
    CHECK_MSG(seen.done, "the release was not logged during the step");
    CHECK_MSG(st == fmi2OK, "the outer step returned %d", (int)st);
    fmi2Real t = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
    CHECK_MSG(t == T_STEP, "the outer step ended at t = %.17g, not %.17g", t, T_STEP);
    const double theta = test_get(&api, c, "theta");
    CHECK_MSG(theta == theta_ref, "theta = %.17g after the step, %.17g undisturbed", theta, theta_ref);
}

#define REFUSED(st) CHECK_MSG((st) == fmi2Error, "nested %s returned %d, expected fmi2Error", #st, (int)(st))

static void nested_calls(const fmi2CallbackFunctions *cb, double theta_ref)
{
    fmi2Component c = stepping(cb);
    target = c;
    saved = NULL;
    CHECK(api.GetFMUstate(c, &saved) == fmi2OK);
    CHECK(api.SerializedFMUstateSize(c, saved, &saved_len) == fmi2OK);
    saved_bytes = malloc(saved_len);
    CHECK(api.SerializeFMUstate(c, saved, (fmi2Byte *)saved_bytes, saved_len) == fmi2OK);
    memset(&seen, 0, sizeof seen);
    action = NESTED_CALLS;
    trigger = "release 1";
    const int errors = lg.errors;
    const fmi2Status st = api.DoStep(c, 0.0, T_STEP, fmi2True);
    action = NONE;
    REFUSED(seen.step);
    REFUSED(seen.terminate);
    REFUSED(seen.set_omega);
    REFUSED(seen.set_n);
    REFUSED(seen.setup);
    REFUSED(seen.enter);
    REFUSED(seen.exit_init);
    REFUSED(seen.set_state);
    REFUSED(seen.deserialize);
    REFUSED(seen.get_state);
    REFUSED(seen.free_state);
    CHECK_MSG(lg.errors >= errors + 11, "%d errors logged for 11 refused calls", lg.errors - errors);
    CHECK_MSG(strstr(lg.all, "fmi2DoStep: refused: called while fmi2DoStep is in progress on this instance") != NULL,
              "no message names the nested call and the one in progress:\n%s", lg.all);
    CHECK(seen.get_time == fmi2OK);
    CHECK(seen.get_theta == fmi2OK && isfinite(seen.theta));
    outer_step_unharmed(c, st, theta_ref);
    CHECK(test_get(&api, c, "Omega") == 0.1);
    /* the state refused inside is still there and still restores */
    CHECK(api.SetFMUstate(c, saved) == fmi2OK);
    CHECK(api.DoStep(c, 0.0, T_STEP, fmi2True) == fmi2OK && test_get(&api, c, "theta") == theta_ref);
    CHECK(api.Terminate(c) == fmi2OK);
    api.FreeInstance(c);
    free(saved_bytes);
}

static void nested_reset(const fmi2CallbackFunctions *cb, double theta_ref)
{
    fmi2Component c = stepping(cb);
    target = c;
    memset(&seen, 0, sizeof seen);
    action = NESTED_RESET;
    trigger = "release 1";
    const fmi2Status st = api.DoStep(c, 0.0, T_STEP, fmi2True);
    action = NONE;
    REFUSED(seen.reset);
    CHECK_MSG(strstr(seen.reset_msg, "fmi2Reset: refused") != NULL, "fmi2Reset logged \"%s\"", seen.reset_msg);
    CHECK(seen.get_theta == fmi2OK);
    outer_step_unharmed(c, st, theta_ref);
    CHECK(api.Reset(c) == fmi2OK); /* once the step is over it is allowed */
    api.FreeInstance(c);
}

static void nested_free(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = stepping(cb);
    target = c;
    memset(&seen, 0, sizeof seen);
    action = NESTED_FREE;
    trigger = "release 1";
    const fmi2Status st = api.DoStep(c, 0.0, T_STEP, fmi2True);
    action = NONE;
    CHECK(seen.done);
    CHECK_MSG(st == fmi2OK, "the step in which the instance was freed returned %d", (int)st);
    CHECK_MSG(seen.after_free == fmi2Error, "a getter after the deferred free returned %d", (int)seen.after_free);
    CHECK(strstr(lg.all, "fmi2FreeInstance: called while fmi2DoStep is in progress") != NULL);
    /* c is gone now; valgrind (fmu_valgrind_reentry) sees no leak and no invalid access */
}

/* Nested calls inside the trace of a call that is not a step, logged as the call begins. */
static void nested_in_trace(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = stepping(cb);
    CHECK(api.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK);
    target = c;
    memset(&seen, 0, sizeof seen);
    action = NESTED_CALLS;
    trigger = "fmi2GetIntegerStatus";
    fmi2Integer unused;
    CHECK(api.GetIntegerStatus(c, fmi2DoStepStatus, &unused) == fmi2Discard);
    action = NONE;
    CHECK(seen.done);
    REFUSED(seen.step);
    REFUSED(seen.terminate);
    REFUSED(seen.set_omega);
    fmi2Real t = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK && t == 0.1);
    api.FreeInstance(c);
}

/* Every message, the refusals' own included, calls back into the instance. */
static void storm(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = stepping(cb);
    target = c;
    storm_calls = 0;
    action = STORM;
    const fmi2Status st = api.DoStep(c, 0.0, 0.1, fmi2True);
    action = NONE;
    CHECK_MSG(st == fmi2OK, "the outer step returned %d", (int)st);
    CHECK_MSG(storm_calls < 100, "%d nested calls for one step", storm_calls);
    fmi2Real t = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK && t == 0.1);
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "reentry");
    const fmi2CallbackFunctions cb = {reentering_logger, NULL, NULL, NULL, &lg};
    const double theta_ref = theta_of_undisturbed(&cb);
    nested_calls(&cb, theta_ref);
    nested_in_trace(&cb);
    storm(&cb);
    nested_reset(&cb, theta_ref);
    nested_free(&cb);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_reentry");
}
