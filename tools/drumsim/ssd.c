/* SPDX-License-Identifier: BSD-2-Clause */
/* ssd.c: reads SystemStructure.ssd (see ssd.h). As for modelDescription.xml (model_description.c),
 * libxml2 parses without network access and a document with a DTD is refused before any
 * attribute is read. Elements are matched by their local name within the SSP 1.0 namespaces. */
#include "ssd.h"

#include "numparse.h"
#include "util.h"
#include "xml_doc.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <stdlib.h>
#include <string.h>

#define SSD_FILE_LIMIT (64u << 20)
/* Names are checked for uniqueness pairwise: a cap keeps a hostile file from costing n^2. */
#define SSD_MAX_ITEMS 4096
#define NS_SSD "http://ssp-standard.org/SSP1/SystemStructureDescription"
#define NS_SSC "http://ssp-standard.org/SSP1/SystemStructureCommon"
#define NS_SSV "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

static int is(const xmlNode *n, const char *ns, const char *name)
{
    return n && n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0 && n->ns && n->ns->href &&
           strcmp((const char *)n->ns->href, ns) == 0;
}

static long line_of(const xmlNode *n) { return (long)xmlGetLineNo(n); }

static char *attr(const xmlNode *n, const char *name)
{
    xmlChar *v = xmlGetNoNsProp(n, (const xmlChar *)name);
    if (!v) return NULL;
    char *s = ds_strdup((const char *)v);
    xmlFree(v);
    return s;
}

static int req(const xmlNode *n, const char *name, char **out, char *err)
{
    *out = attr(n, name);
    if (*out) return 0;
    return ds_fail(err, "SystemStructure.ssd line %ld: <%s> lacks the required attribute %s", line_of(n),
                   (const char *)n->name, name);
}

const char *ssd_kind_name(ssd_kind k)
{
    static const char *const n[] = {"input", "output", "inout", "parameter", "calculatedParameter"};
    return (unsigned)k < 5 ? n[k] : "?";
}

/* The type element of a connector or parameter: ssc:Real and its kin, or ssv:Real in a
 * parameter set. */
static int type_of(const xmlNode *n, md_type *t)
{
    static const struct {
        const char *name;
        md_type t;
    } types[] = {{"Real", MD_REAL},
                 {"Integer", MD_INTEGER},
                 {"Boolean", MD_BOOLEAN},
                 {"String", MD_STRING},
                 {"Enumeration", MD_ENUMERATION}};
    if (!n || n->type != XML_ELEMENT_NODE) return 0;
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (strcmp((const char *)n->name, types[i].name) == 0) return *t = types[i].t, 1;
    return 0;
}

static int read_connectors(const xmlNode *list, ssd_connector **items, size_t *n, size_t *cap, const char *owner,
                           char *err)
{
    for (const xmlNode *c = list->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        if (!is(c, NS_SSD, "Connector"))
            return ds_fail(err, "SystemStructure.ssd line %ld: <%s> in the Connectors of %s: expected ssd:Connector",
                           line_of(c), (const char *)c->name, owner);
        if (*n >= SSD_MAX_ITEMS)
            return ds_fail(err, "SystemStructure.ssd line %ld: %s has more than %d connectors", line_of(c), owner,
                           SSD_MAX_ITEMS);
        ssd_connector *k = DS_PUSH(*items, *n, *cap);
        memset(k, 0, sizeof *k);
        k->line = line_of(c);
        char *kind = NULL;
        if (req(c, "name", &k->name, err) || req(c, "kind", &kind, err)) return free(kind), -1;
        static const char *const kinds[] = {"input", "output", "inout", "parameter", "calculatedParameter"};
        int found = -1;
        for (int i = 0; i < 5; i++)
            if (strcmp(kind, kinds[i]) == 0) found = i;
        if (found < 0) {
            int rc = ds_fail(err,
                             "SystemStructure.ssd line %ld: connector '%s' of %s has kind=\"%s\": expected input, "
                             "output, inout, parameter or calculatedParameter",
                             k->line, ds_clip(k->name, 60), owner, ds_clip(kind, 40));
            free(kind);
            return rc;
        }
        free(kind);
        k->kind = (ssd_kind)found;
        /* The schema allows one type element; a second is ignored like any unknown content. */
        for (const xmlNode *t = c->children; t && !k->has_type; t = t->next)
            if (t->type == XML_ELEMENT_NODE && t->ns && t->ns->href && strcmp((const char *)t->ns->href, NS_SSC) == 0 &&
                type_of(t, &k->type)) {
                k->has_type = 1;
                k->unit = attr(t, "unit");
            }
        for (size_t i = 0; i + 1 < *n; i++)
            if (strcmp((*items)[i].name, k->name) == 0)
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: %s has two connectors named '%s' (the first on line "
                               "%ld): expected unique names",
                               k->line, owner, ds_clip(k->name, 60), (*items)[i].line);
    }
    return 0;
}

