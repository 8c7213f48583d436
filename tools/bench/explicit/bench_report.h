/* SPDX-License-Identifier: BSD-2-Clause */
/* bench_report.h: the driver loop and the key=value report shared by explicit_ref (this
 * folder) and drum_bench (tools/bench/drum_bench.c), so that both print the same line,
 * computed the same way, with the extras the accuracy sweep needs:
 *   - a piecewise-constant drum rate: Omega for [0, switch), Omega2 for [switch, 2 switch), ...
 *   - series=FILE: "t theta flux torque" on the sampling grid h (full precision), and the
 *     events (release t theta / stop t theta_stop, rad) in FILE.events;
 *   - mean_flux and mean_torque over [tmean, T] (trapezoid rule on the grid) and over the
 *     whole cycles (the window drum_bench uses for mean_flux_ratio).
 * Header-only (static functions), included by exactly one translation unit per program. */
#ifndef DRUMFMU_BENCH_REPORT_H
#define DRUMFMU_BENCH_REPORT_H

#include "drum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BR_MAX_EV 100000

typedef struct {
    int n_rel, n_stop;
    double t_rel[BR_MAX_EV], th_rel[BR_MAX_EV], t_stop[BR_MAX_EV], th_stop[BR_MAX_EV]; /* angles in rad */
} br_events;

static br_events br_ev;

static void br_release(double t, double theta_rad)
{
    if (br_ev.n_rel < BR_MAX_EV) {
        br_ev.t_rel[br_ev.n_rel] = t;
        br_ev.th_rel[br_ev.n_rel++] = theta_rad;
    }
}

static void br_stop(double t, double theta_rad)
{
    if (br_ev.n_stop < BR_MAX_EV) {
        br_ev.t_stop[br_ev.n_stop] = t;
        br_ev.th_stop[br_ev.n_stop++] = theta_rad;
    }
}

/* The model behind the loop. */
typedef struct {
    void *ctx;
    int (*advance)(void *ctx, double t_end); /* 0 on success */
    void (*set_omega)(void *ctx, double omega);
    void (*outputs)(void *ctx, double y[DRUM_Y_COUNT]);
    /* optional, for diag=1: the pile-frame state, h on N cells, U on faces 0..N (walls 0) */
    int (*state)(void *ctx, int *N, const double **h, const double **U, double *theta, double *dx);
    double mu1, u_stop; /* static friction, and the speed below which a face counts as at rest */
} br_model;

typedef struct {
    double T, h, omega, omega2, sw, tmean;
    int diag;
    const char *series;
} br_opts;

/* Parses NAME=VALUE arguments: the driver's own (T, h, Omega, Omega2, switch, tmean,
 * series), the model parameters by name, then the program's extras through `extra`
 * (returns 1 if it took the name). Returns 0, or 2 on a bad argument. */
static int br_parse(int argc, char **argv, double p[DRUM_P_COUNT], br_opts *o, const char *prog,
                    int (*extra)(const char *name, double v, void *ctx), void *ctx)
{
    o->T = 600.0;
    o->h = 0.01;
    o->omega = 0.02;
    o->omega2 = NAN;
    o->sw = 0.0;
    o->tmean = NAN;
    o->diag = 0;
    o->series = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strncmp(argv[i], "series=", 7)) {
            o->series = argv[i] + 7;
            continue;
        }
        char name[64];
        double v;
        if (sscanf(argv[i], "%63[^=]=%lf", name, &v) != 2) {
            fprintf(stderr, "%s: argument '%s' is not NAME=VALUE\n", prog, argv[i]);
            return 2;
        }
        if (!strcmp(name, "T"))
            o->T = v;
        else if (!strcmp(name, "h"))
            o->h = v;
        else if (!strcmp(name, "Omega"))
            o->omega = v;
        else if (!strcmp(name, "Omega2"))
            o->omega2 = v;
        else if (!strcmp(name, "switch"))
            o->sw = v;
        else if (!strcmp(name, "tmean"))
            o->tmean = v;
        else if (!strcmp(name, "diag"))
            o->diag = v != 0.0;
        else {
            int found = 0;
            for (int k = 0; k < DRUM_P_COUNT; k++)
                if (!strcmp(drum_param_table()[k].name, name)) {
                    p[k] = v;
                    found = 1;
                }
            if (!found && extra) found = extra(name, v, ctx);
            if (!found) {
                fprintf(stderr, "%s: unknown parameter '%s'\n", prog, name);
                return 2;
            }
        }
    }
    if (isnan(o->omega2)) o->omega2 = o->omega;
    if (isnan(o->tmean)) o->tmean = 0.5 * o->T;
    return 0;
}

