/* From instantiated through initialization to terminated. */
#include "fmu_instance.h"

#include <math.h>

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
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
                        fmu_num(a, tolerance), fmu_num(b, rt->min), fmu_num(c2, rt->max), fmu_num(d2, s->p[DRUM_P_rtol]));
                status = fmi2Warning;
            } else if (toleranceDefined && s->rtol_set) {
                fmu_log(s, fmi2OK, FMU_LOG_SOLVER,
                        "fmi2SetupExperiment: tolerance %s not used; rtol = %s was set by the host",
                        fmu_num(a, tolerance), fmu_num(b, s->p[DRUM_P_rtol]));
            } else if (toleranceDefined) {
                s->p[DRUM_P_rtol] = tolerance;
                fmu_log(s, fmi2OK, FMU_LOG_SOLVER, "fmi2SetupExperiment: tolerance %s sets rtol", fmu_num(a, tolerance));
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
