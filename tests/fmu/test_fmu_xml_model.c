/* SPDX-License-Identifier: BSD-2-Clause */
/* modelDescription.xml against the model API: every DRUM_P_* and DRUM_Y_* id appears in the
 * xml exactly once (the build already refuses otherwise; this says which), the types match,
 * and each parameter's xml min, max and start equal drum_param_table(). */
#include "testkit.h"
#include "fmu_vars.h"

#include <math.h>
#include <string.h>

static void ids_once(void)
{
    int p_seen[DRUM_P_COUNT] = {0}, y_seen[DRUM_Y_COUNT] = {0}, in_seen[FMU_IN_COUNT] = {0};
    for (int i = 0; i < fmu_var_count; i++) {
        const fmu_var *v = &fmu_vars[i];
        /* an index out of range is a failure and counts for no entry */
        int *seen = NULL, count = 0;
        switch (v->causality) {
        case FMU_PARAMETER: seen = p_seen, count = DRUM_P_COUNT; break;
        case FMU_INPUT: seen = in_seen, count = FMU_IN_COUNT; break;
        case FMU_OUTPUT:
        case FMU_LOCAL: seen = y_seen, count = DRUM_Y_COUNT; break;
        }
        if (seen && v->index >= 0 && v->index < count)
            seen[v->index]++;
        else
            FAIL("%s: index %d outside [0, %d) for its causality %d", v->name, v->index, count, (int)v->causality);
    }
    const drum_param_info *t = drum_param_table();
    for (int i = 0; i < DRUM_P_COUNT; i++)
        CHECK_MSG(p_seen[i] == 1, "DRUM_P_%s appears %d times", t[i].name, p_seen[i]);
    for (int i = 0; i < DRUM_Y_COUNT; i++) CHECK_MSG(y_seen[i] == 1, "DRUM_Y_ id %d appears %d times", i, y_seen[i]);
    for (int i = 0; i < FMU_IN_COUNT; i++) CHECK_MSG(in_seen[i] == 1, "input %d appears %d times", i, in_seen[i]);
}

static void parameters_agree(void)
{
    const drum_param_info *t = drum_param_table();
    double defaults[DRUM_P_COUNT];
    drum_params_default(defaults);
    for (int i = 0; i < DRUM_P_COUNT; i++) {
        const fmu_var *v = fmu_param_var((drum_param_id)i);
        CHECK_MSG(strcmp(v->name, t[i].name) == 0, "xml %s for DRUM_P_%s", v->name, t[i].name);
        CHECK_MSG(v->has_min && v->min == t[i].min, "%s: xml min %.17g, model %.17g", t[i].name, v->min, t[i].min);
        CHECK_MSG(v->has_max && v->max == t[i].max, "%s: xml max %.17g, model %.17g", t[i].name, v->max, t[i].max);
        CHECK_MSG(v->has_start && v->start == t[i].start, "%s: xml start %.17g, model %.17g", t[i].name, v->start,
                  t[i].start);
        CHECK_MSG(defaults[i] == v->start, "%s: drum_params_default %.17g, xml start %.17g", t[i].name, defaults[i],
                  v->start);
        CHECK_MSG((v->type == FMU_INTEGER) == (t[i].is_integer != 0), "%s: xml type and is_integer disagree",
                  t[i].name);
        CHECK_MSG(v->variability == FMU_FIXED, "%s should be fixed", t[i].name);
        char msg[256];
        CHECK_MSG(drum_param_check_one((drum_param_id)i, v->start, msg, sizeof msg) == DRUM_OK, "%s", msg);
    }
    char msg[512];
    CHECK_MSG(drum_params_check(defaults, msg, sizeof msg) == DRUM_OK, "the start values as a set: %s", msg);
}

static void outputs_typed(void)
{
    for (int i = 0; i < fmu_var_count; i++) {
        const fmu_var *v = &fmu_vars[i];
        if (v->causality != FMU_OUTPUT && v->causality != FMU_LOCAL) continue;
        int integral = v->index == DRUM_Y_avalanches || v->index == DRUM_Y_steps || v->index == DRUM_Y_rhs_evals ||
                       v->index == DRUM_Y_jac_evals;
        if (v->index == DRUM_Y_flowing)
            CHECK(v->type == FMU_BOOLEAN);
        else if (integral)
            CHECK_MSG(v->type == FMU_INTEGER, "%s should be Integer", v->name);
        else
            CHECK_MSG(v->type == FMU_REAL, "%s should be Real", v->name);
        CHECK_MSG(!v->has_start, "%s is calculated and must have no start", v->name);
    }
    CHECK(fmu_input_var(FMU_IN_Omega)->type == FMU_REAL && isfinite(fmu_input_var(FMU_IN_Omega)->start));
}

int main(void)
{
    ids_once();
    parameters_agree();
    outputs_typed();
    CHECK(fmu_guid[0] == '{' && strlen(fmu_guid) == 38);
    CHECK(strcmp(fmu_model_identifier, "RotatingDrum") == 0);
    return test_done("test_fmu_xml_model");
}
