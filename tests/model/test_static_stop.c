/* SPDX-License-Identifier: BSD-2-Clause */
/* The static part of the stop criterion decides: a pile whose faces are all slow, one of them
 * statically unstable, is not at rest (docs/model.md section 2: the pile is at rest again
 * when every face is at rest AND statically stable, |tan(theta) - s_j| <= mu1).
 *
 * In a real avalanche the last face to stop is stable when it stops, so no scene of the
 * default kind tells the two halves of the criterion apart. These scenes are forged from the
 * pile at rest after the first avalanche of the default scene (N = 200, Omega = 0.02 rad/s),
 * through the layout of src/drum_state.c: the slope of the most loaded face j* of the middle
 * half lowered until that face is past the Coulomb limit by e in tan(theta) - s_j (every
 * other face stays within it), Omega = 0, the pile flowing; e = 3e-2 in scene 1 (E_PROJ),
 * 1e-4 in scene 2.
 *
 * 1. The projection stepper at order 1 (one kick of dt, then the drift): face j* moves
 *    uphill at U0 = -dt G a, a = tan(theta) - s_j*, G = (5/7) g cos(theta), with dt the first
 *    step's, from docs/model.md's step rule (cfl dx / max(c, c_min), c the wave speed of
 *    U0); every other face is at rest. The kick takes face j* to |V| <= dt G mu1 (the
 *    remainder is the advection term, (11/4) U0^2 / dx, an eighth of G a), so the friction
 *    projection sticks it: the step ends with every face at U = 0 exactly, face j* unstable
 *    by e. Only the static test keeps the pile flowing; the face slides again in the next
 *    step, the excess drains and the pile stops later, every face stable.
 * 2. CVODE (solver = cvode): every face at U = 0, so slower than 2 u_reg from the start, and
 *    face j* unstable. It creeps (docs/model.md section 6, at (e / (delta D0))^(5/2), far
 *    below u_reg) and drains its excess; the pile may stop only once every face passes the
 *    static test.
 * Checked in both: the pile still flows once the first step (1) or 1 ms (2) has passed (in 1,
 * the first step's end is the stored state: every face at U = 0, face j* past the limit), it
 * comes to rest within 60 s, and at the stop every face passes the static test at
 * theta_stop to 1e-9 in tan (the stop is placed where the last face's path reached zero,
 * so the surface is the one the test passed, up to the drift of that part of a step). */
#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proj_state_kit.h"

/* The projection scene's excess: smaller ones (1e-4 to 1e-2 tried) leave a face creeping at
 * U = (excess / (delta D0))^(5/2) (docs/model.md section 6), which drains them too slowly to
 * stop within 60 s at Omega = 0; 3e-2 slides and stops within 0.1 s. */
#define E_PROJ 3e-2

static drum *make(int solver, int order, log_seen *l)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_solver] = solver;
    p[DRUM_P_order] = order;
    drum *m = drum_create(p, 0.0, logger, l);
    if (!m) {
        printf("FAIL: no instance\n");
        exit(1);
    }
    return m;
}

/* The pile at rest after the first avalanche of the default scene. */
static unsigned char *first_rest(drum *m)
{
    len = drum_state_size(m);
    drum_set_omega(m, 0.02);
    int flowed = 0;
    for (int k = 1; k <= 400 && !(flowed && out(m, DRUM_Y_flowing) == 0.0); k++) {
        drum_advance(m, 0.05 * k);
        flowed |= out(m, DRUM_Y_flowing) == 1.0;
    }
    if (!flowed || out(m, DRUM_Y_flowing) != 0.0) {
        printf("FAIL: the first avalanche did not stop by 20 s\n");
        exit(1);
    }
    return save(m);
}

static double slope(const unsigned char *b, unsigned j, double dx)
{
    return (get_f64(b, OFF_H(j)) - get_f64(b, OFF_H(j - 1))) / dx;
}

