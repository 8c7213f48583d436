/* SPDX-License-Identifier: BSD-2-Clause */
/* start = steady (src/drum_steady.c, docs/model.md "Starting in steady flow"): the pile starts
 * in the steady continuous flow of the discrete equations at the initial Omega, the state that
 * the time integration converges to.
 *
 * 1. solver = auto at Omega = 0.3 rad/s (well above the transition, so continuous flow is the
 *    only long-run state), rtol = 1e-10. At t = 0: flux = Omega R^2 / 2 (the flux at x = 0 of the
 *    discrete steady continuity, -Omega dx sum_{i<N/2} x_i, is R^2 / 2 exactly in exact
 *    arithmetic; 1e-14 relative allows the N-term sum's rounding) and theta_dot = 0 (1e-14
 *    Omega). Then, stepping by 0.1 s to 10 s, every output stays within rtol |y| of its start:
 *    CVODE holds a fixed point of its right-hand side to its tolerance (the state is a root of
 *    that right-hand side to rounding, so the error estimate it controls is the rounding).
 *    Against a start from rest run for 300 s (the transient decays within 20 s): agreement within
 *    10 rtol |y|, a few times the tolerance CVODE's global error meets over a decaying transient.
 *    That bound, 4.8e-9 rad for theta, resolves the scheme: the steady state of the exact
 *    Coulomb law (the projection stepper's, order 1) lies 3.3e-8 rad away, that of order 2
 *    7.6e-5 rad (measured).
 * 2. solver = projection, orders 1 and 2, default tolerances: the stepper solves each face's
 *    friction equation to 1e-8 relative in u (drum_proj.c, wall_root), an error e U per kick of
 *    length k, i.e. a force e U / k against G in the balance that sets the slopes: the fixed point
 *    of the stepper moves by up to e U_max / (k G) in slope, and theta (the least-squares slope)
 *    by no more. The start is held to that bound, with k = dt / 2 at order 2 and dt at order 1 as
 *    the stepper took them, against a start from rest after 60 s, and over 10 s from the start.
 * 3. The steady start at order 2 on the grids N = 50 to 800 at 0.3 rad/s, and at N = 200 at
 *    1 rad/s: its fixed point of the surface dissipation settles on every one (the plain
 *    iteration contracts by only 0.6 a round at 0.3 rad/s and N = 100, and hardly at all at
 *    1 rad/s: without the Anderson mixing it does not settle in 40 rounds there).
 * 4. Omega = 0: DRUM_WARNING, the pile at rest at theta_0; a new Omega before the first advance
 *    makes the steady state anew. Omega = 1e4 rad/s: no steady angle below 86 deg, DRUM_ERROR,
 *    the state left as it was. Omega = -0.3: the mirror of 0.3 (theta -> -theta, to rounding).
 *    After the first advance a new Omega no longer restarts the state; drum_restart re-arms it;
 *    a saved steady state loads and continues. */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"

static const drum_output_id cont[] = {DRUM_Y_theta, DRUM_Y_flux, DRUM_Y_torque, DRUM_Y_depth, DRUM_Y_inertia};
enum { NC = sizeof cont / sizeof cont[0] };

static drum *make(int start, int solver, int order, double rtol)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_start] = start;
    p[DRUM_P_solver] = solver;
    p[DRUM_P_order] = order;
    p[DRUM_P_rtol] = rtol;
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m) FAIL("drum_create");
    return m;
}

/* the largest |y - y0| / scale over NC outputs, stepping by 0.1 s from t0 to t1 */
static double drift_from(drum *m, const double *y0, double t0, double t1, const double *scale)
{
    double worst = 0.0, y[DRUM_Y_COUNT];
    for (int k = 1; t0 + 0.1 * k <= t1 + 1e-9; k++) {
        if (drum_advance(m, t0 + 0.1 * k) != DRUM_OK) {
            FAIL("advance to %.1f s", t0 + 0.1 * k);
            break;
        }
        drum_outputs(m, y);
        for (int i = 0; i < NC; i++) worst = fmax(worst, fabs(y[cont[i]] - y0[cont[i]]) / scale[i]);
    }
    return worst;
}

