/* SPDX-License-Identifier: BSD-2-Clause */
/* validate.c: see validate.h. The combination tables follow the FMI 2.0 standard, section 2.2.7. */
#include "validate.h"

#include "util.h"

#include <glob.h>
#include <libxml/parser.h>
#include <libxml/xmlschemas.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define ERR(ess, line, ...) ds_diag_add(d, DS_ERROR, ess, line, __VA_ARGS__)
#define WARN(line, ...) ds_diag_add(d, DS_WARNING, 0, line, __VA_ARGS__)

/* Integer and Enumeration variables share fmi2GetInteger/fmi2SetInteger, hence one space. */
static int vr_space(md_type t) { return t == MD_ENUMERATION ? MD_INTEGER : (int)t; }
static const char *vr_space_name(md_type t)
{
    static const char *const n[] = {"Real", "Integer/Enumeration", "Boolean", "String"};
    return n[vr_space(t)];
}

/* The sorts order pointers into md->vars, so each comparison has what it needs without a
 * context (qsort has no context argument, and a static one would make validation
 * non-reentrant); equal keys keep document order, the order of the pointers. */
static int cmp_order(const md_variable *x, const md_variable *y) { return x < y ? -1 : x > y; }

static int cmp_vr(const void *a, const void *b)
{
    const md_variable *x = *(const md_variable *const *)a, *y = *(const md_variable *const *)b;
    int sx = vr_space(x->type), sy = vr_space(y->type);
    if (sx != sy) return sx < sy ? -1 : 1;
    if (x->vr != y->vr) return x->vr < y->vr ? -1 : 1;
    return cmp_order(x, y);
}

static int cmp_name(const void *a, const void *b)
{
    const md_variable *x = *(const md_variable *const *)a, *y = *(const md_variable *const *)b;
    int c = strcmp(x->name, y->name);
    return c ? c : cmp_order(x, y);
}

static void check_unique(const model_description *md, ds_diag *d)
{
    size_t n = md->nvars;
    if (!n) return;
    const md_variable **ix = ds_malloc(n * sizeof *ix);
    for (size_t i = 0; i < n; i++) ix[i] = &md->vars[i];
    qsort(ix, n, sizeof *ix, cmp_name);
    for (size_t i = 1; i < n; i++) {
        const md_variable *a = ix[i - 1], *b = ix[i];
        if (strcmp(a->name, b->name) == 0)
            ERR(1, b->line,
                "variable name '%s' (line %ld) is already used by the variable on line %ld: expected unique names",
                ds_clip(b->name, 60), b->line, a->line);
    }
    for (size_t i = 0; i < n; i++) ix[i] = &md->vars[i];
    qsort(ix, n, sizeof *ix, cmp_vr);
    for (size_t i = 1; i < n; i++) {
        const md_variable *a = ix[i - 1], *b = ix[i];
        if (vr_space(a->type) == vr_space(b->type) && a->vr == b->vr)
            ERR(1, b->line,
                "valueReference %u of %s variable '%s' (line %ld) is already used by '%s' (line %ld): expected unique "
                "value references per type (drumsim accepts no aliases)",
                b->vr, vr_space_name(b->type), ds_clip(b->name, 60), b->line, ds_clip(a->name, 60), a->line);
    }
    free(ix);
}

/* A NaN or infinite factor, offset or bound makes every conversion and range check that uses it
 * meaningless (a NaN factor turned --set x0=5mm into NaN): essential, so that run refuses too. */
static void check_finite(ds_diag *d, long line, const char *what, const char *attr, double x)
{
    if (!isfinite(x)) ERR(1, line, "%s: %s=%g, expected a finite number", what, attr, x);
}

/* An infinite bound on its own side (min=-INF, max=INF) is a valid xs:double that means "no
 * bound" and compares correctly; NaN, or infinity on the wrong side, is an error. */
static void check_finite_bounds(ds_diag *d, long line, const char *what, const md_type_attrs *a)
{
    if (a->has_min && a->min != -INFINITY) check_finite(d, line, what, "min", a->min);
    if (a->has_max && a->max != INFINITY) check_finite(d, line, what, "max", a->max);
    if (a->has_nominal) check_finite(d, line, what, "nominal", a->nominal);
}

