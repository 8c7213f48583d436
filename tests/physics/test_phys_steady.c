/* SPDX-License-Identifier: BSD-2-Clause */
/* docs/model.md section 5, fact 3: steady continuous flow carries flux = Omega R^2 / 2 across the
 * centre line. From rest at the defaults (N = 200, W = 0.11 m) with Omega = 0.3 rad/s, which
 * is above the avalanching range, for 60 s.
 *
 * The identity holds for the discrete scheme exactly, at any N: in a steady state
 * dg_i/dt = -(Q_{i+1} - Q_i)/dx - x_i Omega = 0 with Q_0 = 0 gives
 * Q_{N/2} = -Omega dx sum_{i<N/2} x_i = Omega dx (N R / 4) = Omega R^2 / 2, and the FMU's flux
 * is that same Q_{N/2} = U D(U) of the right-hand side. Summing Q_j dx gives F = Omega M2, so
 * theta_dot = Omega - F / M2 = 0 too. What is tested is that the solver reaches that state and
 * holds it: the only error left is CVODE's.
 *
 * Tolerance: 1e-9 relative, on the settled state. The approach decays by a factor ~10 per
 * second (8e-3 at t = 4 s, 6e-5 at 7 s); while CVODE still steps, flux wanders by up to
 * 1.6e-5 relative (8.7e-6 at 8 s, 1.6e-5 at 12 s), what its local error test lets through
 * (per step U to rtol |U| + atol_u, i.e. 1.4 (rtol + atol_u / U(0)) = 3.9e-6 in flux
 * through Q ~ U^(7/5), times the steps' accumulation). From about t = 17 s (11 s at
 * N = 400, 23 s at N = 800) CVODE lands on the discrete steady state y*, a fixed point of
 * every BDF step since f(y*) = 0, and takes steps tens of seconds long: only round-off is
 * left, of Q at one face (a few ulps) and of F = sum Q_j dx (N terms: 200 u = 2e-14), and
 * measured 1.4e-12, the drift of that last long step. Over the last 10 s (t >= 50 s) the
 * check is of that settled state; 1e-9 is 700 times the measured drift, yet a flux output
 * scaled by 1 + 1e-5 fails it by four orders, and the wrong models above (a leaking wall,
 * a wrong frame term, a discrete M2 that is not theta's) by more. The same bound holds
 * theta_dot / Omega = 1 - F / (Omega M2).
 *
 * The depth output, D(U) = dcoef |U|^(2/5) of the centre's U with dcoef = (35 / (4 K))^(2/5),
 * K = delta I0 sqrt(g cos theta) / (d dmu) (eq. 82), against the depth that carries the
 * steady flux: CVODE's flux is U D_reg(U) with D_reg = dcoef (U^2 + u_reg^2)^(1/5)
 * (docs/model.md section 4), so U solves U D_reg(U) = Omega R^2 / 2 (Newton here) and the
 * depth is dcoef |U|^(2/5), computed from the parameters and the angle alone. D ~ Q^(2/7),
 * so on the settled state only round-off is left (the flux drifts 1.4e-12 in the last long
 * step): measured 4e-12 relative, bound 1e-10. A depth output wrong by a factor, taken of
 * another face, or regularised (that alone is (u_reg / U)^2 / 5 = 5e-7 here) fails it. */
#include "phys.h"

#include <math.h>

