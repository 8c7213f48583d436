/* SPDX-License-Identifier: BSD-2-Clause */
/* The quasi_steady fidelity level (model = 2; docs/model.md, "The quasi_steady level") against
 * the inertial model (model = 1), through the FMI API, at the defaults (W = 0.11 m, N = 200).
 *
 * 1. Continuous flow at Omega = 0.3 rad/s, 60 s from rest, the last 10 s compared. quasi_steady
 *    settles on the low-flux least-squares TSS angle (its relaxation time there is 0.64 s, so
 *    after 50 s what is left is e^-78 of the release offset: nothing), and the inertial model on
 *    the same angle plus its discretisation error, which is first order, about 0.91 deg / N
 *    (measured +0.00456 deg at N = 200 and +0.00226 at 400, tests/physics/test_phys_lowflux.c).
 *    So |theta_qs - theta_in| <= 1.5 x 0.91 / 200 deg = 0.0068 deg (half again for the N^-2
 *    term, measured -3e-5 deg), and theta_qs is drum_tss_solve's low-flux least-squares angle
 *    to 1e-12 rad (the level's fixed point against the solver's bracketed root, both to a few
 *    ulp). The flux is Omega R^2 / 2 in both: quasi_steady to 1e-12 relative (its flux is
 *    (Omega - theta_dot) R^2 / 2 and theta_dot is 0 to rounding), the inertial model to its
 *    test's 1e-9 (physics_steady). The torque T = rho g W [(2/3) R^3 - integral(h^2)/2]
 *    sin(theta) differs through sin(theta) by cot(theta) dtheta (1.5e-4 at 0.0068 deg) and
 *    through the h^2 term, itself 1e-5 of T: within cot(theta) |dtheta| + 2e-5 relative. The
 *    depth at the centre is eq. 82's D(Q) of the same flux in both, and theta enters it as
 *    cos^(-1/7): within 1e-4 relative.
 * 2. The relaxation time: after the step Omega 0.3 -> 0.33 rad/s at t = 60 s, quasi_steady's
 *    theta - theta_ss falls exactly as exp(-t / tau) (checked: its log-slope is constant to
 *    1e-9), and the inertial model's oscillation decays with an envelope whose fitted time
 *    (through the extrema of theta - theta_end) is tau within 15 % (the constant KAPPA of
 *    src/drum_qs.c was measured 0.900 to 1.02 over widths and rates; 0.92 taken).
 * 3. At rest both turn with the drum and release at theta_start: bit-identical angles up to the
 *    release, the release in the same communication step.
 * 4. Bad input, each leaving the instance usable: Omega = 0.05 rad/s (below the avalanching
 *    limit 0.175 rad/s at this width) and Omega = 0 warn, once until Omega is back in range,
 *    naming the validity; Omega = 3 rad/s at W = 17 mm (C = 0.2 >= 2/35) is refused with
 *    fmi2Error naming C, the bound and the valid range, and Omega keeps its value, and a doStep
 *    succeeds after it; model = 3 and model = 0 are refused by fmi2SetInteger in
 *    initialization mode naming the range, model keeps 1, and model = 2 is then taken.
 * 5. O(1) per doStep: one advance per step (steps counts doSteps after the release, no flux
 *    evaluations); Omega -> -Omega mirrors theta exactly. */
#include "drum_tss.h"
#include "phys.h"

#include <math.h>
#include <string.h>

static double envelope_time(const double *e, int n, double dt)
{
    /* log of the extrema of |e| against their time, least squares, down to 1e-3 of the largest */
    double sx = 0, sy = 0, sxx = 0, sxy = 0, big = 0;
    int c = 0;
    for (int i = 0; i < n; i++) big = fmax(big, fabs(e[i]));
    for (int i = 1; i < n - 1; i++) {
        const double a = fabs(e[i - 1]), b = fabs(e[i]), d = fabs(e[i + 1]);
        if (b > a && b >= d && b > 1e-3 * big && i * dt > 0.05) {
            const double t = i * dt, l = log(b);
            sx += t, sy += l, sxx += t * t, sxy += t * l, c++;
        }
    }
    return c >= 3 ? -(c * sxx - sx * sx) / (c * sxy - sx * sy) : NAN;
}

