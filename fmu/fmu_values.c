/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2Get/Set for Real, Integer, Boolean and String, driven by the generated table.
 *
 * A Set call is all or nothing: every value is checked first, and if any is refused none
 * is applied, so a refused call leaves the instance exactly as it was (and the state too:
 * a bad argument is the host's error, not the model's). */
#include "fmi2.h"
#include "fmu_instance.h"
#include "fmu_log.h"
#include "fmu_model.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const type_names[] = {[FMU_REAL] = "Real", [FMU_INTEGER] = "Integer", [FMU_BOOLEAN] = "Boolean"};

/* A value of one of the three types, so one path serves all getters and setters. */
typedef union {
    fmi2Real *r;
    fmi2Integer *i;
    fmi2Boolean *b;
} out_values;

typedef union {
    const fmi2Real *r;
    const fmi2Integer *i;
    const fmi2Boolean *b;
} in_values;

static int arguments_ok(fmu *s, const char *fn, const fmi2ValueReference vr[], size_t nvr, const void *values)
{
    if (nvr > 0 && (!vr || !values)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: vr or value is NULL with nvr = %zu", fn, nvr);
        return 0;
    }
    return 1;
}

static const fmu_var *lookup(fmu *s, const char *fn, fmi2ValueReference vr, fmu_type type)
{
    const fmu_var *v = fmu_var_find(vr);
    if (!v) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: no variable has value reference %u", fn, vr);
    } else if (v->type != type) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s (value reference %u) is of type %s, not %s", fn, v->name,
                vr, type_names[v->type], type_names[type]);
        v = NULL;
    }
    return v;
}

static fmi2Integer to_integer(double x)
{
    if (!(x == x)) return 0;
    if (x >= (double)INT_MAX) return INT_MAX;
    if (x <= (double)INT_MIN) return INT_MIN;
    return (fmi2Integer)x;
}

/* Outputs come from the model; during initialization mode that model is built on demand
 * from the parameters as they stand, so the host can read consistent initial outputs. */
static int read_outputs(fmu *s, const char *fn, double y[DRUM_Y_COUNT], fmi2Status *status)
{
    const int model_current = s->m && memcmp(s->m_p, s->p, sizeof s->p) == 0;
    if (s->state == FMU_INITIALIZATION_MODE && s->call_depth > 1 && !model_current) {
        /* building it would free the model the outer call may be working on */
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: no output values while %s is in progress: the model for the parameters as set is not built yet",
                fn, s->outer_call);
        return 0;
    }
    if (s->state == FMU_INITIALIZATION_MODE) {
        const fmi2Status ready = fmu_model_ready(s);
        if (ready > fmi2Warning) return 0;
        if (ready > *status) *status = ready; /* the model logged a warning on the way */
    }
    if (!s->m) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: no output values: the model was never created", fn);
        return 0;
    }
    drum_outputs(s->m, y);
    return 1;
}

static fmi2Status get_values(fmu *s, const char *fn, fmu_type type, const fmi2ValueReference vr[], size_t nvr,
                             out_values out)
{
    double y[DRUM_Y_COUNT];
    int have_y = 0;
    fmi2Status warn = fmi2OK;
    fmi2Status status = arguments_ok(s, fn, vr, nvr, out.r) ? fmi2OK : fmi2Error;
    for (size_t k = 0; status == fmi2OK && k < nvr; k++) {
        const fmu_var *v = lookup(s, fn, vr[k], type);
        double x = 0.0;
        if (!v) {
            status = fmi2Error;
        } else if (v->causality == FMU_PARAMETER) {
            x = s->p[v->index];
        } else if (v->causality == FMU_INPUT) {
            x = s->in[v->index];
        } else if (have_y || (have_y = read_outputs(s, fn, y, &warn))) {
            x = y[v->index];
            /* The parameters' checks are meant to keep the model finite; if a state slips past
             * them, the host is told instead of reading NaN as a valid value. */
            if (!isfinite(x)) {
                char a[FMU_NUM_LEN], b[FMU_NUM_LEN];
                fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                        "%s: %s = %s at t = %s is not a finite number: the model's state has degenerated", fn, v->name,
                        fmu_num(a, x), fmu_num(b, fmu_time(s)));
                status = fmi2Error;
            }
        } else {
            status = fmi2Error;
        }
        if (status != fmi2OK) break;
        switch (type) {
        case FMU_REAL: out.r[k] = x; break;
        case FMU_INTEGER: out.i[k] = to_integer(x); break;
        case FMU_BOOLEAN: out.b[k] = x != 0.0 ? fmi2True : fmi2False; break;
        }
    }
    return status == fmi2OK ? warn : status;
}

/* drum_param_check_one knows each value's range (evenness of N included), so a bad value
 * is refused at once rather than only at fmi2ExitInitializationMode. */
static int param_value_ok(drum_param_id id, double x, char *msg, size_t len)
{
    return drum_param_check_one(id, x, msg, len) == DRUM_OK;
}

