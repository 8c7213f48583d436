/* SPDX-License-Identifier: BSD-2-Clause */
/* zip_cdir.c: see zip_cdir.h. */
#include "zip_cdir.h"

#include "fmu_archive.h"
#include "util.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define EOCD_LEN 22   /* end of central directory record, without its comment */
#define LOC64_LEN 20  /* zip64 end of central directory locator */
#define EOCD64_LEN 56 /* zip64 end of central directory record, without its extensible data */
#define CDH_LEN 46    /* central directory header, without name, extra field and comment */
#define MAX_COMMENT 65535u
#define M16 0xFFFFu /* the zip64 markers */
#define M32 0xFFFFFFFFu

static uint16_t le16(const unsigned char *p) { return (uint16_t)(p[0] | p[1] << 8); }
static uint32_t le32(const unsigned char *p) { return (uint32_t)le16(p) | (uint32_t)le16(p + 2) << 16; }
static uint64_t le64(const unsigned char *p) { return (uint64_t)le32(p) | (uint64_t)le32(p + 4) << 32; }

/* 0 when the n bytes at off were read; callers keep off + n within the file's size. */
static int read_at(int fd, uint64_t off, void *buf, size_t n)
{
    for (size_t got = 0; got < n;) {
        ssize_t r = pread(fd, (char *)buf + got, n - got, (off_t)(off + got));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) {
            if (r == 0) errno = 0; /* the file shrank */
            return -1;
        }
        got += (size_t)r;
    }
    return 0;
}

static int read_fail(char *err, uint64_t off, size_t n)
{
    return ds_fail(err, "cannot read %zu bytes at offset %llu: %s", n, (unsigned long long)off,
                   errno ? strerror(errno) : "the file is shorter than when it was opened");
}

typedef struct {
    uint64_t n, size, offset; /* entries, bytes and start of the central directory */
    uint64_t pos, rec;        /* the end record's offset; that of the record that placed it */
    int zip64;                /* placed by a zip64 end record */
} cd_place;

static const char *record_name(const cd_place *c)
{
    return c->zip64 ? "zip64 end of central directory record" : "end of central directory record";
}

/* Where the end record at pos (rec, EOCD_LEN bytes) places the central directory: through the
 * zip64 end record when a zip64 locator precedes it (as libzip reads it), else as it says. */
static int place_cd(int fd, uint64_t pos, const unsigned char *rec, cd_place *c, char *err)
{
    c->n = le16(rec + 10);
    c->size = le32(rec + 12);
    c->offset = le32(rec + 16);
    c->pos = c->rec = pos;
    c->zip64 = 0;
    uint64_t end = pos; /* the central directory ends before this */
    unsigned char loc[LOC64_LEN], r64[EOCD64_LEN];
    if (pos >= LOC64_LEN && read_at(fd, pos - LOC64_LEN, loc, LOC64_LEN) == 0 && le32(loc) == 0x07064b50) {
        uint64_t at = le64(loc + 8), before = pos - LOC64_LEN;
        if (before < EOCD64_LEN || at > before - EOCD64_LEN || read_at(fd, at, r64, EOCD64_LEN) != 0 ||
            le32(r64) != 0x06064b50)
            return ds_fail(err,
                           "the zip64 end of central directory locator at offset %llu points to offset %llu, "
                           "where there is no zip64 end of central directory record: expected one there",
                           (unsigned long long)before, (unsigned long long)at);
        c->n = le64(r64 + 32);
        c->size = le64(r64 + 40);
        c->offset = le64(r64 + 48);
        c->rec = end = at;
        c->zip64 = 1;
    }
    const char *which = record_name(c);
    if (c->size > end || c->offset > end - c->size) {
        int marked = le16(rec + 10) == M16 || le32(rec + 12) == M32 || le32(rec + 16) == M32;
        if (marked && !c->zip64)
            return ds_fail(err,
                           "the end of central directory record at offset %llu marks its entry count, size or "
                           "offset as zip64 (0xFFFF, 0xFFFFFFFF) but no zip64 end of central directory locator "
                           "precedes it: expected that locator (drumsim reads intact zip64 archives)",
                           (unsigned long long)pos);
        return ds_fail(err,
                       "the %s at offset %llu places the central directory's %llu bytes at offset %llu, past "
                       "the record: expected the central directory before it",
                       which, (unsigned long long)end, (unsigned long long)c->size, (unsigned long long)c->offset);
    }
    if (c->n > c->size / CDH_LEN)
        return ds_fail(err,
                       "the %s at offset %llu declares %llu entries, more than its central directory of %llu "
                       "bytes holds: expected at most %llu (%d bytes each at least)",
                       which, (unsigned long long)c->rec, (unsigned long long)c->n, (unsigned long long)c->size,
                       (unsigned long long)(c->size / CDH_LEN), CDH_LEN);
    if (c->n > DS_ZIP_MAX_ENTRIES)
        return ds_fail(err, "the %s at offset %llu declares %llu entries: expected at most %d", which,
                       (unsigned long long)c->rec, (unsigned long long)c->n, DS_ZIP_MAX_ENTRIES);
    unsigned char sig[4];
    if (c->n > 0 && (read_at(fd, c->offset, sig, 4) != 0 || le32(sig) != 0x02014b50))
        return ds_fail(err,
                       "the %s at offset %llu places the central directory at offset %llu, where no central "
                       "directory header is: expected one there",
                       which, (unsigned long long)c->rec, (unsigned long long)c->offset);
    return 0;
}