/* Whether causality c with variability v is one of the standard's legal combinations. */
static const char *combination_problem(md_causality c, md_variability v)
{
    switch (c) {
    case MD_PARAMETER:
    case MD_CALCULATED_PARAMETER: return (v == MD_FIXED || v == MD_TUNABLE) ? NULL : "parameters are fixed or tunable";
    case MD_INPUT: return (v == MD_DISCRETE || v == MD_CONTINUOUS) ? NULL : "inputs are discrete or continuous";
    case MD_OUTPUT:
        return (v == MD_CONSTANT || v == MD_DISCRETE || v == MD_CONTINUOUS)
                   ? NULL
                   : "outputs are constant, discrete or continuous";
    case MD_LOCAL: return NULL;
    case MD_INDEPENDENT: return v == MD_CONTINUOUS ? NULL : "the independent variable is continuous";
    }
    return NULL;
}

/* The initial values allowed for a legal combination; a bit per md_initial. */
static unsigned allowed_initials(md_causality c, md_variability v)
{
    const unsigned E = 1u << MD_EXACT, A = 1u << MD_APPROX, C = 1u << MD_CALCULATED;
    switch (c) {
    case MD_PARAMETER: return E;
    case MD_CALCULATED_PARAMETER: return A | C;
    case MD_INPUT:
    case MD_INDEPENDENT: return 0;
    case MD_OUTPUT: return v == MD_CONSTANT ? E : (E | A | C);
    case MD_LOCAL:
        if (v == MD_CONSTANT) return E;
        if (v == MD_FIXED || v == MD_TUNABLE) return A | C;
        return E | A | C;
    }
    return 0;
}

