/* SPDX-License-Identifier: BSD-2-Clause */
/* The steady "thin, shallow, slippy" model (docs/model.md, "The steady TSS model"; the report's
 * sections 4.1 and 4.2, eqs. 56 to 72): the flux law q(s), its inverse, the slope s(x) that
 * carries the steady flux Omega (R^2 - x^2) / 2 (eq. 62), the angle as a root in theta, and the
 * surface, yield surface, depth and velocity profile of the solution. */
#include "drum_tss.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#define NG 20 /* Gauss-Legendre nodes per panel */

/* ---- q(s), eq. 57 ----------------------------------------------------------------------- */

/* 2 q(s) = integral_0^s (s - z)^(3/2) z / (1 - z) dz (eq. 55 in s = delta (h - Y) / dmu);
 * expanding z / (1 - z) = sum_n z^n gives 2 q = s^(5/2) sum_{n >= 1} c_n s^n with
 * c_n = B(n + 1, 5/2) = n! Gamma(5/2) / Gamma(n + 7/2): c_1 = 4/35 (eq. 58),
 * c_{n+1} = c_n (n + 1) / (n + 7/2). Every term is positive, so the sum has no cancellation;
 * the terms fall like s^n n^(-5/2), about 110 of them at the switch s = 0.75. Measured against
 * eq. 57 in quad precision: at most 2.4e-15 relative on [0, 0.75). */
double drum_tss_q_series(double s)
{
    if (!(s >= 0.0 && s <= 1.0)) return NAN;
    double c = 4.0 / 35.0, pw = s, sum = 0.0;
    for (int n = 1; n < 2000; n++) {
        const double term = c * pw;
        sum += term;
        if (term <= 1e-17 * sum) break;
        c *= (n + 1.0) / (n + 3.5);
        pw *= s;
    }
    return 0.5 * sum * s * s * sqrt(s);
}

/* eq. 57 as written. Its terms are of order sqrt(s) while q ~ (2/35) s^(7/2): the relative
 * rounding error grows like 1/s^3, which is why small s go to the series. Measured against
 * quad precision: 3e-9 at s = 0.01, 1.4e-14 at 0.5, 2.2e-15 from 0.75 on. */
double drum_tss_q_closed(double s)
{
    if (!(s >= 0.0 && s <= 1.0)) return NAN;
    const double a = 1.0 - s, rs = sqrt(s);
    const double at = s < 1.0 ? sqrt(a) * atan(sqrt(s / a)) : 0.0;
    return a * (at - rs + s * rs / 3.0) + (2.0 / 15.0) * s * s * rs;
}

double drum_tss_q(double s) { return s < DRUM_TSS_Q_SWITCH ? drum_tss_q_series(s) : drum_tss_q_closed(s); }

/* q'(s) = (3/4) integral_0^s sqrt(s - t) t / (1 - t) dt (differentiating 2 q under the
 * integral) = (3/4) [2 sqrt(s) - (2/3) s^(3/2) - 2 sqrt(1 - s) atan(sqrt(s / (1 - s)))];
 * the series is eq. 57's term by term. q'(0) = 0, q'(1) = 1. */
double drum_tss_dq(double s)
{
    if (!(s >= 0.0 && s <= 1.0)) return NAN;
    if (s < DRUM_TSS_Q_SWITCH) {
        double c = 4.0 / 35.0, pw = s, sum = 0.0;
        for (int n = 1; n < 2000; n++) {
            const double term = c * (n + 2.5) * pw;
            sum += term;
            if (term <= 1e-17 * sum) break;
            c *= (n + 1.0) / (n + 3.5);
            pw *= s;
        }
        return 0.5 * sum * s * sqrt(s);
    }
    const double a = 1.0 - s, rs = sqrt(s);
    const double at = s < 1.0 ? sqrt(a) * atan(sqrt(s / a)) : 0.0;
    return 0.75 * (2.0 * rs - (2.0 / 3.0) * s * rs - 2.0 * at);
}

double drum_tss_q_inverse(double c)
{
    if (!(c >= 0.0 && c <= DRUM_TSS_Q_MAX)) return NAN;
    if (c == 0.0) return 0.0;
    /* q(s) >= (2/35) s^(7/2) (all series terms are positive), so the low-flux root lies above
     * the root; from there Newton's method on the convex, increasing q falls monotonically. */
    double lo = 0.0, hi = fmin(1.0, pow(17.5 * c, 2.0 / 7.0));
    double s = hi;
    for (int k = 0; k < 200; k++) {
        const double f = drum_tss_q(s) - c;
        if (f == 0.0) return s;
        if (f > 0.0)
            hi = s;
        else
            lo = s;
        double next = s - f / drum_tss_dq(s);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi); /* rounding near the root */
        if (fabs(next - s) <= 2.0 * DBL_EPSILON * s || hi - lo <= 2.0 * DBL_EPSILON * hi) return next;
        s = next;
    }
    return s;
}

