/* SPDX-License-Identifier: BSD-2-Clause */
/* The slope limiters of the order-2 projection stepper (drum_proj.c) and of its steady state
 * (drum_steady.c), in one place so that the two discretize alike (docs/model.md, "The
 * projection stepper"). Both are odd, lim(-a, -b) = -lim(a, b), with the same roundings, which
 * the exact mirror Omega -> -Omega needs, and both are written with selects so that a loop
 * over faces vectorizes. */
#ifndef DRUMFMU_DRUM_LIMITERS_H
#define DRUMFMU_DRUM_LIMITERS_H
#include <math.h>

/* minmod: the smaller of a and b where they have one sign, else 0. The surface's slopes. */
static inline double drum_minmod(double a, double b)
{
    const double m = fabs(a) < fabs(b) ? a : b;
    return a * b > 0.0 ? m : 0.0;
}

/* The monotonized central limiter: min(2|a|, 2|b|, |a + b| / 2) with the sign of a and b, 0
 * where they differ. The velocity's slopes: it clips a smooth extremum as minmod does, but
 * keeps the central slope elsewhere, which makes the advection less dissipative
 * (docs/accuracy.md). */
static inline double drum_mc_limit(double a, double b)
{
    const double aa = 2.0 * fabs(a), ab = 2.0 * fabs(b), c = 0.5 * fabs(a + b);
    const double m1 = aa < ab ? aa : ab;
    const double m = c < m1 ? c : m1;
    return a * b > 0.0 ? (a > 0.0 ? m : -m) : 0.0;
}
#endif
