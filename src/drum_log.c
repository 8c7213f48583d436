/* SPDX-License-Identifier: BSD-2-Clause */
/* The instance's logger, shared by every file of src/: messages are formatted here and
 * handed to the callback the instance was made with, never printed. */
#include "drum_internal.h"

#include <stdarg.h>
#include <stdio.h>

void drum_logf(const drum *m, drum_log_kind kind, const char *fmt, ...)
{
    if (!m->log) return;
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    m->log(m->log_ctx, kind, buf);
}
