/* SPDX-License-Identifier: BSD-2-Clause */
/* The names of the FMI states, for messages. */
#include "fmu_state.h"

#include <string.h>

static const struct {
    fmu_state state;
    const char *name;
} state_names[] = {
    {FMU_INSTANTIATED, "instantiated"},  {FMU_INITIALIZATION_MODE, "initializationMode"},
    {FMU_STEP_COMPLETE, "stepComplete"}, {FMU_STEP_FAILED, "stepFailed"},
    {FMU_TERMINATED, "terminated"},      {FMU_ERROR, "error"},
};

const char *fmu_state_name(fmu_state st)
{
    for (size_t i = 0; i < sizeof state_names / sizeof state_names[0]; i++)
        if (state_names[i].state == st) return state_names[i].name;
    return "unknown";
}

void fmu_state_names(unsigned allowed, char *out, size_t len)
{
    size_t o = 0;
    out[0] = '\0';
    for (size_t i = 0; i < sizeof state_names / sizeof state_names[0]; i++) {
        if (!(allowed & state_names[i].state)) continue;
        size_t n = strlen(state_names[i].name);
        if (o + n + 3 >= len) break;
        if (o) out[o++] = ',', out[o++] = ' ';
        memcpy(out + o, state_names[i].name, n + 1);
        o += n;
    }
}
