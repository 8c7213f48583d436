/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu_archive.h: unpacks an .fmu (a zip archive) into a private temporary folder with libzip,
 * refusing entries that would land outside it (absolute paths, "..", links) and archives whose
 * declared sizes are absurd. A folder that already holds an unpacked FMU is used in place. */
#ifndef DRUMSIM_FMU_ARCHIVE_H
#define DRUMSIM_FMU_ARCHIVE_H

#include <stddef.h>

typedef struct {
    char *dir;    /* the unpacked FMU's top folder */
    int owned;    /* 1: dir is our temporary folder, removed by fmu_archive_remove */
    size_t files; /* number of files unpacked */
} fmu_archive;

/* Limits of what we unpack. */
#define DS_ZIP_MAX_ENTRIES 100000
#define DS_ZIP_MAX_ENTRY_SIZE (1ull << 30) /* 1 GiB */
#define DS_ZIP_MAX_TOTAL_SIZE (4ull << 30) /* 4 GiB */

int fmu_archive_open(const char *path, fmu_archive *a, char *err);
/* The same for an SSP archive (.ssp), which holds SystemStructure.ssd at its top level. */
int ssp_archive_open(const char *path, fmu_archive *a, char *err);
void fmu_archive_remove(fmu_archive *a);

/* Installs handlers for the fatal signals (SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT) that remove the
 * temporary folders still open, then let the signal take its default course: an FMU that crashes
 * leaves nothing behind in /tmp. */
void fmu_archive_cleanup_on_crash(void);

/* Removes the temporary folders still open with system calls only (no allocation, no stdio): safe
 * in a signal handler, whatever the interrupted code was doing. */
void fmu_archive_remove_all_now(void);

/* Checks an entry name: 0 when it stays inside the folder, -1 with err saying why not. */
int fmu_archive_check_name(const char *name, char *err);

#endif