static double br_cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Drum rate on the sampling interval that starts at t. */
static double br_omega_at(const br_opts *o, double t)
{
    if (!(o->sw > 0.0)) return o->omega;
    const long k = (long)floor(t / o->sw + 1e-9);
    return (k % 2 == 0) ? o->omega : o->omega2;
}

/* diag=1: while the pile flows in [tmean, T], which faces keep it from being at rest. A face
 * is active when |U| >= u_stop or it fails the static test |tan(theta) - s_j| <= mu1. The
 * wall zone: the faces within 0.1 R of a wall. Reported: the share of flowing samples in
 * which every active face is in the wall zone (diag_wall_only), the mean share of active
 * faces, the mean distance from its wall of the farthest active face (diag_reach, in R),
 * and the share of active wall-zone faces that are active by speed (the rest fail only the
 * static test); and, over the stops, the active faces of the last flowing sample before the
 * stop: how many (diag_last_active), the farthest from and the nearest to a wall (in R),
 * and their mean x/R (diag_last_x; x = +R is the wall the flow runs towards for Omega > 0). */
static struct {
    long samples, wall_only, act_wall, act_wall_vel;
    double act_frac, reach;
    /* the last flowing sample: its active faces; summed over the samples just before a stop */
    int last_n, last_valid;
    double last_reach, last_near, last_x;
    long stops;
    double sum_n, sum_reach, sum_near, sum_x;
} br_dg;

/* the previous sample flowed, and the pile is at rest now: its active set was the last */
static void br_diag_stop(void)
{
    if (!br_dg.last_valid) return;
    br_dg.stops++;
    br_dg.sum_n += br_dg.last_n;
    br_dg.sum_reach += br_dg.last_reach;
    br_dg.sum_near += br_dg.last_near;
    br_dg.sum_x += br_dg.last_x;
    br_dg.last_valid = 0;
}

static void br_diag_sample(const br_model *mdl, int aggregate)
{
    int N;
    const double *h, *U;
    double theta, dx;
    if (!mdl->state || mdl->state(mdl->ctx, &N, &h, &U, &theta, &dx) != 0) return;
    const double tt = tan(theta);
    int n_act = 0, far = 0;
    double reach = 0.0, near = INFINITY, xs = 0.0;
    for (int j = 1; j < N; j++) {
        const int v = fabs(U[j]) >= mdl->u_stop;
        const int st = fabs(tt - (h[j] - h[j - 1]) / dx) > mdl->mu1;
        if (!(v || st)) continue;
        n_act++;
        xs += -1.0 + j * 2.0 / N;
        const double dist = (j < N - j ? j : N - j) * 2.0 / N; /* to the nearest wall, in R */
        if (dist > reach) reach = dist;
        if (dist < near) near = dist;
        if (dist >= 0.1)
            far = 1;
        else if (aggregate) {
            br_dg.act_wall++;
            br_dg.act_wall_vel += v;
        }
    }
    br_dg.last_n = n_act;
    br_dg.last_reach = reach;
    br_dg.last_near = n_act ? near : NAN;
    br_dg.last_x = n_act ? xs / n_act : NAN;
    br_dg.last_valid = 1;
    if (!aggregate) return;
    br_dg.samples++;
    br_dg.act_frac += (double)n_act / (N - 1);
    br_dg.reach += reach;
    if (!far && n_act > 0) br_dg.wall_only++;
}

static void br_diag_print(void)
{
    const double n = br_dg.samples > 0 ? (double)br_dg.samples : NAN;
    const double ns = br_dg.stops > 0 ? (double)br_dg.stops : NAN;
    printf(" diag_samples=%ld diag_wall_only=%.4f diag_active=%.4f diag_reach=%.4f diag_wall_by_speed=%.4f"
           " diag_stops=%ld diag_last_active=%.2f diag_last_reach=%.4f diag_last_near=%.4f diag_last_x=%.4f",
           br_dg.samples, br_dg.wall_only / n, br_dg.act_frac / n, br_dg.reach / n,
           br_dg.act_wall > 0 ? (double)br_dg.act_wall_vel / br_dg.act_wall : NAN, br_dg.stops, br_dg.sum_n / ns,
           br_dg.sum_reach / ns, br_dg.sum_near / ns, br_dg.sum_x / ns);
}

