/* SPDX-License-Identifier: BSD-2-Clause */
/* slave.c: see slave.h. */
#include "slave.h"

#include "util.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *ds_status_name(fmi2Status s)
{
    static const char *const n[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
    return (unsigned)s < 6 ? n[s] : "(invalid status)";
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    ds_inst *in = env;
    char buf[sizeof in->last_msg];
    if (message) {
        va_list ap;
        va_start(ap, message);
        vsnprintf(buf, sizeof buf, message, ap);
        va_end(ap);
    } else {
        snprintf(buf, sizeof buf, "(no message)");
    }
    size_t n = strlen(buf);
    while (n && (buf[n - 1] == '\n' || buf[n - 1] == '\r')) buf[--n] = '\0';
    if (!in) {
        fprintf(stderr, "drumsim: FMU '%s' [%s] %s: %s\n", instance ? instance : "?", category ? category : "",
                ds_status_name(status), buf);
        return;
    }
    memcpy(in->last_msg, buf, n + 1);
    in->last_msg_status = status;
    if (in->quiet) return;
    if (status != fmi2OK || in->show_messages || in->log_calls)
        fprintf(stderr, "drumsim: FMU '%s' [%s] %s: %s\n", instance ? instance : in->name, category ? category : "",
                ds_status_name(status), buf);
}

static void *alloc_memory(size_t n, size_t size) { return calloc(n ? n : 1, size ? size : 1); }

static fmi2Status note(ds_inst *in, fmi2Status s)
{
    if (s == fmi2Error || s == fmi2Fatal) in->broken = 1;
    if (s == fmi2Fatal) in->fatal = 1;
    return s;
}

#define LOG(...)                                                                                                       \
    do {                                                                                                               \
        if (in->log_calls) {                                                                                           \
            fprintf(stderr, "[%s] ", in->name);                                                                        \
            fprintf(stderr, __VA_ARGS__);                                                                              \
            fputc('\n', stderr);                                                                                       \
        }                                                                                                              \
    } while (0)

ds_inst *ds_inst_new(ds_fmu *f, const char *name, int log_calls, int logging_on, char *err)
{
    ds_inst *in = ds_calloc(1, sizeof *in);
    in->f = f;
    in->name = ds_strdup(name);
    in->log_calls = log_calls;
    in->show_messages = logging_on;
    fmi2CallbackFunctions cb = {logger, alloc_memory, free, NULL, in};
    in->cb = ds_malloc(sizeof *in->cb);
    memcpy(in->cb, &cb, sizeof cb);
    LOG("fmi2Instantiate(instanceName=\"%s\", fmuType=fmi2CoSimulation, fmuGUID=\"%s\", fmuResourceLocation=\"%s\", "
        "visible=fmi2False, loggingOn=%s)",
        name, f->md.guid, f->resource_uri, logging_on ? "fmi2True" : "fmi2False");
    in->c = f->api.Instantiate(name, fmi2CoSimulation, f->md.guid, f->resource_uri, in->cb, fmi2False,
                               logging_on ? fmi2True : fmi2False);
    if (log_calls) fprintf(stderr, "[%s]   -> %p\n", name, in->c);
    if (!in->c) {
        ds_fail(err, "fmi2Instantiate(\"%s\") returned NULL%s%s", name,
                in->last_msg[0] ? "; the FMU's last message: " : "", in->last_msg);
        free(in->cb);
        free(in->name);
        free(in);
        return NULL;
    }
    if (logging_on) {
        /* Every category: what --log asks for. */
        LOG("fmi2SetDebugLogging(loggingOn=fmi2True, nCategories=0)");
        fmi2Status s = f->api.SetDebugLogging(in->c, fmi2True, 0, NULL);
        if (log_calls) fprintf(stderr, "[%s]   -> %s\n", name, ds_status_name(s));
    }
    return in;
}

void ds_inst_free(ds_inst *in)
{
    if (!in) return;
    if (in->c && !in->fatal) {
        LOG("fmi2FreeInstance()");
        in->f->api.FreeInstance(in->c);
    }
    free(in->cb);
    free(in->name);
    free(in);
}

int ds_inst_fail(ds_inst *in, char *err, const char *call, fmi2Status s)
{
    if (in->last_msg[0])
        return ds_fail(err, "%s returned %s (expected fmi2OK); the FMU's last message: %s", call, ds_status_name(s),
                       in->last_msg);
    return ds_fail(err, "%s returned %s (expected fmi2OK); the FMU logged no message", call, ds_status_name(s));
}

/* The result line that follows a call's LOG line. */
#define LOG_MORE(...)                                                                                                  \
    do {                                                                                                               \
        if (in->log_calls) {                                                                                           \
            fprintf(stderr, "[%s]   ", in->name);                                                                      \
            fprintf(stderr, __VA_ARGS__);                                                                              \
        }                                                                                                              \
    } while (0)

#define RET(expr)                                                                                                      \
    do {                                                                                                               \
        fmi2Status s_ = note(in, (expr));                                                                              \
        LOG_MORE("-> %s\n", ds_status_name(s_));                                                                       \
        return s_;                                                                                                     \
    } while (0)

fmi2Status ds_setup(ds_inst *in, int tol_defined, double tol, double t0, int stop_defined, double tstop)
{
    LOG("fmi2SetupExperiment(toleranceDefined=%s, tolerance=%.17g, startTime=%.17g, stopTimeDefined=%s, stopTime=%.17g)",
        tol_defined ? "fmi2True" : "fmi2False", tol, t0, stop_defined ? "fmi2True" : "fmi2False", tstop);
    RET(in->f->api.SetupExperiment(in->c, tol_defined ? fmi2True : fmi2False, tol, t0,
                                   stop_defined ? fmi2True : fmi2False, tstop));
}

fmi2Status ds_enter_init(ds_inst *in)
{
    LOG("fmi2EnterInitializationMode()");
    RET(in->f->api.EnterInitializationMode(in->c));
}

fmi2Status ds_exit_init(ds_inst *in)
{
    LOG("fmi2ExitInitializationMode()");
    RET(in->f->api.ExitInitializationMode(in->c));
}

fmi2Status ds_do_step(ds_inst *in, double t, double h)
{
    LOG("fmi2DoStep(currentCommunicationPoint=%.17g, communicationStepSize=%.17g, noSetFMUStatePriorToCurrentPoint=fmi2True)",
        t, h);
    RET(in->f->api.DoStep(in->c, t, h, fmi2True));
}

fmi2Status ds_terminate(ds_inst *in)
{
    LOG("fmi2Terminate()");
    RET(in->f->api.Terminate(in->c));
}

fmi2Status ds_reset(ds_inst *in)
{
    LOG("fmi2Reset()");
    RET(in->f->api.Reset(in->c));
}

fmi2Status ds_last_successful_time(ds_inst *in, double *t)
{
    LOG("fmi2GetRealStatus(fmi2LastSuccessfulTime)");
    fmi2Status s = in->f->api.GetRealStatus(in->c, fmi2LastSuccessfulTime, t);
    LOG_MORE("-> %s, %.17g\n", ds_status_name(s), s == fmi2OK ? *t : 0.0);
    return s;
}

static void log_vrs(ds_inst *in, const char *fn, const fmi2ValueReference *vr, size_t n)
{
    if (in->log_calls) fprintf(stderr, "[%s] %s(vr=[", in->name, fn);
    for (size_t i = 0; i < n && in->log_calls; i++) fprintf(stderr, "%s%u", i ? ", " : "", vr[i]);
    if (in->log_calls) fprintf(stderr, "]");
}

#define LOG_VALUES(fmt, v, n)                                                                                          \
    do {                                                                                                               \
        if (in->log_calls) {                                                                                           \
            fprintf(stderr, ", value=[");                                                                              \
            for (size_t i_ = 0; i_ < (n); i_++) fprintf(stderr, "%s" fmt, i_ ? ", " : "", (v)[i_]);                    \
            fprintf(stderr, "]");                                                                                      \
        }                                                                                                              \
    } while (0)

fmi2Status ds_set_real(ds_inst *in, const fmi2ValueReference *vr, size_t n, const double *v)
{
    log_vrs(in, "fmi2SetReal", vr, n);
    LOG_VALUES("%.17g", v, n);
    if (in->log_calls) fprintf(stderr, ")\n");
    RET(in->f->api.SetReal(in->c, vr, n, v));
}

fmi2Status ds_set_integer(ds_inst *in, const fmi2ValueReference *vr, size_t n, const int *v)
{
    log_vrs(in, "fmi2SetInteger", vr, n);
    LOG_VALUES("%d", v, n);
    if (in->log_calls) fprintf(stderr, ")\n");
    RET(in->f->api.SetInteger(in->c, vr, n, v));
}

fmi2Status ds_set_boolean(ds_inst *in, const fmi2ValueReference *vr, size_t n, const int *v)
{
    log_vrs(in, "fmi2SetBoolean", vr, n);
    LOG_VALUES("%d", v, n);
    if (in->log_calls) fprintf(stderr, ")\n");
    RET(in->f->api.SetBoolean(in->c, vr, n, v));
}

fmi2Status ds_set_string(ds_inst *in, const fmi2ValueReference *vr, size_t n, const char *const *v)
{
    log_vrs(in, "fmi2SetString", vr, n);
    LOG_VALUES("\"%s\"", v, n);
    if (in->log_calls) fprintf(stderr, ")\n");
    RET(in->f->api.SetString(in->c, vr, n, (const fmi2String *)v));
}

#define GET_BODY(fn, call, fmt)                                                                                        \
    log_vrs(in, fn, vr, n);                                                                                            \
    if (in->log_calls) fprintf(stderr, ")\n");                                                                         \
    fmi2Status s = note(in, call);                                                                                     \
    if (in->log_calls) {                                                                                               \
        fprintf(stderr, "[%s]   -> %s", in->name, ds_status_name(s));                                                  \
        if (s <= fmi2Warning) LOG_VALUES(fmt, v, n);                                                                   \
        fprintf(stderr, "\n");                                                                                         \
    }                                                                                                                  \
    return s

fmi2Status ds_get_real(ds_inst *in, const fmi2ValueReference *vr, size_t n, double *v)
{
    GET_BODY("fmi2GetReal", in->f->api.GetReal(in->c, vr, n, v), "%.17g");
}

fmi2Status ds_get_integer(ds_inst *in, const fmi2ValueReference *vr, size_t n, int *v)
{
    GET_BODY("fmi2GetInteger", in->f->api.GetInteger(in->c, vr, n, v), "%d");
}

fmi2Status ds_get_boolean(ds_inst *in, const fmi2ValueReference *vr, size_t n, int *v)
{
    GET_BODY("fmi2GetBoolean", in->f->api.GetBoolean(in->c, vr, n, v), "%d");
}

fmi2Status ds_get_state(ds_inst *in, fmi2FMUstate *st)
{
    LOG("fmi2GetFMUstate()");
    RET(in->f->api.GetFMUstate(in->c, st));
}

fmi2Status ds_set_state(ds_inst *in, fmi2FMUstate st)
{
    LOG("fmi2SetFMUstate(%p)", st);
    RET(in->f->api.SetFMUstate(in->c, st));
}

fmi2Status ds_free_state(ds_inst *in, fmi2FMUstate *st)
{
    LOG("fmi2FreeFMUstate(%p)", *st);
    RET(in->f->api.FreeFMUstate(in->c, st));
}

fmi2Status ds_serialized_size(ds_inst *in, fmi2FMUstate st, size_t *n)
{
    LOG("fmi2SerializedFMUstateSize(%p)", st);
    fmi2Status s = note(in, in->f->api.SerializedFMUstateSize(in->c, st, n));
    LOG_MORE("-> %s, %zu\n", ds_status_name(s), s <= fmi2Warning ? *n : 0);
    return s;
}

fmi2Status ds_serialize(ds_inst *in, fmi2FMUstate st, char *buf, size_t n)
{
    LOG("fmi2SerializeFMUstate(%p, size=%zu)", st, n);
    RET(in->f->api.SerializeFMUstate(in->c, st, buf, n));
}

fmi2Status ds_deserialize(ds_inst *in, const char *buf, size_t n, fmi2FMUstate *st)
{
    LOG("fmi2DeSerializeFMUstate(size=%zu)", n);
    RET(in->f->api.DeSerializeFMUstate(in->c, buf, n, st));
}
