/* SPDX-License-Identifier: BSD-2-Clause */
/* The release happens at theta_start, whatever theta_start is (docs/model.md section 2: the
 * pile turns with the drum until |theta| reaches theta_start, then the flow is released).
 *
 * A flat pile (h = 0, every slope 0) is released at max(theta_start, theta1) = theta_start, at
 * the time t* = (sign(Omega) theta_start - theta_0) / Omega of the exact rest motion (fact 1).
 * For each case the host steps by 0.01 s to just before t*, then to t* - d and to t* + d with
 * d = 1e-9 s: at t* - d the pile must be at rest (no release yet) at theta_0 + Omega (t* - d),
 * and at t* + d released once. That brackets the release angle to |Omega| 2 d = 4e-11 rad
 * of sign(Omega) theta_start (the per-step bracket of 0.01 s allowed 2e-4 rad). At t* + d
 * theta must also be sign(Omega) theta_start + Omega d to 6e-11 rad. The rest motion and the
 * release time are closed forms (a few roundings: measured 0 at t* - d). What the flow takes
 * in d: under CVODE, a layer starting from U = 0 with an acceleration of order g carries a
 * flux of order d^2 (measured 4e-15 rad); under the projection stepper (solver auto) the
 * output is interpolated linearly across the first step out of rest, so it shows d / dt of
 * that step's departure from the rest motion (measured 6.4e-12 rad at 60 deg, the largest,
 * and 1e-12 times that scale at d = 1e-6 s: linear in d). A release at another angle (a
 * theta_start read from elsewhere, in degrees, or the static limit theta1) misses by orders.
 * Cases: theta_start = 24.6 deg (0.1 deg above theta1) from theta_0 = 10 deg, 60 deg from
 * 30 deg, both at Omega = 0.02 rad/s, and the default 35 deg from 30 deg at Omega = -0.02
 * rad/s (released at -35 deg); solver auto and solver cvode. */
#include "phys.h"

#include <math.h>

static const double D_T = 1e-9, BOUND = 6e-11;

static void release_case(fmu_api *api, double theta_start_deg, double theta_0_deg, double omega, double solver)
{
    const double theta_start = theta_start_deg / DEG, theta_0 = theta_0_deg / DEG;
    char name[64];
    snprintf(name, sizeof name, "release_%g_%g", theta_start_deg, solver);
    phys_inst s;
    if (phys_open(&s, api, name, "Omega", omega, "theta_start", theta_start, "theta_0", theta_0, "solver", solver,
                  NULL)) {
        CHECK_MSG(0, "%s: cannot open", name);
        return;
    }
    const double target = omega > 0.0 ? theta_start : -theta_start;
    const double t_rel = (target - theta_0) / omega;
    phys_out y;
    while (s.t + 0.01 < t_rel - 0.005)
        if (phys_step(&s, 0.01)) break;
    phys_step(&s, (t_rel - D_T) - s.t);
    phys_read(&s, &y);
    const double before = fabs(y.theta - (theta_0 + omega * s.t));
    CHECK_MSG(!y.flowing && y.avalanches == 0 && before <= BOUND,
              "%s: at t* - d = %.9f s: flowing %d, avalanches %ld, theta off the rest motion by %.3g rad", name, s.t,
              y.flowing, y.avalanches, before);
    const double t_before = s.t;
    phys_step(&s, (t_rel + D_T) - s.t);
    phys_read(&s, &y);
    const double after = fabs(y.theta - (target + omega * (s.t - t_rel)));
    printf("%s (theta_start %g deg, theta_0 %g deg, Omega %g rad/s, solver %g): t* = %.9f s; at t* - d at rest, "
           "theta off the rest motion by %.3g rad; at t* + d released (avalanches %ld, flowing %d), theta off "
           "sign(Omega) theta_start + Omega d by %.3g rad; bound %.0e\n",
           name, theta_start_deg, theta_0_deg, omega, solver, t_rel, before, y.avalanches, y.flowing, after, BOUND);
    CHECK_MSG(y.avalanches == 1 && y.flowing && after <= BOUND,
              "%s: released between %.9f and %.9f s? avalanches %ld, flowing %d, theta %.15f deg, theta_start %.15f "
              "deg (off by %.3g rad)",
              name, t_before, s.t, y.avalanches, y.flowing, y.theta * DEG, target * DEG, after);
    phys_close(&s);
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    for (double solver = 1.0; solver <= 3.0; solver += 2.0) {
        release_case(&api, 24.6, 10.0, 0.02, solver);
        release_case(&api, 60.0, 30.0, 0.02, solver);
        release_case(&api, 35.0, 30.0, -0.02, solver);
    }
    fmu_api_unload(&api);
    return test_done("test_phys_release");
}
