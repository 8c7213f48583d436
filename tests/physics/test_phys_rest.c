/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 1: at rest d(theta)/dt = Omega exactly, and no solver work is
 * needed to advance it. Checked from t = 0 (pile flat at theta_0) up to 4 s, before the first
 * release, and again over the whole rest period between the first avalanche's stop and the
 * second release. Defaults (N = 200, W = 0.11 m, Omega = 0.02 rad/s), communication step 0.01 s.
 *
 * Tolerance on theta(t) - theta_ref = Omega (t - t_ref), relative 1e-12. The model computes
 * theta = theta_rest + Omega (t_end - t_rest) from the angle and time at which the rest began
 * or Omega last changed (src/drum.c): three roundings, far below the bound derived here for
 * the looser scheme of one increment theta += Omega * (t_end - t) per fmi2DoStep, which
 * the test allows so as not to depend on that choice. That derivation:
 *  - The host's times are t_k = fl(t_{k-1} + h), which is also the FMU's t_end, so the FMU's
 *    t_end - t is the difference of two neighbouring grid times; for k >= 2, t_{k-1} >= t_k / 2
 *    and Sterbenz's lemma makes that difference exact, so the increments telescope exactly to
 *    t_k - t_ref.
 *  - fl(Omega * dt) has relative error <= u = 2^-53 = 1.1e-16.
 *  - Each addition to theta (theta < 1 rad here) rounds by <= ulp/2 <= 2^-54 = 5.6e-17 rad.
 * After k steps the error is <= u Omega k h + k 2^-54, i.e. relative to Omega k h
 * <= u + 2^-54 / (Omega h) = 1.1e-16 + 5.6e-17 / 2e-4 = 2.8e-13; the host's own evaluation of
 * theta - theta_ref (exact by Sterbenz, theta_ref <= theta <= 2 theta_ref) and of
 * Omega (t - t_ref) (two roundings) adds 2u. The worst case is therefore 2.8e-13 and 1e-12
 * leaves a factor 3.5. A pile that creeps (F != 0 at rest), or a rest state integrated by
 * CVODE at rtol 1e-6, misses this by orders of magnitude.
 * theta_dot = Omega - F/M2 with F = 0 at rest, so theta_dot == Omega holds bit for bit, and the
 * solver counters (steps, rhs_evals, jac_evals) must not move while the pile is at rest. */
#include "phys.h"

#include <math.h>

static const double H = 0.01, OMEGA = 0.02, REL_TOL = 1e-12;

typedef struct {
    double worst_rel;
    int points;
} rest_stats;

/* One rest point: theta advanced from (t_ref, theta_ref) at exactly Omega. */
static void check_rest_point(const phys_out *y, double t, double t_ref, double theta_ref, long steps_ref, long rhs_ref,
                             long jac_ref, rest_stats *st)
{
    const double want = OMEGA * (t - t_ref);
    const double rel = fabs((y->theta - theta_ref) - want) / want;
    if (rel > st->worst_rel) st->worst_rel = rel;
    st->points++;
    CHECK_MSG(rel <= REL_TOL, "t = %.2f: theta - theta_ref = %.17g, Omega (t - t_ref) = %.17g, rel %.3g", t,
              y->theta - theta_ref, want, rel);
    CHECK_MSG(y->theta_dot == OMEGA, "t = %.2f: theta_dot = %.17g != Omega", t, y->theta_dot);
    CHECK_MSG(!y->flowing, "t = %.2f: flowing at rest", t);
    CHECK_MSG(y->steps == steps_ref && y->rhs_evals == rhs_ref && y->jac_evals == jac_ref,
              "t = %.2f: solver work at rest: steps %ld (was %ld), rhs %ld (was %ld), jac %ld (was %ld)", t, y->steps,
              steps_ref, y->rhs_evals, rhs_ref, y->jac_evals, jac_ref);
    CHECK_MSG(y->flux == 0.0 && y->depth == 0.0, "t = %.2f: flux %g, depth %g at rest", t, y->flux, y->depth);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    phys_inst s;
    if (phys_open(&s, &api, "rest", "Omega", OMEGA, NULL)) return test_done("test_phys_rest");
    const double theta_0 = phys_param(&s, "theta_0"), theta_start = phys_param(&s, "theta_start");
    phys_out y;

    /* 1. From the initial state at rest up to t = 4 s (the release is due at
     *    (theta_start - theta_0) / Omega = 4.363 s). */
    rest_stats a = {0};
    phys_read(&s, &y);
    CHECK(y.theta == theta_0 && y.steps == 0 && !y.flowing && y.avalanches == 0);
    while (s.t < 4.0 - 0.5 * H) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        check_rest_point(&y, s.t, 0.0, theta_0, 0, 0, 0, &a);
        CHECK(y.avalanches == 0 && y.theta_stop == theta_0);
    }
    CHECK(fabs(s.t - 4.0) < 1e-9 && a.points == 400);
    printf("before the first release: %d points up to t = %.2f s, worst relative error of theta - theta_0 "
           "against Omega t: %.3g (tolerance %.0e), steps = %ld\n",
           a.points, s.t, a.worst_rel, REL_TOL, y.steps);

    /* The release happens in the step that contains t_rel = (theta_start - theta_0) / Omega
     * (a flat pile releases at theta_start exactly). */
    const double t_rel = (theta_start - theta_0) / OMEGA;
    while (y.avalanches == 0 && s.t < 10.0) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
    }
    CHECK_MSG(y.avalanches == 1 && s.t >= t_rel && s.t - H < t_rel,
              "first release seen at t = %.2f s, expected in the step containing %.6f s", s.t, t_rel);
    printf("first release in the step ending at t = %.2f s (t_rel = %.6f s)\n", s.t, t_rel);

    /* 2. Between the first avalanche's stop and the second release. */
    while (y.flowing && s.t < 10.0) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
    }
    CHECK_MSG(!y.flowing && y.avalanches == 1, "the first avalanche had not stopped by t = %.2f", s.t);
    const double t_s = s.t, theta_s = y.theta, theta_stop = y.theta_stop;
    const long steps_s = y.steps, rhs_s = y.rhs_evals, jac_s = y.jac_evals;
    /* the pile stopped inside the last step and turned at Omega since */
    CHECK_MSG(theta_s - theta_stop >= 0.0 && theta_s - theta_stop <= OMEGA * H * (1 + 1e-9),
              "theta = %.17g at the first rest point, theta_stop = %.17g", theta_s, theta_stop);
    CHECK(steps_s > 0);
    rest_stats b = {0};
    double theta_last_rest = theta_s;
    while (s.t < 40.0) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        if (y.avalanches != 1) break;
        theta_last_rest = y.theta;
        check_rest_point(&y, s.t, t_s, theta_s, steps_s, rhs_s, jac_s, &b);
        CHECK(y.theta_stop == theta_stop);
    }
    CHECK_MSG(y.avalanches == 2, "no second release by t = %.2f", s.t);
    /* no release below theta_start */
    CHECK_MSG(theta_last_rest + OMEGA * H >= theta_start, "second release from theta = %.9f deg < theta_start",
              theta_last_rest * DEG);
    printf("between avalanches: stop seen at t = %.2f s (theta_stop = %.6f deg), %d rest points up to the second "
           "release at t = %.2f s, worst relative error %.3g (tolerance %.0e), solver steps frozen at %ld\n",
           t_s, theta_stop * DEG, b.points, s.t, b.worst_rel, REL_TOL, steps_s);
    CHECK(b.points > 1000);
    phys_close(&s);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_rest");
}
