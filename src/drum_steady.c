/* SPDX-License-Identifier: BSD-2-Clause */
/* Steady continuous flow of the discrete model, for start = steady (docs/model.md, "Starting in
 * steady flow"): the state that the time integration of the flowing regime converges to at a
 * constant Omega, built from the discrete equations themselves rather than by integrating.
 *
 * In a steady state dh_i/dt = 0 and d(theta)/dt = 0 (docs/model.md section 3) fix the fluxes
 * outright: F = Omega M2 and Q_{j+1} - Q_j = -x_j Omega dx, so with Q_0 = 0
 *     Q*_j = -Omega dx sum_{i<j} x_i            (eq. 62 on the grid; Q*_N = 0 as sum x_i = 0).
 * Each face's flux is U_j D(U_j) (minus the surface dissipation of the order-2 projection
 * stepper, below), which is monotone in U_j: that gives U_j. dU_j/dt = 0 then gives each slope
 *     s_j = tan(theta) - sgn(U_j) (mu1 + delta D(U_j)) - (11/4) U_j (dU/dx)_j / G,
 * the surface follows by summing the slopes, with integral(h dx) = 0 fixing its constant, and the
 * last condition, integral(x h dx) = 0 (theta is the least-squares angle), is one equation in
 * theta alone: Phi(theta) = sum_i x_i h_i dx = 0, solved by a bracketed secant (Illinois).
 *
 * The discrete equations are those of the integrator that carries continuous flow in the long
 * run: with solver = auto or cvode, CVODE's (drum_rhs.c: upwind advection, the regularised sign
 * and depth); with solver = projection, the stepper's (drum_proj.c: exact Coulomb law and depth,
 * upwind advection at order 1; MUSCL advection with the slopes of drum_limiters.h and the
 * Rusanov surface dissipation at order 2).
 * The dissipation -(c_j / 2)(h^R - h^L) enters the face flux, so at order 2 the flux condition
 * couples U to h: an outer fixed-point iteration takes the dissipation of the last surface
 * (it is O(dx^2) of the flux where the surface is smooth), with Anderson mixing.
 * Cost: O(N) per evaluation of Phi, at most STEADY_ROOT_ITERS of them per outer round and
 * STEADY_OUTER rounds (measured with the MC slopes, N = 50, 200 and 1600: it settles at 0.3, 1 and
 * 2 rad/s; at 5 rad/s and N = 200 it does not, and the start is refused with a logged error). */
#include "drum_internal.h"
#include "drum_limiters.h"
#include "drum_root5.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define STEADY_ROOT_ITERS 200
#define STEADY_OUTER 300
#define THETA_EDGE 1.5 /* rad: the bracket of theta, 86 deg either way */

typedef struct {
    int regularised; /* CVODE's sign and depth (drum_rhs.c) */
    int muscl;       /* MUSCL advection (drum_proj.c, order 2) */
    int dissipation; /* the Rusanov surface flux (drum_proj.c, order 2) */
} scheme;

/* U with U D(U) = a at the frame f: exact D = dcoef |U|^(2/5) in closed form; the regularised
 * D = dcoef (U^2 + eps^2)^(1/5) by Newton from the exact root, which lies on the far side
 * (the regularised flux is the larger), with bisection as a guard. */
static double U_of_flux(double a, const drum_frame *f, double eps, int regularised)
{
    if (a == 0.0) return 0.0;
    const double aa = fabs(a);
    double u = pow(aa / f->dcoef, 1.0 / 1.4);
    if (regularised) {
        double lo = 0.0, hi = u;
        for (int k = 0; k < 100; k++) {
            const double r = u * u + eps * eps;
            const double D = f->dcoef * drum_root5(r);
            const double g = u * D - aa;
            if (g > 0.0)
                hi = u;
            else
                lo = u;
            const double dg = D * (1.0 + 0.4 * u * u / r);
            double un = u - g / dg;
            if (!(un > lo && un < hi)) un = 0.5 * (lo + hi);
            if (fabs(un - u) <= 1e-16 * u) {
                u = un;
                break;
            }
            u = un;
        }
    }
    return a > 0.0 ? u : -u;
}

static double depth_of(double u, const drum_frame *f, double eps, int regularised)
{
    return regularised ? f->dcoef * drum_root5(u * u + eps * eps) : f->dcoef * pow(fabs(u), 0.4);
}

