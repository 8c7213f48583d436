/* SPDX-License-Identifier: BSD-2-Clause */
/* The friction regularisation converges (docs/model.md section 2: "numerical parameters,
 * documented, shown to converge (theta_stop, period, duration) as they shrink"): at the
 * defaults (N = 200, W = 0.11 m, Omega = 0.02 rad/s) theta_stop of the second and third
 * avalanche with u_reg = 1e-4 m/s and with u_reg = 5e-5 m/s differ by less than 0.01 deg, the
 * issue's bound. The first avalanche is left out of the criterion (it starts from the flat
 * pile, not from a surface left by an avalanche) but printed.
 *
 * Why 0.01 deg is a test and not a formality: with a regularised sgn(U) a face below the
 * Coulomb limit creeps at |U| < u_reg, and the pile is called at rest once every face is
 * slower than 2 u_reg; both move theta_stop by an amount that vanishes with u_reg. A stop
 * criterion that does not converge (a threshold that decides the stop angle, say) gives
 * differences that do not shrink as u_reg halves (see the third run below). The solver's share is rtol |theta| = 4e-7 rad = 2e-5 deg, 500 times
 * below the bound, so the difference measured is the regularisation's. theta_stop is read
 * from the output, which the model sets at the stop event (a root found by the solver, not a
 * communication point), so the 0.1 s communication step does not enter.
 *
 * The bound has a floor as well as a ceiling: |d| must also exceed what two error-controlled
 * runs differ by when nothing but the solver's step sequence differs, 10 rtol (|theta| + 3 / N)
 * rad (derived in test_phys_comm_step.c: a few rtol |theta| of global error per run, plus the
 * atol of the g_i seen through theta; phys_twin_tol) = 3.9e-6 + 1.5e-7 rad = 2.3e-4 deg here.
 * Without the floor a model that ignores u_reg (a hard-coded eps) passes with d = 0; the
 * measured d (7.7e-4 to 7.9e-4 deg) is 3.4 times the floor, so a difference that large is
 * the regularisation's and not the solver's, and shows that u_reg reaches the model. The
 * runs set u_reg themselves, so neither bound depends on the FMU's default. The runs use
 * solver = cvode: the projection stepper (solver = projection, and auto while faces arrest)
 * has exact stick-slip and no u_reg; test_phys_explicit.c and test_phys_orders.c check it.
 *
 * A third run at u_reg = 2.5e-5 m/s is printed, not asserted: the successive differences
 * d1, d2 and the observed order log2(d1 / d2). Measured while writing this test, theta_stop
 * of the second avalanche moves by 1.2e-3, 8.2e-4, 7.5e-4, 3.5e-4, 1.9e-4 deg per halving
 * from u_reg = 2e-4 down to 6.25e-6 m/s: it converges, slowly and not smoothly enough for
 * the order of one halving to mean much (0.1 to 0.4 between builds), so the distance of the
 * u_reg = 1e-4 value from the limit (~2e-3 deg by those numbers) is not what is tested. Also
 * printed: the avalanche durations, with the release time from the exact rest motion
 * (t_rel = t_prev + (theta_start - theta_prev) / Omega from the last rest point) and the stop
 * time likewise (t_stop = t - (theta - theta_stop) / Omega at the first rest point after it). */
#include "phys.h"

#include <math.h>

enum { NAV = 3 };

typedef struct {
    double theta_stop[NAV + 1], t_rel[NAV + 1], t_stop[NAV + 1];
    double rtol;
    int N;
    long steps;
} run_result;

static int run(fmu_api *api, double u_reg, run_result *r)
{
    const double OMEGA = 0.02, H = 0.1;
    static phys_inst s;
    /* u_reg is CVODE's: the projection stepper has no regularisation */
    if (phys_open(&s, api, "reg", "Omega", OMEGA, "u_reg", u_reg, "solver", 3.0, NULL)) return 1;
    const double theta_start = phys_param(&s, "theta_start");
    r->rtol = phys_param(&s, "rtol");
    r->N = (int)phys_param(&s, "N");
    phys_out y, prev;
    phys_read(&s, &y);
    int flowing_prev = 0;
    while (s.t < 60.0 && !(y.avalanches >= NAV && !y.flowing)) {
        prev = y;
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        if (y.avalanches > prev.avalanches && y.avalanches <= NAV) /* released at theta_start */
            r->t_rel[y.avalanches] = s.t - H + (theta_start - prev.theta) / OMEGA;
        if (flowing_prev && !y.flowing && y.avalanches <= NAV) {
            r->theta_stop[y.avalanches] = y.theta_stop;
            r->t_stop[y.avalanches] = s.t - (y.theta - y.theta_stop) / OMEGA;
        }
        flowing_prev = y.flowing;
    }
    r->steps = y.steps;
    CHECK_MSG(y.avalanches == NAV && !y.flowing, "u_reg = %g: %ld avalanches by t = %.1f", u_reg, y.avalanches, s.t);
    phys_close(&s);
    return 0;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double TOL_DEG = 0.01;
    run_result a = {0}, b = {0}, c = {0};
    if (run(&api, 1e-4, &a) || run(&api, 5e-5, &b) || run(&api, 2.5e-5, &c))
        return test_done("test_phys_regularisation");
    double worst = 0.0;
    for (int k = 1; k <= NAV; k++) {
        const double d = (b.theta_stop[k] - a.theta_stop[k]) * DEG;
        printf("avalanche %d: theta_stop %.6f deg (u_reg 1e-4) vs %.6f deg (u_reg 5e-5): difference %+.2e deg%s; "
               "duration %.4f s vs %.4f s\n",
               k, a.theta_stop[k] * DEG, b.theta_stop[k] * DEG, d, k == 1 ? " (not in the criterion)" : "",
               a.t_stop[k] - a.t_rel[k], b.t_stop[k] - b.t_rel[k]);
        if (k >= 2) {
            phys_twin tw;
            phys_twin_init(&tw, fmax(a.rtol, b.rtol), a.N < b.N ? a.N : b.N, 1.0);
            const double floor_deg = phys_twin_tol(&tw, fmax(fabs(a.theta_stop[k]), fabs(b.theta_stop[k]))) * DEG;
            CHECK_MSG(fabs(d) < TOL_DEG, "avalanche %d: theta_stop moves by %.4f deg when u_reg halves", k, d);
            CHECK_MSG(fabs(d) > floor_deg,
                      "avalanche %d: theta_stop moves by only %.2e deg when u_reg halves, within the solver's "
                      "%.2e deg: u_reg does not reach the model",
                      k, d, floor_deg);
            if (fabs(d) > worst) worst = fabs(d);
        }
    }
    for (int k = 2; k <= NAV; k++) {
        const double d1 = b.theta_stop[k] - a.theta_stop[k], d2 = c.theta_stop[k] - b.theta_stop[k];
        printf("avalanche %d: u_reg 2.5e-5 gives %.6f deg; successive differences %+.2e, %+.2e deg, observed order "
               "%.2f\n",
               k, c.theta_stop[k] * DEG, d1 * DEG, d2 * DEG, log(fabs(d1 / d2)) / log(2.0));
    }
    printf("period (release 2 to 3): %.4f s vs %.4f s; CVODE steps %ld vs %ld (%ld at 2.5e-5)\n",
           a.t_rel[3] - a.t_rel[2], b.t_rel[3] - b.t_rel[2], a.steps, b.steps, c.steps);
    printf("largest |theta_stop difference| over avalanches 2 and 3: %.2e deg (bound %.2g deg)\n", worst, TOL_DEG);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_regularisation");
}
