/* SPDX-License-Identifier: BSD-2-Clause */
/* The sign of the torque output (docs/model.md section 2, Outputs): positive opposes positive
 * Omega, and it follows the pile angle. Held here against the bed's potential energy, which the
 * test computes from the profile alone:
 *
 * While the pile rests it turns with the drum as a rigid body, d(theta)/dt = Omega. The drive
 * then does work T_load dtheta against the bed, which all goes into the bed's potential energy E,
 * so the load torque is T = dE/dtheta at fixed h: T > 0 means that turning the drum towards
 * positive Omega costs the drive work, i.e. the torque opposes positive Omega.
 *
 * E(theta) = rho_b g W * integral of the height Y over the bed's cross-section. In the pile frame
 * (x along the pile line, z normal to it, pointing out of the bed) the bed is the half disc
 * -sqrt(R^2 - x^2) <= z <= 0 plus the layer 0 <= z <= h(x) (the region of the torque and inertia
 * outputs); the pile line falls towards +x, where the flow goes (the drive of eq. 84 is
 * tan(theta) - dh/dx), so Y = -x sin(theta) + z cos(theta). Per cell [a, b], exactly, with
 * s = sqrt(R^2 - x^2) and h_i constant on the cell:
 *     integral x (h_i + s) dx = h_i (b^2 - a^2) / 2 + [-(R^2 - x^2)^(3/2) / 3]_a^b
 *     integral (h_i^2 - s^2) / 2 dx = h_i^2 (b - a) / 2 - [R^2 x - x^3 / 3]_a^b / 2.
 * The test takes a central difference of this E, which it evaluates at theta +- dth with the
 * resting h of the model (drum_profile), and compares with the model's torque at theta. The error
 * of the difference is T''' dth^2 / 6 <= |T|max dth^2 / 6 (T is a sum of sin and cos of theta with
 * fixed coefficients, so each derivative is bounded by the coefficients' norm, which
 * |T|max = rho_b g W sqrt(A^2 + B^2) bounds, A = (2/3) R^3 - integral(h^2)/2, B = integral(x h));
 * dth = 1e-3 makes it 1.7e-7 |T|max. Rounding: E is 1e2 times larger than T dth, and each of the
 * N cell terms is rounded, so the difference carries about 4 N u E / dth = 2e-10 |T| at N = 200;
 * the test allows 1e-6 |T|max, several times both.
 *
 * Then, over whole runs at Omega = +0.05 and -0.05 rad/s from theta_0 = +-30 deg (the mirror):
 * T has the sign of theta at every sample, T Omega > 0 while the pile rests (the drive supplies
 * the power), and T rises and falls with theta: over every pair of samples at rest, T is
 * strictly increasing in |theta|, and during each avalanche T falls with theta. */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"

/* E / (rho_b g W) of the resting pile h at angle theta. */
static double energy(const double *h, int N, double R, double theta)
{
    const double dx = 2.0 * R / N;
    double xs = 0.0, zz = 0.0;
    for (int i = 0; i < N; i++) {
        const double a = -R + i * dx, b = a + dx;
        const double sa = fmax(R * R - a * a, 0.0), sb = fmax(R * R - b * b, 0.0);
        xs += h[i] * (b * b - a * a) / 2.0 - (sb * sqrt(sb) - sa * sqrt(sa)) / 3.0;
        zz += h[i] * h[i] * dx / 2.0 - ((R * R * b - b * b * b / 3.0) - (R * R * a - a * a * a / 3.0)) / 2.0;
    }
    return -sin(theta) * xs + cos(theta) * zz;
}

