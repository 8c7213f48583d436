/* SPDX-License-Identifier: BSD-2-Clause */
/* Values outside their range: each parameter on both sides of its range (where finite),
 * exactly at an open bound, NaN and Inf; Omega NaN and Inf; N negative and odd. Each is
 * refused with fmi2Error and a message naming the variable and its valid range, and the
 * value held before the call stays. */
#include "testkit.h"
#include "fmu_vars.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static test_log lg;

static void fmt(char *out, size_t len, double x) { snprintf(out, len, "%.17g", x); }

/* A valid value different from the start, so that "kept" is not confused with "reset". */
static double other_valid(const drum_param_info *t)
{
    double mid = 0.5 * (t->start + t->max);
    if (!t->is_integer) return mid;
    /* even, as N must be; a range as narrow as start's [1, 2] has no even value inside below mid */
    const double even = 2.0 * floor(mid / 2.0);
    return even >= t->min ? even : ceil(mid);
}

static void expect_refused(fmu_api *api, fmi2Component c, const drum_param_info *t, double bad, double kept)
{
    char lo[40], hi[40], what[80];
    fmt(lo, sizeof lo, t->min);
    fmt(hi, sizeof hi, t->max);
    snprintf(what, sizeof what, "%s = ", t->name);
    int errors = lg.errors;
    fmi2Status st = test_set(api, c, t->name, bad);
    CHECK_MSG(st == fmi2Error, "%s = %.17g returned %d", t->name, bad, (int)st);
    CHECK_MSG(lg.errors == errors + 1, "%s = %.17g logged %d errors", t->name, bad, lg.errors - errors);
    CHECK_MSG(strstr(lg.last, what) && strstr(lg.last, "range") && strstr(lg.last, lo) && strstr(lg.last, hi),
              "%s = %.17g: message \"%s\" should name the variable and the range %s..%s", t->name, bad, lg.last, lo,
              hi);
    double now = test_get(api, c, t->name);
    CHECK_MSG(now == kept, "%s is %.17g after the refused %.17g, expected %.17g kept", t->name, now, bad, kept);
}

static void parameters(fmu_api *api, fmi2Component c)
{
    const drum_param_info *tab = drum_param_table();
    for (int i = 0; i < DRUM_P_COUNT; i++) {
        const drum_param_info *t = &tab[i];
        const double ok = other_valid(t);
        CHECK_MSG(test_set(api, c, t->name, ok) == fmi2OK, "%s = %.17g refused", t->name, ok);
        CHECK(test_get(api, c, t->name) == ok);
        const double step = t->is_integer ? 1.0 : fmax(fabs(t->min), fabs(t->max)) * 1e-3;
        if (isfinite(t->min)) {
            expect_refused(api, c, t, t->min - step, ok);
            if (t->min_open)
                expect_refused(api, c, t, t->min, ok);
            else if (!t->is_integer)
                expect_refused(api, c, t, nextafter(t->min, -INFINITY), ok);
        }
        if (isfinite(t->max) && t->max + step <= (double)INT32_MAX) {
            expect_refused(api, c, t, t->max + step, ok);
            if (t->max_open)
                expect_refused(api, c, t, t->max, ok);
            else if (!t->is_integer)
                expect_refused(api, c, t, nextafter(t->max, INFINITY), ok);
        }
        if (!t->is_integer) {
            expect_refused(api, c, t, NAN, ok);
            expect_refused(api, c, t, INFINITY, ok);
            expect_refused(api, c, t, -INFINITY, ok);
        }
    }
}

/* N must be even (a cell face at x = 0): caught at the set, not only at exit. */
static void grid_size(fmu_api *api, fmi2Component c)
{
    const drum_param_info *t = &drum_param_table()[DRUM_P_N];
    const double before = test_get(api, c, "N");
    expect_refused(api, c, t, -2, before);
    expect_refused(api, c, t, 7, before);
    CHECK(strstr(lg.last, "even") != NULL);
    expect_refused(api, c, t, 3, before);
    CHECK(test_set(api, c, "N", 8) == fmi2OK && test_get(api, c, "N") == 8);
}

static void omega(fmu_api *api, fmi2Component c, double kept)
{
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; k++) {
        int errors = lg.errors;
        CHECK(test_set(api, c, "Omega", bad[k]) == fmi2Error);
        CHECK(lg.errors == errors + 1);
        CHECK_MSG(strstr(lg.last, "Omega = ") && strstr(lg.last, "range"), "message \"%s\"", lg.last);
        CHECK(test_get(api, c, "Omega") == kept);
    }
}

/* A call with one bad value among good ones applies none of them. */
static void all_or_nothing(fmu_api *api, fmi2Component c)
{
    const fmi2ValueReference vr[] = {test_vr("R"), test_vr("W"), test_vr("Omega")};
    const double R0 = test_get(api, c, "R"), W0 = test_get(api, c, "W"), O0 = test_get(api, c, "Omega");
    const fmi2Real v[] = {R0 * 0.5, -1.0, O0 + 1.0};
    CHECK(api->SetReal(c, vr, 3, v) == fmi2Error);
    CHECK(test_get(api, c, "R") == R0 && test_get(api, c, "W") == W0 && test_get(api, c, "Omega") == O0);
    const fmi2Real good[] = {R0 * 0.5, W0 * 0.5, O0 + 1.0};
    CHECK(api->SetReal(c, vr, 3, good) == fmi2OK);
    CHECK(test_get(api, c, "R") == good[0] && test_get(api, c, "W") == good[1] && test_get(api, c, "Omega") == good[2]);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "bad");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);

    fmi2Component c = test_init_mode(&api, "bad", &cb);
    parameters(&api, c);
    grid_size(&api, c);
    CHECK(test_set(&api, c, "Omega", 0.03) == fmi2OK);
    omega(&api, c, 0.03);
    all_or_nothing(&api, c);
    api.FreeInstance(c);

    /* Also in the instantiated state (settable, not readable), read back after entering
     * initialization mode; and for the input while stepping. */
    c = test_instantiate(&api, "bad", &cb, 0);
    CHECK(test_set(&api, c, "R", -1.0) == fmi2Error);
    CHECK(test_set(&api, c, "Omega", NAN) == fmi2Error);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_get(&api, c, "R") == fmu_param_var(DRUM_P_R)->start);
    CHECK(test_get(&api, c, "Omega") == fmu_input_var(FMU_IN_Omega)->start);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    CHECK(api.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK);
    omega(&api, c, fmu_input_var(FMU_IN_Omega)->start);
    CHECK(api.DoStep(c, 0.1, 0.1, fmi2True) == fmi2OK);
    api.FreeInstance(c);

    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_bad_input");
}
