/* SPDX-License-Identifier: BSD-2-Clause */
/* The co-simulation states of the FMI 2.0 state machine (FMI 2.0, section 4.2.4), as bits so
 * that each function can name the set in which it may be called (fmu_calls.h). stepInProgress
 * and stepCanceled never occur: fmi2DoStep is synchronous, and no call leads to fatal. */
#ifndef DRUMFMU_FMU_STATE_H
#define DRUMFMU_FMU_STATE_H

#include <stddef.h>

typedef enum {
    FMU_INSTANTIATED = 1u << 0,
    FMU_INITIALIZATION_MODE = 1u << 1,
    FMU_STEP_COMPLETE = 1u << 2,
    FMU_STEP_FAILED = 1u << 3,
    FMU_TERMINATED = 1u << 4,
    FMU_ERROR = 1u << 5
} fmu_state;

#define FMU_ALL_STATES 0x3Fu

/* The state's name in the standard's words ("stepComplete"). */
const char *fmu_state_name(fmu_state st);
/* The names of the states in the set `allowed`, comma-separated, into out ("" for none). */
void fmu_state_names(unsigned allowed, char *out, size_t len);

#endif
