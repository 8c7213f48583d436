/* SPDX-License-Identifier: BSD-2-Clause */
/* The TSS flux law q(s) (report eq. 57; docs/model.md, "The steady TSS model") and its inverse,
 * against references computed here in quad precision (113-bit __float128, libquadmath):
 *   - eq. 57 in quad precision. Its cancellation (terms of order sqrt(s) summing to
 *     (2/35) s^(7/2)) costs a relative 2^-113 / s^3 or so: below 1e-31 for s >= 0.25;
 *   - below 0.25, the series 2 q = s^(5/2) sum_{n >= 1} c_n s^n, c_n = n! Gamma(5/2) /
 *     Gamma(n + 7/2), summed in quad precision to 1e-30;
 *   - the two agree at s = 1e-2 and 0.25 to 1e-26 (checked), so either is a reference for a
 *     double.
 * Checks:
 *  1. drum_tss_q within 1e-14 relative of the reference on 40000 points of [1e-8, 1], log- and
 *     linearly spaced (the accuracy);
 *  2. the switch-over DRUM_TSS_Q_SWITCH from both sides: the series just below it and the closed
 *     form at and above it each within 1e-14 (both evaluations are checked on both sides, so a
 *     switch moved to where the closed form cancels, below 0.5, fails: 1.4e-14 measured there);
 *  3. q(0) = 0, q(1) = 2/15 to 1 ulp (eq. 59's bound), NaN outside [0, 1], strictly increasing;
 *  4. q'(s) against a central difference of the quad reference, step 1e-8 min(s, 1 - s) (q'' grows
 *     like (1 - s)^(-1/2) towards 1, so the truncation h^2 q''' / 6 stays near 1e-16 relative and
 *     the quad rounding 1e-34 / 1e-8 far below): within 1e-12; q'(1) = 1;
 *  5. the inverse: for 4000 c in (0, 2/15], log-spaced down to 1e-30 and linear near 2/15, the
 *     returned s against a quad-precision bisection of the reference to 1e-30: within 8 ulp of s.
 *     ds/s = (dq/q) / (s q'/q), and s q'/q rises from 7/2 at small s to 15/2 at s = 1 (q'(1) = 1,
 *     q(1) = 2/15), so q's 1e-14 allows at most 1e-14 / 3.5 = 13 ulp in s; 8 leaves room for
 *     rounding only. 0 -> 0, 2/15 -> 1, outside -> NaN. */
#include <stdio.h>
#ifdef DRUMFMU_NO_QUADMATH
int main(void)
{
    printf("test_tss_q: skipped, libquadmath is not available for the quad-precision references\n");
    return 77;
}
#else
#include "drum_tss.h"

#include <float.h>
#include <math.h>
#include <quadmath.h>

#include "testkit.h"

typedef __float128 quad;

static quad q_closed_quad(quad s)
{
    const quad a = 1 - s, rs = sqrtq(s);
    const quad at = s < 1 ? sqrtq(a) * atanq(sqrtq(s / a)) : 0;
    return a * (at - rs + s * rs / 3) + (quad)2 / 15 * s * s * rs;
}

static quad q_series_quad(quad s)
{
    quad c = (quad)4 / 35, pw = s, sum = 0;
    for (int n = 1; n < 100000; n++) {
        const quad t = c * pw;
        sum += t;
        if (t < 1e-30Q * sum) break;
        c *= (n + 1) / (n + 3.5Q);
        pw *= s;
    }
    return 0.5Q * sum * s * s * sqrtq(s);
}

static quad q_ref(quad s) { return s < 0.25Q ? q_series_quad(s) : q_closed_quad(s); }

static double rel(double got, quad ref) { return ref == 0 ? fabs(got) : fabs((double)((got - ref) / ref)); }

/* the s in [0, 1] with q_ref(s) = c, by bisection */
static quad inverse_ref(quad c)
{
    quad lo = 0, hi = 1;
    for (int k = 0; k < 200 && hi - lo > 1e-32Q * hi; k++) {
        const quad m = 0.5Q * (lo + hi);
        if (q_ref(m) < c)
            lo = m;
        else
            hi = m;
    }
    return 0.5Q * (lo + hi);
}

