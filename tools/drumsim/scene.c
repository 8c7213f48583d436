/* SPDX-License-Identifier: BSD-2-Clause */
/* scene.c: the scene reader (see scene.h). Hand-written parser, fuzzed by tests/drumsim/fuzz. */
#include "scene.h"

#include "numparse.h"
#include "util.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SCENE_FILE_LIMIT (16u << 20)

enum { SEC_NONE, SEC_RUN, SEC_PARAMETERS, SEC_INPUT };

/* Cuts a '#' comment that is not inside double quotes. */
static size_t strip_comment(const char *s, size_t n)
{
    int quoted = 0;
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '\\' && quoted && i + 1 < n)
            i++;
        else if (s[i] == '"')
            quoted = !quoted;
        else if (s[i] == '#' && !quoted)
            return i;
    }
    return n;
}

/* "text" with \" and \\ escapes, or the value as it is. */
static int unquote(const char *v, char **out, const char *where, char *err)
{
    size_t n = strlen(v);
    if (n == 0 || v[0] != '"') {
        *out = ds_strdup(v);
        return 0;
    }
    char *o = ds_malloc(n);
    size_t k = 0, i = 1;
    for (; i < n && v[i] != '"'; i++) {
        if (v[i] == '\\' && i + 1 < n) i++;
        o[k++] = v[i];
    }
    if (i >= n || i != n - 1) {
        free(o);
        return ds_fail(err, "%s: the quoted value %s is not closed or has text after it, expected \"...\"", where,
                       ds_clip(v, 40));
    }
    o[k] = '\0';
    *out = o;
    return 0;
}

static int set_number(double *dst, int *has, const char *key, const char *val, const char *where, int is_time,
                      char *err)
{
    char e2[DS_ERRLEN];
    if (*has) return ds_fail(err, "%s: %s is given twice, expected it once", where, key);
    if (is_time) {
        if (ds_parse_time(val, dst, e2)) return ds_fail(err, "%s: %s: %s", where, key, e2);
    } else if (ds_parse_double(val, dst, 0)) {
        return ds_fail(err, "%s: %s = '%s' is not a number, expected a decimal like 1e-6", where, key,
                       ds_clip(val, 40));
    }
    *has = 1;
    return 0;
}

int ds_scene_add_outputs(ds_scene *sc, const char *list, const char *what, char *err)
{
    const char *p = list;
    for (;;) {
        const char *c = strchr(p, ',');
        size_t n = c ? (size_t)(c - p) : strlen(p);
        char *name = ds_trim_dup(p, n);
        if (!name[0]) {
            free(name);
            return ds_fail(err, "%s: an empty name in the output list '%s', expected NAME, NAME, ...", what,
                           ds_clip(list, 60));
        }
        *DS_PUSH(sc->outputs, sc->noutputs, sc->cap_outputs) = name;
        if (!c) break;
        p = c + 1;
    }
    return 0;
}

static int run_key(ds_scene *sc, const char *key, const char *val, const char *where, char *err)
{
    if (strcmp(key, "start_time") == 0) return set_number(&sc->start_time, &sc->has_start, key, val, where, 1, err);
    if (strcmp(key, "stop_time") == 0) return set_number(&sc->stop_time, &sc->has_stop, key, val, where, 1, err);
    if (strcmp(key, "step") == 0) return set_number(&sc->step, &sc->has_step, key, val, where, 1, err);
    if (strcmp(key, "output_interval") == 0)
        return set_number(&sc->output_interval, &sc->has_output_interval, key, val, where, 1, err);
    if (strcmp(key, "tolerance") == 0) return set_number(&sc->tolerance, &sc->has_tolerance, key, val, where, 0, err);
    if (strcmp(key, "refine") == 0) return set_number(&sc->refine, &sc->has_refine, key, val, where, 1, err);
    if (strcmp(key, "outputs") == 0) {
        if (sc->noutputs) return ds_fail(err, "%s: outputs is given twice, expected it once", where);
        return ds_scene_add_outputs(sc, val, where, err);
    }
    if (strcmp(key, "input_file") == 0 || strcmp(key, "description") == 0 || strcmp(key, "refine_on") == 0) {
        char **dst = key[0] == 'i' ? &sc->input_file : key[0] == 'd' ? &sc->description : &sc->refine_on;
        if (*dst) return ds_fail(err, "%s: %s is given twice, expected it once", where, key);
        return unquote(val, dst, where, err);
    }
    return ds_fail(err,
                   "%s: unknown key '%s' in [run], expected start_time, stop_time, step, output_interval, tolerance, "
                   "refine, refine_on, outputs, input_file or description",
                   where, ds_clip(key, 40));
}

