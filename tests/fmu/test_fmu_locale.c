/* SPDX-License-Identifier: BSD-2-Clause */
/* A host running with a comma as decimal separator (LC_NUMERIC=de_DE.UTF-8 set before the
 * FMU is loaded) gets the same messages and the same serialized state bytes as one in the
 * "C" locale, and its own locale is left as it was. Skipped (exit 77) where no comma locale
 * exists. Usage: test_fmu_locale RotatingDrum.so [dir]: dir holds locales generated at build
 * time with localedef, tried (as LOCPATH) when the system has none. */
#include "testkit.h"
#include "fmu_vars.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static fmu_api api;

typedef struct {
    test_log log;
    unsigned char bytes[1 << 16];
    size_t n;
} outcome;

static int host_uses_comma(void)
{
    char buf[16];
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    return strcmp(buf, "0,5") == 0;
}

/* Refusals, traces and model events all carry numbers. */
static void scenario(outcome *o)
{
    test_log_init(&o->log, "locale");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&o->log);
    fmi2Component c = api.Instantiate("locale", fmi2CoSimulation, fmu_guid, "file:///tmp/x", &cb, fmi2False, fmi2True);
    CHECK(c != NULL);
    CHECK(api.SetupExperiment(c, fmi2True, 1.5e-6, 0.0, fmi2True, 12.5) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "R", 12.5) == fmi2Error);
    CHECK(test_set(&api, c, "theta_0", -1.75) == fmi2Error);
    CHECK(test_set(&api, c, "N", 7) == fmi2Error);
    CHECK(test_set(&api, c, "Omega", 0.0125) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", NAN) == fmi2Error);
    double t = 0.0;
    for (int k = 0; k < 40; k++, t += 0.25) CHECK(api.DoStep(c, t, 0.25, fmi2True) == fmi2OK);
    CHECK(api.DoStep(c, 0.5, 0.25, fmi2True) == fmi2Error);
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(c, &s) == fmi2OK);
    CHECK(api.SerializedFMUstateSize(c, s, &o->n) == fmi2OK && o->n <= sizeof o->bytes);
    CHECK(api.SerializeFMUstate(c, s, (fmi2Byte *)o->bytes, o->n) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);
    api.FreeInstance(c);
    CHECK(o->log.bad_calls == 0);
}

/* A logger that reads an output back from inside the FMU's event message, as a host that
 * records the state at each event does: the nested call must not leave the host on the
 * FMU's "C" locale when the outer one returns. */
static fmi2Component reentrant_c;
static int reentered;
static void reentrant_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                             fmi2String message, ...)
{
    test_logger(env, name, status, category, "%s", message);
    if (reentrant_c && strstr(message, "release")) {
        reentered++;
        CHECK(fabs(test_get(&api, reentrant_c, "theta")) < 1.6);
    }
}

static void reentrant(void)
{
    static test_log log;
    test_log_init(&log, "reentrant");
    const fmi2CallbackFunctions cb = {reentrant_logger, NULL, NULL, NULL, &log};
    fmi2Component c = api.Instantiate("reentrant", fmi2CoSimulation, fmu_guid, NULL, &cb, fmi2False, fmi2True);
    CHECK(c != NULL);
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "theta_0", 0.6105) == fmi2OK); /* 35 deg less 0.02 deg */
    CHECK(test_set(&api, c, "Omega", 0.02) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    reentrant_c = c;
    reentered = 0;
    for (int k = 0; k < 10; k++) CHECK(api.DoStep(c, 0.01 * k, 0.01, fmi2True) == fmi2OK);
    CHECK(reentered == 1);
    CHECK(host_uses_comma());
    reentrant_c = NULL;
    api.FreeInstance(c);
    CHECK(host_uses_comma());
    CHECK(log.bad_calls == 0);
}

static int has_decimal_comma(const char *s)
{
    for (const char *p = s; *p; p++)
        if (p > s && *p == ',' && p[-1] >= '0' && p[-1] <= '9' && p[1] >= '0' && p[1] <= '9') return 1;
    return 0;
}

static void same_outcome(const outcome *a, const outcome *b, const char *what)
{
    CHECK_MSG(strcmp(a->log.all, b->log.all) == 0, "%s: messages differ:\n--- C\n%s--- comma\n%s", what, a->log.all,
              b->log.all);
    CHECK_MSG(a->n == b->n && memcmp(a->bytes, b->bytes, a->n) == 0, "%s: serialized states differ", what);
    CHECK_MSG(!has_decimal_comma(b->log.all), "%s: a decimal comma in\n%s", what, b->log.all);
}

int main(int argc, char **argv)
{
    static const char *const candidates[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "nl_NL.UTF-8", NULL};
    const char *comma = NULL;
    if (argc != 2 && argc != 3) return 2;
    for (int pass = 0; pass < 2 && !comma; pass++) {
        if (pass == 1 && argc == 3) setenv("LOCPATH", argv[2], 1);
        for (int i = 0; candidates[i] && !comma; i++)
            if (setlocale(LC_NUMERIC, candidates[i]) && host_uses_comma()) comma = candidates[i];
    }
    if (!comma) {
        printf("test_fmu_locale: skipped: no locale with a decimal comma (tried de_DE.UTF-8 and others)\n");
        return 77;
    }

    /* The locale is set before the FMU is loaded, as a host would have it. */
    if (fmu_api_load(&api, argv[1])) return 2;
    static outcome in_comma, in_c, in_thread_locale;
    scenario(&in_comma);
    CHECK(host_uses_comma()); /* the FMU gave the host its locale back */
    reentrant();

    /* Kept for the per-thread case below; duplocale, because glibc's newlocale leaks its
     * LOCPATH search list. */
    locale_t loc = duplocale(LC_GLOBAL_LOCALE);
    setlocale(LC_NUMERIC, "C");
    scenario(&in_c);
    same_outcome(&in_c, &in_comma, comma);
    CHECK(strstr(in_c.log.all, "12.5") != NULL); /* the numbers are there at all */

    /* A per-thread locale (uselocale) is honoured and restored the same way. */
    CHECK(loc != (locale_t)0);
    if (loc) {
        locale_t old = uselocale(loc);
        CHECK(host_uses_comma());
        scenario(&in_thread_locale);
        CHECK(host_uses_comma());
        uselocale(old);
        freelocale(loc);
        same_outcome(&in_c, &in_thread_locale, "uselocale");
    }
    fmu_api_unload(&api);
    return test_done("test_fmu_locale");
}
