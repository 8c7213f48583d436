/* SPDX-License-Identifier: BSD-2-Clause */
/* Co-simulation stepping and the status queries; entry points only. fmi2DoStep is on the host's hot path:
 * with logging off it formats nothing and allocates nothing. */
#include "fmi2.h"
#include "fmu_clock.h"
#include "fmu_instance.h"
#include "fmu_log.h"
#include "fmu_model.h"

#include <math.h>

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint; /* snapshots are self-contained; nothing to release */
    fmu *s = FMU_BEGIN_UNTRACED(c, fmi2DoStep);
    fmi2Status status = fmi2Error;
    if (s) {
        const double now = drum_time(s->m); /* stepComplete implies a model */
        char a[FMU_NUM_LEN], b[FMU_NUM_LEN];
        if (fmu_log_wanted(s->log_mask, FMU_LOG_FMI_CALLS))
            fmu_log(s, fmi2OK, FMU_LOG_FMI_CALLS,
                    "fmi2DoStep(currentCommunicationPoint = %s, communicationStepSize = %s)", fmu_num(a, t),
                    fmu_num(b, h));
        if (!isfinite(t)) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2DoStep: currentCommunicationPoint = %s must be a finite number (the FMU's time is %s)",
                    fmu_num(a, t), fmu_num(b, now));
        } else if (!(h > 0.0 && isfinite(h))) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2DoStep: communicationStepSize = %s must be a finite number > 0", fmu_num(a, h));
        } else if (!isfinite(t + h)) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2DoStep: communicationStepSize = %s from currentCommunicationPoint = %s ends beyond the "
                    "largest double",
                    fmu_num(a, h), fmu_num(b, t));
        } else if (!(fabs(t - now) <= fmu_time_tolerance(now, h))) {
            char c3[FMU_NUM_LEN];
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2DoStep: currentCommunicationPoint = %s is not the FMU's time %s (accepted: within %s)",
                    fmu_num(a, t), fmu_num(b, now), fmu_num(c3, fmu_time_tolerance(now, h)));
        } else if (s->stop_defined && t + h > s->t_stop + fmu_stop_margin(s->t_stop)) {
            /* FMI 2.0, fmi2SetupExperiment: computing past a defined stopTime is an error. */
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2DoStep: currentCommunicationPoint + communicationStepSize = %s is past stopTime = %s "
                    "given to fmi2SetupExperiment",
                    fmu_num(a, t + h), fmu_num(b, s->t_stop));
        } else {
            /* t may lie a rounding error below now; the model only moves forward. */
            const double end = fmax(t + h, now);
            switch (drum_advance(s->m, end)) {
            case DRUM_OK: status = fmi2OK; break;
            case DRUM_DISCARD:
                status = fmi2Discard;
                s->state = FMU_STEP_FAILED;
                fmu_log(s, fmi2Discard, FMU_LOG_STATUS_ERROR,
                        "fmi2DoStep: the model stopped at t = %s short of %s; restore a saved FMU state or reset",
                        fmu_num(a, drum_time(s->m)), fmu_num(b, end));
                break;
            default: /* DRUM_ERROR: drum_advance never warns */
                s->state = FMU_ERROR;
                fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2DoStep: the model failed at t = %s",
                        fmu_num(a, drum_time(s->m)));
                break;
            }
        }
    }
    return fmu_finish(s, status);
}

static const char *kind_name(fmi2StatusKind kind)
{
    switch (kind) {
    case fmi2DoStepStatus: return "fmi2DoStepStatus";
    case fmi2PendingStatus: return "fmi2PendingStatus";
    case fmi2LastSuccessfulTime: return "fmi2LastSuccessfulTime";
    case fmi2Terminated: return "fmi2Terminated";
    }
    return "an unknown status kind";
}

/* FMI 2.0, 4.2.3: a status the slave cannot give is answered with fmi2Discard, which leaves
 * the instance usable (fmi2Error would end the simulation). */
static fmi2Status no_such_status(fmu *s, const char *fn, fmi2StatusKind kind)
{
    fmu_log(s, fmi2Discard, FMU_LOG_STATUS_ERROR,
            "%s(%s): not available; fmi2DoStep never returns fmi2Pending, so only "
            "fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated) answer",
            fn, kind_name(kind));
    return fmi2Discard;
}

static int out_ok(fmu *s, const char *fn, const void *value)
{
    if (!value) fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: value is NULL", fn);
    return value != NULL;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Status *value)
{
    fmu *s = FMU_BEGIN(c, fmi2GetStatus);
    fmi2Status status = s ? no_such_status(s, "fmi2GetStatus", kind) : fmi2Error;
    (void)value;
    return fmu_finish(s, status);
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real *value)
{
    fmu *s = FMU_BEGIN(c, fmi2GetRealStatus);
    fmi2Status status = fmi2Error;
    if (s && kind != fmi2LastSuccessfulTime) {
        status = no_such_status(s, "fmi2GetRealStatus", kind);
    } else if (s && out_ok(s, "fmi2GetRealStatus", value)) {
        *value = fmu_time(s);
        status = fmi2OK;
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Integer *value)
{
    fmu *s = FMU_BEGIN(c, fmi2GetIntegerStatus);
    fmi2Status status = s ? no_such_status(s, "fmi2GetIntegerStatus", kind) : fmi2Error;
    (void)value;
    return fmu_finish(s, status);
}

/* The FMU never asks the master to end the simulation. */
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean *value)
{
    fmu *s = FMU_BEGIN(c, fmi2GetBooleanStatus);
    fmi2Status status = fmi2Error;
    if (s && kind != fmi2Terminated) {
        status = no_such_status(s, "fmi2GetBooleanStatus", kind);
    } else if (s && out_ok(s, "fmi2GetBooleanStatus", value)) {
        *value = fmi2False;
        status = fmi2OK;
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind kind, fmi2String *value)
{
    fmu *s = FMU_BEGIN(c, fmi2GetStringStatus);
    fmi2Status status = s ? no_such_status(s, "fmi2GetStringStatus", kind) : fmi2Error;
    (void)value;
    return fmu_finish(s, status);
}
