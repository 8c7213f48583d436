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
 *  1. theta_stop of that avalanche: FMU and explicit_ref at CFL 1/128 within 3e-3 deg.
 *     explicit_ref's time error is first order, roughly: its theta_stop is 22.3523, 22.3437,
 *     22.3393, 22.3382, 22.3371 deg at CFL 1/2 to 1/32, and 22.336739, 22.336571, 22.336542
 *     at 1/64, 1/128, 1/256 (measured in the fourth session), so at 1/128 it is within about
 *     3e-5 deg of its limit. The FMU gives 22.334405 deg at the default u_reg = 1e-4 and
 *     tends to 22.3363 as u_reg goes to 3e-6 (rtol 1e-8): its regularisation error is
 *     2.0e-3 deg, below the issue's 0.01 deg. The two limits agree to 1e-4 deg. So the
 *     difference here is the FMU's regularisation error, measured 2.2e-3 deg; 3e-3 deg
 *     allows for it and is 200 times smaller than what a 25 percent error in eq. 82's U(D)
 *     did (0.62 deg);
 *  2. the load torque at rest after the stop (t = 6 s), docs/model.md's
 *     T = rho_b g W [(2/3) R^3 - integral(h^2)/2] sin(theta), against explicit_ref's own
 *     evaluation of it on its own surface: relative 5e-4. The two piles differ by the
 *     theta_stop difference above, which moves T by at most cot(theta) dtheta = 9e-5
 *     (measured 7e-6). The h^2 term is only 8e-6 of T here (the surface left is
 *     millimetres), below what this can see: the check pins the angle the torque is taken
 *     at and its scale, not that term;
 *  3. at t = 0 the pile is flat (h = 0): T = rho_b g W (2/3) R^3 sin(theta_0) to 1e-12
 *     relative (round-off of one product).
 * Usage: test_phys_explicit RotatingDrum.so explicit_ref */
#include "phys.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define T_END 6.0
#define H 0.01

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
    while (f && fscanf(f, "%lf %lf %lf %lf", &t, &th, &q, &tq) == 4) {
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
    phys_out y;
    phys_read(&s, &y);
    const double flat = rho_b * g * W * (2.0 / 3.0) * R * R * R * sin(theta_0);
    printf("%s, t = 0: torque %.15g N m, flat pile (2/3) rho_b g W R^3 sin(theta_0) = %.15g, relative %.2e\n", name,
           y.torque, flat, (y.torque - flat) / flat);
    CHECK_MSG(fabs(y.torque - flat) <= 1e-12 * flat, "the flat pile's torque is off by %.2e relative",
              (y.torque - flat) / flat);
    *stop1 = NAN;
    while (s.t < T_END - 0.5 * H) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        if (isnan(*stop1) && y.avalanches == 1 && !y.flowing) *stop1 = y.theta_stop;
    }
    CHECK_MSG(!isnan(*stop1) && y.avalanches == 1 && !y.flowing, "%s: one avalanche that stops before t = %g s expected",
              name, T_END);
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
    printf("first avalanche: theta_stop %.6f deg (FMU, cvode), %.6f deg (explicit_ref, CFL 1/128): %+.2e deg, limit 3e-3\n",
           stop1 * DEG, ex_stop1 * DEG, dstop);
    printf("t = %g s, at rest: torque %.9g N m (FMU, cvode), %.9g N m (explicit_ref): relative %+.2e, limit 5e-4\n",
           T_END, torque, ex_torque, dtorque);
    CHECK_MSG(fabs(dstop) <= 3e-3, "cvode: theta_stop differs from the explicit solution by %.3g deg", dstop);
    CHECK_MSG(fabs(dtorque) <= 5e-4, "cvode: the torque at rest differs from the explicit solution's by %.3g", dtorque);
    /* The projection stepper at order 1 is explicit_ref's scheme (upwind advection, symplectic
     * Euler, the same exact friction projection), written anew: at the same CFL 1/128 the two
     * differ only by where the stop is put inside the last step (explicit_ref: at its end;
     * the FMU: where the last face's velocity path reaches zero), Omega dt ~ 2e-6 deg, and by
     * the wall-friction root's last bits. */
    if (run_fmu(&api, "explicit_proj1", 2.0, 1.0, 0.0078125, &stop1, &torque)) return test_done("test_phys_explicit");
    dstop = (stop1 - ex_stop1) * DEG;
    dtorque = (torque - ex_torque) / ex_torque;
    printf("first avalanche: theta_stop %.9f deg (FMU, projection order 1), %.9f deg (explicit_ref): %+.2e deg, "
           "limit 1e-5\n", stop1 * DEG, ex_stop1 * DEG, dstop);
    printf("t = %g s, at rest: torque relative %+.2e, limit 1e-7\n", T_END, dtorque);
    CHECK_MSG(fabs(dstop) <= 1e-5, "projection order 1: theta_stop differs from the explicit solution by %.3g deg",
              dstop);
    CHECK_MSG(fabs(dtorque) <= 1e-7, "projection order 1: the torque at rest differs by %.3g", dtorque);
    fmu_api_unload(&api);
    return test_done("test_phys_explicit");
}
