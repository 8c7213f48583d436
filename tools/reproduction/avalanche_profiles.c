/* SPDX-License-Identifier: BSD-2-Clause */
/* avalanche_profiles: snapshots of one avalanche of the inertial model, for the report's Fig. 8.
 *
 *   avalanche_profiles [NAME=VALUE]... [omega=W] [avalanche=K] [snapshots=S]
 *
 * NAME=VALUE sets a model parameter in SI units (names as in drum.h and modelDescription.xml).
 * The pile starts at rest at theta_0 and turns at omega [rad/s] (default 0.02); avalanche K
 * (default 2, the first one that starts from a deposit of an earlier one) is found in a first
 * run, and a second, identical run prints S (default 8) profiles spread evenly over its
 * duration, from the release to the stop. The projection stepper's run does not depend on the
 * communication grid (docs/model.md section 4), so both runs take the same steps.
 *
 * Output, CSV on standard output: one row per face x_j = -R + j dx of each snapshot,
 *   snapshot,t,theta,x,h,D
 * with t [s], theta [rad], and in the pile frame x, h and the depth D [m]; h at a face is the
 * mean of its two cells (the wall faces take their one cell). Comment lines (#) give the release
 * and stop times. Exit 0, or 2 on bad arguments, 1 when the model fails. */
#include "drum.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void log_to_stderr(void *ctx, drum_log_kind kind, const char *message)
{
    (void)ctx;
    if (kind == DRUM_LOG_WARNING || kind == DRUM_LOG_ERROR) fprintf(stderr, "avalanche_profiles: %s\n", message);
}

static int parse_number(const char *text, double *v)
{
    char *end;
    *v = strtod(text, &end);
    return end != text && *end == '\0';
}

/* Steps of 1 ms: fine enough to place the release and the stop of an avalanche that lasts
 * about a second to within 1e-3 of its duration. */
#define DT_SEARCH 1e-3

/* Runs from rest until avalanche k has started and stopped; its release and stop times. */
static int find_avalanche(drum *m, double omega, int k, double *t_release, double *t_stop)
{
    double y[DRUM_Y_COUNT];
    int was_flowing = 0;
    *t_release = -1.0;
    drum_set_omega(m, omega);
    for (long n = 1; n <= 100000000L; n++) {
        if (drum_advance(m, n * DT_SEARCH) >= DRUM_DISCARD) return 1;
        drum_outputs(m, y);
        const int flowing = y[DRUM_Y_flowing] != 0.0;
        if (flowing && !was_flowing && (int)y[DRUM_Y_avalanches] == k) *t_release = (n - 1) * DT_SEARCH;
        if (!flowing && was_flowing && *t_release >= 0.0) {
            *t_stop = n * DT_SEARCH;
            return 0;
        }
        was_flowing = flowing;
    }
    fprintf(stderr, "avalanche_profiles: avalanche %d did not end within 1e5 s\n", k);
    return 1;
}

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    double omega = 0.02;
    int k = 2, snapshots = 8;
    const drum_param_info *info = drum_param_table();
    for (int a = 1; a < argc; a++) {
        const char *eq = strchr(argv[a], '=');
        double v;
        if (!eq || !parse_number(eq + 1, &v)) {
            fprintf(stderr, "avalanche_profiles: expected NAME=NUMBER, got \"%s\"\n", argv[a]);
            return 2;
        }
        const size_t len = (size_t)(eq - argv[a]);
        if (len == 5 && strncmp(argv[a], "omega", 5) == 0) {
            omega = v;
            continue;
        }
        if ((len == 9 && strncmp(argv[a], "avalanche", 9) == 0) ||
            (len == 9 && strncmp(argv[a], "snapshots", 9) == 0)) {
            if (!(v >= 1.0 && v <= 1000.0) || v != (int)v) {
                fprintf(stderr, "avalanche_profiles: %.*s = %g, expected a whole number in [1, 1000]\n", (int)len,
                        argv[a], v);
                return 2;
            }
            *(argv[a][0] == 'a' ? &k : &snapshots) = (int)v;
            continue;
        }
        int id = -1;
        for (int i = 0; i < DRUM_P_COUNT; i++)
            if (strlen(info[i].name) == len && strncmp(info[i].name, argv[a], len) == 0) id = i;
        if (id < 0) {
            fprintf(stderr, "avalanche_profiles: no parameter named \"%.*s\"\n", (int)len, argv[a]);
            return 2;
        }
        char msg[256];
        if (drum_param_check_one((drum_param_id)id, v, msg, sizeof msg) != DRUM_OK) {
            fprintf(stderr, "avalanche_profiles: %s\n", msg);
            return 2;
        }
        p[id] = v;
    }
    if (!(omega > 0.0 && omega <= 10.0)) {
        fprintf(stderr, "avalanche_profiles: omega = %g rad/s, expected in (0, 10]\n", omega);
        return 2;
    }

    drum *m = drum_create(p, 0.0, log_to_stderr, NULL);
    if (!m) return 2;
    double t0, t1;
    if (find_avalanche(m, omega, k, &t0, &t1)) {
        drum_free(m);
        return 1;
    }
    printf("# avalanche %d at omega = %.17g rad/s: released in (%.3f, %.3f] s, stopped in (%.3f, %.3f] s\n", k, omega,
           t0, t0 + DT_SEARCH, t1 - DT_SEARCH, t1);
    printf("snapshot,t,theta,x,h,D\n");

    const int N = (int)p[DRUM_P_N];
    double *x = malloc(sizeof(double) * (size_t)N), *h = malloc(sizeof(double) * (size_t)N);
    double *D = malloc(sizeof(double) * (size_t)(N + 1));
    int rc = !x || !h || !D;
    if (!rc) rc = drum_restart(m, 0.0) != DRUM_OK || drum_set_omega(m, omega) >= DRUM_DISCARD;
    /* snapshot s at t0 + (s + 1/2) (t1 - t0) / S: inside the avalanche, never at its ends */
    for (int s = 0; s < snapshots && !rc; s++) {
        const double t = t0 + (s + 0.5) * (t1 - t0) / snapshots;
        if (drum_advance(m, t) >= DRUM_DISCARD) {
            rc = 1;
            break;
        }
        double y[DRUM_Y_COUNT];
        drum_outputs(m, y);
        drum_profile(m, x, h, D);
        const double dx = x[1] - x[0];
        for (int j = 0; j <= N; j++) {
            const double hf = j == 0 ? h[0] : j == N ? h[N - 1] : 0.5 * (h[j - 1] + h[j]);
            printf("%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", s, t, y[DRUM_Y_theta], (j - N / 2) * dx, hf, D[j]);
        }
    }
    free(x);
    free(h);
    free(D);
    drum_free(m);
    return rc;
}
