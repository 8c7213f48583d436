/* SPDX-License-Identifier: BSD-2-Clause */
/* csv.c: see csv.h. */
#include "csv.h"

#include "numparse.h"
#include "util.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define CSV_FILE_LIMIT (1u << 30)

void ds_table_init(ds_table *t, size_t ncol, const char *const *names)
{
    memset(t, 0, sizeof *t);
    t->ncol = ncol;
    t->names = ds_calloc(ncol ? ncol : 1, sizeof *t->names);
    for (size_t i = 0; i < ncol; i++) t->names[i] = ds_strdup(names ? names[i] : "");
}

double *ds_table_add_row(ds_table *t)
{
    ds_grow((void **)&t->data, &t->cap, (t->nrow + 1) * (t->ncol ? t->ncol : 1), sizeof *t->data);
    return &t->data[t->nrow++ * t->ncol];
}

void ds_table_free(ds_table *t)
{
    for (size_t i = 0; i < t->ncol; i++) free(t->names[i]);
    free(t->names);
    free(t->data);
    free(t->lines);
    memset(t, 0, sizeof *t);
}

int ds_table_column(const ds_table *t, const char *name)
{
    for (size_t i = 0; i < t->ncol; i++)
        if (strcmp(t->names[i], name) == 0) return (int)i;
    return -1;
}

/* Splits one line into fields. Quoted fields keep commas; "" is a quote. */
typedef struct {
    char **f;
    size_t n, cap;
} fields;

static void fields_clear(fields *fs)
{
    for (size_t i = 0; i < fs->n; i++) free(fs->f[i]);
    fs->n = 0;
}

static int split_line(const char *s, size_t len, fields *fs, const char *what, long line, char *err)
{
    fields_clear(fs);
    size_t i = 0;
    for (;;) {
        while (i < len && (s[i] == ' ' || s[i] == '\t')) i++;
        char *val;
        if (i < len && s[i] == '"') {
            size_t cap = 16, n = 0;
            val = ds_malloc(cap);
            i++;
            int closed = 0;
            while (i < len) {
                if (s[i] == '"') {
                    if (i + 1 < len && s[i + 1] == '"')
                        i++;
                    else {
                        closed = 1;
                        i++;
                        break;
                    }
                }
                if (n + 2 > cap) val = ds_realloc(val, cap *= 2);
                val[n++] = s[i++];
            }
            val[n] = '\0';
            if (!closed) {
                free(val);
                return ds_fail(err, "%s line %ld: a quoted field is not closed, expected a closing '\"'", what, line);
            }
            while (i < len && (s[i] == ' ' || s[i] == '\t')) i++;
            if (i < len && s[i] != ',') {
                free(val);
                return ds_fail(err, "%s line %ld: text after a quoted field, expected ',' or the end of the line", what,
                               line);
            }
        } else {
            size_t j = i;
            while (j < len && s[j] != ',') j++;
            val = ds_trim_dup(s + i, j - i);
            i = j;
        }
        *DS_PUSH(fs->f, fs->n, fs->cap) = val;
        if (i >= len) break;
        i++; /* the comma */
    }
    return 0;
}