static void check_variable(const model_description *md, const md_variable *v, ds_diag *d)
{
    const char *nm = ds_clip(v->name, 60);
    const char *problem = combination_problem(v->causality, v->variability);
    if (problem) {
        ERR(0, v->line, "variable '%s' (line %ld): causality=\"%s\" with variability=\"%s\" is not allowed (%s)", nm,
            v->line, md_causality_name(v->causality), md_variability_name(v->variability), problem);
    } else if (v->initial_given) {
        unsigned ok = allowed_initials(v->causality, v->variability);
        if (!(ok & (1u << v->initial))) {
            char list[64] = "";
            for (int i = MD_EXACT; i <= MD_CALCULATED; i++)
                if (ok & (1u << i))
                    snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", list[0] ? ", " : "",
                             md_initial_name((md_initial)i));
            ERR(0, v->line,
                "variable '%s' (line %ld): initial=\"%s\" is not allowed for causality=\"%s\", variability=\"%s\" (expected %s)",
                nm, v->line, md_initial_name(v->initial), md_causality_name(v->causality),
                md_variability_name(v->variability), list[0] ? list : "no initial attribute");
        }
    }
    if (v->variability == MD_CONTINUOUS && v->type != MD_REAL)
        ERR(0, v->line,
            "variable '%s' (line %ld) is %s with variability=\"continuous\" (the default): only Real variables "
            "may be continuous, expected discrete, fixed, tunable or constant",
            nm, v->line, md_type_name(v->type));
    if (v->causality == MD_INDEPENDENT && v->type != MD_REAL)
        ERR(0, v->line, "independent variable '%s' (line %ld) is %s, expected Real", nm, v->line,
            md_type_name(v->type));

    int needs_start = v->initial == MD_EXACT || v->initial == MD_APPROX || v->causality == MD_INPUT ||
                      v->causality == MD_PARAMETER || v->variability == MD_CONSTANT;
    if (needs_start && !v->start)
        ERR(0, v->line,
            "variable '%s' (line %ld, causality=\"%s\", initial=\"%s\") has no start value: expected a start attribute",
            nm, v->line, md_causality_name(v->causality), md_initial_name(v->initial));
    if (v->start && v->initial == MD_CALCULATED)
        ERR(0, v->line,
            "variable '%s' (line %ld) has initial=\"calculated\" and a start value: expected no start attribute", nm,
            v->line);
    if (v->start && v->causality == MD_INDEPENDENT)
        ERR(0, v->line, "independent variable '%s' (line %ld) has a start value: expected none", nm, v->line);

    const md_type_attrs *a = &v->a;
    char what[120];
    snprintf(what, sizeof what, "variable '%s' (line %ld)", nm, v->line);
    check_finite_bounds(d, v->line, what, a);
    if (v->start && v->type == MD_REAL && isnan(v->start_num))
        ERR(0, v->line, "variable '%s' (line %ld): start=%s, expected a number (not NaN)", nm, v->line,
            ds_clip(v->start, 30));
    if (a->has_min && a->has_max && a->min > a->max)
        ERR(0, v->line, "variable '%s' (line %ld): min=%.17g exceeds max=%.17g, expected min <= max", nm, v->line,
            a->min, a->max);
    if (v->start && v->type != MD_STRING && v->type != MD_BOOLEAN) {
        if (a->has_min && v->start_num < a->min)
            ERR(0, v->line, "variable '%s' (line %ld): start=%.17g is below min=%.17g", nm, v->line, v->start_num,
                a->min);
        if (a->has_max && v->start_num > a->max)
            ERR(0, v->line, "variable '%s' (line %ld): start=%.17g is above max=%.17g", nm, v->line, v->start_num,
                a->max);
    }

    if (v->declared_type) {
        const md_simple_type *t = v->type_index >= 0 ? &md->types[v->type_index] : NULL;
        if (!t)
            ERR(1, v->line, "variable '%s' (line %ld): declaredType \"%s\" is not defined in <TypeDefinitions>", nm,
                v->line, ds_clip(v->declared_type, 60));
        else if (t->type != v->type)
            ERR(1, v->line, "variable '%s' (line %ld) is %s but its declaredType \"%s\" is %s: expected the same type",
                nm, v->line, md_type_name(v->type), t->name, md_type_name(t->type));
        else if (v->type == MD_ENUMERATION && v->start) {
            if (!md_enum_has_value(t, (long)v->start_num)) /* read_start checked the 32-bit range */
                ERR(0, v->line, "variable '%s' (line %ld): start=%s is not a value of enumeration \"%s\"", nm, v->line,
                    ds_clip(v->start, 30), t->name);
        }
    } else if (v->type == MD_ENUMERATION) {
        ERR(1, v->line,
            "Enumeration variable '%s' (line %ld) has no declaredType: expected the name of an enumeration type", nm,
            v->line);
    }

    if (v->type == MD_REAL && v->a.unit) {
        const md_unit *u = md_find_unit(md, v->a.unit);
        if (!u)
            ERR(0, v->line, "variable '%s' (line %ld): unit \"%s\" is not declared in <UnitDefinitions>", nm, v->line,
                ds_clip(v->a.unit, 40));
        else if (v->a.display_unit) {
            if (!md_find_display_unit(u, v->a.display_unit))
                ERR(0, v->line, "variable '%s' (line %ld): displayUnit \"%s\" is not a <DisplayUnit> of unit \"%s\"",
                    nm, v->line, ds_clip(v->a.display_unit, 40), u->name);
        }
    } else if (v->type == MD_REAL && v->a.display_unit) {
        ERR(0, v->line, "variable '%s' (line %ld) has displayUnit \"%s\" but no unit: expected a unit too", nm, v->line,
            ds_clip(v->a.display_unit, 40));
    }

    if (v->derivative) {
        if (v->derivative > md->nvars)
            ERR(0, v->line, "variable '%s' (line %ld): derivative=%u is not a variable index (expected 1..%zu)", nm,
                v->line, v->derivative, md->nvars);
        else if (md->vars[v->derivative - 1].type != MD_REAL)
            ERR(0, v->line, "variable '%s' (line %ld): derivative=%u names %s variable '%s', expected a Real one", nm,
                v->line, v->derivative, md_type_name(md->vars[v->derivative - 1].type),
                ds_clip(md->vars[v->derivative - 1].name, 60));
    }
}

/* The later of two neighbours in refs (sorted by name, then position) with the same name: the
 * duplicates, each found once, in O(n log n). Returns how many refs the caller got back in dup. */
static size_t duplicates(const ds_name_ref *refs, size_t n, size_t *dup)
{
    size_t k = 0;
    for (size_t i = 1; i < n; i++)
        if (strcmp(refs[i - 1].name, refs[i].name) == 0) dup[k++] = refs[i].at;
    return k;
}

