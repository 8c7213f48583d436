/* SPDX-License-Identifier: BSD-2-Clause */
/* The avalanche regime against an independent solution: tools/bench/explicit/explicit_ref
 * solves the same semi-discrete model (docs/model.md section 2, same grid) by a method of another
 * kind, fixed-step explicit with exact per-face Coulomb stick-slip and the unregularised D(U),
 * sharing no code with the FMU but the parameter table. Facts 1 to 5 are identities that a
 * wrong coefficient keeps (a 25 percent error in eq. 82's U(D) moved theta_stop by 0.63 deg
 * with every one of them green); this pins the avalanche itself.
 *
 * Scene: the defaults (N = 200, W = 0.11 m, Omega = 0.02 rad/s), the first avalanche from
 * the flat pile, sampled every 0.01 s to t = 6 s (released at 4.36 s, at rest from 4.9 s).
 * Checks:
 *  1. theta_stop of that avalanche, FMU under CVODE (solver = cvode) against explicit_ref at
 *     CFL 1/128. explicit_ref's time error is first order, roughly: its theta_stop is 22.3523,
 *     22.3437, 22.3393, 22.3382, 22.3371 deg at CFL 1/2 to 1/32, and 22.336739, 22.336571,
 *     22.336542 at 1/64, 1/128, 1/256, so at 1/128 it is within about 3e-5 deg of its limit.
 *     The FMU gives 22.334405 deg at the default u_reg = 1e-4 and tends to 22.3363 as u_reg
 *     goes to 3e-6 (rtol 1e-8): its regularisation error is 2.0e-3 deg. The two limits agree
 *     to about 1e-4 deg. So the difference is the regularisation's, -2.2e-3 deg (measured
 *     -2.17e-3), and it must lie within 3e-4 deg of that: three times the limits' agreement.
 *     (Centred on 0 with 3e-3 either side, an upward error of 5e-3 deg passed: a 7 percent
 *     change of the advection coefficient 11/4 did.)
 *  2. the load torque at rest after the stop (t = 6 s), docs/model.md's
 *     T = rho_b g W [(2/3) R^3 - integral(h^2)/2] sin(theta), against explicit_ref's own
 *     evaluation of it on its own surface: relative 7e-5, ten times the measured 7.3e-6.
 *     The stop's angle difference (cot(theta) dtheta = 9e-5) is not all carried to 6 s:
 *     CVODE's regularised stop cuts the slow tail, in which theta still falls while the drum
 *     lifts it. The h^2 term is only 8e-6 of T here (the surface left is millimetres), below
 *     what this can see: the check pins the angle the torque is taken at and its scale;
 *  3. at t = 0 the pile is flat (h = 0): T = rho_b g W (2/3) R^3 sin(theta_0) to 1e-12
 *     relative (round-off of one product);
 *  4. the depth output during the avalanche against the depth that carries explicit_ref's
 *     flux at the centre (eq. 82, D = (35 |Q| / (4 K))^(2/7)), wherever that flux exceeds a
 *     thousandth of its peak (44 samples): under CVODE within 2e-2 relative (measured 2.2e-3,
 *     in the tail at 4.80 s, where U nears u_reg and the regularisation tells); under the
 *     projection stepper at order 1 (item 5) within 4e-6 (measured 4.4e-7, at 4.37 s, just
 *     after the release), and its flux within 1e-5 of explicit_ref's (measured 1.0e-6);
 *  5. the projection stepper at order 1, explicit_ref's scheme written anew, at the same CFL:
 *     theta_stop within 1e-5 deg (measured 2.8e-6) and the torque within 1e-7 (1.2e-9).
 * Usage: test_phys_explicit RotatingDrum.so explicit_ref */
#include "phys.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define T_END 6.0
#define H 0.01
/* CVODE's theta_stop minus the exact-friction limit [deg]: its regularisation error at the
 * default u_reg (check 1) */
#define REG_OFFSET -2.2e-3
enum { NS = 601 }; /* samples k H, k = 0 .. 600 */

/* explicit_ref's series and one FMU run's, on the sampling grid */
static double ex_theta[NS], ex_flux[NS], fmu_depth[NS], fmu_flux[NS], fmu_theta[NS];
static int ex_n;
static double K_sqrt_g; /* delta I0 sqrt(g) / (d dmu): eq. 82's K = K_sqrt_g sqrt(cos theta) */

/* The FMU's depth at the centre during the first avalanche against the depth that carries
 * explicit_ref's flux there, D = (35 |Q| / (4 K))^(2/7) with K at explicit_ref's angle (eq. 82:
 * U = (4/35) K D^(5/2), Q = U D). Sampled where explicit_ref's flux exceeds a thousandth of
 * its peak (the slower tail, where a relative error means little, left out). Returns the worst
 * relative difference; fills the number of samples and the worst relative flux difference. */
