/* fmu_binary.h: loads binaries/linux64/<modelIdentifier>.so with dlopen (RTLD_LOCAL) and resolves
 * the fmi2 functions, naming every one that is missing. */
#ifndef DRUMSIM_FMU_BINARY_H
#define DRUMSIM_FMU_BINARY_H

#include "fmi2.h"
#include "fmi2_functions.h"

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
