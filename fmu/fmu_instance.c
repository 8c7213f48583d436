/* SPDX-License-Identifier: BSD-2-Clause */
/* Instance life: creation, the entry/exit check every fmi2 function goes through, reset and
 * the deferred free. */
#include "fmu_instance.h"

#include "fmu_log.h"
#include "fmu_model.h"
#include "fmu_resource.h"
#include "fmu_snapshot.h"

#include <stdlib.h>
#include <string.h>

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
                "%s: refused: fmi2FreeInstance was called during %s, which frees the instance as it returns", function,
                s->outer_call);
    } else if (nested && !nestable) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: refused: called while %s is in progress on this instance (from the logger callback); "
                "until it returns only getters of values, status and serialized states are allowed",
                function, s->outer_call);
    } else if (!(s->state & allowed)) {
        char names[160];
        fmu_state_names(allowed, names, sizeof names);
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

int fmu_instance_free_deferred(fmi2Component c)
{
    fmu *s = c;
    if (!s || s->magic != FMU_INSTANCE_MAGIC || s->call_depth == 0) return 0;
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
    return 1;
}

static void set_start_values(fmu *s)
{
    for (int i = 0; i < DRUM_P_COUNT; i++) s->p[i] = fmu_param_var((drum_param_id)i)->start;
    s->rtol_set = 0;
    for (int i = 0; i < FMU_IN_COUNT; i++) s->in[i] = fmu_input_var((fmu_input_id)i)->start;
}

void fmu_instance_reset(fmu *s)
{
    fmu_model_drop(s);
    set_start_values(s);
    s->t_start = 0.0;
    s->t_stop = 0.0;
    s->stop_defined = 0;
    s->state = FMU_INSTANTIATED;
}

static char *copy_string(const char *src)
{
    size_t n = strlen(src) + 1;
    char *dst = malloc(n);
    if (dst) memcpy(dst, src, n);
    return dst;
}

/* Memory comes from calloc/malloc, never from the host's callbacks, which a host may leave
 * NULL because the xml says canNotUseMemoryManagementFunctions. */
fmu *fmu_instance_create(const char *name, fmi2CallbackLogger logger, fmi2ComponentEnvironment env,
                         const char *resource_location, int logging_on)
{
    fmu *s = calloc(1, sizeof *s);
    if (s) s->name = copy_string(name);
    int res = s && s->name && resource_location ? fmu_resource_path(resource_location, &s->resource_dir) : 0;
    if (!s || !s->name || res < 0) {
        fmu_log_raw(logger, env, name, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2Instantiate: out of memory");
        destroy(s);
        return NULL;
    }
    s->magic = FMU_INSTANCE_MAGIC;
    s->logger = logger;
    s->env = env;
    s->log_mask = logging_on ? FMU_LOG_MASK_ALL : 0u;
    s->state = FMU_INSTANTIATED;
    s->c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    set_start_values(s);
    if (!s->c_locale)
        fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                "fmi2Instantiate: no \"C\" locale object; numbers in messages follow the host's LC_NUMERIC");
    if (resource_location && !s->resource_dir)
        fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                "fmi2Instantiate: fmuResourceLocation \"%s\" is not a local file: URI; ignored (the model "
                "needs no resources)",
                resource_location);
    fmu_log(s, fmi2OK, FMU_LOG_FMI_CALLS, "fmi2Instantiate: instance \"%s\", resources %s%s%s", s->name,
            s->resource_dir ? "at \"" : "not given", s->resource_dir ? s->resource_dir : "",
            s->resource_dir ? "\"" : "");
    return s;
}
