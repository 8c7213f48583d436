/* SPDX-License-Identifier: BSD-2-Clause */
/* A master's communication point is its own clock: t0 + n h, a running sum of the steps, or
 * integer nanoseconds (libcosim). Each differs from the FMU's time, the previous point plus
 * the previous step, by a rounding of a few ulps of t, not by a fraction of t. Accepted: 8
 * ulps of the FMU's time, or up to 1e-12 |t| where that is still below 1e-6 of the step. So a
 * clock off by a material part of the step is refused instead of the FMU moving the step plus
 * the offset (1e-12 |t| alone would accept 1.5 ms at t = 1.7e9 s, and move a 1 ms step 2.5 ms). */
#include "fmu_clock.h"

#include <math.h>

double fmu_time_tolerance(double now, double h)
{
    const double a = fabs(now);
    const double ulps = 8.0 * (a - nextafter(a, 0.0));
    return fmax(ulps, fmin(1e-12 * fmax(1.0, a), 1e-6 * h));
}

/* The margin is for a master's summed communication points, not for a step. */
double fmu_stop_margin(double t_stop) { return 1e-9 * fmax(1.0, fabs(t_stop)); }
