/* SPDX-License-Identifier: BSD-2-Clause */
/* plan.h: an experiment resolved against one FMU: times of the communication grid, values to set
 * (converted to the variables' units and checked against their ranges), input signals, and the
 * output columns. Built from a scene (which the command-line options have amended). */
#ifndef DRUMSIM_PLAN_H
#define DRUMSIM_PLAN_H

#include "model_description.h"
#include "scene.h"
#include "input_signal.h"

#include <stddef.h>

typedef struct {
    const md_variable *v;
    double num;      /* Real, Integer, Boolean (0/1), Enumeration */
    const char *str; /* String: points into the scene */
} ds_setting;

typedef struct {
    const md_variable *v;
    ds_signal sig;
    char *origin;
} ds_input;

typedef struct {
    double t0, tstop, h;
    long nfull;     /* full steps of h */
    int partial;    /* one last shorter step to tstop */
    long out_every; /* record every out_every steps, and the last */
    int fixed_step; /* the FMU cannot vary its step: pass h itself, not t_{n+1} - t_n */
    int tol_defined;
    double tol;
    int stop_defined; /* fmi2SetupExperiment's stopTimeDefined */
    /* Refinement: while refine_var is nonzero at a communication point, the step to the next
     * one is split in refine_k fine steps ending at t0 + (n*refine_k + k)*h/refine_k, each
     * recorded. 0: off. With FMU states, a coarse step at the end of which refine_var became
     * nonzero is undone and taken again in fine steps, so that the onset is refined too. */
    long refine_k;
    double refine_h;
    const md_variable *refine_var;
    int refine_rollback;
    ds_setting *sets;
    size_t nsets;
    ds_input *inputs;
    size_t ninputs;
    const md_variable **outs;
    size_t nouts;
} ds_plan;

int ds_plan_build(const model_description *md, const ds_scene *sc, ds_plan *p, char *err);
void ds_plan_free(ds_plan *p);

long ds_plan_steps(const ds_plan *p);
/* The n-th communication point: t0 + n*h, and tstop after the partial step. */
double ds_plan_time(const ds_plan *p, long n);
/* The k-th fine point of coarse step n (k = 0 and k = refine_k are the coarse points). */
double ds_plan_fine_time(const ds_plan *p, long n, long k);
/* Whether step n's end is recorded. */
int ds_plan_records(const ds_plan *p, long n);

/* Resolves one NAME=VALUE (text) to a checked setting. */
int ds_resolve_setting(const model_description *md, const char *name, const char *value, const char *origin,
                       ds_setting *out, char *err);

#endif