/* Replaces the fields an entry marks as zip64 (0xFFFFFFFF; its disk number 0xFFFF) by their values
 * in its zip64 extra field (id 1), which holds those, in this order (APPNOTE 4.5.3); some writers
 * (Go's archive/zip) store all three sizes whichever are marked, so more bytes are fine. */
static int zip64_fields(zcd_entry *e, const char *name, unsigned disk, const unsigned char *x, size_t xl, size_t i,
                        char *err)
{
    uint64_t *f[3] = {&e->size, &e->csize, &e->offset};
    static const char *const what[4] = {"size", "compressed size", "local header offset", "disk number"};
    const char *marked[4];
    size_t need = 0, k = 0;
    for (int j = 0; j < 4; j++)
        if (j < 3 ? *f[j] == M32 : disk == M16) {
            marked[k++] = what[j];
            need += j < 3 ? 8 : 4;
        }
    if (!need) return 0;
    char names[96] = "";
    for (size_t j = 0, at = 0; j < k; j++, at = strlen(names))
        snprintf(names + at, sizeof names - at, "%s%s", j == 0 ? "" : j + 1 < k ? ", " : " and ", marked[j]);
    const unsigned char *data = NULL;
    size_t dl = 0;
    for (size_t q = 0; q + 4 <= xl;) {
        size_t id = le16(x + q), len = le16(x + q + 2);
        if (len > xl - q - 4) break; /* overruns the extra field: not there */
        if (id == 1) {
            data = x + q + 4;
            dl = len;
            break;
        }
        q += 4 + len;
    }
    if (!data)
        return ds_fail(err,
                       "central directory entry %zu '%s' marks its %s as zip64 (0xFFFFFFFF) but has no zip64 "
                       "extra field with %s: expected that field (drumsim reads intact zip64 archives)",
                       i + 1, ds_clip(name, 80), names, k > 1 ? "their values" : "its value");
    if (dl < need)
        return ds_fail(err,
                       "central directory entry %zu '%s' marks its %s as zip64 (0xFFFFFFFF), so its zip64 "
                       "extra field should hold %zu bytes, but it holds %zu: expected at least the marked fields",
                       i + 1, ds_clip(name, 80), names, need, dl);
    size_t q = 0;
    for (int j = 0; j < 3; j++)
        if (*f[j] == M32) {
            *f[j] = le64(data + q);
            q += 8;
        }
    return 0;
}

/* Reads the entries of the central directory c places, one header at a time. Beyond the declared
 * count, entries are read on while headers follow, without zip64 records only: Info-ZIP writes
 * the count of an archive of more than 65535 entries modulo 65536, and libzip reads them all. */
