/* SPDX-License-Identifier: BSD-2-Clause */
/* system_master.c: see system_master.h. */
#include "system_master.h"

#include "master.h"
#include "progress.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail_in(ds_sysim *m, int comp, char *err, const char *call, fmi2Status st)
{
    char e2[DS_ERRLEN];
    ds_inst_fail(m->in[comp], e2, call, st);
    return ds_fail(err, "component '%s': %s", m->sys->comps[comp].sc->name, e2);
}

static int set_var(ds_sysim *m, int comp, const md_variable *v, double num, const char *str, char *err)
{
    ds_inst *in = m->in[comp];
    fmi2ValueReference vr = v->vr;
    fmi2Status st;
    int iv;
    switch (v->type) {
    case MD_REAL: st = ds_set_real(in, &vr, 1, &num); break;
    case MD_INTEGER:
    case MD_ENUMERATION:
        if (!(num >= INT_MIN && num <= INT_MAX))
            return ds_fail(err, "component '%s': '%s' = %.17g is outside the 32-bit range",
                           m->sys->comps[comp].sc->name, v->name, num);
        iv = (int)num;
        st = ds_set_integer(in, &vr, 1, &iv);
        break;
    case MD_BOOLEAN:
        iv = num != 0;
        st = ds_set_boolean(in, &vr, 1, &iv);
        break;
    default: st = ds_set_string(in, &vr, 1, &str); break;
    }
    if (st > fmi2Warning) {
        char call[300];
        snprintf(call, sizeof call, "setting '%s' (vr %u) to %.17g", v->name, vr, num);
        return fail_in(m, comp, err, call, st);
    }
    return 0;
}

static int get_var(ds_sysim *m, int comp, const md_variable *v, double *out, char *err)
{
    ds_inst *in = m->in[comp];
    fmi2ValueReference vr = v->vr;
    fmi2Status st;
    int iv = 0;
    double dv = 0;
    if (v->type == MD_REAL)
        st = ds_get_real(in, &vr, 1, &dv);
    else if (v->type == MD_BOOLEAN)
        st = ds_get_boolean(in, &vr, 1, &iv), dv = iv;
    else
        st = ds_get_integer(in, &vr, 1, &iv), dv = iv;
    if (st > fmi2Warning) {
        char call[300];
        snprintf(call, sizeof call, "reading '%s' (vr %u)", v->name, vr);
        return fail_in(m, comp, err, call, st);
    }
    *out = dv;
    return 0;
}

static double *slot(ds_sysim *m, ds_port p) { return p.comp < 0 ? &m->sysval[p.conn] : &m->val[p.comp][p.conn]; }

/* The system inputs at t: a signal, a --set constant, or the value the connected variable
 * starts with. */
static void system_inputs(ds_sysim *m, double t)
{
    const ds_sys_plan *sp = m->sp;
    for (size_t j = 0; j < m->sys->ssd.nconns; j++)
        if (m->sys->ssd.conns[j].kind == SSD_INPUT) m->sysval[j] = m->sys->sys_vars[j]->start_num;
    for (size_t i = 0; i < sp->plan.nsets; i++) {
        ds_port p = sp->ports[sp->plan.sets[i].v - sp->md.vars];
        *slot(m, p) = sp->plan.sets[i].num;
    }
    for (size_t i = 0; i < sp->plan.ninputs; i++) {
        ds_port p = sp->ports[sp->plan.inputs[i].v - sp->md.vars];
        *slot(m, p) = ds_signal_eval(&sp->plan.inputs[i].sig, t);
    }
}

/* Passes each connection's source value on to its end (values only; nothing is set in an FMU). */
static void propagate(ds_sysim *m, int into)
{
    for (size_t i = 0; i < m->sys->nlinks; i++) {
        const ds_sys_link *l = &m->sys->links[i];
        if (into < -1 || l->to.comp == into) *slot(m, l->to) = *slot(m, l->from);
    }
}

static int is_driven(const ds_system *s, ds_port p)
{
    for (size_t i = 0; i < s->nlinks; i++)
        if (s->links[i].to.comp == p.comp && s->links[i].to.conn == p.conn) return 1;
    return 0;
}

