/* SPDX-License-Identifier: BSD-2-Clause */
/* system.h: an SSP system resolved against its FMUs. Opening unpacks the .ssp, reads
 * SystemStructure.ssd (ssd.h), opens and loads every component's FMU (fmu.h), and checks what
 * the SSD says against what the FMUs declare: each connector names a variable of the kind,
 * type and unit it claims; each connection joins an output (or a system input) to an input (or
 * a system output) of the same type and unit; no input is driven twice. Then it orders the
 * ports for the start and detects algebraic loops of direct feedthrough. Every refusal is one
 * line naming the element and its line in SystemStructure.ssd. */
#ifndef DRUMSIM_SYSTEM_H
#define DRUMSIM_SYSTEM_H

#include "fmu.h"
#include "ssd.h"

#include <stddef.h>

/* A port: connector `conn` of component `comp`, or of the system when comp is -1. */
typedef struct {
    int comp;
    size_t conn;
} ds_port;

typedef struct {
    const ssd_component *sc;
    char *fmu_path; /* inside the unpacked .ssp */
    ds_fmu f;
    int opened;
    const md_variable **vars; /* per connector, the FMU's variable */
} ds_sys_comp;

typedef struct {
    ds_port from, to;
    const ssd_connection *k;
} ds_sys_link;

typedef struct {
    char *path;
    fmu_archive ar;
    char *xml;
    size_t xml_len;
    ssd_system ssd;
    ds_sys_comp *comps;
    size_t ncomps;
    ds_sys_link *links;
    size_t nlinks;
    const md_variable **sys_vars; /* per system connector: the variable of a component it connects to */
    ds_port *init_order;          /* every port, in the order the start visits them */
    size_t ninit;
} ds_system;

/* Opens and checks the system; on failure err names what is wrong and nothing stays open. */
int ds_system_open(const char *ssp_path, ds_system *s, char *err);
void ds_system_close(ds_system *s);

/* The connector and the variable behind a port (for a system connector, the variable of the
 * component port it is connected to). */
const ssd_connector *ds_port_connector(const ds_system *s, ds_port p);
const md_variable *ds_port_var(const ds_system *s, ds_port p);
/* "motor.Omega" or, for a system connector, "Omega_ref"; a static buffer. */
const char *ds_port_name(const ds_system *s, ds_port p);

#endif
