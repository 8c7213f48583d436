/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_info.c: `drumsim info FMU`, a readable summary of the model description, values shown in
 * display units where the FMU declares them. */
#include "commands.h"
#include "fmu.h"
#include "units.h"
#include "util.h"

#include <stdio.h>
#include <string.h>

static void print_flag_list(FILE *out, const md_interface *f)
{
    struct {
        const char *name;
        int on;
    } flags[] = {
        {"canHandleVariableCommunicationStepSize", f->can_handle_variable_step},
        {"canGetAndSetFMUstate", f->can_get_and_set_state},
        {"canSerializeFMUstate", f->can_serialize_state},
        {"canInterpolateInputs", f->can_interpolate_inputs},
        {"providesDirectionalDerivative", f->provides_directional_derivative},
        {"canRunAsynchronuously", f->can_run_asynchronuously},
        {"canBeInstantiatedOnlyOncePerProcess", f->can_be_instantiated_only_once},
        {"canNotUseMemoryManagementFunctions", f->can_not_use_memory_management},
        {"needsExecutionTool", f->needs_execution_tool},
    };
    int any = 0;
    fprintf(out, "  yes:");
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
        if (flags[i].on) fprintf(out, " %s", flags[i].name), any = 1;
    if (!any) fprintf(out, " (none)");
    fprintf(out, "\n  no: ");
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
        if (!flags[i].on) fprintf(out, " %s", flags[i].name);
    fprintf(out, "\n");
    if (f->max_output_derivative_order)
        fprintf(out, "  maxOutputDerivativeOrder: %u\n", f->max_output_derivative_order);
}

/* The unit of the values drumsim reads, sets and writes to CSV comes first; the display unit
 * (what --display and a person use, and what --set accepts as a suffix) follows in parentheses. */
static void unit_label(const model_description *md, const md_variable *v, char *buf, size_t n)
{
    ds_display d = ds_display_of(md, v);
    if (d.display)
        snprintf(buf, n, "%s (%s)", d.unit ? d.unit : "1", d.display);
    else
        snprintf(buf, n, "%s", d.unit ? d.unit : "");
}

/* "0.6108652382 rad (35 deg)", "0.02 rad/s", "200". */
static void value_both(const model_description *md, const md_variable *v, double x, char *buf, size_t n)
{
    ds_display d = ds_display_of(md, v);
    if (d.display)
        snprintf(buf, n, "%.10g %s (%.10g %s)", x, d.unit ? d.unit : "", ds_to_display(&d, x), d.display);
    else if (d.unit)
        snprintf(buf, n, "%.10g %s", x, d.unit);
    else
        snprintf(buf, n, "%.10g", x);
}

static void range_both(const model_description *md, const md_variable *v, char *buf, size_t n)
{
    char lo[40] = "-inf", hi[40] = "inf", dlo[40] = "-inf", dhi[40] = "inf";
    ds_display d = ds_display_of(md, v);
    if (v->a.has_min)
        snprintf(lo, sizeof lo, "%.10g", v->a.min), snprintf(dlo, sizeof dlo, "%.10g", ds_to_display(&d, v->a.min));
    if (v->a.has_max)
        snprintf(hi, sizeof hi, "%.10g", v->a.max), snprintf(dhi, sizeof dhi, "%.10g", ds_to_display(&d, v->a.max));
    if (v->type == MD_REAL && d.display)
        snprintf(buf, n, "[%s, %s] %s ([%s, %s] %s)", lo, hi, d.unit ? d.unit : "", dlo, dhi, d.display);
    else if (v->type == MD_REAL && d.unit)
        snprintf(buf, n, "[%s, %s] %s", lo, hi, d.unit);
    else
        snprintf(buf, n, "[%s, %s]", lo, hi);
}

static void print_variable(FILE *out, const model_description *md, const md_variable *v, int show_value)
{
    char start[120] = "", range[200] = "", unit[120];
    if (show_value && v->start) {
        if (v->type == MD_REAL)
            value_both(md, v, v->start_num, start, sizeof start);
        else
            snprintf(start, sizeof start, "%s", ds_clip(v->start, 60));
    }
    if (v->a.has_min || v->a.has_max) range_both(md, v, range, sizeof range);
    fprintf(out, "  %-14s", v->name);
    unit_label(md, v, unit, sizeof unit);
    if (show_value)
        fprintf(out, " %-30s", start[0] ? start : "(no start)");
    else
        fprintf(out, " %-16s", unit);
    fprintf(out, " %-11s %-10s", md_type_name(v->type), md_variability_name(v->variability));
    if (range[0]) fprintf(out, " range %s", range);
    if (v->description) fprintf(out, "  %s", ds_clip(v->description, 100));
    fprintf(out, "\n");
}

