/* docs/model.md section 5, fact 7 (communication-step part): results do not depend on the
 * co-simulation communication step beyond the solver tolerance. Three runs at the defaults
 * (N = 200, W = 0.11 m, Omega = 0.02 rad/s, no Omega change) over 30 s (releases at 4.36,
 * 15.9 and 27.5 s): steps of 0.1 s, of 0.01 s, and a random sequence (0.001 to 0.061 s,
 * fixed seed, cut to land on every multiple of 0.1 s). Compared at the common times k 0.1 s.
 *
 * Criterion, as asked: theta agrees to 10 rtol (|theta| + 3 / N) rad at every common time, with
 * the discrete outputs (avalanches, flowing) equal and theta_stop of each avalanche within
 * the same tolerance.
 *
 * Why the runs could differ at all: at rest the motion is exact and independent of the step
 * (fact 1), and while flowing CVODE (CV_NORMAL) steps past each communication point and
 * interpolates, so its steps do not depend on the grid - except right after a release,
 * where the model re-initialises CVODE, and CVODE's first-step heuristic bounds the initial
 * step by the distance to the first output time (cvHin: at most a tenth of tout - t0). Since
 * commit c693024 the model fixes that first step, so the step sequence is the same for every
 * grid, and the runs agree to round-off (2.3e-12 rad measured, identical step counts).
 * Before it, each avalanche was integrated with a different step sequence
 * per run and the runs differed by what two error-controlled solutions differ by; the
 * following explains what the requested tolerance then covers and what it does not.
 *
 * Equal-phase tolerance, 10 rtol (|theta| + 3 / N) rad (rtol = 1e-6). CVODE keeps the local
 * error of each step below rtol |y_i| + atol_i in the weighted RMS norm; the avalanche is
 * dissipative (Coulomb friction drives every face to rest), so propagated local errors do not
 * grow and the global error of theta over one avalanche is a few rtol |theta|; two runs
 * differ by at most the sum of two such errors: 10 rtol |theta| leaves room for that. The
 * absolute part: atol on the surface unknowns g_i is rtol dx = 2 rtol R / N (src/drum_solver.c;
 * 1.4e-9 m at the defaults), and theta = -(dx/M2) sum x_i g_i weighs them with
 * sum dx |x_i| / M2 = 1.5 / R = 10.4 /m, so an error at atol in every g_i moves theta by
 * 3 rtol / N = 1.5e-8 rad, given the same room of 10: 10 rtol 3 / N. The surfaces left by
 * the runs differ at this level, and the rest that follows carries any difference in theta
 * unchanged to the next release, since release is at theta_start in every run; no error
 * compounds from avalanche to avalanche except through the surface. This tolerance applies
 * at equal phase: at every point where both runs are at rest, and to theta_stop.
 *
 * While flowing, a same-time comparison also sees a time shift: a difference d of theta at
 * rest makes the next release happen dt = d / Omega earlier or later, and during the
 * avalanche theta moves at up to |theta_dot| ~ 0.8 rad/s = 40 Omega, so the same-time
 * difference is ~40 d. With d ~ rtol |theta| = 4e-7 rad that is ~1.6e-5 rad, above the
 * equal-phase tolerance although nothing but the timing differs. (Measured while writing
 * this test, on three successive builds of src/: 2.6e-6, 2.7e-5 and 1.4e-5 rad, all in the
 * third avalanche; a one-ulp change of Omega alone gives 3e-5 rad, see test_phys_mirror.c.
 * The same-time difference during an avalanche measures where a release shift happens to
 * fall, not the solver's accuracy.)
 * A comparison that allows for such a shift (printed as "shift-aware", not asserted):
 * both release times are reconstructed exactly from the rest motion (phys_track in phys.c),
 * and while flowing the allowance is 10 rtol (|theta| + 3 / N) + dt max(|theta_dot_a|,
 * |theta_dot_b|) with the measured shift dt: theta_b(t) = theta_a(t - dt) + e(t) gives
 * |theta_b - theta_a| <= |e| + dt max|theta_dot| over [t - dt, t], and theta_dot changes by
 * less than |theta''| dt < 10 rad/s^2 * 1e-4 s there (< 1e-7 rad in theta). The shift itself
 * is not free: it is the rest difference divided by Omega, and the rest difference is held to
 * the equal-phase tolerance. The discrete outputs (avalanches, flowing) must agree at every
 * common point (a shift of ~1e-5 s puts an event on the other side of a grid point with
 * probability ~1e-4 per event). With a grid-independent step sequence none of this is needed
 * and the plain same-time criterion is asserted. On the builds before c693024 it came out at
 * 0.5, 5.1 and 2.7 times the tolerance; it will fail again as soon as the step sequence
 * depends on the grid. */
#include "phys.h"

#include <math.h>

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
    static phys_inst a, b, c;
    if (phys_open(&a, &api, "h0.1", "Omega", OMEGA, NULL) || phys_open(&b, &api, "h0.01", "Omega", OMEGA, NULL) ||
        phys_open(&c, &api, "random", "Omega", OMEGA, NULL))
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
    const phys_twin *tw[2] = {&ab, &ac};
    const phys_track *tt[2] = {&tb, &tc};
    const char *names[2] = {"0.01 s steps", "random steps"};
    for (int r = 0; r < 2; r++) {
        CHECK_MSG(tw[r]->discrete_mismatch == 0, "%s: %d points where avalanches or flowing differ", names[r],
                  tw[r]->discrete_mismatch);
        CHECK_MSG(tw[r]->worst_plain <= 1.0,
                  "%s: |dtheta| at t = %.1f s is %.3g times 10 rtol (|theta| + 3 / N) (largest release shift %.3g s, "
                  "%.3g of the shift-aware allowance)",
                  names[r], tw[r]->t_worst_plain, tw[r]->worst_plain, tw[r]->max_dt, tw[r]->worst_shift);
        printf("0.1 s steps vs %s (%d common points): max |dtheta| = %.3g rad at t = %.1f s, at rest %.3g rad; plain "
               "ratio to 10 rtol (|theta| + 3 / N): %.3g (t = %.1f s); largest release shift %.3g s; ratio to the "
               "shift-aware allowance %.3g (t = %.1f s)\n",
               names[r], tw[r]->points, tw[r]->max_diff, tw[r]->t_max_diff, tw[r]->max_rest_diff, tw[r]->worst_plain,
               tw[r]->t_worst_plain, tw[r]->max_dt, tw[r]->worst_shift, tw[r]->t_worst_shift);
        for (long k = 1; k <= 2; k++) {
            const double d = fabs(tt[r]->theta_stop[k] - ta.theta_stop[k]);
            const double tol = phys_twin_tol(tw[r], ta.theta_stop[k]);
            printf("  avalanche %ld: theta_stop %.9f vs %.9f deg (|d| = %.3g rad, tolerance %.3g), stop time %.6f vs "
                   "%.6f s\n",
                   k, ta.theta_stop[k] * DEG, tt[r]->theta_stop[k] * DEG, d, tol, ta.t_stop[k], tt[r]->t_stop[k]);
            CHECK_MSG(d <= tol, "%s, avalanche %ld: theta_stop differs by %.3g rad", names[r], k, d);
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
