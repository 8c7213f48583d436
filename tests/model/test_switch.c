/* SPDX-License-Identifier: BSD-2-Clause */
/* The two integrators of the flowing regime against each other, and the switch between them.
 *
 * 1. projection and cvode on the first avalanche of the default scene (N = 200, Omega = 0.02
 *    rad/s, from the flat pile). Their theta_stop differ by the sum of two errors:
 *    - CVODE's regularisation error: it solves the friction law regularised over u_reg = 1e-4
 *      m/s, which moves theta_stop by 2.0e-3 deg at the defaults (2.2e-3 deg measured against
 *      the exact-Coulomb explicit code, see tests/physics/test_phys_explicit.c);
 *    - the projection stepper's time error at order 1 (the scheme closest to that explicit
 *      code): at cfl 0.05 its theta_stop is 22.33740 deg against 22.33691 at cfl 0.025 and
 *      about 22.3364 extrapolated (test_orders measures the first-order decay), so 1.0e-3 deg.
 *    The bound is their sum with a margin, 4e-3 deg; a 25 percent error in one integrator's
 *    depth law moved theta_stop by 0.6 deg.
 * 2. auto against projection over 100 s at Omega = 0.02 rad/s: no avalanche lasts the auto
 *    switch's dwell (2.4 s), so auto never hands over to CVODE and must be the projection
 *    run to the bit: every output at every 0.01 s communication point, and so the avalanche
 *    statistics (theta_stop, and the period from the release times).
 * 3. A switch round trip with solver = auto: Omega = 0.3 rad/s from rest for 5 s (continuous
 *    flow: "CVODE takes over" at 2.0 s, one dwell of 8 sqrt(R/g) = 0.97 s after the release),
 *    then 0.02 rad/s: a face slows below 3 u_reg ("the projection stepper takes over", at
 *    5.45 s). The pile does not come to rest: from continuous flow the model has a steady
 *    flow at 0.02 rad/s (flux Omega R^2 / 2 at 26.012 deg), so CVODE takes over again at
 *    6.9 s, and no stop or release follows (measured over 60 s, with Omega = 0 too, where the
 *    pile creeps towards theta1). So the check is the order of the switches (C, then P first
 *    after the change, no stop), and the flow against the same state forged into a
 *    projection-only one (solver = 2, the projection stepper in charge at ts = t, same h, U,
 *    theta): from 10 to 15 s theta of the two agrees within 1e-3 deg, and both flow. In the
 *    steady flow every face slides faster than 5 u_reg, where the regularised law is the
 *    exact one but for D off by (u_reg / U)^2 / 5, so the two differ by much less than a whole
 *    avalanche's regularisation error (item 1, 2.2e-3 deg): 7.6e-5 deg measured. */
#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (180.0 / M_PI)
enum { N = 200 };

#include "testkit.h"

typedef struct {
    char seq[16]; /* event kinds in order: C cvode, P projection, S stop, R release */
    int n;
} events;

static void logger(void *ctx, drum_log_kind kind, const char *msg)
{
    events *e = ctx;
    if (!e || kind != DRUM_LOG_EVENT || e->n >= 15) return;
    char k = 0;
    if (strstr(msg, "CVODE takes over"))
        k = 'C';
    else if (strstr(msg, "the projection stepper takes over"))
        k = 'P';
    else if (strstr(msg, "pile at rest"))
        k = 'S';
    else if (strstr(msg, "release"))
        k = 'R';
    if (k) e->seq[e->n++] = k, e->seq[e->n] = 0;
    printf("  event: %s\n", msg);
}

static drum *make(int solver, int order, double cfl, events *e)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_solver] = solver;
    p[DRUM_P_order] = order;
    p[DRUM_P_cfl] = cfl;
    drum *m = drum_create(p, 0.0, logger, e);
    if (!m) {
        printf("FAIL: no instance\n");
        exit(1);
    }
    return m;
}

