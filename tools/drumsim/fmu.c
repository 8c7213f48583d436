/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu.c: see fmu.h. */
#include "fmu.h"

#include "util.h"
#include "validate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Percent-encodes a path into a file:// URI (RFC 3986 unreserved characters and '/' kept). */
static char *file_uri(const char *path)
{
    size_t n = strlen(path);
    char *u = ds_malloc(8 + 3 * n + 2);
    strcpy(u, "file://");
    char *o = u + 7;
    for (const unsigned char *p = (const unsigned char *)path; *p; p++) {
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || strchr("-._~/", *p))
            *o++ = (char)*p;
        else
            o += sprintf(o, "%%%02X", *p);
    }
    *o = '\0';
    return u;
}

int ds_fmu_open(const char *path, int load_binary, ds_fmu *f, char *err)
{
    memset(f, 0, sizeof *f);
    f->path = ds_strdup(path);
    char e2[DS_ERRLEN];
    if (fmu_archive_open(path, &f->ar, e2)) {
        ds_fail(err, "%s", e2);
        goto fail;
    }
    char *mdpath = ds_sprintf("%s/modelDescription.xml", f->ar.dir);
    int rc = ds_read_file(mdpath, 64u << 20, &f->xml, &f->xml_len, e2);
    free(mdpath);
    if (rc || md_parse(f->xml, f->xml_len, &f->md, e2)) {
        ds_fail(err, "%s: %s", path, e2);
        goto fail;
    }
    ds_validate_rules(&f->md, &f->findings);
    const ds_finding *ess = ds_diag_first_error(&f->findings, 1);
    if (ess) {
        ds_fail(err, "%s: modelDescription.xml: %s", path, ess->msg);
        goto fail;
    }
    char *res = ds_sprintf("%s/resources", f->ar.dir);
    f->resource_uri = file_uri(res);
    free(res);
    if (!load_binary) return 0;
    if (!f->md.cs.present) {
        ds_fail(err, "%s: the FMU has no <CoSimulation> element: drumsim runs Co-Simulation FMUs only%s", path,
                f->md.me.present ? " (this one is Model Exchange)" : "");
        goto fail;
    }
    if (fmu_binary_load(f->ar.dir, f->md.cs.model_identifier, &f->api, e2)) {
        ds_fail(err, "%s: %s", path, e2);
        goto fail;
    }
    f->loaded = 1;
    return 0;
fail:
    ds_fmu_close(f);
    return -1;
}

void ds_fmu_close(ds_fmu *f)
{
    if (f->loaded) fmu_binary_unload(&f->api);
    fmu_archive_remove(&f->ar);
    md_free(&f->md);
    ds_diag_free(&f->findings);
    free(f->xml);
    free(f->resource_uri);
    free(f->path);
    memset(f, 0, sizeof *f);
}

void ds_fmu_warn_findings(const ds_fmu *f)
{
    size_t n = ds_diag_count(&f->findings, DS_ERROR);
    const ds_finding *first = ds_diag_first_error(&f->findings, 0);
    if (!n || !first) return;
    fprintf(stderr, "drumsim: warning: %s breaks %zu FMI 2.0 rule%s (first: %s); 'drumsim validate' lists them\n",
            f->path, n, n > 1 ? "s" : "", first->msg);
}
