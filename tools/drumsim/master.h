/* SPDX-License-Identifier: BSD-2-Clause */
/* master.h: the co-simulation master. The calls follow what real masters do: instantiate, set
 * parameters and inputs, fmi2SetupExperiment, enter and exit initialization, then at each
 * communication point t_n = t0 + n*h set the inputs at t_n and call fmi2DoStep(t_n, t_{n+1} - t_n)
 * (h itself for FMUs that cannot vary their step); terminate and free at the end. */
#ifndef DRUMSIM_MASTER_H
#define DRUMSIM_MASTER_H

#include "csv.h"
#include "slave.h"
#include "plan.h"

#include <signal.h>

typedef struct {
    ds_fmu *f;
    const ds_plan *p;
    ds_inst *in;
    long n;                    /* steps done */
    ds_table *out;             /* recorded rows: time, then one column per plan output */
    int progress;              /* draw a progress bar when slow and stderr is a terminal */
    fmi2FMUstate refine_state; /* the last coarse point at rest, to take its step again finely */
} ds_sim;

/* Set by SIGINT/SIGTERM handlers; the loop stops cleanly when it is set. */
extern volatile sig_atomic_t ds_interrupted;
/* 1 while ds_sim_run steps: only then does a termination signal just set ds_interrupted (the loop
 * checks it and the run ends cleanly); anywhere else nothing would look at the flag. */
extern volatile sig_atomic_t ds_stepping;

/* An empty results table with the plan's columns. */
void ds_sim_table(const ds_plan *p, ds_table *out);

/* Instantiates (log_calls and logging_on as for ds_inst_new) and initializes. */
int ds_sim_start(ds_sim *s, ds_fmu *f, const ds_plan *p, const char *name, int log_calls, int logging_on, ds_table *out,
                 char *err);
/* Sets parameters and inputs, fmi2SetupExperiment, initialization, records t0. Used after
 * fmi2Instantiate and after fmi2Reset. */
int ds_sim_init(ds_sim *s, char *err);
/* One communication step; records its end when on the output grid. */
int ds_sim_step(ds_sim *s, char *err);
/* Steps until the stop time (or until step `until`, when until >= 0). */
int ds_sim_run(ds_sim *s, long until, char *err);
/* fmi2Terminate (when the instance is still usable) and fmi2FreeInstance. */
int ds_sim_end(ds_sim *s, char *err);
void ds_sim_free(ds_sim *s);

#endif