static int settable(fmu *s, const char *fn, const fmu_var *v, double x)
{
    char msg[512], a[FMU_NUM_LEN], b[FMU_NUM_LEN];
    int ok = 0;
    if (v->causality == FMU_OUTPUT || v->causality == FMU_LOCAL) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s is %s and cannot be set", fn, v->name,
                v->causality == FMU_OUTPUT ? "an output" : "a local variable");
    } else if (v->causality == FMU_PARAMETER && v->variability == FMU_FIXED &&
               !(s->state & (FMU_INSTANTIATED | FMU_INITIALIZATION_MODE))) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: %s is a fixed parameter, settable only before fmi2ExitInitializationMode (state is %s)", fn,
                v->name, fmu_state_name(s->state));
    } else if (v->causality == FMU_PARAMETER && !param_value_ok((drum_param_id)v->index, x, msg, sizeof msg)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s; %s keeps %s", fn, msg, v->name,
                fmu_num(a, s->p[v->index]));
    } else if (v->causality == FMU_INPUT && drum_omega_check(x, msg, sizeof msg) != DRUM_OK) {
        /* Omega is the only input (FMU_IN_COUNT == 1); the model owns its rule */
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s; %s keeps %s", fn, msg, v->name,
                fmu_num(b, s->in[v->index]));
    } else {
        ok = 1;
    }
    return ok;
}

static double in_value(fmu_type type, in_values in, size_t k)
{
    switch (type) {
    case FMU_REAL: return in.r[k];
    case FMU_INTEGER: return (double)in.i[k];
    case FMU_BOOLEAN: return in.b[k] ? 1.0 : 0.0;
    }
    return 0.0;
}

static fmi2Status set_values(fmu *s, const char *fn, fmu_type type, const fmi2ValueReference vr[], size_t nvr,
                             in_values in)
{
    fmi2Status status = arguments_ok(s, fn, vr, nvr, in.r) ? fmi2OK : fmi2Error;
    int inputs_changed = 0;
    double in_before[FMU_IN_COUNT]; /* a value the model refuses leaves the old one */
    memcpy(in_before, s->in, sizeof in_before);
    for (size_t k = 0; status == fmi2OK && k < nvr; k++) {
        const fmu_var *v = lookup(s, fn, vr[k], type);
        if (!v || !settable(s, fn, v, in_value(type, in, k))) status = fmi2Error;
    }
    for (size_t k = 0; status == fmi2OK && k < nvr; k++) {
        const fmu_var *v = fmu_var_find(vr[k]);
        double x = in_value(type, in, k);
        if (v->causality == FMU_PARAMETER) {
            s->p[v->index] = x;
            if (v->index == DRUM_P_rtol) s->rtol_set = 1;
        } else {
            s->in[v->index] = x;
            inputs_changed = 1;
        }
    }
    if (status == fmi2OK && inputs_changed) {
        status = fmu_model_apply_inputs(s);
        if (status == fmi2Error) memcpy(s->in, in_before, sizeof in_before);
    }
    return status;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu *s = FMU_BEGIN(c, fmi2GetReal);
    fmi2Status status = s ? get_values(s, "fmi2GetReal", FMU_REAL, vr, nvr, (out_values){.r = value}) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    fmu *s = FMU_BEGIN(c, fmi2GetInteger);
    fmi2Status status = s ? get_values(s, "fmi2GetInteger", FMU_INTEGER, vr, nvr, (out_values){.i = value}) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    fmu *s = FMU_BEGIN(c, fmi2GetBoolean);
    fmi2Status status = s ? get_values(s, "fmi2GetBoolean", FMU_BOOLEAN, vr, nvr, (out_values){.b = value}) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    fmu *s = FMU_BEGIN(c, fmi2SetReal);
    fmi2Status status = s ? set_values(s, "fmi2SetReal", FMU_REAL, vr, nvr, (in_values){.r = value}) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    fmu *s = FMU_BEGIN(c, fmi2SetInteger);
    fmi2Status status = s ? set_values(s, "fmi2SetInteger", FMU_INTEGER, vr, nvr, (in_values){.i = value}) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    fmu *s = FMU_BEGIN(c, fmi2SetBoolean);
    fmi2Status status = s ? set_values(s, "fmi2SetBoolean", FMU_BOOLEAN, vr, nvr, (in_values){.b = value}) : fmi2Error;
    return fmu_finish(s, status);
}

/* The FMU has no String variables: any value reference is unknown. */
static fmi2Status no_strings(fmu *s, const char *fn, const fmi2ValueReference vr[], size_t nvr, const void *values)
{
    fmi2Status status = arguments_ok(s, fn, vr, nvr, values) ? fmi2OK : fmi2Error;
    if (status == fmi2OK && nvr > 0) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: no String variable has value reference %u (this FMU has none)",
                fn, vr[0]);
        status = fmi2Error;
    }
    return status;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    fmu *s = FMU_BEGIN(c, fmi2GetString);
    fmi2Status status = s ? no_strings(s, "fmi2GetString", vr, nvr, value) : fmi2Error;
    return fmu_finish(s, status);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    fmu *s = FMU_BEGIN(c, fmi2SetString);
    fmi2Status status = s ? no_strings(s, "fmi2SetString", vr, nvr, value) : fmi2Error;
    return fmu_finish(s, status);
}
