/* SPDX-License-Identifier: BSD-2-Clause */
/* r^(1/5) for the layer depth D = D_coef0 (cos theta)^(-1/5) (U^2 + u_reg^2)^(1/5) (eq. 82,
 * regularised as in drum_rhs.c), which every right-hand side evaluates on all N-1 faces:
 * libm's pow was 17 percent of the run time (perf, 120 s default scene).
 *
 * r = m 2^e with m in [1, 2) and e = 5q + k, k in 0..4, so r^(1/5) = 2^q (m 2^k)^(1/5).
 * A degree-5 fit of m^(1/5) (relative error 3e-6) times 2^(k/5) gives y0; one correction
 * y = y0 (1 + delta)^(1/5), delta = m 2^k / y0^5 - 1, by three terms of the binomial series
 * (the fourth is below 1e-20) leaves the rounding of about ten operations: within 2 ulp of
 * the correctly rounded value (tests/model/test_root5.c sweeps it against powl).
 * Valid for normal, positive, finite r; the callers pass r >= u_reg^2 >= 1e-18. Outside that
 * range the answer is finite and wrong (pow would give NaN for a NaN): a non-finite U still
 * makes the right-hand side non-finite through U itself, which CVODE answers with a shorter step. */
#ifndef DRUMFMU_DRUM_ROOT5_H
#define DRUMFMU_DRUM_ROOT5_H

#include <stdint.h>
#include <string.h>

/* r^(1/5) to the fit's 3e-6 relative, without the correction and its division: a start for
 * an iteration that corrects it anyway (drum_proj.c's wall root). Written with bit casts,
 * exact double arithmetic and selects, no table and no integer division, so that a loop over
 * faces vectorizes; tests/model/test_root5.c holds it to a table-driven version to the bit. */
static inline double drum_root5_start(double r)
{
    const double two52 = 4503599627370496.0;
    uint64_t b;
    memcpy(&b, &r, sizeof b);
    /* the biased exponent E = e + 1023 as a double, exactly, and the mantissa m in [1, 2) */
    const uint64_t eb = UINT64_C(0x4330000000000000) | (b >> 52);
    double E;
    memcpy(&E, &eb, sizeof E);
    E -= two52;
    b = (b & UINT64_C(0x000fffffffffffff)) | UINT64_C(0x3ff0000000000000);
    double m;
    memcpy(&m, &b, sizeof m);
    /* q = floor((e + 1025) / 5) - 205 and k = e - 5 q: the nearest integer by the 2^52 shift,
     * one less where that rounded up (every value here is an exact small integer) */
    double qn = ((E + 2.0) * 0.2 + two52) - two52;
    qn = qn * 5.0 > E + 2.0 ? qn - 1.0 : qn;
    const double q = qn - 205.0;
    const double k = (E - 1023.0) - 5.0 * q;
    const double t = m - 1.5;
    double y = 0.0041277875176758847;
    y = y * t - 0.0079218799956158725;
    y = y * t + 0.015367067444867434;
    y = y * t - 0.038496867492678027;
    y = y * t + 0.14459783337661977;
    y = y * t + 1.0844710206605761;
    /* 2^(k/5) */
    double f = 1.7411011265922482;
    f = k < 3.5 ? 1.515716566510398 : f;
    f = k < 2.5 ? 1.3195079107728942 : f;
    f = k < 1.5 ? 1.1486983549970351 : f;
    f = k < 0.5 ? 1.0 : f;
    y *= f;
    /* 2^q, from the bits of the double q + 1023 + 2^52, whose low bits hold q + 1023 */
    const double qb = q + 1023.0 + two52;
    uint64_t s;
    memcpy(&s, &qb, sizeof s);
    s <<= 52;
    double p2;
    memcpy(&p2, &s, sizeof p2);
    return y * p2;
}

static inline double drum_root5(double r)
{
    /* y0 carries the factor 2^q of its exponent; scaling by powers of two is exact, so the
     * correction below rounds as it would on the unscaled fit */
    const double y = drum_root5_start(r);
    const double y2 = y * y;
    const double d = r / (y2 * y2 * y) - 1.0;
    return y + y * (d * (0.2 + d * (-0.08 + d * 0.048)));
}

#endif
