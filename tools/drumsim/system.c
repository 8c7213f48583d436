/* SPDX-License-Identifier: BSD-2-Clause */
/* system.c: see system.h. The dependency graphs have one node per port; an edge runs along
 * each connection and, inside a component, from an input to each output that depends on it
 * directly: ModelStructure/Outputs for the steps, ModelStructure/InitialUnknowns for the start
 * (FMI 2.0 section 2.2.8: an Unknown without a dependencies attribute depends on every input). */
#include "system.h"

#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SSD_LIMIT (64u << 20)

const ssd_connector *ds_port_connector(const ds_system *s, ds_port p)
{
    return p.comp < 0 ? &s->ssd.conns[p.conn] : &s->comps[p.comp].sc->conns[p.conn];
}

const md_variable *ds_port_var(const ds_system *s, ds_port p)
{
    return p.comp < 0 ? s->sys_vars[p.conn] : s->comps[p.comp].vars[p.conn];
}

const char *ds_port_name(const ds_system *s, ds_port p)
{
    static char buf[4][300];
    static int k;
    k = (k + 1) & 3;
    if (p.comp < 0)
        snprintf(buf[k], sizeof buf[k], "%s", ds_clip(s->ssd.conns[p.conn].name, 120));
    else
        snprintf(buf[k], sizeof buf[k], "%s.%s", ds_clip(s->comps[p.comp].sc->name, 80),
                 ds_clip(s->comps[p.comp].sc->conns[p.conn].name, 120));
    return buf[k];
}

/* A unit's definition, from the SSD's Units or else the FMU's UnitDefinitions. */
typedef struct {
    int known;
    int exponent[8];
    double factor, offset;
} unit_def;

static unit_def unit_of(const ds_system *s, const model_description *md, const char *name)
{
    unit_def d = {0, {0}, 1, 0};
    const ssd_unit *u = ssd_find_unit(&s->ssd, name);
    if (u) {
        d.known = 1, memcpy(d.exponent, u->exponent, sizeof d.exponent), d.factor = u->factor, d.offset = u->offset;
        return d;
    }
    const md_unit *m = md ? md_find_unit(md, name) : NULL;
    if (m && m->has_base)
        d.known = 1, memcpy(d.exponent, m->exponent, sizeof d.exponent), d.factor = m->factor, d.offset = m->offset;
    return d;
}

/* Whether two unit names mean the same unit: the same name, or definitions that agree. */
static int same_unit(const ds_system *s, const model_description *ma, const char *a, const model_description *mb,
                     const char *b)
{
    if (!a || !b) return !a && !b;
    if (strcmp(a, b) == 0) return 1;
    unit_def x = unit_of(s, ma, a), y = unit_of(s, mb, b);
    return x.known && y.known && memcmp(x.exponent, y.exponent, sizeof x.exponent) == 0 && x.factor == y.factor &&
           x.offset == y.offset;
}

static const char *unit_text(const char *u) { return u ? u : "no unit"; }

static const model_description *port_md(const ds_system *s, ds_port p)
{
    return p.comp < 0 ? NULL : &s->comps[p.comp].f.md;
}

static md_type port_type(const ds_system *s, ds_port p)
{
    const ssd_connector *c = ds_port_connector(s, p);
    const md_variable *v = ds_port_var(s, p);
    return c->has_type ? c->type : v ? v->type : MD_REAL;
}

static const char *port_unit(const ds_system *s, ds_port p)
{
    const ssd_connector *c = ds_port_connector(s, p);
    const md_variable *v = ds_port_var(s, p);
    return c->unit ? c->unit : v ? v->a.unit : NULL;
}

