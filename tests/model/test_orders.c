/* SPDX-License-Identifier: BSD-2-Clause */
/* Orders of convergence of the projection stepper, in space and in time.
 *
 * The orders are measured where the solution is smooth: a transient of continuous flow. The
 * run starts in the steady flow of Omega = 0.3 rad/s (start = steady, every face sliding),
 * the drum speeds up to 0.36 rad/s at t = 1 ms, and theta at t = 1 s is compared (the pile
 * relaxes with tau = 0.66 s, so the transient is well under way; no face stops). With three
 * levels the observed order of successive differences d_k = |s_{k+1} - s_k| is
 * p = log2(d_k / d_{k+1}); it needs no converged value.
 *
 * Space (cfl 0.4, so dt falls with dx; the time error is far below the space error here, so
 * this is the order in space, and only the time check below tests the order in time): N = 50,
 * 100, 200, 400. Measured with order = 2: d = 1.36e-3, 3.36e-4, 8.34e-5 deg, p = 2.02, 2.01;
 * order = 1: d = 9.47e-3, 4.50e-3, 2.20e-3 deg, p = 1.07 and 1.03 (the steady state alone gives
 * the same: p = 2.01 to 2.02 and 1.01 to 1.06 up to N = 1600). Checks: p in [1.7, 2.3] for
 * order 2 and in [0.7, 1.3] for order 1; neither scheme could pass the other's.
 *
 * Time (N = 200, cfl 0.4, 0.2, 0.1 halve the step; the ratio of the two differences is 2^p).
 * Measured: order 2 (Stormer-Verlet with the trapezoidal forces) d = 6.3e-7, 1.45e-7 deg,
 * ratio 4.3 (4.8 and 6.5 at the next halvings); order 1 (symplectic Euler) d = 3.0e-5,
 * 1.9e-5 deg, ratio 1.57 (2.08 at the next). Checks: ratio >= 3 (p >= 1.58) for order 2, and
 * in [1.3, 3] for order 1.
 *
 * The avalanche: theta_stop of the first avalanche of the default scene (Omega = 0.02 rad/s
 * from the flat pile, released at 4.36 s, at rest before 5 s). Its convergence is set by the
 * stick-slip events at the fronts and walls, which are first order, so its observed order
 * wanders from grid to grid (docs/accuracy.md); what order 2 buys there is a smaller error.
 * Measured: N = 200 to 400 moves it by 1.14e-3 deg at order 2 and by 2.33e-2 deg at order 1;
 * cfl 0.4, 0.2, 0.1 at N = 200 by 3.9e-5 and 4.9e-6 deg at order 2. Checks: order 2's grid
 * difference at most a tenth of order 1's, and its time differences under 1e-4 deg. These are
 * checks of size, not of order: a stepper first order in time (that of commit 52d2d8c) passes them too
 * (1.5e-3 against 2.3e-2 deg; 7.2e-5 and 6.9e-6 deg).
 *
 * The whole test is about 1 s of CPU. */
#include "drum.h"

#include <math.h>
#include <stdio.h>

#define DEG (180.0 / M_PI)

#include "testkit.h"

/* The projection stepper at the defaults but for N, order, cfl and start. */
static drum *projection(int N, int order, double cfl, int start)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_solver] = DRUM_SOLVER_PROJECTION;
    p[DRUM_P_order] = order;
    p[DRUM_P_cfl] = cfl;
    p[DRUM_P_start] = start;
    return drum_create(p, 0.0, NULL, NULL);
}

/* theta_stop [deg] of the first avalanche, or NAN if it did not stop by 8 s. */
static double first_stop(int N, int order, double cfl, long *steps)
{
    drum *m = projection(N, order, cfl, DRUM_START_REST);
    if (!m) return NAN;
    drum_set_omega(m, 0.02);
    double y[DRUM_Y_COUNT], stop = NAN;
    for (int k = 1; k <= 160; k++) {
        if (drum_advance(m, 0.05 * k) != DRUM_OK) break;
        drum_outputs(m, y);
        if (y[DRUM_Y_avalanches] == 1 && y[DRUM_Y_flowing] == 0) {
            stop = y[DRUM_Y_theta_stop] * DEG;
            *steps = (long)y[DRUM_Y_steps];
            break;
        }
    }
    drum_free(m);
    return stop;
}

