/* SPDX-License-Identifier: BSD-2-Clause */
/* Where an avalanche's CVODE steps go, to bound what a cheaper stop phase could buy
 * (docs/benchmarks.md, "The ceiling of this method"). Runs the default scene (Omega = 0.02
 * rad/s) and splits each avalanche after the first into its main phase (from the release
 * to the first face that has flowed and is slower than u_reg again: the first arrest, at
 * the toe) and its stop phase (from there to rest). The split is read every 1 ms through
 * the model's internals (src/), as no API user does; the sampling does not restart CVODE.
 * Prints, per avalanche, the steps of each phase and, with errmap=1, where in x the local
 * error estimate of one main-phase step sits (rms of the weighted estimate in 20 bins).
 * Usage: phase_steps [N=200] [rtol=1e-6] [avalanches=3] [errmap=0] [t_err=0.15] */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void quiet(void *ctx, drum_log_kind kind, const char *msg)
{
    (void)ctx;
    (void)kind;
    (void)msg;
}

static int slowest_below(const drum *m, double *umax)
{
    int slow = 0;
    *umax = 0.0;
    for (int j = 1; j < m->c.N; j++) {
        const double u = fabs(m->U[j]);
        if (u > *umax) *umax = u;
        if (u < m->c.eps) slow = 1;
    }
    return slow;
}

static long steps_of(drum *m)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return (long)y[DRUM_Y_steps];
}

/* Local error estimate of the CVODE step that passes t_err after the release, binned in x. */
static void error_map(drum *m, double t_err)
{
    const double t0 = m->t;
    sunrealtype tr = t0;
    while (tr - t0 < t_err)
        if (CVode(m->cvode, t0 + 10.0, m->y, &tr, CV_ONE_STEP) < 0) return;
    N_Vector ele = N_VClone(m->y), ewt = N_VClone(m->y);
    if (!ele || !ewt || CVodeGetEstLocalErrors(m->cvode, ele) < 0 || CVodeGetErrWeights(m->cvode, ewt) < 0) {
        fprintf(stderr, "phase_steps: error estimate not available\n");
        return;
    }
    sunrealtype hlast = 0.0;
    int q = 0;
    CVodeGetLastStep(m->cvode, &hlast);
    CVodeGetLastOrder(m->cvode, &q);
    const double *e = N_VGetArrayPointer(ele), *w = N_VGetArrayPointer(ewt);
    const int N = m->c.N, B = N / 20;
    printf("error map at t = %.4f s after the release: step %.3g s, order %d\n", (double)(tr - t0), (double)hlast, q);
    printf("| x [m] | weighted error of g, rms | of U, rms |\n|---|---|---|\n");
    for (int b = 0; b < 20; b++) {
        double sg = 0.0, su = 0.0;
        for (int i = b * B; i < (b + 1) * B; i++) {
            const double vg = e[IDX_G(i)] * w[IDX_G(i)];
            sg += vg * vg;
            if (i > 0) {
                const double vu = e[IDX_U(i)] * w[IDX_U(i)];
                su += vu * vu;
            }
        }
        printf("| %+.3f | %.2e | %.2e |\n", m->x[b * B + B / 2], sqrt(sg / B), sqrt(su / B));
    }
    N_VDestroy(ele);
    N_VDestroy(ewt);
}

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    int avalanches = 3, errmap = 0;
    double t_err = 0.15;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strncmp(a, "N=", 2))
            p[DRUM_P_N] = atof(a + 2);
        else if (!strncmp(a, "rtol=", 5))
            p[DRUM_P_rtol] = atof(a + 5);
        else if (!strncmp(a, "avalanches=", 11))
            avalanches = atoi(a + 11);
        else if (!strncmp(a, "errmap=", 7))
            errmap = atoi(a + 7);
        else if (!strncmp(a, "t_err=", 6))
            t_err = atof(a + 6);
        else {
            fprintf(stderr, "phase_steps: unknown argument '%s'\n", a);
            return 2;
        }
    }
    drum *m = drum_create(p, 0.0, quiet, NULL);
    if (!m) {
        fprintf(stderr, "phase_steps: invalid parameters\n");
        return 2;
    }
    drum_set_omega(m, 0.02);
    long tot_main = 0, tot_stop = 0;
    double t = 0.0;
    printf("N=%d rtol=%g\n| avalanche | main phase: steps | s | stop phase: steps | s |\n|---|---|---|---|---|\n",
           (int)p[DRUM_P_N], p[DRUM_P_rtol]);
    for (int k = 1; k <= avalanches + 1; k++) {
        /* rest: up to the release */
        while (m->regime == REGIME_REST) {
            t += 0.01;
            if (drum_advance(m, t) != DRUM_OK) return 1;
        }
        if (k == 1) { /* the first avalanche starts from the flat pile: not a cycle */
            while (m->regime == REGIME_FLOWING) {
                t += 0.01;
                if (drum_advance(m, t) != DRUM_OK) return 1;
            }
            continue;
        }
        if (errmap && k == 2) {
            error_map(m, t_err);
            drum_free(m);
            return 0;
        }
        const long s0 = steps_of(m);
        const double t0 = m->t;
        int armed = 0;
        double umax;
        while (m->regime == REGIME_FLOWING) {
            t = m->t + 0.001;
            if (drum_advance(m, t) != DRUM_OK) return 1;
            const int slow = slowest_below(m, &umax);
            if (umax > 100.0 * m->c.eps) armed = 1;
            if (armed && slow) break;
        }
        const long s1 = steps_of(m);
        const double t1 = m->t;
        while (m->regime == REGIME_FLOWING) {
            t = m->t + 0.001;
            if (drum_advance(m, t) != DRUM_OK) return 1;
        }
        const long s2 = steps_of(m);
        printf("| %d | %ld | %.3f | %ld | %.3f |\n", k, s1 - s0, t1 - t0, s2 - s1, m->t - t1);
        tot_main += s1 - s0;
        tot_stop += s2 - s1;
    }
    printf("mean: main %.0f steps, stop %.0f steps, main share %.3f\n", (double)tot_main / avalanches,
           (double)tot_stop / avalanches, (double)tot_main / (double)(tot_main + tot_stop));
    drum_free(m);
    return 0;
}
