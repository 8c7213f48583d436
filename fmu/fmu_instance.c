/* Instance life: fmi2Instantiate, fmi2FreeInstance, fmi2Reset, the platform queries and the
 * entry/exit check every other function goes through. */
#include "fmu_instance.h"
#include "fmu_snapshot.h"

#include <stdlib.h>
#include <string.h>

static const struct {
    fmu_state state;
    const char *name;
} state_names[] = {
    {FMU_INSTANTIATED, "instantiated"},   {FMU_INITIALIZATION_MODE, "initializationMode"},
    {FMU_STEP_COMPLETE, "stepComplete"},  {FMU_STEP_FAILED, "stepFailed"},
    {FMU_TERMINATED, "terminated"},       {FMU_ERROR, "error"},
    {FMU_FATAL, "fatal"},
};

const char *fmu_state_name(fmu_state st)
{
    for (size_t i = 0; i < sizeof state_names / sizeof state_names[0]; i++)
        if (state_names[i].state == st) return state_names[i].name;
    return "unknown";
}

static void allowed_names(unsigned allowed, char *out, size_t len)
{
    size_t o = 0;
    out[0] = '\0';
    for (size_t i = 0; i < sizeof state_names / sizeof state_names[0]; i++) {
        if (!(allowed & state_names[i].state)) continue;
        size_t n = strlen(state_names[i].name);
        if (o + n + 3 >= len) break;
        if (o) out[o++] = ',', out[o++] = ' ';
        memcpy(out + o, state_names[i].name, n + 1);
        o += n;
    }
}

static void destroy(fmu *s);

/* A logger that calls back on every message, the refusals' own included, would otherwise
 * recurse until the stack ran out; past this depth calls are refused without a message. */
enum { FMU_MAX_CALL_DEPTH = 8 };

static void enter(fmu *s, const char *function)
{
    if (s->call_depth++ == 0) {
        s->outer_call = function;
        if (s->c_locale) s->host_locale = uselocale(s->c_locale);
    }
}

static void leave(fmu *s)
{
    if (--s->call_depth > 0) return;
    if (s->c_locale && s->host_locale) uselocale(s->host_locale);
    if (s->free_pending) destroy(s);
}

/* The depth counts from before the first message, so that a call from inside the logger is
 * seen as nested even when it answers the trace or a refusal of the outer call. */
fmu *fmu_begin(fmi2Component c, unsigned allowed, int nestable, const char *function, int trace)
{
    fmu *s = c;
    if (!s || s->magic != FMU_INSTANCE_MAGIC || s->call_depth >= FMU_MAX_CALL_DEPTH) return NULL;
    const int nested = s->call_depth > 0;
    enter(s, function);
    if (s->free_pending) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: refused: fmi2FreeInstance was called during %s, which frees the instance as it returns",
                function, s->outer_call);
    } else if (nested && !nestable) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: refused: called while %s is in progress on this instance (from the logger callback); "
                "until it returns only getters of values, status and serialized states are allowed",
                function, s->outer_call);
    } else if (!(s->state & allowed)) {
        char names[160];
        allowed_names(allowed, names, sizeof names);
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: not allowed in state %s (allowed in: %s)", function,
                fmu_state_name(s->state), names[0] ? names : "none");
    } else {
        if (trace && fmu_log_wanted(s->log_mask, FMU_LOG_FMI_CALLS))
            fmu_log(s, fmi2OK, FMU_LOG_FMI_CALLS, "%s", function);
        return s;
    }
    leave(s);
    return NULL;
}

fmi2Status fmu_finish(fmu *s, fmi2Status status)
{
    if (s) leave(s);
    return status;
}

void fmu_set_start_values(fmu *s)
{
    for (int i = 0; i < DRUM_P_COUNT; i++) s->p[i] = fmu_param_var((drum_param_id)i)->start;
    s->rtol_set = 0;
    for (int i = 0; i < FMU_IN_COUNT; i++) s->in[i] = fmu_input_var((fmu_input_id)i)->start;
}

static char *copy_string(const char *src)
{
    size_t n = strlen(src) + 1;
    char *dst = malloc(n);
    if (dst) memcpy(dst, src, n);
    return dst;
}

static void destroy(fmu *s)
{
    if (!s) return;
    fmu_snapshot_free_all(s);
    fmu_model_drop(s);
    if (s->c_locale) freelocale(s->c_locale);
    free(s->name);
    free(s->resource_dir);
    s->magic = 0;
    free(s);
}