static int read_bindings(const xmlNode *pbs, ssd_component *comp, char *err)
{
    for (const xmlNode *b = pbs->children; b; b = b->next) {
        if (b->type != XML_ELEMENT_NODE) continue;
        char *src = attr(b, "source");
        if (src) {
            free(src);
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: a ParameterBinding of component '%s' refers to a "
                           "parameter file: expected the values inline (ssd:ParameterValues)",
                           line_of(b), comp->name);
        }
        for (const xmlNode *pv = b->children; pv; pv = pv->next) {
            if (!is(pv, NS_SSD, "ParameterValues")) continue;
            for (const xmlNode *ps = pv->children; ps; ps = ps->next) {
                if (!is(ps, NS_SSV, "ParameterSet")) continue;
                for (const xmlNode *pl = ps->children; pl; pl = pl->next) {
                    if (!is(pl, NS_SSV, "Parameters")) continue;
                    for (const xmlNode *p = pl->children; p; p = p->next) {
                        if (!is(p, NS_SSV, "Parameter")) continue;
                        if (comp->nparams >= SSD_MAX_ITEMS)
                            return ds_fail(err,
                                           "SystemStructure.ssd line %ld: component '%s' binds more than %d "
                                           "parameters",
                                           line_of(p), comp->name, SSD_MAX_ITEMS);
                        ssd_param *q = DS_PUSH(comp->params, comp->nparams, comp->cap_params);
                        memset(q, 0, sizeof *q);
                        q->line = line_of(p);
                        if (req(p, "name", &q->name, err)) return -1;
                        const xmlNode *t = p->children;
                        while (t && t->type != XML_ELEMENT_NODE) t = t->next;
                        if (!t || !type_of(t, &q->type))
                            return ds_fail(err,
                                           "SystemStructure.ssd line %ld: parameter '%s' of component '%s' has no "
                                           "value: expected ssv:Real, ssv:Integer, ssv:Boolean or ssv:String",
                                           q->line, ds_clip(q->name, 60), comp->name);
                        if (req(t, "value", &q->value, err)) return -1;
                    }
                }
            }
        }
    }
    return 0;
}

static int read_component(const xmlNode *n, ssd_system *s, char *err)
{
    if (s->ncomps >= SSD_MAX_ITEMS)
        return ds_fail(err, "SystemStructure.ssd line %ld: more than %d components", line_of(n), SSD_MAX_ITEMS);
    ssd_component *c = DS_PUSH(s->comps, s->ncomps, s->cap_comps);
    memset(c, 0, sizeof *c);
    c->line = line_of(n);
    if (req(n, "name", &c->name, err) || req(n, "source", &c->source, err)) return -1;
    char *type = attr(n, "type");
    if (type && strcmp(type, "application/x-fmu-sharedlibrary") != 0) {
        int rc = ds_fail(err,
                         "SystemStructure.ssd line %ld: component '%s' has type=\"%s\": expected "
                         "application/x-fmu-sharedlibrary (an FMU)",
                         c->line, ds_clip(c->name, 60), ds_clip(type, 60));
        free(type);
        return rc;
    }
    free(type);
    for (size_t i = 0; i + 1 < s->ncomps; i++)
        if (strcmp(s->comps[i].name, c->name) == 0)
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: two elements named '%s' (the first on line %ld): expected "
                           "unique names",
                           c->line, ds_clip(c->name, 60), s->comps[i].line);
    char *owner = ds_sprintf("component '%s'", ds_clip(c->name, 60));
    int rc = 0;
    for (const xmlNode *k = n->children; k && !rc; k = k->next) {
        if (is(k, NS_SSD, "Connectors"))
            rc = read_connectors(k, &c->conns, &c->nconns, &c->cap_conns, owner, err);
        else if (is(k, NS_SSD, "ParameterBindings"))
            rc = read_bindings(k, c, err);
    }
    free(owner);
    return rc;
}