static int set_inputs(ds_sysim *m, int comp, char *err)
{
    const ds_sys_comp *c = &m->sys->comps[comp];
    for (size_t j = 0; j < c->sc->nconns; j++) {
        ds_port p = {comp, j};
        ssd_kind k = c->sc->conns[j].kind;
        if ((k == SSD_INPUT || k == SSD_PARAMETER) && is_driven(m->sys, p) &&
            set_var(m, comp, c->vars[j], m->val[comp][j], NULL, err))
            return -1;
    }
    return 0;
}

static int get_outputs(ds_sysim *m, int comp, char *err)
{
    const ds_sys_comp *c = &m->sys->comps[comp];
    for (size_t j = 0; j < c->sc->nconns; j++) {
        ssd_kind k = c->sc->conns[j].kind;
        if ((k == SSD_OUTPUT || k == SSD_CALCULATED_PARAMETER) && get_var(m, comp, c->vars[j], &m->val[comp][j], err))
            return -1;
    }
    return 0;
}

static void record(ds_sysim *m, double t)
{
    propagate(m, -2);
    double *row = ds_table_add_row(m->out);
    row[0] = t;
    for (size_t i = 0; i < m->sp->plan.nouts; i++) row[i + 1] = *slot(m, m->sp->cols[i]);
}

static int initialize(ds_sysim *m, char *err)
{
    ds_system *s = m->sys;
    const ds_plan *p = &m->sp->plan;
    for (size_t i = 0; i < m->sp->nsets; i++) {
        const ds_comp_setting *c = &m->sp->sets[i];
        if (set_var(m, c->comp, c->set.v, c->set.num, c->set.str, err)) return -1;
    }
    fmi2Status st;
    for (size_t i = 0; i < s->ncomps; i++)
        if ((st = ds_setup(m->in[i], p->tol_defined, p->tol, p->t0, p->stop_defined, p->tstop)) > fmi2Warning)
            return fail_in(m, (int)i, err, "fmi2SetupExperiment", st);
    for (size_t i = 0; i < s->ncomps; i++)
        if ((st = ds_enter_init(m->in[i])) > fmi2Warning)
            return fail_in(m, (int)i, err, "fmi2EnterInitializationMode", st);
    system_inputs(m, p->t0);
    for (size_t k = 0; k < s->ninit; k++) {
        ds_port q = s->init_order[k];
        if (q.comp < 0) continue; /* system inputs hold their values; system outputs receive theirs */
        ssd_kind kind = ds_port_connector(s, q)->kind;
        if (kind == SSD_INPUT || kind == SSD_PARAMETER) {
            /* Its source was visited before it (dependency order). */
            for (size_t i = 0; i < s->nlinks; i++)
                if (s->links[i].to.comp == q.comp && s->links[i].to.conn == q.conn) {
                    *slot(m, q) = *slot(m, s->links[i].from);
                    if (set_var(m, q.comp, s->comps[q.comp].vars[q.conn], *slot(m, q), NULL, err)) return -1;
                }
        } else if (get_var(m, q.comp, s->comps[q.comp].vars[q.conn], slot(m, q), err)) {
            return -1;
        }
    }
    for (size_t i = 0; i < s->ncomps; i++)
        if ((st = ds_exit_init(m->in[i])) > fmi2Warning)
            return fail_in(m, (int)i, err, "fmi2ExitInitializationMode", st);
    m->initialized = 1;
    for (size_t i = 0; i < s->ncomps; i++)
        if (get_outputs(m, (int)i, err)) return -1;
    /* An input no connection drives keeps what was set (or its start value): read it once for
     * the CSV. */
    for (size_t i = 0; i < s->ncomps; i++)
        for (size_t j = 0; j < s->comps[i].sc->nconns; j++) {
            ds_port q = {(int)i, j};
            ssd_kind kind = s->comps[i].sc->conns[j].kind;
            if ((kind == SSD_INPUT || kind == SSD_PARAMETER) && !is_driven(s, q) &&
                get_var(m, (int)i, s->comps[i].vars[j], &m->val[i][j], err))
                return -1;
        }
    record(m, p->t0);
    return 0;
}

