/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 6: in steady continuous flow the pile angle is section 3's low-flux
 * least-squares angle, up to the discretisation error. The reference is the steady TSS model
 * (src/drum_tss.c, the FMU's quasi_steady level and drumsim steady use it too) with the
 * low-flux closure and the least-squares line, which shares no code with the inertial model's
 * integrators: so this joins the inertial model (eq. 82's depth-velocity law, eq. 85's friction)
 * to an independent statement of the same physics, which the identities of facts 1 to 5 cannot
 * do (a wrong coefficient in U(D) keeps every invariant and flux identity).
 *
 * Reference. Low-flux surface slope s(x) = (35 C / 2)^(2/7) (1 - (x/R)^2)^(2/7) (eq. 66), with
 * C = Omega R^2 d / (4 I0 sqrt(g cos theta)) (delta / dmu)^(5/2), and the least-squares angle
 * tan(theta) = mu1 + dmu <s>_w, weight (3 / (4 R^3)) (R^2 - x^2); theta enters C through
 * cos(theta), and drum_tss_solve takes the root in theta to a few ulp. tests/model/test_tss_angle.c
 * holds that solver to the closed form <s>_w = (35 C / 2)^(2/7) (3/4) B(1/2, 16/7) to 1e-14.
 *
 * Runs: Omega = 0.3 rad/s (above the avalanching range at every grid), from rest at the
 * defaults, 40 s, at N = 200 and 400. Measured: theta - theta_TSS =
 * +0.00925, +0.00456, +0.00226, +0.00113 deg at N = 100, 200, 400, 800: first order, about
 * 0.91 deg / N, from the first-order slope and upwind terms at the walls. Checks:
 *  1. the error halves from N = 200 to 400: ratio in [1.7, 2.3] (measured 2.02). A first-order
 *     error a/N + b/N^2 has ratio 2 + b/(200 a) + ...; 0.3 either side allows b/a up to 60;
 *  2. the first-order extrapolation 2 theta_400 - theta_200 is theta_TSS within 1e-3 deg: it
 *     leaves only the b/N^2 term, measured -3.2e-5 deg; 1e-3 deg is 31 times that, a quarter
 *     of the N = 200 error, so an error that does not vanish with the grid (a 25 percent
 *     error in U(D) moves the steady angle by 0.27 deg) fails it;
 *  3. both runs are steady: theta moves by less than 1e-6 deg over the last 10 s (CVODE has
 *     settled onto the steady state by then: at about 17 s at N = 200, 11 s at N = 400);
 *  4. the depth at the centre is the low-flux depth, the layer that carries Omega R^2 / 2 under
 *     eq. 82 at theta_TSS, within twice what the angle's grid error makes of it (measured
 *     +5.8e-6 and +2.8e-6 relative at N = 200 and 400, bounds 1.2e-5 and 6.0e-6). */
#include "drum_tss.h"
#include "phys.h"

#include <math.h>

/* theta_TSS [rad] for the parameters of an open instance, at drum rate omega; NaN if the
 * solver refuses them. */
static double tss_angle(phys_inst *s, double omega)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    const drum_param_info *info = drum_param_table();
    for (int i = 0; i < DRUM_P_COUNT; i++) p[i] = phys_param(s, info[i].name);
    drum_tss t;
    char msg[512];
    if (drum_tss_solve(&t, p, omega, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg) != DRUM_OK) {
        printf("the TSS solver refuses: %s\n", msg);
        return NAN;
    }
    return t.theta;
}

/* The low-flux depth at the centre [m]: the layer that carries Q(0) = Omega R^2 / 2 (eq. 62)
 * under eq. 82's depth-velocity law, U = (4/35) K D^(5/2), at the TSS angle:
 * D = (35 Q / (4 K))^(2/7), K = delta I0 sqrt(g cos theta_TSS) / (d dmu). */
static double tss_depth(phys_inst *s, double omega, double theta_tss)
{
    const double R = phys_param(s, "R"), W = phys_param(s, "W"), d = phys_param(s, "d");
    const double I0 = phys_param(s, "I0"), g = phys_param(s, "g");
    const double mu1 = tan(phys_param(s, "theta1")), mu2 = tan(phys_param(s, "theta2")), mu_w = phys_param(s, "mu_w");
    const double K = (mu_w / W) * I0 * sqrt(g * cos(theta_tss)) / (d * (mu2 - mu1));
    return pow(35.0 * omega * R * R / 2.0 / (4.0 * K), 2.0 / 7.0);
}

