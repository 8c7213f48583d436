/* SPDX-License-Identifier: BSD-2-Clause */
/* validate.h: the FMI 2.0 rules a model description must keep, checked without and with the XSD. */
#ifndef DRUMSIM_VALIDATE_H
#define DRUMSIM_VALIDATE_H

#include "diag.h"
#include "model_description.h"

#include <stddef.h>

/* The rules that need no schema: unique names and value references per type, the legal
 * causality/variability/initial combinations, start values where required and only where allowed,
 * ModelStructure indices and lists, declared types and units, DefaultExperiment sanity.
 * Findings drumsim cannot run with are marked essential. */
void ds_validate_rules(const model_description *md, ds_diag *d);

/* Validates xml against <dir>/fmi2ModelDescription.xsd. 0 when the check ran (findings, if any,
 * are in d), -1 when the schema could not be loaded (err says why). */
int ds_validate_xsd(const char *xml, size_t len, const char *xsd_dir, ds_diag *d, char *err);

/* Finds an FMI 2.0 XSD folder: $DRUMSIM_XSD_DIR, then fmpy's schema/fmi2 in the site-packages of
 * $VIRTUAL_ENV and of the venv drumsim was configured with. Returns a fresh string or NULL. */
char *ds_find_xsd_dir(void);

#endif
