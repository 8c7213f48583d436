/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu_archive.c: see fmu_archive.h. */
#define _GNU_SOURCE
#include "fmu_archive.h"

#include "util.h"
#include "zip_cdir.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <zip.h>

int fmu_archive_check_name(const char *name, char *err)
{
    size_t n = strlen(name);
    if (n == 0) return ds_fail(err, "the archive has an entry with an empty name, expected a relative path");
    if (name[0] == '/' || name[0] == '\\')
        return ds_fail(err, "entry '%s' has an absolute path: expected a path relative to the FMU's top folder",
                       ds_clip(name, 80));
    if (n >= 2 && name[1] == ':')
        return ds_fail(err, "entry '%s' has a drive letter: expected a path relative to the FMU's top folder",
                       ds_clip(name, 80));
    /* A file named '.' would be the top folder itself (it was reported as "appears twice");
     * the folder entry './' is harmless and stays accepted. */
    if (strcmp(name, ".") == 0)
        return ds_fail(err, "entry '%s' names the FMU's top folder itself: expected a file or folder inside it", name);
    const char *p = name;
    while (*p) {
        size_t k = strcspn(p, "/\\");
        if (k == 2 && p[0] == '.' && p[1] == '.')
            return ds_fail(err, "entry '%s' climbs out of the FMU with '..' (zip slip): expected a path inside the FMU",
                           ds_clip(name, 80));
        p += k;
        if (*p) p++;
    }
    for (const unsigned char *c = (const unsigned char *)name; *c; c++)
        if (*c < 0x20)
            return ds_fail(err, "entry '%s' has a control character in its name, expected a plain path",
                           ds_clip(name, 80));
    return 0;
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    remove(path);
    return 0;
}

/* Temporary folders in use, for the crash handler. */
#define MAX_OWNED 8
static char *volatile owned_dirs[MAX_OWNED];

static void remember(char *dir, int on)
{
    for (int i = 0; i < MAX_OWNED; i++)
        if (on ? !owned_dirs[i] : owned_dirs[i] == dir) {
            owned_dirs[i] = on ? dir : NULL;
            return;
        }
}

/* The layout getdents64 fills in (glibc's readdir would allocate). */
struct dirent64_raw {
    unsigned long long d_ino;
    long long d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[];
};

/* Empties the open folder fd. Folders nested deeper than 128 stay: the stack (512 bytes a
 * level, enough for the longest entry getdents64 returns) is the limit here. */