static int cmp_size(const void *a, const void *b)
{
    size_t x = *(const size_t *)a, y = *(const size_t *)b;
    return x < y ? -1 : x > y;
}

/* Positions of the elements whose name an earlier one has, ascending (document order). */
static size_t find_duplicates(const void *base, size_t n, size_t stride, size_t name_offset, size_t **out)
{
    *out = NULL;
    if (n < 2) return 0;
    ds_name_ref *refs = ds_names_index(base, n, stride, name_offset);
    *out = ds_malloc(n * sizeof **out);
    size_t k = duplicates(refs, n, *out);
    free(refs);
    qsort(*out, k, sizeof **out, cmp_size);
    return k;
}

typedef struct {
    long value;
    size_t at;
} value_ref;

static int cmp_value_ref(const void *a, const void *b)
{
    const value_ref *x = a, *y = b;
    if (x->value != y->value) return x->value < y->value ? -1 : 1;
    return x->at < y->at ? -1 : x->at > y->at;
}

static void check_items(const md_simple_type *t, ds_diag *d)
{
    if (!t->nitems) {
        ERR(0, t->line, "enumeration type \"%s\" (line %ld) has no <Item>: expected at least one", ds_clip(t->name, 40),
            t->line);
        return;
    }
    size_t *dup, k = find_duplicates(t->items, t->nitems, sizeof *t->items, offsetof(md_item, name), &dup);
    for (size_t i = 0; i < k; i++)
        ERR(0, t->line, "enumeration type \"%s\" (line %ld): item name \"%s\" is used twice", ds_clip(t->name, 40),
            t->line, ds_clip(t->items[dup[i]].name, 40));
    free(dup);
    value_ref *vals = ds_malloc(t->nitems * sizeof *vals);
    for (size_t i = 0; i < t->nitems; i++) vals[i].value = t->items[i].value, vals[i].at = i;
    qsort(vals, t->nitems, sizeof *vals, cmp_value_ref);
    for (size_t i = 1; i < t->nitems; i++)
        if (vals[i - 1].value == vals[i].value)
            ERR(0, t->line, "enumeration type \"%s\" (line %ld): item value %ld is used twice", ds_clip(t->name, 40),
                t->line, vals[i].value);
    free(vals);
}

static void check_units_and_types(const model_description *md, ds_diag *d)
{
    size_t *dup, k = find_duplicates(md->units, md->nunits, sizeof *md->units, offsetof(md_unit, name), &dup);
    for (size_t i = 0; i < k; i++) {
        const md_unit *u = &md->units[dup[i]];
        ERR(0, u->line, "unit \"%s\" (line %ld) is declared twice: expected unique unit names", ds_clip(u->name, 40),
            u->line);
    }
    free(dup);
    for (size_t i = 0; i < md->nunits; i++) {
        const md_unit *u = &md->units[i];
        char what[200];
        snprintf(what, sizeof what, "unit \"%s\" (line %ld): BaseUnit", ds_clip(u->name, 40), u->line);
        check_finite(d, u->line, what, "factor", u->factor);
        check_finite(d, u->line, what, "offset", u->offset);
        if (u->has_base && u->factor == 0)
            ERR(0, u->line, "unit \"%s\" (line %ld): BaseUnit factor=0, expected a non-zero factor",
                ds_clip(u->name, 40), u->line);
        for (size_t j = 0; j < u->ndisplay; j++) {
            const md_display_unit *du = &u->display[j];
            snprintf(what, sizeof what, "unit \"%s\" (line %ld): DisplayUnit \"%s\"", ds_clip(u->name, 40), u->line,
                     ds_clip(du->name, 40));
            check_finite(d, u->line, what, "factor", du->factor);
            check_finite(d, u->line, what, "offset", du->offset);
            if (du->factor == 0)
                ERR(0, u->line, "unit \"%s\" (line %ld): DisplayUnit \"%s\" has factor=0, expected a non-zero factor",
                    ds_clip(u->name, 40), u->line, ds_clip(du->name, 40));
        }
        k = find_duplicates(u->display, u->ndisplay, sizeof *u->display, offsetof(md_display_unit, name), &dup);
        for (size_t j = 0; j < k; j++)
            ERR(0, u->line, "unit \"%s\" (line %ld): DisplayUnit \"%s\" is declared twice", ds_clip(u->name, 40),
                u->line, ds_clip(u->display[dup[j]].name, 40));
        free(dup);
    }
    k = find_duplicates(md->types, md->ntypes, sizeof *md->types, offsetof(md_simple_type, name), &dup);
    for (size_t i = 0; i < k; i++) {
        const md_simple_type *t = &md->types[dup[i]];
        ERR(1, t->line, "type \"%s\" (line %ld) is defined twice: expected unique type names", ds_clip(t->name, 40),
            t->line);
    }
    free(dup);
    for (size_t i = 0; i < md->ntypes; i++) {
        const md_simple_type *t = &md->types[i];
        char what[120];
        snprintf(what, sizeof what, "type \"%s\" (line %ld)", ds_clip(t->name, 40), t->line);
        check_finite_bounds(d, t->line, what, &t->a);
        if (t->type == MD_REAL && t->a.unit && !md_find_unit(md, t->a.unit))
            ERR(0, t->line, "type \"%s\" (line %ld): unit \"%s\" is not declared in <UnitDefinitions>",
                ds_clip(t->name, 40), t->line, ds_clip(t->a.unit, 40));
        if (t->type == MD_ENUMERATION) check_items(t, d);
    }
}

