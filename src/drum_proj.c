/* SPDX-License-Identifier: BSD-2-Clause */
/* The projection stepper: explicit transport with exact Coulomb friction, for the flowing
 * regime while faces arrest (docs/model.md, "The projection stepper").
 *
 * The same semi-discrete model as drum_rhs.c (h in N cells, U on the N-1 inner faces, the
 * pile frame with M2 = sum x_i^2 dx), without any regularisation. A kick of length k at the
 * surface (h, theta), advecting with the velocity field A (U itself, or an extrapolation):
 *   V_j = U_j + k [G (tan(theta) - s_j) - (11/4) A_j (dA/dx)_j],  s_j = (h_j - h_{j-1}) / dx,
 *         G = (5/7) g cos(theta)                 (the balance without friction)
 *   E_j = b k G delta D(U_j) where U_j V_j > 0, else 0   (the explicit part of the wall term)
 *   |V_j| <= k G mu1        -> U_j = 0 exactly: the face sticks (for a face at rest this is
 *                              the static test |tan(theta) - s_j| <= mu1)
 *   otherwise U_j = sgn(V_j) u, u + (1 - b) k G delta D(u) = |V_j| - E_j - k G mu1
 *   and where that has no root, |V_j| - E_j <= k G mu1, the same with b = 0
 * Coulomb friction is the exact projection; the wall term is taken by the theta-method with
 * b = 1/2 at order 2 (the trapezoidal rule) and b = 0 at order 1 (backward Euler). The explicit
 * part, at the kick's start velocity, overshoots where the drag falls off towards rest, so a
 * face that it alone would stop takes backward Euler. That switch is not continuous: just past
 * it the face keeps a few percent of its speed that the trapezoidal rule would have taken
 * (measured: up to 6 % of |U| at |U| ~ 2e-4 m/s, some 75 faces in 60 s of the default scene),
 * which only the arrests see; the avalanche statistics at cfl 0.4 and 0.1 agree to 0.007 %
 * (docs/accuracy.md). D ~ u^(2/5)
 * makes the wall term infinitely stiff at u -> 0, so its new-velocity half must be implicit
 * for a face to come to rest (wall_root solves the face equation). A drift of length dt moves
 * the surface with the fluxes Q_j = U_j D(U_j) of the kick:
 *   h_i -= dt [(Q_{i+1} - Q_i) / dx + x_i F / M2],  theta += dt (Omega - F / M2),  F = dx sum_j Q_j
 * sum_i h_i and sum_i x_i h_i do not change in exact arithmetic (sum x_i = 0 and
 * -sum_i x_i (Q_{i+1} - Q_i) = F / dx), so both invariants hold to round-off.
 *
 * order 1: a kick of dt with A = U and upwind (dA/dx)_j, then a drift (symplectic Euler; the
 * scheme of tools/bench/explicit/explicit_ref). order 2: a half kick, a drift, a half kick
 * (Stormer-Verlet), with (dA/dx)_j the MUSCL difference limited by the monotonized central
 * limiter,
 *   A_j > 0: (A_j - A_{j-1} + (phi_j - phi_{j-1}) / 2) / dx,
 *   A_j < 0: (A_{j+1} - A_j - (phi_{j+1} - phi_j) / 2) / dx,  phi_j = mc(A_j - A_{j-1}, A_{j+1} - A_j)
 * (phi = 0 on the walls), and the limited surface dissipation of drift(). The slope s_j and
 * the flux difference are centred already. Every force is taken by the trapezoidal rule over
 * the step, so that order 2 is second order in time where every face slides
 * (docs/accuracy.md): the slope force at the step's two ends (one per half kick); the wall
 * term in both halves (b = 1/2); the advection at the start velocity in the first half kick
 * and at the extrapolated end velocity 2 U(n+1/2) - U(n) in the second; and the depth D of the
 * drift's fluxes at the step's middle angle (midpoint_depth). The stick-slip events stay first
 * order, and they set the time error of the avalanche statistics. Every expression is written
 * so that the mirrored state (x -> -x, U -> -U, theta -> -theta) goes through the same
 * roundings: the mirror Omega -> -Omega is exact.
 *
 * Time step (the CFL bound): dt = cfl dx / max(c, c_min), c = max_j (11/8)|U_j| +
 * sqrt((11/8)^2 U_j^2 + g cos(theta) D_j), the wave speeds of the (h, U) system, and the drum
 * turns by at most PROJ_MAX_TURN in a step. c is taken from the state the step starts from; a
 * layer that speeds up within the step (out of rest, U = 0 and c = 0) can leave it with
 * c dt > dx, which breaks the bound: such a step is rejected and redone with the end state's
 * speed, up to PROJ_REDO times, then discarded with a logged warning. c_min = 0.1 sqrt(g R)
 * bounds the first step out of rest.
 *
 * The arrest: when a step ends with every face at U = 0 and statically stable (and a face has
 * moved since the release), the pile is at rest. Its faces stopped inside the step, not at its
 * end; the stop time is put where the last face's linear velocity path
 * u_j(tau) = U_j + (tau / k)(V_j - sgn(U_j) k G mu1 - U_j) crosses zero. Without that the stop
 * time is quantised by the step (5 ms in the tail at N = 200, 1 % of an avalanche's duration).
 *
 * The stepper never shortens a step to land on a communication point: it keeps the state
 * at the last step point ts and the step after it (the look-ahead), and the outputs between
 * the two are interpolated linearly (drum_outputs.c). The step sequence is therefore a
 * function of the state alone, and a run is the same for any communication grid, to the bit. */
