/* SPDX-License-Identifier: BSD-2-Clause */
/* Calls out of sequence, unknown value references, unsupported functions and refused
 * instantiations: each returns fmi2Error (or NULL) and says why through the logger, and the
 * instance can still be freed, or even used on. */
#include "testkit.h"
#include "fmu_vars.h"

#include <math.h>
#include <string.h>

static test_log lg;

/* The call must return `expected` and log one message (error or discard) containing needle. */
#define FAILS_WITH(call, expected, needle)                                                                             \
    do {                                                                                                               \
        int errors_before_ = lg.errors;                                                                                \
        fmi2Status st_ = (call);                                                                                       \
        CHECK_MSG(st_ == (expected), "%s returned %d", #call, (int)st_);                                               \
        CHECK_MSG(lg.errors == errors_before_ + 1, "%s logged %d errors", #call, lg.errors - errors_before_);          \
        CHECK_MSG(strstr(lg.last, needle) != NULL, "%s logged \"%s\", expected \"%s\"", #call, lg.last, needle);       \
    } while (0)
/* Refused: fmi2Error. */
#define REFUSED(call, needle) FAILS_WITH(call, fmi2Error, needle)
/* A status the FMU cannot give: fmi2Discard (FMI 2.0, 4.2.3), the instance stays usable. */
#define DISCARDED(call, needle) FAILS_WITH(call, fmi2Discard, needle)

static void instantiation(fmu_api *api, const fmi2CallbackFunctions *cb)
{
    /* Model Exchange is not offered. */
    test_log_clear(&lg);
    CHECK(api->Instantiate("me", fmi2ModelExchange, fmu_guid, NULL, cb, fmi2False, fmi2False) == NULL);
    CHECK(lg.errors == 1 && strstr(lg.last, "Model Exchange") != NULL);

    test_log_clear(&lg);
    CHECK(api->Instantiate("guid", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", NULL, cb, 0, 0) == NULL);
    CHECK(lg.errors == 1 && strstr(lg.last, "fmuGUID") != NULL);
    test_log_clear(&lg);
    CHECK(api->Instantiate("guid", fmi2CoSimulation, NULL, NULL, cb, 0, 0) == NULL);
    CHECK(lg.errors == 1 && strstr(lg.last, "fmuGUID") != NULL);

    test_log_clear(&lg);
    CHECK(api->Instantiate("", fmi2CoSimulation, fmu_guid, NULL, cb, 0, 0) == NULL);
    CHECK(lg.errors == 1 && strstr(lg.last, "instanceName") != NULL);
    CHECK(api->Instantiate(NULL, fmi2CoSimulation, fmu_guid, NULL, cb, 0, 0) == NULL);
    CHECK(lg.errors == 2);

    /* Without callbacks or a logger nobody can be told why: NULL, silently. */
    CHECK(api->Instantiate("nocb", fmi2CoSimulation, fmu_guid, NULL, NULL, 0, 0) == NULL);
    const fmi2CallbackFunctions no_logger = {NULL, NULL, NULL, NULL, &lg};
    CHECK(api->Instantiate("nolog", fmi2CoSimulation, fmu_guid, NULL, &no_logger, 0, 0) == NULL);
}

#define DEG (M_PI / 180.0)

/* A pair of parameters valid one by one but breaking a relation between them (docs/model.md
 * section 1), checked at fmi2ExitInitializationMode (fmu/documentation/index.html). Each
 * relation on an instance of its own, the pair chosen so that no other relation breaks: if
 * the check were gone the exit would succeed, and a message naming one variable could not
 * come from another check. The refusal changes nothing (documentation, "Behaviour at the
 * interface"): both values stay as set and the instance stays in initialization mode, so
 * the host may correct one value and go on; it is freed cleanly either way. */
static void cross_refused(fmu_api *api, const fmi2CallbackFunctions *cb, const char *a, double va, const char *b,
                          double vb, const char *rule, const char *fix, double v_fix)
{
    fmi2Component c = test_init_mode(api, "seq", cb);
    CHECK(test_set(api, c, a, va) == fmi2OK && test_set(api, c, b, vb) == fmi2OK);
    const int errors = lg.errors;
    const fmi2Status st = api->ExitInitializationMode(c);
    const int logged = lg.errors - errors;
    printf("test_fmu_sequence: %s = %.17g with %s = %.17g: fmi2ExitInitializationMode returned %d, %d error(s) "
           "logged, last \"%s\"\n",
           a, va, b, vb, (int)st, logged, logged ? lg.last : "");
    CHECK_MSG(st == fmi2Error && logged == 1 && strstr(lg.last, rule),
              "%s = %.17g with %s = %.17g: expected fmi2Error and one error logged saying \"%s\"", a, va, b, vb, rule);
    CHECK_MSG(strstr(lg.last, a) && strstr(lg.last, b), "the message names not both %s and %s: \"%s\"", a, b, lg.last);
    CHECK_MSG(test_get(api, c, a) == va && test_get(api, c, b) == vb, "after the refusal %s = %.17g, %s = %.17g", a,
              test_get(api, c, a), b, test_get(api, c, b));
    REFUSED(api->DoStep(c, 0.0, 0.01, fmi2True), "not allowed in state initializationMode");
    if (fix) {
        CHECK(test_set(api, c, fix, v_fix) == fmi2OK);
        CHECK(api->ExitInitializationMode(c) == fmi2OK);
        CHECK(api->DoStep(c, 0.0, 0.01, fmi2True) == fmi2OK);
    }
    api->FreeInstance(c);
}

/* The limit case of a relation that includes equality is accepted. */
static void cross_accepted(fmu_api *api, const fmi2CallbackFunctions *cb, const char *a, double va, const char *b,
                           double vb)
{
    fmi2Component c = test_init_mode(api, "seq", cb);
    CHECK(test_set(api, c, a, va) == fmi2OK && test_set(api, c, b, vb) == fmi2OK);
    const fmi2Status st = api->ExitInitializationMode(c);
    printf("test_fmu_sequence: %s = %.17g with %s = %.17g: fmi2ExitInitializationMode returned %d\n", a, va, b, vb,
           (int)st);
    CHECK_MSG(st == fmi2OK, "%s = %.17g with %s = %.17g refused: \"%s\"", a, va, b, vb, lg.last);
    api->FreeInstance(c);
}

static void cross_checks(fmu_api *api, const fmi2CallbackFunctions *cb)
{
    /* mu_w <= mu1 = tan(theta1): 0.5 against tan(20 deg) = 0.364; equality is legal */
    cross_refused(api, cb, "theta1", 20.0 * DEG, "mu_w", 0.5, "must not exceed mu1 = tan(theta1)", "mu_w", 0.3);
    /* tan at run time, as the FMU computes it: a constant the compiler folds is correctly
     * rounded, libm's tan need not be, and equality must compare the same double */
    volatile double theta1_eq = 20.0 * DEG;
    cross_accepted(api, cb, "theta1", 20.0 * DEG, "mu_w", tan(theta1_eq));
    /* theta1 < theta_start, strict: theta1 raised to the release angle, 35 deg (still below
     * theta2 = 40 deg; theta_0 = 30 deg stays below theta_start) */
    cross_refused(api, cb, "theta_start", 35.0 * DEG, "theta1", 35.0 * DEG, "must exceed theta1", "theta1", 30.0 * DEG);
    /* abs(theta_0) < theta_start, strict and on both sides: theta_0 = -theta_start */
    cross_refused(api, cb, "theta_start", 0.5, "theta_0", -0.5, "abs(theta_0) must be below theta_start", NULL, 0.0);
    cross_refused(api, cb, "theta_start", 0.5, "theta_0", 0.6, "abs(theta_0) must be below theta_start", "theta_0",
                  -0.4);
}

static void sequence(fmu_api *api, const fmi2CallbackFunctions *cb)
{
    const fmi2ValueReference theta = test_vr("theta"), R = test_vr("R"), N = test_vr("N");
    fmi2Real x = 0.0;
    fmi2Integer n = 0;
    test_log_clear(&lg);
    fmi2Component c = test_instantiate(api, "seq", cb, 0);
    CHECK(c != NULL);

    /* instantiated */
    REFUSED(api->DoStep(c, 0.0, 0.01, fmi2True), "fmi2DoStep: not allowed in state instantiated");
    REFUSED(api->GetReal(c, &theta, 1, &x), "fmi2GetReal: not allowed in state instantiated");
    REFUSED(api->ExitInitializationMode(c), "not allowed in state instantiated");
    REFUSED(api->Terminate(c), "not allowed in state instantiated");
    fmi2Real status_time = -1.0;
    REFUSED(api->GetRealStatus(c, fmi2LastSuccessfulTime, &status_time), "not allowed");
    CHECK(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    REFUSED(api->SetupExperiment(c, fmi2False, 0.0, NAN, fmi2False, 0.0), "startTime");
    REFUSED(api->SetupExperiment(c, fmi2False, 0.0, 1.0, fmi2True, 0.5), "stopTime");

    /* initializationMode */
    CHECK(api->EnterInitializationMode(c) == fmi2OK);
    REFUSED(api->EnterInitializationMode(c), "not allowed in state initializationMode");
    REFUSED(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "not allowed in state initializationMode");
    REFUSED(api->DoStep(c, 0.0, 0.01, fmi2True), "not allowed in state initializationMode");
    CHECK(api->GetReal(c, &theta, 1, &x) == fmi2OK); /* outputs answer during initialization */
    CHECK(x == test_get(api, c, "theta_0"));

    /* unknown value references and wrong types, in any state that has values */
    const fmi2ValueReference unknown = 9999;
    REFUSED(api->GetReal(c, &unknown, 1, &x), "no variable has value reference 9999");
    REFUSED(api->GetInteger(c, &unknown, 1, &n), "9999");
    REFUSED(api->GetReal(c, &N, 1, &x), "N (value reference");
    REFUSED(api->GetInteger(c, &R, 1, &n), "is of type Real, not Integer");
    REFUSED(api->GetReal(c, NULL, 1, &x), "NULL");
    const fmi2ValueReference with_unknown[] = {theta, unknown};
    fmi2Real two[2];
    REFUSED(api->GetReal(c, with_unknown, 2, two), "9999");
    REFUSED(api->SetReal(c, &theta, 1, &x), "theta is an output and cannot be set");
    fmi2String str = NULL;
    REFUSED(api->GetString(c, &unknown, 1, &str), "String");
    const fmi2String hello = "hello";
    REFUSED(api->SetString(c, &unknown, 1, &hello), "String");
    CHECK(api->GetString(c, NULL, 0, NULL) == fmi2OK);
    const char *bogus = "logNothing";
    REFUSED(api->SetDebugLogging(c, fmi2True, 1, &bogus), "unknown log category \"logNothing\"");

    /* A parameter set that is valid value by value but not as a whole keeps initialization
     * mode open, so the host can correct it. */
    CHECK(test_set(api, c, "theta1", 0.8) == fmi2OK); /* above theta2 = 40 deg */
    REFUSED(api->ExitInitializationMode(c), "theta1");
    CHECK(test_set(api, c, "theta1", test_get(api, c, "theta2") * 0.5) == fmi2OK);
    CHECK(api->ExitInitializationMode(c) == fmi2OK);
    cross_checks(api, cb); /* the other relations, each on an instance of its own */

    /* stepComplete */
    fmi2Real R_value = 0.2;
    REFUSED(api->SetReal(c, &R, 1, &R_value), "R is a fixed parameter");
    n = 100;
    REFUSED(api->SetInteger(c, &N, 1, &n), "N is a fixed parameter");
    CHECK(test_get(api, c, "R") == fmu_param_var(DRUM_P_R)->start);
    REFUSED(api->DoStep(c, 0.5, 0.01, fmi2True), "is not the FMU's time");
    REFUSED(api->DoStep(c, 0.0, 0.0, fmi2True), "communicationStepSize");
    REFUSED(api->DoStep(c, 0.0, -1.0, fmi2True), "communicationStepSize");
    REFUSED(api->DoStep(c, 0.0, NAN, fmi2True), "communicationStepSize");
    CHECK(api->DoStep(c, 0.0, 0.01, fmi2True) == fmi2OK);          /* the refusals changed nothing */
    CHECK(api->DoStep(c, 0.01 + 1e-15, 0.01, fmi2True) == fmi2OK); /* rounding of t is tolerated */
    CHECK(api->GetRealStatus(c, fmi2LastSuccessfulTime, &status_time) == fmi2OK);
    CHECK(fabs(status_time - 0.02) < 1e-14);
    fmi2Boolean terminated = fmi2True;
    CHECK(api->GetBooleanStatus(c, fmi2Terminated, &terminated) == fmi2OK && terminated == fmi2False);
    fmi2Status pending = fmi2OK;
    DISCARDED(api->GetStatus(c, fmi2DoStepStatus, &pending), "fmi2DoStepStatus");
    DISCARDED(api->GetStatus(c, fmi2PendingStatus, &pending), "fmi2PendingStatus");
    fmi2String pending_text = NULL;
    DISCARDED(api->GetStringStatus(c, fmi2PendingStatus, &pending_text), "not available");
    fmi2Integer istatus = 0;
    DISCARDED(api->GetIntegerStatus(c, fmi2LastSuccessfulTime, &istatus), "not available");
    DISCARDED(api->GetRealStatus(c, fmi2DoStepStatus, &status_time), "not available");
    DISCARDED(api->GetBooleanStatus(c, fmi2DoStepStatus, &terminated), "not available");
    CHECK(api->DoStep(c, 0.02, 0.01, fmi2True) == fmi2OK); /* a discarded query ends nothing */
    fmi2FMUstate none = NULL;
    CHECK(api->FreeFMUstate(c, NULL) == fmi2OK); /* FMI 2.0, 2.1.8: a null pointer is ignored */
    CHECK(api->FreeFMUstate(c, &none) == fmi2OK);
    REFUSED(api->ExitInitializationMode(c), "not allowed in state stepComplete");
    REFUSED(api->EnterInitializationMode(c), "not allowed in state stepComplete");

    /* Unsupported: directional derivatives, input/output derivatives, cancelling, Model Exchange. */
    fmi2Real dv = 1.0, out = 0.0;
    const fmi2Integer order = 1;
    const fmi2ValueReference omega = test_vr("Omega");
    REFUSED(api->GetDirectionalDerivative(c, &theta, 1, &omega, 1, &dv, &out), "not supported");
    REFUSED(api->SetRealInputDerivatives(c, &omega, 1, &order, &dv), "not supported");
    REFUSED(api->GetRealOutputDerivatives(c, &theta, 1, &order, &out), "not supported");
    REFUSED(api->CancelStep(c), "not supported");
    fmi2EventInfo info;
    fmi2Boolean flag1, flag2;
    fmi2Real xs[4];
    REFUSED(api->EnterEventMode(c), "Co-Simulation only");
    REFUSED(api->NewDiscreteStates(c, &info), "Co-Simulation only");
    REFUSED(api->EnterContinuousTimeMode(c), "Co-Simulation only");
    REFUSED(api->CompletedIntegratorStep(c, fmi2True, &flag1, &flag2), "Co-Simulation only");
    REFUSED(api->SetTime(c, 1.0), "Co-Simulation only");
    REFUSED(api->SetContinuousStates(c, xs, 4), "Co-Simulation only");
    REFUSED(api->GetDerivatives(c, xs, 4), "Co-Simulation only");
    REFUSED(api->GetEventIndicators(c, xs, 0), "Co-Simulation only");
    REFUSED(api->GetContinuousStates(c, xs, 4), "Co-Simulation only");
    REFUSED(api->GetNominalsOfContinuousStates(c, xs, 4), "Co-Simulation only");
    CHECK(api->DoStep(c, 0.03, 0.01, fmi2True) == fmi2OK); /* still alive */

    /* terminated */
    CHECK(api->Terminate(c) == fmi2OK);
    REFUSED(api->DoStep(c, 0.04, 0.01, fmi2True), "not allowed in state terminated");
    REFUSED(api->Terminate(c), "not allowed in state terminated");
    fmi2Real omega_value = 0.1;
    REFUSED(api->SetReal(c, &omega, 1, &omega_value), "not allowed in state terminated");
    CHECK(api->GetReal(c, &theta, 1, &x) == fmi2OK && isfinite(x));
    CHECK(lg.bad_calls == 0);
    api->FreeInstance(c);

    /* A NULL instance is refused without a crash (and without anyone to log to). */
    CHECK(api->DoStep(NULL, 0.0, 0.01, fmi2True) == fmi2Error);
    CHECK(api->GetReal(NULL, &theta, 1, &x) == fmi2Error);
    CHECK(api->SetDebugLogging(NULL, fmi2True, 0, NULL) == fmi2Error);
    CHECK(api->Reset(NULL) == fmi2Error);
    CHECK(api->EnterEventMode(NULL) == fmi2Error);
    api->FreeInstance(NULL);

    /* A legal but doubtful set (W > R) is accepted with fmi2Warning and a logged warning. */
    c = test_init_mode(api, "seq", cb);
    CHECK(test_set(api, c, "W", 0.2) == fmi2OK);
    int warnings = lg.warnings;
    CHECK(api->ExitInitializationMode(c) == fmi2Warning);
    CHECK(lg.warnings == warnings + 1 && strstr(lg.last, "W = ") != NULL);
    CHECK(api->DoStep(c, 0.0, 0.01, fmi2True) == fmi2OK);
    api->FreeInstance(c);

    /* Freed right after a refused call, in each early state. */
    c = test_instantiate(api, "seq", cb, 0);
    REFUSED(api->DoStep(c, 0.0, 0.01, fmi2True), "not allowed");
    api->FreeInstance(c);
    c = test_init_mode(api, "seq", cb);
    REFUSED(api->Terminate(c), "not allowed");
    api->FreeInstance(c);
}

/* FMI 2.0, fmi2SetupExperiment: computing past a defined stopTime is fmi2Error; the refused
 * step changes nothing. */
static void stop_time(fmu_api *api, const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_instantiate(api, "seq", cb, 0);
    CHECK(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 0.05) == fmi2OK);
    CHECK(api->EnterInitializationMode(c) == fmi2OK && api->ExitInitializationMode(c) == fmi2OK);
    double t = 0.0;
    for (int k = 0; k < 4; k++, t += 0.01) CHECK(api->DoStep(c, t, 0.01, fmi2True) == fmi2OK);
    fmi2Real now = -1.0;
    CHECK(api->GetRealStatus(c, fmi2LastSuccessfulTime, &now) == fmi2OK);
    /* the summed communication points land a rounding error past 0.05: accepted */
    CHECK(api->DoStep(c, now, 0.05 - now + 1e-15, fmi2True) == fmi2OK);
    CHECK(api->GetRealStatus(c, fmi2LastSuccessfulTime, &now) == fmi2OK && fabs(now - 0.05) < 1e-14);
    REFUSED(api->DoStep(c, now, 0.01, fmi2True), "past stopTime = 0.05");
    fmi2Real after = -1.0;
    CHECK(api->GetRealStatus(c, fmi2LastSuccessfulTime, &after) == fmi2OK && after == now);
    CHECK(api->Terminate(c) == fmi2OK);
    api->FreeInstance(c);

    c = test_instantiate(api, "seq", cb, 0);
    CHECK(api->SetupExperiment(c, fmi2False, 0.0, 5.0, fmi2True, 5.0) == fmi2OK);
    CHECK(api->EnterInitializationMode(c) == fmi2OK && api->ExitInitializationMode(c) == fmi2OK);
    REFUSED(api->DoStep(c, 5.0, 0.1, fmi2True), "past stopTime = 5");
    api->FreeInstance(c);

    /* The documented margin, 1e-9 max(1, |stopTime|) s: 0.9e-9 s past stopTime = 1 is
     * accepted, 1e-6 s refused; at stopTime = 600 the margin is 6e-7 s. */
    const struct {
        double stop, over;
        int ok;
    } cases[] = {
        {1.0, 0.9e-9, 1},
        {1.0, 1e-6, 0},
        {600.0, 5e-7, 1},
        {600.0, 1e-6, 0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        c = test_instantiate(api, "seq", cb, 0);
        CHECK(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, cases[k].stop) == fmi2OK);
        CHECK(api->EnterInitializationMode(c) == fmi2OK && api->ExitInitializationMode(c) == fmi2OK);
        if (cases[k].ok)
            CHECK(api->DoStep(c, 0.0, cases[k].stop + cases[k].over, fmi2True) == fmi2OK);
        else
            REFUSED(api->DoStep(c, 0.0, cases[k].stop + cases[k].over, fmi2True), "past stopTime");
        api->FreeInstance(c);
    }
}

static void platform(fmu_api *api)
{
    CHECK(strcmp(api->GetTypesPlatform(), "default") == 0);
    CHECK(strcmp(api->GetVersion(), "2.0") == 0);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, NULL);
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    platform(&api);
    instantiation(&api, &cb);
    lg.expect_name = "seq";
    sequence(&api, &cb);
    stop_time(&api, &cb);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_sequence");
}
