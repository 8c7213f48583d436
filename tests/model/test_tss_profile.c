/* SPDX-License-Identifier: BSD-2-Clause */
/* The profiles of a steady TSS solution (docs/model.md, "The steady TSS model"; the report's
 * eqs. 50, 53, 56, 62, 64, 71) at the defaults, Omega = 0.3 rad/s and 0.03 rad/s, both angle
 * definitions and both closures. Integrals are taken by tanh-sinh (tests/model/tss_quad_kit.h),
 * not by the model's Gauss panels.
 * Checks:
 *  1. the flux of eq. 56 at the solved slope is the steady flux Omega (R^2 - x^2) / 2 (eq. 62) on
 *     201 points: within 1e-13 relative (q^-1 is good to 8 ulp of s, which moves q by at most
 *     7/2 times as much: 6e-15, and the constants of eq. 56 take a few roundings more);
 *  2. the surface: h is odd; for the mean slope definition h(R) = h(-R) = 0 (eq. 41); for the
 *     least-squares one integral(x h dx) = 0 to 1e-12 of R^2 max|h|; for both integral(h) = 0
 *     (eq. 64) to the same; a central difference of h (step 1e-4 R, truncation (1e-4 R)^2 h'''/6,
 *     below 1e-9 away from the walls) equals tan(theta) - mu1 - dmu s (eq. 70) to 1e-7;
 *  3. Y = h - D and D(0) = dmu s0 / delta exactly (to rounding);
 *  4. the velocity profile at x = 0, +-R/2, +-0.9 R: u = 0 at and below Y, NaN above h,
 *     increasing from Y to h, and its integral over the layer is the flux Q(x) (eq. 54) to 1e-12
 *     relative;
 *  5. the moments: drum_tss_moments' integral(h^2) and integral(x h) against tanh-sinh of the
 *     same profiles within 1e-10 relative, and the torque formula of docs/model.md section 2. */
#include "drum_tss.h"
#include "tss_quad_kit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"

typedef struct {
    const drum_tss *t;
    double x, Y, D;
    int what;
} pctx;

static double f_prof(double x, void *vp)
{
    const pctx *c = vp;
    const double h = drum_tss_h(c->t, x);
    switch (c->what) {
    case 0: return h;
    case 1: return x * h;
    default: return h * h;
    }
}

static double f_u(double z, void *vp)
{
    const pctx *c = vp;
    return drum_tss_u(c->t, c->x, z);
}

static const char *ANG[2] = {"mean slope", "least squares"};
static const char *CLO[2] = {"full", "low-flux"};

