/* SPDX-License-Identifier: BSD-2-Clause */
/* The torque output's h^2 term (docs/model.md section 2, Outputs), pinned on a surface of known
 * integral. In the pile frame
 *     T = rho_b g W [ (2/3) R^3 - integral(h^2 dx) / 2 ] sin(theta),
 * and the piles the physics tests see are a few mm deep, so there the h^2 term is ~1e-5 of T
 * and a model that drops it, or halves it wrongly, passes them. Here a freshly created
 * instance (at rest, theta = theta_0 exactly, U = 0) gets the surface
 *     h(x) = A P2(x/R) = A (3 x^2/R^2 - 1) / 2,   A = 1 cm,
 * which has integral(h) = integral(x h) = 0 in the continuum (docs/model.md's frame conditions)
 * and integral(h^2) = 2 A^2 R / 5, so
 *     T_closed = rho_b g W [ (2/3) R^3 - A^2 R / 5 ] sin(theta);
 * the h^2 term is A^2 R/5 / ((2/3) R^3) = 3 A^2 / (10 R^2) = 1.45e-3 of T at R = 0.144 m.
 *
 * How the state is set: h is written into the instance's cell array (src/drum_internal.h)
 * and the output cache marked stale. drum_outputs (src/drum_outputs.c) reads only theta,
 * the regime, h and U, so nothing else needs to agree; a drum_state_load of a crafted buffer
 * would do the same through a byte layout this test would have to repeat.
 *
 * What the model computes is the midpoint rule on its cells, dx sum h_i^2 with h_i = h(x_i),
 * x_i the cell centres. Its error is given by Euler-Maclaurin, which for a polynomial ends:
 *     dx sum f(x_i) = integral(f) - dx^2/24 [f'] + 7 dx^4/5760 [f'''] - ...,  [f] = f(R) - f(-R).
 * For f = P2(x/R)^2 = (9 x^4/R^4 - 6 x^2/R^2 + 1)/4: f' = 9 x^3/R^4 - 3 x/R^2, [f'] = 12/R;
 * f''' = 54 x/R^4, [f'''] = 108/R^3; f is quartic, so the series stops there. Also
 * dx sum P2(x_i/R) = -dx^2/(4R) != 0 (the same rule on x^2: M2 = (2/3) R^3 - R dx^2/6), so the
 * sampled surface carries a small mass, and a state the model can hold has none (fact 2; the
 * model shifts it out when a pile comes to rest, drum_remove_mass_defect in src/drum_rhs.c):
 * the test subtracts the discrete mean m = -A dx^2/(8 R^2), which changes dx sum h_i^2 by
 * -2 m (dx sum h_i) + 2R m^2 = -A^2 dx^4/(32 R^3). In all,
 *     dx sum h_i^2 = A^2 [ 2R/5 - dx^2/(2R) + 21 dx^4/(160 R^3) - dx^4/(32 R^3) ]
 *                  = A^2 [ 2R/5 - dx^2/(2R) + dx^4/(10 R^3) ],
 * so T - T_closed = rho_b g W sin(theta) A^2 [ dx^2/(4R) - dx^4/(20 R^3) ] =: E_disc, exactly up
 * to rounding: 5/N^2 of the h^2 term (1.3e-4 at N = 200), 1.8e-7 of T.
 * The moment term cos(theta) integral(x h) is zero here but for rounding: h_i is even in i
 * bit for bit, since the model's centres are exactly antisymmetric.
 *
 * Rounding, as a bound on |T - T_closed - E_disc|: the model forms (2/3) R^3 sin(theta) with
 * five roundings and sin's own (<= 1 ulp), the three-term bracket with two, rho_b g W times it
 * with three; the sum of N squares is off by <= N u of h2 (recursive summation), and h2/2 is
 * 1.5e-3 of the bracket: N u 1.5e-3 <= 0.3 u at N = 200. About 12 u of |T| on the model's
 * side, and the test's T_closed takes about as many: 32 u |T| (u = 2^-53), 7e-15 |T|. The
 * moment dx sum x_i h_i, zero but for its rounding, is bounded on its own: N terms of at most
 * R A, so <= N u N R A dx = 2 N u R^2 A, times rho_b g W |cos(theta)| in T (2e-8 of E_disc at
 * N = 200, so it hides nothing).
 * Call their sum B_rnd = 32 u |T| + 2 N u R^2 A rho_b g W |cos(theta)|.
 *
 * Checks:
 *  1. |T - T_closed| <= |E_disc| + B_rnd at N = 100 and 200 (the midpoint bound);
 *  2. the error itself, |T - T_closed - E_disc| <= B_rnd, so it is the midpoint rule's and
 *     not an error in the h^2 term of the same size: dropping the h^2 term misses by 1.45e-3 |T|,
 *     a factor 1/3 for 1/2 by 4.8e-4 |T|, M2 for (2/3) R^3 by 1e-4 (100/N)^2 |T|, all far
 *     beyond both bounds;
 *  3. the error falls like dx^2: (T - T_closed) at N = 100 over that at N = 200 is
 *     4 (1 - dx1^2/(5 R^2)) / (1 - dx1^2/(20 R^2)) = 4 (1 - 6e-5) with dx1 = R/50; the
 *     rounding of the two errors (B_rnd / E_disc <= 4e-8 relative each) is far below the
 *     1e-4 allowed around the predicted ratio;
 *  4. sign: theta -> -theta with the same (even) h gives T -> -T; sin is odd bit for bit, so the
 *     two differ by the moment term, which is even in theta, and by the roundings of the
 *     bracket, which differ once the moment is not exactly zero: within 2 B_rnd. And T has the
 *     sign of theta: the bed's centroid lies on the raised side. */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>

