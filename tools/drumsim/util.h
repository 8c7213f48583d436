/* SPDX-License-Identifier: BSD-2-Clause */
/* util.h: error strings, checked allocation and growable arrays shared by drumsim's modules. */
#ifndef DRUMSIM_UTIL_H
#define DRUMSIM_UTIL_H

#include <stddef.h>

/* Every fallible function takes char err[DS_ERRLEN] and fills it with one line that names the
 * offending value and what was expected. */
#define DS_ERRLEN 1024

/* Formats into err (DS_ERRLEN bytes) and returns -1, so that `return ds_fail(err, ...)` reads well. */
int ds_fail(char *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Allocation that never returns NULL: on exhaustion it prints one line and exits. */
void *ds_malloc(size_t n);
void *ds_calloc(size_t n, size_t size);
void *ds_realloc(void *p, size_t n);
char *ds_strdup(const char *s);
char *ds_strndup(const char *s, size_t n);
char *ds_sprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Grows array *items (element size elem) so that it holds at least need elements. */
void ds_grow(void **items, size_t *cap, size_t need, size_t elem);
#define DS_PUSH(arr, n, cap) (ds_grow((void **)&(arr), &(cap), (n) + 1, sizeof *(arr)), &(arr)[(n)++])

/* Whole-file read with a size limit; adds a terminating NUL (not counted in *len). */
int ds_read_file(const char *path, size_t limit, char **data, size_t *len, char *err);

/* Copies s without surrounding blanks into a fresh string. */
char *ds_trim_dup(const char *s, size_t n);
int ds_is_blank(int c);

/* A name and its position in its array. Sorted by name, then position, such refs give look-ups
 * and duplicate checks in O(n log n), however many names an input declares. */
typedef struct ds_name_ref {
    const char *name;
    size_t at;
} ds_name_ref;
/* Refs to the char * at name_offset in each of the n elements (stride bytes apart) of base,
 * sorted; NULL when n is 0. The caller frees the array. */
ds_name_ref *ds_names_index(const void *base, size_t n, size_t stride, size_t name_offset);
/* The position of the first element named name, or (size_t)-1. */
size_t ds_names_find(const ds_name_ref *refs, size_t n, const char *name);

/* Shortens s for messages: at most max bytes, "..." marks a cut. Returns a static buffer. */
const char *ds_clip(const char *s, size_t max);

#endif
