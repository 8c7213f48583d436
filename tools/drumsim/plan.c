/* SPDX-License-Identifier: BSD-2-Clause */
/* plan.c: see plan.h. */
#include "plan.h"

#include "csv.h"
#include "numparse.h"
#include "units.h"
#include "util.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_STEPS 1000000000L

/* Integer and Enumeration values go to the FMU as a C int: a double beyond its range would make
 * the cast undefined. */
static int fits_int32(double x) { return x >= -2147483648.0 && x <= 2147483647.0; }

static void list_names(const model_description *md, int (*want)(const md_variable *), char *buf, size_t n)
{
    size_t k = 0;
    int count = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < md->nvars && k < n; i++) {
        if (!want(&md->vars[i])) continue;
        if (count == 12) {
            snprintf(buf + k, n - k, ", ...");
            return;
        }
        k += (size_t)snprintf(buf + k, n - k, "%s%s", count ? ", " : "", md->vars[i].name);
        count++;
    }
    if (!count) snprintf(buf, n, "(none)");
}

static int is_settable(const md_variable *v)
{
    if (v->variability == MD_CONSTANT) return 0;
    return v->causality == MD_PARAMETER || v->causality == MD_INPUT || v->initial == MD_EXACT ||
           v->initial == MD_APPROX;
}

static int is_input(const md_variable *v) { return v->causality == MD_INPUT; }
static int is_output(const md_variable *v) { return v->causality == MD_OUTPUT; }

static void range_text(const model_description *md, const md_variable *v, char *buf, size_t n)
{
    char lo[64] = "", hi[64] = "";
    if (v->a.has_min) ds_format_display(md, v, v->a.min, lo, sizeof lo);
    if (v->a.has_max) ds_format_display(md, v, v->a.max, hi, sizeof hi);
    if (v->a.has_min && v->a.has_max)
        snprintf(buf, n, "%s <= %s <= %s", lo, v->name, hi);
    else if (v->a.has_min)
        snprintf(buf, n, "%s >= %s", v->name, lo);
    else
        snprintf(buf, n, "%s <= %s", v->name, hi);
}

int ds_resolve_setting(const model_description *md, const char *name, const char *value, const char *origin,
                       ds_setting *out, char *err)
{
    const md_variable *v = md_find(md, name);
    char list[400];
    if (!v) {
        list_names(md, is_settable, list, sizeof list);
        return ds_fail(err, "%s: the FMU has no variable '%s': expected one of %s", origin, ds_clip(name, 60), list);
    }
    if (!is_settable(v)) {
        list_names(md, is_settable, list, sizeof list);
        return ds_fail(err,
                       "%s: '%s' (causality %s, variability %s, initial %s) cannot be set: expected a parameter, "
                       "an input or a variable with initial exact or approx, such as %s",
                       origin, v->name, md_causality_name(v->causality), md_variability_name(v->variability),
                       md_initial_name(v->initial), list);
    }
    out->v = v;
    out->str = NULL;
    char e2[DS_ERRLEN];
    switch (v->type) {
    case MD_STRING: out->str = value; return 0;
    case MD_BOOLEAN:
        if (strcmp(value, "true") == 0 || strcmp(value, "1") == 0)
            out->num = 1;
        else if (strcmp(value, "false") == 0 || strcmp(value, "0") == 0)
            out->num = 0;
        else
            return ds_fail(err, "%s: %s = '%s': expected true or false", origin, v->name, ds_clip(value, 40));
        return 0;
    case MD_ENUMERATION: {
        const md_simple_type *t = md_var_type(md, v);
        const md_item *item = t ? md_enum_find_item(t, value) : NULL;
        long l;
        int found = item != NULL;
        if (item) out->num = (double)item->value;
        if (!found && ds_parse_long(value, &l) == 0) {
            if (!fits_int32((double)l))
                return ds_fail(err,
                               "%s: %s = '%s' is outside the 32-bit range: expected an item name of enumeration %s "
                               "or a value -2147483648..2147483647",
                               origin, v->name, ds_clip(value, 40), t ? t->name : "?");
            out->num = (double)l, found = 1;
        }
        if (!found)
            return ds_fail(err, "%s: %s = '%s': expected an item name or value of enumeration %s", origin, v->name,
                           ds_clip(value, 40), t ? t->name : "?");
        break;
    }
    case MD_INTEGER: {
        long l;
        if (ds_parse_long(value, &l) || l < -2147483648L || l > 2147483647L)
            return ds_fail(err, "%s: %s = '%s': expected a 32-bit integer", origin, v->name, ds_clip(value, 40));
        out->num = (double)l;
        break;
    }
    case MD_REAL: {
        ds_quantity q;
        if (ds_parse_quantity(value, &q, e2)) return ds_fail(err, "%s: %s = %s", origin, v->name, e2);
        if (ds_quantity_to_value(md, v, &q, &out->num, e2)) return ds_fail(err, "%s: %s", origin, e2);
        break;
    }
    }
    if ((v->a.has_min && out->num < v->a.min) || (v->a.has_max && out->num > v->a.max)) {
        char shown[64], range[200];
        ds_format_display(md, v, out->num, shown, sizeof shown);
        range_text(md, v, range, sizeof range);
        return ds_fail(err, "%s: %s = %s is out of range: expected %s", origin, v->name, shown, range);
    }
    return 0;
}