static void remove_tree_at(int fd, int depth)
{
    char buf[512] __attribute__((aligned(8)));
    long n;
    while ((n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0) {
        for (long off = 0; off < n;) {
            const struct dirent64_raw *e = (const struct dirent64_raw *)(buf + off);
            off += e->d_reclen;
            const char *nm = e->d_name;
            if (nm[0] == '.' && (nm[1] == '\0' || (nm[1] == '.' && nm[2] == '\0'))) continue;
            if (unlinkat(fd, nm, 0) == 0 || depth >= 128) continue;
            int sub = openat(fd, nm, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sub < 0) continue;
            remove_tree_at(sub, depth + 1);
            close(sub);
            unlinkat(fd, nm, AT_REMOVEDIR);
        }
    }
}

void fmu_archive_remove_all_now(void)
{
    for (int i = 0; i < MAX_OWNED; i++) {
        const char *dir = owned_dirs[i];
        if (!dir) continue;
        int fd = open(dir, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0) continue;
        remove_tree_at(fd, 0);
        close(fd);
        rmdir(dir);
    }
}

static void on_fatal(int sig)
{
    fmu_archive_remove_all_now();
    raise(sig); /* the handler was reset: the default action follows */
}

void fmu_archive_cleanup_on_crash(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fatal;
    sa.sa_flags = (int)(SA_RESETHAND | SA_NODEFER);
    const int sigs[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) sigaction(sigs[i], &sa, NULL);
}

void fmu_archive_remove(fmu_archive *a)
{
    /* forgotten only once removed: a signal meanwhile removes what is left */
    if (a->dir && a->owned) nftw(a->dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    if (a->dir && a->owned) remember(a->dir, 0);
    free(a->dir);
    a->dir = NULL;
    a->owned = 0;
}

static int make_parents(char *path, size_t root_len)
{
    for (char *s = path + root_len + 1; *s; s++) {
        if (*s != '/') continue;
        *s = '\0';
        int rc = mkdir(path, 0700);
        struct stat st;
        int bad = rc != 0 && (errno != EEXIST || lstat(path, &st) != 0 || !S_ISDIR(st.st_mode));
        *s = '/';
        if (bad) return -1;
    }
    return 0;
}

static const char *zip_error_text(int code, char *buf, size_t n)
{
    zip_error_t e;
    zip_error_init_with_code(&e, code);
    snprintf(buf, n, "%s", zip_error_strerror(&e));
    zip_error_fini(&e);
    return buf;
}

static int extract_one(zip_t *za, zip_uint64_t i, const zip_stat_t *st, const char *root, fmu_archive *a, char *err)
{
    const char *name = st->name;
    char *rel = ds_strdup(name);
    for (char *c = rel; *c; c++)
        if (*c == '\\') *c = '/';
    size_t rl = strlen(rel);
    int is_dir = rl > 0 && rel[rl - 1] == '/';
    char *path = ds_sprintf("%s/%s", root, rel);
    free(rel);
    int rc = 0;
    if (make_parents(path, strlen(root)) != 0) {
        rc = ds_fail(err, "cannot create the folders for entry '%s': %s", ds_clip(name, 80), strerror(errno));
        goto done;
    }
    if (is_dir) {
        path[strlen(path) - 1] = '\0';
        struct stat s2;
        if (mkdir(path, 0700) != 0 && (errno != EEXIST || lstat(path, &s2) != 0 || !S_ISDIR(s2.st_mode)))
            rc = ds_fail(err, "cannot create folder for entry '%s': %s", ds_clip(name, 80), strerror(errno));
        goto done;
    }
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0700);
    if (fd < 0) {
        if (errno == EEXIST)
            rc = ds_fail(err, "entry '%s' appears twice in the archive, expected unique entries", ds_clip(name, 80));
        else
            rc = ds_fail(err, "cannot create '%s': %s", path, strerror(errno));
        goto done;
    }
    zip_file_t *zf = zip_fopen_index(za, i, 0);
    if (!zf) {
        rc = ds_fail(err, "cannot read entry '%s': %s", ds_clip(name, 80), zip_strerror(za));
        close(fd);
        goto done;
    }
    char buf[1 << 16];
    zip_uint64_t total = 0;
    for (;;) {
        zip_int64_t got = zip_fread(zf, buf, sizeof buf);
        if (got < 0) {
            rc = ds_fail(err, "entry '%s' is damaged: %s (expected intact compressed data)", ds_clip(name, 80),
                         zip_file_strerror(zf));
            break;
        }
        if (got == 0) break;
        total += (zip_uint64_t)got;
        if (total > st->size) {
            rc = ds_fail(err, "entry '%s' holds more than its declared %llu bytes: expected an intact archive",
                         ds_clip(name, 80), (unsigned long long)st->size);
            break;
        }
        for (char *p = buf; got > 0;) {
            ssize_t w = write(fd, p, (size_t)got);
            if (w < 0) {
                if (errno == EINTR) continue;
                rc = ds_fail(err, "cannot write '%s': %s", path, strerror(errno));
                break;
            }
            p += w;
            got -= w;
        }
        if (rc) break;
    }
    zip_fclose(zf);
    if (close(fd) != 0 && !rc) rc = ds_fail(err, "cannot write '%s': %s", path, strerror(errno));
    if (!rc && total != st->size)
        rc = ds_fail(err, "entry '%s' holds %llu bytes, its header declares %llu: expected an intact archive",
                     ds_clip(name, 80), (unsigned long long)total, (unsigned long long)st->size);
    if (!rc) a->files++;
done:
    free(path);
    return rc;
}

static int check_entries(zip_t *za, zip_int64_t n, char *err)
{
    if (n > DS_ZIP_MAX_ENTRIES)
        return ds_fail(err, "%lld entries, expected at most %d", (long long)n, DS_ZIP_MAX_ENTRIES);
    unsigned long long total = 0;
    for (zip_int64_t i = 0; i < n; i++) {
        zip_stat_t st;
        if (zip_stat_index(za, (zip_uint64_t)i, 0, &st) != 0)
            return ds_fail(err, "cannot read entry %lld: %s", (long long)i, zip_strerror(za));
        if (!(st.valid & ZIP_STAT_NAME) || !(st.valid & ZIP_STAT_SIZE))
            return ds_fail(err, "entry %lld has no name or size, expected both", (long long)i);
        if (fmu_archive_check_name(st.name, err)) return -1;
        if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
            return ds_fail(err, "entry '%s' is encrypted, expected plain entries", ds_clip(st.name, 80));
        if (st.size > DS_ZIP_MAX_ENTRY_SIZE)
            return ds_fail(err, "entry '%s' declares %llu bytes, an absurd size: expected at most %llu",
                           ds_clip(st.name, 80), (unsigned long long)st.size,
                           (unsigned long long)DS_ZIP_MAX_ENTRY_SIZE);
        total += st.size;
        if (total > DS_ZIP_MAX_TOTAL_SIZE)
            return ds_fail(err, "the entries declare more than %llu bytes in all, an absurd size for an FMU",
                           (unsigned long long)DS_ZIP_MAX_TOTAL_SIZE);
        zip_uint8_t opsys;
        zip_uint32_t attrs;
        if (zip_file_get_external_attributes(za, (zip_uint64_t)i, 0, &opsys, &attrs) == 0 && opsys == ZIP_OPSYS_UNIX) {
            unsigned mode = (attrs >> 16) & S_IFMT;
            if (mode == S_IFLNK)
                return ds_fail(err, "entry '%s' is a symbolic link, expected regular files and folders only",
                               ds_clip(st.name, 80));
        }
    }
    return 0;
}

/* libzip's entry i, as zip_cdir's reading of the central directory must find it. */
static int libzip_agrees(void *ctx, size_t i, const char *name, size_t nl, uint64_t csize, uint64_t size)
{
    zip_stat_t st;
    if (zip_stat_index(ctx, (zip_uint64_t)i, ZIP_FL_ENC_RAW, &st) != 0) return 0;
    const zip_uint64_t want = ZIP_STAT_NAME | ZIP_STAT_SIZE | ZIP_STAT_COMP_SIZE;
    return (st.valid & want) == want && strlen(st.name) == nl && memcmp(st.name, name, nl) == 0 &&
           st.comp_size == csize && st.size == size;
}

/* drumsim's own reading of the archive's end records and central directory (zip_cdir.h): -1 with
 * err when it finds them damaged. With za (libzip opened the archive) it reads the central
 * directory libzip reads and checks where each entry's header and data lie, which libzip does not:
 * a compressed size past the end of the file, or entries overlapping, were accepted. */
static int check_cdir(const char *path, zip_t *za, char *err)
{
    struct stat st;
    /* O_NONBLOCK: a FIFO put in the file's place since the caller's stat must not hang us */
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0 || fstat(fd, &st) != 0) {
        ds_fail(err, "cannot open FMU '%s': %s", path, strerror(errno));
        if (fd >= 0) close(fd);
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return ds_fail(err, "'%s' is not a regular file: expected an .fmu file", path);
    }
    zcd_archive z;
    zcd_listing libzip = {0, libzip_agrees, za};
    if (za) libzip.n = (size_t)zip_get_num_entries(za, 0);
    int rc = zcd_read(fd, (uint64_t)st.st_size, za ? &libzip : NULL, &z, err);
    if (rc == 0 && za) rc = zcd_check_data(fd, (uint64_t)st.st_size, &z, err);
    zcd_free(&z);
    close(fd);
    return rc;
}