/* Runs the loop and prints the report line; `extra_keys` is appended before status.
 * Returns the exit status. */
static int br_run(const br_model *mdl, const br_opts *o, const double p[DRUM_P_COUNT], const char *extra_keys,
                  void (*counters)(void *ctx, double *steps, double *rhs, double *jac))
{
    const double T = o->T, h = o->h;
    const long n = lround(T / h);
    double y[DRUM_Y_COUNT];
    static double cyc_max[BR_MAX_EV], cyc_min[BR_MAX_EV], cum_at_rel[BR_MAX_EV], tcum_at_rel[BR_MAX_EV];
    for (int k = 0; k < BR_MAX_EV; k++) {
        cyc_max[k] = -INFINITY;
        cyc_min[k] = INFINITY;
    }
    /* the series is kept in memory and written after the CPU time is taken */
    double *ser = NULL;
    if (o->series) {
        ser = malloc(sizeof(double) * 4 * (size_t)(n + 1));
        if (!ser) {
            fprintf(stderr, "no memory for the series\n");
            return 2;
        }
    }
    long n_ser = 0;
    double flux_int = 0.0;                       /* rectangle rule, as drum_bench: for mean_flux_ratio */
    double flux_trap = 0.0, torque_trap = 0.0;   /* trapezoid, over [tmean, T] */
    double tflux_int = 0.0;                      /* torque, rectangle rule, for the whole-cycle mean */
    int seen_rel = 0, seen_stop = 0, status = 0; /* seen_stop: releases whose angle entered cyc_max */
    double w = br_omega_at(o, 0.0);
    mdl->set_omega(mdl->ctx, w);
    mdl->outputs(mdl->ctx, y);
    double prev_flux = y[DRUM_Y_flux], prev_torque = y[DRUM_Y_torque];
#define BR_SAMPLE(tk)                                                                                                  \
    do {                                                                                                               \
        if (ser) {                                                                                                     \
            ser[4 * n_ser] = (tk);                                                                                     \
            ser[4 * n_ser + 1] = y[DRUM_Y_theta];                                                                      \
            ser[4 * n_ser + 2] = y[DRUM_Y_flux];                                                                       \
            ser[4 * n_ser + 3] = y[DRUM_Y_torque];                                                                     \
            n_ser++;                                                                                                   \
        }                                                                                                              \
    } while (0)
    BR_SAMPLE(0.0);
    const long kmean = lround(o->tmean / h);
    const double c0 = br_cpu_now();
    for (long k = 1; k <= n; k++) {
        const double wk = br_omega_at(o, (k - 1) * h);
        if (wk != w) {
            w = wk;
            mdl->set_omega(mdl->ctx, w);
        }
        if (mdl->advance(mdl->ctx, k * h) != 0) {
            status = 1;
            break;
        }
        mdl->outputs(mdl->ctx, y);
        /* a cycle's maximum: the sampled values and the angle at its release (the pile turns
         * up to the release and the flow pulls it down within milliseconds, so sampling alone
         * would miss up to Omega h) */
        for (; seen_stop < br_ev.n_rel && seen_stop < BR_MAX_EV; seen_stop++)
            if (br_ev.th_rel[seen_stop] > cyc_max[seen_stop]) cyc_max[seen_stop] = br_ev.th_rel[seen_stop];
        const int cyc = br_ev.n_rel - 1;
        if (cyc >= 0 && cyc < BR_MAX_EV) {
            if (y[DRUM_Y_theta] > cyc_max[cyc]) cyc_max[cyc] = y[DRUM_Y_theta];
            if (y[DRUM_Y_theta] < cyc_min[cyc]) cyc_min[cyc] = y[DRUM_Y_theta];
        }
        while (seen_rel < br_ev.n_rel && seen_rel < BR_MAX_EV) {
            tcum_at_rel[seen_rel] = tflux_int;
            cum_at_rel[seen_rel++] = flux_int;
        }
        flux_int += y[DRUM_Y_flux] * h;
        tflux_int += y[DRUM_Y_torque] * h;
        if (k > kmean) {
            flux_trap += 0.5 * (prev_flux + y[DRUM_Y_flux]) * h;
            torque_trap += 0.5 * (prev_torque + y[DRUM_Y_torque]) * h;
        }
        prev_flux = y[DRUM_Y_flux];
        prev_torque = y[DRUM_Y_torque];
        if (o->diag) {
            if (y[DRUM_Y_flowing] != 0.0)
                br_diag_sample(mdl, k > kmean);
            else
                br_diag_stop();
        }
        BR_SAMPLE(k * h);
    }
    const double cpu = br_cpu_now() - c0;
    if (ser) {
        char ename[1024];
        snprintf(ename, sizeof ename, "%s.events", o->series);
        FILE *fs = fopen(o->series, "w"), *fe = fopen(ename, "w");
        if (!fs || !fe) {
            fprintf(stderr, "cannot write %s\n", o->series);
            return 2;
        }
        for (long k = 0; k < n_ser; k++)
            fprintf(fs, "%.17g %.17g %.17g %.17g\n", ser[4 * k], ser[4 * k + 1], ser[4 * k + 2], ser[4 * k + 3]);
        for (int k = 0; k < br_ev.n_rel; k++) fprintf(fe, "release %.17g %.17g\n", br_ev.t_rel[k], br_ev.th_rel[k]);
        for (int k = 0; k < br_ev.n_stop; k++) fprintf(fe, "stop %.17g %.17g\n", br_ev.t_stop[k], br_ev.th_stop[k]);
        fclose(fs);
        fclose(fe);
        free(ser);
    }
    mdl->outputs(mdl->ctx, y);
    double steps, rhs, jac;
    counters(mdl->ctx, &steps, &rhs, &jac);
    printf("N=%g rtol=%g u_reg=%g W=%g Omega=%g Omega2=%g switch=%g T=%g h=%g cpu=%.4f rtf=%.1f steps=%.0f "
           "rhs=%.0f jac=%.0f avalanches=%.0f flowing_at_end=%.0f mass=%.3e moment=%.3e",
           p[DRUM_P_N], p[DRUM_P_rtol], p[DRUM_P_u_reg], p[DRUM_P_W], o->omega, o->omega2, o->sw, T, h, cpu, T / cpu,
           steps, rhs, jac, y[DRUM_Y_avalanches], y[DRUM_Y_flowing], y[DRUM_Y_mass], y[DRUM_Y_moment]);
    /* statistics over cycles 1 .. n_rel-2 (complete, not the first), as drum_bench */
    int nc = 0;
    double smax = 0, smin = 0, sstop = 0, sper = 0, sdur = 0;
    for (int k = 1; k + 1 < br_ev.n_rel && k < br_ev.n_stop; k++) {
        smax += cyc_max[k];
        smin += cyc_min[k];
        sstop += br_ev.th_stop[k];
        sper += br_ev.t_rel[k + 1] - br_ev.t_rel[k];
        sdur += br_ev.t_stop[k] - br_ev.t_rel[k];
        nc++;
    }
    const double deg = 180.0 / M_PI;
    if (nc > 0) {
        const double tspan = br_ev.t_rel[nc + 1] - br_ev.t_rel[1];
        const double qmean = (cum_at_rel[nc + 1] - cum_at_rel[1]) / tspan;
        printf(" cycles=%d theta_max=%.9f theta_min=%.9f theta_stop=%.9f period=%.9f duration=%.9f "
               "mean_flux_ratio=%.7f mean_flux_cyc=%.10e mean_torque_cyc=%.10e",
               nc, smax / nc * deg, smin / nc * deg, sstop / nc * deg, sper / nc, sdur / nc,
               qmean / (0.5 * o->omega * p[DRUM_P_R] * p[DRUM_P_R]), qmean,
               (tcum_at_rel[nc + 1] - tcum_at_rel[1]) / tspan);
    } else {
        printf(" cycles=0 theta_end=%.9f", y[DRUM_Y_theta] * deg);
    }
    const double win = T - kmean * h;
    printf(" mean_flux=%.10e mean_torque=%.10e", win > 0 ? flux_trap / win : NAN, win > 0 ? torque_trap / win : NAN);
    if (br_ev.n_stop > 0) printf(" theta_stop1=%.9f", br_ev.th_stop[0] * deg);
    if (o->diag) br_diag_print();
    printf("%s last_stop=%.9g status=%d\n", extra_keys ? extra_keys : "",
           br_ev.n_stop > 0 ? br_ev.t_stop[br_ev.n_stop - 1] : -1.0, status);
    return status;
}

#endif
