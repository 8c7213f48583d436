/* SPDX-License-Identifier: BSD-2-Clause */
/* testkit_fmu.c: the FMU loader of tests/testkit.h. */
#include "testkit.h"

#include "drum.h"
#include "fmu_vars.h"

#include <dlfcn.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int fmu_api_load(fmu_api *api, const char *so_path)
{
    memset(api, 0, sizeof *api);
    api->so = dlopen(so_path, RTLD_NOW | RTLD_LOCAL);
    if (!api->so) {
        fprintf(stderr, "dlopen %s: %s\n", so_path, dlerror());
        return 1;
    }
    int missing = 0;
#define X(name)                                                                                                        \
    *(void **)&api->name = dlsym(api->so, "fmi2" #name);                                                               \
    if (!api->name) {                                                                                                  \
        fprintf(stderr, "%s does not export fmi2" #name "\n", so_path);                                                \
        missing++;                                                                                                     \
    }
    FMI2_ALL_FUNCTIONS(X)
#undef X
    if (missing) fmu_api_unload(api);
    return missing != 0;
}

void fmu_api_unload(fmu_api *api)
{
    if (api->so) dlclose(api->so);
    memset(api, 0, sizeof *api);
}

void test_log_init(test_log *log, const char *expect_name)
{
    memset(log, 0, sizeof *log);
    log->self = log;
    log->expect_name = expect_name;
}

void test_log_clear(test_log *log)
{
    log->count = log->warnings = log->errors = 0;
    log->last[0] = '\0';
    log->all[0] = '\0';
    log->all_len = 0;
}

static const char *status_name(fmi2Status s)
{
    static const char *const names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
    return (unsigned)s < 6 ? names[s] : "?";
}

void test_logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status, fmi2String category,
                 fmi2String message, ...)
{
    test_log *log = env;
    if (!log || log->self != log) {
        fprintf(stderr, "logger called with a foreign componentEnvironment %p\n", env);
        test_failures++;
        return;
    }
    if (!instanceName || !category || !message || (log->expect_name && strcmp(instanceName, log->expect_name) != 0)) {
        fprintf(stderr, "logger called with instanceName %s, category %s, message %s\n",
                instanceName ? instanceName : "NULL", category ? category : "NULL", message ? message : "NULL");
        log->bad_calls++;
        return;
    }
    log->count++;
    log->warnings += status == fmi2Warning;
    log->errors += status >= fmi2Discard && status != fmi2Pending;
    /* The FMU doubles '%' and '#' because the message is a format; undo that here. */
    char text[sizeof log->last];
    size_t o = 0;
    for (const char *p = message; *p && o + 1 < sizeof text; p++) {
        if ((*p == '%' || *p == '#') && p[1] == *p) p++;
        text[o++] = *p;
    }
    text[o] = '\0';
    memcpy(log->last, text, o + 1);
    int n = snprintf(log->all + log->all_len, sizeof log->all - log->all_len, "%s %s: %s\n", status_name(status),
                     category, text);
    if (n > 0) log->all_len += (size_t)n < sizeof log->all - log->all_len ? (size_t)n : 0;
    if (getenv("TEST_FMU_VERBOSE"))
        fprintf(stderr, "[%s] %s %s: %s\n", instanceName, status_name(status), category, text);
}

fmi2Component test_instantiate(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb, int logging_on)
{
    return api->Instantiate(name, fmi2CoSimulation, fmu_guid, NULL, cb, fmi2False, logging_on ? fmi2True : fmi2False);
}

fmi2Component test_init_mode(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_instantiate(api, name, cb, 0);
    CHECK(c != NULL);
    if (c) {
        CHECK(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
        CHECK(api->EnterInitializationMode(c) == fmi2OK);
        /* DRUMFMU_TEST_MODEL=2 runs a suite on the quasi_steady level (tests/fmu/CMakeLists.txt) */
        const char *level = getenv("DRUMFMU_TEST_MODEL");
        if (level && *level) {
            const fmi2ValueReference vr = test_vr("model");
            const fmi2Integer v = (fmi2Integer)strtol(level, NULL, 10);
            CHECK(api->SetInteger(c, &vr, 1, &v) == fmi2OK);
        }
    }
    return c;
}

static const fmu_var *var_named(const char *name)
{
    for (int i = 0; i < fmu_var_count; i++)
        if (strcmp(fmu_vars[i].name, name) == 0) return &fmu_vars[i];
    fprintf(stderr, "modelDescription.xml has no variable %s\n", name);
    abort();
}

fmi2ValueReference test_vr(const char *name) { return var_named(name)->vr; }

double test_get(fmu_api *api, fmi2Component c, const char *name)
{
    const fmu_var *v = var_named(name);
    fmi2Real r = NAN;
    fmi2Integer i = 0;
    fmi2Boolean b = 0;
    fmi2Status st = fmi2Error;
    switch (v->type) {
    case FMU_REAL: st = api->GetReal(c, &v->vr, 1, &r); break;
    case FMU_INTEGER: st = api->GetInteger(c, &v->vr, 1, &i), r = i; break;
    case FMU_BOOLEAN: st = api->GetBoolean(c, &v->vr, 1, &b), r = b; break;
    }
    CHECK_MSG(st == fmi2OK, "get %s returned %d", name, (int)st);
    return st == fmi2OK ? r : NAN;
}

double test_atol_u(fmu_api *api, fmi2Component c)
{
    /* the instance's parameters, read back through the FMU, into the model's formula */
    double p[DRUM_P_COUNT];
    const drum_param_info *info = drum_param_table();
    for (int k = 0; k < DRUM_P_COUNT; k++) p[k] = test_get(api, c, info[k].name);
    return drum_atol_u(p);
}

fmi2Status test_set(fmu_api *api, fmi2Component c, const char *name, double value)
{
    const fmu_var *v = var_named(name);
    fmi2Integer i = (fmi2Integer)value;
    fmi2Boolean b = value != 0.0;
    switch (v->type) {
    case FMU_REAL: return api->SetReal(c, &v->vr, 1, &value);
    case FMU_INTEGER: return api->SetInteger(c, &v->vr, 1, &i);
    case FMU_BOOLEAN: return api->SetBoolean(c, &v->vr, 1, &b);
    }
    return fmi2Error;
}
