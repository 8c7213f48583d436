/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu_binary.c: see fmu_binary.h. */
#include "fmu_binary.h"

#include "util.h"

#include <dirent.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void list_platforms(const char *dir, char *buf, size_t n)
{
    buf[0] = '\0';
    char *bin = ds_sprintf("%s/binaries", dir);
    DIR *d = opendir(bin);
    free(bin);
    if (!d) {
        snprintf(buf, n, "the FMU has no binaries folder");
        return;
    }
    size_t k = (size_t)snprintf(buf, n, "platforms present:");
    int any = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        if (k < n) k += (size_t)snprintf(buf + k, n - k, " %s", e->d_name);
        any = 1;
    }
    closedir(d);
    if (!any) snprintf(buf, n, "the binaries folder is empty");
}

/* A pythonfmu binary calls the Python C API but does not name libpython among its DT_NEEDED
 * libraries (it expects the host to be a Python process), so dlopen fails on the first Py symbol. */
static int wants_python(const char *why)
{
    return why && (strstr(why, "undefined symbol: Py") || strstr(why, "undefined symbol: _Py"));
}

typedef struct {
    char lib[1100];    /* the libpython tried or found */
    char prefix[1024]; /* its installation prefix (PYTHONHOME), "" when the loader found it */
    char site[1100];   /* the venv's site-packages (PYTHONPATH), "" when none */
} py_runtime;

/* The libpython behind a venv, from its pyvenv.cfg ("home = BIN", "version = X.Y.Z"). Fills
 * py->lib even when the file is missing, so that the error can name it. 1 when it exists. */
static int venv_python(const char *venv, py_runtime *py)
{
    if (!venv || !venv[0]) return 0;
    char *cfg = ds_sprintf("%s/pyvenv.cfg", venv), *text = NULL, e[DS_ERRLEN];
    size_t len = 0;
    int rc = ds_read_file(cfg, 64 * 1024, &text, &len, e);
    free(cfg);
    if (rc) return 0;
    char home[1024] = "";
    int major = 0, minor = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        char key[32], val[1024];
        if (sscanf(line, " %31[a-z_] = %1023[^\r\n]", key, val) != 2) continue;
        if (strcmp(key, "home") == 0)
            snprintf(home, sizeof home, "%s", val);
        else if (strcmp(key, "version") == 0 || strcmp(key, "version_info") == 0)
            sscanf(val, "%d.%d", &major, &minor);
    }
    free(text);
    char *slash = strrchr(home, '/');
    if (!slash || major < 3 || minor < 0 || minor > 99) return 0;
    *slash = '\0'; /* home is the bin folder; the prefix is above it */
    snprintf(py->prefix, sizeof py->prefix, "%s", home[0] ? home : "/");
    snprintf(py->lib, sizeof py->lib, "%s/lib/libpython%d.%d.so.1.0", py->prefix, major, minor);
    snprintf(py->site, sizeof py->site, "%s/lib/python%d.%d/site-packages", venv, major, minor);
    return access(py->lib, R_OK) == 0;
}

/* Loads a libpython globally: the active venv's, the venv drumsim was built with, or one the
 * loader finds by soname. 1 when one is loaded; py says which. */
static int load_python(py_runtime *py)
{
    memset(py, 0, sizeof *py);
    py_runtime tried = {0};
    const char *venvs[2] = {getenv("VIRTUAL_ENV"), NULL};
#ifdef DRUMSIM_VENV
    venvs[1] = DRUMSIM_VENV;
#endif
    for (int i = 0; i < 2; i++) {
        py_runtime c = {0};
        if (venv_python(venvs[i], &c)) {
            if (dlopen(c.lib, RTLD_NOW | RTLD_GLOBAL)) {
                *py = c;
                return 1;
            }
        }
        if (c.lib[0] && !tried.lib[0]) tried = c;
    }
    for (int minor = 30; minor >= 6; minor--) {
        char name[64];
        snprintf(name, sizeof name, "libpython3.%d.so.1.0", minor);
        if (dlopen(name, RTLD_NOW | RTLD_GLOBAL)) {
            snprintf(py->lib, sizeof py->lib, "%s", name);
            return 1;
        }
    }
    *py = tried;
    return 0;
}

static void set_python_env(const py_runtime *py)
{
    if (py->prefix[0] && !getenv("PYTHONHOME")) {
        setenv("PYTHONHOME", py->prefix, 1);
        fprintf(stderr, "drumsim: note: PYTHONHOME=%s (set it to use another)\n", py->prefix);
    }
    if (py->site[0] && !getenv("PYTHONPATH")) {
        setenv("PYTHONPATH", py->site, 1);
        fprintf(stderr, "drumsim: note: PYTHONPATH=%s (set it to use another)\n", py->site);
    }
}

