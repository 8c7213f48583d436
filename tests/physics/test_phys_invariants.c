/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 2: integral(h dx) = 0 and integral(x h dx) = 0 to round-off at all
 * times, here over 100 avalanches at Omega = 0.05 rad/s (W = 0.11 m), N = 100 cells.
 *
 * Why N = 100 suffices: the invariants are exact properties of the discrete scheme at every
 * N (flux form with Q_0 = Q_N = 0 for the mass; theta defined as the discrete least-squares
 * slope for the moment), so the grid only changes the cost. Checked at every communication
 * point (0.05 s, so also inside every avalanche, ~10 points each). That the surfaces were
 * not flat (h = 0 would keep both invariants trivially) is checked through the torque
 * output, T = rho_b g W [(2/3) R^3 - integral(h^2 dx) / 2] sin(theta) (docs/model.md section 2),
 * which gives integral(h^2 dx), hence the rms of h, at the end.
 *
 * Tolerance. mass = dx sum h_i and moment = dx sum x_i h_i are computed from h_i = g_i + x_i theta
 * (g: the solver's unknowns, the surface measured from a line through the axis; see
 * src/drum_internal.h), and |x_i theta| <= R |theta| ~ 0.1 m is far larger than |h_i| (mm).
 * Round-off therefore lives at the scale R |theta|, not at the scale of h:
 *  - one conversion g -> h rounds each h_i by <= u R |theta| (u = 2^-53); summed over N
 *    cells with weight dx: |mass error| <= dx N u R |theta| = 2 u |theta| R^2 = 1.5e-16 R^2,
 *    |moment error| <= 2 u |theta| R^3 (one more factor |x_i| <= R);
 *  - each CVODE step rewrites every g_i with roundings of the same size, and the sum of
 *    the g_i is carried from step to step, so over K steps these errors accumulate: at
 *    worst linearly, to K 2 u |theta| R^2; as a random walk (unbiased roundings) to
 *    ~ sqrt(K) 2 u |theta| R^2.
 * Here K = 1.7e5 CVODE steps for 100 avalanches and |theta| ~ 0.5, so the worst case is
 * 1.7e5 u R^2 = 1.9e-11 R^2 and the random walk 410 u R^2 = 4.6e-14 R^2. Measured before
 * src/drum_rhs.c's drum_remove_mass_defect, the growth was linear (~110 u R^2 after 25
 * avalanches, ~450 after 100), a bias of ~4.5 u R^2 per avalanche: CVODE's update
 * g += correction drops, whole, the corrections below half an ulp of the large g_i on the
 * deposit side, and those are one-signed. The model now takes that defect out of h at
 * every stop (a uniform shift), so the samples at rest see the invariant restored and the
 * samples inside the avalanches (about 10 of each) see what conservation is left while the
 * pile flows. Hence two tolerances:
 *  - flowing: 100 u R^2. One avalanche is K = 1700 steps, whose random walk bound is
 *    sqrt(K) 2 u |theta| R^2 ~ 40 u R^2; 100 u R^2 is 2.5 times that and 15 times the
 *    measured excursion (6.8 u R^2). A leak inside an avalanche above it fails here; a
 *    systematic one below it per avalanche would be taken out at the stop unseen, the price
 *    of the restoring shift.
 *  - at rest: 1 u R^2. After the shift, mass = dx sum(h_i - shift) rounds each term by
 *    u |h_i| (h ~ 10 mm), at most dx N u max|h| = 2 R u max|h| ~ 0.14 u R^2, and the sum
 *    itself as much again (measured: 0.03 u R^2 or less). Without the shift the samples at
 *    rest carry the accumulated defect (442 u R^2 after 100 avalanches) and fail.
 * The moment gets 100 u R^3 throughout (measured ~5 u R^3, no growth, since theta is
 * recomputed from g as the least-squares slope at every output).
 * Both are far below what a non-conservative discretisation gives: an O(dx^2) defect, e.g.
 * using 2R^3/3 for the discrete second moment M2 (relative difference 1/N^2 = 1e-4), puts
 * the moment off by 1e-4 |theta| M2 ~ 3e-5 R^3, and a wall flux Q_0 != 0 of one creeping
 * face (U D ~ 1e-6 m^2/s) drains 1e-7 m^2 per second of flow.
 *
 * theta's motion. The moment holds by construction whatever dg/dt is (theta is defined from
 * g as the least-squares slope), so it cannot see a wrong surface equation: a spurious
 * source -c x_i Q_{N/2} in dg_i/dt keeps both invariants (sum x_i = 0; theta absorbs the
 * moment) and only makes theta turn at theta_dot + c Q_{N/2}. Hence a second scene checks
 * that theta moves as the theta_dot output says, theta_dot = Omega - F / M2 computed from
 * the flux: over each of the first three avalanches, from its first flowing sample t_a, the
 * change theta(t) - theta(t_a) against the trapezoid rule on theta_dot, at every second
 * sample t. The integral, not a difference quotient: a difference quotient divides the
 * samples' solver error by the sampling step (1 ms and 10 rtol |theta| made that 4e-3 rad/s,
 * 100 times its residual, and c up to 0.4 /m^2 passed), while the integral's own error does
 * not grow as the step shrinks, and the source accumulates to c integral(Q_{N/2} dt),
 * 2.5e-3 m^2 c per avalanche here (c is in /m^2; earlier versions of this header wrote /m).
 * The scene runs at rtol = 1e-9 and H = 0.5 ms (N = 100, Omega = 0.05 rad/s), where the
 * solver's part of the bound is a small fraction of the quadrature's, so that the bound is
 * set by a rule whose error is known.
 *
 * Bound on r(t) = theta(t) - theta(t_a) - T_H[theta_dot](t_a, t), the residual. The model's
 * exact solution y* through the state at t_a satisfies the identity exactly (theta is the linear
 * functional -(dx/M2) sum x_i g_i of the state, whose derivative along dg_i/dt is Omega - F/M2
 * by summation by parts), so r is made of three errors:
 *  - quadrature: T_H - integral of the sampled theta_dot. On each double panel [t0, t0 + 2H]
 *    the rule's error is integral(K_H f'') (f = theta_dot), with the Peano kernel
 *    K_H = tau (H - tau) / 2 >= 0 on each panel (tau: time since the panel's start), and the
 *    difference of the rule at H and at 2H on the double panel, (H/2)(2 f1 - f0 - f2), is
 *    integral((K_2H - K_H) f''), where K_2H - K_H = tau H / 2 (mirrored in the second half)
 *    >= K_H pointwise. So wherever f'' keeps its sign over a double panel, |error| <=
 *    (H/2) |f0 - 2 f1 + f2|, and summed over the double panels that is the bound B_q; for
 *    smooth f it is 3 times the error (the kernels' integrals are H^3/2 and H^3/6). On the few
 *    double panels where f'' changes sign it is not a strict bound, only the same estimate
 *    (measured at worst 0.34 of B_q overall). The
 *    argument needs f' continuous and f'' piecewise continuous, which holds inside an
 *    avalanche: the right-hand side is continuous there (the friction is regularised, and the
 *    upwind switch at U = 0 multiplies a vanishing advection term, src/drum_rhs.c); the first
 *    flowing sample comes after the release's kink in f and the last before the stop.
 *  - theta's solver error at t, from the state at t_a: a few rtol |theta| plus what atol on g
 *    (rtol dx, src/drum_solver.c) moves theta by, (1.5/R) rtol dx (test_phys_comm_step.c's
 *    derivation, which takes 5 of each per run): 5 rtol (max|theta| + 1.5 dx / R).
 *  - theta_dot's error, from U's: a few (10) local tolerances rtol |U_j| + atol_u per face, and
 *    |dQ/dU| <= 1.4 D, so |dF| <= 14 rtol dx sum |Q_j| + 14 atol_u dx sum D_j. The layer flows
 *    downhill here (U >= 0 on every face, measured with src/ at hand), so dx sum |Q_j| = F =
 *    M2 |Omega - theta_dot|, and it is thinner than R (D <= 0.071 m = 0.49 R measured), so
 *    dx sum D_j <= 2 R^2 and, with M2 ~ 2 R^3 / 3, integrated over [t_a, t]:
 *    14 rtol integral(|Omega - theta_dot|) + 42 atol_u (t - t_a) / R.
 * Rounding (sums of a thousand terms of size 1e-3 against theta ~ 0.6 rad) is below 1e-13
 * rad. Measured: the two solver terms come to 2.5e-8 rad per avalanche and B_q to 1.5e-6 rad.
 * The residual reaches 0.34 of the bound, early in the first avalanche, where f'' keeps its
 * sign and B_q is 3 times the error, as derived above; later f'' changes sign, the rule's
 * errors cancel and B_q, a sum of absolute values, does not, so at the end of each avalanche
 * the residual is 2e-8 to 4e-8 rad, 1/40 of the bound. A source c Q_{N/2} fails from
 * c ~ 6e-4 /m^2 (1e-3 fails at 1.9 times the bound, 3e-4 passes at 0.49); c = 0.4 /m^2 misses
 * by 1e-3 rad, 660 times the bound. A theta_dot output with 2 R^3 / 3 for M2 (1e-4 of F/M2)
 * misses by 2.4e-5 rad, 19 times (the difference quotient saw it at 0.02 of its tolerance). */
#include "phys.h"

#include <math.h>
#include <stdlib.h>

/* theta's change against the integral of the theta_dot output, see the header. */
static void check_theta_motion(fmu_api *api)
{
    const double OMEGA = 0.05, H = 5e-4, RTOL = 1e-9;
    enum { NAV = 3 };
    phys_inst s;
    if (phys_open(&s, api, "theta_motion", "Omega", OMEGA, "N", 100.0, "rtol", RTOL, "solver", 3.0, NULL)) return;
    const double R = phys_param(&s, "R"), dx = 2.0 * R / phys_param(&s, "N"), atol_u = test_atol_u(api, s.c);
    phys_out y;
    phys_read(&s, &y);
    long cur = 0, k = 0, points = 0;
    int bad = 0;
    /* per avalanche, from its first flowing sample t_a: theta(t_a), the trapezoid sums of
     * theta_dot, |Omega - theta_dot| and the flux, B_q, max |theta|, the last two theta_dot */
    double t_a = 0.0, th_a = 0.0, trap = 0.0, absint = 0.0, qint = 0.0, bq = 0.0, th_max = 0.0, f1 = 0.0, f2 = 0.0,
           q1 = 0.0;
    double worst = 0.0, t_worst = 0.0, r_end = 0.0, b_end = 0.0, dth_end = 0.0, t_end = 0.0, max_res = 0.0,
           max_bq = 0.0;
    int following = 0;
    for (;;) {
        if (!y.flowing && following) {
            printf(
                "theta's motion, avalanche %ld: over %.4f s theta moved by %.9f rad; minus the integral of theta_dot "
                "%+.3e rad (bound %.3e, of which quadrature %.3e); integral of Q(0) dt %.4e m2, so a source c Q(0) "
                "shows from c = %.2g /m2\n",
                cur, t_end - t_a, dth_end, r_end, b_end, bq, qint, b_end / qint);
            following = 0;
        }
        if (y.flowing && y.avalanches != cur) {
            following = 1;
            cur = y.avalanches, k = 0, t_a = s.t, th_a = y.theta, trap = absint = qint = bq = 0.0;
            th_max = fabs(y.theta), f1 = y.theta_dot, q1 = y.flux;
        } else if (y.flowing) {
            const double f = y.theta_dot;
            trap += 0.5 * H * (f1 + f);
            absint += 0.5 * H * (fabs(OMEGA - f1) + fabs(OMEGA - f));
            qint += 0.5 * H * (q1 + y.flux);
            th_max = fmax(th_max, fabs(y.theta));
            if (++k % 2 == 0) {
                bq += 0.5 * H * fabs(f2 - 2.0 * f1 + f);
                const double r = y.theta - th_a - trap;
                const double b_theta = 5.0 * RTOL * (th_max + 1.5 * dx / R);
                const double b_dot = 14.0 * RTOL * absint + 42.0 * atol_u * (s.t - t_a) / R;
                const double b = bq + b_theta + b_dot;
                points++;
                max_res = fmax(max_res, fabs(r));
                max_bq = fmax(max_bq, bq);
                if (fabs(r) / b > worst) worst = fabs(r) / b, t_worst = s.t;
                r_end = r, b_end = b, dth_end = y.theta - th_a, t_end = s.t;
                if (fabs(r) > b && bad++ < 5)
                    fprintf(
                        stderr,
                        "t = %.4f (avalanche %ld, %.4f s after its first flowing sample): theta moved by %.10g "
                        "rad, the integral of theta_dot is %.10g, they differ by %.3g (bound %.3g: quadrature %.3g, "
                        "solver %.3g)\n",
                        s.t, cur, s.t - t_a, y.theta - th_a, trap, r, b, bq, b_theta + b_dot);
            }
            f2 = f1, f1 = f, q1 = y.flux;
        }
        if ((y.avalanches >= NAV && !y.flowing) || s.t > 30.0) break;
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
    }
    CHECK_MSG(y.avalanches >= NAV && !y.flowing, "theta's motion: only %ld avalanches by t = %.1f s", y.avalanches,
              s.t);
    CHECK_MSG(points > 1000, "theta's motion: only %ld flowing points", points);
    CHECK_MSG(bad == 0, "theta's motion: at %d of %ld flowing points theta has not moved by the integral of theta_dot",
              bad, points);
    printf("theta's motion: %ld points in %ld avalanches, max |residual| %.3g rad (max quadrature bound %.3g), worst "
           "at %.2f of the bound (t = %.4f s)\n",
           points, y.avalanches, max_res, max_bq, worst, t_worst);
    phys_close(&s);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    /* argv[2]: another number of avalanches, to watch the growth (the tolerance is derived
     * for 100) */
    const long n_aval = argc > 2 ? atol(argv[2]) : 100;
    const double OMEGA = 0.05, H = 0.05, T_MAX = 6.0 * n_aval, U = 0x1p-53;
    phys_inst s;
    if (phys_open(&s, &api, "invariants", "Omega", OMEGA, "N", 100.0, NULL)) return test_done("test_phys_invariants");
    const double R = phys_param(&s, "R");
    const double tol_flow = 100.0 * U * R * R, tol_rest = 1.0 * U * R * R, tol_moment = 100.0 * U * R * R * R;
    phys_out y;
    double max_mass = 0.0, max_moment = 0.0, max_mass_flow = 0.0, max_mass_rest = 0.0, max_mass_25 = -1.0;
    int bad = 0;
    phys_read(&s, &y);
    CHECK(y.mass == 0.0 && y.moment == 0.0);
    while (s.t < T_MAX && !(y.avalanches >= n_aval && !y.flowing)) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        const double am = fabs(y.mass), amo = fabs(y.moment);
        if (am > max_mass) max_mass = am;
        if (amo > max_moment) max_moment = amo;
        if (y.flowing && am > max_mass_flow) max_mass_flow = am;
        if (y.avalanches == 26 && max_mass_25 < 0.0) max_mass_25 = max_mass;
        const double tol_mass = y.flowing ? tol_flow : tol_rest;
        if (!y.flowing && am > max_mass_rest) max_mass_rest = am;
        if ((am > tol_mass || amo > tol_moment) && bad++ < 5)
            fprintf(stderr, "t = %.2f (avalanche %ld, %s): mass = %.3g m2 (tol %.2g), moment = %.3g m3 (tol %.2g)\n",
                    s.t, y.avalanches, y.flowing ? "flowing" : "at rest", y.mass, tol_mass, y.moment, tol_moment);
    }
    CHECK_MSG(bad == 0, "%d points broke an invariant", bad);
    CHECK_MSG(y.avalanches >= n_aval, "only %ld avalanches by t = %.1f s", y.avalanches, s.t);
    /* the surface left by the avalanches is not flat: integral(h^2 dx) from the torque */
    const double rho_b = phys_param(&s, "rho_b"), g = phys_param(&s, "g"), W = phys_param(&s, "W");
    const double h2 = 2.0 * ((2.0 / 3.0) * R * R * R - y.torque / (rho_b * g * W * sin(y.theta)));
    const double h_rms = sqrt(fmax(h2, 0.0) / (2.0 * R));
    printf("final surface: rms h = %.3f mm (from the torque)\n", h_rms * 1e3);
    CHECK_MSG(h_rms > 1e-4, "the surface is flat (rms h = %.3g m): the invariants were not put to the test", h_rms);
    if (max_mass_25 >= 0.0) /* only a run of more than 25 avalanches has it */
        printf("max |mass| over the first 25 avalanches: %.1f u R^2\n", max_mass_25 / (U * R * R));
    printf("final mass %+.3g m2 = %+.1f u R^2\n", y.mass, y.mass / (U * R * R));
    printf("%ld avalanches by t = %.2f s, %ld CVODE steps; max |mass| while flowing %.3g m2 = %.2f u R^2 "
           "(tolerance %.0f u R^2), at rest %.3g m2 = %.3f u R^2 (tolerance %.0f u R^2); max |moment| = %.3g m3 = "
           "%.1f u R^3 (tolerance %.2g m3)\n",
           y.avalanches, s.t, y.steps, max_mass_flow, max_mass_flow / (U * R * R), tol_flow / (U * R * R),
           max_mass_rest, max_mass_rest / (U * R * R), tol_rest / (U * R * R), max_moment, max_moment / (U * R * R * R),
           tol_moment);
    phys_close(&s);
    check_theta_motion(&api);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_invariants");
}