static void cvode_case(void)
{
    const double omega = 0.3, rtol = 1e-10;
    drum *m = make(DRUM_START_STEADY, DRUM_SOLVER_AUTO, 2, rtol);
    if (!m) return;
    if (drum_set_omega(m, omega) != DRUM_OK) FAIL("set_omega(0.3) with start = steady");
    double y0[DRUM_Y_COUNT], y[DRUM_Y_COUNT], scale[NC];
    drum_outputs(m, y0);
    const double R = m->c.R, Q = omega * R * R / 2.0;
    printf("auto: start theta = %.15f deg, flux %.17g (Omega R^2/2 = %.17g), theta_dot %.3g\n",
           y0[DRUM_Y_theta] * 180.0 / M_PI, y0[DRUM_Y_flux], Q, y0[DRUM_Y_theta_dot]);
    if (!(y0[DRUM_Y_flowing] == 1.0 && m->integ == INTEG_CVODE)) FAIL("auto: not flowing under CVODE at the start");
    if (!(fabs(y0[DRUM_Y_flux] / Q - 1.0) <= 1e-14)) FAIL("auto: flux %.17g, expected %.17g", y0[DRUM_Y_flux], Q);
    if (!(fabs(y0[DRUM_Y_theta_dot]) <= 1e-14 * omega)) FAIL("auto: theta_dot %.3g at the start", y0[DRUM_Y_theta_dot]);
    for (int i = 0; i < NC; i++) scale[i] = rtol * fabs(y0[cont[i]]);
    const double stay = drift_from(m, y0, 0.0, 10.0, scale);
    printf("auto: over 10 s the outputs stay within %.3g rtol |y| of the start (allowed 1)\n", stay);
    if (!(stay <= 1.0)) FAIL("auto: the steady start drifted by %.3g rtol |y|", stay);
    drum_free(m);

    drum *r = make(DRUM_START_REST, DRUM_SOLVER_AUTO, 2, rtol);
    if (!r) return;
    drum_set_omega(r, omega);
    if (drum_advance(r, 300.0) != DRUM_OK) FAIL("auto: the run from rest failed");
    drum_outputs(r, y);
    double worst = 0.0;
    for (int i = 0; i < NC; i++) worst = fmax(worst, fabs(y[cont[i]] - y0[cont[i]]) / scale[i]);
    printf("auto: from rest after 300 s theta = %.15f deg; the outputs within %.3g rtol |y| of the steady start "
           "(allowed 10)\n",
           y[DRUM_Y_theta] * 180.0 / M_PI, worst);
    if (!(worst <= 10.0)) FAIL("auto: the long run from rest ends %.3g rtol |y| from the steady start", worst);
    drum_free(r);
}

static void projection_case(int order)
{
    const double omega = 0.3;
    drum *m = make(DRUM_START_STEADY, DRUM_SOLVER_PROJECTION, order, 1e-6);
    if (!m) return;
    if (drum_set_omega(m, omega) != DRUM_OK) FAIL("projection: set_omega");
    double y0[DRUM_Y_COUNT], y[DRUM_Y_COUNT];
    drum_outputs(m, y0);
    if (drum_advance(m, 1e-9) != DRUM_OK) FAIL("projection: first advance");
    const int N = m->c.N;
    double umax = 0.0;
    for (int j = 1; j < N; j++) umax = fmax(umax, fabs(m->U[j]));
    const double k = order == 2 ? 0.5 * m->pj_dt : m->pj_dt;
    const double G = (5.0 / 7.0) * m->c.g * cos(m->theta);
    const double bound = 1e-8 * umax / (k * G);
    double scale[NC] = {bound, INFINITY, INFINITY, INFINITY, INFINITY};
    const double stay = drift_from(m, y0, 0.0, 10.0, scale) * bound;
    drum *r = make(DRUM_START_REST, DRUM_SOLVER_PROJECTION, order, 1e-6);
    drum_set_omega(r, omega);
    if (drum_advance(r, 60.0) != DRUM_OK) FAIL("projection: the run from rest failed");
    drum_outputs(r, y);
    const double off = fabs(y[DRUM_Y_theta] - y0[DRUM_Y_theta]);
    printf("projection order %d: start theta %.15f deg; over 10 s it moves by %.3g rad, the run from rest ends "
           "%.3g rad away (bound e U_max / (k G) = %.3g rad, U_max %.3g m/s, k %.3g s)\n",
           order, y0[DRUM_Y_theta] * 180.0 / M_PI, stay, off, bound, umax, k);
    if (!(stay <= bound)) FAIL("projection order %d: the steady start moved by %.3g rad", order, stay);
    if (!(off <= bound)) FAIL("projection order %d: the run from rest ends %.3g rad away", order, off);
    drum_free(m);
    drum_free(r);
}

static void grids(void)
{
    static const struct {
        int N;
        double omega;
    } cases[] = {{50, 0.3}, {100, 0.3}, {200, 0.3}, {400, 0.3}, {800, 0.3}, {200, 1.0}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double p[DRUM_P_COUNT];
        drum_params_default(p);
        p[DRUM_P_start] = DRUM_START_STEADY;
        p[DRUM_P_solver] = DRUM_SOLVER_PROJECTION;
        p[DRUM_P_N] = cases[i].N;
        drum *m = drum_create(p, 0.0, NULL, NULL);
        if (!m) {
            FAIL("drum_create at N = %d", cases[i].N);
            continue;
        }
        const drum_status st = drum_set_omega(m, cases[i].omega);
        double y[DRUM_Y_COUNT];
        drum_outputs(m, y);
        printf("steady start at N = %d, Omega = %g rad/s: status %d, flowing %g\n", cases[i].N, cases[i].omega, (int)st,
               y[DRUM_Y_flowing]);
        if (!(st == DRUM_OK && y[DRUM_Y_flowing] == 1.0))
            FAIL("the steady start at N = %d, Omega = %g rad/s was refused", cases[i].N, cases[i].omega);
        drum_free(m);
    }
}

