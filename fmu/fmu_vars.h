/* SPDX-License-Identifier: BSD-2-Clause */
/* The FMU's variables as the glue sees them. The table itself is generated from
 * modelDescription.xml by fmu_vrgen (fmu_vr_table.c in the build tree), so a value reference
 * is never written by hand and a name the model API lacks fails to compile. */
#ifndef DRUMFMU_FMU_VARS_H
#define DRUMFMU_FMU_VARS_H

#include "drum.h"
#include "fmi2.h"

typedef enum { FMU_REAL, FMU_INTEGER, FMU_BOOLEAN } fmu_type;
typedef enum { FMU_PARAMETER, FMU_INPUT, FMU_OUTPUT, FMU_LOCAL } fmu_causality;
typedef enum { FMU_FIXED, FMU_TUNABLE, FMU_DISCRETE, FMU_CONTINUOUS } fmu_variability;

/* Inputs are held by the glue, not by the model, so they get their own index space. */
typedef enum { FMU_IN_Omega, FMU_IN_COUNT } fmu_input_id;

typedef struct {
    fmi2ValueReference vr;
    const char *name;
    fmu_type type;
    fmu_causality causality;
    fmu_variability variability;
    int index; /* drum_param_id, drum_output_id or fmu_input_id, by causality */
    int has_start, has_min, has_max;
    double start, min, max;
} fmu_var;

/* Generated data (fmu_vr_table.c). */
extern const char fmu_guid[];
extern const char fmu_model_identifier[];
extern const fmu_var fmu_vars[];
extern const int fmu_var_count;
extern const int fmu_vr_index[];    /* vr -> position in fmu_vars, -1 for a gap */
extern const unsigned fmu_vr_limit; /* one past the largest vr */
extern const int fmu_param_index[DRUM_P_COUNT];
extern const int fmu_input_index[FMU_IN_COUNT];

/* NULL for a value reference the FMU does not have. */
static inline const fmu_var *fmu_var_find(fmi2ValueReference vr)
{
    return vr < fmu_vr_limit && fmu_vr_index[vr] >= 0 ? &fmu_vars[fmu_vr_index[vr]] : 0;
}

static inline const fmu_var *fmu_param_var(drum_param_id id) { return &fmu_vars[fmu_param_index[id]]; }
static inline const fmu_var *fmu_input_var(fmu_input_id id) { return &fmu_vars[fmu_input_index[id]]; }

#endif