static int open_components(ds_system *s, char *err)
{
    s->comps = ds_calloc(s->ssd.ncomps ? s->ssd.ncomps : 1, sizeof *s->comps);
    s->ncomps = s->ssd.ncomps;
    for (size_t i = 0; i < s->ncomps; i++) {
        ds_sys_comp *c = &s->comps[i];
        c->sc = &s->ssd.comps[i];
        char e2[DS_ERRLEN];
        if (fmu_archive_check_name(c->sc->source, e2))
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: component '%s' source=\"%s\": %s (expected a path inside "
                           "the .ssp, such as resources/NAME.fmu)",
                           c->sc->line, c->sc->name, ds_clip(c->sc->source, 80), e2);
        c->fmu_path = ds_sprintf("%s/%s", s->ar.dir, c->sc->source);
        if (ds_fmu_open(c->fmu_path, 1, &c->f, e2))
            return ds_fail(err, "SystemStructure.ssd line %ld: component '%s' (%s): %s", c->sc->line, c->sc->name,
                           ds_clip(c->sc->source, 80), e2);
        c->opened = 1;
        ds_fmu_warn_findings(&c->f);
    }
    return 0;
}

static int kind_matches(ssd_kind k, md_causality c)
{
    switch (k) {
    case SSD_INPUT: return c == MD_INPUT;
    case SSD_OUTPUT: return c == MD_OUTPUT;
    case SSD_PARAMETER: return c == MD_PARAMETER;
    case SSD_CALCULATED_PARAMETER: return c == MD_CALCULATED_PARAMETER;
    default: return 0;
    }
}

static int resolve_connectors(ds_system *s, char *err)
{
    for (size_t i = 0; i < s->ncomps; i++) {
        ds_sys_comp *c = &s->comps[i];
        c->vars = ds_calloc(c->sc->nconns ? c->sc->nconns : 1, sizeof *c->vars);
        for (size_t j = 0; j < c->sc->nconns; j++) {
            const ssd_connector *k = &c->sc->conns[j];
            const md_variable *v = md_find(&c->f.md, k->name);
            if (!v)
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: connector '%s' of component '%s': %s has no variable "
                               "'%s'",
                               k->line, ds_clip(k->name, 60), c->sc->name, c->f.md.model_name, ds_clip(k->name, 60));
            if (k->kind == SSD_INOUT || !kind_matches(k->kind, v->causality))
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: connector '%s.%s' has kind %s but the FMU's variable "
                               "has causality %s: expected the kind that matches it",
                               k->line, c->sc->name, k->name, ssd_kind_name(k->kind), md_causality_name(v->causality));
            if (k->has_type && k->type != v->type)
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: connector '%s.%s' is declared %s but the FMU's "
                               "variable is %s: mismatched types",
                               k->line, c->sc->name, k->name, md_type_name(k->type), md_type_name(v->type));
            if (k->unit && !same_unit(s, &c->f.md, k->unit, &c->f.md, v->a.unit))
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: connector '%s.%s' has unit %s but the FMU's variable "
                               "has %s: mismatched units",
                               k->line, c->sc->name, k->name, k->unit, unit_text(v->a.unit));
            c->vars[j] = v;
        }
    }
    for (size_t j = 0; j < s->ssd.nconns; j++) {
        const ssd_connector *k = &s->ssd.conns[j];
        if (k->kind != SSD_INPUT && k->kind != SSD_OUTPUT)
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: system connector '%s' has kind %s: expected input or "
                           "output",
                           k->line, k->name, ssd_kind_name(k->kind));
    }
    return 0;
}

static int find_port(const ds_system *s, const char *elem, const char *conn, ds_port *p)
{
    p->comp = -1;
    const ssd_connector *base = s->ssd.conns;
    size_t n = s->ssd.nconns;
    if (elem) {
        for (size_t i = 0; i < s->ncomps; i++)
            if (strcmp(s->comps[i].sc->name, elem) == 0) p->comp = (int)i;
        if (p->comp < 0) return -1;
        base = s->comps[p->comp].sc->conns, n = s->comps[p->comp].sc->nconns;
    }
    for (size_t j = 0; j < n; j++)
        if (strcmp(base[j].name, conn) == 0) return p->conn = j, 0;
    return -1;
}