/* The steady U and h at theta for the face targets a[] (the fluxes U D(U) must carry); returns
 * Phi(theta) = sum_i x_i h_i dx. */
static double surface_at(drum *m, const scheme *sc, double theta, const double *a, double *U, double *h)
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const drum_frame f = drum_frame_of(c, theta);
    U[0] = U[N] = 0.0;
    for (int j = 1; j < N; j++) U[j] = U_of_flux(a[j], &f, c->eps, sc->regularised);
    double *phi = m->pj_phi;
    phi[0] = phi[N] = 0.0;
    if (sc->muscl)
        for (int j = 1; j < N; j++) phi[j] = drum_mc_limit(U[j] - U[j - 1], U[j + 1] - U[j]);
    const double adv = 2.75 / c->dx;
    double sum = 0.0;
    h[0] = 0.0;
    for (int j = 1; j < N; j++) {
        const double u = U[j];
        double dU = 0.0;
        if (u > 0.0)
            dU = (u - U[j - 1]) + (sc->muscl ? 0.5 * (phi[j] - phi[j - 1]) : 0.0);
        else if (u < 0.0)
            dU = (U[j + 1] - u) - (sc->muscl ? 0.5 * (phi[j + 1] - phi[j]) : 0.0);
        double sg;
        if (sc->regularised) {
            double ds;
            sg = sigma_reg(u / c->eps, &ds);
        } else {
            sg = u > 0.0 ? 1.0 : u < 0.0 ? -1.0 : 0.0;
        }
        const double D = depth_of(u, &f, c->eps, sc->regularised);
        const double s = f.tt - sg * (c->mu1 + c->delta * D) - adv * u * dU / f.G;
        h[j] = h[j - 1] + c->dx * s;
        sum += h[j];
    }
    const double mean = sum / N;
    double Phi = 0.0;
    for (int i = 0; i < N; i++) {
        h[i] -= mean;
        Phi += m->x[i] * h[i];
    }
    return Phi * c->dx;
}

/* The root of Phi in theta for fixed targets a[]: 0, or -1 when Phi has no sign change in the
 * bracket (no steady state with theta inside +-THETA_EDGE). */
static int theta_root(drum *m, const scheme *sc, const double *a, double *U, double *h, double *theta)
{
    double lo = -THETA_EDGE, hi = THETA_EDGE;
    double flo = surface_at(m, sc, lo, a, U, h), fhi = surface_at(m, sc, hi, a, U, h);
    if (!(flo < 0.0 && fhi > 0.0)) return -1;
    int side = 0;
    double x = *theta;
    for (int k = 0; k < STEADY_ROOT_ITERS; k++) {
        /* Illinois: the secant point, the retained end's value halved after two steps on one side */
        x = hi - fhi * (hi - lo) / (fhi - flo);
        if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
        const double fx = surface_at(m, sc, x, a, U, h);
        if (fx == 0.0 || hi - lo <= 4.0 * 0x1p-53 * fabs(x)) break;
        if (fx < 0.0) {
            lo = x;
            flo = fx;
            if (side == -1) fhi *= 0.5;
            side = -1;
        } else {
            hi = x;
            fhi = fx;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
    }
    *theta = x;
    surface_at(m, sc, x, a, U, h);
    return 0;
}

drum_status drum_steady_state(drum *m, double omega, double *umin_out)
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const int solver = (int)m->p[DRUM_P_solver];
    scheme sc = {solver != DRUM_SOLVER_PROJECTION, 0, 0};
    if (!sc.regularised && (int)m->p[DRUM_P_order] == 2) sc.muscl = sc.dissipation = 1;
    double *a = malloc(sizeof(double) * (size_t)(N + 1));
    double *Qs = malloc(sizeof(double) * (size_t)(N + 1));
    /* the last round's targets and their image, for the Anderson step (below) */
    double *ga = malloc(sizeof(double) * (size_t)(N + 1));
    double *ap = malloc(sizeof(double) * (size_t)(N + 1));
    double *gp = malloc(sizeof(double) * (size_t)(N + 1));
    double *h = malloc(sizeof(double) * (size_t)N);
    double *U = malloc(sizeof(double) * (size_t)(N + 1));
    drum_status st = DRUM_OK;
    if (!a || !Qs || !h || !U || !ga || !ap || !gp) {
        drum_logf(m, DRUM_LOG_ERROR, "start = steady: out of memory for N = %d cells", N);
        st = DRUM_ERROR;
        goto done;
    }
    Qs[0] = 0.0;
    for (int j = 1; j <= N; j++) Qs[j] = Qs[j - 1] - omega * c->dx * m->x[j - 1];
    Qs[N] = 0.0;
    memcpy(a, Qs, sizeof(double) * (size_t)(N + 1));
    double theta = 0.0, change = INFINITY;
    int rounds = 0;
    for (; rounds < (sc.dissipation ? STEADY_OUTER : 1); rounds++) {
        if (theta_root(m, &sc, a, U, h, &theta) != 0) {
            drum_logf(m, DRUM_LOG_ERROR,
                      "start = steady: no steady continuous flow at Omega = %g rad/s: its "
                      "least-squares angle would lie beyond %g deg",
                      omega, THETA_EDGE * 180.0 / M_PI);
            st = DRUM_ERROR;
            goto done;
        }
        if (!sc.dissipation) break;
        /* the face targets that carry the dissipation of this surface (drum_proj.c, drift) */
        const drum_frame f = drum_frame_of(c, theta);
        double *psi = m->pj_psi;
        psi[0] = psi[N - 1] = 0.0;
        for (int i = 1; i < N - 1; i++) psi[i] = drum_minmod(h[i] - h[i - 1], h[i + 1] - h[i]);
        change = 0.0;
        for (int j = 1; j < N; j++) {
            const double w = fabs(U[j]), D = f.dcoef * pow(w, 0.4), q = 1.375 * w;
            const double cw = w > 0.0 ? q + sqrt(q * q + c->g * f.ct * D) : 0.0;
            ga[j] = Qs[j] + 0.5 * cw * ((h[j] - h[j - 1]) - 0.5 * (psi[j] + psi[j - 1]));
            change = fmax(change, fabs(ga[j] - a[j]) / fabs(Qs[j]));
        }
        if (change <= 1e-14) break;
        /* The plain iteration a <- G(a) contracts by 0.6 a round at Omega = 0.3 rad/s and not
         * at all from about 1 rad/s (N = 50 to 200, measured). Anderson mixing of depth one
         * takes the combination of the last two images whose residual G(a) - a is least:
         * a <- G(a) - gamma (G(a) - G(a_prev)), gamma = <r, r - r_prev> / |r - r_prev|^2.
         * The sums run in mirror pairs, so that they add nothing to the steady state's
         * asymmetry under -Omega, which the running sums of the fluxes and the root search
         * leave at rounding (theta(0.3) + theta(-0.3) is 1e-16 rad at N = 50 and 100). */
        double gamma = 0.0;
        if (rounds > 0) {
            double num = 0.0, den = 0.0;
            for (int j = 1; j <= N / 2; j++) {
                const int k = N - j;
                const double rj = ga[j] - a[j], dj = rj - (gp[j] - ap[j]);
                const double rk = ga[k] - a[k], dk = rk - (gp[k] - ap[k]);
                num += j == k ? rj * dj : rj * dj + rk * dk;
                den += j == k ? dj * dj : dj * dj + dk * dk;
            }
            gamma = den > 0.0 ? num / den : 0.0;
        }
        for (int j = 1; j < N; j++) {
            const double next = ga[j] - gamma * (ga[j] - gp[j]);
            ap[j] = a[j];
            gp[j] = ga[j];
            a[j] = rounds > 0 ? next : ga[j];
        }
    }
    if (sc.dissipation && !(change <= 1e-14)) {
        drum_logf(m, DRUM_LOG_ERROR,
                  "start = steady: the surface dissipation's fixed point did not settle at "
                  "Omega = %g rad/s (last relative change of a face flux %.3g after %d rounds)",
                  omega, change, rounds);
        st = DRUM_ERROR;
        goto done;
    }
    double umin = INFINITY;
    for (int j = 1; j < N; j++) umin = fmin(umin, fabs(U[j]));
    *umin_out = umin;
    memcpy(m->h, h, sizeof(double) * (size_t)N);
    memcpy(m->U, U, sizeof(double) * (size_t)(N + 1));
    m->theta = theta;
done:
    free(a);
    free(Qs);
    free(ga);
    free(ap);
    free(gp);
    free(h);
    free(U);
    return st;
}