static double depth_vs_explicit(int *n, double *worst_t, double *worst_q)
{
    double qmax = 0.0, worst = 0.0;
    *worst_q = 0.0;
    for (int k = 0; k < ex_n; k++) qmax = fmax(qmax, fabs(ex_flux[k]));
    *n = 0;
    *worst_t = NAN;
    for (int k = 0; k < ex_n; k++) {
        if (!(fabs(ex_flux[k]) > 1e-3 * qmax)) continue;
        const double K = K_sqrt_g * sqrt(cos(ex_theta[k]));
        const double D = pow(35.0 * fabs(ex_flux[k]) / (4.0 * K), 2.0 / 7.0);
        const double r = fabs(fmu_depth[k] - D) / D, rq = fabs(fmu_flux[k] - ex_flux[k]) / fabs(ex_flux[k]);
        (*n)++;
        if (!(r <= worst)) worst = r, *worst_t = k * H;
        if (!(rq <= *worst_q)) *worst_q = rq;
    }
    return worst;
}

/* Runs explicit_ref on the scene; fills its first theta_stop [rad] and its torque at T_END. */
static int run_explicit(const char *exe, double *theta_stop1, double *torque_end)
{
    char series[] = "/tmp/drum_explicit_XXXXXX";
    const int fd = mkstemp(series);
    if (fd < 0) return 1;
    char cmd[1024];
    close(fd); /* the name is what explicit_ref needs; it writes the file itself */
    snprintf(cmd, sizeof cmd, "'%s' T=%g h=%g N=200 cfl=0.0078125 series=%s", exe, T_END, H, series);
    FILE *p = popen(cmd, "r");
    char line[8192] = "";
    const int got = p && fgets(line, sizeof line, p) != NULL;
    const int rc = p ? pclose(p) : -1;
    const char *k = got ? strstr(line, " theta_stop1=") : NULL;
    int bad = !(got && rc == 0 && k);
    if (!bad) *theta_stop1 = strtod(k + 13, NULL) / DEG;
    /* The series holds "t theta flux torque" on the sampling grid; the last line is T_END. */
    FILE *f = fopen(series, "r");
    double t = -1.0, th, q, tq = NAN;
    ex_n = 0;
    while (f && fscanf(f, "%lf %lf %lf %lf", &t, &th, &q, &tq) == 4) {
        const long k = lround(t / H);
        if (k >= 0 && k < NS && fabs(t - k * H) < 1e-9) ex_theta[k] = th, ex_flux[k] = q, ex_n = (int)k + 1;
    }
    if (f) fclose(f);
    remove(series);
    char events[sizeof series + 8];
    snprintf(events, sizeof events, "%s.events", series);
    remove(events);
    if (!(fabs(t - T_END) < 1e-9 && isfinite(tq))) bad = 1;
    *torque_end = tq;
    if (bad) printf("explicit_ref failed or printed no theta_stop1 / series (exit %d): %s\n", rc, line);
    return bad;
}

/* The FMU on the scene with the given integrator; fills the first theta_stop [rad] and the
 * torque at T_END. The first call also checks the flat pile's torque at t = 0. */
