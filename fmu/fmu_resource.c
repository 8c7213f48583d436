/* SPDX-License-Identifier: BSD-2-Clause */
/* fmuResourceLocation: hosts write file:/p, file:///p or file://localhost/p, with or without
 * a trailing slash, percent-encoded (RFC 8089, RFC 3986). We keep the decoded local path. */
#include "fmu_resource.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int hex(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

int fmu_resource_path(const char *uri, char **path)
{
    *path = NULL;
    if (!uri || strncasecmp(uri, "file:", 5) != 0) return 0;
    const char *p = uri + 5;
    if (p[0] == '/' && p[1] == '/') {
        const char *host = p + 2, *slash = strchr(host, '/');
        if (!slash) return 0;
        size_t n = (size_t)(slash - host);
        if (n != 0 && !(n == 9 && strncasecmp(host, "localhost", 9) == 0)) return 0; /* another machine */
        p = slash;
    }
    if (p[0] != '/') return 0;

    char *out = malloc(strlen(p) + 1);
    if (!out) return -1;
    size_t o = 0;
    for (; *p && *p != '?' && *p != '#'; p++) {
        if (*p != '%') {
            out[o++] = *p;
            continue;
        }
        int hi = hex(p[1]), lo = hi < 0 ? -1 : hex(p[2]);
        if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) { /* malformed, or an embedded NUL */
            free(out);
            return 0;
        }
        out[o++] = (char)(hi * 16 + lo);
        p += 2;
    }
    while (o > 1 && out[o - 1] == '/') o--;
    out[o] = '\0';
    *path = out;
    return 1;
}