#include "drum_internal.h"
#include "drum_limiters.h"
#include "drum_root5.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define PROJ_REDO 8
#define PROJ_CMIN_SCALE 0.1  /* c_min = 0.1 sqrt(g R) */
#define PROJ_MAX_TURN 0.01   /* rad: the drum's turn in one step, at most */
#define PROJ_C_ABSURD 1000.0 /* wave speeds past this many sqrt(g R) are refused */

/* The kick's and the drift's loops are written without branches so that they vectorize; on
 * x86-64 a second copy of each is built for AVX2 and chosen when the library loads (an ifunc).
 * Vector lanes round as scalars do, and no fused multiply-add is made (-ffp-contract=off), so
 * both copies give the same bits; the sums whose order matters (F) stay in order.
 * -DDRUM_NO_VECTOR_CLONES builds the plain copy alone, to check that. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) &&                             \
    !defined(DRUM_NO_VECTOR_CLONES)
#define PROJ_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PROJ_VECTOR_CLONES
#endif

/* w = u^(1/5) > 0 of w^5 + b w^2 = r, r > 0, b > 0, by Halley's method. f(w) = w^5 + b w^2 - r
 * is increasing and convex for w > 0, and both r^(1/5) and sqrt(r / b) lie on the right of
 * its root (r^(1/5) is taken to 3e-6 from drum_root5_start; the steps take its error out with
 * the rest). With t = b w^2 / r at w = r^(1/5), r^(1/5) is off by about t / 5. The divisions
 * are the kick's bottleneck, so the steps are counted: for t <= 1/200 (the fast faces) one
 * step of the cubic convergence leaves at most 1e-8 relative in u = w^5, far below what the
 * time step makes of U; for t <= 1/5 two steps reach round-off; otherwise the smaller of the
 * two starts, at most 15 percent off (where w^3 = b), and three steps do. Measured over
 * b in [1e-5, 1] and u in [1e-9, 2] against long double: at most 1.0e-8 in u. */
static inline double halley(double w, double r, double b)
{
    const double w2 = w * w, w3 = w2 * w, w4 = w2 * w2;
    const double f = w4 * w + b * w2 - r;
    const double d1 = 5.0 * w4 + 2.0 * b * w, d2 = 20.0 * w3 + 2.0 * b;
    return w - 2.0 * f * d1 / (2.0 * d1 * d1 - f * d2);
}

static inline double wall_root(double r, double b)
{
    double w = drum_root5_start(r);
    const double bw2 = b * w * w;
    if (bw2 <= 0.005 * r) return halley(w, r, b);
    if (bw2 > 0.2 * r) w = halley(fmin(w, sqrt(r / b)), r, b);
    return halley(halley(w, r, b), r, b);
}

/* The fastest wave speed (11/8)|U| + sqrt((11/8)^2 U^2 + g cos(theta) D(U)) of a face,
 * which grows with |U|: the largest over a field is that of its fastest face. */
