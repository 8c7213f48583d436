/* SPDX-License-Identifier: BSD-2-Clause */
/* Omega in, as a motor controller drives it: the drum rate changes a little at every
 * communication step. docs/model.md's facts hold whatever the input; what this checks is how the
 * FMU treats the input's jumps (src/drum.c, drum_set_omega). With solver = cvode:
 *  1. small changes (here +-0.5 percent, alternating, at every 1 ms step) do not restart
 *     CVODE: the run takes at most 1.3 times the steps of the same run at constant Omega.
 *     A restart at every step took 2.2 times (measured before the 5 percent rule), since
 *     each restart begins again at order 1 with a 1e-6 s step; without restarts BDF's error
 *     control absorbs the jumps, which move dg/dt by dOmega x only, at a few rejected steps.
 *     1.3 leaves room for those (measured: see the printout);
 *  2. the small changes are still integrated to the tolerance: theta_stop of the last
 *     avalanche agrees with the same scene at rtol 1e-9 to 10 rtol (|theta| + 3 / N) rad, the
 *     bound test_phys_comm_step.c derives for two runs of one scene (2.3e-4 deg here). A
 *     restart at every step missed it: 6e-4 deg;
 *  3. large jumps (0 <-> 0.1 rad/s every 0.5 s, 60 s) still restart, and are integrated to
 *     the same bound against rtol 1e-9 (measured: 1.7e-5 deg; without the restart 4.3e-4 deg,
 *     twice the bound; over 30 s it was 2.3e-4, too close to it to tell).
 * With solver = projection: a change inside a projection step ends that step at the change
 * (src/drum_proj.c, drum_proj_settle), so the small changes cost at most one step each
 * beyond the run at constant Omega, and nothing else: the stepper has no history to
 * restart. */
#include "phys.h"

#include <math.h>

#define T_SMALL 30.0 /* s: three avalanches at 0.02 rad/s */
#define T_LARGE 60.0 /* s: long enough that skipping the restarts shows (below) */

/* Runs one scene and returns theta_stop [rad] of its last avalanche and its CVODE steps; the
 * tolerance of a comparison with it at rtol 1e-6 (phys_twin_tol) goes to *tol when tol is not NULL. */
static int run(fmu_api *api, const char *name, double solver, double rtol, double h, int small, double *theta_stop,
               long *steps, long *aval, double *tol, long *changes)
{
    phys_inst s;
    const double w0 = small ? 0.02 : 0.1;
    if (phys_open(&s, api, name, "Omega", w0, "rtol", rtol, "solver", solver, NULL)) return 1;
    phys_out y;
    long k = 0;
    const double t_end = small ? T_SMALL : T_LARGE;
    while (s.t < t_end - 0.5 * h) {
        double w;
        if (small == 1)
            w = 0.02 * (1.0 + 0.005 * ((k % 2) ? -1.0 : 1.0));
        else if (small == 2)
            w = 0.02;
        else
            w = fmod(s.t + 0.25 * h, 1.0) < 0.5 ? 0.1 : 0.0;
        phys_set_omega(&s, w);
        if (phys_step(&s, h)) break;
        k++;
    }
    if (changes) *changes = k;
    phys_read(&s, &y);
    *theta_stop = y.theta_stop;
    *steps = y.steps;
    *aval = y.avalanches;
    if (tol) {
        phys_twin tw;
        phys_twin_init(&tw, 1e-6, (int)phys_param(&s, "N"), 1.0);
        *tol = phys_twin_tol(&tw, y.theta_stop);
    }
    const int failed = s.failed;
    phys_close(&s);
    return failed;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    double ts_c, ts_s, ts_r, tl_s, tl_r, tol_s, tol_l;
    long st_c, st_s, st_r, st_ls, st_lr, a_c, a_s, a_r, a_ls, a_lr;
    double tp_c, tp_s;
    long sp_c, sp_s, ap_c, ap_s, changes;
    if (run(&api, "constant", 3, 1e-6, 1e-3, 2, &ts_c, &st_c, &a_c, NULL, NULL) ||
        run(&api, "small", 3, 1e-6, 1e-3, 1, &ts_s, &st_s, &a_s, NULL, NULL) ||
        run(&api, "small_ref", 3, 1e-9, 1e-3, 1, &ts_r, &st_r, &a_r, &tol_s, NULL) ||
        run(&api, "large", 3, 1e-6, 1e-2, 0, &tl_s, &st_ls, &a_ls, NULL, NULL) ||
        run(&api, "large_ref", 3, 1e-9, 1e-2, 0, &tl_r, &st_lr, &a_lr, &tol_l, NULL) ||
        run(&api, "proj_constant", 2, 1e-6, 1e-3, 2, &tp_c, &sp_c, &ap_c, NULL, NULL) ||
        run(&api, "proj_small", 2, 1e-6, 1e-3, 1, &tp_s, &sp_s, &ap_s, NULL, &changes)) {
        CHECK_MSG(0, "a run failed");
        return test_done("test_phys_controller");
    }
    printf("constant Omega: %ld steps, %ld avalanches; +-0.5 %% every 1 ms: %ld steps (%.3f times), %ld avalanches\n",
           st_c, a_c, st_s, (double)st_s / st_c, a_s);
    CHECK_MSG(a_c >= 2 && a_s == a_c && a_r == a_s, "avalanches %ld, %ld, %ld: the scene did not test a stop", a_c, a_s,
              a_r);
    CHECK_MSG(st_s <= 1.3 * st_c, "small input changes cost %ld steps against %ld at constant Omega (limit 1.3 times)",
              st_s, st_c);
    printf("small changes: theta_stop %.9f deg at rtol 1e-6, %.9f deg at 1e-9 (difference %.2e deg, bound %.2e)\n",
           ts_s * DEG, ts_r * DEG, (ts_s - ts_r) * DEG, tol_s * DEG);
    CHECK_MSG(fabs(ts_s - ts_r) <= tol_s, "small changes integrated to %.3g rad only (bound %.3g)", fabs(ts_s - ts_r),
              tol_s);
    printf("0 <-> 0.1 rad/s every 0.5 s: %ld avalanches, theta_stop %.9f deg at rtol 1e-6, %.9f at 1e-9 (difference "
           "%.2e deg, bound %.2e)\n",
           a_ls, tl_s * DEG, tl_r * DEG, (tl_s - tl_r) * DEG, tol_l * DEG);
    CHECK_MSG(a_ls >= 2 && a_ls == a_lr, "large jumps: %ld and %ld avalanches", a_ls, a_lr);
    CHECK_MSG(fabs(tl_s - tl_r) <= tol_l, "large jumps integrated to %.3g rad only (bound %.3g)", fabs(tl_s - tl_r),
              tol_l);
    printf(
        "projection: constant Omega %ld steps, +-0.5 %% every 1 ms %ld steps (%ld changes), %ld and %ld avalanches\n",
        sp_c, sp_s, changes, ap_c, ap_s);
    CHECK_MSG(ap_c >= 2 && ap_s == ap_c, "projection: avalanches %ld and %ld", ap_c, ap_s);
    CHECK_MSG(sp_s <= sp_c + changes, "projection: small input changes cost %ld steps, more than %ld + one per change",
              sp_s, sp_c);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_controller");
}
