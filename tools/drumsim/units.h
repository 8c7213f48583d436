/* SPDX-License-Identifier: BSD-2-Clause */
/* units.h: a variable's unit and display unit, and values written with a unit suffix.
 * FMI 2.0: display value = factor * value + offset, value in the variable's unit. */
#ifndef DRUMSIM_UNITS_H
#define DRUMSIM_UNITS_H

#include "model_description.h"

#include <stddef.h>

/* A number with an optional unit as a person writes it: "31mm", "35 deg", "0.02", "-1e-3 rad/s". */
typedef struct {
    double num;
    char unit[48]; /* "" when none */
} ds_quantity;

/* Parses the whole of s. 0 on success; -1 with err naming the text and the expected form. */
int ds_parse_quantity(const char *s, ds_quantity *q, char *err);

typedef struct {
    const char *unit;    /* the variable's unit, NULL when it has none */
    const char *display; /* the display unit's name, NULL when none differs from unit */
    double factor, offset;
} ds_display;

/* The variable's display unit: its displayUnit, else its declared type's, else its unit. */
ds_display ds_display_of(const model_description *md, const md_variable *v);
double ds_to_display(const ds_display *d, double value);

/* Converts q to the variable's unit. A suffix must name the variable's unit or one of that
 * unit's display units; no suffix means the value is already in the variable's unit. */
int ds_quantity_to_value(const model_description *md, const md_variable *v, const ds_quantity *q, double *value,
                         char *err);

/* "110 mm" (display unit) or "0.02 rad/s"; a bare number when the variable has no unit. */
void ds_format_display(const model_description *md, const md_variable *v, double value, char *buf, size_t n);

#endif