/* The largest |tan(theta) - s_j| - mu1 over the faces of a saved state, and where. */
static double worst_excess(const unsigned char *b, double dx, double mu1, unsigned *at)
{
    const double tt = tan(get_f64(b, OFF_THETA));
    double worst = -INFINITY;
    for (unsigned j = 1; j < N; j++) {
        const double ex = fabs(tt - slope(b, j, dx)) - mu1;
        if (ex > worst) worst = ex, *at = j;
    }
    return worst;
}

typedef struct {
    double R, dx, mu1, g, K_sqrt_g, cfl;
} consts;

static consts consts_of(void)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    consts c;
    c.R = p[DRUM_P_R];
    c.dx = 2.0 * c.R / N;
    c.mu1 = tan(p[DRUM_P_theta1]);
    c.g = p[DRUM_P_g];
    const double dmu = tan(p[DRUM_P_theta2]) - c.mu1;
    c.K_sqrt_g = p[DRUM_P_mu_w] / p[DRUM_P_W] * p[DRUM_P_I0] * sqrt(c.g) / (p[DRUM_P_d] * dmu);
    c.cfl = p[DRUM_P_cfl];
    return c;
}

/* The rest state b forged into a flowing one at a step point with Omega = 0 and face j*
 * unstable by e in tan(theta) - s_j: j* the most loaded face of the middle half, its
 * slope lowered by 3 d / dx through h_{j*-1} += d, h_{j*} -= 2 d, h_{j*+1} += d, which keeps
 * sum h and sum x h (the second difference of x is zero). Integrator integ. Returns j*;
 * fills theta and a = tan(theta) - s_j*. */
static unsigned forge(unsigned char *b, const consts *c, unsigned integ, double e, double *theta, double *a)
{
    const double tt = tan(get_f64(b, OFF_THETA));
    unsigned j = N / 4;
    for (unsigned k = N / 4; k <= 3 * N / 4; k++)
        if (tt - slope(b, k, c->dx) > tt - slope(b, j, c->dx)) j = k;
    const double d = (c->mu1 + e - (tt - slope(b, j, c->dx))) * c->dx / 3.0;
    put_f64(b, OFF_H(j - 1), get_f64(b, OFF_H(j - 1)) + d);
    put_f64(b, OFF_H(j), get_f64(b, OFF_H(j)) - 2.0 * d);
    put_f64(b, OFF_H(j + 1), get_f64(b, OFF_H(j + 1)) + d);
    *theta = get_f64(b, OFF_THETA);
    *a = tt - slope(b, j, c->dx);
    b[OFF_REGIME] = 1;
    put_u64(b, OFF_INTEG, integ);
    put_f64(b, OFF_TS, get_f64(b, OFF_T));
    put_f64(b, OFF_OMEGA, 0.0);
    put_f64(b, OFF_DWELL, NAN);
    put_f64(b, OFF_PJ_C, NAN);
    put_u64(b, OFF_MOVED, 1);
    unsigned at = 0, second = 0;
    double second_ex = -INFINITY;
    const double ex = worst_excess(b, c->dx, c->mu1, &at);
    for (unsigned k = 1; k < N; k++) {
        const double x = fabs(tt - slope(b, k, c->dx)) - c->mu1;
        if (k != j && x > second_ex) second_ex = x, second = k;
    }
    printf("forged: theta %.12f deg, face %u past the limit by %.3g in tan; every other face within it (the closest, "
           "face %u, by %.3g)\n",
           *theta * DEG, j, ex, second, -second_ex);
    CHECK_MSG(at == j && fabs(ex - e) < 1e-9 && second_ex < 0.0, "the forged state is not the one intended");
    return j;
}

/* Loads b, then runs until the pile stops (at most 60 s, in 0.1 s steps after t_check); the
 * pile must still flow at t0 + t_check, and at the stop every face must pass the static test. */
