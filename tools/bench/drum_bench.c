/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_bench: runs the production model (src/, through drum.h, or
 * with variant=K one of CVODE's study variants of src/study/drum_study.h) at a drum rate and prints one key=value line: CPU time, real-time factor, solver
 * counters and the avalanche statistics, the same line as explicit_ref
 * (tools/bench/explicit/bench_report.h). Speed is measured here, never in tests. Also
 *   Omega2=.. switch=..  a drum rate switching every `switch` seconds, Omega first;
 *   series=FILE          theta, flux, torque on the sampling grid and the events;
 *   more digits; event times and angles at full precision.
 * Usage: drum_bench [T=600] [h=0.01] [Omega=0.02] [Omega2=.. switch=..] [series=FILE] [NAME=VALUE] */
#include "explicit/bench_report.h"
#include "drum_study.h"

#include <stdint.h>

/* The event messages are logged after the model has set its time and angle, so the
 * callback reads both at full precision (not the message's 9 and 6 digits): the time with
 * drum_time, the angle from the serialized state. Not with drum_outputs: it caches its
 * values until the next drum_advance, so a call from inside an advance would be returned
 * again, stale, after that advance. */
static drum *the_model;
static int m_state(void *ctx, int *N, const double **h, const double **U, double *theta, double *dx);

static void on_log(void *ctx, drum_log_kind kind, const char *msg)
{
    (void)ctx;
    long k;
    int n;
    const double *h, *U;
    double t, th, theta, dx;
    if (kind == DRUM_LOG_EVENT && the_model) {
        if (m_state(the_model, &n, &h, &U, &theta, &dx) != 0) theta = NAN;
        if (sscanf(msg, "release %ld at t = %lf", &k, &t) == 2)
            br_release(drum_time(the_model), theta);
        else if (sscanf(msg, "pile at rest at t = %lf s, theta_stop = %lf", &t, &th) == 2)
            br_stop(drum_time(the_model), theta);
    } else if (kind != DRUM_LOG_SOLVER) {
        fprintf(stderr, "drum_bench: %s\n", msg);
    }
}

static int m_advance(void *ctx, double t) { return drum_advance(ctx, t) != DRUM_OK; }
static void m_set_omega(void *ctx, double w) { drum_set_omega(ctx, w); }
static void m_outputs(void *ctx, double y[DRUM_Y_COUNT]) { drum_outputs(ctx, y); }
/* diag=1 reads h and U from the serialized state (drum_state.c's documented layout,
 * little-endian f64), so that nothing but drum.h is used. */
static unsigned char *st_buf;
static double *st_h, *st_U;
static int m_state(void *ctx, int *N, const double **h, const double **U, double *theta, double *dx)
{
    drum *m = ctx;
    const size_t len = drum_state_size(m);
    unsigned char *b = st_buf;
    if (!b || drum_state_save(m, b, len) != DRUM_OK) return 1;
    uint32_t n;
    memcpy(&n, b + 8, 4);
    const unsigned char *q = b + 16 + 8 * (DRUM_P_COUNT + 7);
    double R;
    memcpy(&R, b + 16 + 8 * DRUM_P_R, 8);
    memcpy(theta, q, 8);
    memcpy(st_h, q + 8, 8 * (size_t)n);
    st_U[0] = st_U[n] = 0.0;
    memcpy(st_U + 1, q + 8 + 8 * (size_t)n, 8 * (size_t)(n - 1));
    *N = (int)n;
    *h = st_h;
    *U = st_U;
    *dx = 2.0 * R / n;
    return 0;
}

static int variant_extra(const char *name, double v, void *ctx)
{
    if (strcmp(name, "variant") != 0) return 0;
    *(double *)ctx = v;
    return 1;
}

static void m_counters(void *ctx, double *s, double *r, double *j)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(ctx, y);
    *s = y[DRUM_Y_steps];
    *r = y[DRUM_Y_rhs_evals];
    *j = y[DRUM_Y_jac_evals];
}

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    br_opts o;
    double variant = 0.0;
    if (br_parse(argc, argv, p, &o, "drum_bench", variant_extra, &variant)) return 2;
    drum *m = drum_study_create(p, (int)variant, 0.0, on_log, NULL);
    if (!m) return 1;
    const int N = (int)p[DRUM_P_N];
    st_buf = malloc(drum_state_size(m));
    st_h = malloc(sizeof(double) * (size_t)N);
    st_U = malloc(sizeof(double) * (size_t)(N + 1));
    if (!st_buf || !st_h || !st_U) return 1;
    the_model = m;
    /* rest needs every face slower than 2 u_reg (src/drum.c) */
    br_model mdl = {m, m_advance, m_set_omega, m_outputs, m_state, tan(p[DRUM_P_theta1]), 2.0 * p[DRUM_P_u_reg]};
    static const char *const method[] = {"?", "auto", "projection", "cvode"};
    const int solver = (int)p[DRUM_P_solver];
    char extra[96];
    snprintf(extra, sizeof extra, " method=%s solver=%d order=%g cfl=%g variant=%g", method[solver], solver,
             p[DRUM_P_order], p[DRUM_P_cfl], variant);
    const int st = br_run(&mdl, &o, p, extra, m_counters);
    drum_free(m);
    free(st_buf);
    free(st_h);
    free(st_U);
    return st;
}