static int read_entries(int fd, const cd_place *c, const zcd_listing *listing, zcd_archive *z, char *err)
{
    memset(z, 0, sizeof *z);
    z->cd_offset = c->offset;
    z->cd_size = c->size;
    z->eocd = c->pos;
    const char *which = record_name(c);
    const uint64_t end = c->offset + c->size; /* place_cd: no wrap */
    size_t cap = c->n > 0 ? (size_t)c->n : 4;
    z->entries = ds_calloc(cap, sizeof *z->entries);
    unsigned char h[CDH_LEN];
    unsigned char *var = ds_malloc(2 * 65535); /* a name and an extra field */
    uint64_t p = c->offset;
    int rc = 0;
    for (size_t i = 0; rc == 0; i++) {
        const int declared = i < c->n;
        if (!declared) {
            if (c->zip64 || end - p < CDH_LEN || i >= DS_ZIP_MAX_ENTRIES) break;
            if (read_at(fd, p, h, CDH_LEN) != 0 || le32(h) != 0x02014b50) break;
        } else if (end - p < CDH_LEN || read_at(fd, p, h, CDH_LEN) != 0 || le32(h) != 0x02014b50) {
            rc = ds_fail(err,
                         "central directory entry %zu of %llu has no header at offset %llu: expected the "
                         "entries one after the other in the central directory's %llu bytes",
                         i + 1, (unsigned long long)c->n, (unsigned long long)p, (unsigned long long)c->size);
            break;
        }
        size_t nl = le16(h + 28), xl = le16(h + 30), cl = le16(h + 32);
        if (end - p - CDH_LEN < nl + xl + cl) {
            rc = ds_fail(err,
                         "central directory entry %zu (name, extra field and comment of %zu bytes) runs past "
                         "the central directory's end at offset %llu: expected it to fit",
                         i + 1, nl + xl + cl, (unsigned long long)end);
            break;
        }
        if (read_at(fd, p + CDH_LEN, var, nl + xl) != 0) {
            rc = read_fail(err, p + CDH_LEN, nl + xl);
            break;
        }
        if (z->n == cap) {
            cap *= 2;
            z->entries = ds_realloc(z->entries, cap * sizeof *z->entries);
        }
        zcd_entry *e = &z->entries[z->n++];
        e->name = ds_strndup((const char *)var, nl < ZCD_NAME_MAX ? nl : ZCD_NAME_MAX);
        e->csize = le32(h + 20);
        e->size = le32(h + 24);
        e->offset = le32(h + 42);
        rc = zip64_fields(e, e->name, le16(h + 34), var + nl, xl, i, err);
        if (rc == 0 && listing &&
            (i >= listing->n || !listing->agrees(listing->ctx, i, (const char *)var, nl, e->csize, e->size)))
            rc = ds_fail(err,
                         "the %s at offset %llu places a central directory whose entry %zu '%s' (%llu "
                         "compressed bytes, %llu bytes) is not libzip's entry %zu: expected the central "
                         "directory libzip reads",
                         which, (unsigned long long)c->rec, i + 1, ds_clip(e->name, 80), (unsigned long long)e->csize,
                         (unsigned long long)e->size, i + 1);
        p += CDH_LEN + nl + xl + cl;
    }
    free(var);
    if (rc == 0 && z->n > c->n && (z->n & 0xFFFFu) != c->n)
        rc = ds_fail(err,
                     "the %s at offset %llu declares %llu entries and its central directory holds %zu: "
                     "expected that count, or the count modulo 65536 for more than 65535 entries",
                     which, (unsigned long long)c->rec, (unsigned long long)c->n, z->n);
    if (rc == 0 && listing && z->n != listing->n)
        rc = ds_fail(err,
                     "the %s at offset %llu places a central directory of %zu entries, libzip reads %zu: "
                     "expected the central directory libzip reads",
                     which, (unsigned long long)c->rec, z->n, listing->n);
    if (rc == 0 && !listing && p != end)
        rc = ds_fail(err,
                     "the %s at offset %llu declares %llu entries in %llu bytes, but they end at offset %llu, "
                     "%llu bytes before the central directory's end: expected the entries to fill it",
                     which, (unsigned long long)c->rec, (unsigned long long)c->n, (unsigned long long)c->size,
                     (unsigned long long)p, (unsigned long long)(end - p));
    if (rc != 0) zcd_free(z);
    return rc;
}

/* Finds the end record, searching back from the end of the file over the longest comment, and
 * reads the central directory it places (zcd_read says which record is taken). */
static int find_end(int fd, uint64_t file_size, const zcd_listing *listing, zcd_archive *z, char *err)
{
    if (file_size < EOCD_LEN)
        return ds_fail(err,
                       "it has %llu bytes, fewer than the %d of an end of central directory record: expected "
                       "a zip archive",
                       (unsigned long long)file_size, EOCD_LEN);
    size_t tail = file_size < EOCD_LEN + MAX_COMMENT ? (size_t)file_size : EOCD_LEN + MAX_COMMENT;
    uint64_t base = file_size - tail;
    unsigned char *buf = ds_malloc(tail);
    int rc = -1, tried = 0;
    if (read_at(fd, base, buf, tail) != 0) {
        read_fail(err, base, tail);
        goto done;
    }
    for (size_t i = tail - EOCD_LEN + 1; rc != 0 && i-- > 0;) {
        if (memcmp(buf + i, "PK\5\6", 4) != 0) continue;
        /* the last record in the file names the error when none is taken */
        char e2[DS_ERRLEN];
        char *e = tried ? e2 : err;
        cd_place c;
        rc = place_cd(fd, base + i, buf + i, &c, e);
        if (rc == 0) rc = read_entries(fd, &c, listing, z, e);
        tried = 1;
    }
    if (!tried)
        ds_fail(err,
                "no end of central directory record in its last %zu bytes: expected one, since every "
                "zip archive ends with that record",
                tail);
done:
    free(buf);
    return rc;
}