/* Steady angle [rad] of the FMU at grid n, and its drift over the last 10 s. */
static int steady_angle(fmu_api *api, int n, double omega, double *theta, double *drift, double *tss, long *steps,
                        double *depth, double *depth_tss)
{
    phys_inst s;
    if (phys_open(&s, api, "lowflux", "Omega", omega, "N", (double)n, NULL)) return 1;
    *tss = tss_angle(&s, omega);
    *depth_tss = tss_depth(&s, omega, *tss);
    const double H = 0.01, T_END = 40.0;
    phys_out y;
    double lo = INFINITY, hi = -INFINITY;
    while (s.t < T_END - 0.5 * H) {
        if (phys_step(&s, H)) break;
        if (s.t > T_END - 10.0 - 0.5 * H) {
            phys_read(&s, &y);
            lo = fmin(lo, y.theta);
            hi = fmax(hi, y.theta);
        }
    }
    phys_read(&s, &y);
    CHECK_MSG(y.flowing && y.avalanches == 1, "N = %d: continuous flow expected (flowing %d, avalanches %ld)", n,
              y.flowing, y.avalanches);
    *theta = y.theta;
    *depth = y.depth;
    *drift = hi - lo;
    *steps = y.steps;
    const int failed = s.failed;
    phys_close(&s);
    return failed;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.3;
    double th200, th400, dr200, dr400, tss, tss2, D200, D400, Dtss, Dtss2;
    long st200, st400;
    if (steady_angle(&api, 200, OMEGA, &th200, &dr200, &tss, &st200, &D200, &Dtss) ||
        steady_angle(&api, 400, OMEGA, &th400, &dr400, &tss2, &st400, &D400, &Dtss2)) {
        CHECK_MSG(0, "a run failed");
        return test_done("test_phys_lowflux");
    }
    const double e200 = (th200 - tss) * DEG, e400 = (th400 - tss) * DEG;
    const double extrapolated = (2.0 * th400 - th200 - tss) * DEG;
    printf(
        "Omega = %.2f rad/s: low-flux least-squares angle theta_TSS = %.6f deg (docs/model.md section 2 (the TSS model))\n",
        OMEGA, tss * DEG);
    printf("  N = 200: theta = %.6f deg, error %+.6f deg, drift over the last 10 s %.2e deg, %ld CVODE steps\n",
           th200 * DEG, e200, dr200 * DEG, st200);
    printf("  N = 400: theta = %.6f deg, error %+.6f deg, drift over the last 10 s %.2e deg, %ld CVODE steps\n",
           th400 * DEG, e400, dr400 * DEG, st400);
    printf("  error ratio %.3f (first order: 2), extrapolated 2 theta_400 - theta_200 - theta_TSS = %+.2e deg\n",
           e200 / e400, extrapolated);
    /* The depth at the centre against the low-flux depth at theta_TSS. D ~ cos(theta)^(-1/7)
     * through K, so the angle's first-order grid error e (check 1: about 0.91 deg / N) moves
     * D by (1/7) tan(theta) e; CVODE's flux error (1e-9, test_phys_steady) and the
     * regularisation of D ((2/7) (u_reg / U)^2 / 5 = 1e-7 here) are far below. Bound: twice
     * the grid term at 0.91 deg / N, 1.1e-5 relative at N = 200. */
    const double rD200 = (D200 - Dtss) / Dtss, rD400 = (D400 - Dtss) / Dtss;
    const double bD200 = 2.0 * tan(tss) / 7.0 * (0.91 / 200.0) / DEG, bD400 = bD200 / 2.0;
    printf("  depth at the centre: low-flux %.9g mm; N = 200: %.9g mm (relative %+.3e, bound %.2e); N = 400: %.9g "
           "mm (%+.3e, bound %.2e)\n",
           Dtss * 1e3, D200 * 1e3, rD200, bD200, D400 * 1e3, rD400, bD400);
    CHECK_MSG(fabs(rD200) <= bD200 && fabs(rD400) <= bD400,
              "the steady depth at the centre is not the low-flux depth: %+.3e, %+.3e relative", rD200, rD400);
    CHECK_MSG(dr200 * DEG < 1e-6 && dr400 * DEG < 1e-6, "not steady: drifts %.2e and %.2e deg", dr200 * DEG,
              dr400 * DEG);
    CHECK_MSG(e200 / e400 >= 1.7 && e200 / e400 <= 2.3, "the error does not converge at first order: ratio %.3f",
              e200 / e400);
    CHECK_MSG(fabs(extrapolated) <= 1e-3, "the extrapolated angle misses theta_TSS by %.2e deg (limit 1e-3)",
              extrapolated);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_lowflux");
}
