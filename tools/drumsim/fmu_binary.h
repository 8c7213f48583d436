/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu_binary.h: loads binaries/<platform>/<modelIdentifier>.so (linux64 on 64-bit Linux) with dlopen (RTLD_LOCAL) and resolves
 * the fmi2 functions, naming every one that is missing. */
#ifndef DRUMSIM_FMU_BINARY_H
#define DRUMSIM_FMU_BINARY_H

#include "fmi2.h"
#include "fmi2_functions.h"

/* The binaries folder of the platform drumsim was built for (FMI 2.0, section 2.4). */
#include <stdint.h>

#if defined(__linux__)
#define DS_OS "linux"
#elif defined(_WIN32)
#define DS_OS "win"
#elif defined(__APPLE__)
#define DS_OS "darwin"
#else
#error "FMI 2.0 names no binaries folder for this platform"
#endif
#if UINTPTR_MAX == 0xFFFFFFFFFFFFFFFFu
#define DS_PLATFORM DS_OS "64"
#else
#define DS_PLATFORM DS_OS "32"
#endif

typedef struct {
    void *handle;
    char *path;
#define DS_FIELD(name) fmi2##name##TYPE *name;
    FMI2_COMMON_FUNCTIONS(DS_FIELD)
    FMI2_CS_FUNCTIONS(DS_FIELD)
#undef DS_FIELD
} fmi2_api;

/* dir is the unpacked FMU. Fails when the file is absent (listing the platforms the FMU has),
 * when dlopen fails, or when any common or Co-Simulation function is missing. */
int fmu_binary_load(const char *dir, const char *model_identifier, fmi2_api *api, char *err);
void fmu_binary_unload(fmi2_api *api);

#endif
