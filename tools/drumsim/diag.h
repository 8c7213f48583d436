/* SPDX-License-Identifier: BSD-2-Clause */
/* diag.h: a list of findings (notes, warnings, errors) with the source line they concern. */
#ifndef DRUMSIM_DIAG_H
#define DRUMSIM_DIAG_H

#include <stddef.h>

typedef enum { DS_NOTE, DS_WARNING, DS_ERROR } ds_severity;

typedef struct {
    ds_severity sev;
    int essential; /* drumsim cannot run the FMU when this error is present */
    long line;     /* line in modelDescription.xml, 0 when none applies */
    char *msg;
} ds_finding;

typedef struct {
    ds_finding *items;
    size_t n, cap;
} ds_diag;

void ds_diag_add(ds_diag *d, ds_severity sev, int essential, long line, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
size_t ds_diag_count(const ds_diag *d, ds_severity sev);
/* The first error, essential ones first; NULL when there is none. */
const ds_finding *ds_diag_first_error(const ds_diag *d, int essential_only);
void ds_diag_free(ds_diag *d);

#endif
