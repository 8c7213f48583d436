/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2DoStep's arguments: a currentCommunicationPoint or a communicationStepSize that is not a
 * finite number (NaN, +inf, -inf), or a step that is not positive, is refused with fmi2Error and
 * a message naming the value, and changes nothing: the state, the time and the outputs are
 * those before the call, and the next valid step gives what it gives on an instance that never
 * saw the bad call. A communication point off the FMU's time by more than the rounding of a
 * master's clock is refused too, however large the time: at t = 1.7e9 s, 1.5 ms off for a 1 ms
 * step, which a bound relative to t alone (1e-12 t = 1.7 ms) let through. */
#include "testkit.h"

#include <float.h>
#include <math.h>
#include <string.h>

static fmu_api api;
static test_log lg;
static const double H = 0.1;

static fmi2Component stepping(const fmi2CallbackFunctions *cb, double t0)
{
    fmi2Component c = test_instantiate(&api, "args", cb, 0);
    CHECK(c != NULL);
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.1) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    return c;
}

static double now(fmi2Component c)
{
    fmi2Real t = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
    return t;
}

/* The call is refused, says so naming `needle`, and leaves time and theta as they were. */
static void refused(fmi2Component c, double t, double h, const char *needle)
{
    const double t0 = now(c), theta0 = test_get(&api, c, "theta");
    const int errors = lg.errors;
    const fmi2Status st = api.DoStep(c, t, h, fmi2True);
    CHECK_MSG(st == fmi2Error, "fmi2DoStep(%.17g, %.17g) returned %d, expected fmi2Error", t, h, (int)st);
    CHECK_MSG(lg.errors == errors + 1, "fmi2DoStep(%.17g, %.17g) logged %d errors", t, h, lg.errors - errors);
    CHECK_MSG(strstr(lg.last, needle) != NULL, "fmi2DoStep(%.17g, %.17g) logged \"%s\", expected \"%s\"", t, h, lg.last,
              needle);
    CHECK_MSG(now(c) == t0, "fmi2DoStep(%.17g, %.17g) moved the time from %.17g to %.17g", t, h, t0, now(c));
    CHECK_MSG(test_get(&api, c, "theta") == theta0, "fmi2DoStep(%.17g, %.17g) changed theta", t, h);
}

static void non_finite(const fmi2CallbackFunctions *cb)
{
    fmi2Component ref = stepping(cb, 0.0), c = stepping(cb, 0.0);
    CHECK(api.DoStep(ref, 0.0, H, fmi2True) == fmi2OK);
    CHECK(api.DoStep(c, 0.0, H, fmi2True) == fmi2OK);

    refused(c, NAN, H, "currentCommunicationPoint = nan");
    refused(c, INFINITY, H, "currentCommunicationPoint = inf");
    refused(c, -INFINITY, H, "currentCommunicationPoint = -inf");
    refused(c, H, NAN, "communicationStepSize = nan");
    refused(c, H, INFINITY, "communicationStepSize = inf");
    refused(c, H, -INFINITY, "communicationStepSize = -inf");
    refused(c, H, -H, "communicationStepSize = -0.1");
    refused(c, H, 0.0, "communicationStepSize = 0");
    refused(c, INFINITY, -INFINITY, "inf");

    /* still stepComplete and on the same trajectory as an instance that saw none of it */
    for (int k = 1; k < 20; k++) {
        CHECK(api.DoStep(ref, k * H, H, fmi2True) == fmi2OK);
        CHECK_MSG(api.DoStep(c, k * H, H, fmi2True) == fmi2OK, "the step from %g after the refusals failed", k * H);
    }
    CHECK(test_get(&api, c, "theta") == test_get(&api, ref, "theta"));
    CHECK(api.Terminate(c) == fmi2OK);
    api.FreeInstance(ref);
    api.FreeInstance(c);
}

/* Far from t = 0 a master's clock is still exact to a few ulps; more than a small part of the
 * step is a clock that drifted, and the FMU would otherwise move h plus the drift. */
static void far_from_zero(const fmi2CallbackFunctions *cb)
{
    const double t0 = 1.7e9, h = 1e-3;
    fmi2Component c = stepping(cb, t0);
    refused(c, t0 + 1.5e-3, h, "is not the FMU's time");
    refused(c, t0 - 1.5e-3, h, "is not the FMU's time");
    refused(c, t0 + 1e-4, h, "is not the FMU's time");
    /* a master's rounding: one ulp either way, and a clock kept as t0 + n h */
    CHECK(api.DoStep(c, nextafter(t0, INFINITY), h, fmi2True) == fmi2OK);
    const double t1 = now(c);
    CHECK_MSG(t1 == nextafter(t0, INFINITY) + h, "after a 1 ms step from t0 + 1 ulp the time is t0 + %.17g", t1 - t0);
    CHECK(api.DoStep(c, nextafter(t1, 0.0), h, fmi2True) == fmi2OK);
    for (int n = 2; n < 50; n++) CHECK_MSG(api.DoStep(c, t0 + n * h, h, fmi2True) == fmi2OK, "step %d refused", n);
    api.FreeInstance(c);

    /* t + h beyond the largest double: the model cannot be asked to reach it */
    c = stepping(cb, 1e308);
    refused(c, 1e308, 1e308, "beyond the largest double");
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "args");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    non_finite(&cb);
    far_from_zero(&cb);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_dostep_args");
}
