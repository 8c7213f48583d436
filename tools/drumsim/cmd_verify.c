/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_verify.c: `drumsim verify FMU --reference REF.csv`. Runs the scene stored beside the
 * reference (REF.scene), compares every reference column within atol + rtol*|ref|, and exercises
 * the FMU the way real masters do: inputs before fmi2SetupExperiment, stopTimeDefined false,
 * fmi2Reset and a second run, two instances side by side, and FMU state save/restore (also
 * serialized), each of which must give bit-identical results. */
#include "commands.h"
#include "csv.h"
#include "fmu.h"
#include "master.h"
#include "plan.h"
#include "util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    FILE *out;
    int failed, passed, skipped;
} tally;

static void say(tally *t, int ok, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say(tally *t, int ok, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(t->out, "verify: %s", ok > 0 ? "ok    " : ok == 0 ? "FAIL  " : "skip  ");
    vfprintf(t->out, fmt, ap);
    fprintf(t->out, "\n");
    va_end(ap);
    if (ok > 0)
        t->passed++;
    else if (ok == 0)
        t->failed++;
    else
        t->skipped++;
}

static char *scene_beside(const char *ref)
{
    size_t n = strlen(ref);
    if (n > 4 && strcmp(ref + n - 4, ".csv") == 0) n -= 4;
    char *s = ds_malloc(n + 7);
    memcpy(s, ref, n);
    strcpy(s + n, ".scene");
    return s;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* 1 when the tables hold the same bits; else describes the first difference. */
static int identical(const ds_table *a, const ds_table *b, char *why, size_t n)
{
    if (a->nrow != b->nrow) {
        snprintf(why, n, "%zu rows against %zu", b->nrow, a->nrow);
        return 0;
    }
    for (size_t r = 0; r < a->nrow; r++)
        for (size_t c = 0; c < a->ncol; c++)
            if (!same_bits(DS_CELL(a, r, c), DS_CELL(b, r, c))) {
                snprintf(why, n, "%s at t = %.17g s: %.17g against %.17g", a->names[c], DS_CELL(a, r, 0),
                         DS_CELL(b, r, c), DS_CELL(a, r, c));
                return 0;
            }
    return 1;
}

/* The simulated value of column c at time t: the row at t, else linear between neighbours. */
static int sample_at(const ds_table *sim, size_t c, double t, double *v, int *exact)
{
    size_t n = sim->nrow;
    if (!n) return -1;
    double tol = 1e-9 * fmax(1.0, fabs(t));
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (DS_CELL(sim, mid, 0) < t - tol)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < n && fabs(DS_CELL(sim, lo, 0) - t) <= tol) {
        *v = DS_CELL(sim, lo, c);
        *exact = 1;
        return 0;
    }
    if (lo == 0 || lo == n) return -1;
    double t0 = DS_CELL(sim, lo - 1, 0), t1 = DS_CELL(sim, lo, 0);
    double w = (t - t0) / (t1 - t0);
    *v = (1 - w) * DS_CELL(sim, lo - 1, c) + w * DS_CELL(sim, lo, c);
    *exact = 0;
    return 0;
}

static void compare_reference(tally *ty, const ds_table *ref, const ds_table *sim, double atol, double rtol)
{
    size_t inexact = 0;
    /* Without this a time-only reference compared nothing and verify said PASSED. */
    if (ref->ncol < 2)
        say(ty, 0,
            "the reference has only a time column: nothing to compare, expected time and at least one output column");
    for (size_t c = 1; c < ref->ncol; c++) {
        int sc = ds_table_column(sim, ref->names[c]);
        if (sc < 0) {
            say(ty, 0, "%s: the reference column is not among the simulated outputs", ref->names[c]);
            continue;
        }
        double worst = -1, wt = 0, ws = 0, wr = 0, wd = 0;
        size_t bad = 0, outside = 0;
        for (size_t r = 0; r < ref->nrow; r++) {
            double t = DS_CELL(ref, r, 0), want = DS_CELL(ref, r, c), got;
            int exact;
            if (sample_at(sim, (size_t)sc, t, &got, &exact)) {
                outside++;
                continue;
            }
            if (!exact && c == 1) inexact++;
            double d = fabs(got - want);
            double allowed = atol + rtol * fabs(want);
            double ratio = isnan(got) || isnan(want) ? (isnan(got) && isnan(want) ? 0 : INFINITY)
                                                     : d / (allowed > 0 ? allowed : 1e-300);
            if (ratio > 1) bad++;
            if (ratio > worst) worst = ratio, wt = t, ws = got, wr = want, wd = d;
        }
        if (outside)
            say(ty, 0, "%s: %zu reference times lie outside the simulated interval %.17g..%.17g s", ref->names[c],
                outside, sim->nrow ? DS_CELL(sim, 0, 0) : 0.0, sim->nrow ? DS_CELL(sim, sim->nrow - 1, 0) : 0.0);
        else if (worst < 0)
            say(ty, 0, "%s: no samples to compare", ref->names[c]);
        else
            say(ty, bad == 0,
                "%s: worst |diff| %.3g at t = %.17g s (drumsim %.17g, reference %.17g)%s%zu of %zu samples "
                "beyond atol %g + rtol %g*|ref|",
                ref->names[c], wd, wt, ws, wr, bad ? ": " : "; ", bad, ref->nrow, atol, rtol);
    }
    if (inexact)
        fprintf(ty->out,
                "verify: note  %zu reference times are not communication points; compared with linear "
                "interpolation\n",
                inexact);
}

typedef struct {
    ds_fmu *f;
    const ds_plan *p;
    int log_calls;
} ctx;

static int start(ctx *x, ds_sim *s, const char *name, ds_table *out, char *err)
{
    ds_sim_table(x->p, out);
    int rc = ds_sim_start(s, x->f, x->p, name, x->log_calls, 0, out, err);
    if (s->in) s->in->quiet = 1;
    return rc;
}

static void check_reset(tally *ty, ctx *x, ds_sim *a, const ds_table *first)
{
    char err[DS_ERRLEN], why[300];
    ds_table again;
    ds_sim_table(x->p, &again);
    a->out = &again;
    fmi2Status st = ds_reset(a->in);
    int rc = st > fmi2Warning ? ds_inst_fail(a->in, err, "fmi2Reset", st) : 0;
    if (!rc) rc = ds_sim_init(a, err);
    if (!rc) rc = ds_sim_run(a, -1, err);
    if (rc)
        say(ty, 0, "fmi2Reset and a second run: %s", err);
    else if (!identical(first, &again, why, sizeof why))
        say(ty, 0, "fmi2Reset and a second run differ: %s", why);
    else
        say(ty, 1, "fmi2Reset and a second run: bit-identical (%zu rows)", again.nrow);
    ds_table_free(&again);
}

static void check_two_instances(tally *ty, ctx *x, const ds_table *first)
{
    if (x->f->md.cs.can_be_instantiated_only_once) {
        say(ty, -1, "two instances side by side: canBeInstantiatedOnlyOncePerProcess is true");
        return;
    }
    char err[DS_ERRLEN], why[300];
    ds_sim s1, s2;
    ds_table t1, t2;
    int rc = start(x, &s1, "instance1", &t1, err);
    if (!rc)
        rc = start(x, &s2, "instance2", &t2, err);
    else
        memset(&s2, 0, sizeof s2), ds_sim_table(x->p, &t2);
    long total = ds_plan_steps(x->p);
    while (!rc && s1.n < total) {
        rc = ds_sim_step(&s1, err);
        if (!rc) rc = ds_sim_step(&s2, err);
    }
    if (rc)
        say(ty, 0, "two instances side by side: %s", err);
    else if (!identical(first, &t1, why, sizeof why))
        say(ty, 0, "two instances side by side: the first differs: %s", why);
    else if (!identical(first, &t2, why, sizeof why))
        say(ty, 0, "two instances side by side: the second differs: %s", why);
    else
        say(ty, 1, "two instances stepped in turn: both bit-identical to the single run");
    ds_sim_end(&s1, err);
    ds_sim_end(&s2, err);
    ds_table_free(&t1);
    ds_table_free(&t2);
}

/* Restores state st (taken after step m, when the table had rows0 rows) and runs to the end. */
static int continue_from(ds_sim *s, fmi2FMUstate st, long m, size_t rows0, char *err)
{
    fmi2Status r = ds_set_state(s->in, st);
    if (r > fmi2Warning) return ds_inst_fail(s->in, err, "fmi2SetFMUstate", r);
    s->n = m;
    s->out->nrow = rows0;
    return ds_sim_run(s, -1, err);
}

static void check_states(tally *ty, ctx *x, const ds_table *first)
{
    const md_interface *cs = &x->f->md.cs;
    if (!cs->can_get_and_set_state) {
        say(ty, -1, "fmi2GetFMUstate/fmi2SetFMUstate and serialization: canGetAndSetFMUstate is false");
        return;
    }
    char err[DS_ERRLEN], why[300];
    ds_sim s;
    ds_table t;
    long m = ds_plan_steps(x->p) / 2;
    fmi2FMUstate st = NULL, st2 = NULL;
    int rc = start(x, &s, "stateful", &t, err);
    if (!rc) rc = ds_sim_run(&s, m, err);
    fmi2Status r;
    if (!rc && (r = ds_get_state(s.in, &st)) > fmi2Warning) rc = ds_inst_fail(s.in, err, "fmi2GetFMUstate", r);
    size_t rows0 = t.nrow;
    double tm = ds_plan_time(x->p, m);
    if (!rc) rc = ds_sim_run(&s, -1, err);
    ds_table c1 = {0};
    if (!rc) {
        c1 = t;
        c1.data = ds_malloc(t.nrow * t.ncol * sizeof *t.data);
        memcpy(c1.data, t.data, t.nrow * t.ncol * sizeof *t.data);
        c1.names = t.names;
        if (!identical(first, &t, why, sizeof why)) {
            say(ty, 0, "a run that saved its state at t = %.17g s differs from the plain run: %s", tm, why);
            rc = 1;
        }
    }
    for (int k = 1; k <= 2 && !rc; k++) {
        if ((rc = continue_from(&s, st, m, rows0, err))) break;
        if (!identical(&c1, &t, why, sizeof why)) {
            say(ty, 0, "fmi2SetFMUstate to t = %.17g s, continuation %d differs: %s", tm, k, why);
            rc = 1;
        }
    }
    if (!rc) say(ty, 1, "fmi2GetFMUstate at t = %.17g s, restored and continued twice: bit-identical", tm);
    if (!rc && !cs->can_serialize_state)
        say(ty, -1, "serialized FMU state: canSerializeFMUstate is false");
    else if (!rc) {
        size_t size = 0;
        char *buf = NULL;
        if ((r = ds_serialized_size(s.in, st, &size)) > fmi2Warning)
            rc = ds_inst_fail(s.in, err, "fmi2SerializedFMUstateSize", r);
        if (!rc) {
            buf = ds_malloc(size);
            if ((r = ds_serialize(s.in, st, buf, size)) > fmi2Warning)
                rc = ds_inst_fail(s.in, err, "fmi2SerializeFMUstate", r);
        }
        if (!rc && (r = ds_deserialize(s.in, buf, size, &st2)) > fmi2Warning)
            rc = ds_inst_fail(s.in, err, "fmi2DeSerializeFMUstate", r);
        if (!rc) rc = continue_from(&s, st2, m, rows0, err);
        if (!rc && !identical(&c1, &t, why, sizeof why)) {
            say(ty, 0, "serialized state (%zu bytes) restored at t = %.17g s differs: %s", size, tm, why);
            rc = 1;
        } else if (!rc)
            say(ty, 1, "serialized state (%zu bytes) restored at t = %.17g s and continued: bit-identical", size, tm);
        free(buf);
    }
    if (rc < 0) say(ty, 0, "FMU state checks: %s", err);
    if (s.in && st) ds_free_state(s.in, &st);
    if (s.in && st2) ds_free_state(s.in, &st2);
    ds_sim_end(&s, err);
    free(c1.data);
    ds_table_free(&t);
}

int ds_cmd_verify(const ds_options *o, FILE *out)
{
    char err[DS_ERRLEN];
    if (!o->reference) {
        fprintf(stderr, "drumsim: verify needs --reference REF.csv (with REF.scene beside it)\n");
        return 2;
    }
    char *scene = o->scene ? ds_strdup(o->scene) : scene_beside(o->reference);
    ds_table ref;
    ds_scene sc;
    if (ds_csv_read(o->reference, &ref, err) || ds_csv_check_time(&ref, o->reference, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        ds_table_free(&ref); /* read, but its times are bad; a failed read left it empty */
        free(scene);
        return 2;
    }
    if (ds_build_scene(o, scene, &sc, err)) {
        fprintf(stderr, "drumsim: %s (verify runs the scene stored beside the reference: expected %s)\n", err, scene);
        free(scene);
        ds_table_free(&ref);
        return 2;
    }
    if (!sc.noutputs)
        for (size_t c = 1; c < ref.ncol; c++)
            *DS_PUSH(sc.outputs, sc.noutputs, sc.cap_outputs) = ds_strdup(ref.names[c]);
    ds_fmu f;
    ds_plan p;
    int status = 2;
    if (ds_fmu_open(o->fmu, 1, &f, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        goto out_scene;
    }
    ds_fmu_warn_findings(&f);
    if (ds_plan_build(&f.md, &sc, &p, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        goto out_fmu;
    }
    p.stop_defined = 0; /* as masters that do not know the end in advance */
    tally ty = {out, 0, 0, 0};
    ctx x = {&f, &p, o->log_calls};
    fprintf(out, "verify: %s against %s (scene %s), %ld steps of %.17g s\n", o->fmu, o->reference, scene,
            ds_plan_steps(&p), p.h);
    ds_sim a;
    ds_table first;
    int rc = start(&x, &a, "first", &first, err);
    if (!rc) rc = ds_sim_run(&a, -1, err);
    if (!rc && a.in) {
        fmi2Status st = ds_terminate(a.in);
        if (st > fmi2Warning) rc = ds_inst_fail(a.in, err, "fmi2Terminate", st);
    }
    if (rc) {
        say(&ty, 0, "the run (inputs set before fmi2SetupExperiment, stopTimeDefined false): %s", err);
        ds_sim_end(&a, err);
    } else {
        compare_reference(&ty, &ref, &first, o->atol, o->rtol);
        check_reset(&ty, &x, &a, &first);
        ds_sim_end(&a, err);
        check_two_instances(&ty, &x, &first);
        check_states(&ty, &x, &first);
    }
    fprintf(out, "verify: %s: %d passed, %d failed, %d skipped\n", ty.failed ? "FAILED" : "PASSED", ty.passed,
            ty.failed, ty.skipped);
    status = ty.failed ? 1 : 0;
    ds_table_free(&first);
    ds_plan_free(&p);
out_fmu:
    ds_fmu_close(&f);
out_scene:
    ds_scene_free(&sc);
    ds_table_free(&ref);
    free(scene);
    return status;
}
