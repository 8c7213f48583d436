/* SPDX-License-Identifier: BSD-2-Clause */
/* The steady TSS angle (docs/model.md, "The steady TSS model"; the report's eqs. 41, 63 to 70):
 * the means of s(x) that define it, the root in theta (C depends on cos theta), the low-flux
 * limit and the existence bound.
 *
 * References computed here, not with src/drum_tss.c's quadrature:
 *   - low-flux closure (eq. 66): s = (35 C / 2)^(2/7) (1 - xi^2)^(2/7), whose means are beta
 *     functions: <s> = (35C/2)^(2/7) B(1/2, 9/7) / 2 (eq. 41's plain mean) and
 *     <s>_w = (35C/2)^(2/7) (3/4) B(1/2, 16/7) (weight (3/4)(1 - xi^2));
 *   - full closure: the mean by parts in s-space, where no inverse of q is needed:
 *     integral_0^1 s dxi = integral_0^s0 xi(s) ds and (3/2) integral_0^1 (1 - xi^2) s dxi =
 *     (3/2) integral_0^s0 (xi - xi^3/3) ds, with xi(s) = sqrt(1 - q(s)/C), s0 = q^-1(C),
 *     integrated by tanh-sinh (tests/model/tss_quad_kit.h).
 * Checks:
 *  1. low-flux means against the beta functions for C from 1e-14 to 0.99 (2/35): within 1e-14
 *     relative (the quadrature is exact to rounding for this analytic-in-v integrand; the beta
 *     functions by tgamma carry a few ulp);
 *  2. full-closure means against the s-space reference for C from 1e-12 to 2/15, including
 *     2/15 (1 - 1e-12), where the graded panels matter: within 1e-12 relative (the s-space
 *     integrand loses digits near s0, where 1 - q/C cancels: measured 1e-14 apart);
 *  3. the low-flux limit as C -> 0 (eq. 66): the full mean over the low-flux one is
 *     1 + k s_lf(0) + O(s_lf(0)^2), with k from q = (2/35) s^(7/2) (1 + (4/9) s + ...)
 *     (c_2 / c_1 = 2 / (9/2)), i.e. s = s_lf (1 - (8/63) s_lf + ...), so
 *     k = -(8/63) B(1/2, 11/7) / B(1/2, 9/7) (plain mean) and -(8/63) B(1/2, 18/7) / B(1/2, 16/7)
 *     (least squares). The remainder (ratio - 1) / s0 - k must fall like s0: checked by its
 *     ratio between C = 1e-6 and 1e-9, whose s0 differ by 1000^(2/7) = 7.2, within 15 %;
 *     and the angles: theta_full - theta_lowflux -> 0 like (theta_lf - theta1) s0;
 *  4. the solved angle satisfies tan(theta) = mu1 + dmu <s>(C(theta)) with the independent means
 *     of checks 1 and 2, to 1e-13 (the root is taken to 4 ulp of theta), for both definitions and
 *     both closures, five widths, Q from 1e-6 to 1e-2 m2/s where a solution exists; and
 *     Omega -> -Omega gives -theta exactly;
 *  5. the existence bound (eq. 59): an Omega at which C(theta1) >= 2/15 is refused with a
 *     message naming C and the bound; one just below it, at which C reaches the bound between
 *     theta1 and the balance, is refused naming the angle; bad parameters and a NaN Omega are
 *     refused; Omega = 0 gives theta1. */
#include "drum_tss.h"
#include "tss_quad_kit.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testkit.h"

static double beta(double a, double b) { return exp(lgamma(a) + lgamma(b) - lgamma(a + b)); }

static double lowflux_mean(double C, drum_tss_angle angle)
{
    const double s0 = pow(17.5 * C, 2.0 / 7.0);
    return angle == DRUM_TSS_MEAN_SLOPE ? s0 * 0.5 * beta(0.5, 9.0 / 7.0) : s0 * 0.75 * beta(0.5, 16.0 / 7.0);
}

typedef struct {
    double C;
    drum_tss_angle angle;
} sctx;

static double s_space(double s, void *vp)
{
    const sctx *c = vp;
    const double r = 1.0 - drum_tss_q(s) / c->C;
    const double xi = sqrt(fmax(r, 0.0));
    return c->angle == DRUM_TSS_MEAN_SLOPE ? xi : 1.5 * (xi - xi * xi * xi / 3.0);
}

static double full_mean(double C, drum_tss_angle angle)
{
    sctx c = {C, angle};
    return kit_tanh_sinh(s_space, &c, 0.0, drum_tss_q_inverse(C));
}

static double ref_mean(double C, drum_tss_angle angle, drum_tss_closure cl)
{
    return cl == DRUM_TSS_LOW_FLUX ? lowflux_mean(C, angle) : full_mean(C, angle);
}