static int resolve_links(ds_system *s, char *err)
{
    s->nlinks = s->ssd.nlinks;
    s->links = ds_calloc(s->nlinks ? s->nlinks : 1, sizeof *s->links);
    s->sys_vars = ds_calloc(s->ssd.nconns ? s->ssd.nconns : 1, sizeof *s->sys_vars);
    for (size_t i = 0; i < s->nlinks; i++) {
        ds_sys_link *l = &s->links[i];
        l->k = &s->ssd.links[i];
        if (find_port(s, l->k->start_elem, l->k->start_conn, &l->from) ||
            find_port(s, l->k->end_elem, l->k->end_conn, &l->to))
            return ds_fail(err, "SystemStructure.ssd line %ld: a connection to an undeclared connector", l->k->line);
        const ssd_connector *a = ds_port_connector(s, l->from), *b = ds_port_connector(s, l->to);
        int from_ok =
            l->from.comp < 0 ? a->kind == SSD_INPUT : a->kind == SSD_OUTPUT || a->kind == SSD_CALCULATED_PARAMETER;
        int to_ok = l->to.comp < 0 ? b->kind == SSD_OUTPUT : b->kind == SSD_INPUT || b->kind == SSD_PARAMETER;
        if (!from_ok || !to_ok)
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: connection %s -> %s runs from %s %s to %s %s: expected "
                           "an output (or a system input) to an input (or a system output)",
                           l->k->line, ds_port_name(s, l->from), ds_port_name(s, l->to),
                           l->from.comp < 0 ? "system" : "component", ssd_kind_name(a->kind),
                           l->to.comp < 0 ? "system" : "component", ssd_kind_name(b->kind));
        for (size_t j = 0; j < i; j++)
            if (s->links[j].to.comp == l->to.comp && s->links[j].to.conn == l->to.conn)
                return ds_fail(err,
                               "SystemStructure.ssd line %ld: %s is already driven by the connection on line %ld: "
                               "expected one connection into each input",
                               l->k->line, ds_port_name(s, l->to), s->links[j].k->line);
        /* A system connector takes its variable from the component port it meets. */
        if (l->from.comp < 0 && !s->sys_vars[l->from.conn]) s->sys_vars[l->from.conn] = ds_port_var(s, l->to);
        if (l->to.comp < 0) s->sys_vars[l->to.conn] = ds_port_var(s, l->from);
    }
    for (size_t j = 0; j < s->ssd.nconns; j++)
        if (!s->sys_vars[j])
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: system connector '%s' is connected to no component: "
                           "expected a connection to or from it",
                           s->ssd.conns[j].line, s->ssd.conns[j].name);
    for (size_t i = 0; i < s->nlinks; i++) {
        const ds_sys_link *l = &s->links[i];
        md_type ta = port_type(s, l->from), tb = port_type(s, l->to);
        int num_a = ta != MD_STRING, num_b = tb != MD_STRING;
        int int_like = (ta == MD_INTEGER || ta == MD_ENUMERATION) && (tb == MD_INTEGER || tb == MD_ENUMERATION);
        if (ta != tb && !int_like)
            return ds_fail(err, "SystemStructure.ssd line %ld: connection %s (%s) -> %s (%s): mismatched types",
                           l->k->line, ds_port_name(s, l->from), md_type_name(ta), ds_port_name(s, l->to),
                           md_type_name(tb));
        if (!num_a || !num_b)
            return ds_fail(err, "SystemStructure.ssd line %ld: connection %s -> %s carries a String: expected numbers",
                           l->k->line, ds_port_name(s, l->from), ds_port_name(s, l->to));
        const char *ua = port_unit(s, l->from), *ub = port_unit(s, l->to);
        if (ta == MD_REAL && !same_unit(s, port_md(s, l->from), ua, port_md(s, l->to), ub))
            return ds_fail(err,
                           "SystemStructure.ssd line %ld: connection %s [%s] -> %s [%s]: mismatched units (drumsim "
                           "converts no units: expected the same unit at both ends)",
                           l->k->line, ds_port_name(s, l->from), unit_text(ua), ds_port_name(s, l->to), unit_text(ub));
    }
    return 0;
}

/* ---- dependency graphs ---- */

typedef struct {
    size_t nnodes;
    size_t *base;              /* node index of each component's first connector; the system's come first */
    size_t *head, *next, *dst; /* adjacency lists */
    size_t nedges, cap;
} graph;

static size_t node_of(const graph *g, ds_port p) { return p.comp < 0 ? p.conn : g->base[p.comp] + p.conn; }

