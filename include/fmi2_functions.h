/* SPDX-License-Identifier: BSD-2-Clause */
/* The 44 functions of the FMI 2.0 C API, listed once, by name without the fmi2 prefix:
 * FMI2_COMMON_FUNCTIONS for both interface types, FMI2_ME_FUNCTIONS for Model Exchange,
 * FMI2_CS_FUNCTIONS for Co-Simulation (FMI 2.0, sections 2.1, 3.2 and 4.2). X(name) is applied
 * to each; fmi2.h declares them from this list, drumsim resolves them from it, and the export
 * check of the FMU reads it. */
#ifndef DRUMFMU_FMI2_FUNCTIONS_H
#define DRUMFMU_FMI2_FUNCTIONS_H

/* The lists keep their layout: clang-format 14 does not settle on one for them. */
/* clang-format off */
#define FMI2_COMMON_FUNCTIONS(X)                                                                                     \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance) X(SetupExperiment)             \
    X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) \
    X(GetString) X(SetReal) X(SetInteger) X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)    \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate) X(GetDirectionalDerivative)

#define FMI2_ME_FUNCTIONS(X)                                                                                         \
    X(EnterEventMode) X(NewDiscreteStates) X(EnterContinuousTimeMode) X(CompletedIntegratorStep) X(SetTime)          \
    X(SetContinuousStates) X(GetDerivatives) X(GetEventIndicators) X(GetContinuousStates)                           \
    X(GetNominalsOfContinuousStates)

#define FMI2_CS_FUNCTIONS(X)                                                                                         \
    X(SetRealInputDerivatives) X(GetRealOutputDerivatives) X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus)      \
    X(GetIntegerStatus) X(GetBooleanStatus) X(GetStringStatus)

#define FMI2_ALL_FUNCTIONS(X) FMI2_COMMON_FUNCTIONS(X) FMI2_ME_FUNCTIONS(X) FMI2_CS_FUNCTIONS(X)
/* clang-format on */

#endif