enum { NREL = 3000 };

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.3, H = 0.01;
    phys_inst in, qs;
    if (phys_open(&in, &api, "inertial", "Omega", OMEGA, NULL) ||
        phys_open(&qs, &api, "quasi", "Omega", OMEGA, "model", 2.0, NULL))
        return test_done("test_phys_quasi_steady");
    const double R = phys_param(&qs, "R");
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    const drum_param_info *info = drum_param_table();
    for (int i = 0; i < DRUM_P_COUNT; i++) p[i] = phys_param(&qs, info[i].name);
    drum_tss tss;
    char msg[512];
    CHECK(drum_tss_solve(&tss, p, OMEGA, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg) == DRUM_OK);

    /* 3. and 1. */
    phys_out a, b;
    int rest_same = 1, released_same = 1;
    long qs_steps0 = -1, nsteps_flow = 0;
    double dth = 0, dq_in = 0, dq_qs = 0, dT = 0, dD = 0, qs_tss = 0;
    while (qs.t < 60.0 - 0.5 * H) {
        if (phys_step(&in, H) || phys_step(&qs, H)) break;
        phys_read(&in, &a);
        phys_read(&qs, &b);
        if (!a.flowing && !b.flowing && a.theta != b.theta) rest_same = 0;
        if (a.flowing != b.flowing && a.avalanches == 0) released_same = 0;
        if (b.flowing) {
            if (qs_steps0 < 0)
                qs_steps0 = b.steps;
            else
                nsteps_flow++;
        }
        if (qs.t > 50.0 - 0.5 * H) {
            const double q = OMEGA * R * R / 2;
            dth = fmax(dth, fabs(b.theta - a.theta));
            dq_in = fmax(dq_in, fabs(a.flux / q - 1));
            dq_qs = fmax(dq_qs, fabs(b.flux / q - 1));
            dT = fmax(dT, fabs(b.torque / a.torque - 1) - fabs(b.theta - a.theta) / tan(a.theta));
            dD = fmax(dD, fabs(b.depth / a.depth - 1));
            qs_tss = fmax(qs_tss, fabs(b.theta - tss.theta));
        }
    }
    printf("1. Omega = %.2f rad/s, last 10 s: theta inertial %.6f, quasi_steady %.6f deg (low-flux TSS %.6f): "
           "apart %.2e deg (limit 6.8e-3); quasi_steady - TSS %.1e rad\n",
           OMEGA, a.theta * DEG, b.theta * DEG, tss.theta * DEG, dth * DEG, qs_tss);
    printf("   flux - Omega R^2/2: inertial %.1e, quasi_steady %.1e relative; torque apart beyond cot dtheta %.1e; "
           "depth apart %.1e\n",
           dq_in, dq_qs, dT, dD);
    CHECK_MSG(a.flowing && b.flowing && a.avalanches == 1 && b.avalanches == 1, "both must flow continuously");
    CHECK_MSG(dth * DEG <= 1.5 * 0.91 / 200, "the levels disagree by %.3e deg", dth * DEG);
    CHECK_MSG(qs_tss <= 1e-12, "quasi_steady is %.3e rad off the TSS angle", qs_tss);
    CHECK_MSG(dq_qs <= 1e-12 && dq_in <= 1e-9, "flux off Omega R^2/2: %.3e, %.3e", dq_qs, dq_in);
    CHECK_MSG(dT <= 2e-5, "torques disagree beyond the angle's share by %.3e", dT);
    CHECK_MSG(dD <= 1e-4, "depths disagree by %.3e", dD);
    printf("3. at rest the angles are bit-identical: %s; released in the same step: %s\n", rest_same ? "yes" : "no",
           released_same ? "yes" : "no");
    CHECK(rest_same && released_same);
    /* 5. */
    printf("5. quasi_steady: %ld advances for %ld doSteps while flowing, %ld flux evaluations\n", b.steps - qs_steps0,
           nsteps_flow, b.rhs_evals);
    CHECK(b.steps - qs_steps0 == nsteps_flow && b.rhs_evals == 0);

    /* 2. */
    static double e_in[NREL], e_qs[NREL];
    phys_set_omega(&in, 1.1 * OMEGA);
    phys_set_omega(&qs, 1.1 * OMEGA);
    for (int i = 0; i < NREL; i++) {
        if (phys_step(&in, H) || phys_step(&qs, H)) break;
        phys_read(&in, &a);
        phys_read(&qs, &b);
        e_in[i] = a.theta;
        e_qs[i] = b.theta;
    }
    drum_tss t2;
    CHECK(drum_tss_solve(&t2, p, 1.1 * OMEGA, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg) == DRUM_OK);
    const double a_end = e_in[NREL - 1];
    for (int i = 0; i < NREL; i++) e_in[i] -= a_end;
    const double d0 = e_qs[0] - t2.theta;
    const double tau_qs = -H / log((e_qs[1] - t2.theta) / d0);
    double worst_slope = 0.0;
    for (int i = 2; i < 200; i++) {
        const double slope = -log((e_qs[i] - t2.theta) / d0) / (i * H);
        worst_slope = fmax(worst_slope, fabs(slope * tau_qs - 1.0));
    }
    const double tau_in = envelope_time(e_in, NREL, H);
    printf("2. Omega 0.3 -> 0.33 rad/s: quasi_steady tau %.4f s (log-slope constant to %.1e), inertial envelope "
           "%.4f s: ratio %.3f\n",
           tau_qs, worst_slope, tau_in, tau_in / tau_qs);
    CHECK_MSG(worst_slope <= 1e-9, "quasi_steady does not relax exponentially: %.3e", worst_slope);
    CHECK_MSG(fabs(tau_in / tau_qs - 1.0) <= 0.15, "relaxation times %.4f and %.4f s", tau_in, tau_qs);

    /* 4. */
    const fmi2ValueReference vr_om = test_vr("Omega"), vr_model = test_vr("model");
    double om = 0.05;
    test_log_clear(&qs.log);
    const fmi2Status w1 = api.SetReal(qs.c, &vr_om, 1, &om);
    const fmi2Status w2 = api.SetReal(qs.c, &vr_om, 1, &om);
    printf("4. Omega = 0.05: %d then %d; log: %s\n", (int)w1, (int)w2, qs.log.last);
    CHECK(w1 == fmi2Warning && w2 == fmi2OK && strstr(qs.log.all, "outside this level's validity") &&
          strstr(qs.log.all, "avalanches"));
    om = 0.0;
    test_log_clear(&qs.log);
    const fmi2Status w3 = api.SetReal(qs.c, &vr_om, 1, &om);
    printf("   Omega = 0: %d; log: %s\n", (int)w3, qs.log.last);
    /* a warning is given once until Omega is back in range: 0.05 -> 0 stays outside */
    CHECK(w3 == fmi2OK);
    om = 0.3;
    CHECK(api.SetReal(qs.c, &vr_om, 1, &om) == fmi2OK);
    om = 0.0;
    test_log_clear(&qs.log);
    CHECK(api.SetReal(qs.c, &vr_om, 1, &om) == fmi2Warning && strstr(qs.log.all, "Omega = 0 is outside"));
    CHECK(!phys_step(&qs, H));
    phys_read(&qs, &b);
    CHECK_MSG(b.theta_dot == 0.0 && b.flux == 0.0, "at Omega = 0 a flowing pile keeps its angle: theta_dot %g",
              b.theta_dot);

    phys_inst nar;
    if (phys_open(&nar, &api, "narrow", "Omega", 0.05, "model", 2.0, "W", 0.017, NULL))
        return test_done("test_phys_quasi_steady");
    om = 3.0;
    test_log_clear(&nar.log);
    const fmi2Status e1 = api.SetReal(nar.c, &vr_om, 1, &om);
    printf("   W = 17 mm, Omega = 3: %d; log: %s\n", (int)e1, nar.log.all);
    CHECK(e1 == fmi2Error && strstr(nar.log.all, "C = ") && strstr(nar.log.all, "2/35") &&
          strstr(nar.log.all, "valid range"));
    CHECK(test_get(&api, nar.c, "Omega") == 0.05);
    test_log_clear(&nar.log); /* the errors were the ones asked for */
    CHECK(!phys_step(&nar, 1.0));
    phys_read(&nar, &b);
    CHECK(isfinite(b.theta));
    /* model out of range, in initialization mode, where it may be set */
    test_log rl;
    test_log_init(&rl, "range");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&rl);
    fmi2Component rc = test_init_mode(&api, "range", &cb);
    fmi2Integer bad[2] = {3, 0}, two = 2;
    for (int k = 0; k < 2 && rc; k++) {
        test_log_clear(&rl);
        const fmi2Status e2 = api.SetInteger(rc, &vr_model, 1, &bad[k]);
        printf("   model = %d: %d; log: %s\n", bad[k], (int)e2, rl.last);
        CHECK(e2 == fmi2Error && strstr(rl.all, "model = ") && strstr(rl.all, "[1, 2]"));
        CHECK(test_get(&api, rc, "model") == 1.0);
    }
    if (rc) {
        CHECK(api.SetInteger(rc, &vr_model, 1, &two) == fmi2OK);
        /* the default Omega, 0.02 rad/s, lies below the avalanching limit: a warning */
        CHECK(api.ExitInitializationMode(rc) == fmi2Warning && strstr(rl.all, "outside this level's validity"));
        CHECK(api.DoStep(rc, 0.0, 1.0, fmi2True) == fmi2OK);
        CHECK(test_get(&api, rc, "model") == 2.0);
        api.FreeInstance(rc);
    }
    CHECK(!phys_step(&nar, 1.0));
    phys_read(&nar, &b);
    CHECK(isfinite(b.theta));
    phys_close(&nar);

    /* 5. mirror */
    phys_inst pos, neg;
    if (phys_open(&pos, &api, "pos", "Omega", 0.3, "model", 2.0, NULL) ||
        phys_open(&neg, &api, "neg", "Omega", -0.3, "model", 2.0, "theta_0", -phys_param(&qs, "theta_0"), NULL))
        return test_done("test_phys_quasi_steady");
    int mirror = 1;
    for (int i = 0; i < 2000; i++) {
        if (phys_step(&pos, H) || phys_step(&neg, H)) break;
        phys_read(&pos, &a);
        phys_read(&neg, &b);
        if (b.theta != -a.theta || b.torque != -a.torque || b.flux != -a.flux) mirror = 0;
    }
    printf("   Omega -> -Omega mirrors theta, torque and flux exactly: %s\n", mirror ? "yes" : "no");
    CHECK(mirror);
    phys_close(&pos);
    phys_close(&neg);
    phys_close(&in);
    phys_close(&qs);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_quasi_steady");
}
