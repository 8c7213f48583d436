/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_validate.c: `drumsim validate FMU`, the FMI 2.0 rules without a schema, then the XSD when one
 * is given (--xsd DIR) or found in the installed fmpy package. */
#include "commands.h"
#include "fmu_archive.h"
#include "fmu_binary.h"
#include "model_description.h"
#include "util.h"
#include "validate.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static const char *sev_name(ds_severity s) { return s == DS_ERROR ? "error" : s == DS_WARNING ? "warning" : "note"; }

int ds_cmd_validate(const ds_options *o, FILE *out)
{
    char err[DS_ERRLEN];
    fmu_archive ar;
    if (fmu_archive_open(o->fmu, &ar, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        return 2;
    }
    char *path = ds_sprintf("%s/modelDescription.xml", ar.dir);
    char *xml = NULL;
    size_t len = 0;
    model_description md;
    int rc = ds_read_file(path, 64u << 20, &xml, &len, err);
    free(path);
    if (rc || md_parse(xml, len, &md, err)) {
        fprintf(stderr, "drumsim: %s: %s\n", o->fmu, err);
        free(xml);
        fmu_archive_remove(&ar);
        return 2;
    }
    ds_diag d = {0};
    ds_validate_rules(&md, &d);
    /* The binary must be where the standard puts it (not loaded: validation runs no FMU code). */
    for (int k = 0; k < 2; k++) {
        const md_interface *f = k ? &md.me : &md.cs;
        if (!f->present || !f->model_identifier) continue;
        char *so = ds_sprintf("%s/binaries/" DS_PLATFORM "/%s.so", ar.dir, f->model_identifier);
        if (access(so, R_OK) != 0)
            ds_diag_add(&d, DS_WARNING, 0, f->line,
                        "no binaries/" DS_PLATFORM "/%s.so: the FMU cannot run on this platform", f->model_identifier);
        free(so);
    }
    char schema_note[DS_ERRLEN + 64];
    char *xsd = o->no_xsd ? NULL : o->xsd ? ds_strdup(o->xsd) : ds_find_xsd_dir();
    if (o->no_xsd)
        snprintf(schema_note, sizeof schema_note, "schema check skipped (--no-xsd)");
    else if (!xsd)
        snprintf(schema_note, sizeof schema_note, "schema check skipped: no FMI 2.0 XSD found (give --xsd DIR)");
    else if (ds_validate_xsd(xml, len, xsd, &d, err)) {
        fprintf(stderr, "drumsim: %s\n", err);
        if (o->xsd) {
            free(xsd);
            free(xml);
            md_free(&md);
            ds_diag_free(&d);
            fmu_archive_remove(&ar);
            return 2;
        }
        snprintf(schema_note, sizeof schema_note, "schema check skipped: %s", err);
    } else
        snprintf(schema_note, sizeof schema_note, "checked against the XSD in %s", xsd);
    for (size_t i = 0; i < d.n; i++) fprintf(out, "%s: %s: %s\n", o->fmu, sev_name(d.items[i].sev), d.items[i].msg);
    size_t ne = ds_diag_count(&d, DS_ERROR), nw = ds_diag_count(&d, DS_WARNING);
    fprintf(out, "%s: %zu error%s, %zu warning%s; %s\n", o->fmu, ne, ne == 1 ? "" : "s", nw, nw == 1 ? "" : "s",
            schema_note);
    free(xsd);
    free(xml);
    md_free(&md);
    ds_diag_free(&d);
    fmu_archive_remove(&ar);
    return ne ? 1 : 0;
}
