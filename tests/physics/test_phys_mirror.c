/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 5: Omega -> -Omega mirrors the whole solution (theta -> -theta,
 * x -> -x). Two instances at the defaults (N = 200, W = 0.11 m): Omega = +0.02 rad/s with
 * theta_0 = +30 deg, and Omega = -0.02 rad/s with theta_0 = -30 deg, stepped side by side at
 * 0.01 s for 30 s (releases at 4.36, 15.9 and 27.5 s: two whole avalanches and most of a
 * third). At every communication point: |theta_neg + theta_pos| <= 1e-9 rad,
 * |theta_dot_neg + theta_dot_pos| and |flux_neg + flux_pos| at the same relative level,
 * avalanches and flowing equal, theta_stop mirrored.
 *
 * Where 1e-9 rad comes from. The discrete scheme is exactly symmetric (cell centres exactly
 * antisymmetric, g_i -> g_{N-1-i}, U_j -> -U_{N-j}, every right-hand-side term maps to its
 * mirror image through exact floating-point negations). Whether the computed solution is
 * mirrored to round-off then depends on the arithmetic: a sum, a norm or an LU elimination
 * that runs from index 0 up is reversed by the mirror and rounds differently. Such a
 * difference does not stay at round-off: in the stiff tail of an avalanche, where faces come
 * to rest, CVODE retries steps and re-evaluates the Jacobian every few steps, the
 * accept/retry decisions taken on iterates that differ in the last bit make the two step
 * sequences part, and from then on the runs differ by what two error-controlled solutions
 * differ by, the solver tolerance (~rtol |theta| = 4e-7 rad, and 40 times that at equal time
 * during the next avalanche, whose release it shifts). Measured on a build whose band LU was
 * not mirror-adapted: < 2e-14 rad up to t = 4.73 s, then 1e-7 rad at 4.74 s and 2.4e-5 rad
 * in the third avalanche. The third instance below shows the same mechanism without any
 * mirror: Omega = 0.02 (1 + 2^-52), a one-ulp change of the input, moves theta by 5e-6 to
 * 3e-5 rad (depending on the build).
 * So a computed solution is either mirrored to a few ulps (< 1e-14 rad) or off by >= 1e-7
 * rad; 1e-9 rad lies in that gap, five orders above the first and two below the second,
 * and the test asks for the first: that every operation of the FMU commutes with the mirror
 * (src/drum_mirror_ls.c is written for that). A genuine asymmetry of the model (the wrong
 * upwind side for U < 0, a release angle that is not -theta_start, a sign slip in a frame
 * term) is far beyond either. */
#include "phys.h"