int main(void)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    const double R = p[DRUM_P_R], mu1 = tan(p[DRUM_P_theta1]), dmu = tan(p[DRUM_P_theta2]) - mu1;
    const double delta = p[DRUM_P_mu_w] / p[DRUM_P_W];
    const double omegas[2] = {0.3, 0.03};
    for (int oi = 0; oi < 2; oi++)
        for (int a = 0; a < 2; a++)
            for (int cl = 0; cl < 2; cl++) {
                const double omega = omegas[oi];
                drum_tss t;
                char msg[600];
                if (drum_tss_solve(&t, p, omega, a, cl, msg, sizeof msg) != DRUM_OK) {
                    FAIL("Omega = %g: %s", omega, msg);
                    continue;
                }
                printf("Omega = %.2f rad/s, %s, %s: theta = %.9f deg, C = %.4g, s0 = %.5f, D(0) = %.3f mm\n", omega,
                       ANG[a], CLO[cl], t.theta * 180.0 / M_PI, t.C, t.s0, drum_tss_D(&t, 0.0) * 1e3);
                /* 1. */
                double w1 = 0.0, hmax = 0.0, w2 = 0.0;
                for (int i = -100; i <= 100; i++) {
                    const double x = R * i / 100.0;
                    const double Qs = 0.5 * omega * (R * R - x * x);
                    if (Qs > 0.0) w1 = fmax(w1, fabs(drum_tss_flux(&t, x) / Qs - 1.0));
                    hmax = fmax(hmax, fabs(drum_tss_h(&t, x)));
                    if (drum_tss_h(&t, x) != -drum_tss_h(&t, -x)) FAIL("h is not odd at x = %g", x);
                    /* 3. */
                    if (drum_tss_Y(&t, x) != drum_tss_h(&t, x) - drum_tss_D(&t, x)) FAIL("Y != h - D at x = %g", x);
                    /* 2. slope */
                    if (abs(i) < 95) {
                        const double dx = 1e-4 * R;
                        const double fd = (drum_tss_h(&t, x + dx) - drum_tss_h(&t, x - dx)) / (2.0 * dx);
                        const double want = tan(t.theta) - mu1 - dmu * drum_tss_s(&t, x);
                        w2 = fmax(w2, fabs(fd - want));
                    }
                }
                printf("  1. flux against Omega (R^2 - x^2)/2: worst %.2e relative; 2. slope against eq. 70: %.2e\n",
                       w1, w2);
                if (!(w1 <= 1e-13)) FAIL("flux off the steady flux by %.3e", w1);
                if (!(w2 <= 1e-7)) FAIL("dh/dx off eq. 70 by %.3e", w2);
                pctx c = {&t, 0, 0, 0, 0};
                const double mass = kit_tanh_sinh(f_prof, &c, -R, R);
                c.what = 1;
                const double xh = kit_tanh_sinh(f_prof, &c, -R, R);
                c.what = 2;
                const double h2 = kit_tanh_sinh(f_prof, &c, -R, R);
                const double scale = R * R * hmax;
                printf(
                    "  2. max|h| = %.4f mm, integral(h) = %.2e, integral(x h) = %.3e of R^2 max|h|, h(R) = %.3e mm\n",
                    hmax * 1e3, mass / scale, xh / scale, drum_tss_h(&t, R) * 1e3);
                if (!(fabs(mass) <= 1e-12 * scale)) FAIL("integral(h) = %.3e", mass);
                if (a == DRUM_TSS_LEAST_SQUARES && !(fabs(xh) <= 1e-12 * scale))
                    FAIL("least squares: integral(x h) = %.3e of R^2 max|h|", xh / scale);
                if (a == DRUM_TSS_MEAN_SLOPE && !(fabs(drum_tss_h(&t, R)) <= 1e-14 * R))
                    FAIL("mean slope: h(R) = %.3e m", drum_tss_h(&t, R));
                /* 3. */
                if (!(fabs(drum_tss_D(&t, 0.0) - dmu * t.s0 / delta) <= 4e-16 * drum_tss_D(&t, 0.0)))
                    FAIL("D(0) = %.17g, dmu s0 / delta = %.17g", drum_tss_D(&t, 0.0), dmu * t.s0 / delta);
                /* 4. */
                double w4 = 0.0;
                static const double xs[5] = {-0.9, -0.5, 0.0, 0.5, 0.9};
                for (int i = 0; i < 5; i++) {
                    const double x = R * xs[i];
                    c.x = x;
                    const double h = drum_tss_h(&t, x), Y = drum_tss_Y(&t, x);
                    if (!(drum_tss_u(&t, x, Y) == 0.0 && drum_tss_u(&t, x, Y - 1e-3) == 0.0 &&
                          isnan(drum_tss_u(&t, x, h + 1e-3 * (h - Y)))))
                        FAIL("u at x = %g: %g at Y, %g below, %g above h", x, drum_tss_u(&t, x, Y),
                             drum_tss_u(&t, x, Y - 1e-3), drum_tss_u(&t, x, h + 1e-3));
                    double prev = 0.0;
                    for (int k = 1; k <= 50; k++) {
                        const double u = drum_tss_u(&t, x, k < 50 ? Y + (h - Y) * k / 50.0 : h);
                        if (!(u > prev)) FAIL("u not increasing at x = %g, z = Y + %d/50 D", x, k);
                        prev = u;
                    }
                    const double Qu = kit_tanh_sinh(f_u, &c, Y, h);
                    w4 = fmax(w4, fabs(Qu / drum_tss_flux(&t, x) - 1.0));
                }
                printf("  4. integral of u over the layer against Q(x): worst %.2e relative\n", w4);
                if (!(w4 <= 1e-12)) FAIL("the velocity profile carries %.3e more than Q", w4);
                /* 5. */
                double m_xh, m_h2;
                drum_tss_moments(&t, &m_xh, &m_h2);
                printf("  5. integral(h^2): %.12e (tanh-sinh %.12e); integral(x h): %.6e (tanh-sinh %.6e)\n", m_h2, h2,
                       m_xh, xh);
                if (!(fabs(m_h2 / h2 - 1.0) <= 1e-10)) FAIL("integral(h^2) off by %.3e", m_h2 / h2 - 1.0);
                if (!(fabs(m_xh - xh) <= 1e-10 * R * R * hmax)) FAIL("integral(x h) off by %.3e", m_xh - xh);
                const double T = drum_tss_torque(&t, p[DRUM_P_W], p[DRUM_P_rho_b]);
                const double Tw =
                    p[DRUM_P_rho_b] * p[DRUM_P_g] * p[DRUM_P_W] *
                    ((2.0 / 3.0) * R * R * R * sin(t.theta) - cos(t.theta) * xh - 0.5 * sin(t.theta) * h2);
                if (!(fabs(T / Tw - 1.0) <= 1e-12)) FAIL("torque %.17g, from the moments %.17g", T, Tw);
            }
    return test_done("test_tss_profile");
}