/* Memory comes from calloc/malloc, never from the host's callbacks, which a host may leave
 * NULL because the xml says canNotUseMemoryManagementFunctions. */
fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible; /* there is no user interface to show */
    fmi2CallbackLogger logger = functions ? functions->logger : NULL;
    fmi2ComponentEnvironment env = functions ? functions->componentEnvironment : NULL;
    const char *label = instanceName ? instanceName : "";
    const fmu_log_category E = FMU_LOG_STATUS_ERROR;
    fmu *s = NULL;
    int ok = logger != NULL; /* with nobody to tell why, refuse silently */

    if (ok && (!instanceName || !instanceName[0])) {
        fmu_log_raw(logger, env, label, fmi2Error, E, "fmi2Instantiate: instanceName must be a non-empty string");
        ok = 0;
    }
    if (ok && fmuType != fmi2CoSimulation) {
        fmu_log_raw(logger, env, label, fmi2Error, E,
                    "fmi2Instantiate: %s is a Co-Simulation FMU; Model Exchange (fmuType %d) is not supported",
                    fmu_model_identifier, (int)fmuType);
        ok = 0;
    }
    if (ok && (!fmuGUID || strcmp(fmuGUID, fmu_guid) != 0)) {
        fmu_log_raw(logger, env, label, fmi2Error, E,
                    "fmi2Instantiate: fmuGUID \"%s\" does not match this binary's \"%s\": the binary and "
                    "modelDescription.xml come from different builds",
                    fmuGUID ? fmuGUID : "(null)", fmu_guid);
        ok = 0;
    }
    if (ok) {
        s = calloc(1, sizeof *s);
        if (s) s->name = copy_string(instanceName);
        int res = s && s->name && fmuResourceLocation ? fmu_resource_path(fmuResourceLocation, &s->resource_dir) : 0;
        if (!s || !s->name || res < 0) {
            fmu_log_raw(logger, env, label, fmi2Error, E, "fmi2Instantiate: out of memory");
            destroy(s);
            s = NULL;
            ok = 0;
        }
    }
    if (ok) {
        s->magic = FMU_INSTANCE_MAGIC;
        s->logger = logger;
        s->env = env;
        s->log_mask = loggingOn ? FMU_LOG_MASK_ALL : 0u;
        s->state = FMU_INSTANTIATED;
        s->c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
        fmu_set_start_values(s);
        if (!s->c_locale)
            fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                    "fmi2Instantiate: no \"C\" locale object; numbers in messages follow the host's LC_NUMERIC");
        if (fmuResourceLocation && !s->resource_dir)
            fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                    "fmi2Instantiate: fmuResourceLocation \"%s\" is not a local file: URI; ignored (the model "
                    "needs no resources)",
                    fmuResourceLocation);
        fmu_log(s, fmi2OK, FMU_LOG_FMI_CALLS, "fmi2Instantiate: instance \"%s\", resources %s%s%s", s->name,
                s->resource_dir ? "at \"" : "not given", s->resource_dir ? s->resource_dir : "",
                s->resource_dir ? "\"" : "");
    }
    return s;
}

/* From inside the logger the outer call still uses the instance: the free waits for it. */
void fmi2FreeInstance(fmi2Component c)
{
    fmu *s = c;
    if (s && s->magic == FMU_INSTANCE_MAGIC && s->call_depth > 0) {
        if (!s->free_pending && s->call_depth < FMU_MAX_CALL_DEPTH) {
            s->free_pending = 1;
            enter(s, "fmi2FreeInstance");
            fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                    "fmi2FreeInstance: called while %s is in progress on this instance (from the logger callback); "
                    "the instance is freed when %s returns, and refuses every call until then",
                    s->outer_call, s->outer_call);
            leave(s);
        }
        s->free_pending = 1;
        return;
    }
    s = FMU_BEGIN(c, fmi2FreeInstance);
    if (s) s->free_pending = 1; /* freed by the fmu_finish of the outermost call: this one */
    fmu_finish(s, fmi2OK);
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *s = FMU_BEGIN(c, fmi2Reset);
    if (s) {
        fmu_model_drop(s);
        fmu_set_start_values(s);
        s->t_start = 0.0;
        s->t_stop = 0.0;
        s->stop_defined = 0;
        s->state = FMU_INSTANTIATED;
    }
    return fmu_finish(s, s ? fmi2OK : fmi2Error);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }
