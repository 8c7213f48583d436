/* SPDX-License-Identifier: BSD-2-Clause */
/* Method-of-lines right-hand side of docs/model.md section 2 (the report's eqs. 82, 84, 85 in
 * the frame that turns with the pile), its banded Jacobian and the stop root function.
 *
 * Discretisation (flux form, exactly conservative), written for g = h - x theta (see
 * drum_internal.h for why):
 *   dg_i/dt = -(Q_{i+1} - Q_i) / dx - x_i Omega
 *   dU_j/dt = G [tan(theta) - s_j - sigma(U_j) (mu1 + delta D_j)] - (11/4) U_j (dU/dx)_upwind
 *   s_j     = (h_j - h_{j-1}) / dx = (g_j - g_{j-1}) / dx + theta
 *   theta   = -(dx / M2) sum_i x_i g_i,   M2 = sum_i x_i^2 dx,   G = (5/7) g cos(theta)
 * which is docs/model.md's pile-frame system with d(theta)/dt = Omega - F / M2, F = dx sum_j Q_j.
 * docs/model.md writes 2R^3/3 for M2; the two differ by R dx^2 / 6, and only the discrete M2
 * keeps the least-squares line of the discrete surface at slope theta.
 *
 * The driving slope s_j is the same one the static test of the stop root uses (docs/model.md
 * numerical notes), so a pile the root calls static is a discrete equilibrium of the exact
 * Coulomb law.
 *
 * Regularisation (docs/model.md section 2, "an implicit solver may regularise"): with
 * eps = u_reg,
 *   sgn(U)  -> sigma(U / eps), sigma(u) = (15u - 10u^3 + 3u^5) / 8 for |u| < 1, sign(u)
 *              beyond: C^2, and exactly +-1 for |U| >= eps, so a face below the Coulomb
 *              limit creeps at less than eps and the stop threshold 2 eps is always met;
 *   |U|^(2/5) -> (U^2 + eps^2)^(1/5), relative change below (eps/U)^2 / 5 where U >> eps. */
#include "drum_internal.h"
#include "drum_root5.h"

#include <math.h>

double drum_D(const drum_frame *f, const drum_const *c, double U)
{
    return f->dcoef * drum_root5(U * U + c->eps * c->eps);
}

/* Summed in mirror pairs (x_{N-1-i} = -x_i exactly), so that the mirrored state gives
 * exactly -theta: Omega -> -Omega then mirrors the whole discrete solution to round-off
 * (docs/model.md section 5, fact 5), not just to the solver tolerance. */
double drum_theta_of(const drum *m, const double *Y)
{
    const int N = m->c.N;
    double s = 0.0;
    for (int i = 0; i < N / 2; i++) s += m->x[i] * (Y[IDX_G(i)] - Y[IDX_G(N - 1 - i)]);
    return -s * m->c.dx / m->c.M2;
}

void drum_pile_to_solver(drum *m)
{
    double *Y = N_VGetArrayPointer(m->y);
    for (int i = 0; i < m->c.N; i++) Y[IDX_G(i)] = m->h[i] - m->x[i] * m->theta;
    for (int j = 1; j < m->c.N; j++) Y[IDX_U(j)] = m->U[j];
}

void drum_solver_to_pile(drum *m)
{
    const double *Y = N_VGetArrayPointer(m->y);
    m->theta = drum_theta_of(m, Y);
    for (int i = 0; i < m->c.N; i++) m->h[i] = Y[IDX_G(i)] + m->x[i] * m->theta;
    for (int j = 1; j < m->c.N; j++) m->U[j] = Y[IDX_U(j)];
}

/* Puts the pile back on integral(h dx) = 0 when it comes to rest. CVODE's unknowns g_i =
 * h_i - x_i theta carry the tilt, |g| up to R theta ~ 0.09 m (ulp 1.4e-17 m), and at the end
 * of a step zn[0] + acor drops every correction below half an ulp of g whole. In each
 * avalanche a quarter (flowing) to two thirds (tail) of the corrections on the deposit side
 * are that small and of one sign, while the compensating ones near the centre, where g ~ h is
 * fine-grained, are kept: sum g loses the dropped part, the same way in every avalanche,
 * about -7 ulp(R^2) of mass per avalanche at the defaults. In h the same correction is
 * resolved to about 1e-19 m, so one shift here removes the defect instead of letting it add
 * up over the avalanches. The shift is uniform, so integral(x h dx) and theta do not move
 * beyond the rounding of each h_i, and it is summed in mirror pairs, so a mirrored pile
 * gets the same shift. */
void drum_remove_mass_defect(drum *m)
{
    const int N = m->c.N;
    double s = 0.0;
    for (int i = 0; i < N / 2; i++) s += m->h[i] + m->h[N - 1 - i];
    const double shift = s / N;
    for (int i = 0; i < N; i++) m->h[i] -= shift;
}

double drum_total_flux(const drum *m, const double *U, const drum_frame *f)
{
    const drum_const *c = &m->c;
    const double dcoef = f->dcoef;
    const double eps2 = c->eps * c->eps;
    double sum = 0.0;
    for (int j = 1; j < c->N; j++) sum += U[j] * dcoef * drum_root5(U[j] * U[j] + eps2);
    return sum * c->dx;
}

int drum_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    drum *m = user;
    const drum_const *c = &m->c;
    const int N = c->N;
    const double *Y = N_VGetArrayPointer(y);
    double *Yd = N_VGetArrayPointer(ydot);
    const double theta = drum_theta_of(m, Y);
    /* With a non-finite state (a step too long) a recoverable failure makes CVODE try a shorter
     * step. Past 90 deg (an absurd drum rate) the model has no meaning, and a shorter step does
     * not help: theta runs into 90 deg, CVODE shrinks its steps below an ulp of t, and it took
     * all max_steps steps so (500000, 17 s of one fmi2DoStep at N = 200 and Omega = 1000 rad/s)
     * before the discard. An unrecoverable failure ends the CVode call at once, as the same
     * discard (drum_solver.c: CV_RHSFUNC_FAIL is recoverable at the FMU's level). */
    if (isnan(theta)) return 1;
    if (!(fabs(theta) < 0.5 * M_PI)) {
        drum_logf(m, DRUM_LOG_WARNING,
                  "theta reached 90 deg at t = %.17g s (Omega = %g rad/s): a pile this "
                  "steep is beyond what the model describes",
                  t, m->omega);
        return -1;
    }
    const drum_frame f = drum_frame_of(c, theta);
    const double drive = f.tt - theta; /* tan(theta) - s_j = drive - (g_j - g_{j-1}) / dx */
    const double dcoef = f.dcoef;
    const double eps2 = c->eps * c->eps;
    const double inv_dx = 1.0 / c->dx;
    const double G = f.G;
    const double inv_eps = 1.0 / c->eps;
    const double adv = 2.75 * inv_dx;
    double *Q = m->Qw;

    /* The depths first, in a loop of their own: the fifth roots are long, independent
     * chains that overlap there; the momentum loop then reads them. */
    double *D = m->Dw;
    Q[0] = Q[N] = 0.0;
    for (int j = 1; j < N; j++) {
        const double U = Y[IDX_U(j)];
        D[j] = dcoef * drum_root5(U * U + eps2);
        Q[j] = U * D[j];
    }
    for (int j = 1; j < N; j++) {
        const double U = Y[IDX_U(j)];
        double ds;
        const double s = sigma_reg(U * inv_eps, &ds);
        const double Ul = (j > 1) ? Y[IDX_U(j - 1)] : 0.0;
        const double Ur = (j < N - 1) ? Y[IDX_U(j + 1)] : 0.0;
        const double dU = (U > 0.0) ? (U - Ul) : (Ur - U); /* upwind difference, times dx */
        const double slope = (Y[IDX_G(j)] - Y[IDX_G(j - 1)]) * inv_dx;
        Yd[IDX_U(j)] = G * (drive - slope - s * (c->mu1 + c->delta * D[j])) - adv * U * dU;
    }
    for (int i = 0; i < N; i++) Yd[IDX_G(i)] = -(Q[i + 1] - Q[i]) * inv_dx - m->x[i] * m->omega;
    return 0;
}

/* Banded Jacobian. Left out on purpose: the dependence on theta, which is a linear
 * function of all g (a rank-one term d f/d theta (d theta/d g)^T). theta enters through
 * cos, tan and the slope offset; per column its size is about
 * G tan^2(theta) dx |x_k| / M2 ~ 0.1 /s, against the friction stiffness
 * G mu1 sigma'(0) / eps ~ 1e5 /s on the diagonal. Leaving it out changes no solution,
 * only the Newton convergence rate; the invariants do not depend on it (see
 * drum_internal.h). The study variant VAR_BAND_EXACT adds it (src/study/drum_variants.c);
 * docs/accuracy.md compares the two. */