/* One value an input will take, checked as --set checks a value; where names its source. */
static int check_input_value(const model_description *md, const md_variable *v, double x, const char *where, char *err)
{
    if (!isfinite(x)) return ds_fail(err, "%s: %s = %.17g, expected a finite number", where, v->name, x);
    if (v->type == MD_BOOLEAN && x != 0 && x != 1)
        return ds_fail(err, "%s: %s = %.17g, expected 0 or 1 for a Boolean input", where, v->name, x);
    if (v->type != MD_REAL && x != floor(x))
        return ds_fail(err, "%s: %s = %.17g, expected an integer", where, v->name, x);
    if (v->type != MD_REAL && !fits_int32(x))
        return ds_fail(err, "%s: %s = %.17g is outside the 32-bit range: expected -2147483648 <= %s <= 2147483647",
                       where, v->name, x, v->name);
    if ((v->a.has_min && x < v->a.min) || (v->a.has_max && x > v->a.max)) {
        char range[200];
        range_text(md, v, range, sizeof range);
        return ds_fail(err, "%s: %s = %.17g is out of range: expected %s", where, v->name, x, range);
    }
    return 0;
}

/* The largest and smallest of sin over [a0, a1]: at an end or where the argument passes
 * pi/2 (or -pi/2) plus a whole turn. */
static void sin_range(double a0, double a1, double *lo, double *hi)
{
    if (!(a1 - a0 < 2 * M_PI) || !isfinite(a0) || !isfinite(a1)) {
        *lo = -1.0, *hi = 1.0;
        return;
    }
    *hi = fmax(sin(a0), sin(a1));
    *lo = fmin(sin(a0), sin(a1));
    if (ceil((a0 - M_PI / 2) / (2 * M_PI)) <= floor((a1 - M_PI / 2) / (2 * M_PI))) *hi = 1.0;
    if (ceil((a0 + M_PI / 2) / (2 * M_PI)) <= floor((a1 + M_PI / 2) / (2 * M_PI))) *lo = -1.0;
}

/* The values a scene's signal takes during the run [t0, t1], checked as --set checks a value:
 * a table's values at both ends and at its points in between (it is linear or held between
 * them), a sine's extremes over the window. A value outside the run is never sent. */
static int check_signal(const model_description *md, const ds_input *in, double t0, double t1, char *err)
{
    const ds_signal *g = &in->sig;
    char where[DS_ERRLEN];
    if (g->kind == DS_SIG_SINE) {
        double lo, hi;
        sin_range(2 * M_PI * t0 / g->period + g->phase, 2 * M_PI * t1 / g->period + g->phase, &lo, &hi);
        snprintf(where, sizeof where, "%s: input '%s', the sine's largest value in the run", in->origin, in->v->name);
        if (check_input_value(md, in->v, g->mean + fmax(g->amplitude * hi, g->amplitude * lo), where, err)) return -1;
        snprintf(where, sizeof where, "%s: input '%s', the sine's smallest value in the run", in->origin, in->v->name);
        return check_input_value(md, in->v, g->mean + fmin(g->amplitude * hi, g->amplitude * lo), where, err);
    }
    const double ends[2] = {t0, t1};
    for (int e = 0; e < 2; e++) {
        snprintf(where, sizeof where, "%s: input '%s' at t = %.17g s", in->origin, in->v->name, ends[e]);
        if (check_input_value(md, in->v, ds_signal_eval(g, ends[e]), where, err)) return -1;
    }
    for (size_t i = 0; i < g->n; i++) {
        if (!(g->t[i] >= t0 && g->t[i] <= t1)) continue; /* both values of a jump at an end */
        snprintf(where, sizeof where, "%s: input '%s' at t = %.17g s", in->origin, in->v->name, g->t[i]);
        if (check_input_value(md, in->v, g->v[i], where, err)) return -1;
    }
    return 0;
}