static int parse_line(ds_scene *sc, int *section, const char *s, size_t n, const char *what, long line, char *err)
{
    char where[300];
    snprintf(where, sizeof where, "%s line %ld", what, line);
    if (s[0] == '[') {
        if (s[n - 1] != ']')
            return ds_fail(err, "%s: section header '%s' lacks ']', expected [run], [parameters] or [input]", where,
                           ds_clip(s, 40));
        char *name = ds_trim_dup(s + 1, n - 2);
        int sec = strcmp(name, "run") == 0          ? SEC_RUN
                  : strcmp(name, "parameters") == 0 ? SEC_PARAMETERS
                  : strcmp(name, "input") == 0      ? SEC_INPUT
                                                    : SEC_NONE;
        int rc = sec == SEC_NONE ? ds_fail(err, "%s: unknown section [%s], expected [run], [parameters] or [input]",
                                           where, ds_clip(name, 40))
                                 : 0;
        free(name);
        *section = sec;
        return rc;
    }
    const char *eq = memchr(s, '=', n);
    if (!eq) return ds_fail(err, "%s: '%s' is not KEY = VALUE", where, ds_clip(s, 40));
    char *key = ds_trim_dup(s, (size_t)(eq - s));
    char *val = ds_trim_dup(eq + 1, n - (size_t)(eq + 1 - s));
    int rc = 0;
    if (!key[0])
        rc = ds_fail(err, "%s: '%s' has no name before '='", where, ds_clip(s, 40));
    else if (!val[0])
        rc = ds_fail(err, "%s: '%s' has no value after '='", where, ds_clip(key, 40));
    else if (*section == SEC_NONE)
        rc = ds_fail(err, "%s: '%s' comes before any section, expected [run], [parameters] or [input] first", where,
                     ds_clip(key, 40));
    else if (*section == SEC_RUN)
        rc = run_key(sc, key, val, where, err);
    else if (*section == SEC_PARAMETERS) {
        char *v = NULL;
        rc = unquote(val, &v, where, err);
        if (!rc) {
            ds_assign *a = DS_PUSH(sc->params, sc->nparams, sc->cap_params);
            a->name = key;
            a->value = v;
            a->origin = ds_strdup(where);
            key = NULL;
        }
    } else {
        ds_sigspec sig;
        char e2[DS_ERRLEN];
        if (ds_sigspec_parse(val, &sig, e2)) rc = ds_fail(err, "%s: input '%s': %s", where, ds_clip(key, 40), e2);
        if (!rc) {
            ds_input_spec *in = DS_PUSH(sc->inputs, sc->ninputs, sc->cap_inputs);
            in->name = key;
            in->sig = sig;
            in->origin = ds_strdup(where);
            key = NULL;
        }
    }
    free(key);
    free(val);
    return rc;
}

/* The first name given twice, in file order: (size_t)-1 when none, else its second position and,
 * in *first, its first. Sorted names make it O(n log n); comparing each new line with all the
 * earlier ones was quadratic (120000 parameters took 108 s). */
static size_t first_repeat(const void *base, size_t n, size_t stride, size_t name_offset, size_t *first)
{
    ds_name_ref *refs = ds_names_index(base, n, stride, name_offset);
    size_t best = (size_t)-1;
    for (size_t i = 1; i < n; i++)
        if (strcmp(refs[i - 1].name, refs[i].name) == 0 && refs[i].at < best)
            best = refs[i].at, *first = refs[i - 1].at;
    free(refs);
    return best;
}

static int check_repeats(const ds_scene *sc, char *err)
{
    size_t a, b = first_repeat(sc->params, sc->nparams, sizeof *sc->params, offsetof(ds_assign, name), &a);
    if (b != (size_t)-1)
        return ds_fail(err, "%s: parameter '%s' is set twice (first at %s), expected once", sc->params[b].origin,
                       ds_clip(sc->params[b].name, 40), sc->params[a].origin);
    b = first_repeat(sc->inputs, sc->ninputs, sizeof *sc->inputs, offsetof(ds_input_spec, name), &a);
    if (b != (size_t)-1)
        return ds_fail(err, "%s: input '%s' is given twice (first at %s), expected once", sc->inputs[b].origin,
                       ds_clip(sc->inputs[b].name, 40), sc->inputs[a].origin);
    return 0;
}

