/* SPDX-License-Identifier: BSD-2-Clause */
/* A slow ramp of Omega in steady continuous flow: the outputs must follow the input.
 *
 * Scene: Omega = 0.3 rad/s from rest for 30 s (continuous flow; with solver = auto CVODE is
 * in charge after a second or two), then a ramp down to 0.1 rad/s over 30 s in 0.01 s steps
 * (a change of 6.7e-5 rad/s per step, far below the 5 percent that restarts CVODE as an input
 * jump), then 10 s at 0.1 rad/s. Run with solver = auto and solver = cvode.
 *
 * In steady flow CVODE's steps are seconds long, and it steps past the communication point
 * and interpolates back. A rate change that does not restart it acts only from its next step
 * on: the outputs froze at their 0.3 rad/s values for 36 s of such a ramp, with
 * theta_dot = Omega - F / M2 showing Omega - 0.3 (down to -0.1 rad/s) and the step counter
 * still. The pile, though, follows a ramp this slow quasi-statically: its steady angle moves
 * by about a degree over the ramp, so |theta_dot| stays near 6e-4 rad/s, with a transient
 * of the flow's relaxation time (about a second) at the start and end of the ramp. The bound,
 * 5e-3 rad/s, is 8 times that and far below what frozen outputs show. At the end the flux
 * must be 0.1 R^2 / 2 (fact 3) within 1e-3 relative, and the step counter must have moved
 * during the ramp. */
#include "phys.h"

#include <math.h>
#include <stdio.h>

#define H 0.01

static void ramp(fmu_api *api, const char *name, double solver)
{
    phys_inst s;
    if (phys_open(&s, api, name, "Omega", 0.3, "solver", solver, NULL)) return;
    const double R = phys_param(&s, "R");
    phys_out y;
    long k = 0;
    while (s.t < 30.0 - 0.5 * H && !phys_step(&s, H)) k++;
    phys_read(&s, &y);
    const long steps0 = y.steps;
    CHECK_MSG(y.flowing && y.avalanches == 1, "%s: not in continuous flow at 30 s", name);
    double worst = 0.0, t_worst = 0.0;
    for (long n = 1; n <= 3000; n++) {
        phys_set_omega(&s, 0.3 - 0.2 * (double)n / 3000.0);
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        if (fabs(y.theta_dot) > worst) {
            worst = fabs(y.theta_dot);
            t_worst = s.t;
        }
    }
    const long steps1 = y.steps;
    while (s.t < 70.0 - 0.5 * H && !phys_step(&s, H)) k++;
    phys_read(&s, &y);
    const double q = 0.5 * 0.1 * R * R;
    printf("%s: ramp 0.3 -> 0.1 rad/s over 30 s: worst |theta_dot| %.3g rad/s at t = %.2f s (bound 5e-3), "
           "%ld steps in the ramp; at 70 s flux %.9g m2/s, Omega R^2 / 2 = %.9g (relative %+.2e)\n",
           name, worst, t_worst, steps1 - steps0, y.flux, q, (y.flux - q) / q);
    CHECK_MSG(worst <= 5e-3, "%s: theta_dot reached %.3g rad/s in a ramp the pile follows quasi-statically", name,
              worst);
    CHECK_MSG(steps1 > steps0, "%s: no integrator step in 30 s of ramp", name);
    CHECK_MSG(fabs(y.flux - q) <= 1e-3 * q, "%s: flux %.9g after the ramp, expected %.9g", name, y.flux, q);
    phys_close(&s);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    ramp(&api, "ramp_auto", 1.0);
    ramp(&api, "ramp_cvode", 3.0);
    fmu_api_unload(&api);
    return test_done("test_phys_ramp");
}
