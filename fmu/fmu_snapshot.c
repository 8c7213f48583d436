/* SPDX-License-Identifier: BSD-2-Clause */
/* FMU states in memory: made from the instance, kept on its list, put back into it. */
#include "fmu_snapshot.h"

#include "fmu_log.h"
#include "fmu_model.h"

#include <stdlib.h>
#include <string.h>

fmu_snapshot *fmu_snapshot_new(fmu *owner)
{
    fmu_snapshot *snap = calloc(1, sizeof *snap);
    if (!snap) return NULL;
    snap->magic = FMU_SNAPSHOT_MAGIC;
    snap->owner = owner;
    snap->next = owner->snapshots;
    if (snap->next) snap->next->prev = snap;
    owner->snapshots = snap;
    return snap;
}

/* A snapshot may be freed through another instance than its owner; it leaves its owner's
 * list either way. The list is not locked: an instance and the states it made belong to one
 * thread at a time, as the instance itself does. */
void fmu_snapshot_free(fmu_snapshot *snap)
{
    if (!snap) return;
    if (snap->prev)
        snap->prev->next = snap->next;
    else
        snap->owner->snapshots = snap->next;
    if (snap->next) snap->next->prev = snap->prev;
    free(snap->model);
    snap->magic = 0;
    free(snap);
}

void fmu_snapshot_free_all(fmu *s)
{
    while (s->snapshots) fmu_snapshot_free(s->snapshots);
}

fmu_snapshot *fmu_snapshot_check(fmu *s, fmi2FMUstate st, const char *function)
{
    fmu_snapshot *snap = st;
    if (!snap || snap->magic != FMU_SNAPSHOT_MAGIC) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s is not an FMU state of %s", function,
                snap ? "the pointer given" : "NULL", fmu_model_identifier);
        snap = NULL;
    }
    return snap;
}

/* A model made before the last parameter change (initialization mode) is not part of the
 * state: it would be rebuilt anyway, so only a current model is saved. */
static int capture(fmu *s, fmu_snapshot *snap)
{
    int ok = 1;
    snap->state = s->state;
    memcpy(snap->p, s->p, sizeof s->p);
    memcpy(snap->in, s->in, sizeof s->in);
    snap->t_start = s->t_start;
    snap->t_stop = s->t_stop;
    snap->stop_defined = s->stop_defined;
    snap->time = fmu_time(s);
    if (s->m && memcmp(s->m_p, s->p, sizeof s->p) == 0) {
        snap->model_len = drum_state_size(s->m);
        snap->model = malloc(snap->model_len ? snap->model_len : 1);
        if (!snap->model) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2GetFMUstate: out of memory");
            ok = 0;
        } else if (drum_state_save(s->m, snap->model, snap->model_len) != DRUM_OK) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2GetFMUstate: the model could not save its state");
            ok = 0;
        }
    }
    return ok;
}

fmu_snapshot *fmu_snapshot_take(fmu *s)
{
    fmu_snapshot *snap = fmu_snapshot_new(s);
    if (!snap) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2GetFMUstate: out of memory");
    } else if (!capture(s, snap)) {
        fmu_snapshot_free(snap);
        snap = NULL;
    }
    return snap;
}

/* Loads the saved model state into a model built with the saved parameters: the current
 * model when its parameters match, a new one otherwise. */
static int restore_model(fmu *s, const fmu_snapshot *snap)
{
    int ok = 1;
    if (!snap->model) {
        fmu_model_drop(s);
    } else if (!s->m || memcmp(s->m_p, snap->p, sizeof snap->p) != 0) {
        drum *m = drum_create(snap->p, snap->t_start, fmu_drum_logger, s);
        fmu_model_drop(s);
        s->m = m;
        if (m)
            memcpy(s->m_p, snap->p, sizeof snap->p);
        else
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2SetFMUstate: the model could not be created");
        ok = m != NULL;
    }
    if (ok && snap->model && drum_state_load(s->m, snap->model, snap->model_len) != DRUM_OK) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2SetFMUstate: the model refused the saved state");
        fmu_model_drop(s);
        ok = 0;
    }
    return ok;
}

fmi2Status fmu_snapshot_restore(fmu *s, const fmu_snapshot *snap)
{
    fmi2Status status = fmi2Error;
    if (!restore_model(s, snap)) {
        s->state = FMU_ERROR; /* the model is gone: only reset or another state can help */
    } else {
        s->state = snap->state;
        memcpy(s->p, snap->p, sizeof s->p);
        memcpy(s->in, snap->in, sizeof s->in);
        s->t_start = snap->t_start;
        s->t_stop = snap->t_stop;
        s->stop_defined = snap->stop_defined;
        status = fmu_model_apply_inputs(s);
        if (status <= fmi2Warning && s->m && drum_time(s->m) != snap->time) {
            char a[FMU_NUM_LEN], b[FMU_NUM_LEN];
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                    "fmi2SetFMUstate: the model restored time %s, the state holds %s", fmu_num(a, drum_time(s->m)),
                    fmu_num(b, snap->time));
            status = fmi2Error;
        }
        if (status > fmi2Warning) s->state = FMU_ERROR;
    }
    return status;
}