static ds_port port_of(const ds_system *s, const graph *g, size_t node)
{
    ds_port p = {-1, node};
    for (size_t i = 0; i < s->ncomps; i++)
        if (node >= g->base[i]) p.comp = (int)i, p.conn = node - g->base[i];
    return p;
}

static void add_edge(graph *g, size_t a, size_t b)
{
    if (g->nedges == g->cap) {
        g->cap = g->cap ? 2 * g->cap : 64;
        g->next = ds_realloc(g->next, g->cap * sizeof *g->next);
        g->dst = ds_realloc(g->dst, g->cap * sizeof *g->dst);
    }
    g->dst[g->nedges] = b;
    g->next[g->nedges] = g->head[a];
    g->head[a] = g->nedges++;
}

/* Whether output v depends directly on input u in the list of Unknowns (Outputs or
 * InitialUnknowns); an output the list does not name depends on nothing there. */
static int depends(const model_description *md, const md_unknown *list, size_t n, const md_variable *v,
                   const md_variable *u)
{
    unsigned vi = (unsigned)(v - md->vars) + 1, ui = (unsigned)(u - md->vars) + 1;
    for (size_t i = 0; i < n; i++) {
        if (list[i].index != vi) continue;
        if (!list[i].deps_given) return 1;
        for (size_t d = 0; d < list[i].ndeps; d++)
            if (list[i].deps[d] == ui) return 1;
        return 0;
    }
    return 0;
}

static void build_graph(const ds_system *s, int initial, graph *g)
{
    memset(g, 0, sizeof *g);
    g->base = ds_calloc(s->ncomps + 1, sizeof *g->base);
    size_t n = s->ssd.nconns;
    for (size_t i = 0; i < s->ncomps; i++) g->base[i] = n, n += s->comps[i].sc->nconns;
    g->nnodes = n;
    g->head = ds_malloc((n ? n : 1) * sizeof *g->head);
    for (size_t i = 0; i < n; i++) g->head[i] = (size_t)-1;
    for (size_t i = 0; i < s->nlinks; i++) add_edge(g, node_of(g, s->links[i].from), node_of(g, s->links[i].to));
    for (size_t i = 0; i < s->ncomps; i++) {
        const ds_sys_comp *c = &s->comps[i];
        const model_description *md = &c->f.md;
        for (size_t a = 0; a < c->sc->nconns; a++) {
            if (c->sc->conns[a].kind != SSD_INPUT) continue;
            for (size_t b = 0; b < c->sc->nconns; b++) {
                if (c->sc->conns[b].kind != SSD_OUTPUT) continue;
                int dep = initial ? depends(md, md->initial_unknowns, md->ninitial_unknowns, c->vars[b], c->vars[a])
                                  : depends(md, md->outputs, md->noutputs, c->vars[b], c->vars[a]);
                if (dep) add_edge(g, g->base[i] + a, g->base[i] + b);
            }
        }
    }
}

static void free_graph(graph *g) { free(g->base), free(g->head), free(g->next), free(g->dst); }

/* Depth-first search without recursion: the post-order of every node into order (when not
 * NULL), or the first cycle found, as a path of nodes ending where it began. */
static int search(const graph *g, size_t *order, size_t **cycle, size_t *ncycle)
{
    size_t n = g->nnodes, k = 0;
    unsigned char *color = ds_calloc(n ? n : 1, 1); /* 0 new, 1 on the stack, 2 done */
    size_t *stack = ds_malloc((n ? n : 1) * sizeof *stack), *edge = ds_malloc((n ? n : 1) * sizeof *edge);
    int rc = 0;
    for (size_t root = 0; root < n && !rc; root++) {
        if (color[root]) continue;
        size_t depth = 0;
        stack[depth] = root, edge[depth] = g->head[root], color[root] = 1;
        while (!rc) {
            size_t u = stack[depth], e = edge[depth];
            if (e == (size_t)-1) {
                color[u] = 2;
                if (order) order[k++] = u;
                if (depth == 0) break;
                depth--;
                continue;
            }
            edge[depth] = g->next[e];
            size_t v = g->dst[e];
            if (color[v] == 1) {
                size_t from = depth;
                while (stack[from] != v) from--;
                *ncycle = depth - from + 2;
                *cycle = ds_malloc(*ncycle * sizeof **cycle);
                for (size_t i = from; i <= depth; i++) (*cycle)[i - from] = stack[i];
                (*cycle)[*ncycle - 1] = v;
                rc = -1;
            } else if (!color[v]) {
                depth++;
                stack[depth] = v, edge[depth] = g->head[v], color[v] = 1;
            }
        }
    }
    free(color), free(stack), free(edge);
    return rc;
}

