/* SPDX-License-Identifier: BSD-2-Clause */
/* The byte format of fmi2SerializeFMUstate (fmu_serialize.c describes it). */
#ifndef DRUMFMU_FMU_SERIALIZE_H
#define DRUMFMU_FMU_SERIALIZE_H

#include "fmu_snapshot.h"

#include <stddef.h>

size_t fmu_snapshot_serialized_size(const fmu_snapshot *snap);
/* len must be fmu_snapshot_serialized_size(snap). */
void fmu_snapshot_write(const fmu_snapshot *snap, unsigned char *buf, size_t len);
/* A new snapshot of s from buf; NULL, after logging why, when buf is not a state this build
 * can read. */
fmu_snapshot *fmu_snapshot_read(fmu *s, const unsigned char *buf, size_t len);

#endif
