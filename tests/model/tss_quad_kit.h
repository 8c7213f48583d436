/* SPDX-License-Identifier: BSD-2-Clause */
/* Double-exponential (tanh-sinh) quadrature for the TSS tests: a method independent of the
 * Gauss panels of src/drum_tss.c, and one that integrates the end-point singularities of the
 * steady profiles (s ~ (1 - x/R)^(2/7) at the walls, a square root at the edge of s-space)
 * without special care. x = m + r tanh((pi/2) sinh t), step 2^-6 in t up to |t| = 3.5, where the
 * weights fall below 1e-30 of the largest; for functions analytic inside the strip it converges
 * like exp(-c / step), past 1e-15 here (checked in the tests on closed forms). */
#ifndef DRUMFMU_TSS_QUAD_KIT_H
#define DRUMFMU_TSS_QUAD_KIT_H

#include <math.h>

typedef double (*kit_fn)(double x, void *ctx);

static double kit_tanh_sinh(kit_fn f, void *ctx, double a, double b)
{
    const double r = 0.5 * (b - a), h = 1.0 / 64.0;
    double sum = 0.0;
    for (int k = -224; k <= 224; k++) {
        const double t = k * h, u = 0.5 * M_PI * sinh(t);
        const double ch = cosh(u);
        const double w = 0.5 * M_PI * cosh(t) / (ch * ch);
        /* the distance to the nearer end, without the cancellation of 1 - tanh(u) */
        const double near = 2.0 / (1.0 + exp(2.0 * fabs(u)));
        const double x = u < 0.0 ? a + r * near : b - r * near;
        if (!(x > a && x < b)) continue;
        sum += w * f(x, ctx);
    }
    return r * h * sum;
}

#endif
