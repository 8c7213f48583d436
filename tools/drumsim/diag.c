/* SPDX-License-Identifier: BSD-2-Clause */
/* diag.c: see diag.h. */
#include "diag.h"

#include "util.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void ds_diag_add(ds_diag *d, ds_severity sev, int essential, long line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char buf[DS_ERRLEN];
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    for (char *c = buf; *c; c++)
        if (*c == '\n' || *c == '\r') *c = ' ';
    ds_finding *f = DS_PUSH(d->items, d->n, d->cap);
    f->sev = sev;
    f->essential = essential && sev == DS_ERROR;
    f->line = line;
    f->msg = ds_strdup(buf);
}

size_t ds_diag_count(const ds_diag *d, ds_severity sev)
{
    size_t k = 0;
    for (size_t i = 0; i < d->n; i++) k += d->items[i].sev == sev;
    return k;
}

const ds_finding *ds_diag_first_error(const ds_diag *d, int essential_only)
{
    for (size_t i = 0; i < d->n; i++)
        if (d->items[i].essential) return &d->items[i];
    if (essential_only) return NULL;
    for (size_t i = 0; i < d->n; i++)
        if (d->items[i].sev == DS_ERROR) return &d->items[i];
    return NULL;
}

void ds_diag_free(ds_diag *d)
{
    for (size_t i = 0; i < d->n; i++) free(d->items[i].msg);
    free(d->items);
    d->items = NULL;
    d->n = d->cap = 0;
}