int ds_sysim_start(ds_sysim *m, ds_system *sys, const ds_sys_plan *sp, ds_order order, int log_calls, int logging_on,
                   ds_table *out, char *err)
{
    memset(m, 0, sizeof *m);
    m->sys = sys, m->sp = sp, m->order = order, m->out = out;
    size_t n = sys->ncomps;
    m->in = ds_calloc(n, sizeof *m->in);
    m->val = ds_calloc(n, sizeof *m->val);
    m->cpu = ds_calloc(n, sizeof *m->cpu);
    m->sysval = ds_calloc(sys->ssd.nconns ? sys->ssd.nconns : 1, sizeof *m->sysval);
    for (size_t i = 0; i < n; i++) {
        m->val[i] = ds_calloc(sys->comps[i].sc->nconns ? sys->comps[i].sc->nconns : 1, sizeof **m->val);
        char e2[DS_ERRLEN];
        m->in[i] = ds_inst_new(&sys->comps[i].f, sys->comps[i].sc->name, log_calls, logging_on, e2);
        if (!m->in[i]) return ds_fail(err, "component '%s': %s", sys->comps[i].sc->name, e2);
    }
    return initialize(m, err);
}

static int step_one(ds_sysim *m, int comp, double t, double h, char *err)
{
    if (set_inputs(m, comp, err)) return -1;
    double t_start = ds_now();
    fmi2Status st = ds_do_step(m->in[comp], t, h);
    m->cpu[comp] += ds_now() - t_start;
    if (st > fmi2Warning) {
        double last = NAN;
        char when[100] = "unknown", call[300];
        if (st != fmi2Fatal && ds_last_successful_time(m->in[comp], &last) == fmi2OK)
            snprintf(when, sizeof when, "%.17g s", last);
        snprintf(call, sizeof call, "fmi2DoStep(t=%.17g s, h=%.17g s); last successful time %s;", t, h, when);
        return fail_in(m, comp, err, call, st);
    }
    return 0;
}

static int step(ds_sysim *m, char *err)
{
    const ds_plan *p = &m->sp->plan;
    double t = ds_plan_time(p, m->n), t1 = ds_plan_time(p, m->n + 1);
    /* As in `run`: the distance between the two points, so each FMU's clock lands on t_{n+1}. */
    double h = (p->fixed_step && m->n + 1 <= p->nfull) ? p->h : t1 - t;
    system_inputs(m, t);
    size_t n = m->sys->ncomps;
    if (m->order == DS_JACOBI) {
        propagate(m, -2);
        for (size_t i = 0; i < n; i++)
            if (step_one(m, (int)i, t, h, err)) return -1;
        for (size_t i = 0; i < n; i++)
            if (get_outputs(m, (int)i, err)) return -1;
    } else {
        for (size_t i = 0; i < n; i++) {
            propagate(m, (int)i);
            if (step_one(m, (int)i, t, h, err) || get_outputs(m, (int)i, err)) return -1;
        }
    }
    m->n++;
    if (ds_plan_records(p, m->n)) {
        system_inputs(m, t1);
        record(m, t1);
    }
    return 0;
}

int ds_sysim_run(ds_sysim *m, char *err)
{
    const ds_plan *p = &m->sp->plan;
    long total = ds_plan_steps(p);
    ds_progress bar;
    ds_progress_begin(&bar, m->progress);
    int rc = 0;
    ds_stepping = 1;
    while (m->n < total) {
        if (ds_interrupted) {
            rc = ds_fail(err, "interrupted at t=%.17g s", ds_plan_time(p, m->n));
            break;
        }
        if ((rc = step(m, err))) break;
        ds_progress_update(&bar, (double)m->n / (double)total, ds_plan_time(p, m->n), p->tstop);
    }
    ds_stepping = 0;
    ds_progress_end(&bar);
    return rc;
}

int ds_sysim_end(ds_sysim *m, char *err)
{
    int rc = 0;
    for (size_t i = 0; m->in && i < m->sys->ncomps; i++) {
        if (m->in[i] && !m->in[i]->broken && m->initialized) {
            fmi2Status st = ds_terminate(m->in[i]);
            if (st > fmi2Warning && !rc) rc = fail_in(m, (int)i, err, "fmi2Terminate", st);
        }
        ds_inst_free(m->in[i]);
        if (m->val) free(m->val[i]);
    }
    free(m->in), free(m->val), free(m->sysval), free(m->cpu);
    m->in = NULL, m->val = NULL, m->sysval = NULL, m->cpu = NULL;
    return rc;
}