static const char *ANG[2] = {"mean slope", "least squares"};
static const char *CLO[2] = {"full", "low-flux"};

int main(void)
{
    /* 1. */
    double w1 = 0.0;
    for (int a = 0; a < 2; a++)
        for (int i = 0; i <= 60; i++) {
            const double C = 1e-14 * pow(0.99 * (2.0 / 35.0) / 1e-14, i / 60.0);
            const double e = fabs(drum_tss_mean_s(C, a, DRUM_TSS_LOW_FLUX) / lowflux_mean(C, a) - 1.0);
            if (e > w1) w1 = e;
            if (!(e <= 1e-14)) FAIL("low-flux %s mean at C = %.6g off the beta function by %.3e", ANG[a], C, e);
        }
    printf("1. low-flux means against B(1/2, 9/7) / 2 and (3/4) B(1/2, 16/7): worst %.2e relative\n", w1);

    /* 2. */
    double w2 = 0.0;
    const double Cs[] = {1e-12,
                         1e-9,
                         1e-6,
                         1e-3,
                         0.01,
                         0.05,
                         0.1,
                         0.13,
                         (2.0 / 15.0) * (1.0 - 1e-4),
                         (2.0 / 15.0) * (1.0 - 1e-8),
                         (2.0 / 15.0) * (1.0 - 1e-12),
                         2.0 / 15.0};
    for (int a = 0; a < 2; a++)
        for (size_t i = 0; i < sizeof Cs / sizeof *Cs; i++) {
            const double m = drum_tss_mean_s(Cs[i], a, DRUM_TSS_FULL), r = full_mean(Cs[i], a);
            const double e = fabs(m / r - 1.0);
            if (e > w2) w2 = e;
            if (!(e <= 1e-12))
                FAIL("full %s mean at C = %.17g: %.17g, the s-space reference %.17g (%.2e)", ANG[a], Cs[i], m, r, e);
        }
    printf("2. full-closure means against the s-space reference, C in [1e-12, 2/15]: worst %.2e relative\n", w2);
    if (!isnan(drum_tss_mean_s(nextafter(2.0 / 15.0, 1.0), DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL)))
        FAIL("a mean past the bound 2/15 is not NaN");

    /* 3. */
    for (int a = 0; a < 2; a++) {
        const double k = a == DRUM_TSS_MEAN_SLOPE ? -(8.0 / 63.0) * beta(0.5, 11.0 / 7.0) / beta(0.5, 9.0 / 7.0)
                                                  : -(8.0 / 63.0) * beta(0.5, 18.0 / 7.0) / beta(0.5, 16.0 / 7.0);
        double rem[2];
        const double CC[2] = {1e-6, 1e-9};
        for (int i = 0; i < 2; i++) {
            const double s0 = pow(17.5 * CC[i], 2.0 / 7.0);
            const double ratio =
                drum_tss_mean_s(CC[i], a, DRUM_TSS_FULL) / drum_tss_mean_s(CC[i], a, DRUM_TSS_LOW_FLUX);
            rem[i] = (ratio - 1.0) / s0 - k;
            printf("3. %s, C = %g: s_lf(0) = %.4g, (full / low-flux - 1) / s0 = %.9f, k = %.9f, remainder %.3e "
                   "(%.3f s0)\n",
                   ANG[a], CC[i], s0, (ratio - 1.0) / s0, k, rem[i], rem[i] / s0);
        }
        const double want = pow(1000.0, 2.0 / 7.0), got = rem[0] / rem[1];
        printf("   remainder ratio C = 1e-6 / 1e-9: %.4f (first order in s0: %.4f)\n", got, want);
        if (!(fabs(got / want - 1.0) <= 0.15))
            FAIL("%s: the full mean does not tend to the low-flux one at first order in s0 (remainder ratio %.4f, "
                 "want %.4f)",
                 ANG[a], got, want);
    }
    {
        double p[DRUM_P_COUNT];
        drum_params_default(p);
        double prev = INFINITY;
        for (int i = 0; i < 4; i++) {
            const double omega = 0.3 * pow(1e-3, i);
            drum_tss f, l;
            char msg[600];
            if (drum_tss_solve(&f, p, omega, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg) ||
                drum_tss_solve(&l, p, omega, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg)) {
                FAIL("no solution at Omega = %g: %s", omega, msg);
                continue;
            }
            const double rel = (f.theta - l.theta) / ((l.theta - p[DRUM_P_theta1]) * l.s0);
            printf("   Omega = %.0e rad/s: theta_full - theta_lowflux = %+.3e deg, over (theta_lf - theta1) s0: %.4f\n",
                   omega, (f.theta - l.theta) * 180.0 / M_PI, rel);
            if (!(f.theta < l.theta && fabs(f.theta - l.theta) < prev))
                FAIL("Omega = %g: theta_full - theta_lowflux = %.3e does not shrink towards 0", omega,
                     f.theta - l.theta);
            prev = fabs(f.theta - l.theta);
        }
    }

    /* 4. */
    double w4 = 0.0;
    int solved = 0;
    const double widths[5] = {0.017, 0.031, 0.056, 0.110, 0.205};
    for (int wi = 0; wi < 5; wi++)
        for (int qi = 0; qi <= 8; qi++)
            for (int a = 0; a < 2; a++)
                for (int cl = 0; cl < 2; cl++) {
                    double p[DRUM_P_COUNT];
                    drum_params_default(p);
                    p[DRUM_P_W] = widths[wi];
                    const double Q = 1e-6 * pow(1e4, qi / 8.0), omega = 2.0 * Q / (p[DRUM_P_R] * p[DRUM_P_R]);
                    drum_tss t, m;
                    char msg[600];
                    if (drum_tss_solve(&t, p, omega, a, cl, msg, sizeof msg) != DRUM_OK) {
                        if (!strstr(msg, "bound"))
                            FAIL("W = %g, Q = %g: refused but not for the bound: %s", widths[wi], Q, msg);
                        continue;
                    }
                    solved++;
                    const double C = drum_tss_C(p, omega, t.theta);
                    const double mu1 = tan(p[DRUM_P_theta1]), dmu = tan(p[DRUM_P_theta2]) - mu1;
                    const double res = tan(t.theta) - mu1 - dmu * ref_mean(C, a, cl);
                    if (fabs(res) > w4) w4 = fabs(res);
                    if (!(fabs(res) <= 1e-13))
                        FAIL("W = %g, Q = %g, %s, %s: tan(theta) - mu1 - dmu <s> = %.3e", widths[wi], Q, ANG[a],
                             CLO[cl], res);
                    if (drum_tss_solve(&m, p, -omega, a, cl, msg, sizeof msg) != DRUM_OK || m.theta != -t.theta)
                        FAIL("W = %g, Q = %g: -Omega gives theta %.17g, not -%.17g", widths[wi], Q, m.theta, t.theta);
                }
    printf("4. %d solutions (5 widths, Q in [1e-6, 1e-2] m2/s, 2 definitions, 2 closures): worst residual of "
           "the balance with the independent means %.2e\n",
           solved, w4);
    if (solved < 100) FAIL("only %d of 180 cases solved", solved);

    /* 5. */
    {
        double p[DRUM_P_COUNT];
        drum_params_default(p);
        const double per_omega = drum_tss_C(p, 1.0, p[DRUM_P_theta1]);
        drum_tss t;
        char msg[600];
        const double om_a = 1.01 * (2.0 / 15.0) / per_omega;
        const drum_status sa = drum_tss_solve(&t, p, om_a, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg);
        printf("5. Omega = %g rad/s: %s\n", om_a, msg);
        if (!(sa == DRUM_ERROR && strstr(msg, "C = 0.1346") && strstr(msg, "2/15")))
            FAIL("C(theta1) = 1.01 (2/15) not refused naming C and the bound");
        const double om_b = (1.0 - 1e-4) * (2.0 / 15.0) / per_omega;
        const drum_status sb = drum_tss_solve(&t, p, om_b, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg);
        printf("   Omega = %g rad/s: %s\n", om_b, msg);
        if (!(sb == DRUM_ERROR && strstr(msg, "reaches the bound 2/15")))
            FAIL("C reaching 2/15 before the balance is not refused so");
        const double om_c = 0.9 * (2.0 / 35.0) / per_omega;
        const drum_status sc =
            drum_tss_solve(&t, p, 1.2 * om_c / 0.9, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg);
        printf("   low-flux closure past 2/35: %s\n", msg);
        if (!(sc == DRUM_ERROR && strstr(msg, "2/35"))) FAIL("the low-flux closure's bound is not named");
        if (drum_tss_solve(&t, p, NAN, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg) != DRUM_ERROR ||
            !strstr(msg, "not finite"))
            FAIL("a NaN Omega is not refused: %s", msg);
        double bad[DRUM_P_COUNT];
        memcpy(bad, p, sizeof bad);
        bad[DRUM_P_W] = -0.1;
        if (drum_tss_solve(&t, bad, 0.1, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg) != DRUM_ERROR ||
            !strstr(msg, "W"))
            FAIL("W = -0.1 is not refused: %s", msg);
        printf("   W = -0.1: %s\n", msg);
        if (drum_tss_solve(&t, p, 0.0, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_FULL, msg, sizeof msg) != DRUM_OK ||
            t.theta != p[DRUM_P_theta1])
            FAIL("Omega = 0 does not give theta1");
    }

    return test_done("test_tss_angle");
}
