/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_run.c: `drumsim run FMU`, one co-simulation written as CSV; also the scene assembly that
 * run and verify share. */
#include "commands.h"
#include "csv.h"
#include "fmu.h"
#include "master.h"
#include "plan.h"
#include "units.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int ds_build_scene(const ds_options *o, const char *scene_path, ds_scene *sc, char *err)
{
    if (scene_path) {
        if (ds_scene_read(scene_path, sc, err)) return -1;
    } else {
        memset(sc, 0, sizeof *sc);
    }
    const ds_scene *ov = &o->overrides;
    if (ov->has_start) sc->has_start = 1, sc->start_time = ov->start_time;
    if (ov->has_stop) sc->has_stop = 1, sc->stop_time = ov->stop_time;
    if (ov->has_step) sc->has_step = 1, sc->step = ov->step;
    if (ov->has_output_interval) sc->has_output_interval = 1, sc->output_interval = ov->output_interval;
    if (ov->has_tolerance) sc->has_tolerance = 1, sc->tolerance = ov->tolerance;
    if (ov->has_refine) sc->has_refine = 1, sc->refine = ov->refine;
    if (ov->refine_on) free(sc->refine_on), sc->refine_on = ds_strdup(ov->refine_on);
    for (size_t i = 0; i < ov->nparams; i++) {
        ds_assign *a = DS_PUSH(sc->params, sc->nparams, sc->cap_params);
        a->name = ds_strdup(ov->params[i].name);
        a->value = ds_strdup(ov->params[i].value);
        a->origin = ds_strdup(ov->params[i].origin);
    }
    if (ov->noutputs) {
        for (size_t i = 0; i < sc->noutputs; i++) free(sc->outputs[i]);
        sc->noutputs = 0;
        for (size_t i = 0; i < ov->noutputs; i++)
            *DS_PUSH(sc->outputs, sc->noutputs, sc->cap_outputs) = ds_strdup(ov->outputs[i]);
    }
    if (ov->input_file) {
        free(sc->input_file);
        if (ov->input_file[0] == '/')
            sc->input_file = ds_strdup(ov->input_file);
        else {
            char cwd[4096];
            sc->input_file =
                getcwd(cwd, sizeof cwd) ? ds_sprintf("%s/%s", cwd, ov->input_file) : ds_strdup(ov->input_file);
        }
    }
    if (sc->has_start && sc->has_stop && !(sc->stop_time > sc->start_time)) {
        int rc = ds_fail(err, "stop time %.17g s is not after start time %.17g s", sc->stop_time, sc->start_time);
        ds_scene_free(sc);
        return rc;
    }
    return 0;
}

/* --display: every value in its display unit, and every header "name [unit]" so that a file
 * read without drumsim says what its numbers are. A variable without a unit gets [1]. */
static void to_display(const model_description *md, const ds_plan *p, ds_table *t)
{
    free(t->names[0]);
    t->names[0] = ds_strdup("time [s]");
    for (size_t c = 1; c < t->ncol; c++) {
        const md_variable *v = p->outs[c - 1];
        ds_display d = ds_display_of(md, v);
        const char *unit = d.display ? d.display : d.unit && d.unit[0] ? d.unit : "1";
        free(t->names[c]);
        t->names[c] = ds_sprintf("%s [%s]", v->name, unit);
        if (d.display)
            for (size_t r = 0; r < t->nrow; r++) DS_CELL(t, r, c) = ds_to_display(&d, DS_CELL(t, r, c));
    }
}

int ds_cmd_run(const ds_options *o)
{
    char err[DS_ERRLEN];
    ds_scene sc;
    if (ds_build_scene(o, o->scene, &sc, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        return 2;
    }
    ds_fmu f;
    if (ds_fmu_open(o->fmu, 1, &f, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        ds_scene_free(&sc);
        return 2;
    }
    ds_fmu_warn_findings(&f);
    ds_plan p;
    if (ds_plan_build(&f.md, &sc, &p, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        ds_fmu_close(&f);
        ds_scene_free(&sc);
        return 2;
    }
    if (o->no_stop_time) p.stop_defined = 0;
    ds_table out;
    ds_sim_table(&p, &out);
    ds_sim s;
    int rc = ds_sim_start(&s, &f, &p, f.md.model_name, o->log_calls, o->logging_on, &out, err);
    if (!rc) {
        s.progress = o->progress;
        rc = ds_sim_run(&s, -1, err);
    }
    char err2[DS_ERRLEN];
    int rc_end = ds_sim_end(&s, err2);
    int status = 0;
    if (rc) {
        fprintf(stderr, "drumsim: %s\n", err);
        status = 1;
    } else if (rc_end) {
        fprintf(stderr, "drumsim: %s\n", err2);
        status = 1;
    }
    if (o->display) to_display(&f.md, &p, &out);
    status = ds_csv_emit(o->output_file, &out, status);
    ds_table_free(&out);
    ds_plan_free(&p);
    ds_fmu_close(&f);
    ds_scene_free(&sc);
    return status;
}
