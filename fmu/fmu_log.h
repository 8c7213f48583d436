/* SPDX-License-Identifier: BSD-2-Clause */
/* Logging through the host's fmi2CallbackLogger, filtered by the categories of
 * modelDescription.xml. Nothing is formatted for a message nobody will see. */
#ifndef DRUMFMU_FMU_LOG_H
#define DRUMFMU_FMU_LOG_H

#include "drum.h"
#include "fmi2.h"

typedef enum {
    FMU_LOG_EVENTS,
    FMU_LOG_SOLVER,
    FMU_LOG_STATUS_WARNING,
    FMU_LOG_STATUS_ERROR,
    FMU_LOG_ALL,
    FMU_LOG_FMI_CALLS,
    FMU_LOG_COUNT
} fmu_log_category;

#define FMU_LOG_MASK_ALL ((1u << FMU_LOG_COUNT) - 1u)

extern const char *const fmu_log_category_names[FMU_LOG_COUNT];
/* The category of that name in modelDescription.xml, or -1. */
int fmu_log_category_of(const char *name);

struct fmu;

/* True when a message of this category would reach the logger. Warnings and errors
 * always do, so callers test this only for the optional categories. */
static inline int fmu_log_wanted(unsigned mask, fmu_log_category cat)
{
    return (mask & ((1u << cat) | (1u << FMU_LOG_ALL))) != 0;
}

/* Messages with status fmi2Warning and worse are delivered whatever the categories;
 * fmi2OK messages only when their category is on. */
void fmu_log(struct fmu *s, fmi2Status status, fmu_log_category cat, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* For the hosts' own rejection paths in fmi2Instantiate, before an instance exists. */
void fmu_log_raw(fmi2CallbackLogger logger, fmi2ComponentEnvironment env, const char *instance_name, fmi2Status status,
                 fmu_log_category cat, const char *fmt, ...) __attribute__((format(printf, 6, 7)));

/* The shortest text that reads back as x ("0.0125", not "0.012500000000000001"). Call
 * between fmu_begin and fmu_finish, where the numeric locale is "C". */
enum { FMU_NUM_LEN = 32 };
const char *fmu_num(char buf[FMU_NUM_LEN], double x);

/* The drum_logger given to drum_create; ctx is the struct fmu. */
void fmu_drum_logger(void *ctx, drum_log_kind kind, const char *message);

#endif
