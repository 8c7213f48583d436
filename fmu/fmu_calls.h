/* SPDX-License-Identifier: BSD-2-Clause */
/* In which states each fmi2 function may be called: the co-simulation table of FMI 2.0
 * (section 4.2.4). A call outside its set returns fmi2Error with a logged message and
 * leaves the state as it was.
 *
 *                          inst init done fail term err
 * SetDebugLogging           x    x    x    x    x    x
 * FreeInstance              x    x    x    x    x    x         (always: it must not leak)
 * SetupExperiment           x
 * EnterInitializationMode   x
 * ExitInitializationMode         x
 * Terminate                           x    x
 * Reset                     x    x    x    x    x    x
 * GetReal/Integer/...            x    x    x    x    x
 * SetReal/Integer/...       x    x    x                  (done: inputs only)
 * Get/Set/FreeFMUstate,     x    x    x    x    x    x
 *   (De)Serialize...
 * GetDirectionalDerivative       x    x    x    x    x
 * SetRealInputDerivatives   x    x    x
 * GetRealOutputDerivatives            x    x    x    x
 * DoStep                              x
 * CancelStep                                             (only while a step is pending: never)
 * Get*Status                          x    x    x
 *
 * inst = instantiated, init = initializationMode, done = stepComplete, fail = stepFailed,
 * term = terminated, err = error. The functions this FMU does not provide (Model Exchange,
 * derivatives) answer fmi2Error in every state (fmu_unsupported.c).
 *
 * FMU_NESTABLE_*: whether the function may run while another fmi2 call on the same instance
 * is in progress (the host's logger calling back). Only what reads values, status or
 * serialized bytes may, and fmi2SetDebugLogging, which changes only what is reported: the
 * outer call is in the middle of changing the instance, holds pointers into it (the model,
 * an FMU state) and carries on once the logger returns. fmi2GetFMUstate may not either: the
 * model is then between two communication points, not at one a master could come back to. */
#ifndef DRUMFMU_FMU_CALLS_H
#define DRUMFMU_FMU_CALLS_H

#include "fmu_state.h"

#define FMU_LIVE                                                                                                       \
    (FMU_INSTANTIATED | FMU_INITIALIZATION_MODE | FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED | FMU_ERROR)
#define FMU_HAS_VALUES (FMU_INITIALIZATION_MODE | FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED | FMU_ERROR)
#define FMU_SETTABLE (FMU_INSTANTIATED | FMU_INITIALIZATION_MODE | FMU_STEP_COMPLETE)
#define FMU_STEPPED (FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED)

#define FMU_ALLOW_fmi2SetDebugLogging FMU_LIVE
#define FMU_ALLOW_fmi2FreeInstance FMU_ALL_STATES
#define FMU_ALLOW_fmi2SetupExperiment FMU_INSTANTIATED
#define FMU_ALLOW_fmi2EnterInitializationMode FMU_INSTANTIATED
#define FMU_ALLOW_fmi2ExitInitializationMode FMU_INITIALIZATION_MODE
#define FMU_ALLOW_fmi2Terminate (FMU_STEP_COMPLETE | FMU_STEP_FAILED)
#define FMU_ALLOW_fmi2Reset FMU_LIVE

#define FMU_ALLOW_fmi2GetReal FMU_HAS_VALUES
#define FMU_ALLOW_fmi2GetInteger FMU_HAS_VALUES
#define FMU_ALLOW_fmi2GetBoolean FMU_HAS_VALUES
#define FMU_ALLOW_fmi2GetString FMU_HAS_VALUES
#define FMU_ALLOW_fmi2SetReal FMU_SETTABLE
#define FMU_ALLOW_fmi2SetInteger FMU_SETTABLE
#define FMU_ALLOW_fmi2SetBoolean FMU_SETTABLE
#define FMU_ALLOW_fmi2SetString FMU_SETTABLE

#define FMU_ALLOW_fmi2GetFMUstate FMU_LIVE
#define FMU_ALLOW_fmi2SetFMUstate FMU_LIVE
#define FMU_ALLOW_fmi2FreeFMUstate FMU_LIVE
#define FMU_ALLOW_fmi2SerializedFMUstateSize FMU_LIVE
#define FMU_ALLOW_fmi2SerializeFMUstate FMU_LIVE
#define FMU_ALLOW_fmi2DeSerializeFMUstate FMU_LIVE

#define FMU_ALLOW_fmi2GetDirectionalDerivative FMU_HAS_VALUES
#define FMU_ALLOW_fmi2SetRealInputDerivatives FMU_SETTABLE
#define FMU_ALLOW_fmi2GetRealOutputDerivatives (FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED | FMU_ERROR)
#define FMU_ALLOW_fmi2DoStep FMU_STEP_COMPLETE
#define FMU_ALLOW_fmi2CancelStep 0u
#define FMU_ALLOW_fmi2GetStatus FMU_STEPPED
#define FMU_ALLOW_fmi2GetRealStatus FMU_STEPPED
#define FMU_ALLOW_fmi2GetIntegerStatus FMU_STEPPED
#define FMU_ALLOW_fmi2GetBooleanStatus FMU_STEPPED
#define FMU_ALLOW_fmi2GetStringStatus FMU_STEPPED

#define FMU_NESTABLE_fmi2SetDebugLogging 1
#define FMU_NESTABLE_fmi2FreeInstance 0
#define FMU_NESTABLE_fmi2SetupExperiment 0
#define FMU_NESTABLE_fmi2EnterInitializationMode 0
#define FMU_NESTABLE_fmi2ExitInitializationMode 0
#define FMU_NESTABLE_fmi2Terminate 0
#define FMU_NESTABLE_fmi2Reset 0
#define FMU_NESTABLE_fmi2GetReal 1
#define FMU_NESTABLE_fmi2GetInteger 1
#define FMU_NESTABLE_fmi2GetBoolean 1
#define FMU_NESTABLE_fmi2GetString 1
#define FMU_NESTABLE_fmi2SetReal 0
#define FMU_NESTABLE_fmi2SetInteger 0
#define FMU_NESTABLE_fmi2SetBoolean 0
#define FMU_NESTABLE_fmi2SetString 0
#define FMU_NESTABLE_fmi2GetFMUstate 0
#define FMU_NESTABLE_fmi2SetFMUstate 0
#define FMU_NESTABLE_fmi2FreeFMUstate 0
#define FMU_NESTABLE_fmi2SerializedFMUstateSize 1
#define FMU_NESTABLE_fmi2SerializeFMUstate 1
#define FMU_NESTABLE_fmi2DeSerializeFMUstate 0
#define FMU_NESTABLE_fmi2GetDirectionalDerivative 1
#define FMU_NESTABLE_fmi2SetRealInputDerivatives 0
#define FMU_NESTABLE_fmi2GetRealOutputDerivatives 1
#define FMU_NESTABLE_fmi2DoStep 0
#define FMU_NESTABLE_fmi2CancelStep 0
#define FMU_NESTABLE_fmi2GetStatus 1
#define FMU_NESTABLE_fmi2GetRealStatus 1
#define FMU_NESTABLE_fmi2GetIntegerStatus 1
#define FMU_NESTABLE_fmi2GetBooleanStatus 1
#define FMU_NESTABLE_fmi2GetStringStatus 1

#endif
