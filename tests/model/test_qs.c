/* SPDX-License-Identifier: BSD-2-Clause */
/* The quasi_steady level (src/drum_qs.c; docs/model.md, "The quasi_steady level") through the
 * model's API:
 *  1. its steady angle is drum_tss_solve's low-flux least-squares angle, for five widths and
 *     Omega from 1e-4 to 0.5 rad/s: within 1e-13 rad (a fixed point iterated to 2 ulp against
 *     a bracketed root to 4 ulp, with C formed in different orders);
 *  2. after the release theta - theta_ss decays exactly as exp(-t / tau): one advance of 1 s
 *     and 100 advances of 0.01 s agree to 1e-13 of the offset (each advance rounds the offset's
 *     factor exp(-r dt) once, 100 of them ~1e-14) plus 4 ulp of theta;
 *  3. a state saved while flowing loads into a fresh quasi_steady instance, which continues
 *     bit-identically; it is refused by an inertial instance (the parameter model differs);
 *  4. the relaxation time's two limits (src/drum_qs.c): in the overdamped narrow drum at low
 *     flux tau tends to the kinematic d(theta_ss)/d(Omega) from below (the slow root is
 *     w0^2/gamma (1 + w0^2/gamma^2 + ...)): within 12 % at W = 17 mm, Omega = 0.01 rad/s; and in the wide drum at high
 *     flux to the envelope 0.92 x 7 Q / (g cos(theta) delta D^2) exactly (underdamped);
 *  5. every output is finite, at rest and flowing, and the bed's moment of inertia is the flat
 *     half cylinder's rho_b W pi R^4 / 4 (the steady surface is odd about the chord) to 4 ulp,
 *     and near the inertial model's in steady flow at 0.3 rad/s: that surface has an even part,
 *     from the advection term (11/4) U U_x, which the low-flux closure leaves out; measured
 *     1.6e-3 relative, the bound twice that;
 *  6. with start = steady it starts at its own steady angle and stays there to 4 ulp (the
 *     relaxation multiplies a zero offset), flowing, with no release counted. */
#include "drum_internal.h"
#include "drum_tss.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static drum *make(double W, double omega, int level)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_W] = W;
    p[DRUM_P_model] = level;
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (m) drum_set_omega(m, omega);
    return m;
}

