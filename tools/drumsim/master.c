/* SPDX-License-Identifier: BSD-2-Clause */
/* master.c: see master.h. */
#include "master.h"

#include "progress.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

volatile sig_atomic_t ds_interrupted;
volatile sig_atomic_t ds_stepping;

void ds_sim_table(const ds_plan *p, ds_table *out)
{
    const char **names = ds_malloc((p->nouts + 1) * sizeof *names);
    names[0] = "time";
    for (size_t i = 0; i < p->nouts; i++) names[i + 1] = p->outs[i]->name;
    ds_table_init(out, p->nouts + 1, names);
    free(names);
}

static int set_one(ds_sim *s, const md_variable *v, double num, const char *str, const char *what, char *err)
{
    fmi2ValueReference vr = v->vr;
    fmi2Status st;
    int iv;
    switch (v->type) {
    case MD_REAL: st = ds_set_real(s->in, &vr, 1, &num); break;
    case MD_INTEGER:
    case MD_ENUMERATION:
        /* The plan checked the range; a cast of a value beyond it would be undefined. */
        if (!(num >= INT_MIN && num <= INT_MAX))
            return ds_fail(err, "%s '%s' = %.17g is outside the 32-bit range: expected %d <= %s <= %d", what, v->name,
                           num, INT_MIN, v->name, INT_MAX);
        iv = (int)num;
        st = ds_set_integer(s->in, &vr, 1, &iv);
        break;
    case MD_BOOLEAN:
        iv = num != 0;
        st = ds_set_boolean(s->in, &vr, 1, &iv);
        break;
    default: st = ds_set_string(s->in, &vr, 1, &str); break;
    }
    if (st > fmi2Warning) {
        char call[300];
        snprintf(call, sizeof call, "setting %s '%s' (vr %u)", what, v->name, vr);
        return ds_inst_fail(s->in, err, call, st);
    }
    return 0;
}

static int set_inputs(ds_sim *s, double t, char *err)
{
    for (size_t i = 0; i < s->p->ninputs; i++) {
        const ds_input *in = &s->p->inputs[i];
        double v = ds_signal_eval(&in->sig, t);
        if (set_one(s, in->v, v, NULL, "input", err)) return -1;
    }
    return 0;
}

static int read_value(ds_sim *s, const md_variable *v, double t, double *out, char *err)
{
    fmi2ValueReference vr = v->vr;
    fmi2Status st;
    int iv = 0;
    double dv = 0;
    if (v->type == MD_REAL)
        st = ds_get_real(s->in, &vr, 1, &dv);
    else if (v->type == MD_BOOLEAN)
        st = ds_get_boolean(s->in, &vr, 1, &iv), dv = iv;
    else
        st = ds_get_integer(s->in, &vr, 1, &iv), dv = iv;
    if (st > fmi2Warning) {
        char call[300];
        snprintf(call, sizeof call, "reading '%s' (vr %u) at t=%.17g", v->name, vr, t);
        return ds_inst_fail(s->in, err, call, st);
    }
    *out = dv;
    return 0;
}

static int record(ds_sim *s, double t, char *err)
{
    const ds_plan *p = s->p;
    double *row = ds_table_add_row(s->out);
    row[0] = t;
    for (size_t i = 0; i < p->nouts; i++)
        if (read_value(s, p->outs[i], t, &row[i + 1], err)) return -1;
    return 0;
}

int ds_sim_init(ds_sim *s, char *err)
{
    const ds_plan *p = s->p;
    s->n = 0;
    for (size_t i = 0; i < p->nsets; i++)
        if (set_one(s, p->sets[i].v, p->sets[i].num, p->sets[i].str, "parameter", err)) return -1;
    if (set_inputs(s, p->t0, err)) return -1;
    fmi2Status st = ds_setup(s->in, p->tol_defined, p->tol, p->t0, p->stop_defined, p->tstop);
    if (st > fmi2Warning) return ds_inst_fail(s->in, err, "fmi2SetupExperiment", st);
    if ((st = ds_enter_init(s->in)) > fmi2Warning) return ds_inst_fail(s->in, err, "fmi2EnterInitializationMode", st);
    if ((st = ds_exit_init(s->in)) > fmi2Warning) return ds_inst_fail(s->in, err, "fmi2ExitInitializationMode", st);
    return record(s, p->t0, err);
}

int ds_sim_start(ds_sim *s, ds_fmu *f, const ds_plan *p, const char *name, int log_calls, int logging_on, ds_table *out,
                 char *err)
{
    memset(s, 0, sizeof *s);
    s->f = f;
    s->p = p;
    s->out = out;
    s->in = ds_inst_new(f, name, log_calls, logging_on, err);
    if (!s->in) return -1;
    return ds_sim_init(s, err);
}

