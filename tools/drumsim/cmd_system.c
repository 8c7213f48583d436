/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_system.c: `drumsim system FILE.ssp`, an SSP system co-simulated by the fixed-step master
 * of system_master.h and written as CSV, one column per connector. */
#include "commands.h"
#include "csv.h"
#include "master.h"
#include "progress.h"
#include "system_master.h"
#include "units.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --display: each column in its variable's display unit, the unit in its header. */
static void to_display(const ds_system *s, const ds_sys_plan *sp, ds_table *t)
{
    free(t->names[0]);
    t->names[0] = ds_strdup("time [s]");
    for (size_t c = 1; c < t->ncol; c++) {
        ds_port p = sp->cols[c - 1];
        const ds_port q = p.comp >= 0 ? p : (ds_port){-1, 0};
        const model_description *md = NULL;
        if (q.comp >= 0)
            md = &s->comps[q.comp].f.md;
        else
            for (size_t i = 0; i < s->nlinks && !md; i++)
                if (s->links[i].from.comp == -1 && s->links[i].from.conn == p.conn)
                    md = &s->comps[s->links[i].to.comp].f.md;
                else if (s->links[i].to.comp == -1 && s->links[i].to.conn == p.conn && s->links[i].from.comp >= 0)
                    md = &s->comps[s->links[i].from.comp].f.md;
        const md_variable *v = ds_port_var(s, p);
        ds_display d = md ? ds_display_of(md, v) : (ds_display){v->a.unit, NULL, 1, 0};
        const char *unit = d.display ? d.display : d.unit && d.unit[0] ? d.unit : "1";
        char *name = ds_sprintf("%s [%s]", t->names[c], unit);
        free(t->names[c]);
        t->names[c] = name;
        if (d.display)
            for (size_t r = 0; r < t->nrow; r++) DS_CELL(t, r, c) = ds_to_display(&d, DS_CELL(t, r, c));
    }
}

static void print_stats(const ds_sysim *m, double wall)
{
    fprintf(stderr, "drumsim: %ld steps in %.3f s wall;", m->n, wall);
    for (size_t i = 0; i < m->sys->ncomps; i++)
        fprintf(stderr, " %s fmi2DoStep %.3f s (%.1f %%)%s", m->sys->comps[i].sc->name, m->cpu[i],
                wall > 0 ? 100 * m->cpu[i] / wall : 0.0, i + 1 < m->sys->ncomps ? "," : "\n");
}

int ds_cmd_system(const ds_options *o)
{
    char err[DS_ERRLEN];
    if (o->overrides.has_refine || o->overrides.refine_on) {
        fprintf(stderr, "drumsim: system: --refine and --refine-on apply to `run` only: expected a fixed step\n");
        return 2;
    }
    ds_scene sc;
    if (ds_build_scene(o, o->scene, &sc, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        return 2;
    }
    double wall0 = ds_now();
    ds_system sys;
    if (ds_system_open(o->fmu, &sys, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        ds_scene_free(&sc);
        return 2;
    }
    ds_sys_plan sp;
    if (ds_sys_plan_build(&sys, &sc, &sp, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        ds_system_close(&sys);
        ds_scene_free(&sc);
        return 2;
    }
    if (o->no_stop_time) sp.plan.stop_defined = 0;
    const char **names = ds_malloc((sp.plan.nouts + 1) * sizeof *names);
    names[0] = "time";
    for (size_t i = 0; i < sp.plan.nouts; i++) names[i + 1] = sp.plan.outs[i]->name;
    ds_table out;
    ds_table_init(&out, sp.plan.nouts + 1, names);
    free(names);
    ds_sysim m;
    int rc =
        ds_sysim_start(&m, &sys, &sp, o->jacobi ? DS_JACOBI : DS_GAUSS_SEIDEL, o->log_calls, o->logging_on, &out, err);
    double wall1 = ds_now();
    if (!rc) {
        m.progress = o->progress;
        rc = ds_sysim_run(&m, err);
    }
    double wall = ds_now() - wall1;
    if (o->stats) {
        print_stats(&m, wall);
        fprintf(stderr, "drumsim: opening and starting the system took %.3f s\n", wall1 - wall0);
    }
    char err2[DS_ERRLEN];
    int rc_end = ds_sysim_end(&m, err2);
    int status = 0;
    if (rc)
        fprintf(stderr, "drumsim: %s\n", err), status = 1;
    else if (rc_end)
        fprintf(stderr, "drumsim: %s\n", err2), status = 1;
    if (o->display) to_display(&sys, &sp, &out);
    status = ds_csv_emit(o->output_file, &out, status);
    ds_table_free(&out);
    ds_sys_plan_free(&sp);
    ds_system_close(&sys);
    ds_scene_free(&sc);
    return status;
}