int fmu_binary_load(const char *dir, const char *model_identifier, fmi2_api *api, char *err)
{
    memset(api, 0, sizeof *api);
    char *path = ds_sprintf("%s/binaries/" DS_PLATFORM "/%s.so", dir, model_identifier);
    if (access(path, R_OK) != 0) {
        char plat[256];
        list_platforms(dir, plat, sizeof plat);
        free(path);
        return ds_fail(err, "the FMU has no binaries/" DS_PLATFORM "/%s.so (%s): expected a Linux x86-64 binary",
                       model_identifier, plat);
    }
    dlerror();
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    char first_why[600] = "";
    if (!h) {
        const char *why = dlerror();
        snprintf(first_why, sizeof first_why, "%s", why ? why : "dlopen failed");
    }
    if (!h && wants_python(first_why)) {
        py_runtime py;
        const char *sym = strstr(first_why, "undefined symbol: ");
        if (!load_python(&py)) {
            int rc = ds_fail(
                err,
                "binaries/" DS_PLATFORM "/%s.so needs the Python runtime (%s) and drumsim found no libpython%s%s%s: "
                "expected --preload LIB, LIB the file that python3 -c 'import sysconfig, os; "
                "print(os.path.join(sysconfig.get_config_var(\"LIBDIR\"), sysconfig.get_config_var(\"INSTSONAME\")))' "
                "prints, for the Python that has pythonfmu",
                model_identifier, sym ? sym : first_why, py.lib[0] ? " (not at " : "", py.lib, py.lib[0] ? ")" : "");
            free(path);
            return rc;
        }
        fprintf(stderr,
                "drumsim: note: binaries/" DS_PLATFORM "/%s.so needs the Python runtime (%s): loaded %s "
                "(--preload LIB loads another)\n",
                model_identifier, sym ? sym : first_why, py.lib);
        set_python_env(&py);
        dlerror();
        h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            const char *why = dlerror();
            snprintf(first_why, sizeof first_why, "%s", why ? why : "dlopen failed");
        }
    }
    if (!h) {
        const char *why = first_why;
        int rc = ds_fail(err, "cannot load binaries/" DS_PLATFORM "/%s.so: %s%s", model_identifier,
                         why ? why : "dlopen failed",
                         why && strstr(why, "undefined symbol")
                             ? " (if the FMU relies on a runtime such as libpython, load it first with --preload LIB)"
                             : "");
        free(path);
        return rc;
    }
    api->handle = h;
    api->path = path;
    char missing[700] = "";
    size_t k = 0;
    int nmissing = 0;
#define DS_RESOLVE(name)                                                                                               \
    do {                                                                                                               \
        void *sym = dlsym(h, "fmi2" #name);                                                                            \
        memcpy(&api->name, &sym, sizeof sym);                                                                          \
        if (!sym) {                                                                                                    \
            nmissing++;                                                                                                \
            if (k < sizeof missing)                                                                                    \
                k += (size_t)snprintf(missing + k, sizeof missing - k, "%sfmi2" #name, k ? ", " : "");                 \
        }                                                                                                              \
    } while (0);
    FMI2_COMMON_FUNCTIONS(DS_RESOLVE)
    FMI2_CS_FUNCTIONS(DS_RESOLVE)
#undef DS_RESOLVE
    if (nmissing) {
        int rc = ds_fail(err,
                         "binaries/" DS_PLATFORM
                         "/%s.so lacks %d fmi2 function%s: %s (a Co-Simulation FMU must export all of them)",
                         model_identifier, nmissing, nmissing > 1 ? "s" : "", missing);
        fmu_binary_unload(api);
        return rc;
    }
    const char *ver = api->GetVersion();
    if (!ver || strcmp(ver, fmi2Version) != 0) {
        int rc = ds_fail(err, "fmi2GetVersion() returns \"%s\", expected \"" fmi2Version "\"",
                         ver ? ds_clip(ver, 40) : "(null)");
        fmu_binary_unload(api);
        return rc;
    }
    const char *plat = api->GetTypesPlatform();
    if (!plat || strcmp(plat, fmi2TypesPlatform) != 0) {
        int rc = ds_fail(err, "fmi2GetTypesPlatform() returns \"%s\", expected \"" fmi2TypesPlatform "\"",
                         plat ? ds_clip(plat, 40) : "(null)");
        fmu_binary_unload(api);
        return rc;
    }
    return 0;
}

void fmu_binary_unload(fmi2_api *api)
{
    if (api->handle && !getenv("DRUMSIM_NO_DLCLOSE")) dlclose(api->handle);
    free(api->path);
    memset(api, 0, sizeof *api);
}