/* theta [deg] at t = 1 s of the smooth transient (see the top), or NAN. */
static double smooth_theta(int N, int order, double cfl)
{
    drum *m = projection(N, order, cfl, DRUM_START_STEADY);
    if (!m) return NAN;
    double y[DRUM_Y_COUNT], theta = NAN;
    if (drum_set_omega(m, 0.3) == DRUM_OK && drum_advance(m, 1e-3) == DRUM_OK && drum_set_omega(m, 0.36) == DRUM_OK &&
        drum_advance(m, 1.0) == DRUM_OK) {
        drum_outputs(m, y);
        /* every face slid throughout: no release was counted, and the pile flows */
        if (y[DRUM_Y_flowing] == 1 && y[DRUM_Y_avalanches] == 0) theta = y[DRUM_Y_theta] * DEG;
    }
    drum_free(m);
    return theta;
}

static int check_order(const char *what, int order, const double s[4], double pmin, double pmax)
{
    int ok = 1;
    for (int i = 0; i < 2; i++) {
        const double d0 = fabs(s[i + 1] - s[i]), d1 = fabs(s[i + 2] - s[i + 1]);
        const double p = log2(d0 / d1);
        const int good = p >= pmin && p <= pmax;
        printf("%s: order %d, %s, levels %d-%d: differences %.3e, %.3e deg, observed order %.3f (want [%g, %g])\n",
               good ? "ok" : "FAIL", order, what, i, i + 2, d0, d1, p, pmin, pmax);
        ok = ok && good;
    }
    return ok;
}

static void space(int order, double pmin, double pmax)
{
    static const int Ns[4] = {50, 100, 200, 400};
    double s[4];
    for (int i = 0; i < 4; i++) {
        s[i] = smooth_theta(Ns[i], order, 0.4);
        printf("order %d N = %3d: theta(1 s) = %.12f deg\n", order, Ns[i], s[i]);
    }
    if (!check_order("space (N = 50, 100, 200, 400)", order, s, pmin, pmax)) test_failures++;
}

static void time_order(int order, double rmin, double rmax)
{
    static const double cfl[3] = {0.4, 0.2, 0.1};
    double s[3];
    for (int i = 0; i < 3; i++) {
        s[i] = smooth_theta(200, order, cfl[i]);
        printf("order %d N = 200 cfl %.1f: theta(1 s) = %.12f deg\n", order, cfl[i], s[i]);
    }
    const double d0 = fabs(s[1] - s[0]), d1 = fabs(s[2] - s[1]), r = d0 / d1;
    const int ok = r >= rmin && r <= rmax;
    printf("%s: order %d in time: differences %.3e, %.3e deg, ratio %.2f (want [%g, %g])\n", ok ? "ok" : "FAIL", order,
           d0, d1, r, rmin, rmax);
    if (!ok) test_failures++;
}

static void avalanche(void)
{
    long steps = 0;
    const double a2 = first_stop(200, 2, 0.4, &steps), b2 = first_stop(400, 2, 0.4, &steps);
    const double a1 = first_stop(200, 1, 0.4, &steps), b1 = first_stop(400, 1, 0.4, &steps);
    const double d2 = fabs(b2 - a2), d1 = fabs(b1 - a1);
    REPORT(
        d2 <= 0.1 * d1,
        "first avalanche, N = 200 to 400: theta_stop moves by %.3e deg at order 2, %.3e deg at order 1 (want at most a tenth)",
        d2, d1);
    const double t0 = first_stop(200, 2, 0.2, &steps), t1 = first_stop(200, 2, 0.1, &steps);
    const double e0 = fabs(t0 - a2), e1 = fabs(t1 - t0);
    REPORT(
        e0 <= 1e-4 && e1 <= 1e-4,
        "first avalanche, N = 200, cfl 0.4, 0.2, 0.1: theta_stop moves by %.3e, %.3e deg at order 2 (want <= 1e-4 deg)",
        e0, e1);
}

int main(void)
{
    space(2, 1.7, 2.3);
    space(1, 0.7, 1.3);
    time_order(2, 3.0, INFINITY);
    time_order(1, 1.3, 3.0);
    avalanche();
    return test_done("test_orders");
}