static int loop_error(const ds_system *s, const graph *g, const size_t *cycle, size_t n, int initial, char *err)
{
    char path[700] = "";
    size_t k = 0;
    for (size_t i = 0; i < n && k < sizeof path - 1; i++)
        k += (size_t)snprintf(path + k, sizeof path - k, "%s%s", i ? " -> " : "",
                              ds_port_name(s, port_of(s, g, cycle[i])));
    long line = 0;
    for (size_t i = 0; i + 1 < n && !line; i++)
        for (size_t j = 0; j < s->nlinks; j++)
            if (node_of(g, s->links[j].from) == cycle[i] && node_of(g, s->links[j].to) == cycle[i + 1])
                line = s->links[j].k->line;
    return ds_fail(err,
                   "SystemStructure.ssd line %ld: algebraic loop of direct feedthrough%s: %s (each output "
                   "depends directly on the input before it, by ModelStructure/%s): expected a connection from an "
                   "output that does not depend directly on its inputs",
                   line, initial ? " at the start" : "", path, initial ? "InitialUnknowns" : "Outputs");
}

static int order_ports(ds_system *s, char *err)
{
    for (int initial = 0; initial <= 1; initial++) {
        graph g;
        build_graph(s, initial, &g);
        size_t *order = initial ? ds_malloc((g.nnodes ? g.nnodes : 1) * sizeof *order) : NULL;
        size_t *cycle = NULL, ncycle = 0;
        int rc = search(&g, order, &cycle, &ncycle);
        if (rc) {
            loop_error(s, &g, cycle, ncycle, initial, err);
            free(cycle), free(order), free_graph(&g);
            return -1;
        }
        if (initial) {
            /* Post-order puts a port after everything it reaches: reversed, every port comes after
             * what it depends on. */
            s->ninit = g.nnodes;
            s->init_order = ds_malloc((g.nnodes ? g.nnodes : 1) * sizeof *s->init_order);
            for (size_t i = 0; i < g.nnodes; i++) s->init_order[i] = port_of(s, &g, order[g.nnodes - 1 - i]);
        }
        free(order);
        free_graph(&g);
    }
    return 0;
}

int ds_system_open(const char *ssp_path, ds_system *s, char *err)
{
    memset(s, 0, sizeof *s);
    s->path = ds_strdup(ssp_path);
    char e2[DS_ERRLEN];
    if (ssp_archive_open(ssp_path, &s->ar, e2)) {
        ds_fail(err, "%s", e2);
        goto fail;
    }
    char *p = ds_sprintf("%s/SystemStructure.ssd", s->ar.dir);
    int rc = ds_read_file(p, SSD_LIMIT, &s->xml, &s->xml_len, e2);
    free(p);
    if (rc || ssd_parse(s->xml, s->xml_len, &s->ssd, e2)) {
        ds_fail(err, "%s: %s", ssp_path, e2);
        goto fail;
    }
    if (open_components(s, e2) || resolve_connectors(s, e2) || resolve_links(s, e2) || order_ports(s, e2)) {
        ds_fail(err, "%s: %s", ssp_path, e2);
        goto fail;
    }
    return 0;
fail:
    ds_system_close(s);
    return -1;
}

void ds_system_close(ds_system *s)
{
    for (size_t i = 0; i < s->ncomps; i++) {
        if (s->comps[i].opened) ds_fmu_close(&s->comps[i].f);
        free(s->comps[i].fmu_path);
        free(s->comps[i].vars);
    }
    free(s->comps);
    free(s->links);
    free(s->sys_vars);
    free(s->init_order);
    ssd_free(&s->ssd);
    free(s->xml);
    fmu_archive_remove(&s->ar);
    free(s->path);
    memset(s, 0, sizeof *s);
}
