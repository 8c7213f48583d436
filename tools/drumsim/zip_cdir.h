/* SPDX-License-Identifier: BSD-2-Clause */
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
    char *name;                   /* the raw name, clipped to ZCD_NAME_MAX bytes (for messages) */
    uint64_t size, csize, offset; /* uncompressed and compressed size, local header offset */
} zcd_entry;

#define ZCD_NAME_MAX 200

typedef struct {
    zcd_entry *entries;
    size_t n;
    uint64_t cd_offset, cd_size; /* where the central directory lies */
    uint64_t eocd;               /* the offset of the end record that places it */
} zcd_archive;

/* What another reader (libzip) found: n entries, and agrees(ctx, i, ...) 1 when its entry i has
 * this raw name (nl bytes), compressed size and size. */
typedef struct {
    size_t n;
    int (*agrees)(void *ctx, size_t i, const char *name, size_t nl, uint64_t csize, uint64_t size);
    void *ctx;
} zcd_listing;

/* Reads the central directory of the file_size bytes open at fd. A comment may hold what looks
 * like an end record: with a listing, the record taken is the one whose central directory is the
 * listing's, so that drumsim checks what libzip unpacks; without one (libzip refused the archive,
 * and only the message is at stake), the last one in the file that places a readable central
 * directory. 0, or -1 with err naming the record, the entry and the value that is wrong and what
 * was expected. At most DS_ZIP_MAX_ENTRIES entries are read, one at a time, so a central
 * directory's declared size costs no memory. */
int zcd_read(int fd, uint64_t file_size, const zcd_listing *listing, zcd_archive *z, char *err);
void zcd_free(zcd_archive *z);

/* Checks that every entry's local header and compressed data lie before the central directory,
 * apart from every other entry's, which libzip does not check (not even with ZIP_CHECKCONS).
 * -1 with err naming the entry, its offset and size and what they run into. */
int zcd_check_data(int fd, uint64_t file_size, const zcd_archive *z, char *err);

#endif