static inline double wave_speed(double u_abs, const drum_frame *f, double g)
{
    if (u_abs == 0.0) return 0.0;
    const double a = 1.375 * u_abs;
    return a + sqrt(a * a + g * f->ct * f->dcoef * drum_root5(u_abs * u_abs));
}

/* The wave-speed bound of a velocity field at angle theta. */
static double max_speed(const drum *m, const double *U, const drum_frame *f)
{
    double umax = 0.0;
    for (int j = 1; j < m->c.N; j++) umax = fmax(umax, fabs(U[j]));
    return wave_speed(umax, f, m->c.g);
}

/* The momentum update ("kick") of length dt at the surface (h, theta): U -> Un with the
 * friction projection, advecting with Ua; Wi holds |U|^(1/5) for the explicit half of the
 * trapezoidal wall term, or is NULL for backward Euler; Wo gets |Un|^(1/5), as the face
 * equation found it. Q gets U D(U) of the new velocities and, with_cw, cw their wave
 * speeds (0 where a face sticks), for the drift's dissipation. Returns the largest wave speed;
 * *alpha is the fraction of the kick at which the last face that stuck in it did so, *umin
 * the slowest face after it.
 *
 * The work is done in passes over the faces, each but the last without branches so that it
 * vectorizes (the kick is most of the run time): the explicit forces V and
 * r = |V| - E - k G mu1;
 * one Halley step of the face equation from the fitted start, on every face; the velocities,
 * fluxes and wave speeds from it; then, face by face, the few faces that stuck (their arrest
 * time) or that wall_root takes further, whose values it recomputes the way wall_root does.
 * Every face gets the value the face-by-face loop would give it, to the bit. */
PROJ_VECTOR_CLONES static double kick(drum *m, const drum_frame *f, double dt, const double *restrict h,
                                      const double *restrict U, const double *restrict Ua, const double *restrict Wi,
                                      double *restrict Un, double *restrict Wo, int with_cw, double *alpha,
                                      double *umin_out)
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const double inv_dx = 1.0 / c->dx, adv = 2.75 * inv_dx;
    const double fc = dt * f->G * c->mu1;
    const double bw = dt * f->G * c->delta * f->dcoef;
    /* order 2 takes the wall term by the trapezoidal rule, half at the kick's start (Wi holds
     * |U|^(1/5) there) and half in the face equation; order 1 by backward Euler */
    const double be = Wi ? 0.5 * bw : 0.0, bi = bw - be;
    const double *restrict wsrc = Wi ? Wi : U; /* read, and multiplied by be = 0 without Wi */
    const double dtG = dt * f->G, tt = f->tt, dcoef = f->dcoef;
    const double gc = c->g * f->ct;
    double *restrict phi = m->pj_phi, *restrict Q = m->Qw, *restrict cw = m->Dw;
    double *restrict Vv = m->pj_V, *restrict Rv = m->pj_R, *restrict Fv = m->pj_F;
    const double half = (int)m->p[DRUM_P_order] == 2 ? 0.5 : 0.0;

    phi[0] = phi[N] = 0.0;
    if (half != 0.0)
        for (int j = 1; j < N; j++) phi[j] = drum_mc_limit(Ua[j] - Ua[j - 1], Ua[j + 1] - Ua[j]);
    else
        for (int j = 1; j < N; j++) phi[j] = 0.0;
    /* the explicit forces, face by face, without branches so that the loop vectorizes */
    for (int j = 1; j < N; j++) {
        const double u = U[j], ua = Ua[j], wi = wsrc[j];
        const double dUp = (ua - Ua[j - 1]) + half * (phi[j] - phi[j - 1]);
        const double dUm = (Ua[j + 1] - ua) - half * (phi[j + 1] - phi[j]);
        const double dU = ua > 0.0 ? dUp : ua < 0.0 ? dUm : 0.0;
        const double s = (h[j] - h[j - 1]) * inv_dx;
        const double V = u + (dtG * (tt - s) - dt * adv * ua * dU);
        /* the explicit half of the wall term, where the face keeps its direction (one that
         * turns takes the implicit part alone) */
        const double E = u * V > 0.0 ? be * (wi * wi) : 0.0;
        Vv[j] = V;
        Rv[j] = fabs(V) - (fc + E);
    }
    /* one Halley step from the fitted start, for every face (a placeholder r where it sticks) */
    for (int j = 1; j < N; j++) {
        const double rj = Rv[j];
        const double r = rj > 0.0 ? rj : 1.0;
        const double w0 = drum_root5_start(r);
        Wo[j] = halley(w0, r, bi);
        Fv[j] = bi * w0 * w0 <= 0.005 * r ? 1.0 : -1.0; /* -1: wall_root takes more steps */
    }
    /* the new velocities, fluxes and wave speeds where one step sufficed, again without branches */
    Q[0] = Q[N] = cw[0] = cw[N] = 0.0;
    for (int j = 1; j < N; j++) {
        const double V = Vv[j], r = Rv[j], w = Wo[j];
        const double w2 = w * w, w5 = w2 * w2 * w;
        const double un = V > 0.0 ? w5 : -w5;
        const double D = dcoef * w2; /* D0 |U|^(2/5) */
        const double a = 1.375 * w5, cj = a + sqrt(a * a + gc * D);
        Wo[j] = r <= 0.0 ? 0.0 : w;
        Un[j] = r <= 0.0 ? 0.0 : un;
        Q[j] = r <= 0.0 ? 0.0 : D * un;
        if (with_cw) cw[j] = r <= 0.0 ? 0.0 : cj;
    }
    /* the faces that need more (those wall_root takes further, those that stuck), and the
     * extreme speeds */
    double amax = 0.0, umax = 0.0, umin = INFINITY;
    for (int j = 1; j < N; j++) {
        const double u = U[j], V = Vv[j], r = Rv[j];
        /* Stuck by the explicit half of the wall term alone: that half, taken at the kick's
         * start velocity, overshoots where the drag falls off towards rest (D ~ u^(2/5)).
         * Backward Euler, which cannot overshoot, keeps such a face sliding, as the friction
         * law does. */
        const int implicit_all = r <= 0.0 && fabs(V) - fc > 0.0;
        if (r <= 0.0 && !implicit_all) {
            /* a face that moved and stuck: where its velocity path reached zero */
            if (u != 0.0) {
                const double u1 = u > 0.0 ? V - fc : V + fc;
                const double a = u * u1 <= 0.0 ? u / (u - u1) : 1.0;
                if (a > amax) amax = a;
            }
        } else if (implicit_all || Fv[j] < 0.0) {
            const double w = implicit_all ? wall_root(fabs(V) - fc, bw) : wall_root(r, bi);
            const double w2 = w * w, w5 = w2 * w2 * w;
            const double un = V > 0.0 ? w5 : -w5;
            const double D = dcoef * w2;
            const double a = 1.375 * w5;
            Wo[j] = w;
            Un[j] = un;
            Q[j] = D * un;
            if (with_cw) cw[j] = a + sqrt(a * a + gc * D);
        }
        const double w5 = fabs(Un[j]);
        umax = w5 > umax ? w5 : umax;
        umin = w5 < umin ? w5 : umin;
    }
    Un[0] = Un[N] = 0.0;
    Wo[0] = Wo[N] = 0.0;
    *alpha = amax;
    *umin_out = umin;
    return wave_speed(umax, f, c->g);
}

/* The surface update ("drift") of length dt with the fluxes Q of the last kick:
 * h -> hn, theta -> *thn. With order 2 the flux of each sliding face carries Rusanov
 * dissipation on the jump of the limited reconstructions of h, -(c_j / 2)(h^R - h^L): zero
 * for a linear surface, O(dx^2) where it is smooth, and none at a face that sticks, so that
 * a pile at rest is exactly at rest. Without it the centred surface update leaves grid-scale
 * ripples behind the avalanche's fronts, which the arrest freezes into the deposit; at N =
 * 400 one of them left a face past the Coulomb limit, creeping, and the pile never stopped. */
PROJ_VECTOR_CLONES static void drift(drum *m, double dt, const double *h, double theta, double *hn, double *thn)
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const double inv_dx = 1.0 / c->dx;
    double *Q = m->Qw;
    if ((int)m->p[DRUM_P_order] == 2) {
        const double *cw = m->Dw;
        double *psi = m->pj_psi;
        psi[0] = psi[N - 1] = 0.0;
        for (int i = 1; i < N - 1; i++) psi[i] = drum_minmod(h[i] - h[i - 1], h[i + 1] - h[i]);
        for (int j = 1; j < N; j++)
            if (cw[j] != 0.0) Q[j] -= 0.5 * cw[j] * ((h[j] - h[j - 1]) - 0.5 * (psi[j] + psi[j - 1]));
    }
    /* F in mirror pairs, so that the mirrored state gives -F exactly */
    double F = 0.0;
    for (int j = 1; j < N / 2; j++) F += Q[j] + Q[N - j];
    F += Q[N / 2];
    F *= c->dx;
    const double FM = F / c->M2;
    for (int i = 0; i < N; i++) hn[i] = h[i] - dt * ((Q[i + 1] - Q[i]) * inv_dx + m->x[i] * FM);
    *thn = theta + dt * (m->omega - FM);
}

/* W_j = |U_j|^(1/5), the start of the first half kick's trapezoidal wall term. It is taken
 * from U alone, not kept from the step that made U, so that the state is (h, U, theta) and a
 * restored run continues as the uninterrupted one. */
PROJ_VECTOR_CLONES static void roots(int N, const double *U, double *W)
{
    for (int j = 0; j <= N; j++) {
        const double a = fabs(U[j]);
        const double w = drum_root5(a > 0.0 ? a : 1.0);
        W[j] = a > 0.0 ? w : 0.0;
    }
}

/* The velocity the second half kick advects with: 2 Uh - U, the step's end velocity to first
 * order, so that the advection term is taken by the trapezoidal rule; 0 where the face stuck
 * or where that would turn it. */
PROJ_VECTOR_CLONES static void extrapolate(int N, const double *U, const double *Uh, double *Ue)
{
    for (int j = 0; j <= N; j++) {
        const double e = 2.0 * Uh[j] - U[j];
        Ue[j] = e * Uh[j] > 0.0 ? e : 0.0;
    }
}

/* The drift moves the surface with Q = U D(U, theta) over the whole step, so D belongs at
 * the step's middle: the first half kick made it at the step's start angle. theta at the
 * middle is taken from the fluxes before the drift adds their surface dissipation (which is
 * O(dx^2) of them where the surface is smooth: the estimate was measured within 6e-8 rad of
 * the step's mean angle during an avalanche, 1e-8 of D), and D scales with
 * (cos theta)^(-1/5) (eq. 82), one factor for all faces. */
static void midpoint_depth(drum *m, const drum_frame *f, double dt, double theta)
{
    const int N = m->c.N;
    double *Q = m->Qw;
    /* F in mirror pairs, as in drift() */
    double F = 0.0;
    for (int j = 1; j < N / 2; j++) F += Q[j] + Q[N - j];
    F += Q[N / 2];
    const double th_mid = theta + 0.5 * dt * (m->omega - F * m->c.dx / m->c.M2);
    const double r = pow(cos(th_mid) / f->ct, -0.2);
    for (int j = 1; j < N; j++) Q[j] *= r;
}

/* One step of length dt from (h, U, theta) into (hn, Un, *thn). Order 1: kick, then drift
 * with the new velocities (symplectic Euler). Order 2: half kick, drift, half kick
 * (Stormer-Verlet) with the trapezoidal forces of the header. Returns the largest wave speed the step
 * met; *alpha is the fraction of the step at which its last arrest happened, *moving
 * whether any face moves at the end. */
