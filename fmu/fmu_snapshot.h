/* SPDX-License-Identifier: BSD-2-Clause */
/* An fmi2FMUstate: a self-contained copy of everything that makes up the instance's
 * simulation state, so it stays valid whatever the instance does afterwards. */
#ifndef DRUMFMU_FMU_SNAPSHOT_H
#define DRUMFMU_FMU_SNAPSHOT_H

#include "fmu_instance.h"

#include <stddef.h>
#include <stdint.h>

#define FMU_SNAPSHOT_MAGIC 0x53724d46u

/* Each snapshot is on the list of the instance that made it (fmi2GetFMUstate or
 * fmi2DeSerializeFMUstate), so that fmi2FreeInstance frees the ones the host did not
 * (FMI 2.0, 2.1.5: it frees all memory the interface's functions allocated). */
typedef struct fmu_snapshot {
    uint32_t magic;
    fmu *owner;
    struct fmu_snapshot *prev, *next;
    fmu_state state;
    double p[DRUM_P_COUNT];
    double in[FMU_IN_COUNT];
    double t_start, t_stop, time;
    int stop_defined;
    unsigned char *model; /* drum_state_save bytes; NULL when the instance had no model */
    size_t model_len;
} fmu_snapshot;

fmu_snapshot *fmu_snapshot_new(fmu *owner);
void fmu_snapshot_free(fmu_snapshot *snap);
/* Frees every snapshot s made that the host has not freed. */
void fmu_snapshot_free_all(fmu *s);
/* NULL, after logging, when st is not a live snapshot. */
fmu_snapshot *fmu_snapshot_check(fmu *s, fmi2FMUstate st, const char *function);

/* A snapshot of s as it is now (fmi2GetFMUstate); NULL, after logging why, when it cannot be
 * made. */
fmu_snapshot *fmu_snapshot_take(fmu *s);
/* Puts s into the state snap holds (fmi2SetFMUstate). Past fmi2Warning, s is in state error. */
fmi2Status fmu_snapshot_restore(fmu *s, const fmu_snapshot *snap);

#endif