static void print_group(FILE *out, const model_description *md, const char *title, md_causality c, int show_value)
{
    size_t n = 0;
    for (size_t i = 0; i < md->nvars; i++) n += md->vars[i].causality == c;
    if (!n) return;
    fprintf(out, "%s (%zu):\n", title, n);
    for (size_t i = 0; i < md->nvars; i++)
        if (md->vars[i].causality == c) print_variable(out, md, &md->vars[i], show_value);
}

int ds_cmd_info(const ds_options *o, FILE *out)
{
    ds_fmu f;
    char err[DS_ERRLEN];
    if (ds_fmu_open(o->fmu, 0, &f, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        return 2;
    }
    const model_description *md = &f.md;
    fprintf(out, "model:        %s%s%s\n", md->model_name, md->description ? " - " : "",
            md->description ? md->description : "");
    fprintf(out, "FMI:          %s, guid %s", md->fmi_version, md->guid);
    if (md->generation_tool) fprintf(out, ", generated by %s", md->generation_tool);
    if (md->version) fprintf(out, ", version %s", md->version);
    fprintf(out, "\n");
    if (md->author) fprintf(out, "author:       %s\n", md->author);
    if (md->cs.present) {
        fprintf(out, "Co-Simulation: modelIdentifier %s\n", md->cs.model_identifier);
        print_flag_list(out, &md->cs);
    }
    if (md->me.present)
        fprintf(out, "Model Exchange: modelIdentifier %s (drumsim does not run it)\n", md->me.model_identifier);
    fprintf(out, "experiment:  ");
    if (!md->de.present) fprintf(out, " (no DefaultExperiment)");
    if (md->de.has_start) fprintf(out, " start %g s", md->de.start);
    if (md->de.has_stop) fprintf(out, " stop %g s", md->de.stop);
    if (md->de.has_step) fprintf(out, " step %g s", md->de.step);
    if (md->de.has_tolerance) fprintf(out, " tolerance %g", md->de.tolerance);
    fprintf(out, "\n");
    fprintf(out, "values are in the first unit, as in run's CSV and --set without a suffix; the display unit "
                 "follows in parentheses (run --display, --set NAME=VALUEunit)\n");
    print_group(out, md, "inputs (start, type, variability, range)", MD_INPUT, 1);
    print_group(out, md, "outputs (unit (display unit), type, variability, range)", MD_OUTPUT, 0);
    print_group(out, md, "parameters (default, type, variability, range)", MD_PARAMETER, 1);
    print_group(out, md, "calculated parameters", MD_CALCULATED_PARAMETER, 0);
    size_t locals = 0;
    for (size_t i = 0; i < md->nvars; i++) locals += md->vars[i].causality == MD_LOCAL;
    if (locals) {
        fprintf(out, "locals (%zu):", locals);
        size_t shown = 0;
        for (size_t i = 0; i < md->nvars && shown < 20; i++)
            if (md->vars[i].causality == MD_LOCAL) fprintf(out, " %s", md->vars[i].name), shown++;
        fprintf(out, "%s\n", locals > shown ? " ..." : "");
    }
    if (md->nunits) {
        fprintf(out, "units:");
        for (size_t i = 0; i < md->nunits; i++) {
            const md_unit *u = &md->units[i];
            fprintf(out, " %s", u->name);
            for (size_t k = 0; k < u->ndisplay; k++) {
                fprintf(out, "%s%s = %.10g*%s", k ? ", " : " (", u->display[k].name, u->display[k].factor, u->name);
                if (u->display[k].offset) fprintf(out, " + %.10g", u->display[k].offset);
            }
            if (u->ndisplay) fprintf(out, ")");
            if (i + 1 < md->nunits) fprintf(out, ";");
        }
        fprintf(out, "\n");
    }
    size_t nerr = ds_diag_count(&f.findings, DS_ERROR);
    if (nerr)
        fprintf(out, "note: %zu FMI 2.0 rule%s broken; 'drumsim validate' lists them\n", nerr, nerr > 1 ? "s" : "");
    ds_fmu_close(&f);
    return 0;
}
