/* SPDX-License-Identifier: BSD-2-Clause */
/* testkit.c: the assertions of tests/testkit.h. */
#include "testkit.h"

#include <stdarg.h>
#include <stdlib.h>

_Atomic int test_failures;

int test_done(const char *name)
{
    if (test_failures)
        fprintf(stderr, "%s: %d check(s) failed\n", name, (int)test_failures);
    else
        printf("%s: all checks passed\n", name);
    return test_failures ? 1 : 0;
}

void test_skip(const char *name, const char *fmt, ...)
{
    fflush(stdout);
    printf("%s: skipped: ", name);
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    fflush(stdout);
    exit(77);
}
