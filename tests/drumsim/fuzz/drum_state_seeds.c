/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_state_seeds: writes or checks the seeds of fuzz_drum_state (corpus/drum_state), states
 * the model itself saved, at rest and while flowing, on the small grids the harness picks.
 *   drum_state_seeds write DIR   (re)writes them
 *   drum_state_seeds check DIR   every file in DIR must load (the fuzz_state_seeds test)
 * The check is there because a seed the loader refuses stops the fuzzer at the header: after a
 * change of the format the run would still pass, exploring nothing past it. */
#include "fuzz_drum_state.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void print_log(void *ctx, drum_log_kind kind, const char *message)
{
    (void)ctx;
    if (kind == DRUM_LOG_ERROR || kind == DRUM_LOG_WARNING) fprintf(stderr, "drum_state_seeds: %s\n", message);
}

static double output(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

/* Steps of 0.05 s until the regime is the one wanted (flowing 1 or 0); 0 if not within 60 s
 * (above a critical drum rate the flow never stops). */
static int advance_until(drum *m, double flowing)
{
    for (int k = 0; k < 1200; k++) {
        if (drum_advance(m, drum_time(m) + 0.05) > DRUM_WARNING) break;
        if (output(m, DRUM_Y_flowing) == flowing) return 1;
    }
    fprintf(stderr, "drum_state_seeds: no %s state by t = %g s\n", flowing ? "flowing" : "resting", drum_time(m));
    return 0;
}

static int write_seed(const char *dir, const char *name, int N, drum *m)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    const size_t n = drum_state_size(m);
    unsigned char *b = malloc(n + 1);
    if (!b) return 1;
    b[0] = fuzz_state_selector(N);
    int bad = drum_state_save(m, b + 1, n) != DRUM_OK;
    FILE *f = bad ? NULL : fopen(path, "wb");
    bad = !f || fwrite(b, 1, n + 1, f) != n + 1;
    if (f && fclose(f) != 0) bad = 1;
    free(b);
    if (bad)
        fprintf(stderr, "drum_state_seeds: cannot write %s\n", path);
    else
        printf("%s: N = %d, t = %.3f s, %s\n", path, N, drum_time(m),
               output(m, DRUM_Y_flowing) ? "flowing" : "at rest");
    return bad;
}

/* One grid, one drum rate: the initial state, one 0.02 s before the first release (so that the
 * harness's 0.05 s step releases it), the first avalanche and the rest after it. */
static int write_run(const char *dir, const char *tag, int N, double omega)
{
    char name[64];
    const drum_param_info *p = drum_param_table();
    const double target = omega > 0.0 ? p[DRUM_P_theta_start].start : -p[DRUM_P_theta_start].start;
    const double t_release = (target - p[DRUM_P_theta_0].start) / omega;
    drum *m = fuzz_state_instance(N, print_log, NULL);
    int bad = !m || drum_set_omega(m, omega) > DRUM_WARNING;
    snprintf(name, sizeof name, "%s_start", tag);
    bad = bad || write_seed(dir, name, N, m);
    snprintf(name, sizeof name, "%s_releasing", tag);
    bad = bad || drum_advance(m, t_release - 0.02) > DRUM_WARNING || write_seed(dir, name, N, m);
    snprintf(name, sizeof name, "%s_flowing", tag);
    bad = bad || !advance_until(m, 1.0) || write_seed(dir, name, N, m);
    snprintf(name, sizeof name, "%s_stopped", tag);
    bad = bad || !advance_until(m, 0.0) || write_seed(dir, name, N, m);
    drum_free(m);
    return bad;
}

static int write_all(const char *dir)
{
    return write_run(dir, "n16", 16, 0.1) || write_run(dir, "n16_reverse", 16, -0.1);
}

static int check_all(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "drum_state_seeds: cannot open %s\n", dir);
        return 1;
    }
    int bad = 0, files = 0, rest = 0, flowing = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *f = fopen(path, "rb");
        unsigned char b[65536];
        const size_t n = f ? fread(b, 1, sizeof b, f) : 0;
        if (f) fclose(f);
        drum *m = n > 0 ? fuzz_state_instance(fuzz_state_grid(b[0]), print_log, NULL) : NULL;
        const int ok = m && drum_state_load(m, b + 1, n - 1) == DRUM_OK;
        files++;
        if (!ok) {
            fprintf(stderr, "drum_state_seeds: %s does not load (%zu bytes)\n", path, n);
            bad = 1;
        } else if (output(m, DRUM_Y_flowing) != 0.0) {
            flowing++;
        } else {
            rest++;
        }
        drum_free(m);
    }
    closedir(d);
    printf("drum_state_seeds: %d seeds in %s, %d at rest and %d flowing, %s\n", files, dir, rest, flowing,
           bad ? "some do not load" : "all load");
    if (!rest || !flowing) {
        fprintf(stderr, "drum_state_seeds: the seeds need states at rest and flowing\n");
        bad = 1;
    }
    return bad;
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "write") == 0) return write_all(argv[2]);
    if (argc == 3 && strcmp(argv[1], "check") == 0) return check_all(argv[2]);
    fprintf(stderr, "usage: drum_state_seeds write|check DIR\n");
    return 2;
}
