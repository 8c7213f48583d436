/* SPDX-License-Identifier: BSD-2-Clause */
/* One FMU instance: everything it owns, and the state machine every fmi2 function
 * passes through. Instances share nothing, so any number may live in one process and
 * separate instances may be driven from separate threads. */
#ifndef DRUMFMU_FMU_INSTANCE_H
#define DRUMFMU_FMU_INSTANCE_H

#include <locale.h>
#include <stdint.h>

#include "drum.h"
#include "fmi2.h"
#include "fmu_calls.h"
#include "fmu_state.h"
#include "fmu_vars.h"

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

    double p[DRUM_P_COUNT];  /* parameter values as set by the host */
    int rtol_set;            /* the host set rtol: fmi2SetupExperiment's tolerance then yields to it */
    double in[FMU_IN_COUNT]; /* inputs */
    double t_start, t_stop;
    int stop_defined;

    struct fmu_snapshot *snapshots; /* the FMU states this instance made and nobody freed */

    drum *m;                  /* NULL until first needed */
    double m_p[DRUM_P_COUNT]; /* the parameters m was created with */
} fmu;

/* A new instance in state instantiated, parameters and inputs at their start values; NULL,
 * after telling the logger why, when memory runs out. */
fmu *fmu_instance_create(const char *name, fmi2CallbackLogger logger, fmi2ComponentEnvironment env,
                         const char *resource_location, int logging_on);

/* Entry and exit of every fmi2 function that takes an instance. fmu_begin returns NULL,
 * after logging why when it can, for an invalid instance or a call the current state does
 * not allow; otherwise it traces the call and makes the C locale current. fmu_finish
 * restores the host's locale, frees the instance when a free is pending and the outermost
 * call returns, and returns the status. */
fmu *fmu_begin(fmi2Component c, unsigned allowed, int nestable, const char *function, int trace);
fmi2Status fmu_finish(fmu *s, fmi2Status status);

#define FMU_BEGIN(c, function) fmu_begin((c), FMU_ALLOW_##function, FMU_NESTABLE_##function, #function, 1)
/* For functions that trace themselves, with their arguments. */
#define FMU_BEGIN_UNTRACED(c, function) fmu_begin((c), FMU_ALLOW_##function, FMU_NESTABLE_##function, #function, 0)

/* fmi2FreeInstance from inside the logger: the outer call still uses the instance, so the
 * free waits for it. Returns 1 when c is an instance with a call in progress (the free is
 * then pending), 0 otherwise. */
int fmu_instance_free_deferred(fmi2Component c);

/* Back to instantiated: no model, parameters and inputs at their start values, no experiment. */
void fmu_instance_reset(fmu *s);

#endif
