/* SPDX-License-Identifier: BSD-2-Clause */
/* The instance's life, from fmi2Instantiate through initialization to fmi2Terminate,
 * fmi2Reset and fmi2FreeInstance, and the calls that concern the instance as a whole
 * (logging, platform). Entry points only: the work is done by the services they call. */
#include "fmi2.h"
#include "fmu_instance.h"
#include "fmu_log.h"
#include "fmu_model.h"

#include <math.h>
#include <string.h>

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible; /* there is no user interface to show */
    fmi2CallbackLogger logger = functions ? functions->logger : NULL;
    fmi2ComponentEnvironment env = functions ? functions->componentEnvironment : NULL;
    const char *label = instanceName ? instanceName : "";
    const fmu_log_category E = FMU_LOG_STATUS_ERROR;
    if (!logger) return NULL; /* with nobody to tell why, refuse silently */
    if (!instanceName || !instanceName[0]) {
        fmu_log_raw(logger, env, label, fmi2Error, E, "fmi2Instantiate: instanceName must be a non-empty string");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        fmu_log_raw(logger, env, label, fmi2Error, E,
                    "fmi2Instantiate: %s is a Co-Simulation FMU; Model Exchange (fmuType %d) is not supported",
                    fmu_model_identifier, (int)fmuType);
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, fmu_guid) != 0) {
        fmu_log_raw(logger, env, label, fmi2Error, E,
                    "fmi2Instantiate: fmuGUID \"%s\" does not match this binary's \"%s\": the binary and "
                    "modelDescription.xml come from different builds",
                    fmuGUID ? fmuGUID : "(null)", fmu_guid);
        return NULL;
    }
    return fmu_instance_create(instanceName, logger, env, fmuResourceLocation, loggingOn != fmi2False);
}

void fmi2FreeInstance(fmi2Component c)
{
    if (fmu_instance_free_deferred(c)) return;
    fmu *s = FMU_BEGIN(c, fmi2FreeInstance);
    if (s) s->free_pending = 1; /* freed by the fmu_finish of the outermost call: this one */
    fmu_finish(s, fmi2OK);
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *s = FMU_BEGIN(c, fmi2Reset);
    if (s) fmu_instance_reset(s);
    return fmu_finish(s, s ? fmi2OK : fmi2Error);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu *s = FMU_BEGIN(c, fmi2SetupExperiment);
    fmi2Status status = fmi2Error;
    if (s) {
        char a[FMU_NUM_LEN], b[FMU_NUM_LEN], c2[FMU_NUM_LEN], d2[FMU_NUM_LEN];
        status = fmi2OK;
        if (!isfinite(startTime)) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2SetupExperiment: startTime = %s is not finite",
                    fmu_num(a, startTime));
            status = fmi2Error;
        } else if (stopTimeDefined && !(isfinite(stopTime) && stopTime >= startTime)) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2SetupExperiment: stopTime = %s must be finite and not before startTime = %s",
                    fmu_num(a, stopTime), fmu_num(b, startTime));
            status = fmi2Error;
        } else {
            /* The integrator's tolerance is the parameter rtol. A master's tolerance sets it
             * unless the host set rtol itself, which is the more specific request; either way
             * the value used is readable as rtol, so a run is reproducible from its parameters. */
            const fmu_var *rt = fmu_param_var(DRUM_P_rtol);
            if (toleranceDefined && !(tolerance >= rt->min && tolerance <= rt->max)) {
                fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING,
                        "fmi2SetupExperiment: tolerance = %s is outside rtol's range [%s, %s]; rtol stays %s",
                        fmu_num(a, tolerance), fmu_num(b, rt->min), fmu_num(c2, rt->max),
                        fmu_num(d2, s->p[DRUM_P_rtol]));
                status = fmi2Warning;
            } else if (toleranceDefined && s->rtol_set) {
                fmu_log(s, fmi2OK, FMU_LOG_SOLVER,
                        "fmi2SetupExperiment: tolerance %s not used; rtol = %s was set by the host",
                        fmu_num(a, tolerance), fmu_num(b, s->p[DRUM_P_rtol]));
            } else if (toleranceDefined) {
                s->p[DRUM_P_rtol] = tolerance;
                fmu_log(s, fmi2OK, FMU_LOG_SOLVER, "fmi2SetupExperiment: tolerance %s sets rtol",
                        fmu_num(a, tolerance));
            }
            fmu_model_drop(s); /* a model made for another start time is stale */
            s->t_start = startTime;
            s->stop_defined = stopTimeDefined != fmi2False;
            s->t_stop = stopTimeDefined ? stopTime : 0.0;
        }
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu *s = FMU_BEGIN(c, fmi2EnterInitializationMode);
    if (s) s->state = FMU_INITIALIZATION_MODE;
    return fmu_finish(s, s ? fmi2OK : fmi2Error);
}

/* A parameter set that fails only as a whole (theta1 >= theta2, say) leaves the FMU in
 * initialization mode so the host can correct it; failing to build the model is an error. */
fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *s = FMU_BEGIN(c, fmi2ExitInitializationMode);
    fmi2Status status = fmi2Error;
    if (s) {
        char msg[512];
        drum_status check = drum_params_check(s->p, msg, sizeof msg);
        if (check == DRUM_ERROR) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2ExitInitializationMode: %s", msg);
        } else if ((status = fmu_model_ready(s)) > fmi2Warning) {
            s->state = FMU_ERROR;
        } else {
            if (check == DRUM_WARNING) {
                fmu_log(s, fmi2Warning, FMU_LOG_STATUS_WARNING, "fmi2ExitInitializationMode: %s", msg);
                status = fmi2Warning;
            }
            s->state = FMU_STEP_COMPLETE;
        }
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *s = FMU_BEGIN(c, fmi2Terminate);
    if (s) s->state = FMU_TERMINATED;
    return fmu_finish(s, s ? fmi2OK : fmi2Error);
}

/* All or nothing: an unknown category name rejects the whole call, so the host never
 * ends up with half of what it asked for. */
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    fmu *s = FMU_BEGIN(c, fmi2SetDebugLogging);
    fmi2Status status = fmi2Error;
    if (s) {
        unsigned bits = 0;
        status = fmi2OK;
        if (nCategories > 0 && !categories) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2SetDebugLogging: categories is NULL but nCategories = %zu",
                    nCategories);
            status = fmi2Error;
        }
        for (size_t i = 0; status == fmi2OK && i < nCategories; i++) {
            int k = fmu_log_category_of(categories[i]);
            if (k < 0) {
                fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                        "fmi2SetDebugLogging: unknown log category \"%s\" (known: logEvents, logSolver, "
                        "logStatusWarning, logStatusError, logAll, logFmiCalls)",
                        categories[i] ? categories[i] : "(null)");
                status = fmi2Error;
            }
            bits |= k >= 0 ? 1u << k : 0u;
        }
        if (status == fmi2OK) {
            if (nCategories == 0) bits = FMU_LOG_MASK_ALL;
            s->log_mask = loggingOn ? (s->log_mask | bits) : (s->log_mask & ~bits);
        }
    }
    return fmu_finish(s, status);
}