/* Why libzip refused the archive at path: what our own reading finds wrong (libzip says "No such
 * file" for a zip64 field without its extra field), else libzip's word. */
static int refused(const char *path, const char *kind, int code, char *err)
{
    char why[DS_ERRLEN];
    if (check_cdir(path, NULL, why) != 0) return ds_fail(err, "'%s' is not a readable zip archive: %s", path, why);
    return ds_fail(err, "'%s' is not a readable zip archive: %s (expected an %s, which is a zip file)", path,
                   zip_error_text(code, why, sizeof why), kind);
}

/* Unpacks path, which must hold top (modelDescription.xml for an FMU, SystemStructure.ssd for an
 * SSP) at its top level; kind names the archive in messages. */
static int archive_open(const char *path, const char *top, const char *kind, fmu_archive *a, char *err)
{
    memset(a, 0, sizeof *a);
    struct stat st;
    if (stat(path, &st) != 0) return ds_fail(err, "cannot open FMU '%s': %s", path, strerror(errno));
    if (S_ISDIR(st.st_mode)) {
        char *md = ds_sprintf("%s/%s", path, top);
        int ok = access(md, R_OK) == 0;
        free(md);
        if (!ok)
            return ds_fail(err, "folder '%s' has no %s: expected an .%s file or an unpacked %s", path, top, kind, kind);
        a->dir = ds_strdup(path);
        return 0;
    }
    if (!S_ISREG(st.st_mode)) /* a FIFO or a device: libzip would refuse it, zip_cdir block on it */
        return ds_fail(err, "'%s' is neither a regular file nor a folder: expected an .%s file or an unpacked %s", path,
                       kind, kind);
    int code = 0;
    /* No ZIP_CHECKCONS: it refuses valid archives (Info-ZIP's streamed ones, with data
     * descriptors), and does not check what check_cdir checks (entries that overlap). A truncated
     * archive still fails here (no end record), damaged data fails its CRC when read, the names
     * we trust come from the central directory, and check_cdir refuses entries whose header or
     * data the file cannot hold where it says. */
    zip_t *za = zip_open(path, ZIP_RDONLY, &code);
    if (!za) return refused(path, kind, code, err);
    zip_int64_t n = zip_get_num_entries(za, 0);
    char e2[DS_ERRLEN];
    if (n < 0 || check_entries(za, n, e2) != 0 || check_cdir(path, za, e2) != 0) {
        if (n < 0)
            ds_fail(err, "'%s': cannot count the archive's entries", path);
        else
            ds_fail(err, "%s: %s", path, e2);
        zip_discard(za);
        return -1;
    }
    const char *tmp = getenv("TMPDIR");
    char *tmpl = ds_sprintf("%s/drumsim-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(tmpl)) {
        int rc = ds_fail(err, "cannot create a temporary folder '%s': %s", tmpl, strerror(errno));
        free(tmpl);
        zip_discard(za);
        return rc;
    }
    a->dir = tmpl;
    a->owned = 1;
    remember(tmpl, 1);
    int rc = 0;
    for (zip_int64_t i = 0; i < n && rc == 0; i++) {
        zip_stat_t zs;
        if (zip_stat_index(za, (zip_uint64_t)i, 0, &zs) != 0) {
            rc = ds_fail(err, "'%s': cannot read entry %lld", path, (long long)i);
            break;
        }
        if ((rc = extract_one(za, (zip_uint64_t)i, &zs, a->dir, a, e2))) ds_fail(err, "%s: %s", path, e2);
    }
    zip_discard(za);
    if (rc == 0) {
        char *md = ds_sprintf("%s/%s", a->dir, top);
        if (access(md, R_OK) != 0)
            rc = ds_fail(err, "'%s' has no %s at its top level, expected one in every %s", path, top, kind);
        free(md);
    }
    if (rc) fmu_archive_remove(a);
    return rc;
}

int fmu_archive_open(const char *path, fmu_archive *a, char *err)
{
    return archive_open(path, "modelDescription.xml", "FMU", a, err);
}

int ssp_archive_open(const char *path, fmu_archive *a, char *err)
{
    return archive_open(path, "SystemStructure.ssd", "SSP", a, err);
}
