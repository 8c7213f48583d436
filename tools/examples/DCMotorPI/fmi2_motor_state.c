/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2_motor_state.c: saving, restoring and serializing a DCMotorPI instance. The state is
 * the motor (parameters, inputs, i, w, z, limiter mode) and the instant; a serialized state
 * is those bytes behind a tag and their size, and one that does not check out is refused. */
#include "fmi2_motor.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))
static const char TAG[8] = "DCMPI01";

static void save(const motor_inst *in, motor_saved *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->tag, TAG, sizeof TAG);
    s->size = sizeof *s;
    s->m = in->m;
    memset(s->m.cache_h, 0, sizeof s->m.cache_h); /* the cache is rebuilt on demand */
    s->t = in->t;
    s->phase = (int)in->phase;
}

/* Whether saved bytes are a state this FMU made (or could have). */
static const char *check(const motor_saved *s)
{
    if (memcmp(s->tag, TAG, sizeof TAG) || s->size != sizeof *s) return "not a DCMotorPI state of this version";
    if (s->phase != PH_INIT && s->phase != PH_STEP && s->phase != PH_INSTANTIATED) return "an unknown phase";
    for (int id = 0; id < MOTOR_P_COUNT; id++)
        if (motor_param_check((motor_param_id)id, s->m.p[id])) return "a parameter out of range";
    if (s->m.mode < -1 || s->m.mode > 1 || s->m.switches < 0) return "an unknown limiter mode";
    double v[] = {s->m.x[0], s->m.x[1], s->m.x[2], s->m.w_ref, s->m.t_load, s->t};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        if (!isfinite(v[k])) return "a value that is not finite";
    if (!(s->m.probe > 0) || !isfinite(s->m.probe)) return "a bad probe interval";
    return NULL;
}

static void restore(motor_inst *in, const motor_saved *s)
{
    in->m = s->m;
    memset(in->m.cache_h, 0, sizeof in->m.cache_h);
    in->t = s->t;
    in->phase = (motor_phase)s->phase;
}

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *st)
{
    motor_inst *in = motor_enter(c, PH(PH_INIT) | PH(PH_STEP), "fmi2GetFMUstate");
    if (!in || !st) return fmi2Error;
    motor_saved *s = *st ? *st : malloc(sizeof *s);
    if (!s) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2GetFMUstate: out of memory");
        return fmi2Error;
    }
    if (in->phase == PH_INIT) in->m.probe = in->m.probe > 0 ? in->m.probe : 1.0;
    save(in, s);
    *st = s;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate st)
{
    motor_inst *in = motor_enter(c, PH(PH_INIT) | PH(PH_STEP), "fmi2SetFMUstate");
    if (!in || !st) return fmi2Error;
    const char *why = check(st);
    if (why) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2SetFMUstate: refused: %s", why);
        return fmi2Error;
    }
    restore(in, st);
    return fmi2OK;
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *st)
{
    if (!motor_enter(c, ~0u, "fmi2FreeFMUstate") || !st) return fmi2Error;
    free(*st);
    *st = NULL;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate st, size_t *n)
{
    if (!motor_enter(c, ~0u, "fmi2SerializedFMUstateSize") || !st || !n) return fmi2Error;
    *n = sizeof(motor_saved);
    return fmi2OK;
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate st, fmi2Byte buf[], size_t n)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2SerializeFMUstate");
    if (!in || !st || !buf) return fmi2Error;
    if (n < sizeof(motor_saved)) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2SerializeFMUstate: %zu bytes: expected at least %zu", n,
                  sizeof(motor_saved));
        return fmi2Error;
    }
    memcpy(buf, st, sizeof(motor_saved));
    return fmi2OK;
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte buf[], size_t n, fmi2FMUstate *st)
{
    motor_inst *in = motor_enter(c, ~0u, "fmi2DeSerializeFMUstate");
    if (!in || !buf || !st) return fmi2Error;
    motor_saved tmp;
    if (n != sizeof tmp) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2DeSerializeFMUstate: %zu bytes: expected %zu", n, sizeof tmp);
        return fmi2Error;
    }
    memcpy(&tmp, buf, sizeof tmp);
    const char *why = check(&tmp);
    if (why) {
        motor_log(in, fmi2Error, "logStatusError", "fmi2DeSerializeFMUstate: refused: %s", why);
        return fmi2Error;
    }
    motor_saved *s = *st ? *st : malloc(sizeof *s);
    if (!s) return fmi2Error;
    *s = tmp;
    *st = s;
    return fmi2OK;
}
