/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 7 (communication-step part): results do not depend on the
 * co-simulation communication step. Three runs at the defaults (N = 200, W = 0.11 m,
 * Omega = 0.02 rad/s, no Omega change) over 30 s (releases at 4.36, 15.9 and 27.5 s): steps
 * of 0.1 s, of 0.01 s, and a random sequence (0.001 to 0.061 s, fixed seed, cut to land on
 * every multiple of 0.1 s). Compared at the common times k 0.1 s, which every run reaches at
 * the same double. Usage: test_phys_comm_step RotatingDrum.so [solver], solver 1 (auto, the
 * default: the projection stepper integrates these avalanches) or 3 (cvode).
 *
 * Why the runs agree to the bit. At rest the motion is exact and independent of the step
 * (fact 1). The projection stepper never shortens a step for a communication point: its
 * step sequence is a function of the state alone and the outputs between two step points
 * are interpolated (docs/model.md section 4). CVODE (CV_NORMAL) steps past each
 * communication point and interpolates, so its steps do not depend on the grid either,
 * except right after a release, where the model re-initialises CVODE: CVODE's first-step
 * heuristic bounds the initial step by the distance to the first output time (cvHin: at
 * most a tenth of tout - t0), and the model fixes that first step (src/drum_solver.c) so
 * that the step sequence is the same for every grid. So the design promises bit-identical
 * runs, and the bound on theta and on each theta_stop is round-off: 4 ulps of theta
 * (5e-16 rad here; measured 0 under both solvers, with identical step counts). Without the
 * fixed first step CVODE's runs differ by what two error-controlled solutions differ by
 * (measured 3e-7 rad, a thousand million times the bound).
 *
 * The old criterion is checked too: 10 rtol (|theta| + 3 / N) rad, the equal-phase tolerance
 * of two error-controlled runs (phys_twin_tol), with the discrete outputs (avalanches,
 * flowing) equal at every common point. Its derivation: CVODE keeps the local error of each
 * step below rtol |y_i| + atol_i; the avalanche is dissipative, so two runs differ by at most
 * the sum of two global errors of a few rtol |theta|; the absolute part, atol on the surface
 * unknowns rtol dx = 2 rtol R / N weighed by sum dx |x_i| / M2 = 1.5 / R, moves theta by
 * 3 rtol / N. While flowing a same-time comparison also sees the time shift of a release,
 * dt = d / Omega for a rest difference d, times |theta_dot| ~ 40 Omega: printed as
 * "shift-aware", not asserted. */