/* Checks one ModelStructure list; marks[] gets 1 for each variable (0-based) listed.
 * deps_known: the list's dependencies may name only inputs and continuous states. */
static void check_list(const model_description *md, const char *what, const md_unknown *u, size_t n,
                       unsigned char *marks, int deps_known, ds_diag *d)
{
    unsigned prev = 0;
    for (size_t i = 0; i < n; i++) {
        const md_unknown *k = &u[i];
        if (k->index < 1 || k->index > md->nvars) {
            ERR(1, k->line, "ModelStructure/%s line %ld: index=%u is not a variable index (expected 1..%zu)", what,
                k->line, k->index, md->nvars);
            continue;
        }
        if (marks[k->index - 1])
            ERR(0, k->line, "ModelStructure/%s line %ld: index=%u ('%s') is listed twice, expected once", what, k->line,
                k->index, ds_clip(md->vars[k->index - 1].name, 60));
        else if (k->index < prev)
            WARN(k->line, "ModelStructure/%s line %ld: index=%u follows index=%u, expected ascending order", what,
                 k->line, k->index, prev);
        marks[k->index - 1] = 1;
        prev = k->index;
        for (size_t j = 0; j < k->ndeps; j++)
            if (k->deps[j] < 1 || k->deps[j] > md->nvars)
                ERR(0, k->line, "ModelStructure/%s line %ld: dependency %u is not a variable index (expected 1..%zu)",
                    what, k->line, k->deps[j], md->nvars);
        /* FMI 2.0 section 2.2.8: an output or a derivative depends directly only on inputs and
         * continuous states; the rest of its value comes through the state. */
        if (deps_known)
            for (size_t j = 0; j < k->ndeps; j++) {
                const unsigned dj = k->deps[j];
                if (dj < 1 || dj > md->nvars || md->vars[dj - 1].causality == MD_INPUT) continue;
                int is_state = 0;
                for (size_t v = 0; v < md->nvars && !is_state; v++) is_state = md->vars[v].derivative == dj;
                if (!is_state)
                    ERR(0, k->line,
                        "ModelStructure/%s line %ld: index=%u ('%s') depends on '%s' (index %u), which is "
                        "neither an input nor a continuous state: expected only those",
                        what, k->line, k->index, ds_clip(md->vars[k->index - 1].name, 60),
                        ds_clip(md->vars[dj - 1].name, 60), dj);
            }
        if (k->kinds_given && !k->deps_given)
            ERR(0, k->line, "ModelStructure/%s line %ld: dependenciesKind without dependencies", what, k->line);
        else if (k->kinds_given && k->nkinds != k->ndeps)
            ERR(0, k->line, "ModelStructure/%s line %ld: %zu dependenciesKind for %zu dependencies, expected as many",
                what, k->line, k->nkinds, k->ndeps);
    }
}