static int do_step(ds_sim *s, double t, double h, char *err)
{
    if (set_inputs(s, t, err)) return -1;
    fmi2Status st = ds_do_step(s->in, t, h);
    if (st == fmi2Discard || st == fmi2Error) {
        double last = NAN;
        char when[100] = "unknown";
        if (ds_last_successful_time(s->in, &last) == fmi2OK) snprintf(when, sizeof when, "%.17g s", last);
        char call[300];
        snprintf(call, sizeof call, "fmi2DoStep(t=%.17g s, h=%.17g s); last successful time %s;", t, h, when);
        return ds_inst_fail(s->in, err, call, st);
    }
    if (st == fmi2Pending)
        return ds_fail(err, "fmi2DoStep(t=%.17g s) returned fmi2Pending: drumsim runs steps synchronously only", t);
    if (st > fmi2Warning) {
        char call[200];
        snprintf(call, sizeof call, "fmi2DoStep(t=%.17g s, h=%.17g s)", t, h);
        return ds_inst_fail(s->in, err, call, st);
    }
    return 0;
}

/* Whether the refinement variable asks for fine steps now. */
static int wants_fine(ds_sim *s, double t, int *fine, char *err)
{
    double v;
    if (read_value(s, s->p->refine_var, t, &v, err)) return -1;
    *fine = v != 0;
    return 0;
}

int ds_sim_step(ds_sim *s, char *err)
{
    const ds_plan *p = s->p;
    double t = ds_plan_time(p, s->n), t1 = ds_plan_time(p, s->n + 1);
    /* The step is the distance between the two points, so that t + h lands exactly on the next
     * point (Sterbenz: the difference of nearby doubles is exact) and the FMU's clock never drifts
     * from ours. An FMU that cannot vary its step gets h itself, to the bit. */
    double h = (p->fixed_step && s->n + 1 <= p->nfull) ? p->h : t1 - t;
    int fine = 0;
    if (p->refine_k > 1) {
        if (wants_fine(s, t, &fine, err)) return -1;
        if (!fine && p->refine_rollback) {
            fmi2Status st = ds_get_state(s->in, &s->refine_state);
            if (st > fmi2Warning) {
                char call[200];
                snprintf(call, sizeof call, "fmi2GetFMUstate at t=%.17g s, to refine the step after it", t);
                return ds_inst_fail(s->in, err, call, st);
            }
        }
    }
    if (!fine) {
        if (do_step(s, t, h, err)) return -1;
        /* The step in which the flow began is taken again, finely, from the saved point. */
        if (p->refine_k > 1 && p->refine_rollback) {
            if (wants_fine(s, t1, &fine, err)) return -1;
            if (fine) {
                fmi2Status st = ds_set_state(s->in, s->refine_state);
                if (st > fmi2Warning) {
                    char call[200];
                    snprintf(call, sizeof call, "fmi2SetFMUstate back to t=%.17g s, to refine the step after it", t);
                    return ds_inst_fail(s->in, err, call, st);
                }
            }
        }
    }
    if (fine) {
        for (long k = 0; k < p->refine_k; k++) {
            double a = ds_plan_fine_time(p, s->n, k), b = ds_plan_fine_time(p, s->n, k + 1);
            if (!(b > a)) continue; /* past a stop time off the grid */
            if (do_step(s, a, b - a, err)) return -1;
            if (b < t1 && record(s, b, err)) return -1;
        }
        s->n++;
        return record(s, t1, err);
    }
    s->n++;
    if (ds_plan_records(p, s->n)) return record(s, t1, err);
    return 0;
}

int ds_sim_run(ds_sim *s, long until, char *err)
{
    long total = ds_plan_steps(s->p);
    if (until < 0 || until > total) until = total;
    ds_progress bar;
    ds_progress_begin(&bar, s->progress);
    int rc = 0;
    ds_stepping = 1;
    while (s->n < until) {
        if (ds_interrupted) {
            rc = ds_fail(err, "interrupted at t=%.17g s", ds_plan_time(s->p, s->n));
            break;
        }
        if ((rc = ds_sim_step(s, err))) break;
        ds_progress_update(&bar, (double)s->n / (double)total, ds_plan_time(s->p, s->n), s->p->tstop);
    }
    ds_stepping = 0;
    ds_progress_end(&bar);
    return rc;
}

int ds_sim_end(ds_sim *s, char *err)
{
    int rc = 0;
    if (s->in && s->refine_state && !s->in->broken) ds_free_state(s->in, &s->refine_state);
    if (s->in && !s->in->broken) {
        fmi2Status st = ds_terminate(s->in);
        if (st > fmi2Warning) rc = ds_inst_fail(s->in, err, "fmi2Terminate", st);
    }
    ds_inst_free(s->in);
    s->in = NULL;
    return rc;
}

void ds_sim_free(ds_sim *s)
{
    if (s->in) {
        if (s->refine_state && !s->in->broken) ds_free_state(s->in, &s->refine_state);
        if (!s->in->broken) ds_terminate(s->in);
        ds_inst_free(s->in);
    }
    s->in = NULL;
}
