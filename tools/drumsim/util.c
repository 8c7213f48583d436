/* SPDX-License-Identifier: BSD-2-Clause */
/* util.c: see util.h. */
#include "util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int ds_fail(char *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, DS_ERRLEN, fmt, ap);
        va_end(ap);
        /* One line, whatever the pieces held (libxml2's messages have line breaks). */
        for (char *c = err; *c; c++)
            if (*c == '\n' || *c == '\r') *c = ' ';
    }
    return -1;
}

static void out_of_memory(size_t n)
{
    fprintf(stderr, "drumsim: out of memory allocating %zu bytes\n", n);
    exit(70);
}

void *ds_malloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) out_of_memory(n);
    return p;
}

void *ds_calloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) out_of_memory(n * size);
    return p;
}

void *ds_realloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) out_of_memory(n);
    return q;
}

char *ds_strdup(const char *s) { return ds_strndup(s, strlen(s)); }

char *ds_strndup(const char *s, size_t n)
{
    char *d = ds_malloc(n + 1);
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

char *ds_sprintf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) n = 0;
    char *s = ds_malloc((size_t)n + 1);
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return s;
}

void ds_grow(void **items, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return;
    size_t c = *cap ? *cap : 8;
    while (c < need) {
        if (c > ((size_t)-1) / 2 / elem) out_of_memory(c * elem);
        c *= 2;
    }
    *items = ds_realloc(*items, c * elem);
    *cap = c;
}

int ds_read_file(const char *path, size_t limit, char **data, size_t *len, char *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return ds_fail(err, "cannot open '%s': %s", path, strerror(errno));
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        return ds_fail(err, "'%s' is a directory, expected a file", path);
    }
    size_t cap = 4096, n = 0;
    char *buf = ds_malloc(cap);
    for (;;) {
        if (n + 1 >= cap) {
            if (cap > limit) {
                free(buf);
                fclose(f);
                return ds_fail(err, "'%s' is larger than %zu bytes, expected a smaller file", path, limit);
            }
            cap *= 2;
            buf = ds_realloc(buf, cap);
        }
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return ds_fail(err, "cannot read '%s'", path);
    }
    if (n > limit) {
        free(buf);
        return ds_fail(err, "'%s' is larger than %zu bytes, expected a smaller file", path, limit);
    }
    buf[n] = '\0';
    *data = buf;
    *len = n;
    return 0;
}

int ds_is_blank(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

char *ds_trim_dup(const char *s, size_t n)
{
    while (n && ds_is_blank((unsigned char)*s)) s++, n--;
    while (n && ds_is_blank((unsigned char)s[n - 1])) n--;
    return ds_strndup(s, n);
}

const char *ds_clip(const char *s, size_t max)
{
    static char buf[4][128];
    static int k;
    char *b = buf[k++ & 3];
    if (max > sizeof buf[0] - 4) max = sizeof buf[0] - 4;
    size_t n = 0;
    for (; s[n] && n < max; n++) {
        unsigned char c = (unsigned char)s[n];
        b[n] = (c < 0x20 || c == 0x7f) ? '?' : (char)c;
    }
    if (s[n])
        memcpy(b + n, "...", 4);
    else
        b[n] = '\0';
    return b;
}

static int cmp_name_ref(const void *a, const void *b)
{
    const ds_name_ref *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    if (c) return c;
    return x->at < y->at ? -1 : x->at > y->at;
}

ds_name_ref *ds_names_index(const void *base, size_t n, size_t stride, size_t name_offset)
{
    if (!n) return NULL;
    ds_name_ref *refs = ds_malloc(n * sizeof *refs);
    for (size_t i = 0; i < n; i++) {
        refs[i].name = *(char *const *)((const char *)base + i * stride + name_offset);
        refs[i].at = i;
    }
    qsort(refs, n, sizeof *refs, cmp_name_ref);
    return refs;
}

size_t ds_names_find(const ds_name_ref *refs, size_t n, const char *name)
{
    size_t lo = 0, hi = n; /* the first ref whose name is not below name */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (strcmp(refs[mid].name, name) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && strcmp(refs[lo].name, name) == 0 ? refs[lo].at : (size_t)-1;
}
