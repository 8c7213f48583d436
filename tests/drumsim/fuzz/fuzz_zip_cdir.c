/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_zip_cdir.c: libFuzzer target for drumsim's own reading of a zip archive's end records and
 * central directory, and the checks of where each entry lies (the bytes are an archive's file). */
#define _GNU_SOURCE
#include "util.h"
#include "zip_cdir.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int fd = memfd_create("fuzz.fmu", MFD_CLOEXEC);
    if (fd < 0) __builtin_trap();
    for (size_t off = 0; off < size;) {
        ssize_t w = write(fd, data + off, size - off);
        if (w <= 0) __builtin_trap();
        off += (size_t)w;
    }
    zcd_archive z;
    char err[DS_ERRLEN];
    if (zcd_read(fd, size, NULL, &z, err) != 0 || zcd_check_data(fd, size, &z, err) != 0) {
        if (!err[0] || strchr(err, '\n')) __builtin_trap(); /* one line, always */
    }
    zcd_free(&z);
    close(fd);
    return 0;
}
