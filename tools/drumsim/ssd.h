/* SPDX-License-Identifier: BSD-2-Clause */
/* ssd.h: the content of an SSP 1.0 SystemStructure.ssd, read with libxml2: one system of FMU
 * components, their connectors, the connections between them and the system's own connectors,
 * inline parameter values, units and the default experiment. The reader checks syntax and the
 * references inside the file (unique names, connections to declared elements and connectors);
 * what the FMUs say about their variables is checked by system.h. Nested systems, signal
 * dictionaries and parameter files outside the SSD are refused with a message that says so. */
#ifndef DRUMSIM_SSD_H
#define DRUMSIM_SSD_H

#include "model_description.h"

#include <stddef.h>

typedef enum { SSD_INPUT, SSD_OUTPUT, SSD_INOUT, SSD_PARAMETER, SSD_CALCULATED_PARAMETER } ssd_kind;

typedef struct {
    char *name;
    ssd_kind kind;
    int has_type;
    md_type type; /* Real, Integer, Boolean, String or Enumeration, when has_type */
    char *unit;   /* NULL when none is given */
    long line;
} ssd_connector;

typedef struct {
    char *name, *value; /* value as written */
    md_type type;
    long line;
} ssd_param;

typedef struct {
    char *name, *source;
    ssd_connector *conns;
    size_t nconns, cap_conns;
    ssd_param *params;
    size_t nparams, cap_params;
    long line;
} ssd_component;

typedef struct {
    char *start_elem, *start_conn; /* start_elem NULL: a connector of the system itself */
    char *end_elem, *end_conn;
    long line;
} ssd_connection;

typedef struct {
    char *name;
    int exponent[8]; /* kg m s A K mol cd rad */
    double factor, offset;
    long line;
} ssd_unit;

typedef struct {
    char *name;
    ssd_connector *conns; /* the system's own */
    size_t nconns, cap_conns;
    ssd_component *comps;
    size_t ncomps, cap_comps;
    ssd_connection *links;
    size_t nlinks, cap_links;
    ssd_unit *units;
    size_t nunits, cap_units;
    int has_start, has_stop;
    double start, stop;
} ssd_system;

/* Reads SystemStructure.ssd held in memory. On error fills err with one line naming the
 * element, its line and what was expected, and frees whatever was read. */
int ssd_parse(const char *xml, size_t len, ssd_system *s, char *err);
void ssd_free(ssd_system *s);

const char *ssd_kind_name(ssd_kind k);
/* Look-ups; NULL when absent. comp NULL: the system's connectors. */
const ssd_component *ssd_find_component(const ssd_system *s, const char *name);
const ssd_connector *ssd_find_connector(const ssd_system *s, const ssd_component *comp, const char *name);
const ssd_unit *ssd_find_unit(const ssd_system *s, const char *name);

#endif