/* Where each variable is in the plan's settings and inputs, by its position in md->vars, where
 * every ds_setting and ds_input points: (size_t)-1 when it is not set, not driven. Searching the
 * lists instead made a plan quadratic in the number of settings and inputs. */
typedef struct {
    size_t *set_at, *input_at;
} plan_slots;

static size_t *slot_of(const model_description *md, size_t *at, const md_variable *v) { return &at[v - md->vars]; }

static int add_input(const model_description *md, ds_plan *p, const char *name, const char *origin, size_t *cap,
                     const plan_slots *ps, const md_variable **var, char *err)
{
    const md_variable *v = md_find(md, name);
    char list[400];
    if (!v || v->causality != MD_INPUT) list_names(md, is_input, list, sizeof list);
    if (!v)
        return ds_fail(err, "%s: the FMU has no variable '%s': expected an input, one of %s", origin, ds_clip(name, 60),
                       list);
    if (v->causality != MD_INPUT)
        return ds_fail(err, "%s: '%s' is not an input (causality %s): expected one of %s", origin, v->name,
                       md_causality_name(v->causality), list);
    if (v->type == MD_STRING)
        return ds_fail(err, "%s: input '%s' is a String: expected a numeric input", origin, v->name);
    size_t *at = slot_of(md, ps->input_at, v);
    if (*at != (size_t)-1)
        return ds_fail(err, "%s: input '%s' is already driven by %s: expected one signal per input", origin, v->name,
                       p->inputs[*at].origin);
    *at = p->ninputs;
    ds_input *in = DS_PUSH(p->inputs, p->ninputs, *cap);
    memset(in, 0, sizeof *in);
    in->v = v;
    in->origin = ds_strdup(origin);
    *var = v;
    return 0;
}

static int read_input_file(const model_description *md, ds_plan *p, const char *path, size_t *cap, const plan_slots *ps,
                           char *err)
{
    ds_table t;
    if (ds_csv_read(path, &t, err) || ds_csv_check_time(&t, path, err)) {
        ds_table_free(&t);
        return -1;
    }
    if (t.ncol < 2) {
        ds_table_free(&t);
        return ds_fail(err, "%s has only a time column: expected time followed by input columns", path);
    }
    int rc = 0;
    for (size_t c = 1; c < t.ncol && !rc; c++) {
        const md_variable *v;
        char *origin = ds_sprintf("%s column '%s'", path, t.names[c]);
        rc = add_input(md, p, t.names[c], origin, cap, ps, &v, err);
        free(origin);
        if (rc) break;
        int hold = v->type != MD_REAL || v->variability == MD_DISCRETE;
        for (size_t r = 0; r < t.nrow && !rc; r++) {
            char where[DS_ERRLEN];
            snprintf(where, sizeof where, "%s line %ld", path, t.lines[r]);
            rc = check_input_value(md, v, DS_CELL(&t, r, c), where, err);
        }
        if (!rc)
            ds_signal_from_table(&DS_CELL(&t, 0, 0), &DS_CELL(&t, 0, c), t.nrow, t.ncol, hold,
                                 &p->inputs[p->ninputs - 1].sig);
    }
    ds_table_free(&t);
    return rc;
}

