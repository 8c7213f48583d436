/* SPDX-License-Identifier: BSD-2-Clause */
/* Message formatting and delivery, and the drum logger adapter. */
#include "fmu_log.h"

#include "fmu_instance.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const fmu_log_category_names[FMU_LOG_COUNT] = {
    [FMU_LOG_EVENTS] = "logEvents",
    [FMU_LOG_SOLVER] = "logSolver",
    [FMU_LOG_STATUS_WARNING] = "logStatusWarning",
    [FMU_LOG_STATUS_ERROR] = "logStatusError",
    [FMU_LOG_ALL] = "logAll",
    [FMU_LOG_FMI_CALLS] = "logFmiCalls",
};

enum { FMU_MSG_MAX = 1024 };

const char *fmu_num(char buf[FMU_NUM_LEN], double x)
{
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, FMU_NUM_LEN, "%.*g", digits, x);
        if (x != x || strtod(buf, NULL) == x) break;
    }
    return buf;
}

/* The logger treats the message as a printf format, and FMI gives '#' a meaning of its
 * own (#r12# names a variable), so both are doubled: a host then prints what we wrote. */
static void escape(char *out, size_t len, const char *in)
{
    size_t o = 0;
    for (; *in && o + 2 < len; in++) {
        if (*in == '%' || *in == '#') out[o++] = *in;
        out[o++] = *in;
    }
    out[o] = '\0';
}

static void deliver(fmi2CallbackLogger logger, fmi2ComponentEnvironment env, const char *name, fmi2Status status,
                    fmu_log_category cat, const char *text)
{
    char msg[2 * FMU_MSG_MAX];
    escape(msg, sizeof msg, text);
    logger(env, name ? name : "", status, fmu_log_category_names[cat], msg);
}

static int wanted(unsigned mask, fmi2Status status, fmu_log_category cat)
{
    return status != fmi2OK || fmu_log_wanted(mask, cat);
}

void fmu_log(fmu *s, fmi2Status status, fmu_log_category cat, const char *fmt, ...)
{
    if (!wanted(s->log_mask, status, cat)) return;
    char text[FMU_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    deliver(s->logger, s->env, s->name, status, cat, text);
}

void fmu_log_raw(fmi2CallbackLogger logger, fmi2ComponentEnvironment env, const char *instance_name, fmi2Status status,
                 fmu_log_category cat, const char *fmt, ...)
{
    if (!logger) return;
    char text[FMU_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    deliver(logger, env, instance_name, status, cat, text);
}

void fmu_drum_logger(void *ctx, drum_log_kind kind, const char *message)
{
    fmu *s = ctx;
    fmi2Status status = fmi2OK;
    fmu_log_category cat = FMU_LOG_EVENTS;
    switch (kind) {
    case DRUM_LOG_EVENT: cat = FMU_LOG_EVENTS; break;
    case DRUM_LOG_SOLVER: cat = FMU_LOG_SOLVER; break;
    case DRUM_LOG_WARNING:
        status = fmi2Warning;
        cat = FMU_LOG_STATUS_WARNING;
        break;
    case DRUM_LOG_ERROR:
        status = fmi2Error;
        cat = FMU_LOG_STATUS_ERROR;
        break;
    }
    if (s && message && wanted(s->log_mask, status, cat)) deliver(s->logger, s->env, s->name, status, cat, message);
}

int fmu_log_category_of(const char *name)
{
    for (int i = 0; name && i < FMU_LOG_COUNT; i++)
        if (strcmp(name, fmu_log_category_names[i]) == 0) return i;
    return -1;
}