static void check_structure(const model_description *md, ds_diag *d)
{
    size_t n = md->nvars;
    unsigned char *out = ds_calloc(n + 1, 1), *der = ds_calloc(n + 1, 1), *ini = ds_calloc(n + 1, 1);
    check_list(md, "Outputs", md->outputs, md->noutputs, out, 1, d);
    check_list(md, "Derivatives", md->derivatives, md->nderivatives, der, 1, d);
    check_list(md, "InitialUnknowns", md->initial_unknowns, md->ninitial_unknowns, ini, 0, d);
    unsigned char *expect_ini = ds_calloc(n + 1, 1);
    for (size_t i = 0; i < n; i++) {
        const md_variable *v = &md->vars[i];
        int is_out = v->causality == MD_OUTPUT;
        if (is_out && !out[i])
            ERR(0, md->line_model_structure,
                "output '%s' (line %ld) is missing from ModelStructure/Outputs: expected every output listed",
                ds_clip(v->name, 60), v->line);
        if (!is_out && out[i])
            ERR(0, md->line_model_structure,
                "ModelStructure/Outputs lists '%s' (line %ld), whose causality is \"%s\": expected outputs only",
                ds_clip(v->name, 60), v->line, md_causality_name(v->causality));
        if (der[i] && !v->derivative)
            ERR(0, md->line_model_structure,
                "ModelStructure/Derivatives lists '%s' (line %ld), which has no derivative attribute",
                ds_clip(v->name, 60), v->line);
        if (is_out && (v->initial == MD_APPROX || v->initial == MD_CALCULATED)) expect_ini[i] = 1;
        if (v->causality == MD_CALCULATED_PARAMETER) expect_ini[i] = 1;
        if (der[i]) {
            if (v->initial == MD_APPROX || v->initial == MD_CALCULATED) expect_ini[i] = 1;
            unsigned s = v->derivative;
            if (s >= 1 && s <= n) {
                const md_variable *st = &md->vars[s - 1];
                if (st->initial == MD_APPROX || st->initial == MD_CALCULATED) expect_ini[s - 1] = 1;
            }
        }
    }
    for (size_t i = 0; i < n; i++) {
        const md_variable *v = &md->vars[i];
        if (expect_ini[i] && !ini[i])
            ERR(0, md->line_model_structure,
                "'%s' (line %ld, causality=\"%s\", initial=\"%s\") is missing from ModelStructure/InitialUnknowns",
                ds_clip(v->name, 60), v->line, md_causality_name(v->causality), md_initial_name(v->initial));
        if (!expect_ini[i] && ini[i])
            ERR(0, md->line_model_structure,
                "ModelStructure/InitialUnknowns lists '%s' (line %ld, causality=\"%s\", initial=\"%s\"), "
                "expected only outputs and states with initial approx or calculated and calculated parameters",
                ds_clip(v->name, 60), v->line, md_causality_name(v->causality), md_initial_name(v->initial));
    }
    free(out);
    free(der);
    free(ini);
    free(expect_ini);
}

static int is_c_identifier(const char *s)
{
    if (!s || !*s || (*s >= '0' && *s <= '9')) return 0;
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '_')) return 0;
    return 1;
}

void ds_validate_rules(const model_description *md, ds_diag *d)
{
    if (!md->cs.present && !md->me.present)
        ERR(0, 0, "neither <CoSimulation> nor <ModelExchange> is present: expected at least one");
    const md_interface *ifs[2] = {&md->cs, &md->me};
    for (int i = 0; i < 2; i++)
        if (ifs[i]->present && !is_c_identifier(ifs[i]->model_identifier))
            ERR(1, ifs[i]->line, "<%s> line %ld: modelIdentifier=\"%s\" is not a C identifier (letters, digits, _)",
                i ? "ModelExchange" : "CoSimulation", ifs[i]->line, ds_clip(ifs[i]->model_identifier, 60));
    if (!md->guid[0]) WARN(0, "guid is empty: expected a unique identifier of this model description");
    check_unique(md, d);
    size_t nind = 0;
    for (size_t i = 0; i < md->nvars; i++) {
        check_variable(md, &md->vars[i], d);
        nind += md->vars[i].causality == MD_INDEPENDENT;
    }
    if (nind > 1) ERR(0, 0, "%zu variables have causality=\"independent\", expected at most one", nind);
    check_units_and_types(md, d);
    check_structure(md, d);
    if (md->de.has_start && md->de.has_stop && !(md->de.stop > md->de.start))
        ERR(0, 0, "DefaultExperiment: stopTime=%.17g is not after startTime=%.17g", md->de.stop, md->de.start);
    if (md->de.has_tolerance && !(md->de.tolerance > 0 && isfinite(md->de.tolerance)))
        ERR(0, 0, "DefaultExperiment: tolerance=%.17g, expected a positive finite number", md->de.tolerance);
    if (md->de.has_step && !(md->de.step > 0 && isfinite(md->de.step)))
        ERR(0, 0, "DefaultExperiment: stepSize=%.17g, expected a positive finite number", md->de.step);
}

