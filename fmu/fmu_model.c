/* SPDX-License-Identifier: BSD-2-Clause */
/* The instance's hold on the drum model: created lazily from the parameters the host set,
 * re-created when they change during initialization mode, handed the inputs. */
#include "fmu_model.h"

#include "fmu_instance.h"
#include "fmu_log.h"

#include <string.h>

void fmu_model_drop(fmu *s)
{
    drum_free(s->m);
    s->m = NULL;
}

double fmu_time(const fmu *s) { return s->m ? drum_time(s->m) : s->t_start; }

/* fmi2SetReal let only finite values through (drum_omega_check), so the model takes Omega:
 * DRUM_WARNING says it left the closure's validity, and the model logged why. */
fmi2Status fmu_model_apply_inputs(fmu *s)
{
    const drum_status st = s->m ? drum_set_omega(s->m, s->in[FMU_IN_Omega]) : DRUM_OK;
    return st == DRUM_OK ? fmi2OK : (st == DRUM_WARNING ? fmi2Warning : fmi2Error);
}

fmi2Status fmu_model_ready(fmu *s)
{
    fmi2Status status = fmi2OK;
    if (!s->m || memcmp(s->m_p, s->p, sizeof s->p) != 0) {
        drum *m = drum_create(s->p, s->t_start, fmu_drum_logger, s);
        if (!m) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "the model could not be created (see above)");
            status = fmi2Error;
        } else {
            fmu_model_drop(s);
            s->m = m;
            memcpy(s->m_p, s->p, sizeof s->p);
            status = fmu_model_apply_inputs(s);
        }
    }
    return status;
}