static double step(drum *m, double dt, const double *h, const double *U, double theta, double *hn, double *Un,
                   double *thn, double *alpha, int *moving)
{
    const drum_frame f = drum_frame_of(&m->c, theta);
    double a1, a2, umin;
    m->pj_evals = drum_count_add(m->pj_evals, 1);
    if ((int)m->p[DRUM_P_order] == 1) {
        const double cmax = kick(m, &f, dt, h, U, U, NULL, Un, m->pj_W0, 0, &a1, &umin);
        drift(m, dt, h, theta, hn, thn);
        *alpha = a1;
        *moving = cmax > 0.0;
        m->pj_umin = umin;
        m->pj_cend = cmax;
        return cmax;
    }
    double *Uh = m->pj_Uh, *W0 = m->pj_W0, *Wh = m->pj_Wh;
    roots(m->c.N, U, W0);
    const double c1 = kick(m, &f, 0.5 * dt, h, U, U, W0, Uh, Wh, 1, &a1, &umin);
    extrapolate(m->c.N, U, Uh, m->pj_Ue);
    midpoint_depth(m, &f, dt, theta);
    drift(m, dt, h, theta, hn, thn);
    const drum_frame f2 = drum_frame_of(&m->c, *thn);
    const double c2 = kick(m, &f2, 0.5 * dt, hn, Uh, m->pj_Ue, Wh, Un, W0, 0, &a2, &umin);
    *alpha = a2 > 0.0 ? 0.5 + 0.5 * a2 : 0.5 * a1;
    *moving = c2 > 0.0;
    m->pj_umin = umin;
    m->pj_cend = c2;
    return fmax(c1, c2);
}

static int statically_stable(const drum *m, const double *h, double theta)
{
    const double tt = tan(theta), inv_dx = 1.0 / m->c.dx;
    for (int j = 1; j < m->c.N; j++)
        if (fabs(tt - (h[j] - h[j - 1]) * inv_dx) > m->c.mu1) return 0;
    return 1;
}

static double cmin_of(const drum *m) { return PROJ_CMIN_SCALE * sqrt(m->c.g * m->c.R); }

void drum_proj_begin(drum *m, int moved)
{
    m->ts = m->t;
    m->pj_valid = 0;
    m->pj_c = NAN;
    m->dwell_t = NAN;
    m->pj_moved = moved;
}

drum_status drum_proj_lookahead(drum *m)
{
    if (m->pj_valid) return DRUM_OK;
    const drum_const *c = &m->c;
    const double cfl = m->p[DRUM_P_cfl];
    /* the stored state's wave speed is known from the step that made it; where it is not (after a
     * release, a switch or a load), it is computed from U, and the state is left as it was */
    double speed = m->pj_c;
    if (isnan(speed)) {
        const drum_frame f = drum_frame_of(c, m->theta);
        speed = max_speed(m, m->U, &f);
    }
    const double cmin = cmin_of(m);
    double dt = cfl * c->dx / fmax(speed, cmin);
    /* the frame's coefficients are frozen over a step: it turns by at most PROJ_MAX_TURN */
    if (fabs(m->omega) * dt > PROJ_MAX_TURN) dt = PROJ_MAX_TURN / fabs(m->omega);
    for (int redo = 0;; redo++) {
        double alpha;
        int moving;
        const double cend = step(m, dt, m->h, m->U, m->theta, m->pj_h, m->pj_U, &m->pj_theta, &alpha, &moving);
        if (!isfinite(m->pj_theta) || !(fabs(m->pj_theta) < 0.5 * M_PI)) {
            drum_logf(m, DRUM_LOG_WARNING,
                      "theta reached 90 deg at t = %.17g s (Omega = %g rad/s): a pile this "
                      "steep is beyond what the model describes",
                      m->ts + dt, m->omega);
            return DRUM_DISCARD;
        }
        /* A step that does not move the clock is no step; nor is one at wave speeds a thousand
         * times the free-fall speed sqrt(g R), which no pile in a drum reaches (loaded states can
         * hold any finite velocity, and their steps would shrink to nothing) */
        const double c_absurd = PROJ_C_ABSURD * sqrt(c->g * c->R);
        if (!(m->ts + dt > m->ts) || !(cend <= c_absurd) || !(speed <= c_absurd)) {
            drum_logf(m, DRUM_LOG_WARNING, "projection step at t = %.17g s: %s (dt = %g s, c = %g m/s)", m->ts,
                      cend <= c_absurd && speed <= c_absurd
                          ? "the CFL bound leaves a step too short to advance the time"
                          : "wave speeds beyond 1000 sqrt(g R), which the model does not describe",
                      dt, fmax(cend, speed));
            return DRUM_DISCARD;
        }
        if (cend * dt <= c->dx) {
            m->pj_dt = dt;
            m->pj_cnext = m->pj_cend;
            /* Rest needs a face to have moved since the release: a pile whose every face holds
             * at the release turns on with the drum, flowing in name, until one gives (a real
             * pile is past the limit there, see drum_advance; a loaded one need not be). */
            m->pj_stop = !moving && m->pj_moved && statically_stable(m, m->pj_h, m->pj_theta);
            m->pj_moves = moving;
            m->pj_alpha = alpha;
            m->pj_valid = 1;
            return DRUM_OK;
        }
        if (redo == PROJ_REDO) {
            drum_logf(m, DRUM_LOG_WARNING,
                      "projection step at t = %.17g s: the CFL bound c dt <= dx still fails "
                      "after %d redone steps (c = %g m/s, dt = %g s, dx = %g m)",
                      m->ts, PROJ_REDO, cend, dt, c->dx);
            return DRUM_DISCARD;
        }
        m->pj_redone = drum_count_add(m->pj_redone, 1);
        dt = cfl * c->dx / cend;
    }
}

