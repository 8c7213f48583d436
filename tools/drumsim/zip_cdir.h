/* zip_cdir.h: drumsim's own reading of a zip archive's end records and central directory, for what
 * libzip's API does not say: where each entry's local header lies (so that every entry's data is
 * checked against the file and the central directory), and, when libzip refuses an
 * archive, what is wrong with it. libzip 1.7 reports a central directory entry that marks a field
 * as zip64 (0xFFFFFFFF) without the zip64 extra field holding its value as "No such file".
 * Written from PKWARE's APPNOTE.TXT (4.3.12 to 4.3.16, 4.5.3). Intact zip64 archives are read. */
#ifndef DRUMSIM_ZIP_CDIR_H
#define DRUMSIM_ZIP_CDIR_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    char *name;                    /* the raw name, NUL-terminated (for messages) */
    uint64_t size, csize, offset;  /* uncompressed and compressed size, local header offset */
} zcd_entry;

typedef struct {
    zcd_entry *entries;
    size_t n;
    uint64_t cd_offset, cd_size; /* where the central directory lies */
} zcd_archive;

/* Reads the central directory of the file_size bytes open at fd. 0, or -1 with err naming the
 * record, the entry and the value that is wrong and what was expected. */
int zcd_read(int fd, uint64_t file_size, zcd_archive *z, char *err);
void zcd_free(zcd_archive *z);

/* Checks that every entry's local header and compressed data lie before the central directory,
 * apart from every other entry's, as libzip does not without ZIP_CHECKCONS (which fmu_archive
 * cannot use). -1 with err naming the entry, its offset and size and what they run into. */
int zcd_check_data(int fd, uint64_t file_size, const zcd_archive *z, char *err);

#endif