int main(int argc, char **argv)
{
    fmu_api api;
    if (phys_load(&api, argc, argv)) return 2;
    const double w0 = phys_wall();
    const double OMEGA = 0.3, H = 0.01, T_END = 60.0;
    phys_inst s;
    if (phys_open(&s, &api, "steady", "Omega", OMEGA, NULL)) return test_done("test_phys_steady");
    const double R = phys_param(&s, "R");
    const double q_ref = OMEGA * R * R / 2.0;
    phys_out y;
    double t_flow = -1.0, max_dev_q = 0.0, max_dev_td = 0.0, tol_q = 0.0, tol_td = 0.0;
    double worst_q = 0.0, worst_td = 0.0; /* max deviation / tolerance over the last 10 s */
    double t_within = -1.0;               /* since when flux and theta_dot stay within tolerance */
    int stopped = 0;
    while (s.t < T_END - 0.5 * H) {
        if (phys_step(&s, H)) break;
        phys_read(&s, &y);
        if (y.flowing && t_flow < 0.0) t_flow = s.t;
        if (t_flow >= 0.0 && !y.flowing) stopped = 1;
        const double dq = fabs(y.flux - q_ref) / q_ref, dtd = fabs(y.theta_dot) / OMEGA;
        tol_q = tol_td = 1e-9;
        if (dq <= tol_q && dtd <= tol_td) {
            if (t_within < 0.0) t_within = s.t;
        } else {
            t_within = -1.0;
        }
        if (s.t > T_END - 10.0 - 0.5 * H) {
            if (dq > max_dev_q) max_dev_q = dq;
            if (dtd > max_dev_td) max_dev_td = dtd;
            worst_q = fmax(worst_q, tol_q > 0.0 ? dq / tol_q : INFINITY);
            worst_td = fmax(worst_td, tol_td > 0.0 ? dtd / tol_td : INFINITY);
        }
    }
    CHECK_MSG(t_flow > 0.0 && !stopped && y.avalanches == 1,
              "continuous flow expected: released at t = %.2f, stopped %d, avalanches %ld", t_flow, stopped,
              y.avalanches);
    CHECK(y.flowing);
    CHECK_MSG(worst_q <= 1.0,
              "flux over the last 10 s deviates by %.3g relative from Omega R^2/2 = %.6g m2/s, %.2f times the "
              "tolerance (%.2g at the end)",
              max_dev_q, q_ref, worst_q, tol_q);
    CHECK_MSG(worst_td <= 1.0, "theta_dot over the last 10 s reaches %.3g Omega, %.2f times the tolerance (%.2g)",
              max_dev_td, worst_td, tol_td);
    /* the steady depth of eq. 82 at the angle reached */
    const double dmu = tan(phys_param(&s, "theta2")) - tan(phys_param(&s, "theta1"));
    /* CVODE carries the flux with D regularised over u_reg; the quasi_steady level (model = 2)
     * has no regularisation, its depth is eq. 82's of the flux itself */
    const int qs = phys_param(&s, "model") == 2.0;
    const double delta = phys_param(&s, "mu_w") / phys_param(&s, "W"), u_reg = qs ? 0.0 : phys_param(&s, "u_reg");
    const double K =
        delta * phys_param(&s, "I0") * sqrt(phys_param(&s, "g") * cos(y.theta)) / (phys_param(&s, "d") * dmu);
    const double dcoef = pow(35.0 / (4.0 * K), 0.4);
    double U = q_ref / (dcoef * pow(q_ref / dcoef, 2.0 / 7.0)); /* the unregularised root, a start */
    for (int k = 0; k < 50; k++) {
        const double f = U * dcoef * pow(U * U + u_reg * u_reg, 0.2) - q_ref;
        const double df = dcoef * pow(U * U + u_reg * u_reg, 0.2) * (1.0 + 0.4 * U * U / (U * U + u_reg * u_reg));
        U -= f / df;
    }
    const double D_ss = dcoef * pow(U, 0.4), dD = fabs(y.depth - D_ss) / D_ss;
    printf(
        "depth at the centre %.12g m, eq. 82 at the steady flux %.12g m (U = %.9g m/s): relative %.3g, bound 1e-10\n",
        y.depth, D_ss, U, dD);
    CHECK_MSG(dD <= 1e-10, "the depth at the centre %.12g m is not the steady flux's %.12g m (relative %.3g)", y.depth,
              D_ss, dD);
    printf("Omega = %.2f rad/s: released at t = %.2f s, flowing since, %ld CVODE steps; at t = %.0f s flux = %.9g m2/s "
           "(Omega R^2/2 = %.9g, relative %.3g), theta_dot = %.3g rad/s, theta = %.4f deg, depth(0) = %.3f mm; "
           "max over the last 10 s: |flux/ref - 1| = %.3g (tolerance %.2g), |theta_dot|/Omega = %.3g (tolerance "
           "%.2g); within tolerance since t = %.2f s\n",
           OMEGA, t_flow, y.steps, s.t, y.flux, q_ref, (y.flux - q_ref) / q_ref, y.theta_dot, y.theta * DEG,
           y.depth * 1e3, max_dev_q, tol_q, max_dev_td, tol_td, t_within);
    phys_close(&s);
    fmu_api_unload(&api);
    printf("wall time %.2f s\n", phys_wall() - w0);
    return test_done("test_phys_steady");
}
