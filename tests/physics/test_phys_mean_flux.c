/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 4: in episodic avalanching the time mean of flux over whole cycles
 * is Omega R^2 / 2. Defaults (N = 200, W = 0.11 m), Omega = 0.02 rad/s, from rest; the flux
 * is sampled at a 0.001 s communication step throughout and integrated with the trapezoid
 * rule over 20 cycles, release to release; releases are found by the avalanches counter.
 *
 * What the fact rests on, for the discrete scheme: summing dg_i/dt over the left half gives
 * d/dt sum_{i<N/2} g_i dx = -Q_{N/2} + Omega R^2 / 2 exactly, so over a window [a, b]
 *   mean(Q_{N/2}) / (Omega R^2 / 2) - 1 = -[Delta (int_left h dx) + Delta(theta) R^2 / 2] / ((b - a) Omega R^2 / 2),
 * where Delta is the change between the two release states. In a periodic regime both vanish;
 * starting from the flat pile the first window carries the left half's surface after 20
 * avalanches, a few 1e-5 m^2 against (b - a) Omega R^2 / 2 = 0.048 m^2: ~1e-3. A mean that
 * misses means the flux output is not the flux of the conservation law, or Q leaks at a wall.
 *
 * Three windows, each with the end term of theta (known exactly: both ends are rest points)
 * taken out, so that only the left half's surface term is left. Bounds, ten times what is
 * measured (solver auto / cvode):
 *  - releases 1 to 21, from the flat start: 2e-3 (measured -2.0e-4 / -1.5e-4), the left half's
 *    surface after 20 avalanches, ~1e-3 by the estimate above;
 *  - releases 2 to 22: 5e-4 (1.8e-5 / 4.7e-5), the transient left after the first avalanche;
 *  - releases 11 to 31, in the periodic regime (theta_stop of avalanches 20, 21 and 30 agree
 *    to 1e-6 deg): under CVODE the surface term is gone and 1e-6 is left for CVODE's error
 *    (measured -9.6e-8); a flux output scaled by 1 + 1e-5 fails it. Under the projection
 *    stepper 4e-4 (measured -3.7e-5, the same from release 5 on): the output between step
 *    points interpolates U D(U) of the step points linearly, while the conservation law
 *    carries Q of the kicked velocities over each drift, and their time integrals differ by a
 *    term of the second order in the step.
 * Usage: test_phys_mean_flux RotatingDrum.so [solver] (1 auto, the default; 3 cvode).
 *
 * Sampling error. The window runs from the last communication point before release k to the
 * last one before release k + 20: both are at rest, where flux = 0, so the integral over the
 * window is the integral over the whole cycles exactly; the window's length differs from whole
 * cycles by less than a step, which the end term of theta accounts for exactly. The trapezoid rule's error over an
 * avalanche is <= (dt^2 / 12) * duration * max|Q''|, with Q ~ 1e-2 m^2/s varying on ~0.1 s:
 * ~1e-7 * 0.5 * 1 m^2 against 2.4e-3 m^2 per cycle, ~2e-5 relative; the stop, where flux
 * drops from its last flowing value (below u_stop D ~ 1e-6 m^2/s) to 0 inside one step, adds
 * < 1e-9 m^2 per cycle. The test measures the quadrature error too, by Richardson: the same
 * integral with every other sample (dt = 0.002 s) differs from the dt = 0.001 s one by
 * ~3 times the latter's error, and checks it is below 1e-6 relative (measured 7.6e-8 at most),
 * so that the bounds are about the model and not about the sampling. */
