/* SPDX-License-Identifier: BSD-2-Clause */
/* input_signal.c: see input_signal.h. */
#include "input_signal.h"

#include "numparse.h"
#include "util.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int ds_parse_time(const char *text, double *seconds, char *err)
{
    ds_quantity q;
    char e2[DS_ERRLEN];
    if (ds_parse_quantity(text, &q, e2))
        return ds_fail(err, "time '%s' is not a number: expected seconds like 60 or 60s", ds_clip(text, 40));
    double f;
    if (!q.unit[0] || strcmp(q.unit, "s") == 0)
        f = 1;
    else if (strcmp(q.unit, "min") == 0)
        f = 60;
    else if (strcmp(q.unit, "h") == 0)
        f = 3600;
    else
        return ds_fail(err, "time '%s' has unit '%s', expected s, min or h (or none: seconds)", ds_clip(text, 40),
                       q.unit);
    /* 1e308h is a finite number of hours but no double number of seconds: refused here, it
     * reached fmi2DoStep as NaN. */
    if (!isfinite(q.num * f))
        return ds_fail(err,
                       "time '%s' is too large to hold in seconds: expected a finite time, at most %.6g s in magnitude",
                       ds_clip(text, 40), DBL_MAX);
    *seconds = q.num * f;
    return 0;
}

static int parse_phase(const char *text, double *rad, char *err)
{
    ds_quantity q;
    char e2[DS_ERRLEN];
    if (ds_parse_quantity(text, &q, e2))
        return ds_fail(err, "phase '%s' is not a number: expected an angle like 0.5, 0.5rad or 30deg",
                       ds_clip(text, 40));
    if (!q.unit[0] || strcmp(q.unit, "rad") == 0)
        *rad = q.num;
    else if (strcmp(q.unit, "deg") == 0)
        *rad = q.num * (M_PI / 180.0);
    else
        return ds_fail(err, "phase '%s' has unit '%s', expected rad or deg", ds_clip(text, 40), q.unit);
    return 0;
}

/* Splits s at commas into trimmed pieces (pointers into a copy the caller frees). */
static size_t split_commas(char *s, char **parts, size_t max)
{
    size_t n = 0;
    char *p = s;
    for (;;) {
        char *c = strchr(p, ',');
        if (c) *c = '\0';
        while (ds_is_blank((unsigned char)*p)) p++;
        char *e = p + strlen(p);
        while (e > p && ds_is_blank((unsigned char)e[-1])) *--e = '\0';
        if (n < max) parts[n] = p;
        n++;
        if (!c) break;
        p = c + 1;
    }
    return n;
}

static int parse_point(const char *piece, int need_time, ds_sig_point *pt, const char *form, char *err)
{
    const char *colon = strchr(piece, ':');
    char e2[DS_ERRLEN];
    if (!colon) {
        if (need_time)
            return ds_fail(err, "%s point '%s' has no time: expected TIME: VALUE, like 30: 0.02", form,
                           ds_clip(piece, 40));
        pt->t = -INFINITY;
        if (ds_parse_quantity(piece, &pt->v, e2)) return ds_fail(err, "%s value: %s", form, e2);
        return 0;
    }
    char *tt = ds_strndup(piece, (size_t)(colon - piece));
    int rc = ds_parse_time(tt, &pt->t, e2);
    free(tt);
    if (rc) return ds_fail(err, "%s point '%s': %s", form, ds_clip(piece, 40), e2);
    if (ds_parse_quantity(colon + 1, &pt->v, e2))
        return ds_fail(err, "%s point '%s': %s", form, ds_clip(piece, 40), e2);
    return 0;
}

#define MAX_PARTS 100000

static int parse_points(ds_sigspec *s, char **parts, size_t n, int first_untimed, char *err)
{
    for (size_t i = 0; i < n; i++) {
        ds_sig_point pt;
        if (!parts[i][0]) return ds_fail(err, "%s: item %zu is empty, expected TIME: VALUE", s->form, i + 1);
        if (parse_point(parts[i], !(first_untimed && i == 0), &pt, s->form, err)) return -1;
        if (first_untimed && i == 0 && strchr(parts[i], ':'))
            return ds_fail(err, "steps: the first item '%s' is the initial value, expected a value without a time",
                           ds_clip(parts[i], 40));
        *DS_PUSH(s->pts, s->n, s->cap) = pt;
    }
    return 0;
}

