/* SPDX-License-Identifier: BSD-2-Clause */
/* The inertia output: the bed's moment of inertia about the drum axis, I = rho_b W integral of
 * r^2 over the bed's cross-section (docs/model.md section 2, Outputs), held to values derived
 * here without the model's formula.
 *
 * The bed, in the pile frame (x along the pile line, z normal to it), is the half disc z < 0
 * under the line plus the layer between the line and the surface h(x), the same region whose
 * first moment gives the torque. So
 *     I = rho_b W [ pi R^4 / 4 + integral( x^2 h + h^3 / 3 ) dx ],
 * the first term the half-filled cylinder's, the second the surface's correction (for each x,
 * the integral of x^2 + z^2 over z from 0 to h). A rotation about the axis does not change r,
 * so I does not depend on theta.
 *
 * 1. Flat pile (h = 0, a fresh instance): I = rho_b pi R^4 W / 4, within the rounding of the
 *    two products (six roundings on each side: 16 u I, u = 2^-53).
 * 2. The surface h = A P2(x/R) - its discrete mean, A = 1 cm, at rest (set into the cell array
 *    as tests/model/test_torque.c does, which explains why that is enough):
 *    integral(x^2 P2(x/R)) = 4 R^3 / 15 and integral(P2^3) = 4 R / 35, so
 *        I_closed = rho_b W [ pi R^4 / 4 + 4 A R^3 / 15 + 4 A^3 R / 105 ].
 *    The model takes the midpoint rule on its cells. Euler-Maclaurin gives its error as
 *    -dx^2/24 [f'] + O(dx^4), f = x^2 h + h^3 / 3, [f'] = f'(R) - f'(-R) = 2 f'(R) (f is even)
 *    = 2 (5 R A + 3 A^3 / R) (h(R) = A, h'(R) = 3 A / R); the mean m = -A dx^2 / (8 R^2) that
 *    the test takes out changes dx sum x_i^2 h_i by -m M2 = A R dx^2 / 12 at this order (M2 ->
 *    2 R^3 / 3) and dx sum h_i^3 / 3 by -m integral(h^2) = +A^3 dx^2 / (20 R). So
 *        I - I_closed = rho_b W [ -R A dx^2 / 3 - A^3 dx^2 / (5 R) ] + O(dx^4).
 *    The dx^4 rest is led by (7 dx^4 / 5760) [f'''] = 0.0875 A dx^4 / R of the x^2 h term,
 *    2.6e-5 of the leading term at N = 200: the test allows 1e-4 of it. A wrong coefficient of
 *    either correction term misses by far more: 1/2 for the h^3 term's 1/3 by 4.5e-7 kg m2,
 *    2.7 times the predicted error itself; the x^2 h term dropped by 2.3e-2 I.
 * 3. During an avalanche (flowing, the surface a few mm deep: drum_profile gives h), the
 *    region's integral is computed cell by cell in closed form: the half disc's slice
 *    [a, b] x [-s(x), 0], s = sqrt(R^2 - x^2), is F(b) - F(a) with
 *        F(x) = x s (2 x^2 + R^2) / 12 + (R^4 / 4) asin(x / R),
 *    (differentiate: x^2 s + s^3 / 3), and the layer's slice [a, b] x [0, h_i] is
 *    h_i (b^3 - a^3) / 3 + h_i^3 dx / 3. The exact cell integral differs from the model's
 *    midpoint x_i^2 dx by h_i dx^3 / 12, which sums to (dx^2 / 12) integral(h dx), the mass,
 *    zero to round-off; the rest is rounding: N terms of size up to R^2 |h| dx and the
 *    closed-form sum, 4 N u times the sum of their magnitudes. This part runs solver = cvode:
 *    inside a step of the projection stepper the outputs interpolate I linearly between the
 *    step's ends while the profile interpolates h, and I is cubic in h (a difference of 1e-11 I
 *    mid-avalanche, measured); CVODE's outputs are those of its state.
 * 4. I does not move while the pile rests and turns (h frozen), to the bit. */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "p2_surface_kit.h"
#include "testkit.h"

static const double U_RND = 0x1p-53;

static double F_disc(double x, double R)
{
    double s2 = R * R - x * x;
    const double s = s2 > 0.0 ? sqrt(s2) : 0.0;
    double q = x / R;
    q = q > 1.0 ? 1.0 : q < -1.0 ? -1.0 : q;
    return x * s * (2.0 * x * x + R * R) / 12.0 + 0.25 * R * R * R * R * asin(q);
}

