/* SPDX-License-Identifier: BSD-2-Clause */
/* system_master.h: the fixed-step master of an SSP system. Communication points are
 * t_n = t0 + n h (never a running sum). The start follows FMI 2.0: parameters and start values,
 * fmi2SetupExperiment, fmi2EnterInitializationMode for every component, then the ports in
 * dependency order (system.h's init_order, from ModelStructure/InitialUnknowns): a system input
 * takes its value at t0, an input is set from its connection, an output is read and passed on;
 * then fmi2ExitInitializationMode for every component. Each step, in one of two orders:
 *  - Jacobi: every input is set from the outputs at t_n, then every component steps;
 *  - Gauss-Seidel: the components step one after the other in the order of the SSD's
 *    Elements, each with its inputs set from the latest outputs, those of the components
 *    before it already at t_{n+1}.
 * A recorded row holds, at t_n, every output read there and every input as its connection
 * gives it there (its source's value). */
#ifndef DRUMSIM_SYSTEM_MASTER_H
#define DRUMSIM_SYSTEM_MASTER_H

#include "csv.h"
#include "master.h" /* the instance wrappers (ds_inst) */
#include "system_plan.h"

typedef enum { DS_JACOBI, DS_GAUSS_SEIDEL } ds_order;

typedef struct {
    ds_system *sys;
    const ds_sys_plan *sp;
    ds_order order;
    ds_inst **in;   /* per component */
    double **val;   /* per component, per connector */
    double *sysval; /* per system connector */
    long n;
    ds_table *out;
    int progress;
    double *cpu;     /* per component: seconds spent in its fmi2DoStep (wall clock) */
    int initialized; /* every component left initialization mode */
} ds_sysim;

int ds_sysim_start(ds_sysim *m, ds_system *sys, const ds_sys_plan *sp, ds_order order, int log_calls, int logging_on,
                   ds_table *out, char *err);
int ds_sysim_run(ds_sysim *m, char *err);
int ds_sysim_end(ds_sysim *m, char *err);

#endif