static void run(double omega)
{
    double p[DRUM_P_COUNT], y[DRUM_Y_COUNT];
    drum_params_default(p);
    if (omega < 0) p[DRUM_P_theta_0] = -p[DRUM_P_theta_0];
    const double R = p[DRUM_P_R], K = p[DRUM_P_rho_b] * p[DRUM_P_g] * p[DRUM_P_W];
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m) {
        FAIL("drum_create");
        return;
    }
    const int N = m->c.N;
    double *h = malloc(sizeof(double) * (size_t)N);
    drum_set_omega(m, omega);
    double prev_T = NAN, prev_th = NAN;
    int prev_flow = -1, checked_energy = 0, rest_pairs = 0, flow_pairs = 0, rising_flow = 0;
    double worst = 0.0;
    for (int k = 1; k <= 6000; k++) { /* 60 s in steps of 0.01 s */
        if (drum_advance(m, 0.01 * k) >= DRUM_DISCARD) {
            FAIL("advance");
            break;
        }
        drum_outputs(m, y);
        const double T = y[DRUM_Y_torque], th = y[DRUM_Y_theta];
        const int flow = y[DRUM_Y_flowing] != 0.0;
        if (!(T * th > 0.0))
            FAIL("Omega = %g, t = %.2f: torque %.6g and theta %.6g differ in sign", omega, 0.01 * k, T, th);
        if (!flow && !(T * omega > 0.0))
            FAIL("Omega = %g, t = %.2f, at rest: T Omega = %.6g, not > 0", omega, 0.01 * k, T * omega);
        if (prev_flow == flow && k > 1) {
            if (!flow) {
                rest_pairs++;
                if (!((fabs(th) - fabs(prev_th)) * (fabs(T) - fabs(prev_T)) > 0.0))
                    FAIL("Omega = %g, t = %.2f, at rest: |theta| %.9g -> %.9g but |T| %.9g -> %.9g", omega, 0.01 * k,
                         prev_th, th, prev_T, T);
            } else if (fabs(th) != fabs(prev_th)) {
                /* flowing, h moves too: T follows theta's direction in the great majority of
                 * samples (the h^2 term changes by about 1e-3 of T, theta's turn by much more) */
                flow_pairs++;
                rising_flow += (fabs(th) - fabs(prev_th)) * (fabs(T) - fabs(prev_T)) > 0.0;
            }
        }
        if (!flow && y[DRUM_Y_avalanches] >= 2 && !checked_energy) {
            /* at rest on the deposit of an avalanche: the energy check */
            drum_profile(m, NULL, h, NULL);
            double h2 = 0.0, xh = 0.0;
            for (int i = 0; i < N; i++) {
                h2 += h[i] * h[i] * m->c.dx;
                xh += m->x[i] * h[i] * m->c.dx;
            }
            const double A = (2.0 / 3.0) * R * R * R - h2 / 2.0;
            const double Tmax = K * sqrt(A * A + xh * xh);
            const double dth = 1e-3;
            const double dE = K * (energy(h, N, R, th + dth) - energy(h, N, R, th - dth)) / (2.0 * dth);
            worst = fabs(dE - T) / Tmax;
            printf("Omega = %+.2f, t = %.2f s at rest, theta = %.4f deg: T = %.12g N m, dE/dtheta = %.12g N m "
                   "(%.2e of |T|max, allowed 1e-6)\n",
                   omega, 0.01 * k, th * 180.0 / M_PI, T, dE, worst);
            if (!(worst <= 1e-6)) FAIL("Omega = %g: T = %.12g but dE/dtheta = %.12g", omega, T, dE);
            checked_energy = 1;
        }
        prev_T = T;
        prev_th = th;
        prev_flow = flow;
    }
    printf("Omega = %+.2f: %d rest pairs with |T| rising with |theta|; flowing, %d of %d pairs\n", omega, rest_pairs,
           rising_flow, flow_pairs);
    if (!checked_energy) FAIL("Omega = %g: no rest after the second avalanche within 60 s", omega);
    if (!(rest_pairs > 1000)) FAIL("Omega = %g: only %d pairs at rest", omega, rest_pairs);
    if (!(flow_pairs > 50 && rising_flow >= 0.9 * flow_pairs))
        FAIL("Omega = %g: flowing, T follows theta in only %d of %d pairs", omega, rising_flow, flow_pairs);
    free(h);
    drum_free(m);
}

int main(void)
{
    run(0.05);
    run(-0.05);
    return test_done("test_torque_sign");
}