#include "phys.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.02, T_END = 30.0;
    const double solver = argc > 2 ? atof(argv[2]) : 1.0;
    static phys_inst a, b, c;
    if (phys_open(&a, &api, "h0.1", "Omega", OMEGA, "solver", solver, NULL) ||
        phys_open(&b, &api, "h0.01", "Omega", OMEGA, "solver", solver, NULL) ||
        phys_open(&c, &api, "random", "Omega", OMEGA, "solver", solver, NULL))
        return test_done("test_phys_comm_step");
    const double theta_0 = phys_param(&a, "theta_0"), theta_start = phys_param(&a, "theta_start");
    const double rtol = phys_param(&a, "rtol");
    phys_track ta, tb, tc;
    phys_track_init(&ta, OMEGA, theta_start, 0.0, theta_0);
    phys_track_init(&tb, OMEGA, theta_start, 0.0, theta_0);
    phys_track_init(&tc, OMEGA, theta_start, 0.0, theta_0);
    phys_twin ab, ac;
    const int N = (int)phys_param(&a, "N");
    phys_twin_init(&ab, rtol, N, 1.0);
    phys_twin_init(&ac, rtol, N, 1.0);
    phys_out ya, yb, yc;
    long steps_c = 0;
    for (int k = 1; k <= (int)(T_END * 10 + 0.5); k++) {
        const double tk = 0.1 * k;
        if (phys_step(&a, tk - a.t)) break;
        phys_read(&a, &ya);
        phys_track_point(&ta, a.t, &ya);
        for (int i = 0; i < 10; i++) {
            if (phys_step(&b, i == 9 ? tk - b.t : 0.01)) break;
            phys_read(&b, &yb);
            phys_track_point(&tb, b.t, &yb);
        }
        while (c.t < tk - 1e-9) {
            double h = 0.001 + 0.06 * urand();
            if (c.t + h > tk - 1e-4) h = tk - c.t;
            if (phys_step(&c, h)) break;
            steps_c++;
            phys_read(&c, &yc);
            phys_track_point(&tc, c.t, &yc);
        }
        if (a.failed || b.failed || c.failed) break;
        phys_twin_point(&ab, tk, &ya, &ta, &yb, &tb);
        phys_twin_point(&ac, tk, &ya, &ta, &yc, &tc);
    }
    CHECK_MSG(ta.consistent && tb.consistent && tc.consistent, "release times could not be reconstructed");
    CHECK_MSG(ya.avalanches == 3 && yb.avalanches == 3 && yc.avalanches == 3, "releases: %ld %ld %ld", ya.avalanches,
              yb.avalanches, yc.avalanches);
    /* 4 ulps of the largest |theta| of the scene (theta_start) */
    const double roundoff = 4.0 * DBL_EPSILON * theta_start;
    const phys_twin *tw[2] = {&ab, &ac};
    const phys_track *tt[2] = {&tb, &tc};
    const char *names[2] = {"0.01 s steps", "random steps"};
    for (int r = 0; r < 2; r++) {
        CHECK_MSG(tw[r]->discrete_mismatch == 0, "%s: %d points where avalanches or flowing differ", names[r],
                  tw[r]->discrete_mismatch);
        CHECK_MSG(tw[r]->max_diff <= roundoff,
                  "%s: |dtheta| = %.3g rad at t = %.1f s, above round-off (4 ulps of theta, %.3g rad): the run "
                  "depends on the communication grid",
                  names[r], tw[r]->max_diff, tw[r]->t_max_diff, roundoff);
        CHECK_MSG(tw[r]->worst_plain <= 1.0,
                  "%s: |dtheta| at t = %.1f s is %.3g times 10 rtol (|theta| + 3 / N) (largest release shift %.3g s, "
                  "%.3g of the shift-aware allowance)",
                  names[r], tw[r]->t_worst_plain, tw[r]->worst_plain, tw[r]->max_dt, tw[r]->worst_shift);
        printf("0.1 s steps vs %s (%d common points): max |dtheta| = %.3g rad at t = %.1f s, at rest %.3g rad; plain "
               "ratio to 10 rtol (|theta| + 3 / N): %.3g (t = %.1f s); largest release shift %.3g s; ratio to the "
               "shift-aware allowance %.3g (t = %.1f s); round-off bound %.3g rad\n",
               names[r], tw[r]->points, tw[r]->max_diff, tw[r]->t_max_diff, tw[r]->max_rest_diff, tw[r]->worst_plain,
               tw[r]->t_worst_plain, tw[r]->max_dt, tw[r]->worst_shift, tw[r]->t_worst_shift, roundoff);
        for (long k = 1; k <= 2; k++) {
            const double d = fabs(tt[r]->theta_stop[k] - ta.theta_stop[k]);
            const double tol = phys_twin_tol(tw[r], ta.theta_stop[k]);
            printf("  avalanche %ld: theta_stop %.9f vs %.9f deg (|d| = %.3g rad, tolerance %.3g), stop time %.6f vs "
                   "%.6f s\n",
                   k, ta.theta_stop[k] * DEG, tt[r]->theta_stop[k] * DEG, d, tol, ta.t_stop[k], tt[r]->t_stop[k]);
            CHECK_MSG(d <= tol, "%s, avalanche %ld: theta_stop differs by %.3g rad", names[r], k, d);
            CHECK_MSG(d <= roundoff, "%s, avalanche %ld: theta_stop differs by %.3g rad, above round-off %.3g rad",
                      names[r], k, d, roundoff);
        }
    }
    printf("CVODE steps %ld / %ld / %ld; %ld random communication steps\n", ya.steps, yb.steps, yc.steps, steps_c);
    phys_close(&a);
    phys_close(&b);
    phys_close(&c);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_comm_step");
}
