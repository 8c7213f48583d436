/* SPDX-License-Identifier: BSD-2-Clause */
/* What one CVODE restart costs in the smooth part of an avalanche, to price the exact
 * stick/slip alternative of docs/model.md section 2 (an active set of stuck faces switched by
 * events): every face's arrest would be such a restart. Releases the first avalanche at the
 * defaults (Omega = 0.02 rad/s), then integrates its first 0.36 s (before the stop phase)
 * once straight through and once with a CVodeReInit every `interval` seconds, restarting
 * with the step CVODE had reached (and, for comparison, with the model's fixed first step).
 * Prints the steps of each. Needs the model's internals (src/), as no API user does.
 * Usage: restart_cost [interval=0.0008] */
#include "drum_internal.h"

#include <stdio.h>
#include <stdlib.h>

#define SPAN 0.36 /* s after the release: the stop phase starts about here */

static void quiet(void *ctx, drum_log_kind kind, const char *msg)
{
    (void)ctx;
    (void)kind;
    (void)msg;
}

/* Releases the first avalanche, then counts the steps of its first SPAN seconds. */
static long segments(drum *m, double interval, int mode)
{
    while (m->regime == REGIME_REST)
        if (drum_advance(m, m->t + 0.01) != DRUM_OK) return -1;
    if (m->need_reinit && drum_solver_reinit(m) != 0) return -1;
    const double t0 = m->t, t_end = t0 + SPAN;
    long total = 0, n = 0;
    sunrealtype tr = t0, h = 1e-6;
    if (CVodeSetStopTime(m->cvode, t_end) != CV_SUCCESS) return -1;
    const long k_max = (long)(SPAN / interval + 0.5);
    for (long k = 1; k <= k_max; k++) {
        const double t = k == k_max ? t_end : t0 + k * interval;
        const int flag = CVode(m->cvode, t, m->y, &tr, CV_NORMAL);
        if (flag < 0 || CVodeGetNumSteps(m->cvode, &n) != CV_SUCCESS || CVodeGetLastStep(m->cvode, &h) != CV_SUCCESS) {
            fprintf(stderr, "restart_cost: CVode failed (%d) at t = %.9g\n", flag, tr);
            return -1;
        }
        if (mode != 0 && k < k_max) {
            total += n;
            if (CVodeReInit(m->cvode, tr, m->y) != CV_SUCCESS ||
                CVodeSetInitStep(m->cvode, mode == 1 ? h : 1e-6) != CV_SUCCESS ||
                CVodeSetStopTime(m->cvode, t_end) != CV_SUCCESS)
                return -1;
        }
    }
    return total + n;
}

/* mode 0: no restart; 1: restart with the last step; 2: with FIRST_STEP's 1e-6 s */
static long run(double interval, int mode)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    drum *m = drum_create(p, 0.0, quiet, NULL);
    if (!m) return -1;
    long total = -1;
    if (drum_set_omega(m, 0.02) == DRUM_OK) total = segments(m, interval, mode);
    drum_free(m);
    return total;
}

int main(int argc, char **argv)
{
    const double interval = argc > 1 ? atof(argv[1]) : 0.0008;
    if (!(interval > 0.0 && interval < SPAN)) {
        fprintf(stderr, "restart_cost: interval %g s outside (0, %g)\n", interval, SPAN);
        return 2;
    }
    const long s0 = run(interval, 0), s1 = run(interval, 1), s2 = run(interval, 2);
    if (s0 < 0 || s1 < 0 || s2 < 0) return 1;
    const double n = SPAN / interval;
    printf("first %.2f s of an avalanche: %ld steps straight through; with a restart every %g s: %ld "
           "(%.1f per interval) from the last step, %ld (%.1f) from 1e-6 s\n",
           SPAN, s0, interval, s1, s1 / n, s2, s2 / n);
    return 0;
}