/* ---- quadrature over xi = x / R ----------------------------------------------------------- */

/* Gauss-Legendre nodes and weights on [-1, 1]: Newton on the Legendre polynomial's roots. */
static void gauss_legendre(double *x, double *w, int n)
{
    for (int i = 0; i < n; i++) {
        double z = cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
        for (int it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = z;
            for (int k = 2; k <= n; k++) {
                const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (z * p1 - p0) / (z * z - 1.0);
            const double dz = p1 / dp;
            z -= dz;
            if (fabs(dz) < 1e-15) break; /* quadratic: the step after |dz| = 1e-8 is at rounding */
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
}

typedef struct {
    const drum_tss *t;
    double gx[NG], gw[NG];
    int panels; /* graded panels on [0, 1/2] */
} quad;

/* s at a given c = C (1 - xi^2) */
static double s_of_c(const drum_tss *t, double c)
{
    if (t->closure == DRUM_TSS_LOW_FLUX) return pow(17.5 * c, 2.0 / 7.0); /* eq. 66 */
    return drum_tss_q_inverse(fmin(c, DRUM_TSS_Q_MAX));
}

static void quad_init(quad *qd, const drum_tss *t)
{
    qd->t = t;
    gauss_legendre(qd->gx, qd->gw, NG);
    /* s(xi) is analytic in xi on [0, 1), except that at C -> 2/15 the square-root branch of
     * q^-1 at s = 1 (q = 2/15 - (1 - s) + O((1 - s)^(3/2))) comes to xi = +-i sqrt(eps),
     * eps = 1 - C / (2/15): panels graded by halves towards xi = 0 down to sqrt(eps) / 4 keep
     * it several panel widths away from every panel. */
    const double eps = t->closure == DRUM_TSS_FULL ? 1.0 - t->C / DRUM_TSS_Q_MAX : 1.0;
    int k = eps > 0.0 ? (int)ceil(log2(4.0 / sqrt(eps))) : 50;
    qd->panels = k < 2 ? 2 : (k > 50 ? 50 : k);
}

typedef double (*integrand)(const quad *qd, double xi, double s, const void *ctx);

/* integral over [a, b] in [0, 1] of f(xi, s(xi)) dxi. Near xi = 1, s ~ (1 - xi)^(2/7) times a
 * series in (1 - xi)^(2/7) (the inverse of q ~ s^(7/2) (1 + O(s)) is a series in q^(2/7)), so
 * with xi = 1 - v^7 the integrand is analytic in v: [3/4, 1] is one Gauss panel in v; [0, 3/4]
 * is covered by panels in xi. */
static double integrate(const quad *qd, double a, double b, integrand f, const void *ctx)
{
    const drum_tss *t = qd->t;
    double sum = 0.0;
    for (int p = 0; p <= qd->panels; p++) { /* [0, 2^-K], then [2^-k-1, 2^-k] up to [1/2, 3/4] */
        double lo, hi;
        if (p == 0)
            lo = 0.0, hi = ldexp(1.0, -qd->panels);
        else if (p < qd->panels)
            lo = ldexp(1.0, -(qd->panels - p + 1)), hi = 2.0 * lo;
        else
            lo = 0.5, hi = 0.75;
        lo = fmax(lo, a);
        hi = fmin(hi, b);
        if (!(hi > lo)) continue;
        const double m = 0.5 * (hi + lo), r = 0.5 * (hi - lo);
        double ps = 0.0;
        for (int i = 0; i < NG; i++) {
            const double xi = m + r * qd->gx[i];
            ps += qd->gw[i] * f(qd, xi, s_of_c(t, t->C * (1.0 - xi) * (1.0 + xi)), ctx);
        }
        sum += r * ps;
    }
    if (b > 0.75) {
        const double v_lo = pow(1.0 - b, 1.0 / 7.0), v_hi = pow(1.0 - fmax(a, 0.75), 1.0 / 7.0);
        const double m = 0.5 * (v_hi + v_lo), r = 0.5 * (v_hi - v_lo);
        double ps = 0.0;
        for (int i = 0; i < NG; i++) {
            const double v = m + r * qd->gx[i], v7 = pow(v, 7.0);
            const double s = s_of_c(t, t->C * v7 * (2.0 - v7));
            ps += qd->gw[i] * f(qd, 1.0 - v7, s, ctx) * 7.0 * v7 / v;
        }
        sum += r * ps;
    }
    return sum;
}

static double f_s(const quad *qd, double xi, double s, const void *ctx)
{
    (void)qd, (void)xi, (void)ctx;
    return s;
}

static double f_ls(const quad *qd, double xi, double s, const void *ctx)
{
    (void)qd, (void)ctx;
    return 1.5 * (1.0 - xi) * (1.0 + xi) * s;
}

/* <s> over [-R, R] of the chosen definition */
static double mean_s(const quad *qd)
{
    return integrate(qd, 0.0, 1.0, qd->t->angle == DRUM_TSS_MEAN_SLOPE ? f_s : f_ls, NULL);
}

double drum_tss_mean_s(double C, drum_tss_angle angle, drum_tss_closure closure)
{
    const double bound = closure == DRUM_TSS_FULL ? DRUM_TSS_Q_MAX : 2.0 / 35.0;
    if (!(C >= 0.0 && C <= bound)) return NAN;
    drum_tss t = {0};
    t.C = C;
    t.angle = angle;
    t.closure = closure;
    quad qd;
    quad_init(&qd, &t);
    return mean_s(&qd);
}

/* ---- the angle ---------------------------------------------------------------------------- */

static void say(char *msg, size_t len, const char *fmt, ...)
{
    if (!msg || !len) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, len, fmt, ap);
    va_end(ap);
}

double drum_tss_C(const double p[DRUM_P_COUNT], double omega, double theta)
{
    const double R = p[DRUM_P_R], mu1 = tan(p[DRUM_P_theta1]), dmu = tan(p[DRUM_P_theta2]) - mu1;
    const double delta = p[DRUM_P_mu_w] / p[DRUM_P_W];
    return fabs(omega) * R * R * p[DRUM_P_d] / (4.0 * p[DRUM_P_I0] * sqrt(p[DRUM_P_g] * cos(theta))) *
           pow(delta / dmu, 2.5);
}

/* tan(theta) - mu1 - dmu <s>, with C taken at theta */
static double balance(drum_tss *t, double C0, double theta)
{
    t->C = C0 / sqrt(cos(theta));
    quad qd;
    quad_init(&qd, t);
    t->mean_s = mean_s(&qd);
    return tan(theta) - t->mu1 - t->dmu * t->mean_s;
}

drum_status drum_tss_solve(drum_tss *t, const double p[DRUM_P_COUNT], double omega, drum_tss_angle angle,
                           drum_tss_closure closure, char *msg, size_t len)
{
    say(msg, len, "%s", "");
    char why[512];
    if (drum_params_check(p, why, sizeof why) == DRUM_ERROR) {
        say(msg, len, "%s", why);
        return DRUM_ERROR;
    }
    if (!isfinite(omega)) {
        say(msg, len, "Omega = %g rad/s is not finite (valid range: any finite value)", omega);
        return DRUM_ERROR;
    }
    t->R = p[DRUM_P_R];
    t->mu1 = tan(p[DRUM_P_theta1]);
    t->dmu = tan(p[DRUM_P_theta2]) - t->mu1;
    t->delta = p[DRUM_P_mu_w] / p[DRUM_P_W]; /* eq. 39 */
    t->I0 = p[DRUM_P_I0];
    t->d = p[DRUM_P_d];
    t->g = p[DRUM_P_g];
    t->omega = omega;
    t->angle = angle;
    t->closure = closure;
    t->iterations = 0;
    const double bound = closure == DRUM_TSS_FULL ? DRUM_TSS_Q_MAX : 2.0 / 35.0;
    const char *bound_name = closure == DRUM_TSS_FULL ? "2/15 (report eq. 59)"
                                                      : "2/35 (the low-flux closure needs s(0) = (35 C / 2)^(2/7) < 1)";
    const double C0 = drum_tss_C(p, omega, 0.0);
    const double th1 = p[DRUM_P_theta1], th2 = p[DRUM_P_theta2];
    if (C0 == 0.0) { /* at rest: the static friction angle */
        t->theta = th1;
        t->C = t->s0 = t->mean_s = 0.0;
        return DRUM_OK;
    }
    /* C = C0 / sqrt(cos theta) grows with theta; the steady angle lies in [theta1, theta2)
     * (s in [0, 1)), and below the angle where C reaches the bound. */
    const double C1 = C0 / sqrt(cos(th1));
    if (!(C1 < bound)) {
        say(msg, len,
            "no steady TSS solution at Omega = %g rad/s (Q = %g m2/s): C = %.6g at theta = theta1 = %.4f deg, "
            "the least angle a flowing pile has, is not below the bound %s",
            omega, 0.5 * fabs(omega) * t->R * t->R, C1, th1 * 180.0 / M_PI, bound_name);
        return DRUM_ERROR;
    }
    double hi = th2;
    const double cc = (C0 / bound) * (C0 / bound);
    if (cc < cos(th2))
        hi = th2;
    else
        hi = acos(cc); /* C(hi) = bound */
    double lo = th1;
    double f_lo = balance(t, C0, lo), f_hi = balance(t, C0, hi);
    if (!(f_hi > 0.0)) {
        say(msg, len,
            "no steady TSS solution at Omega = %g rad/s (Q = %g m2/s): C = %.6g at theta1 = %.4f deg grows "
            "with cos(theta)^(-1/2) and reaches the bound %s at theta = %.4f deg, before tan(theta) = mu1 + dmu <s> "
            "is met",
            omega, 0.5 * fabs(omega) * t->R * t->R, C1, th1 * 180.0 / M_PI, bound_name, hi * 180.0 / M_PI);
        return DRUM_ERROR;
    }
    /* Illinois regula falsi on the bracket [lo, hi], f(lo) < 0 < f(hi) */
    int side = 0;
    double th = lo;
    for (int k = 0; k < 200; k++) {
        t->iterations = k + 1;
        th = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if (!(th > lo && th < hi)) th = 0.5 * (lo + hi);
        const double f = balance(t, C0, th);
        if (f == 0.0 || hi - lo <= 4.0 * DBL_EPSILON * hi) break;
        if (f < 0.0) {
            lo = th, f_lo = f;
            if (side == -1) f_hi *= 0.5;
            side = -1;
        } else {
            hi = th, f_hi = f;
            if (side == 1) f_lo *= 0.5;
            side = 1;
        }
        if (fabs(f) <= 1e-16 * tan(th)) break;
    }
    balance(t, C0, th);
    t->theta = omega < 0.0 ? -th : th;
    t->s0 = s_of_c(t, t->C);
    return DRUM_OK;
}

/* ---- profiles ----------------------------------------------------------------------------- */

double drum_tss_s(const drum_tss *t, double x)
{
    const double xi = x / t->R;
    if (!(fabs(xi) <= 1.0)) return NAN;
    return s_of_c(t, t->C * (1.0 - xi) * (1.0 + xi));
}

/* Sigma(xi) = integral_0^xi s, xi in [0, 1] */
static double cum_s(const quad *qd, double xi) { return integrate(qd, 0.0, xi, f_s, NULL); }

/* h / R at xi in [0, 1] for omega >= 0: h' = tan(theta) - mu1 - dmu s (eq. 70) with s even,
 * so h - (tan(theta) - mu1) x is odd; both definitions give integral(h dx) = 0 (eq. 64), and
 * the mean slope one h(-R) = h(R) (eq. 41) as well. */
static double h_scaled(const quad *qd, double xi)
{
    const drum_tss *t = qd->t;
    return (tan(fabs(t->theta)) - t->mu1) * xi - t->dmu * cum_s(qd, xi);
}

double drum_tss_h(const drum_tss *t, double x)
{
    const double xi = x / t->R;
    if (!(fabs(xi) <= 1.0)) return NAN;
    if (t->C == 0.0) return 0.0;
    quad qd;
    quad_init(&qd, t);
    const double h = t->R * h_scaled(&qd, fabs(xi));
    /* mirror (Omega < 0: theta -> -theta, x -> -x) and oddness both flip the sign */
    return ((xi < 0.0) != (t->omega < 0.0)) ? -h : h;
}

double drum_tss_D(const drum_tss *t, double x) { return t->dmu * drum_tss_s(t, x) / t->delta; }

double drum_tss_Y(const drum_tss *t, double x) { return drum_tss_h(t, x) - drum_tss_D(t, x); }

double drum_tss_flux(const drum_tss *t, double x)
{
    const double s = drum_tss_s(t, x);
    const double q = t->closure == DRUM_TSS_LOW_FLUX ? (2.0 / 35.0) * pow(s, 3.5) : drum_tss_q(s);
    /* eq. 56 */
    const double Q = 2.0 * t->I0 * sqrt(t->g * cos(t->theta)) / t->d * pow(t->dmu / t->delta, 2.5) * q;
    return t->omega < 0.0 ? -Q : Q;
}

/* r - atan(r) - r^3/3, without its cancellation at small r */
static double atan_rest(double r)
{
    if (r >= 0.5) return r - atan(r) - r * r * r / 3.0;
    const double r2 = r * r;
    double term = -r2 * r2 * r / 5.0, sum = 0.0;
    for (int k = 2; k < 200; k++) {
        sum += term;
        if (fabs(term) <= 1e-17 * fabs(sum)) break;
        term *= -r2 * (2.0 * k + 1.0) / (2.0 * k + 3.0);
    }
    return sum;
}

/* P(w) with integral_0^zeta sqrt(s - t) t / (1 - t) dt = P(sqrt(s)) - P(sqrt(s - zeta)):
 * in w = sqrt(s - t) the integrand is 2 [(1 - w^2) - a^2 / (a^2 + w^2)], a^2 = 1 - s, so
 * P(w) = 2 [w - w^3/3 - a atan(w/a)] = 2 [w^3 s / (3 a^2) + a atan_rest(w/a)]. */
static double profile_primitive(double s, double w, drum_tss_closure closure)
{
    if (closure == DRUM_TSS_LOW_FLUX) return 2.0 * (s * w * w * w / 3.0 - pow(w, 5.0) / 5.0); /* eq. 80 */
    const double a = sqrt(1.0 - s);
    if (w < 0.5 * a) return 2.0 * (w * w * w * s / (3.0 * a * a) + a * atan_rest(w / a));
    return 2.0 * (w - w * w * w / 3.0 - (a > 0.0 ? a * atan(w / a) : 0.0));
}

double drum_tss_u(const drum_tss *t, double x, double z)
{
    const double s = drum_tss_s(t, x);
    const double h = drum_tss_h(t, x), D = t->dmu * s / t->delta, Y = h - D;
    if (!(z <= h)) return NAN;
    if (z <= Y) return 0.0;
    const double zeta = fmin((z - Y) * t->delta / t->dmu, s);
    const double P = profile_primitive(s, sqrt(s), t->closure) - profile_primitive(s, sqrt(s - zeta), t->closure);
    /* eq. 53 integrated from Y: the scale K' L^(5/2) with K' = delta I0 sqrt(g cos theta) /
     * (d dmu), L = dmu / delta */
    const double u = t->I0 * sqrt(t->g * cos(t->theta)) / t->d * pow(t->dmu / t->delta, 1.5) * P;
    return t->omega < 0.0 ? -u : u;
}

static double f_h2(const quad *qd, double xi, double s, const void *ctx)
{
    (void)s, (void)ctx;
    const double H = h_scaled(qd, xi);
    return H * H;
}

void drum_tss_moments(const drum_tss *t, double *x_h, double *h2)
{
    const double R3 = t->R * t->R * t->R;
    if (t->C == 0.0) {
        *x_h = *h2 = 0.0;
        return;
    }
    quad qd;
    quad_init(&qd, t);
    /* integral(x h dx) = (1/2) integral((R^2 - x^2) h' dx) = (2/3) R^3 (a - dmu <s>_w),
     * a = tan(theta) - mu1 (by parts; the boundary term has R^2 - x^2 = 0): zero for the
     * least-squares line. */
    drum_tss ls = *t;
    ls.angle = DRUM_TSS_LEAST_SQUARES;
    qd.t = &ls;
    const double B = mean_s(&qd);
    qd.t = t;
    const double a = tan(fabs(t->theta)) - t->mu1;
    *x_h = t->angle == DRUM_TSS_LEAST_SQUARES ? 0.0 : (2.0 / 3.0) * R3 * (a - t->dmu * B);
    if (t->omega < 0.0) *x_h = -*x_h;
    *h2 = 2.0 * R3 * integrate(&qd, 0.0, 1.0, f_h2, NULL);
}

double drum_tss_torque(const drum_tss *t, double W, double rho_b)
{
    double x_h, h2;
    drum_tss_moments(t, &x_h, &h2);
    const double R3 = t->R * t->R * t->R;
    return rho_b * t->g * W * ((2.0 / 3.0) * R3 * sin(t->theta) - cos(t->theta) * x_h - 0.5 * sin(t->theta) * h2);
}