int ds_csv_parse(const char *text, size_t len, const char *what, ds_table *t, char *err)
{
    memset(t, 0, sizeof *t);
    fields fs = {0};
    size_t pos = 0;
    long line = 0;
    int have_header = 0, rc = 0;
    size_t lines_cap = 0;
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
        pos = 3;
    /* A file whose lines end in CR alone would read as one long line: say so rather than "no
     * rows". Only such a file: a stray CR in a file with LF line ends is the fields' business. */
    if (!memchr(text + pos, '\n', len - pos) && memchr(text + pos, '\r', len - pos))
        return ds_fail(err, "%s: its lines end in CR alone (CR line ends): expected lines ending in LF or CRLF", what);
    while (pos < len && rc == 0) {
        size_t end = pos;
        while (end < len && text[end] != '\n') end++;
        size_t n = end - pos;
        const char *s = text + pos;
        pos = end + 1;
        line++;
        if (n && s[n - 1] == '\r') n--;
        if (memchr(s, '\0', n)) {
            rc = ds_fail(err, "%s line %ld: a NUL byte, expected text", what, line);
            break;
        }
        size_t k = 0;
        while (k < n && ds_is_blank((unsigned char)s[k])) k++;
        if (k == n || s[k] == '#') continue;
        if ((rc = split_line(s, n, &fs, what, line, err))) break;
        if (!have_header) {
            ds_table_init(t, fs.n, (const char *const *)fs.f);
            have_header = 1;
            for (size_t c = 0; c < fs.n && !rc; c++)
                if (!fs.f[c][0])
                    rc = ds_fail(err, "%s line %ld: column %zu has an empty name, expected a variable name", what, line,
                                 c + 1);
            if (!rc && fs.n < 1)
                rc = ds_fail(err, "%s line %ld: no columns, expected time and at least one more", what, line);
            continue;
        }
        if (fs.n != t->ncol) {
            rc = ds_fail(err, "%s line %ld: %zu fields, expected %zu as in the header", what, line, fs.n, t->ncol);
            break;
        }
        double *row = ds_table_add_row(t);
        ds_grow((void **)&t->lines, &lines_cap, t->nrow, sizeof *t->lines);
        t->lines[t->nrow - 1] = line;
        for (size_t c = 0; c < fs.n; c++)
            if (ds_parse_double(fs.f[c], &row[c], 0) != 0) {
                rc =
                    ds_fail(err, "%s line %ld, column '%s': '%s' is not a number (expected a finite decimal like 0.25)",
                            what, line, ds_clip(t->names[c], 40), ds_clip(fs.f[c], 40));
                break;
            }
    }
    fields_clear(&fs);
    free(fs.f);
    if (!rc && !have_header) rc = ds_fail(err, "%s is empty: expected a header line and rows of numbers", what);
    if (rc) ds_table_free(t);
    return rc;
}

int ds_csv_read(const char *path, ds_table *t, char *err)
{
    char *buf;
    size_t len;
    memset(t, 0, sizeof *t);
    if (ds_read_file(path, CSV_FILE_LIMIT, &buf, &len, err)) return -1;
    int rc = ds_csv_parse(buf, len, path, t, err);
    free(buf);
    return rc;
}

int ds_csv_check_time(const ds_table *t, const char *what, char *err)
{
    if (!t->nrow) return ds_fail(err, "%s has no rows, expected at least one", what);
    for (size_t r = 1; r < t->nrow; r++) {
        double a = DS_CELL(t, r - 1, 0), b = DS_CELL(t, r, 0);
        if (b < a)
            return ds_fail(err,
                           "%s line %ld: time %.17g is before the previous row's %.17g: expected non-decreasing times",
                           what, t->lines ? t->lines[r] : (long)r + 2, b, a);
        if (r >= 2 && b == a && DS_CELL(t, r - 2, 0) == a)
            return ds_fail(err,
                           "%s line %ld: time %.17g appears three times: expected at most two rows (a jump) per time",
                           what, t->lines ? t->lines[r] : (long)r + 2, b);
    }
    return 0;
}

static void write_name(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

int ds_csv_write(FILE *f, const ds_table *t)
{
    for (size_t c = 0; c < t->ncol; c++) {
        if (c) fputc(',', f);
        write_name(f, t->names[c]);
    }
    fputc('\n', f);
    for (size_t r = 0; r < t->nrow; r++) {
        for (size_t c = 0; c < t->ncol; c++) fprintf(f, c ? ",%.17g" : "%.17g", DS_CELL(t, r, c));
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

int ds_csv_write_file(const char *path, const ds_table *t, char *err)
{
    FILE *f = fopen(path, "w");
    if (!f) return ds_fail(err, "cannot create '%s': %s", path, strerror(errno));
    int rc = ds_csv_write(f, t);
    if (fclose(f) != 0) rc = -1;
    if (rc) return ds_fail(err, "cannot write '%s': %s", path, strerror(errno));
    return 0;
}

int ds_csv_emit(const char *path, const ds_table *t, int status)
{
    char err[DS_ERRLEN];
    if (path) {
        if (ds_csv_write_file(path, t, err)) {
            fprintf(stderr, "drumsim: %s\n", err);
            return status ? status : 2;
        }
    } else if (ds_csv_write(stdout, t) || fflush(stdout)) {
        fprintf(stderr, "drumsim: cannot write the results to standard output\n");
        return status ? status : 2;
    }
    return status;
}
