/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2_motor_unsupported.c: the functions every FMI 2.0 binary exports that DCMotorPI has
 * nothing for: Model Exchange, derivatives, cancelling a step, and the types it has no
 * variables of. Each refuses with a logged reason. */
#include "fmi2_motor.h"

#define EXPORT __attribute__((visibility("default")))

static fmi2Status refuse(fmi2Component c, const char *fn, const char *why)
{
    motor_inst *in = motor_enter(c, ~0u, fn);
    if (in) motor_log(in, fmi2Error, "logStatusError", "%s: not supported: %s", fn, why);
    return fmi2Error;
}

/* Types with no variables: an empty request succeeds, any value reference is unknown. */
#define NO_VARS(fn, n) ((n) == 0 ? fmi2OK : refuse(c, fn, "DCMotorPI has no variable of this type"))

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
{
    (void)vr, (void)v;
    return NO_VARS("fmi2GetBoolean", n);
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[])
{
    (void)vr, (void)v;
    return NO_VARS("fmi2GetString", n);
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{
    (void)vr, (void)v;
    return n == 0 ? fmi2OK : refuse(c, "fmi2SetInteger", "DCMotorPI's Integers are outputs of the model (locals)");
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
{
    (void)vr, (void)v;
    return NO_VARS("fmi2SetBoolean", n);
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[])
{
    (void)vr, (void)v;
    return NO_VARS("fmi2SetString", n);
}

#define ME "Co-Simulation only"

EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference k[], size_t nk, const fmi2Real dk[],
                                               fmi2Real du[])
{
    (void)u, (void)nu, (void)k, (void)nk, (void)dk, (void)du;
    return refuse(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[])
{
    (void)vr, (void)n, (void)o, (void)v;
    return refuse(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[])
{
    (void)vr, (void)n, (void)o, (void)v;
    return refuse(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return refuse(c, "fmi2CancelStep", "steps are synchronous"); }
EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { return refuse(c, "fmi2EnterEventMode", ME); }
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e)
{
    (void)e;
    return refuse(c, "fmi2NewDiscreteStates", ME);
}
EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { return refuse(c, "fmi2EnterContinuousTimeMode", ME); }
EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean a, fmi2Boolean *b, fmi2Boolean *d)
{
    (void)a, (void)b, (void)d;
    return refuse(c, "fmi2CompletedIntegratorStep", ME);
}
EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t)
{
    (void)t;
    return refuse(c, "fmi2SetTime", ME);
}
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n)
{
    (void)x, (void)n;
    return refuse(c, "fmi2SetContinuousStates", ME);
}
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real d[], size_t n)
{
    (void)d, (void)n;
    return refuse(c, "fmi2GetDerivatives", ME);
}
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real e[], size_t n)
{
    (void)e, (void)n;
    return refuse(c, "fmi2GetEventIndicators", ME);
}
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n)
{
    (void)x, (void)n;
    return refuse(c, "fmi2GetContinuousStates", ME);
}
EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n)
{
    (void)x, (void)n;
    return refuse(c, "fmi2GetNominalsOfContinuousStates", ME);
}
