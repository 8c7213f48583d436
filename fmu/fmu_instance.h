/* One FMU instance: everything it owns, and the state machine every fmi2 function
 * passes through. Instances share nothing, so any number may live in one process and
 * separate instances may be driven from separate threads. */
#ifndef DRUMFMU_FMU_INSTANCE_H
#define DRUMFMU_FMU_INSTANCE_H

#include <locale.h>
#include <stdint.h>

#include "drum.h"
#include "fmi2.h"
#include "fmu_log.h"
#include "fmu_vars.h"

/* The co-simulation states of the FMI 2.0 state machine, as bits so that each function
 * can name the set in which it may be called (fmu_calls.h). stepInProgress and
 * stepCanceled never occur: fmi2DoStep is synchronous. */
typedef enum {
    FMU_INSTANTIATED = 1u << 0,
    FMU_INITIALIZATION_MODE = 1u << 1,
    FMU_STEP_COMPLETE = 1u << 2,
    FMU_STEP_FAILED = 1u << 3,
    FMU_TERMINATED = 1u << 4,
    FMU_ERROR = 1u << 5,
    FMU_FATAL = 1u << 6
} fmu_state;

#define FMU_ALL_STATES 0x7Fu

/* Catches a host passing something that is not (or no longer) one of our instances. */
#define FMU_INSTANCE_MAGIC 0x44724d46u

typedef struct fmu {
    uint32_t magic;
    fmu_state state;
    char *name;
    fmi2CallbackLogger logger; /* never NULL */
    fmi2ComponentEnvironment env;
    char *resource_dir; /* decoded path of fmuResourceLocation, NULL when none was given */
    unsigned log_mask;  /* bit per fmu_log_category */

    /* A "C" numeric locale made current for the duration of each call that formats
     * numbers, so that messages do not depend on the host's LC_NUMERIC. */
    locale_t c_locale;
    locale_t host_locale;
    /* fmi2 calls in progress on this instance: more than one when the host's logger calls
     * back into the FMU; only the outermost call saves and restores the host's locale. While
     * one is in progress the instance is half way through a change, so a nested call may only
     * read (fmu_calls.h), and a nested fmi2FreeInstance is carried out as the outermost call
     * returns. */
    int call_depth;
    const char *outer_call; /* the outermost call's name, for messages */
    int free_pending;

    double p[DRUM_P_COUNT];   /* parameter values as set by the host */
    int rtol_set;             /* the host set rtol: fmi2SetupExperiment's tolerance then yields to it */
    double in[FMU_IN_COUNT];  /* inputs */
    double t_start, t_stop;
    int stop_defined;

    struct fmu_snapshot *snapshots; /* the FMU states this instance made and nobody freed */

    drum *m;                  /* NULL until first needed */
    double m_p[DRUM_P_COUNT]; /* the parameters m was created with */
} fmu;

const char *fmu_state_name(fmu_state st);

/* Entry and exit of every fmi2 function that takes an instance. fmu_begin returns NULL,
 * after logging why when it can, for an invalid instance or a call the current state does
 * not allow; otherwise it traces the call and makes the C locale current. fmu_finish
 * restores the host's locale and returns the status. */
fmu *fmu_begin(fmi2Component c, unsigned allowed, int nestable, const char *function, int trace);
fmi2Status fmu_finish(fmu *s, fmi2Status status);

#define FMU_BEGIN(c, function) fmu_begin((c), FMU_ALLOW_##function, FMU_NESTABLE_##function, #function, 1)
/* For functions that trace themselves, with their arguments. */
#define FMU_BEGIN_UNTRACED(c, function) fmu_begin((c), FMU_ALLOW_##function, FMU_NESTABLE_##function, #function, 0)

/* Parameters and inputs back to the start values of modelDescription.xml. */
void fmu_set_start_values(fmu *s);

/* The model for the current parameters: created on first use and re-created when a
 * parameter changed since (initialization mode). Logs and returns fmi2Error when the
 * parameters do not form a valid set. */
fmi2Status fmu_model_ready(fmu *s);
void fmu_model_drop(fmu *s);
/* Hands the glue's input values to the model. */
fmi2Status fmu_model_apply_inputs(fmu *s);
double fmu_time(const fmu *s);
/* How far fmi2DoStep's currentCommunicationPoint may lie from the FMU's time now for a step h,
 * and how far past a defined stopTime a step may end (fmu_cosim.c says why). */
double fmu_time_tolerance(double now, double h);
double fmu_stop_margin(double t_stop);

/* fmuResourceLocation (a file: URI) to a plain path without trailing slash. Returns 1 with
 * *path malloc'ed, 0 when uri is not a local file: URI, -1 when out of memory. */
int fmu_resource_path(const char *uri, char **path);

#include "fmu_calls.h"

#endif
