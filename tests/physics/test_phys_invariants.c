/* MODEL.md section 4, fact 2: integral(h dx) = 0 and integral(x h dx) = 0 to round-off at all
 * times, here over 100 avalanches at Omega = 0.05 rad/s (W = 0.11 m), N = 100 cells.
 *
 * Why N = 100 suffices: the invariants are exact properties of the discrete scheme at every
 * N (flux form with Q_0 = Q_N = 0 for the mass; theta defined as the discrete least-squares
 * slope for the moment), so the grid only changes the cost. Checked at every communication
 * point (0.05 s, so also inside every avalanche, ~10 points each). That the surfaces were
 * not flat (h = 0 would keep both invariants trivially) is checked through the torque
 * output, T = rho_b g W [(2/3) R^3 - integral(h^2 dx) / 2] sin(theta) (MODEL.md section 2),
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
 * the flux: while flowing, with 1 ms communication steps over the first three avalanches,
 * the central difference (theta(t + H) - theta(t - H)) / (2H) against theta_dot(t).
 * Tolerance, per point:
 *  - truncation: the central difference is off by H^2/6 theta'''(xi), xi within H of t;
 *    theta''' is estimated by the five-point third difference at t - H, t, t + H and the
 *    largest taken (it also picks up the kinks of theta_dot where a face stops, where
 *    theta''' is not defined but the third difference is large). Up to ~7.5e-5 rad/s,
 *    right after a release.
 *  - the solver: each theta sample is within E/2 of the exact one, E = 10 rtol |theta| +
 *    1e-7 rad the bound on what two error-controlled values of theta differ by
 *    (test_phys_comm_step.c, phys_twin_tol). That puts <= E / (2H) into the central
 *    difference and <= E / (4H) into the truncation estimate (stencil weights 1, 2, 2, 1 over
 *    2 H^3, times H^2/6): E / H in all, 4e-3 rad/s at |theta| = 0.4. The theta_dot output's
 *    own error, from U's (1.4 rtol relative in Q ~ U^1.4, a few times over: 14 rtol
 *    |Omega - theta_dot|, and atol on U, <= 1e-5 m/s per face, ~1e-5 rad/s through F / M2),
 *    is added as 14 rtol |Omega - theta_dot| and left to E / H's margin otherwise.
 * Measured: the residual equals the truncation estimate to 3e-6 rad/s, so the solver's part
 * is far below its bound. The source above with c = 20 /m (which moved theta_stop by
 * +0.26 deg and passed the invariants) puts 20 Q_{N/2} ~ 0.2 rad/s between the two at peak
 * flux, 50 times the tolerance. */
#include "phys.h"

#include <math.h>
#include <stdlib.h>

/* theta's central difference against the theta_dot output, see the header. */
static void check_theta_motion(fmu_api *api)
{
    const double OMEGA = 0.05, H = 1e-3;
    enum { K = 7, C = 3, NAV = 3 }; /* stencil of the third difference at C - 1 .. C + 1 */
    phys_inst s;
    if (phys_open(&s, api, "theta_motion", "Omega", OMEGA, "N", 100.0, NULL)) return;
    const double rtol = phys_param(&s, "rtol");
    double th[K] = {0}, td[K] = {0}, tt[K] = {0};
    int fl[K] = {0};
    long av[K] = {0};
    phys_out y;
    phys_read(&s, &y);
    long n = 0, points = 0;
    int bad = 0;
    double worst = 0.0, t_worst = 0.0, max_res = 0.0, max_trunc = 0.0, max_tol = 0.0;
    for (;;) {
        for (int k = 0; k < K - 1; k++) th[k] = th[k + 1], td[k] = td[k + 1], tt[k] = tt[k + 1], fl[k] = fl[k + 1],
                                        av[k] = av[k + 1];
        th[K - 1] = y.theta, td[K - 1] = y.theta_dot, tt[K - 1] = s.t, fl[K - 1] = y.flowing, av[K - 1] = y.avalanches;
        if (++n >= K) {
            int same = 1; /* one avalanche, flowing throughout the stencil */
            for (int k = 0; k < K; k++) same &= fl[k] && av[k] == av[0];
            if (same) {
                const double fd = (th[C + 1] - th[C - 1]) / (2.0 * H);
                double d3 = 0.0;
                for (int k = C - 1; k <= C + 1; k++)
                    d3 = fmax(d3, fabs(th[k + 2] - 2.0 * th[k + 1] + 2.0 * th[k - 1] - th[k - 2]) / (2.0 * H * H * H));
                const double trunc = H * H / 6.0 * d3;
                const double E = 10.0 * rtol * fabs(th[C]) + 1e-7;
                const double tol = trunc + E / H + 14.0 * rtol * fabs(OMEGA - td[C]);
                const double res = fabs(fd - td[C]);
                points++;
                if (res > max_res) max_res = res;
                if (trunc > max_trunc) max_trunc = trunc;
                if (tol > max_tol) max_tol = tol;
                if (res / tol > worst) worst = res / tol, t_worst = tt[C];
                if (res > tol && bad++ < 5)
                    fprintf(stderr, "t = %.3f (avalanche %ld): central difference of theta %.6g rad/s, theta_dot %.6g "
                            "rad/s, differ by %.3g (tolerance %.3g, truncation %.3g)\n",
                            tt[C], av[C], fd, td[C], fd - td[C], tol, trunc);
            }
        }
        if ((y.avalanches >= NAV && !y.flowing) || s.t > 30.0) break;
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
    }
    CHECK_MSG(y.avalanches >= NAV && !y.flowing, "theta's motion: only %ld avalanches by t = %.1f s", y.avalanches,
              s.t);
    CHECK_MSG(points > 1000, "theta's motion: only %ld flowing points", points);
    CHECK_MSG(bad == 0, "theta's motion: at %d of %ld flowing points theta does not move at theta_dot", bad, points);
    printf("theta's motion: %ld flowing points in %ld avalanches, max |central difference - theta_dot| %.3g rad/s "
           "(max truncation estimate %.3g, max tolerance %.3g), worst at %.2f of the tolerance (t = %.3f s)\n",
           points, y.avalanches, max_res, max_trunc, max_tol, worst, t_worst);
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
    printf("max |mass| over the first 25 avalanches: %.1f u R^2; final mass %+.3g m2 = %+.1f u R^2\n",
           max_mass_25 / (U * R * R), y.mass, y.mass / (U * R * R));
    printf("%ld avalanches by t = %.2f s, %ld CVODE steps; max |mass| while flowing %.3g m2 = %.2f u R^2 "
           "(tolerance %.0f u R^2), at rest %.3g m2 = %.3f u R^2 (tolerance %.0f u R^2); max |moment| = %.3g m3 = "
           "%.1f u R^3 (tolerance %.2g m3)\n",
           y.avalanches, s.t, y.steps, max_mass_flow, max_mass_flow / (U * R * R), tol_flow / (U * R * R),
           max_mass_rest, max_mass_rest / (U * R * R), tol_rest / (U * R * R), max_moment,
           max_moment / (U * R * R * R), tol_moment);
    phys_close(&s);
    check_theta_motion(&api);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_invariants");
}
