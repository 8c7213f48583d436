/* SPDX-License-Identifier: BSD-2-Clause */
/* csv.h: numeric tables with a header row, read from and written to CSV files.
 * Reading: comma-separated, fields optionally in double quotes ("" escapes a quote), blank lines and
 * lines starting with '#' skipped, CRLF and a UTF-8 byte order mark accepted, numbers parsed
 * independently of the locale. Writing: quoted header names and %.17g values. */
#ifndef DRUMSIM_CSV_H
#define DRUMSIM_CSV_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    size_t ncol;
    char **names;
    double *data; /* row-major, nrow * ncol */
    size_t nrow, cap;
    long *lines; /* source line of each row when read from a file, else NULL */
} ds_table;

#define DS_CELL(t, r, c) ((t)->data[(r) * (t)->ncol + (c)])

void ds_table_init(ds_table *t, size_t ncol, const char *const *names);
double *ds_table_add_row(ds_table *t);
void ds_table_free(ds_table *t);
int ds_table_column(const ds_table *t, const char *name); /* -1 when absent */

/* Parses CSV text; what names the source in messages. */
int ds_csv_parse(const char *text, size_t len, const char *what, ds_table *t, char *err);
int ds_csv_read(const char *path, ds_table *t, char *err);

/* The first column must be finite and non-decreasing (a repeated time marks a jump). */
int ds_csv_check_time(const ds_table *t, const char *what, char *err);

int ds_csv_write(FILE *f, const ds_table *t);
int ds_csv_write_file(const char *path, const ds_table *t, char *err);
/* A run's results to path, or to standard output without one: the status a command returns,
 * status itself, or 2 where it was 0 and the writing failed (said on standard error). Whatever
 * was computed is written, also after a failure, so that it can be inspected. */
int ds_csv_emit(const char *path, const ds_table *t, int status);

#endif
