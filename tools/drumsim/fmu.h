/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu.h: an opened FMU: unpacked archive, model description, rule findings and (optionally) the
 * loaded binary. */
#ifndef DRUMSIM_FMU_H
#define DRUMSIM_FMU_H

#include "diag.h"
#include "fmu_archive.h"
#include "fmu_binary.h"
#include "model_description.h"

#include <stddef.h>

typedef struct {
    char *path;
    fmu_archive ar;
    char *xml; /* modelDescription.xml as read */
    size_t xml_len;
    model_description md;
    ds_diag findings; /* ds_validate_rules on md */
    int loaded;       /* binary loaded */
    fmi2_api api;
    char *resource_uri; /* file:// URI of resources/, passed to fmi2Instantiate */
} ds_fmu;

/* Unpacks and reads the FMU; refuses it when a finding is essential. With load_binary, also
 * requires <CoSimulation> and loads the binary. */
int ds_fmu_open(const char *path, int load_binary, ds_fmu *f, char *err);
void ds_fmu_close(ds_fmu *f);

/* One stderr line summing up non-essential rule errors, if there are any. */
void ds_fmu_warn_findings(const ds_fmu *f);

#endif
