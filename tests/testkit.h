/* SPDX-License-Identifier: BSD-2-Clause */
/* testkit.h: what every test shares.
 *
 * The assertions (library testkit, tests/testkit.c): CHECK and CHECK_MSG count and print a
 * failed condition, FAIL an unconditional failure, REPORT prints an ok/FAIL verdict line and
 * counts the FAILs; test_done gives the exit code, test_skip exits 77 (ctest's "skipped"),
 * with the reason, for a test that cannot run here.
 *
 * The FMU loader (library fmu_testkit, tests/testkit_fmu.c): the unpacked RotatingDrum.so
 * loaded with dlopen (RTLD_LOCAL, as a host would), a logger that records every message and
 * checks its arguments, and small helpers over the FMI API. Tests address variables by name
 * through the table generated from the same modelDescription.xml that went into the .fmu
 * (fmu/fmu_vars.h). */
#ifndef DRUMFMU_TESTKIT_H
#define DRUMFMU_TESTKIT_H

#include <stdio.h>

#include "fmi2.h"
#include "fmi2_functions.h"

/* ---- assertions: every failed check is printed and counted */
extern _Atomic int test_failures;
#define CHECK(cond)                                                                                                    \
    do {                                                                                                               \
        if (!(cond)) {                                                                                                 \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);                                   \
            test_failures++;                                                                                           \
        }                                                                                                              \
    } while (0)
#define CHECK_MSG(cond, ...)                                                                                           \
    do {                                                                                                               \
        if (!(cond)) {                                                                                                 \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond);                                   \
            fprintf(stderr, __VA_ARGS__);                                                                              \
            fputc('\n', stderr);                                                                                       \
            test_failures++;                                                                                           \
        }                                                                                                              \
    } while (0)
#define FAIL(...)                                                                                                      \
    do {                                                                                                               \
        fprintf(stderr, "%s:%d: FAIL: ", __FILE__, __LINE__);                                                          \
        fprintf(stderr, __VA_ARGS__);                                                                                  \
        fputc('\n', stderr);                                                                                           \
        test_failures++;                                                                                               \
    } while (0)
/* A verdict line on stdout, "ok: ..." or "FAIL: ...", for checks whose measured values are
 * worth seeing when they pass. */
#define REPORT(ok, ...)                                                                                                \
    do {                                                                                                               \
        const int report_ok_ = (ok);                                                                                   \
        printf("%s: ", report_ok_ ? "ok" : "FAIL");                                                                    \
        printf(__VA_ARGS__);                                                                                           \
        printf("\n");                                                                                                  \
        fflush(stdout);                                                                                                \
        if (!report_ok_) test_failures++;                                                                              \
    } while (0)

/* Prints a summary; the exit code for main (0 or 1). */
int test_done(const char *name);
/* Prints "name: skipped: reason" and exits 77, which ctest reports as skipped. */
_Noreturn void test_skip(const char *name, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- the FMU loader */

typedef struct {
    void *so;
#define X(name) fmi2##name##TYPE *name;
    FMI2_ALL_FUNCTIONS(X) /* include/fmi2_functions.h, the one list */
#undef X
} fmu_api;

/* 0 on success; prints why otherwise. */
int fmu_api_load(fmu_api *api, const char *so_path);
void fmu_api_unload(fmu_api *api);

/* Passed as componentEnvironment; the logger checks it comes back unchanged. */
typedef struct test_log {
    struct test_log *self;
    const char *expect_name; /* NULL: any */
    int count, warnings, errors;
    int bad_calls; /* NULL arguments, wrong environment or instance name */
    char last[2048];
    char all[65536]; /* every message, one a line: "status category: text" */
    size_t all_len;
} test_log;

void test_log_init(test_log *log, const char *expect_name);
void test_log_clear(test_log *log);
void test_logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status, fmi2String category,
                 fmi2String message, ...);
/* A callbacks struct whose environment is log; its fields are const, hence this helper. */
#define TEST_CALLBACKS(log)                                                                                            \
    {                                                                                                                  \
        test_logger, NULL, NULL, NULL, (log)                                                                           \
    }

/* Instantiates a co-simulation instance with the guid of the table. */
fmi2Component test_instantiate(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb, int logging_on);
/* Instantiate + SetupExperiment(0) + EnterInitializationMode. */
fmi2Component test_init_mode(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb);

fmi2ValueReference test_vr(const char *name);                     /* aborts for an unknown name */
double test_get(fmu_api *api, fmi2Component c, const char *name); /* any type, as double */
/* The absolute tolerance CVODE gives the face velocities U: drum_atol_u (include/drum.h) of
 * the instance's parameters as the FMU reports them. */
double test_atol_u(fmu_api *api, fmi2Component c);
fmi2Status test_set(fmu_api *api, fmi2Component c, const char *name, double value);

#endif