static void run_forged(const char *label, drum *m, const unsigned char *b, double t_check, int step_point_at_rest,
                       const consts *c, log_seen *l)
{
    CHECK_MSG(drum_state_load(m, b, len) == DRUM_OK, "%s: forged state refused: %s", label, l->last);
    const double t0 = drum_time(m);
    drum_set_omega(m, 0.0);
    const int stops0 = l->stops;
    drum_advance(m, t0 + t_check);
    REPORT(out(m, DRUM_Y_flowing) == 1.0 && l->stops == stops0,
           "%s: every face slow, one statically unstable: still flowing %.3g s later (flowing %.0f)", label, t_check,
           out(m, DRUM_Y_flowing));
    if (step_point_at_rest) {
        /* the stored state is the first step's end: every face at U = 0, face j* unstable */
        unsigned char *first = save(m);
        unsigned moving = 0, at = 0;
        for (unsigned k = 1; k < N; k++)
            if (get_f64(first, OFF_U(k)) != 0.0) moving = k;
        const double ex = worst_excess(first, c->dx, c->mu1, &at);
        REPORT(
            get_f64(first, OFF_TS) > t0 && moving == 0 && ex > 0.0,
            "%s: the first step (to %.6g s) ends with every face at U = 0 (the last moving: %u) and face %u past the "
            "limit by %.3g: the static test decides",
            label, get_f64(first, OFF_TS) - t0, moving, at, ex);
        free(first);
    }
    for (int k = 1; k <= 600 && out(m, DRUM_Y_flowing) == 1.0; k++) drum_advance(m, t0 + t_check + 0.1 * k);
    unsigned char *now = save(m);
    unsigned at = 0;
    const double ex = worst_excess(now, c->dx, c->mu1, &at);
    REPORT(out(m, DRUM_Y_flowing) == 0.0 && ex <= 1e-9,
           "%s: at rest %.6g s after the load (flowing %.0f), theta_stop %.12f deg; the largest |tan(theta) - s_j| "
           "- mu1 there is %.3g at face %u (bound 1e-9)",
           label, drum_time(m) - t0, out(m, DRUM_Y_flowing), out(m, DRUM_Y_theta_stop) * DEG, ex, at);
    free(now);
}

int main(void)
{
    const consts c = consts_of();
    log_seen l = {0};

    /* 1. the projection stepper at order 1 */
    drum *m = make(DRUM_SOLVER_PROJECTION, 1, &l);
    unsigned char *b = first_rest(m);
    double theta, a;
    const unsigned j = forge(b, &c, 0, E_PROJ, &theta, &a);
    const double G = (5.0 / 7.0) * c.g * cos(theta);
    const double Kc = c.K_sqrt_g * sqrt(cos(theta)), dcoef = pow(35.0 / (4.0 * Kc), 0.4);
    const double cmin = 0.1 * sqrt(c.g * c.R);
    double U0 = 0.0, dt = c.cfl * c.dx / cmin;
    for (int k = 0; k < 100; k++) { /* U0 = -dt(U0) G a, dt from the wave speed of U0 */
        U0 = -dt * G * a;
        const double D = dcoef * pow(fabs(U0), 0.4);
        const double w = 1.375 * fabs(U0) + sqrt(1.375 * 1.375 * U0 * U0 + c.g * cos(theta) * D);
        dt = c.cfl * c.dx / fmax(w, cmin);
    }
    put_f64(b, OFF_U(j), U0);
    printf(
        "projection, order 1: U_%u = %.6g m/s uphill, first step dt = %.6g s, kick remainder bound dt G mu1 = %.3g\n",
        j, U0, dt, dt * G * c.mu1);
    run_forged("projection, order 1", m, b, 1.5 * dt, 1, &c, &l);
    free(b);
    drum_free(m);

    /* 2. CVODE */
    l = (log_seen){0};
    m = make(DRUM_SOLVER_CVODE, 2, &l);
    b = first_rest(m);
    forge(b, &c, 1, 1e-4, &theta, &a);
    run_forged("cvode", m, b, 1e-3, 0, &c, &l);
    free(b);
    drum_free(m);
    return test_done("test_static_stop");
}