int ds_scene_parse(const char *text, size_t len, const char *what, ds_scene *sc, char *err)
{
    memset(sc, 0, sizeof *sc);
    if (memchr(text, '\0', len)) return ds_fail(err, "%s holds a NUL byte, expected a text file", what);
    int section = SEC_NONE, rc = 0;
    long line = 0;
    size_t pos = 0;
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
        pos = 3;
    while (pos < len && !rc) {
        size_t end = pos;
        while (end < len && text[end] != '\n') end++;
        const char *s = text + pos;
        size_t n = strip_comment(s, end - pos);
        pos = end + 1;
        line++;
        while (n && ds_is_blank((unsigned char)*s)) s++, n--;
        while (n && ds_is_blank((unsigned char)s[n - 1])) n--;
        if (!n) continue;
        char *copy = ds_strndup(s, n);
        rc = parse_line(sc, &section, copy, n, what, line, err);
        free(copy);
    }
    if (!rc) rc = check_repeats(sc, err);
    if (!rc && sc->has_start && sc->has_stop && !(sc->stop_time > sc->start_time))
        rc = ds_fail(err, "%s: stop_time = %g s is not after start_time = %g s", what, sc->stop_time, sc->start_time);
    if (!rc && sc->has_step && !(sc->step > 0))
        rc = ds_fail(err, "%s: step = %g s, expected a positive time", what, sc->step);
    if (!rc && sc->has_output_interval && !(sc->output_interval > 0))
        rc = ds_fail(err, "%s: output_interval = %g s, expected a positive time", what, sc->output_interval);
    if (!rc && sc->has_refine && !(sc->refine > 0))
        rc = ds_fail(err, "%s: refine = %g s, expected a positive time", what, sc->refine);
    if (!rc && sc->has_tolerance && !(sc->tolerance > 0))
        rc = ds_fail(err, "%s: tolerance = %g, expected a positive number", what, sc->tolerance);
    if (rc) ds_scene_free(sc);
    return rc;
}

int ds_scene_read(const char *path, ds_scene *sc, char *err)
{
    char *buf;
    size_t len;
    memset(sc, 0, sizeof *sc);
    if (ds_read_file(path, SCENE_FILE_LIMIT, &buf, &len, err)) return -1;
    int rc = ds_scene_parse(buf, len, path, sc, err);
    free(buf);
    if (rc) return rc;
    sc->path = ds_strdup(path);
    const char *slash = strrchr(path, '/');
    sc->dir = slash ? ds_strndup(path, (size_t)(slash - path) + (slash == path)) : ds_strdup(".");
    return 0;
}

void ds_scene_free(ds_scene *sc)
{
    free(sc->path);
    free(sc->dir);
    for (size_t i = 0; i < sc->noutputs; i++) free(sc->outputs[i]);
    free(sc->outputs);
    free(sc->input_file);
    free(sc->description);
    free(sc->refine_on);
    for (size_t i = 0; i < sc->nparams; i++)
        free(sc->params[i].name), free(sc->params[i].value), free(sc->params[i].origin);
    free(sc->params);
    for (size_t i = 0; i < sc->ninputs; i++) {
        free(sc->inputs[i].name);
        free(sc->inputs[i].origin);
        ds_sigspec_free(&sc->inputs[i].sig);
    }
    free(sc->inputs);
    memset(sc, 0, sizeof *sc);
}

char *ds_scene_path(const ds_scene *sc, const char *file)
{
    if (file[0] == '/' || !sc->dir) return ds_strdup(file);
    return ds_sprintf("%s/%s", sc->dir, file);
}

int ds_scene_add_set(ds_scene *sc, const char *arg, char *err)
{
    const char *eq = strchr(arg, '=');
    if (!eq) return ds_fail(err, "--set '%s': expected NAME=VALUE, like W=31mm", ds_clip(arg, 60));
    char *name = ds_trim_dup(arg, (size_t)(eq - arg));
    char *val = ds_trim_dup(eq + 1, strlen(eq + 1));
    if (!name[0] || !val[0]) {
        free(name);
        free(val);
        return ds_fail(err, "--set '%s': expected NAME=VALUE with both parts, like W=31mm", ds_clip(arg, 60));
    }
    ds_assign *a = DS_PUSH(sc->params, sc->nparams, sc->cap_params);
    a->name = name;
    a->value = val;
    a->origin = ds_strdup("--set");
    return 0;
}