int main(void)
{
    /* 1. */
    const double widths[5] = {0.017, 0.031, 0.056, 0.110, 0.205};
    double w1 = 0.0;
    for (int wi = 0; wi < 5; wi++)
        for (int k = 0; k <= 8; k++) {
            const double omega = 1e-4 * pow(5000.0, k / 8.0);
            drum *m = make(widths[wi], omega, DRUM_MODEL_QUASI_STEADY);
            if (!m) {
                FAIL("no instance at W = %g", widths[wi]);
                continue;
            }
            double th, tau;
            drum_qs_steady(m, omega, &th, &tau);
            drum_tss t;
            char msg[512];
            if (drum_tss_solve(&t, m->p, omega, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg) !=
                DRUM_OK) {
                drum_free(m);
                continue; /* past the closure's bound: the level refuses such Omega too */
            }
            w1 = fmax(w1, fabs(th - t.theta));
            drum_free(m);
        }
    printf("1. steady angle against drum_tss_solve (low flux, least squares): worst %.2e rad\n", w1);
    if (!(w1 <= 1e-13)) FAIL("the level's steady angle is %.3e rad off the TSS solver", w1);

    /* 2. */
    drum *a = make(0.11, 0.3, DRUM_MODEL_QUASI_STEADY), *b = make(0.11, 0.3, DRUM_MODEL_QUASI_STEADY);
    drum_advance(a, 1.0);
    drum_advance(b, 1.0); /* released at 0.29 s, both flowing */
    double th_ss, tau;
    drum_qs_steady(a, 0.3, &th_ss, &tau);
    const double off0 = a->theta - th_ss;
    drum_advance(a, 2.0);
    for (int k = 1; k <= 100; k++) drum_advance(b, 1.0 + 0.01 * k);
    const double diff = fabs(a->theta - b->theta), bound = 1e-13 * fabs(off0) + 4.0 * DBL_EPSILON * fabs(th_ss);
    const double want = th_ss + off0 * exp(-1.0 / tau);
    printf(
        "2. tau = %.6f s, offset %.3e rad; 1 s in one advance against 100: %.2e rad (bound %.2e); against exp: %.2e rad\n",
        tau, off0, diff, bound, fabs(a->theta - want));
    if (!(diff <= bound)) FAIL("the communication grid changes theta by %.3e rad", diff);
    if (!(fabs(a->theta - want) <= bound)) FAIL("theta is not th_ss + offset exp(-t/tau)");

    /* 3. */
    const size_t n = drum_state_size(a);
    unsigned char *buf = malloc(n);
    if (!buf || drum_state_save(a, buf, n) != DRUM_OK) FAIL("state save");
    drum *c = make(0.11, 0.0, DRUM_MODEL_QUASI_STEADY), *inert = make(0.11, 0.3, DRUM_MODEL_INERTIAL);
    if (!c || !inert || drum_state_load(c, buf, n) != DRUM_OK) FAIL("a quasi_steady state does not load");
    if (inert && drum_state_load(inert, buf, n) != DRUM_ERROR) FAIL("an inertial instance took a quasi_steady state");
    if (c) {
        drum_advance(a, 20.0);
        drum_advance(c, 20.0);
        double ya[DRUM_Y_COUNT], yc[DRUM_Y_COUNT];
        drum_outputs(a, ya);
        drum_outputs(c, yc);
        printf("3. restored state continues: theta %.17g against %.17g\n", yc[DRUM_Y_theta], ya[DRUM_Y_theta]);
        if (memcmp(ya, yc, sizeof ya) != 0) FAIL("the restored instance's outputs differ");
    }
    free(buf);
    drum_free(a);
    drum_free(b);
    drum_free(c);
    drum_free(inert);

    /* 4. */
    drum *nar = make(0.017, 0.01, DRUM_MODEL_QUASI_STEADY), *wide = make(0.205, 1.0, DRUM_MODEL_QUASI_STEADY);
    if (nar && wide) {
        double t1, t2, tk, tl;
        drum_qs_steady(nar, 0.01, &t1, &tau);
        drum_qs_steady(nar, 0.01 * 1.0001, &t2, &tl);
        drum_qs_steady(nar, 0.01 * 0.9999, &tk, &tl);
        const double kin = (t2 - tk) / (0.0002 * 0.01);
        printf("4. W = 17 mm, Omega = 0.01 rad/s: tau %.4f s, kinematic d(theta_ss)/d(Omega) %.4f s\n", tau, kin);
        if (!(tau <= kin && tau >= 0.88 * kin))
            FAIL("overdamped tau %.4f s is not near the kinematic %.4f s", tau, kin);
        double th;
        drum_qs_steady(wide, 1.0, &th, &tau);
        drum_tss t;
        char msg[512];
        drum_tss_solve(&t, wide->p, 1.0, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg);
        const double D = drum_tss_D(&t, 0.0), Q = 0.5 * wide->c.R * wide->c.R;
        const double env = 0.92 * 7.0 * Q / (wide->c.g * cos(th) * wide->c.delta * D * D);
        printf("   W = 205 mm, Omega = 1 rad/s: tau %.6f s, envelope 0.92 tau_w %.6f s\n", tau, env);
        if (!(fabs(tau / env - 1.0) <= 1e-12)) FAIL("underdamped tau %.6f s is not the envelope %.6f s", tau, env);
    } else {
        FAIL("no instances for check 4");
    }
    drum_free(nar);
    drum_free(wide);
    /* 5. */
    drum *q5 = make(0.110, 0.3, DRUM_MODEL_QUASI_STEADY), *i5 = make(0.110, 0.3, DRUM_MODEL_INERTIAL);
    if (q5 && i5) {
        const double flat = q5->p[DRUM_P_rho_b] * q5->p[DRUM_P_W] * 0.25 * M_PI * pow(q5->c.R, 4.0);
        for (int k = 0; k < 2; k++) {
            double y[DRUM_Y_COUNT];
            drum_advance(q5, k == 0 ? 0.5 : 60.0);
            drum_outputs(q5, y);
            for (int i = 0; i < DRUM_Y_COUNT; i++)
                if (!isfinite(y[i]))
                    FAIL("quasi_steady output %s = %g at t = %g s", drum_output_name((drum_output_id)i), y[i],
                         drum_time(q5));
            if (!(fabs(y[DRUM_Y_inertia] - flat) <= 4.0 * DBL_EPSILON * flat))
                FAIL("quasi_steady inertia %.17g, the flat bed's %.17g", y[DRUM_Y_inertia], flat);
        }
        drum_advance(i5, 60.0);
        double yi[DRUM_Y_COUNT];
        drum_outputs(i5, yi);
        printf("5. inertia: quasi_steady %.9g, inertial in steady flow %.9g kg m2\n", flat, yi[DRUM_Y_inertia]);
        if (!(fabs(yi[DRUM_Y_inertia] / flat - 1.0) <= 3.2e-3))
            FAIL("the inertial model's steady inertia %.9g is not near %.9g", yi[DRUM_Y_inertia], flat);
    } else {
        FAIL("no instances for check 5");
    }
    drum_free(q5);
    drum_free(i5);
    /* 6. */
    {
        double p[DRUM_P_COUNT];
        drum_params_default(p);
        p[DRUM_P_model] = DRUM_MODEL_QUASI_STEADY;
        p[DRUM_P_start] = DRUM_START_STEADY;
        drum *s6 = drum_create(p, 0.0, NULL, NULL);
        if (s6 && drum_set_omega(s6, 0.3) == DRUM_OK) {
            double th, tau, worst = 0.0, y[DRUM_Y_COUNT];
            drum_qs_steady(s6, 0.3, &th, &tau);
            for (int k = 0; k <= 20; k++) {
                drum_advance(s6, 0.1 * k);
                drum_outputs(s6, y);
                worst = fmax(worst, fabs(y[DRUM_Y_theta] - th));
                if (y[DRUM_Y_flowing] != 1.0 || y[DRUM_Y_avalanches] != 0.0)
                    FAIL("start = steady: flowing %g, avalanches %g at t = %g s", y[DRUM_Y_flowing],
                         y[DRUM_Y_avalanches], 0.1 * k);
            }
            printf("6. start = steady at 0.3 rad/s: theta_ss %.12f deg, worst offset %.3g rad over 2 s\n",
                   th * 180.0 / M_PI, worst);
            if (!(worst <= 4.0 * DBL_EPSILON * th)) FAIL("start = steady left theta_ss by %.3g rad", worst);
        } else {
            FAIL("no quasi_steady instance with start = steady");
        }
        drum_free(s6);
    }
    return test_done("test_qs");
}
