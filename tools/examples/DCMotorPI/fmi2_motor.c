/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2_motor.c: the FMI 2.0 Co-Simulation functions of DCMotorPI: life cycle, values, steps.
 * Messages go to the logger callback only. */
#include "fmi2_motor.h"
#include "motor_vars.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GUID "{5f3e2a64-9d1c-4b7e-a0f2-6c1d8e4b9a31}"
#define EXPORT __attribute__((visibility("default")))

void motor_log(motor_inst *in, fmi2Status s, const char *category, const char *fmt, ...)
{
    if (!in || !in->logger) return;
    if (s == fmi2OK && !in->logging) return;
    char buf[512], msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* The message is a format (FMI 2.0 section 2.1.5): '%' and '#' are doubled and no
     * argument follows, so a host that formats it and one that prints it show the same text. */
    size_t o = 0;
    for (const char *p = buf; *p && o + 2 < sizeof msg; p++) {
        if (*p == '%' || *p == '#') msg[o++] = *p;
        msg[o++] = *p;
    }
    msg[o] = '\0';
    in->logger(in->env, in->name, s, category, msg);
}

static const char *phase_name(motor_phase p)
{
    static const char *const n[] = {"instantiated", "initialization mode", "step mode", "terminated", "error"};
    return n[p];
}

motor_inst *motor_enter(fmi2Component c, unsigned allowed, const char *fn)
{
    motor_inst *in = c;
    if (!in) return NULL;
    if (!(allowed & PH(in->phase))) {
        motor_log(in, fmi2Error, "logStatusError", "%s: not allowed in %s", fn, phase_name(in->phase));
        return NULL;
    }
    return in;
}

static void defaults(motor_inst *in)
{
    memset(&in->m, 0, sizeof in->m);
    memcpy(in->m.p, motor_param_start, sizeof in->m.p);
    in->m.w_ref = MOTOR_START_Omega_ref;
    in->m.t_load = MOTOR_START_T_load;
    in->t = 0;
    in->phase = PH_INSTANTIATED;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
EXPORT const char *fmi2GetVersion(void) { return fmi2Version; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging)
{
    (void)resources, (void)visible;
    if (!cb || !cb->logger) return NULL;
    motor_inst tmp = {.logger = cb->logger, .env = cb->componentEnvironment, .name = (char *)(name ? name : "?")};
    if (!name || !name[0]) {
        motor_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: expected a non-empty instance name");
        return NULL;
    }
    if (type != fmi2CoSimulation) {
        motor_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: DCMotorPI is a Co-Simulation FMU only");
        return NULL;
    }
    if (!guid || strcmp(guid, GUID) != 0) {
        motor_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: GUID %s: expected %s", guid ? guid : "(null)",
                  GUID);
        return NULL;
    }
    motor_inst *in = calloc(1, sizeof *in);
    char *n = malloc(strlen(name) + 1);
    if (!in || !n) {
        free(in), free(n);
        motor_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: out of memory");
        return NULL;
    }
    strcpy(n, name);
    in->name = n;
    in->logger = cb->logger;
    in->env = cb->componentEnvironment;
    in->logging = logging != 0;
    defaults(in);
    return in;
}

EXPORT void fmi2FreeInstance(fmi2Component c)
{
    motor_inst *in = c;
    if (!in) return;
    free(in->name);
    free(in);
}

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    (void)n, (void)cats;
    motor_inst *in = motor_enter(c, ~0u, "fmi2SetDebugLogging");
    if (!in) return fmi2Error;
    in->logging = on != 0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real t0,
                                      fmi2Boolean stop_defined, fmi2Real tstop)
{
    (void)tol_defined, (void)tol;
    motor_inst *in = motor_enter(c, PH(PH_INSTANTIATED), "fmi2SetupExperiment");
    if (!in) return fmi2Error;
    if (!isfinite(t0) || (stop_defined && !(tstop >= t0))) {
        motor_log(in, fmi2Error, "logStatusError",
                  "fmi2SetupExperiment: start %g, stop %g: expected a finite start "
                  "not after the stop",
                  t0, tstop);
        return fmi2Error;
    }
    in->t = t0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    motor_inst *in = motor_enter(c, PH(PH_INSTANTIATED), "fmi2EnterInitializationMode");
    if (!in) return fmi2Error;
    in->phase = PH_INIT;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    motor_inst *in = motor_enter(c, PH(PH_INIT), "fmi2ExitInitializationMode");
    if (!in) return fmi2Error;
    char why[200];
    if (motor_prepare(&in->m, why, sizeof why)) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2ExitInitializationMode: %s", why);
        return fmi2Error;
    }
    in->phase = PH_STEP;
    if (motor_balance(&in->m)) {
        motor_log(in, fmi2Warning, "logStatusWarning",
                  "the load torque %g N.m at %g rad/s needs more than V_max = %g V: "
                  "the motor starts at the limit and slows down",
                  in->m.t_load, in->m.w_ref, in->m.p[MOTOR_P_V_max]);
        return fmi2Warning;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c)
{
    motor_inst *in = motor_enter(c, PH(PH_STEP), "fmi2Terminate");
    if (!in) return fmi2Error;
    in->phase = PH_TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2Reset");
    if (!in) return fmi2Error;
    defaults(in);
    return fmi2OK;
}

