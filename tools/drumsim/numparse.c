/* SPDX-License-Identifier: BSD-2-Clause */
/* numparse.c: see numparse.h. */
#define _GNU_SOURCE
#include "numparse.h"

#include "util.h"

#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static locale_t c_locale(void)
{
    static locale_t loc;
    if (!loc) loc = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    return loc;
}

void ds_use_c_locale(void)
{
    locale_t loc = c_locale();
    if (loc) uselocale(loc);
}

/* strtod also accepts hexadecimal and "infinity"/"nan(...)"; we accept only what a person or a
 * tool writes in decimal: [+-] digits [. digits] [e [+-] digits], or inf/nan spelled plainly. */
static const char *scan_decimal(const char *s)
{
    const char *p = s;
    if (*p == '+' || *p == '-') p++;
    const char *word = p;
    if (strncasecmp(word, "inf", 3) == 0) return word + (strncasecmp(word, "infinity", 8) == 0 ? 8 : 3);
    if (strncasecmp(word, "nan", 3) == 0) return word + 3;
    int digits = 0;
    while (*p >= '0' && *p <= '9') p++, digits++;
    if (*p == '.') {
        p++;
        while (*p >= '0' && *p <= '9') p++, digits++;
    }
    if (!digits) return s;
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        if (*q == '+' || *q == '-') q++;
        if (*q >= '0' && *q <= '9') {
            while (*q >= '0' && *q <= '9') q++;
            p = q;
        }
    }
    return p;
}

int ds_parse_double_prefix(const char *s, double *out, const char **end)
{
    const char *stop = scan_decimal(s);
    if (stop == s) return -1;
    size_t n = (size_t)(stop - s);
    char small[64];
    char *copy = n < sizeof small ? small : ds_malloc(n + 1);
    memcpy(copy, s, n);
    copy[n] = '\0';
    locale_t loc = c_locale();
    if (!loc) {
        if (copy != small) free(copy);
        return -1;
    }
    errno = 0;
    char *e = NULL;
    double v = strtod_l(copy, &e, loc);
    int ok = e == copy + n;
    /* A decimal too large for a double comes back as inf with ERANGE: refuse it. A written
     * "inf" sets no ERANGE; underflow to a tiny or zero value is accepted as rounding. */
    if (errno == ERANGE && isinf(v)) ok = 0;
    if (copy != small) free(copy);
    if (!ok) return -1;
    *out = v;
    if (end) *end = stop;
    return 0;
}

int ds_parse_double(const char *s, double *out, int allow_nonfinite)
{
    while (ds_is_blank((unsigned char)*s)) s++;
    const char *end;
    double v;
    if (ds_parse_double_prefix(s, &v, &end) != 0) return -1;
    while (ds_is_blank((unsigned char)*end)) end++;
    if (*end) return -1;
    if (!allow_nonfinite && !isfinite(v)) return -1;
    *out = v;
    return 0;
}

int ds_parse_long(const char *s, long *out)
{
    while (ds_is_blank((unsigned char)*s)) s++;
    const char *p = s;
    if (*p == '+' || *p == '-') p++;
    if (!(*p >= '0' && *p <= '9')) return -1;
    errno = 0;
    char *e;
    long v = strtol(s, &e, 10);
    if (errno == ERANGE) return -1;
    while (ds_is_blank((unsigned char)*e)) e++;
    if (*e) return -1;
    *out = v;
    return 0;
}

int ds_parse_uint(const char *s, unsigned *out)
{
    long v;
    if (ds_parse_long(s, &v) != 0 || v < 0 || (unsigned long)v > UINT_MAX) return -1;
    *out = (unsigned)v;
    return 0;
}