int main(void)
{
    const double TOL = 1e-14;
    for (int k = 0; k < 2; k++) {
        const quad s = k ? 0.25Q : 1e-2Q;
        const quad d = (q_series_quad(s) - q_closed_quad(s)) / q_closed_quad(s);
        printf("quad references at s = %g: series - closed = %.2e relative\n", (double)s, (double)d);
        if (!(fabsq(d) < 1e-26Q)) FAIL("the quad references disagree at s = %g by %.3e", (double)s, (double)d);
    }
    /* 1. all of [1e-8, 1] */
    double worst = 0.0, at = 0.0;
    for (int i = 0; i <= 20000; i++) {
        const double s1 = 1e-8 * pow(1e8, i / 20000.0), s2 = i / 20000.0;
        const double ss[2] = {s1, s2};
        for (int k = 0; k < 2; k++) {
            const double e = rel(drum_tss_q(ss[k]), q_ref(ss[k]));
            if (e > worst) worst = e, at = ss[k];
        }
    }
    printf("1. q(s) on [1e-8, 1]: worst relative error %.2e at s = %.6g (limit %.0e)\n", worst, at, TOL);
    if (!(worst <= TOL)) FAIL("q(s) off by %.3e relative at s = %.17g", worst, at);

    /* 2. the switch-over, both evaluations on both sides */
    const double sw = DRUM_TSS_Q_SWITCH;
    double w_ser = 0.0, w_clo = 0.0;
    for (int k = -64; k <= 64; k++) {
        const double s = k < 0 ? sw - (-k) * 1e-3 * sw / 64.0 : sw + k * 1e-3 * sw / 64.0;
        for (int ulp = -3; ulp <= 3; ulp++) {
            const double t = s + ulp * DBL_EPSILON * s;
            const quad r = q_ref(t);
            w_ser = fmax(w_ser, rel(drum_tss_q_series(t), r));
            w_clo = fmax(w_clo, rel(drum_tss_q_closed(t), r));
            const double e = rel(drum_tss_q(t), r);
            if (!(e <= TOL)) FAIL("q(%.17g) off by %.3e next to the switch %.2f", t, e, sw);
        }
    }
    const double below = nextafter(sw, 0.0);
    printf("2. around the switch s = %.2f (+-1e-3 relative, +-3 ulp): series %.2e, closed form %.2e; "
           "q(s-) = %.17g (series), q(s) = %.17g (closed)\n",
           sw, w_ser, w_clo, drum_tss_q(below), drum_tss_q(sw));
    if (!(w_ser <= TOL && w_clo <= TOL))
        FAIL("at the switch the series (%.3e) or the closed form (%.3e) misses 1e-14", w_ser, w_clo);
    if (!(rel(drum_tss_q_series(below), q_ref(below)) <= TOL && rel(drum_tss_q_closed(sw), q_ref(sw)) <= TOL))
        FAIL("the evaluation used on one side of the switch misses 1e-14");

    /* 3. end points, range, monotonicity */
    if (!(drum_tss_q(0.0) == 0.0)) FAIL("q(0) = %.17g", drum_tss_q(0.0));
    if (!(fabs(drum_tss_q(1.0) - 2.0 / 15.0) <= DBL_EPSILON * 2.0 / 15.0))
        FAIL("q(1) = %.17g, not 2/15", drum_tss_q(1.0));
    if (!(isnan(drum_tss_q(-1e-300)) && isnan(drum_tss_q(nextafter(1.0, 2.0))) && isnan(drum_tss_q(NAN))))
        FAIL("q outside [0, 1] is not NaN");
    double prev = -1.0;
    int mono = 1;
    for (int i = 0; i <= 100000; i++) {
        const double v = drum_tss_q(i / 100000.0);
        if (!(v > prev)) mono = 0;
        prev = v;
    }
    printf("3. q(0) = %g, q(1) = %.17g (2/15 = %.17g), increasing on 1e5 points: %s\n", drum_tss_q(0.0),
           drum_tss_q(1.0), 2.0 / 15.0, mono ? "yes" : "no");
    if (!mono) FAIL("q is not strictly increasing on a grid of 1e-5");

    /* 4. q' */
    double wd = 0.0, wd_at = 0.0;
    for (int i = 1; i < 2000; i++) {
        const double s = i / 2000.0, hs = 1e-8 * fmin(s, 1.0 - s);
        const quad fd = (q_ref((quad)s + hs) - q_ref((quad)s - hs)) / (2 * (quad)hs);
        const double e = rel(drum_tss_dq(s), fd);
        if (e > wd) wd = e, wd_at = s;
    }
    printf("4. q'(s) against central differences: worst %.2e at s = %.4f; q'(1) = %.17g\n", wd, wd_at,
           drum_tss_dq(1.0));
    if (!(wd <= 1e-12)) FAIL("q'(s) off by %.3e at s = %.6g", wd, wd_at);
    if (!(fabs(drum_tss_dq(1.0) - 1.0) <= 4.0 * DBL_EPSILON)) FAIL("q'(1) = %.17g, not 1", drum_tss_dq(1.0));

    /* 5. the inverse */
    double wi = 0.0, wi_c = 0.0;
    for (int i = 0; i < 4000; i++) {
        const double c = i < 2000 ? (2.0 / 15.0) * pow(1e-30, i / 2000.0) : (2.0 / 15.0) * (1.0 - (i - 2000) / 4000.0);
        const double s = drum_tss_q_inverse(c);
        const quad r = inverse_ref(c);
        const double ulps = fabs((double)((s - r) / r)) / DBL_EPSILON;
        if (ulps > wi) wi = ulps, wi_c = c;
    }
    printf("5. inverse on 4000 c in [2e-31, 2/15]: worst %.2f ulp of s at c = %.6g; q^-1(2/15) = %.17g\n", wi, wi_c,
           drum_tss_q_inverse(2.0 / 15.0));
    if (!(wi <= 8.0)) FAIL("q^-1 off by %.2f ulp at c = %.17g", wi, wi_c);
    if (!(drum_tss_q_inverse(0.0) == 0.0 && fabs(drum_tss_q_inverse(2.0 / 15.0) - 1.0) <= 2.0 * DBL_EPSILON))
        FAIL("q^-1(0) = %.17g, q^-1(2/15) = %.17g", drum_tss_q_inverse(0.0), drum_tss_q_inverse(2.0 / 15.0));
    if (!(isnan(drum_tss_q_inverse(-1e-300)) && isnan(drum_tss_q_inverse(nextafter(2.0 / 15.0, 1.0))) &&
          isnan(drum_tss_q_inverse(NAN))))
        FAIL("q^-1 outside [0, 2/15] is not NaN");

    return test_done("test_tss_q");
}
#endif