/* Takes the look-ahead step: the state moves to ts + dt. */
static void take_step(drum *m)
{
    memcpy(m->h, m->pj_h, sizeof(double) * (size_t)m->c.N);
    memcpy(m->U, m->pj_U, sizeof(double) * (size_t)(m->c.N + 1));
    m->theta = m->pj_theta;
    m->ts += m->pj_dt;
    m->t = m->ts;
    m->pj_valid = 0;
    m->pj_c = m->pj_cnext;
    m->pj_moved = m->pj_moved || m->pj_moves;
    m->pj_steps = drum_count_add(m->pj_steps, 1);
}

/* The look-ahead step ends at rest: the pile froze at ts + alpha dt with the surface it had
 * (the step's U are all 0, so h did not move), and theta turns with the drum from there. */
static void take_stop(drum *m)
{
    const double t_stop = drum_proj_next_time(m);
    memcpy(m->h, m->pj_h, sizeof(double) * (size_t)m->c.N);
    memset(m->U, 0, sizeof(double) * (size_t)(m->c.N + 1));
    m->theta += m->omega * (t_stop - m->ts);
    m->t = m->ts = t_stop;
    m->pj_valid = 0;
    m->pj_steps = drum_count_add(m->pj_steps, 1);
}

drum_status drum_proj_advance(drum *m, double t_end, long *budget, drum_proj_event *ev)
{
    *ev = PROJ_RUNNING;
    while (m->t < t_end) {
        drum_status st = drum_proj_lookahead(m);
        if (st != DRUM_OK) return st;
        const double t_next = drum_proj_next_time(m);
        if (t_next > t_end) {
            m->t = t_end; /* between two steps: the outputs interpolate */
            return DRUM_OK;
        }
        if (*budget <= 0) return DRUM_DISCARD;
        (*budget)--;
        if (m->pj_stop) {
            take_stop(m);
            *ev = PROJ_STOPPED;
            return DRUM_OK;
        }
        take_step(m);
        /* every face sliding, for how long (the auto switch to CVODE) */
        if (!(m->pj_umin >= m->c.u_hi))
            m->dwell_t = NAN;
        else if (isnan(m->dwell_t))
            m->dwell_t = m->t;
        else if (m->t - m->dwell_t >= m->c.dwell) {
            *ev = PROJ_DWELLED;
            return DRUM_OK;
        }
    }
    return DRUM_OK;
}

/* Brings the stored state from ts to t by one step of length t - ts, so that a change of
 * Omega at t acts from t on. Returns 1 if the pile came to rest inside that step: then the
 * state is the rest state at the stop time (m->t moved back to it), which the caller turns
 * into the rest regime and carries to the time it had. */
int drum_proj_settle(drum *m)
{
    if (!(m->t > m->ts)) {
        m->pj_valid = 0;
        return 0;
    }
    const double dt = m->t - m->ts;
    double alpha, th;
    int moving;
    step(m, dt, m->h, m->U, m->theta, m->pj_h, m->pj_U, &th, &alpha, &moving);
    m->pj_dt = dt;
    m->pj_theta = th;
    m->pj_alpha = alpha;
    m->pj_cnext = m->pj_cend;
    m->pj_moves = moving;
    if (!moving && m->pj_moved && statically_stable(m, m->pj_h, th)) {
        take_stop(m);
        return 1;
    }
    const double t_now = m->t;
    take_step(m);
    m->t = m->ts = t_now;
    return 0;
}