#include "phys.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
    int k_first;   /* first release of the window */
    long i_a, i_b; /* sample indices of the window ends */
    double t_a, t_b;
} window;

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.02, H = 0.001, T_MAX = 420.0, TOL = 2e-3, TOL_SECOND = 5e-4, QUAD_TOL = 1e-6;
    const double TOL_PERIODIC_PROJ = 4e-4, TOL_PERIODIC_CVODE = 1e-6;
    enum { CYCLES = 20, LAST_WINDOW = 11, MAX_SAMPLES = 420001 };
    phys_inst s;
    const double solver = argc > 2 ? atof(argv[2]) : 1.0;
    if (phys_open(&s, &api, "mean_flux", "Omega", OMEGA, "solver", solver, NULL))
        return test_done("test_phys_mean_flux");
    const double R = phys_param(&s, "R");
    const double q_ref = OMEGA * R * R / 2.0;
    double *q = malloc(sizeof(double) * MAX_SAMPLES);
    double *t = malloc(sizeof(double) * MAX_SAMPLES), *th = malloc(sizeof(double) * MAX_SAMPLES);
    long *release_idx = calloc(LAST_WINDOW + CYCLES + 4, sizeof(long)); /* sample index just before release k */
    double *theta_stop = calloc(LAST_WINDOW + CYCLES + 4, sizeof(double));
    phys_out y;
    phys_read(&s, &y);
    long n = 0, aval_prev = 0;
    q[n] = y.flux, t[n] = s.t, th[n] = y.theta, n++;
    while (s.t < T_MAX && n < MAX_SAMPLES && y.avalanches <= LAST_WINDOW + CYCLES) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        q[n] = y.flux, t[n] = s.t, th[n] = y.theta;
        if (y.avalanches != aval_prev) {
            CHECK(y.avalanches == aval_prev + 1);
            if (y.avalanches <= LAST_WINDOW + CYCLES) release_idx[y.avalanches] = n - 1;
            CHECK(q[n - 1] == 0.0); /* at rest before the release */
            if (y.avalanches >= 2 && y.avalanches <= LAST_WINDOW + CYCLES + 1)
                theta_stop[y.avalanches - 1] = y.theta_stop;
            aval_prev = y.avalanches;
        }
        n++;
    }
    CHECK_MSG(y.avalanches >= LAST_WINDOW + CYCLES, "only %ld releases by t = %.1f s", y.avalanches, s.t);
    if (y.avalanches < LAST_WINDOW + CYCLES) return test_done("test_phys_mean_flux");

    /* windows from releases 1, 2 and LAST_WINDOW; bounds and their reasons in the header */
    const int cvode = solver == 3.0;
    const int k0s[3] = {1, 2, LAST_WINDOW};
    const double tols[3] = {TOL, TOL_SECOND, cvode ? TOL_PERIODIC_CVODE : TOL_PERIODIC_PROJ};
    for (int wi = 0; wi < 3; wi++) {
        const int k0 = k0s[wi];
        window w = {k0, release_idx[k0], release_idx[k0 + CYCLES], 0, 0};
        w.t_a = t[w.i_a], w.t_b = t[w.i_b];
        double I1 = 0.0, I2 = 0.0;
        for (long i = w.i_a; i < w.i_b; i++) I1 += 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
        long i_end2 = w.i_a + ((w.i_b - w.i_a) / 2) * 2; /* flux is 0 from there to i_b: at rest */
        for (long i = w.i_a; i < i_end2; i += 2) I2 += 0.5 * (q[i] + q[i + 2]) * (t[i + 2] - t[i]);
        const double T = w.t_b - w.t_a;
        /* the end term of theta, known exactly (both ends at rest), taken out; the left half's
         * surface term is left, and vanishes in the periodic regime */
        const double mean = (I1 + (th[w.i_b] - th[w.i_a]) * R * R / 2.0) / T, rel = mean / q_ref - 1.0;
        const double quad = fabs(I1 - I2) / 3.0 / I1; /* Richardson estimate of the dt = 0.001 error */
        const double tol = tols[wi];
        printf("releases %d to %d: t = %.3f to %.3f s (%d cycles, mean period %.4f s), time-mean flux %.9g m2/s "
               "(with the change of theta), Omega R^2/2 = %.9g, relative deviation %+.3e (tolerance %.0e); "
               "quadrature error estimate %.2e (tolerance %.0e)\n",
               k0, k0 + CYCLES, w.t_a, w.t_b, CYCLES, T / CYCLES, mean, q_ref, rel, tol, quad, QUAD_TOL);
        CHECK_MSG(fabs(rel) <= tol, "releases %d to %d: time-mean flux off by %.3e relative (tolerance %.0e)", k0,
                  k0 + CYCLES, rel, tol);
        CHECK_MSG(quad <= QUAD_TOL, "quadrature error estimate %.3e", quad);
    }
    double qmax = 0.0;
    for (long i = 0; i < n; i++) qmax = fmax(qmax, q[i]);
    printf("peak flux %.4g m2/s\n", qmax);
    printf("theta_stop of avalanches 1, 2, 20, 21, 30: %.6f %.6f %.6f %.6f %.6f deg\n", theta_stop[1] * DEG,
           theta_stop[2] * DEG, theta_stop[20] * DEG, theta_stop[21] * DEG, theta_stop[30] * DEG);
    phys_close(&s);
    fmu_api_unload(&api);
    free(q), free(t), free(th), free(release_idx), free(theta_stop);
    printf("%ld samples, wall time %.2f s\n", n, phys_wall() - w0);
    return test_done("test_phys_mean_flux");
}
