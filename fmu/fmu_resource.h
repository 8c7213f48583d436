/* SPDX-License-Identifier: BSD-2-Clause */
/* fmuResourceLocation, the file: URI of the unpacked resources folder. */
#ifndef DRUMFMU_FMU_RESOURCE_H
#define DRUMFMU_FMU_RESOURCE_H

/* uri to a plain path without trailing slash. Returns 1 with *path malloc'ed, 0 when uri is
 * not a local file: URI, -1 when out of memory. */
int fmu_resource_path(const char *uri, char **path);

#endif
