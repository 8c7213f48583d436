/* SPDX-License-Identifier: BSD-2-Clause */
/* Orders of convergence of the projection stepper on the first avalanche of the default
 * scene (Omega = 0.02 rad/s from the flat pile, released at 4.36 s, at rest before 5 s),
 * measured on theta_stop, the angle the pile stops at.
 *
 * Space (cfl 0.4): N = 50, 100, 200, 400. With three or more grids the observed order of
 * successive differences d_k = |s(2N) - s(N)| is p = log2(d_k / d_{k+1}); it needs no
 * converged value. Measured with order = 2 (limited MUSCL): d = 1.50e-2, 4.25e-3, 1.51e-3
 * deg, p = 1.82 and 1.49 (the limiter clips at the fronts and walls, so p lies below 2 and
 * varies from grid to grid); with order = 1 (upwind): d = 8.27e-2, 4.42e-2, 2.33e-2 deg,
 * p = 0.90 and 0.92. The checks are p >= 1.3 for order 2, and p in [0.7, 1.3] for order 1:
 * a first-order scheme cannot pass the first, and a second-order one cannot pass the second,
 * while the spread measured (+-0.2 about the mean) fits inside each.
 *
 * Time (N = 200): cfl 0.4, 0.2, 0.1 halve the step; the ratio of the two differences is 2^p.
 * Measured: order 2 (Stormer-Verlet) d = 7.35e-5, 7.35e-6 deg, ratio 10.0; order 1
 * (symplectic Euler) d = 3.36e-3, 2.02e-3 deg, ratio 1.66. Checks: ratio >= 3 (order >= 1.58)
 * for order 2; ratio in [1.3, 3] for order 1. The order-1 ratio sits below 2 because the
 * stop-time error has a part that does not scale with the step (the arrest of each face is
 * put on a linear velocity path); the time differences of order 2 are 100 times below the
 * space differences at the same N, so they are also checked to be below 1e-3 deg, the
 * order-1 size.
 *
 * The whole test is about 0.5 s of CPU (10,000 steps at N = 400). */
#include "drum.h"

#include <math.h>
#include <stdio.h>

#define DEG (180.0 / M_PI)

#include "testkit.h"

/* theta_stop [deg] of the first avalanche, or NAN if it did not stop by 8 s. */
static double first_stop(int N, int order, double cfl, long *steps)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_solver] = DRUM_SOLVER_PROJECTION;
    p[DRUM_P_order] = order;
    p[DRUM_P_cfl] = cfl;
    drum *m = drum_create(p, 0.0, NULL, NULL);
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

static void space(int order, double pmin, double pmax)
{
    static const int Ns[4] = {50, 100, 200, 400};
    double s[4], d[3];
    for (int i = 0; i < 4; i++) {
        long steps = 0;
        s[i] = first_stop(Ns[i], order, 0.4, &steps);
        printf("order %d N = %3d: theta_stop = %.9f deg (%ld steps)\n", order, Ns[i], s[i], steps);
    }
    for (int i = 0; i < 3; i++) d[i] = fabs(s[i + 1] - s[i]);
    for (int i = 0; i < 2; i++) {
        const double p = log2(d[i] / d[i + 1]);
        const int ok = p >= pmin && p <= pmax;
        printf("%s: order %d, N = %d/%d/%d: differences %.3e, %.3e deg, observed order %.3f (want [%g, %g])\n",
               ok ? "ok" : "FAIL", order, Ns[i], Ns[i + 1], Ns[i + 2], d[i], d[i + 1], p, pmin, pmax);
        if (!ok) test_failures++;
    }
}

static void time_order(int order, double rmin, double rmax, double dmax)
{
    static const double cfl[3] = {0.4, 0.2, 0.1};
    double s[3];
    for (int i = 0; i < 3; i++) {
        long steps = 0;
        s[i] = first_stop(200, order, cfl[i], &steps);
        printf("order %d N = 200 cfl %.1f: theta_stop = %.9f deg (%ld steps)\n", order, cfl[i], s[i], steps);
    }
    const double d0 = fabs(s[1] - s[0]), d1 = fabs(s[2] - s[1]), r = d0 / d1;
    const int ok = r >= rmin && r <= rmax && d0 <= dmax;
    printf("%s: order %d in time: differences %.3e, %.3e deg, ratio %.2f (want [%g, %g], first <= %g deg)\n",
           ok ? "ok" : "FAIL", order, d0, d1, r, rmin, rmax, dmax);
    if (!ok) test_failures++;
}

int main(void)
{
    space(2, 1.3, INFINITY);
    space(1, 0.7, 1.3);
    time_order(2, 3.0, INFINITY, 1e-3);
    time_order(1, 1.3, 3.0, INFINITY);
    return test_done("test_orders");
}