static int set_grid(const model_description *md, const ds_scene *sc, ds_plan *p, char *err)
{
    const char *src = sc->path ? sc->path : "the options";
    p->t0 = sc->has_start ? sc->start_time : md->de.has_start ? md->de.start : 0.0;
    p->tstop = sc->has_stop ? sc->stop_time : md->de.has_stop ? md->de.stop : p->t0 + 1.0;
    /* Each its own message: "not after start time -inf s" read as if the order were the problem. */
    if (!isfinite(p->t0) || !isfinite(p->tstop))
        return ds_fail(err, "%s time %.17g s (from %s or the DefaultExperiment) is not finite: expected a finite time",
                       isfinite(p->t0) ? "stop" : "start", isfinite(p->t0) ? p->tstop : p->t0, src);
    if (!(p->tstop > p->t0))
        return ds_fail(err, "stop time %.17g s is not after start time %.17g s (from %s and the DefaultExperiment)",
                       p->tstop, p->t0, src);
    if (!isfinite(p->tstop - p->t0))
        return ds_fail(err, "the run from %.17g s to %.17g s is longer than a double holds: expected at most %.6g s",
                       p->t0, p->tstop, DBL_MAX);
    p->h = sc->has_step ? sc->step : md->de.has_step ? md->de.step : (p->tstop - p->t0) / 500;
    if (!(p->h > 0) || !isfinite(p->h))
        return ds_fail(err, "communication step %.17g s: expected a positive finite time", p->h);
    double r = (p->tstop - p->t0) / p->h;
    if (!(r < (double)MAX_STEPS))
        return ds_fail(err, "%.3g communication steps of %.17g s from %.17g s to %.17g s: expected at most %ld", r,
                       p->h, p->t0, p->tstop, MAX_STEPS);
    double n = floor(r + 0.5);
    if (fabs(n - r) <= 1e-9 * fmax(1.0, r) && n >= 1) {
        p->nfull = (long)n;
        p->partial = 0;
    } else {
        p->nfull = (long)floor(r);
        p->partial = 1;
        if (!md->cs.can_handle_variable_step) {
            if (p->nfull < 1)
                return ds_fail(err,
                               "the step %.17g s is longer than the run (%.17g s) and the FMU cannot vary its step: "
                               "expected a shorter step",
                               p->h, p->tstop - p->t0);
            fprintf(stderr,
                    "drumsim: warning: stop time %.17g s is not on the grid of %.17g s steps and the FMU cannot "
                    "vary its step: stopping at %.17g s\n",
                    p->tstop, p->h, p->t0 + (double)p->nfull * p->h);
            p->partial = 0;
            p->tstop = p->t0 + (double)p->nfull * p->h;
        }
    }
    double oi = sc->has_output_interval ? sc->output_interval : p->h;
    double k = floor(oi / p->h + 0.5);
    if (k < 1 || fabs(k * p->h - oi) > 1e-9 * oi)
        return ds_fail(err,
                       "output interval %.17g s is not a whole multiple of the communication step %.17g s: expected "
                       "k * step",
                       oi, p->h);
    /* A run has fewer than MAX_STEPS steps, so a longer interval records the start and the end
     * only, as any interval past the run does; clamped so the cast is defined. */
    p->out_every = k > (double)MAX_STEPS ? MAX_STEPS + 1 : (long)k;
    p->fixed_step = !md->cs.can_handle_variable_step;
    if (sc->has_tolerance)
        p->tol_defined = 1, p->tol = sc->tolerance;
    else if (md->de.has_tolerance)
        p->tol_defined = 1, p->tol = md->de.tolerance;
    p->stop_defined = 1;
    return 0;
}

static int set_refine(const model_description *md, const ds_scene *sc, ds_plan *p, char *err)
{
    const char *name = sc->refine_on ? sc->refine_on : "flowing";
    if (!sc->has_refine) return 0;
    if (p->fixed_step)
        return ds_fail(err,
                       "refine %.17g s: the FMU cannot vary its communication step "
                       "(canHandleVariableCommunicationStepSize=\"false\"): expected no refinement",
                       sc->refine);
    double k = floor(p->h / sc->refine + 0.5);
    if (!(k >= 1) || fabs(k * sc->refine - p->h) > 1e-9 * p->h || k > 1e6)
        return ds_fail(err,
                       "refine %.17g s is not the communication step %.17g s over a whole number from 1 to 1e6: "
                       "expected step / k, like %.17g",
                       sc->refine, p->h, p->h / 10);
    const md_variable *v = md_find(md, name);
    if (!v || v->type == MD_STRING) {
        char list[400];
        list_names(md, is_output, list, sizeof list);
        return ds_fail(err, "refine_on '%s': %s: expected a numeric output such as %s", ds_clip(name, 60),
                       v ? "it is a String" : "the FMU has no such variable", list);
    }
    p->refine_k = (long)k;
    p->refine_h = p->h / k;
    p->refine_var = v;
    p->refine_rollback = md->cs.can_get_and_set_state;
    return 0;
}