int main(void)
{
    double p[DRUM_P_COUNT], y[DRUM_Y_COUNT];
    drum_params_default(p);
    const double R = p[DRUM_P_R], K = p[DRUM_P_rho_b] * p[DRUM_P_W];

    /* 1. flat */
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m) {
        printf("FAIL: drum_create\n");
        return 1;
    }
    drum_outputs(m, y);
    const double I0 = K * M_PI * R * R * R * R / 4.0;
    printf("flat: I = %.17g, rho_b pi R^4 W / 4 = %.17g, rel %.2e\n", y[DRUM_Y_inertia], I0,
           fabs(y[DRUM_Y_inertia] / I0 - 1.0));
    if (!(fabs(y[DRUM_Y_inertia] - I0) <= 16.0 * U_RND * I0))
        FAIL("flat pile: I = %.17g, expected %.17g", y[DRUM_Y_inertia], I0);

    /* 2. P2 surface */
    const int N = m->c.N;
    const double dx = m->c.dx, A = 0.01;
    set_p2_surface(m, A);
    drum_outputs(m, y);
    const double Ic = K * (M_PI * R * R * R * R / 4.0 + 4.0 * A * R * R * R / 15.0 + 4.0 * A * A * A * R / 105.0);
    const double E = K * (-R * A * dx * dx / 3.0 - A * A * A * dx * dx / (5.0 * R));
    const double off = y[DRUM_Y_inertia] - Ic;
    printf("P2 surface: I = %.17g, closed form %.17g, I - closed = %.6e, predicted midpoint error %.6e (ratio %.6f)\n",
           y[DRUM_Y_inertia], Ic, off, E, off / E);
    if (!(fabs(off - E) <= 1e-4 * fabs(E) + 64.0 * U_RND * Ic))
        FAIL("P2 surface: I - I_closed = %.9e, not the midpoint rule's %.9e within 1e-4", off, E);
    /* the surface's correction is large enough to see: 4 A / (15 R pi / 4) */
    printf("P2 surface: correction %.3e of the flat value\n", (Ic - I0) / I0);

    /* 4. at rest and turning: I frozen */
    drum_free(m);
    p[DRUM_P_solver] = DRUM_SOLVER_CVODE;
    m = drum_create(p, 0.0, NULL, NULL);
    if (!m) {
        printf("FAIL: drum_create (cvode)\n");
        return 1;
    }
    drum_set_omega(m, 0.02);
    if (drum_advance(m, 200.0) >= DRUM_DISCARD) FAIL("advance to 200 s");
    drum_outputs(m, y);
    if (y[DRUM_Y_flowing] != 0.0) FAIL("expected the pile at rest at 200 s");
    const double I_rest = y[DRUM_Y_inertia];
    if (drum_advance(m, 200.5) >= DRUM_DISCARD) FAIL("advance to 200.5 s");
    drum_outputs(m, y);
    if (!(y[DRUM_Y_flowing] == 0.0 && y[DRUM_Y_inertia] == I_rest))
        FAIL("at rest I moved from %.17g to %.17g", I_rest, y[DRUM_Y_inertia]);
    printf("at rest after avalanches: I = %.17g (%.3e from flat), unchanged over 0.5 s of turn\n", I_rest,
           I_rest / I0 - 1.0);

    /* 3. during an avalanche: step until it flows, then 0.25 s into it */
    double t = 200.5;
    while (y[DRUM_Y_flowing] == 0.0 && t < 400.0) {
        t += 0.01;
        if (drum_advance(m, t) >= DRUM_DISCARD) break;
        drum_outputs(m, y);
    }
    if (drum_advance(m, t + 0.25) >= DRUM_DISCARD) FAIL("advance into the avalanche");
    drum_outputs(m, y);
    if (y[DRUM_Y_flowing] == 0.0) FAIL("expected a flowing pile at %.2f s", t + 0.25);
    double *x = malloc(sizeof(double) * (size_t)N), *h = malloc(sizeof(double) * (size_t)N);
    drum_profile(m, x, h, NULL);
    double disc = 0.0, layer = 0.0, mass = 0.0, mag = 0.0, hmax = 0.0;
    for (int i = 0; i < N; i++) {
        const double a = -R + i * dx, b = a + dx;
        disc += F_disc(b, R) - F_disc(a, R);
        layer += h[i] * (b * b * b - a * a * a) / 3.0 + h[i] * h[i] * h[i] * dx / 3.0;
        mass += h[i] * dx;
        mag += (R * R * fabs(h[i]) + fabs(h[i] * h[i] * h[i])) * dx;
        if (fabs(h[i]) > hmax) hmax = fabs(h[i]);
    }
    const double Ig = K * (disc + layer);
    const double tol = K * (dx * dx / 12.0 * fabs(mass) + 4.0 * N * U_RND * (mag + M_PI * R * R * R * R / 4.0));
    printf("avalanche at t = %.2f s: max |h| = %.1f mm, I = %.17g, cell-exact integral %.17g, diff %.2e (bound %.2e); "
           "%.3e from flat\n",
           t + 0.25, 1e3 * hmax, y[DRUM_Y_inertia], Ig, y[DRUM_Y_inertia] - Ig, tol, Ig / I0 - 1.0);
    if (!(hmax > 1e-3)) FAIL("the avalanche's surface is only %.3g m deep, too flat to test the correction", hmax);
    if (!(fabs(y[DRUM_Y_inertia] - Ig) <= tol))
        FAIL("flowing: I = %.17g against the region's integral %.17g (bound %.2e)", y[DRUM_Y_inertia], Ig, tol);
    free(x);
    free(h);
    drum_free(m);
    return test_done("test_inertia");
}