#include <math.h>

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.02, H = 0.01, T_END = 30.0, TOL = 1e-9;
    static phys_inst p, m, u;
    if (phys_open(&p, &api, "pos", "Omega", OMEGA, NULL)) return test_done("test_phys_mirror");
    const double theta_0 = phys_param(&p, "theta_0"), theta_start = phys_param(&p, "theta_start");
    const double rtol = phys_param(&p, "rtol");
    const double omega_ulp = OMEGA * (1.0 + 0x1p-52);
    if (phys_open(&m, &api, "neg", "Omega", -OMEGA, "theta_0", -theta_0, NULL) ||
        phys_open(&u, &api, "ulp", "Omega", omega_ulp, NULL))
        return test_done("test_phys_mirror");
    phys_track tp, tu;
    phys_track_init(&tp, OMEGA, theta_start, 0.0, theta_0);
    phys_track_init(&tu, omega_ulp, theta_start, 0.0, theta_0);
    phys_twin ulp;
    phys_twin_init(&ulp, rtol, (int)phys_param(&p, "N"), 1.0);
    phys_out yp, ym, yu;
    double max_theta = 0.0, t_max = 0.0, max_td = 0.0, max_q = 0.0, qmax = 0.0, tdmax = 0.0, t_part = -1.0;
    double stop_pos[4] = {0}, stop_neg[4] = {0};
    int bad = 0, discrete_bad = 0, exact = 1;
    while (p.t < T_END - 0.5 * H) {
        if (phys_step(&p, H) || phys_step(&m, H) || phys_step(&u, H)) break;
        phys_read(&p, &yp);
        phys_read(&m, &ym);
        phys_read(&u, &yu);
        phys_track_point(&tp, p.t, &yp);
        phys_track_point(&tu, u.t, &yu);
        phys_twin_point(&ulp, p.t, &yp, &tp, &yu, &tu);
        const double d = fabs(ym.theta + yp.theta);
        if (d > max_theta) max_theta = d, t_max = p.t;
        if (t_part < 0.0 && d > TOL) t_part = p.t;
        if (ym.theta != -yp.theta) exact = 0;
        max_td = fmax(max_td, fabs(ym.theta_dot + yp.theta_dot));
        max_q = fmax(max_q, fabs(ym.flux + yp.flux));
        qmax = fmax(qmax, fabs(yp.flux));
        tdmax = fmax(tdmax, fabs(yp.theta_dot));
        if (d > TOL && bad++ < 5)
            fprintf(stderr, "t = %.2f: theta_pos = %.17g, theta_neg = %.17g (sum %.3g rad)\n", p.t, yp.theta, ym.theta,
                    ym.theta + yp.theta);
        if ((ym.flowing != yp.flowing || ym.avalanches != yp.avalanches) && discrete_bad++ < 5)
            fprintf(stderr, "t = %.2f: flowing %d / %d, avalanches %ld / %ld\n", p.t, yp.flowing, ym.flowing,
                    yp.avalanches, ym.avalanches);
        if (yp.avalanches >= 1 && yp.avalanches <= 3) stop_pos[yp.avalanches] = yp.theta_stop;
        if (ym.avalanches >= 1 && ym.avalanches <= 3) stop_neg[ym.avalanches] = ym.theta_stop;
    }
    CHECK_MSG(bad == 0,
              "%d points where |theta_neg + theta_pos| > %.0e rad (first at t = %.2f s, max %.3g at "
              "%.2f s)",
              bad, TOL, t_part, max_theta, t_max);
    CHECK_MSG(discrete_bad == 0, "%d points where flowing or avalanches differ", discrete_bad);
    /* theta_dot and flux: the same gap argument, relative to their own size */
    CHECK_MSG(max_td <= TOL * tdmax, "theta_dot mirrored only to %.3g rad/s (peak %.3g)", max_td, tdmax);
    CHECK_MSG(max_q <= TOL * qmax, "flux mirrored only to %.3g m2/s (peak %.3g)", max_q, qmax);
    CHECK_MSG(yp.avalanches == 3 && ym.avalanches == 3, "expected 3 releases in 30 s, got %ld and %ld", yp.avalanches,
              ym.avalanches);
    /* theta_stop of avalanche k is held until the next stop: read at the last point of each */
    for (int k = 1; k <= 2; k++)
        CHECK_MSG(fabs(stop_neg[k] + stop_pos[k]) <= TOL, "avalanche %d: theta_stop %+.12f / %+.12f deg", k,
                  stop_pos[k] * DEG, stop_neg[k] * DEG);
    printf("mirror: %s; max |theta_neg + theta_pos| = %.3g rad (t = %.2f s; tolerance %.0e), max |theta_dot_neg + "
           "theta_dot_pos| = %.3g rad/s (peak %.3g), max |flux_neg + flux_pos| = %.3g m2/s (peak %.3g); theta_stop "
           "%+.9f / %+.9f deg and %+.9f / %+.9f deg; CVODE steps %ld / %ld\n",
           exact ? "theta bit-identical up to sign" : "not bit-identical", max_theta, t_max, TOL, max_td, tdmax, max_q,
           qmax, stop_pos[1] * DEG, stop_neg[1] * DEG, stop_pos[2] * DEG, stop_neg[2] * DEG, yp.steps, ym.steps);
    printf("for scale, not mirrored: Omega (1 + 2^-52) moves theta by up to %.3g rad (t = %.2f s), %.3g rad at rest, "
           "shifts a release by %.3g s; CVODE steps %ld\n",
           ulp.max_diff, ulp.t_max_diff, ulp.max_rest_diff, ulp.max_dt, yu.steps);
    phys_close(&p);
    phys_close(&m);
    phys_close(&u);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_mirror");
}