int ds_plan_build(const model_description *md, const ds_scene *sc, ds_plan *p, char *err)
{
    memset(p, 0, sizeof *p);
    if (set_grid(md, sc, p, err) || set_refine(md, sc, p, err)) return -1;
    plan_slots ps;
    ps.set_at = ds_malloc(2 * md->nvars * sizeof *ps.set_at);
    ps.input_at = ps.set_at + md->nvars;
    memset(ps.set_at, 0xff, 2 * md->nvars * sizeof *ps.set_at); /* all (size_t)-1 */
    size_t cap = 0;
    /* Assignments: a later one for the same name (from --set) replaces an earlier one. */
    for (size_t i = 0; i < sc->nparams; i++) {
        ds_setting s;
        if (ds_resolve_setting(md, sc->params[i].name, sc->params[i].value, sc->params[i].origin, &s, err)) goto fail;
        size_t *at = slot_of(md, ps.set_at, s.v);
        if (*at == (size_t)-1) {
            *at = p->nsets;
            *DS_PUSH(p->sets, p->nsets, cap) = s;
        } else {
            p->sets[*at] = s;
        }
    }
    cap = 0;
    for (size_t i = 0; i < sc->ninputs; i++) {
        const md_variable *v;
        if (add_input(md, p, sc->inputs[i].name, sc->inputs[i].origin, &cap, &ps, &v, err)) goto fail;
        if (ds_signal_from_spec(md, v, &sc->inputs[i].sig, &p->inputs[p->ninputs - 1].sig, err)) goto fail;
        /* The checks --set and input files get; a scene's [input] skipped them. */
        if (check_signal(md, &p->inputs[p->ninputs - 1], p->t0, p->tstop, err)) goto fail;
    }
    if (sc->input_file) {
        char *path = ds_scene_path(sc, sc->input_file);
        int rc = read_input_file(md, p, path, &cap, &ps, err);
        free(path);
        if (rc) goto fail;
    }
    for (size_t i = 0; i < p->nsets; i++) {
        size_t j = *slot_of(md, ps.input_at, p->sets[i].v);
        if (j != (size_t)-1) {
            ds_fail(err, "input '%s' is both set to a value and driven by %s: expected one of the two",
                    p->sets[i].v->name, p->inputs[j].origin);
            goto fail;
        }
    }
    cap = 0;
    if (sc->noutputs) {
        for (size_t i = 0; i < sc->noutputs; i++) {
            const md_variable *v = md_find(md, sc->outputs[i]);
            char list[400];
            if (!v || v->type == MD_STRING) {
                list_names(md, is_output, list, sizeof list);
                ds_fail(err, "output column '%s': %s: expected a numeric variable such as %s",
                        ds_clip(sc->outputs[i], 60), v ? "it is a String" : "the FMU has no such variable", list);
                goto fail;
            }
            *DS_PUSH(p->outs, p->nouts, cap) = v;
        }
    } else {
        for (size_t i = 0; i < md->nvars; i++)
            if (md->vars[i].causality == MD_OUTPUT && md->vars[i].type != MD_STRING)
                *DS_PUSH(p->outs, p->nouts, cap) = &md->vars[i];
    }
    free(ps.set_at);
    return 0;
fail:
    free(ps.set_at);
    ds_plan_free(p);
    return -1;
}

void ds_plan_free(ds_plan *p)
{
    for (size_t i = 0; i < p->ninputs; i++) {
        ds_signal_free(&p->inputs[i].sig);
        free(p->inputs[i].origin);
    }
    free(p->inputs);
    free(p->sets);
    free(p->outs);
    memset(p, 0, sizeof *p);
}

long ds_plan_steps(const ds_plan *p) { return p->nfull + p->partial; }

double ds_plan_time(const ds_plan *p, long n)
{
    if (n > p->nfull) return p->tstop;
    return p->t0 + (double)n * p->h;
}

double ds_plan_fine_time(const ds_plan *p, long n, long k)
{
    if (k <= 0) return ds_plan_time(p, n);
    if (k >= p->refine_k) return ds_plan_time(p, n + 1);
    double t = p->t0 + ((double)n * (double)p->refine_k + (double)k) * p->refine_h;
    /* The last, shorter step to a stop time off the grid has fine points only before it. */
    return t < ds_plan_time(p, n + 1) ? t : ds_plan_time(p, n + 1);
}

int ds_plan_records(const ds_plan *p, long n) { return n % p->out_every == 0 || n == ds_plan_steps(p); }
