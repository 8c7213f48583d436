/* SPDX-License-Identifier: BSD-2-Clause */
/* model_description.c: reads modelDescription.xml into a model_description (see the header).
 * Parsing uses libxml2 without network access. A document with a DTD is refused before any
 * attribute is read: FMI 2.0 model descriptions have none, and xmlGetNoNsProp expands entity
 * references on every call, so a few internal entities used many times in an attribute would
 * cost time and memory far beyond the file's size. */
#include "model_description.h"

#include "numparse.h"
#include "util.h"
#include "xml_doc.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define MD_FILE_LIMIT (64u << 20) /* a model description larger than 64 MiB is refused */

typedef struct {
    model_description *md;
    char *err;
} reader;

static int is_elem(const xmlNode *n, const char *name)
{
    return n && n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

static const char *elem_name(const xmlNode *n) { return (const char *)n->name; }

/* The attribute's value as a fresh string, NULL when absent. */
static char *attr(const xmlNode *n, const char *name)
{
    xmlChar *v = xmlGetNoNsProp(n, (const xmlChar *)name);
    if (!v) return NULL;
    char *s = ds_strdup((const char *)v);
    xmlFree(v);
    return s;
}

static int fail_attr(reader *r, const xmlNode *n, const char *name, const char *value, const char *expected)
{
    return ds_fail(r->err, "modelDescription.xml line %ld: attribute %s=\"%s\" of <%s>: expected %s",
                   (long)xmlGetLineNo(n), name, ds_clip(value, 60), elem_name(n), expected);
}

static int req_attr(reader *r, const xmlNode *n, const char *name, char **out)
{
    *out = attr(n, name);
    if (*out) return 0;
    return ds_fail(r->err, "modelDescription.xml line %ld: <%s> lacks the required attribute %s", (long)xmlGetLineNo(n),
                   elem_name(n), name);
}

static int get_double(reader *r, const xmlNode *n, const char *name, int *has, double *out)
{
    char *s = attr(n, name);
    if (!s) return 0;
    double v;
    int rc = ds_parse_double(s, &v, 1);
    if (rc != 0)
        rc = fail_attr(r, n, name, s, "a number such as 0.5 or 1e-6");
    else {
        *out = v;
        if (has) *has = 1;
    }
    free(s);
    return rc;
}

static int get_long(reader *r, const xmlNode *n, const char *name, int *has, long *out)
{
    char *s = attr(n, name);
    if (!s) return 0;
    long v;
    int rc = ds_parse_long(s, &v);
    if (rc == 0 && (v < -2147483648L || v > 2147483647L)) rc = -1;
    if (rc != 0)
        rc = fail_attr(r, n, name, s, "a 32-bit integer");
    else {
        *out = v;
        if (has) *has = 1;
    }
    free(s);
    return rc;
}

static int get_uint(reader *r, const xmlNode *n, const char *name, int *has, unsigned *out)
{
    char *s = attr(n, name);
    if (!s) return 0;
    unsigned v;
    int rc = ds_parse_uint(s, &v);
    if (rc != 0)
        rc = fail_attr(r, n, name, s, "a non-negative integer below 2^32");
    else {
        *out = v;
        if (has) *has = 1;
    }
    free(s);
    return rc;
}

static int parse_bool_text(const char *s, int *out)
{
    while (ds_is_blank((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n && ds_is_blank((unsigned char)s[n - 1])) n--;
    if ((n == 4 && strncmp(s, "true", 4) == 0) || (n == 1 && s[0] == '1')) return *out = 1, 0;
    if ((n == 5 && strncmp(s, "false", 5) == 0) || (n == 1 && s[0] == '0')) return *out = 0, 0;
    return -1;
}

static int get_bool(reader *r, const xmlNode *n, const char *name, int *out)
{
    char *s = attr(n, name);
    if (!s) return 0;
    int rc = parse_bool_text(s, out);
    if (rc != 0) rc = fail_attr(r, n, name, s, "true or false");
    free(s);
    return rc;
}

/* An attribute whose value is one of words[]; *out is its index, unchanged when absent. */
static int get_enum(reader *r, const xmlNode *n, const char *name, const char *const *words, int nwords,
                    const char *expected, int *out, int *given)
{
    char *s = attr(n, name);
    if (!s) return 0;
    for (int i = 0; i < nwords; i++)
        if (strcmp(s, words[i]) == 0) {
            *out = i;
            if (given) *given = 1;
            free(s);
            return 0;
        }
    int rc = fail_attr(r, n, name, s, expected);
    free(s);
    return rc;
}

static const char *const type_words[] = {"Real", "Integer", "Boolean", "String", "Enumeration"};
static const char *const causality_words[] = {"parameter", "calculatedParameter", "input", "output",
                                              "local",     "independent"};
static const char *const variability_words[] = {"constant", "fixed", "tunable", "discrete", "continuous"};
static const char *const initial_words[] = {"", "exact", "approx", "calculated"};

const char *md_type_name(md_type t) { return type_words[t]; }
const char *md_causality_name(md_causality c) { return causality_words[c]; }
const char *md_variability_name(md_variability v) { return variability_words[v]; }
const char *md_initial_name(md_initial i) { return i == MD_INITIAL_NONE ? "(none)" : initial_words[i]; }

md_initial md_default_initial(md_causality c, md_variability v)
{
    switch (c) {
    case MD_PARAMETER: return (v == MD_FIXED || v == MD_TUNABLE) ? MD_EXACT : MD_INITIAL_NONE;
    case MD_CALCULATED_PARAMETER: return (v == MD_FIXED || v == MD_TUNABLE) ? MD_CALCULATED : MD_INITIAL_NONE;
    case MD_OUTPUT:
    case MD_LOCAL:
        if (v == MD_CONSTANT) return MD_EXACT;
        return MD_CALCULATED;
    default: return MD_INITIAL_NONE;
    }
}

static int type_of_elem(const xmlNode *n, md_type *t)
{
    for (int i = 0; i < 5; i++)
        if (is_elem(n, type_words[i])) return *t = (md_type)i, 1;
    return 0;
}

static int read_type_attrs(reader *r, const xmlNode *n, md_type t, md_type_attrs *a)
{
    if (t == MD_BOOLEAN || t == MD_STRING) return 0;
    a->quantity = attr(n, "quantity");
    if (t == MD_REAL) {
        a->unit = attr(n, "unit");
        a->display_unit = attr(n, "displayUnit");
        if (get_bool(r, n, "relativeQuantity", &a->relative_quantity) || get_bool(r, n, "unbounded", &a->unbounded) ||
            get_double(r, n, "min", &a->has_min, &a->min) || get_double(r, n, "max", &a->has_max, &a->max) ||
            get_double(r, n, "nominal", &a->has_nominal, &a->nominal))
            return -1;
        return 0;
    }
    long lo = 0, hi = 0;
    if (get_long(r, n, "min", &a->has_min, &lo) || get_long(r, n, "max", &a->has_max, &hi)) return -1;
    a->min = (double)lo;
    a->max = (double)hi;
    return 0;
}

static void free_type_attrs(md_type_attrs *a)
{
    free(a->quantity);
    free(a->unit);
    free(a->display_unit);
}

static int read_units(reader *r, const xmlNode *list)
{
    model_description *md = r->md;
    for (const xmlNode *n = list->children; n; n = n->next) {
        if (!is_elem(n, "Unit")) continue;
        md_unit *u = DS_PUSH(md->units, md->nunits, md->cap_units);
        memset(u, 0, sizeof *u);
        u->factor = 1.0;
        u->line = xmlGetLineNo(n);
        if (req_attr(r, n, "name", &u->name)) return -1;
        for (const xmlNode *c = n->children; c; c = c->next) {
            if (is_elem(c, "BaseUnit")) {
                static const char *const base[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
                u->has_base = 1;
                for (int i = 0; i < 8; i++) {
                    long e = 0;
                    if (get_long(r, c, base[i], NULL, &e)) return -1;
                    u->exponent[i] = (int)e;
                }
                if (get_double(r, c, "factor", NULL, &u->factor) || get_double(r, c, "offset", NULL, &u->offset))
                    return -1;
            } else if (is_elem(c, "DisplayUnit")) {
                md_display_unit *d = DS_PUSH(u->display, u->ndisplay, u->cap_display);
                memset(d, 0, sizeof *d);
                d->factor = 1.0;
                if (req_attr(r, c, "name", &d->name) || get_double(r, c, "factor", NULL, &d->factor) ||
                    get_double(r, c, "offset", NULL, &d->offset))
                    return -1;
            }
        }
    }
    return 0;
}

static int read_types(reader *r, const xmlNode *list)
{
    model_description *md = r->md;
    for (const xmlNode *n = list->children; n; n = n->next) {
        if (!is_elem(n, "SimpleType")) continue;
        md_simple_type *t = DS_PUSH(md->types, md->ntypes, md->cap_types);
        memset(t, 0, sizeof *t);
        t->line = xmlGetLineNo(n);
        if (req_attr(r, n, "name", &t->name)) return -1;
        t->description = attr(n, "description");
        const xmlNode *te = NULL;
        for (const xmlNode *c = n->children; c; c = c->next)
            if (c->type == XML_ELEMENT_NODE) {
                te = c;
                break;
            }
        if (!te || !type_of_elem(te, &t->type))
            return ds_fail(r->err,
                           "modelDescription.xml line %ld: <SimpleType name=\"%s\"> needs one of <Real>, <Integer>, "
                           "<Boolean>, <String>, <Enumeration>",
                           t->line, ds_clip(t->name, 60));
        if (read_type_attrs(r, te, t->type, &t->a)) return -1;
        if (t->type != MD_ENUMERATION) continue;
        for (const xmlNode *c = te->children; c; c = c->next) {
            if (!is_elem(c, "Item")) continue;
            md_item *it = DS_PUSH(t->items, t->nitems, t->cap_items);
            memset(it, 0, sizeof *it);
            int has = 0;
            if (req_attr(r, c, "name", &it->name) || get_long(r, c, "value", &has, &it->value)) return -1;
            it->description = attr(c, "description");
            if (!has)
                return ds_fail(r->err,
                               "modelDescription.xml line %ld: <Item name=\"%s\"> lacks the required attribute value",
                               (long)xmlGetLineNo(c), ds_clip(it->name, 60));
        }
    }
    return 0;
}

static int find_type_index(const model_description *md, const char *name)
{
    size_t at = ds_names_find(md->type_refs, md->ntype_refs, name);
    return at == (size_t)-1 ? -1 : (int)at;
}

static char *dup_or_null(const char *s) { return s ? ds_strdup(s) : NULL; }

static int read_start(reader *r, const xmlNode *te, md_variable *v)
{
    v->start = attr(te, "start");
    if (!v->start) return 0;
    long l;
    int b;
    switch (v->type) {
    case MD_REAL:
        if (ds_parse_double(v->start, &v->start_num, 1))
            return fail_attr(r, te, "start", v->start, "a number such as 0.5 or 1e-6");
        break;
    case MD_INTEGER:
    case MD_ENUMERATION:
        if (ds_parse_long(v->start, &l) || l < -2147483648L || l > 2147483647L)
            return fail_attr(r, te, "start", v->start, "a 32-bit integer");
        v->start_num = (double)l;
        break;
    case MD_BOOLEAN:
        if (parse_bool_text(v->start, &b)) return fail_attr(r, te, "start", v->start, "true or false");
        v->start_num = b;
        break;
    case MD_STRING: break;
    }
    return 0;
}

static int read_variable(reader *r, const xmlNode *n)
{
    model_description *md = r->md;
    md_variable *v = DS_PUSH(md->vars, md->nvars, md->cap_vars);
    memset(v, 0, sizeof *v);
    v->type_index = -1;
    v->line = xmlGetLineNo(n);
    int c = MD_LOCAL, var = MD_CONTINUOUS, ini = MD_INITIAL_NONE, has_vr = 0;
    if (req_attr(r, n, "name", &v->name) || get_uint(r, n, "valueReference", &has_vr, &v->vr)) return -1;
    if (!has_vr)
        return ds_fail(
            r->err,
            "modelDescription.xml line %ld: <ScalarVariable name=\"%s\"> lacks the required attribute valueReference",
            v->line, ds_clip(v->name, 60));
    v->description = attr(n, "description");
    if (get_enum(r, n, "causality", causality_words, 6,
                 "parameter, calculatedParameter, input, output, local or independent", &c, NULL) ||
        get_enum(r, n, "variability", variability_words, 5, "constant, fixed, tunable, discrete or continuous", &var,
                 NULL) ||
        get_enum(r, n, "initial", initial_words + 1, 3, "exact, approx or calculated", &ini, &v->initial_given))
        return -1;
    v->causality = (md_causality)c;
    v->variability = (md_variability)var;
    v->initial = v->initial_given ? (md_initial)(ini + 1) : md_default_initial(v->causality, v->variability);

    const xmlNode *te = NULL;
    int ntype = 0;
    for (const xmlNode *ch = n->children; ch; ch = ch->next) {
        md_type t;
        if (ch->type == XML_ELEMENT_NODE && type_of_elem(ch, &t)) {
            if (!ntype) {
                te = ch;
                v->type = t;
            }
            ntype++;
        }
    }
    if (ntype != 1)
        return ds_fail(
            r->err,
            "modelDescription.xml line %ld: <ScalarVariable name=\"%s\"> has %d type elements, expected exactly "
            "one of <Real>, <Integer>, <Boolean>, <String>, <Enumeration>",
            v->line, ds_clip(v->name, 60), ntype);
    /* The declared type's attributes first, then the variable's own ones over them. */
    v->declared_type = attr(te, "declaredType");
    if (v->declared_type) {
        v->type_index = find_type_index(md, v->declared_type);
        if (v->type_index >= 0 && md->types[v->type_index].type == v->type) {
            const md_type_attrs *d = &md->types[v->type_index].a;
            v->a = *d;
            v->a.quantity = dup_or_null(d->quantity);
            v->a.unit = dup_or_null(d->unit);
            v->a.display_unit = dup_or_null(d->display_unit);
        }
    }
    md_type_attrs own;
    memset(&own, 0, sizeof own);
    int rc = read_type_attrs(r, te, v->type, &own);
    if (rc == 0) {
        if (own.quantity) free(v->a.quantity), v->a.quantity = own.quantity, own.quantity = NULL;
        if (own.unit) free(v->a.unit), v->a.unit = own.unit, own.unit = NULL;
        if (own.display_unit) free(v->a.display_unit), v->a.display_unit = own.display_unit, own.display_unit = NULL;
        if (own.has_min) v->a.has_min = 1, v->a.min = own.min;
        if (own.has_max) v->a.has_max = 1, v->a.max = own.max;
        if (own.has_nominal) v->a.has_nominal = 1, v->a.nominal = own.nominal;
        if (own.relative_quantity) v->a.relative_quantity = 1;
        if (own.unbounded) v->a.unbounded = 1;
    }
    free_type_attrs(&own);
    if (rc) return -1;
    if (read_start(r, te, v)) return -1;
    if (v->type == MD_REAL) {
        int has_der = 0;
        if (get_uint(r, te, "derivative", &has_der, &v->derivative) || get_bool(r, te, "reinit", &v->reinit)) return -1;
        /* 0 stands for "no derivative" here, so a written 0 would pass unseen. */
        if (has_der && v->derivative == 0)
            return fail_attr(r, te, "derivative", "0", "a 1-based variable index (1 or more)");
    }
    return 0;
}

static int read_unknowns(reader *r, const xmlNode *list, md_unknown **arr, size_t *n, size_t *cap)
{
    for (const xmlNode *u = list->children; u; u = u->next) {
        if (!is_elem(u, "Unknown")) continue;
        md_unknown *k = DS_PUSH(*arr, *n, *cap);
        memset(k, 0, sizeof *k);
        k->line = xmlGetLineNo(u);
        int has = 0;
        if (get_uint(r, u, "index", &has, &k->index)) return -1;
        if (!has)
            return ds_fail(r->err,
                           "modelDescription.xml line %ld: <Unknown> in <%s> lacks the required attribute index",
                           k->line, elem_name(list));
        char *deps = attr(u, "dependencies");
        if (deps) {
            k->deps_given = 1;
            size_t capd = 0;
            char *save = NULL;
            for (char *tok = strtok_r(deps, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
                unsigned d;
                if (ds_parse_uint(tok, &d)) {
                    int rc = fail_attr(r, u, "dependencies", tok, "a list of 1-based variable indices like \"1 3\"");
                    free(deps);
                    return rc;
                }
                *DS_PUSH(k->deps, k->ndeps, capd) = d;
            }
            free(deps);
        }
        char *kinds = attr(u, "dependenciesKind");
        if (kinds) {
            k->kinds_given = 1;
            char *save = NULL;
            for (char *tok = strtok_r(kinds, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
                static const char *const words[] = {"dependent", "constant", "fixed", "tunable", "discrete"};
                int ok = 0;
                for (int i = 0; i < 5; i++) ok |= strcmp(tok, words[i]) == 0;
                if (!ok) {
                    int rc = fail_attr(r, u, "dependenciesKind", tok,
                                       "a list of dependent, constant, fixed, tunable or discrete");
                    free(kinds);
                    return rc;
                }
                k->nkinds++;
            }
            free(kinds);
        }
    }
    return 0;
}

static int read_interface(reader *r, const xmlNode *n, md_interface *f, int cs)
{
    f->present = 1;
    f->line = xmlGetLineNo(n);
    if (req_attr(r, n, "modelIdentifier", &f->model_identifier)) return -1;
    if (get_bool(r, n, "needsExecutionTool", &f->needs_execution_tool) ||
        get_bool(r, n, "canBeInstantiatedOnlyOncePerProcess", &f->can_be_instantiated_only_once) ||
        get_bool(r, n, "canNotUseMemoryManagementFunctions", &f->can_not_use_memory_management) ||
        get_bool(r, n, "canGetAndSetFMUstate", &f->can_get_and_set_state) ||
        get_bool(r, n, "canSerializeFMUstate", &f->can_serialize_state) ||
        get_bool(r, n, "providesDirectionalDerivative", &f->provides_directional_derivative))
        return -1;
    if (cs)
        return get_bool(r, n, "canHandleVariableCommunicationStepSize", &f->can_handle_variable_step) ||
               get_bool(r, n, "canInterpolateInputs", &f->can_interpolate_inputs) ||
               get_bool(r, n, "canRunAsynchronuously", &f->can_run_asynchronuously) ||
               get_uint(r, n, "maxOutputDerivativeOrder", NULL, &f->max_output_derivative_order);
    return get_bool(r, n, "completedIntegratorStepNotNeeded", &f->completed_integrator_step_not_needed);
}

static int cmp_long(const void *a, const void *b)
{
    long x = *(const long *)a, y = *(const long *)b;
    return x < y ? -1 : x > y;
}

static void index_names(model_description *md)
{
    md->unit_refs = ds_names_index(md->units, md->nunits, sizeof *md->units, offsetof(md_unit, name));
    md->var_refs = ds_names_index(md->vars, md->nvars, sizeof *md->vars, offsetof(md_variable, name));
    for (size_t i = 0; i < md->nunits; i++) {
        md_unit *u = &md->units[i];
        u->display_refs = ds_names_index(u->display, u->ndisplay, sizeof *u->display, offsetof(md_display_unit, name));
    }
    for (size_t i = 0; i < md->ntypes; i++) {
        md_simple_type *t = &md->types[i];
        if (!t->nitems) continue;
        t->sorted_values = ds_malloc(t->nitems * sizeof *t->sorted_values);
        for (size_t k = 0; k < t->nitems; k++) t->sorted_values[k] = t->items[k].value;
        qsort(t->sorted_values, t->nitems, sizeof *t->sorted_values, cmp_long);
        t->item_refs = ds_names_index(t->items, t->nitems, sizeof *t->items, offsetof(md_item, name));
    }
}

static int read_root(reader *r, const xmlNode *root)
{
    model_description *md = r->md;
    if (!is_elem(root, "fmiModelDescription"))
        return ds_fail(r->err, "modelDescription.xml line %ld: root element is <%s>, expected <fmiModelDescription>",
                       (long)xmlGetLineNo(root), root ? elem_name(root) : "(none)");
    if (req_attr(r, root, "fmiVersion", &md->fmi_version)) return -1;
    if (strcmp(md->fmi_version, "2.0") != 0)
        return ds_fail(r->err, "modelDescription.xml: fmiVersion=\"%s\", expected \"2.0\" (drumsim reads FMI 2.0 only)",
                       ds_clip(md->fmi_version, 40));
    if (req_attr(r, root, "modelName", &md->model_name) || req_attr(r, root, "guid", &md->guid)) return -1;
    md->description = attr(root, "description");
    md->author = attr(root, "author");
    md->version = attr(root, "version");
    md->copyright = attr(root, "copyright");
    md->license = attr(root, "license");
    md->generation_tool = attr(root, "generationTool");
    md->generation_date = attr(root, "generationDateAndTime");
    md->naming_convention = attr(root, "variableNamingConvention");
    if (get_uint(r, root, "numberOfEventIndicators", NULL, &md->number_of_event_indicators)) return -1;

    int have_vars = 0;
    /* The schema allows each of these once; a second one would silently replace (and leak) or
     * extend the first. */
    static const char *const single[] = {"CoSimulation",  "ModelExchange",     "UnitDefinitions", "TypeDefinitions",
                                         "LogCategories", "DefaultExperiment", "ModelVariables",  "ModelStructure"};
    long first_line[sizeof single / sizeof single[0]] = {0};
    for (const xmlNode *n = root->children; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        for (size_t k = 0; k < sizeof single / sizeof single[0]; k++) {
            if (!is_elem(n, single[k])) continue;
            if (first_line[k])
                return ds_fail(
                    r->err,
                    "modelDescription.xml line %ld: a second <%s> (the first is on line %ld): expected at most one",
                    (long)xmlGetLineNo(n), single[k], first_line[k]);
            first_line[k] = xmlGetLineNo(n) > 0 ? xmlGetLineNo(n) : 1;
        }
        if (is_elem(n, "CoSimulation")) {
            if (read_interface(r, n, &md->cs, 1)) return -1;
        } else if (is_elem(n, "ModelExchange")) {
            if (read_interface(r, n, &md->me, 0)) return -1;
        } else if (is_elem(n, "UnitDefinitions")) {
            if (read_units(r, n)) return -1;
        } else if (is_elem(n, "TypeDefinitions")) {
            if (read_types(r, n)) return -1;
            md->type_refs = ds_names_index(md->types, md->ntypes, sizeof *md->types, offsetof(md_simple_type, name));
            md->ntype_refs = md->ntypes;
        } else if (is_elem(n, "LogCategories")) {
            for (const xmlNode *c = n->children; c; c = c->next) {
                if (!is_elem(c, "Category")) continue;
                char *name;
                if (req_attr(r, c, "name", &name)) return -1;
                *DS_PUSH(md->log_categories, md->nlog_categories, md->cap_log) = name;
            }
        } else if (is_elem(n, "DefaultExperiment")) {
            md->de.present = 1;
            if (get_double(r, n, "startTime", &md->de.has_start, &md->de.start) ||
                get_double(r, n, "stopTime", &md->de.has_stop, &md->de.stop) ||
                get_double(r, n, "tolerance", &md->de.has_tolerance, &md->de.tolerance) ||
                get_double(r, n, "stepSize", &md->de.has_step, &md->de.step))
                return -1;
        } else if (is_elem(n, "ModelVariables")) {
            have_vars = 1;
            md->line_model_variables = xmlGetLineNo(n);
            for (const xmlNode *c = n->children; c; c = c->next)
                if (is_elem(c, "ScalarVariable") && read_variable(r, c)) return -1;
        } else if (is_elem(n, "ModelStructure")) {
            md->has_model_structure = 1;
            md->line_model_structure = xmlGetLineNo(n);
            for (const xmlNode *c = n->children; c; c = c->next) {
                if (is_elem(c, "Outputs")) {
                    if (read_unknowns(r, c, &md->outputs, &md->noutputs, &md->cap_o)) return -1;
                } else if (is_elem(c, "Derivatives")) {
                    if (read_unknowns(r, c, &md->derivatives, &md->nderivatives, &md->cap_d)) return -1;
                } else if (is_elem(c, "InitialUnknowns")) {
                    if (read_unknowns(r, c, &md->initial_unknowns, &md->ninitial_unknowns, &md->cap_i)) return -1;
                }
            }
        }
    }
    index_names(md);
    if (!have_vars)
        return ds_fail(r->err, "modelDescription.xml: element <ModelVariables> is missing (FMI 2.0 requires it)");
    if (!md->has_model_structure)
        return ds_fail(r->err, "modelDescription.xml: element <ModelStructure> is missing (FMI 2.0 requires it after "
                               "<ModelVariables>)");
    return 0;
}

int md_parse(const char *xml, size_t len, model_description *md, char *err)
{
    memset(md, 0, sizeof *md);
    if (len > MD_FILE_LIMIT)
        return ds_fail(err, "modelDescription.xml is %zu bytes, expected at most %u", len, MD_FILE_LIMIT);
    xmlDocPtr doc = ds_xml_read(xml, len, "modelDescription.xml", "a well-formed FMI 2.0 model description",
                                "FMI 2.0 model descriptions have no DTD and no entity declarations", err);
    if (!doc) return -1;
    reader r = {md, err};
    int rc = read_root(&r, xmlDocGetRootElement(doc));
    xmlFreeDoc(doc);
    if (rc) md_free(md);
    return rc;
}

int md_parse_file(const char *path, model_description *md, char *err)
{
    char *buf;
    size_t len;
    memset(md, 0, sizeof *md);
    if (ds_read_file(path, MD_FILE_LIMIT, &buf, &len, err)) return -1;
    int rc = md_parse(buf, len, md, err);
    free(buf);
    return rc;
}

void md_free(model_description *md)
{
    char **strs[] = {&md->fmi_version,
                     &md->model_name,
                     &md->guid,
                     &md->description,
                     &md->author,
                     &md->version,
                     &md->copyright,
                     &md->license,
                     &md->generation_tool,
                     &md->generation_date,
                     &md->naming_convention,
                     &md->cs.model_identifier,
                     &md->me.model_identifier};
    for (size_t i = 0; i < sizeof strs / sizeof strs[0]; i++) free(*strs[i]);
    for (size_t i = 0; i < md->nunits; i++) {
        md_unit *u = &md->units[i];
        for (size_t k = 0; k < u->ndisplay; k++) free(u->display[k].name);
        free(u->display);
        free(u->display_refs);
        free(u->name);
    }
    free(md->units);
    for (size_t i = 0; i < md->ntypes; i++) {
        md_simple_type *t = &md->types[i];
        for (size_t k = 0; k < t->nitems; k++) free(t->items[k].name), free(t->items[k].description);
        free(t->items);
        free(t->sorted_values);
        free(t->item_refs);
        free(t->name);
        free(t->description);
        free_type_attrs(&t->a);
    }
    free(md->types);
    free(md->unit_refs);
    free(md->type_refs);
    free(md->var_refs);
    for (size_t i = 0; i < md->nlog_categories; i++) free(md->log_categories[i]);
    free(md->log_categories);
    for (size_t i = 0; i < md->nvars; i++) {
        md_variable *v = &md->vars[i];
        free(v->name);
        free(v->description);
        free(v->declared_type);
        free(v->start);
        free_type_attrs(&v->a);
    }
    free(md->vars);
    md_unknown *lists[] = {md->outputs, md->derivatives, md->initial_unknowns};
    size_t counts[] = {md->noutputs, md->nderivatives, md->ninitial_unknowns};
    for (int l = 0; l < 3; l++) {
        for (size_t i = 0; i < counts[l]; i++) free(lists[l][i].deps);
        free(lists[l]);
    }
    memset(md, 0, sizeof *md);
}

/* md_parse sorts every name list (index_names); an empty list has no refs and finds nothing. */
const md_variable *md_find(const model_description *md, const char *name)
{
    const size_t at = ds_names_find(md->var_refs, md->nvars, name);
    return at == (size_t)-1 ? NULL : &md->vars[at];
}

const md_unit *md_find_unit(const model_description *md, const char *name)
{
    const size_t at = name ? ds_names_find(md->unit_refs, md->nunits, name) : (size_t)-1;
    return at == (size_t)-1 ? NULL : &md->units[at];
}

const md_display_unit *md_find_display_unit(const md_unit *u, const char *name)
{
    const size_t at = u && name ? ds_names_find(u->display_refs, u->ndisplay, name) : (size_t)-1;
    return at == (size_t)-1 ? NULL : &u->display[at];
}

int md_enum_has_value(const md_simple_type *t, long value)
{
    return t->nitems && bsearch(&value, t->sorted_values, t->nitems, sizeof value, cmp_long) != NULL;
}

const md_item *md_enum_find_item(const md_simple_type *t, const char *name)
{
    const size_t at = ds_names_find(t->item_refs, t->nitems, name);
    return at == (size_t)-1 ? NULL : &t->items[at];
}

const md_simple_type *md_var_type(const model_description *md, const md_variable *v)
{
    return v->type_index >= 0 ? &md->types[v->type_index] : NULL;
}
