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
 * avalanches, a few 1e-5 m^2 against (b - a) Omega R^2 / 2 = 0.048 m^2: ~1e-3. So the 1 percent
 * of the fact is met by a correct model with room; a mean that misses it means the flux
 * output is not the flux of the conservation law, or Q leaks at a wall. Two windows are
 * checked: releases 1 to 21 (from the flat start) and 2 to 22 (after one cycle).
 *
 * The second window gets 1e-3. Its end terms: Delta(theta) is that of two rest points
 * within one step H before a release at theta_start, |Delta(theta)| < Omega H, i.e. < H / T
 * = 4e-6 relative; Delta(int_left h dx) vanishes in the periodic regime, and what is left is
 * the transient that remains after the first avalanche. The avalanches converge to the
 * periodic regime (theta_stop of avalanches 20 and 21, printed, agree to ~1e-6 deg), so the
 * surface after avalanche 21 is the periodic one and the term is the distance of the surface
 * after avalanche 1 from it, no larger than that of the flat start, which the estimate above
 * puts at ~1e-3 (measured: 1.5e-4 for the first window, 4.9e-5 for the second). The 1 percent
 * of the first window is kept because that estimate is an order of magnitude, not a bound;
 * the second window's 1e-3 is what makes the test see a flux output scaled by 1 + e for
 * e > 1e-3 (a scale of 1.008 passed the 1 percent in both windows).
 *
 * Sampling error. The window runs from the last communication point before release k to the
 * last one before release k + 20: both are at rest, where flux = 0, so the integral over the
 * window is the integral over the whole cycles exactly; only the window's length is off, by
 * less than one step (0.001 s in 231 s: 4e-6 relative). The trapezoid rule's error over an
 * avalanche is <= (dt^2 / 12) * duration * max|Q''|, with Q ~ 1e-2 m^2/s varying on ~0.1 s:
 * ~1e-7 * 0.5 * 1 m^2 against 2.4e-3 m^2 per cycle, ~2e-5 relative; the stop, where flux
 * drops from its last flowing value (below u_stop D ~ 1e-6 m^2/s) to 0 inside one step, adds
 * < 1e-9 m^2 per cycle. The test measures the quadrature error too, by Richardson: the same
 * integral with every other sample (dt = 0.002 s) differs from the dt = 0.001 s one by
 * ~3 times the latter's error, and checks it is below 1e-3 relative, so that the 1 percent
 * test is about the model and not about the sampling. */
#include "phys.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
    int k_first;           /* first release of the window */
    long i_a, i_b;         /* sample indices of the window ends */
    double t_a, t_b;
} window;

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.02, H = 0.001, T_MAX = 300.0, TOL = 0.01, TOL_PERIODIC = 1e-3, QUAD_TOL = 1e-3;
    enum { CYCLES = 20, MAX_SAMPLES = 300001 };
    phys_inst s;
    if (phys_open(&s, &api, "mean_flux", "Omega", OMEGA, NULL)) return test_done("test_phys_mean_flux");
    const double R = phys_param(&s, "R");
    const double q_ref = OMEGA * R * R / 2.0;
    double *q = malloc(sizeof(double) * MAX_SAMPLES);
    double *t = malloc(sizeof(double) * MAX_SAMPLES);
    long *release_idx = calloc(CYCLES + 4, sizeof(long)); /* sample index just before release k */
    double *theta_stop = calloc(CYCLES + 4, sizeof(double));
    phys_out y;
    phys_read(&s, &y);
    long n = 0, aval_prev = 0;
    q[n] = y.flux, t[n] = s.t, n++;
    while (s.t < T_MAX && n < MAX_SAMPLES && y.avalanches <= CYCLES + 2) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        q[n] = y.flux, t[n] = s.t;
        if (y.avalanches != aval_prev) {
            CHECK(y.avalanches == aval_prev + 1);
            if (y.avalanches <= CYCLES + 2) release_idx[y.avalanches] = n - 1;
            CHECK(q[n - 1] == 0.0); /* at rest before the release */
            if (y.avalanches >= 2 && y.avalanches <= CYCLES + 3) theta_stop[y.avalanches - 1] = y.theta_stop;
            aval_prev = y.avalanches;
        }
        n++;
    }
    CHECK_MSG(y.avalanches >= CYCLES + 2, "only %ld releases by t = %.1f s", y.avalanches, s.t);
    if (y.avalanches < CYCLES + 2) return test_done("test_phys_mean_flux");

    for (int k0 = 1; k0 <= 2; k0++) {
        window w = {k0, release_idx[k0], release_idx[k0 + CYCLES], 0, 0};
        w.t_a = t[w.i_a], w.t_b = t[w.i_b];
        double I1 = 0.0, I2 = 0.0;
        for (long i = w.i_a; i < w.i_b; i++) I1 += 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
        long i_end2 = w.i_a + ((w.i_b - w.i_a) / 2) * 2; /* flux is 0 from there to i_b: at rest */
        for (long i = w.i_a; i < i_end2; i += 2) I2 += 0.5 * (q[i] + q[i + 2]) * (t[i + 2] - t[i]);
        const double T = w.t_b - w.t_a;
        const double mean = I1 / T, rel = mean / q_ref - 1.0;
        const double quad = fabs(I1 - I2) / 3.0 / I1; /* Richardson estimate of the dt = 0.001 error */
        const double tol = k0 == 1 ? TOL : TOL_PERIODIC;
        printf("releases %d to %d: t = %.3f to %.3f s (%d cycles, mean period %.4f s), time-mean flux %.9g m2/s, "
               "Omega R^2/2 = %.9g, relative deviation %+.3e (tolerance %.0e); quadrature error estimate %.2e "
               "(tolerance %.0e)\n",
               k0, k0 + CYCLES, w.t_a, w.t_b, CYCLES, T / CYCLES, mean, q_ref, rel, tol, quad, QUAD_TOL);
        CHECK_MSG(fabs(rel) <= tol, "releases %d to %d: time-mean flux off by %.3e relative (tolerance %.0e)", k0,
                  k0 + CYCLES, rel, tol);
        CHECK_MSG(quad <= QUAD_TOL, "quadrature error estimate %.3e", quad);
    }
    double qmax = 0.0;
    for (long i = 0; i < n; i++) qmax = fmax(qmax, q[i]);
    printf("peak flux %.4g m2/s\n", qmax);
    printf("theta_stop of avalanches 1, 2, 20, 21: %.6f %.6f %.6f %.6f deg\n", theta_stop[1] * DEG,
           theta_stop[2] * DEG, theta_stop[20] * DEG, theta_stop[21] * DEG);
    phys_close(&s);
    fmu_api_unload(&api);
    free(q), free(t), free(release_idx), free(theta_stop);
    printf("%ld samples, wall time %.2f s\n", n, phys_wall() - w0);
    return test_done("test_phys_mean_flux");
}
