/* SPDX-License-Identifier: BSD-2-Clause */
/* FMU states: fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate and their serialized form.
 * Entry points only: fmu_snapshot.c and fmu_serialize.c do the work. */
#include "fmi2.h"
#include "fmu_instance.h"
#include "fmu_log.h"
#include "fmu_serialize.h"
#include "fmu_snapshot.h"

/* FMI lets the host pass a state it got earlier to be overwritten in place. */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *s = FMU_BEGIN(c, fmi2GetFMUstate);
    fmi2Status status = fmi2Error;
    if (s && !FMUstate) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2GetFMUstate: FMUstate is NULL");
    } else if (s && (!*FMUstate || fmu_snapshot_check(s, *FMUstate, "fmi2GetFMUstate"))) {
        fmu_snapshot *snap = fmu_snapshot_take(s);
        if (snap) {
            fmu_snapshot_free(*FMUstate);
            *FMUstate = snap;
            status = fmi2OK;
        }
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu *s = FMU_BEGIN(c, fmi2SetFMUstate);
    fmu_snapshot *snap = s ? fmu_snapshot_check(s, FMUstate, "fmi2SetFMUstate") : NULL;
    return fmu_finish(s, snap ? fmu_snapshot_restore(s, snap) : fmi2Error);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *s = FMU_BEGIN(c, fmi2FreeFMUstate);
    fmi2Status status = fmi2Error;
    if (s && (!FMUstate || !*FMUstate)) {
        status = fmi2OK; /* FMI 2.0, 2.1.8: given a null pointer, the call is ignored */
    } else if (s && fmu_snapshot_check(s, *FMUstate, "fmi2FreeFMUstate")) {
        fmu_snapshot_free(*FMUstate);
        *FMUstate = NULL;
        status = fmi2OK;
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    fmu *s = FMU_BEGIN(c, fmi2SerializedFMUstateSize);
    fmi2Status status = fmi2Error;
    fmu_snapshot *snap = s ? fmu_snapshot_check(s, FMUstate, "fmi2SerializedFMUstateSize") : NULL;
    if (snap && !size) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2SerializedFMUstateSize: size is NULL");
    } else if (snap) {
        *size = fmu_snapshot_serialized_size(snap);
        status = fmi2OK;
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    fmu *s = FMU_BEGIN(c, fmi2SerializeFMUstate);
    fmi2Status status = fmi2Error;
    fmu_snapshot *snap = s ? fmu_snapshot_check(s, FMUstate, "fmi2SerializeFMUstate") : NULL;
    size_t need = snap ? fmu_snapshot_serialized_size(snap) : 0;
    if (snap && (!serializedState || size < need)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "fmi2SerializeFMUstate: the buffer holds %zu bytes; the state needs %zu (fmi2SerializedFMUstateSize)",
                serializedState ? size : 0, need);
    } else if (snap) {
        fmu_snapshot_write(snap, (unsigned char *)serializedState, need);
        status = fmi2OK;
    }
    return fmu_finish(s, status);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    fmu *s = FMU_BEGIN(c, fmi2DeSerializeFMUstate);
    fmi2Status status = fmi2Error;
    if (s && !FMUstate) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2DeSerializeFMUstate: FMUstate is NULL");
    } else if (s) {
        fmu_snapshot *snap = fmu_snapshot_read(s, (const unsigned char *)serializedState, size);
        if (snap) {
            *FMUstate = snap;
            status = fmi2OK;
        }
    }
    return fmu_finish(s, status);
}
