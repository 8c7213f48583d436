/* SPDX-License-Identifier: BSD-2-Clause */
/* system_plan.h: an experiment on an SSP system. The system is presented to plan.h as one
 * model: its inputs are the system's input connectors, its outputs every component connector
 * ("motor.Omega") and every system output, so the grid, the input signals (scene [input],
 * --input-file, --set on a system input) and the output columns are resolved exactly as `run`
 * resolves them. Settings named INSTANCE.NAME go to that component instead, after the values
 * the SSD binds. */
#ifndef DRUMSIM_SYSTEM_PLAN_H
#define DRUMSIM_SYSTEM_PLAN_H

#include "plan.h"
#include "system.h"

typedef struct {
    int comp;
    ds_setting set;
    char *origin;
} ds_comp_setting;

typedef struct {
    model_description md; /* the system as one model (variables only; nothing here is owned but names) */
    ds_port *ports;       /* per md variable */
    ds_plan plan;
    ds_comp_setting *sets; /* the SSD's bindings, then the scene's and --set's, in that order */
    size_t nsets;
    ds_port *cols; /* per plan output column */
} ds_sys_plan;

int ds_sys_plan_build(const ds_system *s, const ds_scene *sc, ds_sys_plan *sp, char *err);
void ds_sys_plan_free(ds_sys_plan *sp);

#endif