static int read_elements(const xmlNode *els, ssd_system *s, char *err)
{
    for (const xmlNode *e = els->children; e; e = e->next) {
        if (e->type != XML_ELEMENT_NODE) continue;
        if (is(e, NS_SSD, "Component")) {
            if (read_component(e, s, err)) return -1;
        } else {
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: element <%s>: drumsim runs a flat system of FMU "
                           "components, expected ssd:Component (no nested ssd:System, no signal dictionaries)",
                           line_of(e), (const char *)e->name);
        }
    }
    return 0;
}

static int read_connections(const xmlNode *list, ssd_system *s, char *err)
{
    for (const xmlNode *c = list->children; c; c = c->next) {
        if (!is(c, NS_SSD, "Connection")) continue;
        if (s->nlinks >= SSD_MAX_ITEMS)
            return ds_fail(err, "SystemStructure.ssd line %ld: more than %d connections", line_of(c), SSD_MAX_ITEMS);
        ssd_connection *k = DS_PUSH(s->links, s->nlinks, s->cap_links);
        memset(k, 0, sizeof *k);
        k->line = line_of(c);
        k->start_elem = attr(c, "startElement");
        k->end_elem = attr(c, "endElement");
        if (req(c, "startConnector", &k->start_conn, err) || req(c, "endConnector", &k->end_conn, err)) return -1;
        for (const xmlNode *t = c->children; t; t = t->next)
            if (is(t, NS_SSC, "LinearTransformation") || is(t, NS_SSC, "BooleanMappingTransformation") ||
                is(t, NS_SSC, "IntegerMappingTransformation") || is(t, NS_SSC, "EnumerationMappingTransformation"))
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: connection %s.%s -> %s.%s has a %s: expected a plain "
                               "connection (drumsim applies no transformation)",
                               k->line, k->start_elem ? k->start_elem : "(system)", k->start_conn,
                               k->end_elem ? k->end_elem : "(system)", k->end_conn, (const char *)t->name);
    }
    return 0;
}