static int parse_sine(ds_sigspec *s, char **parts, size_t n, char *err)
{
    int have[4] = {0};
    static const char *const keys[4] = {"mean", "amplitude", "period", "phase"};
    for (size_t i = 0; i < n; i++) {
        char *eq = strchr(parts[i], '=');
        if (!eq)
            return ds_fail(
                err, "sine: '%s' is not KEY=VALUE, expected mean=, amplitude=, period=, phase=", ds_clip(parts[i], 40));
        *eq = '\0';
        char *key = parts[i], *val = eq + 1;
        char *ke = key + strlen(key);
        while (ke > key && ds_is_blank((unsigned char)ke[-1])) *--ke = '\0';
        int k = -1;
        for (int j = 0; j < 4; j++)
            if (strcmp(key, keys[j]) == 0) k = j;
        if (k < 0)
            return ds_fail(err, "sine: unknown key '%s', expected mean, amplitude, period or phase", ds_clip(key, 40));
        if (have[k]) return ds_fail(err, "sine: %s is given twice, expected it once", keys[k]);
        have[k] = 1;
        char e2[DS_ERRLEN];
        int rc = 0;
        if (k == 0)
            rc = ds_parse_quantity(val, &s->mean, e2);
        else if (k == 1)
            rc = ds_parse_quantity(val, &s->amplitude, e2);
        else if (k == 2)
            rc = ds_parse_time(val, &s->period, e2);
        else
            rc = parse_phase(val, &s->phase, e2);
        if (rc) return ds_fail(err, "sine %s: %s", keys[k], e2);
    }
    if (!have[1] || !have[2]) return ds_fail(err, "sine needs amplitude= and period= (mean= and phase= default to 0)");
    if (!(s->period > 0)) return ds_fail(err, "sine period=%g s, expected a positive time", s->period);
    /* 2 pi t / period must stay finite, or sin() gives NaN. */
    if (!isfinite(2 * M_PI / s->period))
        return ds_fail(err, "sine period=%g s is too short: expected at least %g s", s->period, 2 * M_PI / DBL_MAX * 2);
    return 0;
}

static int check_times(const ds_sigspec *s, int strict, char *err)
{
    for (size_t i = 1; i < s->n; i++) {
        double a = s->pts[i - 1].t, b = s->pts[i].t;
        if (b < a || (strict && b == a))
            return ds_fail(err, "%s: time %g s follows %g s, expected %s times", s->form, b, a,
                           strict ? "increasing" : "non-decreasing");
        if (i >= 2 && b == a && s->pts[i - 2].t == a)
            return ds_fail(err, "%s: time %g s appears three times, expected at most two (a jump)", s->form, b);
    }
    return 0;
}

int ds_sigspec_parse(const char *text, ds_sigspec *s, char *err)
{
    memset(s, 0, sizeof *s);
    while (ds_is_blank((unsigned char)*text)) text++;
    size_t wl = 0;
    while (text[wl] && ((text[wl] >= 'a' && text[wl] <= 'z') || (text[wl] >= 'A' && text[wl] <= 'Z'))) wl++;
    static const char *const forms[] = {"constant", "steps", "ramp", "table", "sine"};
    int form = -1;
    for (int i = 0; i < 5; i++)
        if (wl == strlen(forms[i]) && strncmp(text, forms[i], wl) == 0) form = i;
    if (form < 0) {
        /* A bare value is a constant. */
        s->form = "constant";
        ds_sig_point pt = {-INFINITY, {0, ""}};
        char e2[DS_ERRLEN];
        if (wl > 0 || ds_parse_quantity(text, &pt.v, e2))
            return ds_fail(err,
                           "input signal '%s': expected constant, steps, ramp, table or sine followed by its values",
                           ds_clip(text, 50));
        *DS_PUSH(s->pts, s->n, s->cap) = pt;
        return 0;
    }
    s->form = forms[form];
    char *rest = ds_strdup(text + wl);
    char **parts = ds_malloc(sizeof *parts * 64);
    size_t np = split_commas(rest, parts, 64);
    if (np > 64) {
        if (np > MAX_PARTS) {
            free(parts);
            free(rest);
            return ds_fail(err, "%s has %zu items, expected at most %d", s->form, np, MAX_PARTS);
        }
        free(parts);
        free(rest);
        rest = ds_strdup(text + wl);
        parts = ds_malloc(sizeof *parts * np);
        split_commas(rest, parts, np);
    }
    int rc = 0;
    if (np == 1 && !parts[0][0])
        rc = ds_fail(err, "%s has no values, expected some after the word %s", s->form, s->form);
    else if (form == 0) {
        s->kind = DS_SIG_TABLE;
        if (np != 1)
            rc = ds_fail(err, "constant takes one value, got %zu", np);
        else
            rc = parse_points(s, parts, 1, 1, err);
        if (!rc && strchr(parts[0], ':'))
            rc = ds_fail(err, "constant '%s': expected a value without a time", ds_clip(parts[0], 40));
    } else if (form == 1) {
        rc = parse_points(s, parts, np, 1, err) || check_times(s, 1, err);
        if (!rc && s->n >= 2 && !(s->pts[1].t > -INFINITY)) rc = ds_fail(err, "steps: a step needs a time");
    } else if (form == 2) {
        rc = parse_points(s, parts, np, 0, err) || check_times(s, 1, err);
        if (!rc && s->n < 2) rc = ds_fail(err, "ramp needs two points, TIME: VALUE, TIME: VALUE; got %zu", s->n);
    } else if (form == 3) {
        rc = parse_points(s, parts, np, 0, err) || check_times(s, 0, err);
    } else {
        s->kind = DS_SIG_SINE;
        rc = parse_sine(s, parts, np, err);
    }
    free(parts);
    free(rest);
    if (rc) ds_sigspec_free(s);
    return rc ? -1 : 0;
}