/* The outputs: during initialization those of the balanced start the inputs ask for. */
static double output(const motor_inst *in, fmi2ValueReference vr)
{
    motor m = in->m;
    if (in->phase <= PH_INIT) motor_balance(&m);
    if (vr == VR_Omega) return m.x[1];
    if (vr == VR_current) return m.x[0];
    if (vr == VR_voltage) return motor_voltage(&m);
    return m.x[2];
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    motor_inst *in = motor_enter(c, PH(PH_INIT) | PH(PH_STEP) | PH(PH_TERMINATED) | PH(PH_INSTANTIATED), "fmi2GetReal");
    if (!in) return fmi2Error;
    if (n && (!vr || !v)) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        fmi2ValueReference r = vr[k];
        if (r == VR_Omega_ref)
            v[k] = in->m.w_ref;
        else if (r == VR_T_load)
            v[k] = in->m.t_load;
        else if (r == VR_Omega || r == VR_current || r == VR_voltage || r == VR_e_int)
            v[k] = output(in, r);
        else if (r >= VR_PARAM0 && r < VR_PARAM0 + MOTOR_P_COUNT)
            v[k] = in->m.p[r - VR_PARAM0];
        else {
            motor_log(in, fmi2Error, "logStatusError", "fmi2GetReal: value reference %u is not a Real of DCMotorPI", r);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{
    motor_inst *in = motor_enter(c, ~0u & ~PH(PH_ERROR), "fmi2GetInteger");
    if (!in) return fmi2Error;
    if (n && (!vr || !v)) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == VR_limiter)
            v[k] = in->m.mode;
        else if (vr[k] == VR_switches)
            v[k] = in->m.switches > 2147483647L ? 2147483647 : (int)in->m.switches;
        else {
            motor_log(in, fmi2Error, "logStatusError",
                      "fmi2GetInteger: value reference %u is not an Integer of DCMotorPI", vr[k]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    motor_inst *in = motor_enter(c, PH(PH_INSTANTIATED) | PH(PH_INIT) | PH(PH_STEP), "fmi2SetReal");
    if (!in) return fmi2Error;
    if (n && (!vr || !v)) return fmi2Error;
    /* Every value is checked before any is stored: a refused call changes nothing. */
    for (size_t k = 0; k < n; k++) {
        fmi2ValueReference r = vr[k];
        if (r == VR_Omega_ref || r == VR_T_load) {
            if (!isfinite(v[k]) || fabs(v[k]) > 1e6) {
                motor_log(in, fmi2Error, "logStatusError", "fmi2SetReal: %s = %g: expected a finite value within +-1e6",
                          r == VR_Omega_ref ? "Omega_ref" : "T_load", v[k]);
                return fmi2Error;
            }
        } else if (r >= VR_PARAM0 && r < VR_PARAM0 + MOTOR_P_COUNT) {
            const char *name = motor_param_names[r - VR_PARAM0];
            if (in->phase == PH_STEP) {
                motor_log(in, fmi2Error, "logStatusError",
                          "fmi2SetReal: %s is a fixed parameter: set it before "
                          "fmi2ExitInitializationMode",
                          name);
                return fmi2Error;
            }
            const char *range = motor_param_check((motor_param_id)(r - VR_PARAM0), v[k]);
            if (range) {
                motor_log(in, fmi2Error, "logStatusError", "fmi2SetReal: %s = %g: expected %s", name, v[k], range);
                return fmi2Error;
            }
        } else {
            motor_log(in, fmi2Error, "logStatusError",
                      "fmi2SetReal: value reference %u is not a settable Real of "
                      "DCMotorPI (inputs 0-1, parameters %d-%d)",
                      r, VR_PARAM0, VR_PARAM0 + MOTOR_P_COUNT - 1);
            return fmi2Error;
        }
    }
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == VR_Omega_ref)
            in->m.w_ref = v[k];
        else if (vr[k] == VR_T_load)
            in->m.t_load = v[k];
        else
            in->m.p[vr[k] - VR_PARAM0] = v[k];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior)
{
    (void)no_set_prior;
    motor_inst *in = motor_enter(c, PH(PH_STEP), "fmi2DoStep");
    if (!in) return fmi2Error;
    /* A master that sums its steps drifts from the instant kept here by rounding only. */
    double tol = 1e-9 * fmax(1.0, fabs(in->t));
    if (!(h > 0) || !isfinite(h) || !(fabs(t - in->t) <= tol)) {
        motor_log(in, fmi2Error, "logStatusError",
                  "fmi2DoStep(t=%.17g, h=%.17g): expected h > 0 and t = %.17g, the end "
                  "of the last step",
                  t, h, in->t);
        return fmi2Error;
    }
    long sw = motor_step(&in->m, h);
    in->t = t + h;
    if (sw)
        motor_log(in, fmi2OK, "logEvents", "t = %.9g s: %ld limiter switch%s, now %s", in->t, sw, sw > 1 ? "es" : "",
                  in->m.mode ? (in->m.mode > 0 ? "at +V_max" : "at -V_max") : "unsaturated");
    for (int i = 0; i < 3; i++)
        if (!isfinite(in->m.x[i])) {
            motor_log(in, fmi2Error, "logStatusError", "fmi2DoStep: the state is no longer finite at t = %g s", in->t);
            in->phase = PH_ERROR;
            return fmi2Error;
        }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2GetRealStatus");
    if (!in || !v) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = in->t;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2GetStatus");
    if (!in || !v) return fmi2Error;
    if (s != fmi2DoStepStatus) return fmi2Discard;
    *v = fmi2OK;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v)
{
    (void)s, (void)v;
    return motor_enter(c, ~0u, "fmi2GetIntegerStatus") ? fmi2Discard : fmi2Error;
}

EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2GetBooleanStatus");
    if (!in || !v) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *v = fmi2False;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v)
{
    (void)s, (void)v;
    return motor_enter(c, ~0u, "fmi2GetStringStatus") ? fmi2Discard : fmi2Error;
}
