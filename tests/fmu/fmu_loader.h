/* What the FMU tests share: loading the unpacked RotatingDrum.so with dlopen (RTLD_LOCAL,
 * as a host would), a logger that records every message and checks its arguments, and
 * small helpers over the FMI API. Tests address variables by name through the table
 * generated from the same modelDescription.xml that went into the .fmu. */
#ifndef DRUMFMU_TEST_FMU_LOADER_H
#define DRUMFMU_TEST_FMU_LOADER_H

#include <stdio.h>

#include "fmi2.h"
#include "fmu_vars.h"

#define FMI2_FUNCTIONS(X)                                                                                 \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)                   \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(Reset)         \
    X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger) X(SetBoolean)            \
    X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate) X(SerializedFMUstateSize)                  \
    X(SerializeFMUstate) X(DeSerializeFMUstate) X(GetDirectionalDerivative) X(EnterEventMode)            \
    X(NewDiscreteStates) X(EnterContinuousTimeMode) X(CompletedIntegratorStep) X(SetTime)                 \
    X(SetContinuousStates) X(GetDerivatives) X(GetEventIndicators) X(GetContinuousStates)                 \
    X(GetNominalsOfContinuousStates) X(SetRealInputDerivatives) X(GetRealOutputDerivatives) X(DoStep)     \
    X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus) X(GetBooleanStatus)                   \
    X(GetStringStatus)

typedef struct {
    void *so;
#define X(name) fmi2##name##TYPE *name;
    FMI2_FUNCTIONS(X)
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
    int bad_calls;           /* NULL arguments, wrong environment or instance name */
    char last[2048];
    char all[65536];         /* every message, one a line: "status category: text" */
    size_t all_len;
} test_log;

void test_log_init(test_log *log, const char *expect_name);
void test_log_clear(test_log *log);
void test_logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status, fmi2String category,
                 fmi2String message, ...);
/* A callbacks struct whose environment is log; its fields are const, hence this helper. */
#define TEST_CALLBACKS(log) {test_logger, NULL, NULL, NULL, (log)}

/* Instantiates a co-simulation instance with the guid of the table. */
fmi2Component test_instantiate(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb, int logging_on);
/* Instantiate + SetupExperiment(0) + EnterInitializationMode. */
fmi2Component test_init_mode(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb);

fmi2ValueReference test_vr(const char *name); /* aborts for an unknown name */
double test_get(fmu_api *api, fmi2Component c, const char *name); /* any type, as double */
/* The absolute tolerance CVODE gives the face velocities U, from the instance's parameters:
 * min(rtol 0.1 sqrt(g R), 0.1 u_reg), as src/drum_solver.c sets it. The one copy of that
 * formula among the tests, which derive bounds from it. */
double test_atol_u(fmu_api *api, fmi2Component c);
fmi2Status test_set(fmu_api *api, fmi2Component c, const char *name, double value);

/* Minimal assertion support: every failed CHECK is printed and counted. */
extern _Atomic int test_failures;
#define CHECK(cond)                                                                        \
    do {                                                                                   \
        if (!(cond)) {                                                                     \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);       \
            test_failures++;                                                               \
        }                                                                                  \
    } while (0)
#define CHECK_MSG(cond, ...)                                                               \
    do {                                                                                   \
        if (!(cond)) {                                                                     \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond);       \
            fprintf(stderr, __VA_ARGS__);                                                  \
            fputc('\n', stderr);                                                           \
            test_failures++;                                                               \
        }                                                                                  \
    } while (0)

/* Prints a summary; the exit code for main. */
int test_done(const char *name);

#endif