void ds_sigspec_free(ds_sigspec *s)
{
    free(s->pts);
    memset(s, 0, sizeof *s);
}

int ds_signal_from_spec(const model_description *md, const md_variable *v, const ds_sigspec *s, ds_signal *out,
                        char *err)
{
    memset(out, 0, sizeof *out);
    out->kind = s->kind;
    out->hold = v->type != MD_REAL || v->variability == MD_DISCRETE;
    char e2[DS_ERRLEN];
    if (s->kind == DS_SIG_SINE) {
        out->period = s->period;
        out->phase = s->phase;
        if (ds_quantity_to_value(md, v, &s->mean, &out->mean, e2) ||
            ds_quantity_to_value(md, v, &s->amplitude, &out->amplitude, e2))
            return ds_fail(err, "input '%s' sine: %s", v->name, e2);
        /* An amplitude in a unit with an offset (degC) converts as a difference. */
        ds_quantity zero = s->amplitude;
        zero.num = 0;
        double z;
        if (ds_quantity_to_value(md, v, &zero, &z, e2) == 0) out->amplitude -= z;
        return 0;
    }
    /* steps: initial value V0, then each step at T is a jump from the previous value. */
    int steps = strcmp(s->form, "steps") == 0;
    size_t n = steps ? (s->n > 1 ? 2 * (s->n - 1) : 1) : s->n;
    out->t = ds_malloc(n * sizeof *out->t);
    out->v = ds_malloc(n * sizeof *out->v);
    out->n = n;
    double *vals = ds_malloc(s->n * sizeof *vals);
    for (size_t i = 0; i < s->n; i++)
        if (ds_quantity_to_value(md, v, &s->pts[i].v, &vals[i], e2)) {
            free(vals);
            ds_signal_free(out);
            return ds_fail(err, "input '%s' %s: %s", v->name, s->form, e2);
        }
    if (steps && s->n > 1) {
        for (size_t i = 1; i < s->n; i++) {
            out->t[2 * (i - 1)] = out->t[2 * (i - 1) + 1] = s->pts[i].t;
            out->v[2 * (i - 1)] = vals[i - 1];
            out->v[2 * (i - 1) + 1] = vals[i];
        }
    } else {
        for (size_t i = 0; i < s->n; i++) {
            out->t[i] = s->n == 1 ? 0 : s->pts[i].t;
            out->v[i] = vals[i];
        }
    }
    free(vals);
    return 0;
}

void ds_signal_from_table(const double *t, const double *v, size_t n, size_t stride, int hold, ds_signal *out)
{
    memset(out, 0, sizeof *out);
    out->kind = DS_SIG_TABLE;
    out->hold = hold;
    out->n = n;
    out->t = ds_malloc((n ? n : 1) * sizeof *out->t);
    out->v = ds_malloc((n ? n : 1) * sizeof *out->v);
    for (size_t i = 0; i < n; i++) {
        out->t[i] = t[i * stride];
        out->v[i] = v[i * stride];
    }
}

double ds_signal_eval(const ds_signal *s, double t)
{
    if (s->kind == DS_SIG_SINE) {
        double arg = 2 * M_PI * t / s->period;
        /* a short period and a late t overflow the product; the fraction of a period is exact */
        if (!isfinite(arg)) arg = 2 * M_PI * (fmod(t, s->period) / s->period);
        return s->mean + s->amplitude * sin(arg + s->phase);
    }
    if (s->n == 0) return 0;
    if (s->n == 1 || t < s->t[0]) return s->v[0];
    /* i: the last point with t_i <= t (after a jump at t, its right-hand value). */
    size_t lo = 0, hi = s->n; /* invariant: t_lo <= t, t_hi > t (hi may be n) */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    if (lo == s->n - 1 || s->hold) return s->v[lo];
    double t0 = s->t[lo], t1 = s->t[lo + 1];
    double w0 = (t1 - t) / (t1 - t0);
    return w0 * s->v[lo] + (1 - w0) * s->v[lo + 1];
}

void ds_signal_free(ds_signal *s)
{
    free(s->t);
    free(s->v);
    memset(s, 0, sizeof *s);
}