static int run_fmu(fmu_api *api, const char *name, double solver, double order, double cfl, double *stop1,
                   double *torque_end)
{
    phys_inst s;
    if (phys_open(&s, api, name, "Omega", 0.02, "solver", solver, "order", order, "cfl", cfl, NULL)) return 1;
    const double R = phys_param(&s, "R"), W = phys_param(&s, "W"), g = phys_param(&s, "g");
    const double rho_b = phys_param(&s, "rho_b"), theta_0 = phys_param(&s, "theta_0");
    const double dmu = tan(phys_param(&s, "theta2")) - tan(phys_param(&s, "theta1"));
    K_sqrt_g = phys_param(&s, "mu_w") / W * phys_param(&s, "I0") * sqrt(g) / (phys_param(&s, "d") * dmu);
    phys_out y;
    phys_read(&s, &y);
    const double flat = rho_b * g * W * (2.0 / 3.0) * R * R * R * sin(theta_0);
    printf("%s, t = 0: torque %.15g N m, flat pile (2/3) rho_b g W R^3 sin(theta_0) = %.15g, relative %.2e\n", name,
           y.torque, flat, (y.torque - flat) / flat);
    CHECK_MSG(fabs(y.torque - flat) <= 1e-12 * flat, "the flat pile's torque is off by %.2e relative",
              (y.torque - flat) / flat);
    *stop1 = NAN;
    for (int k = 0; k < NS; k++) fmu_depth[k] = fmu_flux[k] = fmu_theta[k] = NAN;
    while (s.t < T_END - 0.5 * H) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        const long k = lround(s.t / H);
        if (k >= 0 && k < NS) fmu_depth[k] = y.depth, fmu_flux[k] = y.flux, fmu_theta[k] = y.theta;
        if (isnan(*stop1) && y.avalanches == 1 && !y.flowing) *stop1 = y.theta_stop;
    }
    CHECK_MSG(!isnan(*stop1) && y.avalanches == 1 && !y.flowing,
              "%s: one avalanche that stops before t = %g s expected", name, T_END);
    *torque_end = y.torque;
    phys_close(&s);
    return 0;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (argc < 3) {
        fprintf(stderr, "usage: %s RotatingDrum.so explicit_ref\n", argv[0]);
        return 2;
    }
    if (phys_load(&api, argc, argv)) return 2;
    double ex_stop1 = NAN, ex_torque = NAN;
    CHECK_MSG(run_explicit(argv[2], &ex_stop1, &ex_torque) == 0, "explicit_ref did not run");
    /* CVODE (solver = cvode): the same semi-discrete model with regularised friction */
    double stop1, torque;
    if (run_fmu(&api, "explicit_cvode", 3.0, 2.0, 0.4, &stop1, &torque)) return test_done("test_phys_explicit");
    double dstop = (stop1 - ex_stop1) * DEG, dtorque = (torque - ex_torque) / ex_torque;
    printf("first avalanche: theta_stop %.6f deg (FMU, cvode), %.6f deg (explicit_ref, CFL 1/128): %+.2e deg, "
           "expected %.1e +- 3e-4\n",
           stop1 * DEG, ex_stop1 * DEG, dstop, REG_OFFSET);
    printf("t = %g s, at rest: torque %.9g N m (FMU, cvode), %.9g N m (explicit_ref): relative %+.2e, limit 7e-5\n",
           T_END, torque, ex_torque, dtorque);
    CHECK_MSG(fabs(dstop - REG_OFFSET) <= 3e-4,
              "cvode: theta_stop differs from the explicit solution by %.3g deg, not "
              "by the regularisation's %.2g deg",
              dstop, REG_OFFSET);
    CHECK_MSG(fabs(dtorque) <= 7e-5, "cvode: the torque at rest differs from the explicit solution's by %.3g", dtorque);
    int nd;
    double td, wq, wd = depth_vs_explicit(&nd, &td, &wq);
    printf(
        "cvode: depth at the centre vs eq. 82 at explicit_ref's flux, %d samples: worst relative %.3g at t = %.2f s, "
        "limit 2e-2 (flux: worst relative %.3g)\n",
        nd, wd, td, wq);
    CHECK_MSG(nd >= 30 && wd <= 2e-2,
              "cvode: the depth at the centre differs from eq. 82's at explicit_ref's flux by "
              "%.3g relative (%d samples)",
              wd, nd);
    /* The projection stepper at order 1 is explicit_ref's scheme (upwind advection, symplectic
     * Euler, the same exact friction projection), written anew: at the same CFL 1/128 the two
     * differ only by where the stop is put inside the last step (explicit_ref: at its end;
     * the FMU: where the last face's velocity path reaches zero), Omega dt ~ 2e-6 deg, and by
     * the wall-friction root's last bits. */
    if (run_fmu(&api, "explicit_proj1", 2.0, 1.0, 0.0078125, &stop1, &torque)) return test_done("test_phys_explicit");
    dstop = (stop1 - ex_stop1) * DEG;
    dtorque = (torque - ex_torque) / ex_torque;
    printf("first avalanche: theta_stop %.9f deg (FMU, projection order 1), %.9f deg (explicit_ref): %+.2e deg, "
           "limit 1e-5\n",
           stop1 * DEG, ex_stop1 * DEG, dstop);
    printf("t = %g s, at rest: torque relative %+.2e, limit 1e-7\n", T_END, dtorque);
    CHECK_MSG(fabs(dstop) <= 1e-5, "projection order 1: theta_stop differs from the explicit solution by %.3g deg",
              dstop);
    CHECK_MSG(fabs(dtorque) <= 1e-7, "projection order 1: the torque at rest differs by %.3g", dtorque);
    wd = depth_vs_explicit(&nd, &td, &wq);
    printf("projection order 1: depth at the centre vs eq. 82 at explicit_ref's flux, %d samples: worst relative %.3g "
           "at t = %.2f s, limit 4e-6; flux: worst relative %.3g, limit 1e-5\n",
           nd, wd, td, wq);
    CHECK_MSG(nd >= 30 && wd <= 4e-6,
              "projection order 1: the depth at the centre differs from eq. 82's at "
              "explicit_ref's flux by %.3g relative (%d samples)",
              wd, nd);
    CHECK_MSG(wq <= 1e-5, "projection order 1: the flux at the centre differs from explicit_ref's by %.3g relative",
              wq);
    fmu_api_unload(&api);
    return test_done("test_phys_explicit");
}
