/* SPDX-License-Identifier: BSD-2-Clause */
/* fmuResourceLocation in the forms hosts write: file:/p, file:///p, file://localhost/p,
 * with and without a trailing slash, percent-encoded, or NULL. The FMU reports the decoded
 * path it keeps in its logFmiCalls trace. Anything else is accepted with a warning (the
 * model needs no resources). */
#include "testkit.h"
#include "fmu_vars.h"

#include <string.h>

static test_log lg;

static void accepted(fmu_api *api, const fmi2CallbackFunctions *cb, const char *uri, const char *path)
{
    test_log_clear(&lg);
    fmi2Component c = api->Instantiate("res", fmi2CoSimulation, fmu_guid, uri, cb, fmi2False, fmi2True);
    CHECK_MSG(c != NULL, "%s refused", uri ? uri : "NULL");
    char expect[512];
    if (path)
        snprintf(expect, sizeof expect, "resources at \"%s\"", path);
    else
        snprintf(expect, sizeof expect, "resources not given");
    CHECK_MSG(strstr(lg.all, expect) != NULL, "%s: expected %s in\n%s", uri ? uri : "NULL", expect, lg.all);
    CHECK_MSG(lg.warnings == 0 && lg.errors == 0, "%s: warnings or errors\n%s", uri ? uri : "NULL", lg.all);
    if (c) {
        CHECK(api->SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
        CHECK(api->EnterInitializationMode(c) == fmi2OK);
        CHECK(api->ExitInitializationMode(c) == fmi2OK);
        CHECK(api->DoStep(c, 0, 0.01, fmi2True) == fmi2OK);
    }
    api->FreeInstance(c);
}

static void ignored(fmu_api *api, const fmi2CallbackFunctions *cb, const char *uri)
{
    test_log_clear(&lg);
    fmi2Component c = api->Instantiate("res", fmi2CoSimulation, fmu_guid, uri, cb, fmi2False, fmi2False);
    CHECK_MSG(c != NULL, "%s refused", uri);
    CHECK_MSG(lg.warnings == 1 && strstr(lg.last, "fmuResourceLocation"), "%s: %s", uri, lg.all);
    api->FreeInstance(c);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "res");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);

    accepted(&api, &cb, NULL, NULL);
    accepted(&api, &cb, "file:/tmp/fmu/resources", "/tmp/fmu/resources");
    accepted(&api, &cb, "file:/tmp/fmu/resources/", "/tmp/fmu/resources");
    accepted(&api, &cb, "file:///tmp/fmu/resources", "/tmp/fmu/resources");
    accepted(&api, &cb, "file:///tmp/fmu/resources/", "/tmp/fmu/resources");
    accepted(&api, &cb, "file://localhost/tmp/fmu/resources/", "/tmp/fmu/resources");
    accepted(&api, &cb, "FILE:///tmp/fmu/resources", "/tmp/fmu/resources");
    accepted(&api, &cb, "file:///tmp/with%20space/r%C3%A9sum%c3%a9/", "/tmp/with space/r\xc3\xa9sum\xc3\xa9");
    accepted(&api, &cb, "file:///tmp/100%25/", "/tmp/100%");
    accepted(&api, &cb, "file:///", "/");

    ignored(&api, &cb, "http://example.org/resources");
    ignored(&api, &cb, "file://otherhost/tmp/resources");
    ignored(&api, &cb, "file:///tmp/bad%zzescape");
    ignored(&api, &cb, "file:///tmp/nul%00byte");
    ignored(&api, &cb, "/tmp/plain/path");
    ignored(&api, &cb, "");

    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_resources");
}
