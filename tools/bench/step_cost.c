/* SPDX-License-Identifier: BSD-2-Clause */
/* step_cost: the cost of single communication steps, for hardware-in-the-loop masters that
 * need a bound on each. Runs the default scene through drum.h in steps of h (1 ms), times
 * every drum_advance, and reports, for the steps taken while the pile flows and for those at
 * rest: the median, the 99.9th percentile and the worst, with the most integrator steps and
 * right-hand sides (projection: flux evaluations, redone steps included) any one
 * communication step took: counts, which do not move with this machine's speed. The scene
 * runs twice, the same steps each time: timed by the wall clock, which a host that deschedules
 * the thread stretches, and by the thread's CPU clock, which counts only the model's own work
 * (and the page faults it causes; reading that clock costs some 0.3 us, which the steps at
 * rest then show).
 * The FMU's glue adds some 30 ns per fmi2DoStep (tests/fmu/test_fmu_dostep_cost).
 * Usage: step_cost [T=60] [h=0.001] [NAME=VALUE parameters]; speed is never asserted. */
#include "drum.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void report(const char *what, const char *clock, double *v, long n, long most_steps, long most_evals)
{
    if (n == 0) {
        printf("%s: no steps\n", what);
        return;
    }
    qsort(v, (size_t)n, sizeof *v, cmp);
    printf("%s, %s: %ld steps, median %.2f us, 99.9%% %.2f us, worst %.2f us; most in one: %ld integrator steps, "
           "%ld evaluations\n",
           what, clock, n, 1e6 * v[n / 2], 1e6 * v[(long)(0.999 * (double)(n - 1))], 1e6 * v[n - 1], most_steps,
           most_evals);
}

/* Runs the scene, timing each drum_advance by the clock id, and reports it. */
static int run(const double *p, double omega, double T, double h, clockid_t id, const char *clock)
{
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m || drum_set_omega(m, omega) > DRUM_WARNING) return 1;
    const long n = (long)(T / h + 0.5);
    double *flow = malloc(sizeof(double) * (size_t)n), *rest = malloc(sizeof(double) * (size_t)n);
    if (!flow || !rest) return 1;
    long nf = 0, nr = 0, most_f = 0, most_r = 0, ev_f = 0, ev_r = 0;
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    double steps = y[DRUM_Y_steps], evals = y[DRUM_Y_rhs_evals];
    for (long k = 1; k <= n; k++) {
        const int was_flowing = y[DRUM_Y_flowing] != 0.0;
        const double t0 = now(id);
        const drum_status st = drum_advance(m, (double)k * h);
        const double dt = now(id) - t0;
        if (st > DRUM_WARNING) {
            fprintf(stderr, "step_cost: drum_advance failed at t = %g s\n", (double)k * h);
            return 1;
        }
        drum_outputs(m, y);
        const long taken = (long)(y[DRUM_Y_steps] - steps);
        const long ev = (long)(y[DRUM_Y_rhs_evals] - evals);
        steps = y[DRUM_Y_steps];
        evals = y[DRUM_Y_rhs_evals];
        /* a step counts as flowing if the pile flowed at its start or its end */
        if (was_flowing || y[DRUM_Y_flowing] != 0.0) {
            flow[nf++] = dt;
            if (taken > most_f) most_f = taken;
            if (ev > ev_f) ev_f = ev;
        } else {
            rest[nr++] = dt;
            if (taken > most_r) most_r = taken;
            if (ev > ev_r) ev_r = ev;
        }
    }
    report("flowing", clock, flow, nf, most_f, ev_f);
    report("at rest", clock, rest, nr, most_r, ev_r);
    drum_free(m);
    free(flow);
    free(rest);
    return 0;
}

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT], T = 60.0, h = 1e-3, omega = 0.02;
    drum_params_default(p);
    for (int i = 1; i < argc; i++) {
        char name[64];
        double v;
        if (sscanf(argv[i], "%63[^=]=%lf", name, &v) != 2) {
            fprintf(stderr, "step_cost: argument '%s' is not NAME=VALUE\n", argv[i]);
            return 2;
        }
        int k = -1;
        for (int j = 0; j < DRUM_P_COUNT; j++)
            if (!strcmp(drum_param_table()[j].name, name)) k = j;
        if (!strcmp(name, "T"))
            T = v;
        else if (!strcmp(name, "h"))
            h = v;
        else if (!strcmp(name, "Omega"))
            omega = v;
        else if (k >= 0)
            p[k] = v;
        else {
            fprintf(stderr, "step_cost: unknown name '%s'\n", name);
            return 2;
        }
    }
    printf("N=%g solver=%g Omega=%g T=%g h=%g\n", p[DRUM_P_N], p[DRUM_P_solver], omega, T, h);
    if (run(p, omega, T, h, CLOCK_MONOTONIC, "wall clock") ||
        run(p, omega, T, h, CLOCK_THREAD_CPUTIME_ID, "thread CPU"))
        return 1;
    return 0;
}