static int read_units(const xmlNode *list, ssd_system *s, char *err)
{
    static const char *const base[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
    for (const xmlNode *u = list->children; u; u = u->next) {
        if (!is(u, NS_SSC, "Unit")) continue;
        if (s->nunits >= SSD_MAX_ITEMS)
            return ds_fail(err, "SystemStructure.ssd line %ld: more than %d units", line_of(u), SSD_MAX_ITEMS);
        ssd_unit *x = DS_PUSH(s->units, s->nunits, s->cap_units);
        memset(x, 0, sizeof *x);
        x->factor = 1;
        x->line = line_of(u);
        if (req(u, "name", &x->name, err)) return -1;
        for (const xmlNode *b = u->children; b; b = b->next) {
            if (!is(b, NS_SSC, "BaseUnit")) continue;
            for (int i = 0; i < 8; i++) {
                char *v = attr(b, base[i]);
                long l = 0;
                int bad = v && (ds_parse_long(v, &l) || l < -1000 || l > 1000);
                if (bad) {
                    int rc = ds_fail(err,
                                     "SystemStructure.ssd line %ld: unit '%s': %s=\"%s\": expected a small integer "
                                     "exponent",
                                     x->line, ds_clip(x->name, 40), base[i], ds_clip(v, 40));
                    free(v);
                    return rc;
                }
                free(v);
                x->exponent[i] = (int)l;
            }
            const char *fo[2] = {"factor", "offset"};
            double *dst[2] = {&x->factor, &x->offset};
            for (int i = 0; i < 2; i++) {
                char *v = attr(b, fo[i]);
                if (v && ds_parse_double(v, dst[i], 0)) {
                    int rc =
                        ds_fail(err, "SystemStructure.ssd line %ld: unit '%s': %s=\"%s\": expected a finite number",
                                x->line, ds_clip(x->name, 40), fo[i], ds_clip(v, 40));
                    free(v);
                    return rc;
                }
                free(v);
            }
        }
        for (size_t i = 0; i + 1 < s->nunits; i++)
            if (strcmp(s->units[i].name, x->name) == 0)
                return ds_fail(err, "SystemStructure.ssd line %ld: unit '%s' is defined twice (first on line %ld)",
                               x->line, ds_clip(x->name, 40), s->units[i].line);
    }
    return 0;
}

static int read_experiment(const xmlNode *n, ssd_system *s, char *err)
{
    const char *names[2] = {"startTime", "stopTime"};
    double *dst[2] = {&s->start, &s->stop};
    int *has[2] = {&s->has_start, &s->has_stop};
    for (int i = 0; i < 2; i++) {
        char *v = attr(n, names[i]);
        if (!v) continue;
        int bad = ds_parse_double(v, dst[i], 0);
        if (bad) {
            int rc = ds_fail(err, "SystemStructure.ssd line %ld: DefaultExperiment %s=\"%s\": expected a finite time",
                             line_of(n), names[i], ds_clip(v, 40));
            free(v);
            return rc;
        }
        free(v);
        *has[i] = 1;
    }
    return 0;
}

/* Every connection names an element of the system (or none, for the system's connectors)
 * and a connector declared there. */
static int check_links(const ssd_system *s, char *err)
{
    for (size_t i = 0; i < s->nlinks; i++) {
        const ssd_connection *k = &s->links[i];
        const char *elems[2] = {k->start_elem, k->end_elem}, *conns[2] = {k->start_conn, k->end_conn};
        for (int e = 0; e < 2; e++) {
            const ssd_component *c = NULL;
            if (elems[e]) {
                c = ssd_find_component(s, elems[e]);
                if (!c)
                    return ds_fail(err,
                                   "SystemStructure.ssd line %ld: connection %s %s.%s: the system has no element "
                                   "'%s'",
                                   k->line, e ? "to" : "from", ds_clip(elems[e], 60), ds_clip(conns[e], 60),
                                   ds_clip(elems[e], 60));
            }
            if (!ssd_find_connector(s, c, conns[e]))
                return ds_fail(err, "SystemStructure.ssd line %ld: connection %s %s.%s: %s declares no connector '%s'",
                               k->line, e ? "to" : "from", elems[e] ? ds_clip(elems[e], 60) : s->name,
                               ds_clip(conns[e], 60), elems[e] ? "the component" : "the system", ds_clip(conns[e], 60));
        }
    }
    return 0;
}

static int read_root(const xmlNode *root, ssd_system *s, char *err)
{
    if (!is(root, NS_SSD, "SystemStructureDescription"))
        return ds_fail(err,
                       "SystemStructure.ssd line %ld: root element <%s>: expected ssd:SystemStructureDescription "
                       "in the namespace " NS_SSD,
                       root ? line_of(root) : 0L, root ? (const char *)root->name : "(none)");
    char *version = attr(root, "version");
    if (!version || strcmp(version, "1.0") != 0) {
        int rc = ds_fail(err, "SystemStructure.ssd line %ld: version=\"%s\": expected \"1.0\" (SSP 1.0)", line_of(root),
                         version ? ds_clip(version, 20) : "(none)");
        free(version);
        return rc;
    }
    free(version);
    const xmlNode *sys = NULL;
    for (const xmlNode *n = root->children; n; n = n->next) {
        if (is(n, NS_SSD, "System"))
            sys = n;
        else if (is(n, NS_SSD, "Units") && read_units(n, s, err))
            return -1;
        else if (is(n, NS_SSD, "DefaultExperiment") && read_experiment(n, s, err))
            return -1;
    }
    if (!sys) return ds_fail(err, "SystemStructure.ssd line %ld: no ssd:System element", line_of(root));
    if (req(sys, "name", &s->name, err)) return -1;
    char *owner = ds_sprintf("system '%s'", ds_clip(s->name, 60));
    int rc = 0;
    for (const xmlNode *n = sys->children; n && !rc; n = n->next) {
        if (is(n, NS_SSD, "Connectors"))
            rc = read_connectors(n, &s->conns, &s->nconns, &s->cap_conns, owner, err);
        else if (is(n, NS_SSD, "Elements"))
            rc = read_elements(n, s, err);
        else if (is(n, NS_SSD, "Connections"))
            rc = read_connections(n, s, err);
        else if (is(n, NS_SSD, "ParameterBindings"))
            rc = ds_fail(err,
                         "SystemStructure.ssd line %ld: parameter bindings on the system: expected them on each "
                         "component",
                         line_of(n));
    }
    free(owner);
    if (!rc && s->ncomps == 0) rc = ds_fail(err, "SystemStructure.ssd: system '%s' has no components", s->name);
    return rc ? rc : check_links(s, err);
}

int ssd_parse(const char *xml, size_t len, ssd_system *s, char *err)
{
    memset(s, 0, sizeof *s);
    if (len > SSD_FILE_LIMIT)
        return ds_fail(err, "SystemStructure.ssd is %zu bytes, expected at most %u", len, SSD_FILE_LIMIT);
    xmlDocPtr doc =
        ds_xml_read(xml, len, "SystemStructure.ssd", "an SSP 1.0 system structure", "SSP 1.0 files have no DTD", err);
    if (!doc) return -1;
    int rc = read_root(xmlDocGetRootElement(doc), s, err);
    xmlFreeDoc(doc);
    if (rc) ssd_free(s);
    return rc;
}

static void free_conns(ssd_connector *c, size_t n)
{
    for (size_t i = 0; i < n; i++) free(c[i].name), free(c[i].unit);
    free(c);
}

void ssd_free(ssd_system *s)
{
    free(s->name);
    free_conns(s->conns, s->nconns);
    for (size_t i = 0; i < s->ncomps; i++) {
        ssd_component *c = &s->comps[i];
        free(c->name), free(c->source);
        free_conns(c->conns, c->nconns);
        for (size_t j = 0; j < c->nparams; j++) free(c->params[j].name), free(c->params[j].value);
        free(c->params);
    }
    free(s->comps);
    for (size_t i = 0; i < s->nlinks; i++)
        free(s->links[i].start_elem), free(s->links[i].start_conn), free(s->links[i].end_elem),
            free(s->links[i].end_conn);
    free(s->links);
    for (size_t i = 0; i < s->nunits; i++) free(s->units[i].name);
    free(s->units);
    memset(s, 0, sizeof *s);
}

const ssd_component *ssd_find_component(const ssd_system *s, const char *name)
{
    for (size_t i = 0; i < s->ncomps; i++)
        if (strcmp(s->comps[i].name, name) == 0) return &s->comps[i];
    return NULL;
}

const ssd_connector *ssd_find_connector(const ssd_system *s, const ssd_component *comp, const char *name)
{
    const ssd_connector *c = comp ? comp->conns : s->conns;
    size_t n = comp ? comp->nconns : s->nconns;
    for (size_t i = 0; i < n; i++)
        if (strcmp(c[i].name, name) == 0) return &c[i];
    return NULL;
}

const ssd_unit *ssd_find_unit(const ssd_system *s, const char *name)
{
    for (size_t i = 0; i < s->nunits; i++)
        if (strcmp(s->units[i].name, name) == 0) return &s->units[i];
    return NULL;
}