int zcd_read(int fd, uint64_t file_size, const zcd_listing *listing, zcd_archive *z, char *err)
{
    memset(z, 0, sizeof *z);
    return find_end(fd, file_size, listing, z, err) == 0 ? 0 : -1;
}

void zcd_free(zcd_archive *z)
{
    for (size_t i = 0; i < z->n; i++) free(z->entries[i].name);
    free(z->entries);
    memset(z, 0, sizeof *z);
}

#define LOCH_LEN 30 /* local file header, without name and extra field */

typedef struct {
    uint64_t start, end; /* the local header's offset, the end of the compressed data */
    size_t i;
} span;

static int cmp_span(const void *a, const void *b)
{
    const span *x = a, *y = b;
    if (x->start != y->start) return x->start < y->start ? -1 : 1;
    return x->i < y->i ? -1 : x->i > y->i;
}

/* Where entry i's header and data end, from its local header; -1 when they do not end before the
 * central directory. Each bound is checked alone, so no sum can wrap around. */
static int entry_span(int fd, uint64_t file_size, const zcd_archive *z, size_t i, span *s, char *err)
{
    const zcd_entry *e = &z->entries[i];
    const char *name = ds_clip(e->name, 80);
    uint64_t cd = z->cd_offset;
    if (e->csize > file_size)
        return ds_fail(err,
                       "entry '%s' declares %llu compressed bytes, more than the archive's %llu bytes: expected "
                       "an intact archive",
                       name, (unsigned long long)e->csize, (unsigned long long)file_size);
    if (cd < LOCH_LEN || e->offset > cd - LOCH_LEN)
        return ds_fail(err,
                       "entry '%s' has its local header at offset %llu, which does not end before the central "
                       "directory at offset %llu: expected every entry before the central directory",
                       name, (unsigned long long)e->offset, (unsigned long long)cd);
    unsigned char h[LOCH_LEN];
    if (read_at(fd, e->offset, h, LOCH_LEN) != 0) return read_fail(err, e->offset, LOCH_LEN);
    if (le32(h) != 0x04034b50)
        return ds_fail(err,
                       "entry '%s' has no local header at offset %llu, where the central directory places it: "
                       "expected one there",
                       name, (unsigned long long)e->offset);
    uint64_t data = e->offset + LOCH_LEN + le16(h + 26) + le16(h + 28);
    if (data > cd)
        return ds_fail(err,
                       "entry '%s' has a local header at offset %llu whose name and extra field run to offset "
                       "%llu, past the central directory at offset %llu: expected every entry before the central "
                       "directory",
                       name, (unsigned long long)e->offset, (unsigned long long)data, (unsigned long long)cd);
    if (e->csize > cd - data)
        return ds_fail(err,
                       "entry '%s' declares %llu compressed bytes from offset %llu, which run %llu bytes past the "
                       "start of the central directory at offset %llu: expected its data to end before it",
                       name, (unsigned long long)e->csize, (unsigned long long)data,
                       (unsigned long long)(e->csize - (cd - data)), (unsigned long long)cd);
    s->start = e->offset;
    s->end = data + e->csize;
    s->i = i;
    return 0;
}

int zcd_check_data(int fd, uint64_t file_size, const zcd_archive *z, char *err)
{
    span *s = ds_malloc(z->n * sizeof *s);
    int rc = 0;
    for (size_t i = 0; i < z->n && rc == 0; i++) rc = entry_span(fd, file_size, z, i, &s[i], err);
    if (rc == 0 && z->n > 1) {
        /* sorted by offset, each entry must end before the next begins */
        qsort(s, z->n, sizeof *s, cmp_span);
        for (size_t k = 0; k + 1 < z->n && rc == 0; k++)
            if (s[k].end > s[k + 1].start)
                rc = ds_fail(err,
                             "entries '%s' and '%s' overlap: the first spans offsets %llu to %llu, the second "
                             "begins at %llu: expected every entry's header and data apart from the others'",
                             ds_clip(z->entries[s[k].i].name, 80), ds_clip(z->entries[s[k + 1].i].name, 80),
                             (unsigned long long)s[k].start, (unsigned long long)s[k].end,
                             (unsigned long long)s[k + 1].start);
    }
    free(s);
    return rc;
}