#include "p2_surface_kit.h"
#include "testkit.h"

static const double A = 0.01; /* amplitude of the P2 surface [m] */
static const double U_RND = 0x1p-53;

/* The torque output of an instance at rest at theta with h = A P2(x/R) minus its discrete
 * mean on N cells; NAN if the instance cannot be made. */
static double torque_of(int N, double theta)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_theta_0] = theta;
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m) return NAN;
    set_p2_surface(m, A);
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    if (!(m->regime == REGIME_REST && y[DRUM_Y_theta] == theta))
        FAIL("N = %d: the fresh instance is not at rest at theta_0 = %.17g", N, theta);
    drum_free(m);
    return y[DRUM_Y_torque];
}

int main(void)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    const double R = p[DRUM_P_R], K = p[DRUM_P_rho_b] * p[DRUM_P_g] * p[DRUM_P_W];
    const double theta = p[DRUM_P_theta_0]; /* 30 deg */
    const double st = sin(theta);
    const double T_closed = K * ((2.0 / 3.0) * R * R * R - A * A * R / 5.0) * st;
    const double h2_term = K * A * A * R / 5.0 * st;
    printf("T_closed = %.15g N m, h^2 term %.6g N m = %.3e of it\n", T_closed, h2_term, h2_term / T_closed);

    const int grids[2] = {100, 200};
    double err[2] = {0.0, 0.0}, E[2] = {0.0, 0.0};
    for (int k = 0; k < 2; k++) {
        const int N = grids[k];
        const double dx = 2.0 * R / N;
        const double T = torque_of(N, theta);
        E[k] = K * st * A * A * (dx * dx / (4.0 * R) - dx * dx * dx * dx / (20.0 * R * R * R));
        err[k] = T - T_closed;
        const double rnd = 32.0 * U_RND * fabs(T_closed) + 2.0 * N * U_RND * R * R * A * K * fabs(cos(theta));
        const double off = fabs(err[k] - E[k]);
        printf("N = %3d: T = %.15g N m, T - T_closed = %.6e (midpoint bound %.6e), minus the midpoint "
               "error: %.2e (rounding bound %.2e)\n",
               N, T, err[k], E[k] + rnd, off, rnd);
        if (!(fabs(err[k]) <= fabs(E[k]) + rnd))
            FAIL("N = %d: torque off the closed form by %.6e N m, beyond the midpoint bound %.6e", N, err[k],
                 fabs(E[k]) + rnd);
        if (!(off <= rnd))
            FAIL("N = %d: torque minus the closed form is %.9e N m, not the midpoint rule's %.9e (within %.2e)", N,
                 err[k], E[k], rnd);

        const double Tm = torque_of(N, -theta);
        const double asym = fabs(T + Tm);
        printf("N = %3d: T(-theta) = %.15g N m, |T(theta) + T(-theta)| = %.2e (bound %.2e)\n", N, Tm, asym, 2.0 * rnd);
        if (!(asym <= 2.0 * rnd)) FAIL("N = %d: theta -> -theta gives T %.17g -> %.17g, not -T", N, T, Tm);
        if (!(T > 0.0 && Tm < 0.0)) FAIL("N = %d: torque %.6g at theta > 0 and %.6g at theta < 0", N, T, Tm);
    }
    const double dx1 = 2.0 * R / grids[0];
    const double ratio = err[0] / err[1];
    const double ratio_pred = 4.0 * (1.0 - dx1 * dx1 / (5.0 * R * R)) / (1.0 - dx1 * dx1 / (20.0 * R * R));
    printf("error ratio N = %d / N = %d: %.9f (predicted %.9f, dx^2 order: 4)\n", grids[0], grids[1], ratio,
           ratio_pred);
    if (!(fabs(ratio / ratio_pred - 1.0) <= 1e-4))
        FAIL("the torque error falls by %.6f from N = %d to %d, not like dx^2 (%.6f)", ratio, grids[0], grids[1],
             ratio_pred);
    return test_done("test_torque");
}