int drum_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t;
    (void)fy;
    (void)t1;
    (void)t2;
    (void)t3;
    drum *m = user;
    const drum_const *c = &m->c;
    const int N = c->N;
    const double *Y = N_VGetArrayPointer(y);
    const drum_frame f = drum_frame_of(c, drum_theta_of(m, Y));
    const double inv_dx = 1.0 / c->dx;
    const double G = f.G;
    const double inv_eps = 1.0 / c->eps;
    const double adv = 2.75 * inv_dx;
    const double eps2 = c->eps * c->eps;
    const double dcoef = f.dcoef;

    SUNMatZero(J);
    for (int j = 1; j < N; j++) {
        const double U = Y[IDX_U(j)];
        const double r = U * U + eps2;
        const double D = dcoef * drum_root5(r);
        const double dD = 0.4 * D * U / r; /* dD/dU */
        const double dQ = D + U * dD;      /* dQ/dU */
        const int col = IDX_U(j);
        /* continuity rows of the two cells beside face j */
        SM_ELEMENT_B(J, IDX_G(j - 1), col) = -dQ * inv_dx;
        SM_ELEMENT_B(J, IDX_G(j), col) = dQ * inv_dx;
        /* momentum row of face j */
        double ds;
        const double s = sigma_reg(U * inv_eps, &ds);
        const double Ul = (j > 1) ? Y[IDX_U(j - 1)] : 0.0;
        const double Ur = (j < N - 1) ? Y[IDX_U(j + 1)] : 0.0;
        double diag = -G * (ds * inv_eps * (c->mu1 + c->delta * D) + s * c->delta * dD);
        /* At U = 0 exactly (every face at a release) the upwind side is undecided; no
         * advection entry keeps the Newton matrix mirror-symmetric, so Omega -> -Omega
         * mirrors the Newton iterates too, not only the converged solution. */
        if (U > 0.0) {
            diag -= adv * (2.0 * U - Ul);
            if (j > 1) SM_ELEMENT_B(J, col, IDX_U(j - 1)) = adv * U;
        } else if (U < 0.0) {
            diag -= adv * (Ur - 2.0 * U);
            if (j < N - 1) SM_ELEMENT_B(J, col, IDX_U(j + 1)) = -adv * U;
        }
        SM_ELEMENT_B(J, col, col) = diag;
        SM_ELEMENT_B(J, col, IDX_G(j)) = -G * inv_dx;
        SM_ELEMENT_B(J, col, IDX_G(j - 1)) = G * inv_dx;
    }
    if (m->study && m->study->jac_extra) m->study->jac_extra(m, Y);
    return 0;
}

/* Two roots. The first: positive once every face is slower than u_stop AND every face passes the
 * static Coulomb test abs(tan(theta) - s_j) <= mu1 (docs/model.md section 2: "every face at
 * rest"). Its rise through zero ends the avalanche. */
int drum_root(sunrealtype t, N_Vector y, sunrealtype *g, void *user)
{
    (void)t;
    drum *m = user;
    const drum_const *c = &m->c;
    const int N = c->N;
    const double *Y = N_VGetArrayPointer(y);
    const double theta = drum_theta_of(m, Y);
    const double drive = drum_frame_of(c, theta).tt - theta;
    const double inv_dx = 1.0 / c->dx;
    double umax = 0.0, amax = 0.0, umin = INFINITY;
    for (int j = 1; j < N; j++) {
        const double U = fabs(Y[IDX_U(j)]);
        const double a = fabs(drive - (Y[IDX_G(j)] - Y[IDX_G(j - 1)]) * inv_dx);
        if (U > umax) umax = U;
        if (U < umin) umin = U;
        if (a > amax) amax = a;
    }
    const double g_vel = (c->u_stop - umax) / c->u_stop;
    const double g_static = (c->mu1 - amax) / c->mu1;
    g[0] = g_vel < g_static ? g_vel : g_static;
    /* auto: the slowest face falls below u_lo, an arrest is coming (drum.c) */
    g[1] = (int)m->p[DRUM_P_solver] == DRUM_SOLVER_AUTO ? (umin - c->u_lo) / c->u_lo : 1.0;
    return 0;
}