static void edges(void)
{
    double y[DRUM_Y_COUNT], y3[DRUM_Y_COUNT];
    drum *m = make(DRUM_START_STEADY, DRUM_SOLVER_AUTO, 2, 1e-6);
    if (!m) return;
    if (drum_set_omega(m, 0.0) != DRUM_WARNING) FAIL("Omega = 0 with start = steady: expected DRUM_WARNING");
    drum_outputs(m, y);
    if (!(y[DRUM_Y_flowing] == 0.0 && y[DRUM_Y_theta] == m->p[DRUM_P_theta_0]))
        FAIL("Omega = 0: not at rest at theta_0");
    if (drum_set_omega(m, 0.3) != DRUM_OK) FAIL("Omega = 0.3 after 0");
    drum_outputs(m, y3);
    if (y3[DRUM_Y_flowing] != 1.0) FAIL("Omega = 0.3 after 0: not flowing");
    if (drum_set_omega(m, 1e4) != DRUM_ERROR) FAIL("Omega = 1e4: expected DRUM_ERROR");
    drum_outputs(m, y);
    if (!(y[DRUM_Y_theta] == y3[DRUM_Y_theta] && y[DRUM_Y_flowing] == 1.0)) FAIL("Omega = 1e4 changed the state");
    if (drum_set_omega(m, -0.3) != DRUM_OK) FAIL("Omega = -0.3");
    drum_outputs(m, y);
    printf("mirror: theta(-0.3) + theta(0.3) = %.3g rad\n", y[DRUM_Y_theta] + y3[DRUM_Y_theta]);
    if (!(fabs(y[DRUM_Y_theta] + y3[DRUM_Y_theta]) <= 1e-14)) FAIL("Omega = -0.3 is not the mirror of 0.3");
    drum_set_omega(m, 0.3);
    /* a saved steady state, loaded into a fresh instance, continues as the original does */
    const size_t n = drum_state_size(m);
    unsigned char *buf = malloc(n);
    if (!buf || drum_state_save(m, buf, n) != DRUM_OK) FAIL("state save");
    drum *l = make(DRUM_START_STEADY, DRUM_SOLVER_AUTO, 2, 1e-6);
    if (l && buf && drum_state_load(l, buf, n) != DRUM_OK) FAIL("state load");
    if (drum_advance(m, 1.0) != DRUM_OK || (l && drum_advance(l, 1.0) != DRUM_OK)) FAIL("advance after load");
    drum_outputs(m, y);
    if (l) {
        double yl[DRUM_Y_COUNT];
        drum_outputs(l, yl);
        if (yl[DRUM_Y_theta] != y[DRUM_Y_theta])
            FAIL("loaded steady state: theta %.17g, original %.17g", yl[DRUM_Y_theta], y[DRUM_Y_theta]);
        drum_free(l);
    }
    free(buf);
    /* after the first advance, a new Omega is an input change, not a new start */
    drum_set_omega(m, 0.2);
    double y2[DRUM_Y_COUNT];
    drum_outputs(m, y2);
    if (y2[DRUM_Y_theta] != y[DRUM_Y_theta]) FAIL("a new Omega after the start moved theta at once");
    /* drum_restart re-arms it */
    if (drum_restart(m, 0.0) != DRUM_OK) FAIL("restart");
    drum_outputs(m, y);
    if (y[DRUM_Y_flowing] != 0.0) FAIL("restart: not at rest before an Omega is set");
    drum_set_omega(m, 0.3);
    drum_outputs(m, y);
    if (!(y[DRUM_Y_flowing] == 1.0 && y[DRUM_Y_theta] == y3[DRUM_Y_theta])) FAIL("restart: no steady start again");
    /* start = steady with the rate the model holds, without a drum_set_omega after the restart */
    if (drum_restart(m, 0.0) != DRUM_OK || drum_advance(m, 0.5) != DRUM_OK) FAIL("restart and advance");
    drum_outputs(m, y);
    if (!(y[DRUM_Y_flowing] == 1.0 && fabs(y[DRUM_Y_theta] - y3[DRUM_Y_theta]) <= 1e-6 * y3[DRUM_Y_theta]))
        FAIL("advance without set_omega: theta %.17g, expected the steady %.17g", y[DRUM_Y_theta], y3[DRUM_Y_theta]);
    drum_free(m);
}

int main(void)
{
    cvode_case();
    projection_case(1);
    projection_case(2);
    grids();
    edges();
    return test_done("test_start_steady");
}