/* ---- XSD ---- */

static void collect_schema_error(void *ctx, xmlErrorPtr e)
{
    ds_diag *d = ctx;
    if (!e || !e->message) return;
    char msg[400];
    snprintf(msg, sizeof msg, "%s", e->message);
    size_t n = strlen(msg);
    while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
    if (d->n < 200)
        ds_diag_add(d, e->level == XML_ERR_WARNING ? DS_WARNING : DS_ERROR, 0, e->line, "XSD line %d: %s", e->line,
                    msg);
}

static void ignore_error(void *ctx, xmlErrorPtr e)
{
    (void)ctx;
    (void)e;
}

int ds_validate_xsd(const char *xml, size_t len, const char *xsd_dir, ds_diag *d, char *err)
{
    char *path = ds_sprintf("%s/fmi2ModelDescription.xsd", xsd_dir);
    if (access(path, R_OK) != 0) {
        int rc = ds_fail(err, "no fmi2ModelDescription.xsd in '%s': expected the FMI 2.0 schema folder", xsd_dir);
        free(path);
        return rc;
    }
    xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(path);
    free(path);
    if (!pc) return ds_fail(err, "libxml2 cannot read the schema in '%s'", xsd_dir);
    xmlSchemaSetParserStructuredErrors(pc, ignore_error, NULL);
    xmlSchemaPtr schema = xmlSchemaParse(pc);
    xmlSchemaFreeParserCtxt(pc);
    if (!schema) return ds_fail(err, "the schema in '%s' does not load (expected the FMI 2.0 XSD files)", xsd_dir);
    int rc = 0;
    xmlDocPtr doc = len <= 2147483647u ? xmlReadMemory(xml, (int)len, "modelDescription.xml", NULL,
                                                       XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING)
                                       : NULL;
    if (!doc)
        rc = ds_fail(err, "modelDescription.xml is not well-formed XML");
    else {
        xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema);
        xmlSchemaSetValidStructuredErrors(vc, collect_schema_error, d);
        int r = xmlSchemaValidateDoc(vc, doc);
        if (r < 0)
            rc = ds_fail(err, "libxml2 could not run the schema validation (internal error %d)", r);
        else if (r > 0 && !ds_diag_count(d, DS_ERROR))
            ds_diag_add(d, DS_ERROR, 0, 0, "XSD: modelDescription.xml does not conform to the FMI 2.0 schema");
        xmlSchemaFreeValidCtxt(vc);
        xmlFreeDoc(doc);
    }
    xmlSchemaFree(schema);
    return rc;
}

static char *glob_first(const char *pattern)
{
    glob_t g;
    char *found = NULL;
    if (glob(pattern, 0, NULL, &g) == 0 && g.gl_pathc > 0) found = ds_strdup(g.gl_pathv[0]);
    globfree(&g);
    return found;
}

static char *schema_in_venv(const char *venv)
{
    if (!venv || !*venv) return NULL;
    char *pat = ds_sprintf("%s/lib/python3*/site-packages/fmpy/schema/fmi2/fmi2ModelDescription.xsd", venv);
    char *f = glob_first(pat);
    free(pat);
    if (!f) return NULL;
    char *slash = strrchr(f, '/');
    *slash = '\0';
    return f;
}

char *ds_find_xsd_dir(void)
{
    const char *env = getenv("DRUMSIM_XSD_DIR");
    if (env && *env) return ds_strdup(env);
    char *f = schema_in_venv(getenv("VIRTUAL_ENV"));
#ifdef DRUMSIM_VENV
    if (!f) f = schema_in_venv(DRUMSIM_VENV);
#endif
    return f;
}