static double out(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

static double first_stop(drum *m)
{
    drum_set_omega(m, 0.02);
    for (int k = 1; k <= 160; k++) {
        if (drum_advance(m, 0.05 * k) != DRUM_OK) return NAN;
        if (out(m, DRUM_Y_avalanches) == 1 && out(m, DRUM_Y_flowing) == 0) return out(m, DRUM_Y_theta_stop) * DEG;
    }
    return NAN;
}

static void integrators_agree(void)
{
    drum *a = make(DRUM_SOLVER_PROJECTION, 1, 0.05, NULL), *b = make(DRUM_SOLVER_CVODE, 2, 0.4, NULL);
    const double sa = first_stop(a), sb = first_stop(b);
    REPORT(fabs(sa - sb) <= 4e-3,
           "first avalanche: projection order 1 cfl 0.05 theta_stop = %.6f deg, cvode %.6f, "
           "difference %.2e deg (bound 4e-3)",
           sa, sb, sa - sb);
    drum_free(a);
    drum_free(b);
}

static void auto_is_projection(void)
{
    drum *a = make(DRUM_SOLVER_AUTO, 2, 0.4, NULL), *b = make(DRUM_SOLVER_PROJECTION, 2, 0.4, NULL);
    drum_set_omega(a, 0.02);
    drum_set_omega(b, 0.02);
    double ya[DRUM_Y_COUNT], yb[DRUM_Y_COUNT], t_rel[64], stops[64];
    int diff = -1, nrel = 0, was = 0;
    long k_diff = -1;
    for (long k = 1; k <= 10000; k++) {
        drum_advance(a, 0.01 * k);
        drum_advance(b, 0.01 * k);
        drum_outputs(a, ya);
        drum_outputs(b, yb);
        for (int i = 0; i < DRUM_Y_COUNT && diff < 0; i++)
            if (memcmp(&ya[i], &yb[i], sizeof(double)) != 0) diff = i, k_diff = k;
        if (!was && yb[DRUM_Y_flowing] == 1 && nrel < 64) t_rel[nrel++] = 0.01 * k;
        if (was && yb[DRUM_Y_flowing] == 0 && nrel <= 64) stops[nrel - 1] = yb[DRUM_Y_theta_stop] * DEG;
        was = yb[DRUM_Y_flowing] == 1;
    }
    const double period = nrel > 2 ? (t_rel[nrel - 1] - t_rel[1]) / (nrel - 2) : NAN;
    if (diff >= 0) printf("  first difference at t = %.2f s, output %d\n", 0.01 * (double)k_diff, diff);
    REPORT(diff < 0 && nrel >= 5 && out(a, DRUM_Y_jac_evals) == 0,
           "auto and projection over 100 s at Omega = 0.02: %d avalanches, period %.3f s (to 0.01 s), last theta_stop "
           "%.9f deg, %s",
           nrel, period, nrel ? stops[nrel - 2] : NAN,
           diff < 0 ? "every output bit-identical at 10000 points" : "outputs DIFFER");
    drum_free(a);
    drum_free(b);
}

/* the layout of src/drum_state.c */
#define OFF_P(i) (16u + 8u * (i))
#define OFF_T OFF_P(DRUM_P_COUNT)
#define OFF_H0 (OFF_T + 64u)
#define OFF_INTEG (OFF_H0 + 8u * N + 8u * (N - 1))
#define OFF_TS (OFF_INTEG + 8u)
#define OFF_DWELL (OFF_TS + 8u)
#define OFF_PJ_C (OFF_TS + 40u)
#define OFF_MOVED (OFF_PJ_C + 8u)

static void put_u64(unsigned char *b, size_t at, uint64_t v)
{
    for (int k = 0; k < 8; k++) b[at + k] = (unsigned char)(v >> (8 * k));
}
static void put_f64(unsigned char *b, size_t at, double v)
{
    uint64_t u;
    memcpy(&u, &v, 8);
    put_u64(b, at, u);
}

static void round_trip(void)
{
    events ea = {{0}, 0}, eb = {{0}, 0};
    drum *a = make(DRUM_SOLVER_AUTO, 2, 0.4, &ea);
    drum_set_omega(a, 0.3);
    drum_advance(a, 5.0);
    const int cvode_at_5 = ea.n >= 2 && ea.seq[ea.n - 1] == 'C';
    printf("  events by t = 5 s at Omega = 0.3: %s\n", ea.seq);
    /* the same state under the projection stepper only */
    const size_t len = drum_state_size(a);
    unsigned char *s = malloc(len);
    drum_state_save(a, s, len);
    put_f64(s, OFF_P(DRUM_P_solver), DRUM_SOLVER_PROJECTION);
    put_u64(s, OFF_INTEG, 0);
    put_f64(s, OFF_TS, 5.0);
    put_f64(s, OFF_DWELL, NAN);
    put_f64(s, OFF_PJ_C, NAN);
    put_u64(s, OFF_MOVED, 1);
    drum *b = make(DRUM_SOLVER_PROJECTION, 2, 0.4, &eb);
    const drum_status ld = drum_state_load(b, s, len);
    free(s);
    REPORT(ld == DRUM_OK && cvode_at_5, "at t = 5 s CVODE in charge (%s), state loaded as projection-only (%d)",
           cvode_at_5 ? "yes" : "no", (int)ld);
    drum_set_omega(a, 0.02);
    drum_set_omega(b, 0.02);
    const int n0 = ea.n;
    double worst = 0.0, t_proj = NAN;
    int proj_seen = 0, regime_bad = 0;
    for (long k = 1; k <= 1000; k++) {
        const double t = 5.0 + 0.01 * k;
        drum_advance(a, t);
        drum_advance(b, t);
        if (!proj_seen && ea.n > n0 && ea.seq[n0] == 'P') proj_seen = 1, t_proj = t;
        if (out(a, DRUM_Y_flowing) != 1 || out(b, DRUM_Y_flowing) != 1) regime_bad = 1;
        if (t >= 10.0) worst = fmax(worst, fabs(out(a, DRUM_Y_theta) - out(b, DRUM_Y_theta)) * DEG);
    }
    const char *after = ea.seq + n0;
    REPORT(after[0] == 'P' && strchr(after, 'S') == NULL && eb.n == 0,
           "events after Omega = 0.02: %s (want P first, by %.2f s; then C again in the steady flow), projection-only "
           "run: %d events",
           after, t_proj, eb.n);
    REPORT(worst <= 1e-3 && !regime_bad,
           "steady flow at 0.02 from t = 10 to 15 s: theta auto %.6f, projection %.6f deg, worst difference %.2e deg "
           "(bound 1e-3), both flowing: %s",
           out(a, DRUM_Y_theta) * DEG, out(b, DRUM_Y_theta) * DEG, worst, regime_bad ? "NO" : "yes");
    drum_free(a);
    drum_free(b);
}

int main(void)
{
    integrators_agree();
    auto_is_projection();
    round_trip();
    return test_done("test_switch");
}
