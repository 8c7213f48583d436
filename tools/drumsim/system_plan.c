/* SPDX-License-Identifier: BSD-2-Clause */
/* system_plan.c: see system_plan.h. */
#include "system_plan.h"

#include "util.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static md_variable *add_var(ds_sys_plan *sp, size_t *cap, const md_variable *like, char *name, md_causality c,
                            ds_port p)
{
    size_t pcap = *cap;
    md_variable *v = DS_PUSH(sp->md.vars, sp->md.nvars, *cap);
    if (*cap != pcap) sp->ports = ds_realloc(sp->ports, *cap * sizeof *sp->ports);
    memset(v, 0, sizeof *v);
    v->name = name;
    v->type = like->type;
    v->a = like->a; /* unit and bounds point into the component's model description */
    v->causality = c;
    v->variability = like->variability;
    v->initial = MD_INITIAL_NONE;
    v->type_index = -1;
    v->vr = (unsigned)(sp->md.nvars - 1);
    sp->ports[sp->md.nvars - 1] = p;
    return v;
}

static void build_md(const ds_system *s, ds_sys_plan *sp)
{
    size_t cap = 0;
    for (size_t j = 0; j < s->ssd.nconns; j++) {
        ds_port p = {-1, j};
        const ssd_connector *k = &s->ssd.conns[j];
        add_var(sp, &cap, s->sys_vars[j], ds_strdup(k->name), k->kind == SSD_INPUT ? MD_INPUT : MD_OUTPUT, p);
    }
    for (size_t i = 0; i < s->ncomps; i++)
        for (size_t j = 0; j < s->comps[i].sc->nconns; j++) {
            ds_port p = {(int)i, j};
            add_var(sp, &cap, s->comps[i].vars[j], ds_strdup(ds_port_name(s, p)), MD_OUTPUT, p);
        }
    model_description *md = &sp->md;
    md->model_name = s->ssd.name;
    md->var_refs = ds_names_index(md->vars, md->nvars, sizeof *md->vars, offsetof(md_variable, name));
    md->de.present = 1;
    md->de.has_start = s->ssd.has_start, md->de.start = s->ssd.start;
    md->de.has_stop = s->ssd.has_stop, md->de.stop = s->ssd.stop;
    /* The step: the smallest of the components' default steps. */
    md->cs.present = 1;
    md->cs.can_handle_variable_step = 1;
    for (size_t i = 0; i < s->ncomps; i++) {
        const model_description *c = &s->comps[i].f.md;
        if (!c->cs.can_handle_variable_step) md->cs.can_handle_variable_step = 0;
        if (c->de.has_step && (!md->de.has_step || c->de.step < md->de.step))
            md->de.has_step = 1, md->de.step = c->de.step;
    }
}

static int find_comp(const ds_system *s, const char *name, size_t n)
{
    for (size_t i = 0; i < s->ncomps; i++)
        if (strlen(s->comps[i].sc->name) == n && strncmp(s->comps[i].sc->name, name, n) == 0) return (int)i;
    return -1;
}

static int driven(const ds_system *s, int comp, const md_variable *v, long *line)
{
    for (size_t i = 0; i < s->nlinks; i++) {
        ds_port to = s->links[i].to;
        if (to.comp == comp && s->comps[comp].vars[to.conn] == v) return *line = s->links[i].k->line, 1;
    }
    return 0;
}

static int add_comp_setting(const ds_system *s, ds_sys_plan *sp, size_t *cap, int comp, const char *name,
                            const char *value, const char *origin, char *err)
{
    ds_setting set;
    char where[300];
    snprintf(where, sizeof where, "%s, component '%s'", origin, ds_clip(s->comps[comp].sc->name, 60));
    if (ds_resolve_setting(&s->comps[comp].f.md, name, value, where, &set, err)) return -1;
    long line;
    if (driven(s, comp, set.v, &line))
        return ds_fail(err,
                       "%s: %s.%s is driven by the connection on SystemStructure.ssd line %ld: expected a "
                       "parameter or an unconnected input",
                       origin, s->comps[comp].sc->name, set.v->name, line);
    ds_comp_setting *c = DS_PUSH(sp->sets, sp->nsets, *cap);
    c->comp = comp;
    c->set = set;
    c->origin = ds_strdup(origin);
    return 0;
}

int ds_sys_plan_build(const ds_system *s, const ds_scene *sc, ds_sys_plan *sp, char *err)
{
    memset(sp, 0, sizeof *sp);
    build_md(s, sp);
    size_t cap = 0;
    for (size_t i = 0; i < s->ncomps; i++)
        for (size_t j = 0; j < s->comps[i].sc->nparams; j++) {
            const ssd_param *q = &s->comps[i].sc->params[j];
            char origin[200];
            snprintf(origin, sizeof origin, "SystemStructure.ssd line %ld", q->line);
            if (add_comp_setting(s, sp, &cap, (int)i, q->name, q->value, origin, err)) goto fail;
        }
    /* The scene with the settings of components taken out; those go to the components. */
    ds_scene sys = *sc;
    sys.params = ds_malloc((sc->nparams ? sc->nparams : 1) * sizeof *sys.params);
    sys.nparams = 0;
    for (size_t i = 0; i < sc->nparams; i++) {
        const ds_assign *a = &sc->params[i];
        const char *dot = strchr(a->name, '.');
        int comp = dot ? find_comp(s, a->name, (size_t)(dot - a->name)) : -1;
        if (comp < 0) {
            sys.params[sys.nparams++] = *a;
            continue;
        }
        if (add_comp_setting(s, sp, &cap, comp, dot + 1, a->value, a->origin, err)) {
            free(sys.params);
            goto fail;
        }
    }
    int rc = ds_plan_build(&sp->md, &sys, &sp->plan, err);
    free(sys.params);
    if (rc) goto fail;
    if (!sc->noutputs) {
        /* By default every column: the system's connectors, then each component's. */
        free(sp->plan.outs);
        sp->plan.outs = ds_malloc(sp->md.nvars * sizeof *sp->plan.outs);
        sp->plan.nouts = 0;
        for (size_t i = 0; i < sp->md.nvars; i++)
            if (sp->md.vars[i].type != MD_STRING) sp->plan.outs[sp->plan.nouts++] = &sp->md.vars[i];
    }
    sp->cols = ds_malloc((sp->plan.nouts ? sp->plan.nouts : 1) * sizeof *sp->cols);
    for (size_t i = 0; i < sp->plan.nouts; i++) sp->cols[i] = sp->ports[sp->plan.outs[i] - sp->md.vars];
    return 0;
fail:
    ds_sys_plan_free(sp);
    return -1;
}

void ds_sys_plan_free(ds_sys_plan *sp)
{
    ds_plan_free(&sp->plan);
    for (size_t i = 0; i < sp->md.nvars; i++) free(sp->md.vars[i].name);
    free(sp->md.vars);
    free(sp->md.var_refs);
    free(sp->ports);
    for (size_t i = 0; i < sp->nsets; i++) free(sp->sets[i].origin);
    free(sp->sets);
    free(sp->cols);
    memset(sp, 0, sizeof *sp);
}
