/* SPDX-License-Identifier: BSD-2-Clause */
/* step_cost: the cost of single communication steps, for hardware-in-the-loop masters that
 * need a bound on each. Runs the default scene through drum.h in steps of h (1 ms), times
 * every drum_advance, and reports, for the steps taken while the pile flows and for those at
 * rest: the median, the 99.9th percentile and the worst, with the most integrator steps and
 * right-hand sides (projection: flux evaluations, redone steps included) any one
 * communication step took: counts, which do not move with this machine's speed.
 * The FMU's glue adds some 30 ns per fmi2DoStep (tests/fmu/test_fmu_dostep_cost).
 * Usage: step_cost [T=60] [h=0.001] [NAME=VALUE parameters]; speed is never asserted. */
#include "drum.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void report(const char *what, double *v, long n, long most_steps, long most_evals)
{
    if (n == 0) {
        printf("%s: no steps\n", what);
        return;
    }
    qsort(v, (size_t)n, sizeof *v, cmp);
    printf("%s: %ld steps, median %.2f us, 99.9%% %.2f us, worst %.2f us; most in one: %ld integrator steps, %ld "
           "evaluations\n",
           what, n, 1e6 * v[n / 2], 1e6 * v[(long)(0.999 * (double)(n - 1))], 1e6 * v[n - 1], most_steps, most_evals);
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
        const double t0 = now();
        const drum_status st = drum_advance(m, (double)k * h);
        const double dt = now() - t0;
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
    printf("N=%g solver=%g Omega=%g T=%g h=%g\n", p[DRUM_P_N], p[DRUM_P_solver], omega, T, h);
    report("flowing", flow, nf, most_f, ev_f);
    report("at rest", rest, nr, most_r, ev_r);
    drum_free(m);
    free(flow);
    free(rest);
    return 0;
}
