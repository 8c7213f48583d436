/* SPDX-License-Identifier: BSD-2-Clause */
/* explicit_ref: an independent solution of the same semi-discrete model as src/ (docs/model.md
 * section 2; same grid: h in N cells, U on the N-1 inner faces, Q = 0 at the walls, the
 * pile frame with M2 = sum x_i^2 dx), by a method of another kind: fixed-step, explicit,
 * with EXACT per-face Coulomb friction (no regularisation, no threshold) and the
 * unregularised D(U) = (35 |U| / (4 K))^(2/5). No CVODE: only drum_param_table and
 * drum_params_default come from drum_model.
 *
 * One step of length dt from (h, U, theta), symplectic-Euler order (U first, then h with the
 * new U); first order in time:
 *   a_j = G (tan(theta) - s_j) - (11/4) U_j (dU/dx)_upwind,   s_j = (h_j - h_{j-1}) / dx,
 *   V_j = U_j + dt a_j                       (explicit balance without friction)
 *   stick-slip projection (backward Euler of the friction law, the standard one):
 *     |V_j| <= dt G mu1                      -> U_j = 0 exactly (stick; for a face at rest
 *                                               this is the static test |tan(theta) - s_j| <= mu1)
 *     otherwise U_j = sgn(V_j) u,  u + dt G delta D(u) = |V_j| - dt G mu1
 *   The wall friction delta D(U) is part of the same projection (solved per face: with
 *   w = u^(1/5) it is w^5 + b w^2 = r, Newton from the right, monotone), because D ~ U^(2/5)
 *   makes it infinitely stiff at U -> 0; wall=0 takes it explicitly into a_j instead, and
 *   then a face that would change sign sticks.
 *   Q_j = U_j D(U_j),  F = dx sum Q_j,
 *   h_i += -dt [(Q_{i+1} - Q_i) / dx + x_i F / M2],   theta += dt (Omega - F / M2).
 * Both invariants (sum h = 0, sum x h = 0) hold to round-off: sum x_i = 0 exactly and
 * -sum_i x_i (Q_{i+1} - Q_i) = dx sum_j Q_j.
 * Time step: dt = cfl dx / max(c, cmin), c = max_j (11/8)|U_j| + sqrt((11/8)^2 U_j^2 + g cos(theta) D_j)
 * (docs/model.md's wave speeds), cmin = 0.1 sqrt(g R) so that the first step out of rest (U = 0,
 * c = 0) is bounded, and a step is redone with the end state's bound when that state
 * breaks CFL 1 (the layer speeds up within one step out of rest); or dt=VALUE fixed. Steps
 * are shortened only to land on the sampling grid and on input switches. steps counts the
 * accepted steps (a redone step costs one more flux evaluation; stderr reports how many).
 * Rest: after a step in which every face is at U = 0 and passes the static test at the new
 * theta, the pile is at rest (theta_stop = theta); at rest theta advances by Omega dt exactly
 * and releases at max(theta_start, atan(mu1 + min slope)) for Omega > 0 (mirrored for
 * Omega < 0), the rule of src/drum.c.
 * Prints drum_bench's key=value line (steps = rhs = flux evaluations, jac = 0); see
 * bench_report.h. Usage: explicit_ref [T=600] [h=0.01] [Omega=0.02] [cfl=0.4] [dt=0]
 *        [cmin=...] [wall=1] [Omega2=.. switch=..] [series=FILE] [NAME=VALUE parameters] */
#include "bench_report.h"

typedef struct {
    int N;
    double R, dx, M2, mu1, delta, g, W, rho_b, theta_start, Dc0;
    double *x, *h, *U, *Un, *Q, *h0, *U0;
    double t, theta, omega;
    int flowing;
    double rel_pos, rel_neg;
    long avalanches, steps, redone;
    double theta_stop;
    double cfl, dt_fixed, cmin;
    int wall_implicit;
} ex;

static double D_of(const ex *m, double dcoef, double U)
{
    (void)m;
    return U == 0.0 ? 0.0 : dcoef * pow(fabs(U), 0.4);
}

static void release_angles(ex *m)
{
    double smin = INFINITY, smax = -INFINITY;
    for (int j = 1; j < m->N; j++) {
        const double s = (m->h[j] - m->h[j - 1]) / m->dx;
        if (s < smin) smin = s;
        if (s > smax) smax = s;
    }
    m->rel_pos = fmax(m->theta_start, atan(m->mu1 + smin));
    m->rel_neg = fmin(-m->theta_start, atan(smax - m->mu1));
}

static int is_static(const ex *m)
{
    const double tt = tan(m->theta);
    for (int j = 1; j < m->N; j++)
        if (fabs(tt - (m->h[j] - m->h[j - 1]) / m->dx) > m->mu1) return 0;
    return 1;
}

/* u > 0 with u + b u^(2/5) = r, r > 0: w = u^(1/5), f(w) = w^5 + b w^2 - r convex and
 * increasing for w > 0, f(r^(1/5)) >= 0, so Newton from there decreases monotonically. */
static double solve_wall(double r, double b)
{
    if (b == 0.0) return r;
    double w = pow(r, 0.2);
    for (int it = 0; it < 60; it++) {
        const double w2 = w * w, w4 = w2 * w2;
        const double f = w4 * w + b * w2 - r;
        const double dw = f / (5.0 * w4 + 2.0 * b * w);
        w -= dw;
        if (!(dw > 1e-15 * w)) break;
    }
    if (w < 0.0) w = 0.0;
    const double w2 = w * w;
    return w2 * w2 * w;
}

static double max_speed(const ex *m, double ct, double dcoef)
{
    double c = 0.0;
    for (int j = 1; j < m->N; j++) {
        const double a = 1.375 * fabs(m->U[j]);
        if (m->U[j] == 0.0) continue;
        const double cj = a + sqrt(a * a + m->g * ct * D_of(m, dcoef, m->U[j]));
        if (cj > c) c = cj;
    }
    return c;
}

static void step(ex *m, double dt)
{
    const int N = m->N;
    const double ct = cos(m->theta), tt = tan(m->theta);
    const double G = (5.0 / 7.0) * m->g * ct;
    const double dcoef = m->Dc0 * pow(ct, -0.2);
    const double inv_dx = 1.0 / m->dx, adv = 2.75 * inv_dx;
    const double fc = dt * G * m->mu1, bw = dt * G * m->delta * dcoef;
    double *U = m->U, *Un = m->Un, *Q = m->Q;
    for (int j = 1; j < N; j++) {
        const double u = U[j];
        const double Ul = U[j - 1], Ur = U[j + 1]; /* U[0] = U[N] = 0: walls */
        const double dU = (u > 0.0) ? (u - Ul) : (Ur - u);
        double a = G * (tt - (m->h[j] - m->h[j - 1]) * inv_dx) - adv * u * dU;
        if (!m->wall_implicit && u != 0.0) a -= G * m->delta * D_of(m, dcoef, u) * (u > 0.0 ? 1.0 : -1.0);
        const double V = u + dt * a;
        const double r = fabs(V) - fc;
        double un;
        if (r <= 0.0)
            un = 0.0;
        else {
            un = m->wall_implicit ? solve_wall(r, bw) : r;
            if (V < 0.0) un = -un;
            if (!m->wall_implicit && u != 0.0 && un * u < 0.0) un = 0.0; /* would reverse: stick */
        }
        Un[j] = un;
    }
    double F = 0.0;
    Q[0] = Q[N] = 0.0;
    for (int j = 1; j < N; j++) {
        U[j] = Un[j];
        Q[j] = Un[j] * D_of(m, dcoef, Un[j]);
        F += Q[j];
    }
    F *= m->dx;
    const double FM = F / m->M2;
    for (int i = 0; i < N; i++) m->h[i] -= dt * ((Q[i + 1] - Q[i]) * inv_dx + m->x[i] * FM);
    m->theta += dt * (m->omega - FM);
    m->t += dt;
    m->steps++;
}

static void enter_rest(ex *m)
{
    for (int j = 0; j <= m->N; j++) m->U[j] = 0.0;
    m->flowing = 0;
    m->theta_stop = m->theta;
    release_angles(m);
    br_stop(m->t, m->theta);
}

static int ex_advance(void *ctx, double t_end)
{
    ex *m = ctx;
    while (m->t < t_end) {
        if (!m->flowing) {
            const double w = m->omega;
            const double target = w > 0.0 ? m->rel_pos : m->rel_neg;
            const double t_rel = (w != 0.0) ? m->t + (target - m->theta) / w : INFINITY;
            if (!(t_rel < t_end)) {
                m->theta += w * (t_end - m->t);
                m->t = t_end;
                break;
            }
            if (t_rel > m->t) {
                m->theta = target;
                m->t = t_rel;
            }
            m->flowing = 1;
            m->avalanches++;
            br_release(m->t, m->theta);
            continue;
        }
        double dt;
        if (m->dt_fixed > 0.0)
            dt = m->dt_fixed;
        else {
            const double ct = cos(m->theta);
            const double c = max_speed(m, ct, m->Dc0 * pow(ct, -0.2));
            dt = m->cfl * m->dx / fmax(c, m->cmin);
        }
        const double left = t_end - m->t;
        if (dt >= left * (1.0 - 1e-12)) dt = left;
        if (m->dt_fixed > 0.0)
            step(m, dt);
        else {
            /* The speed bound is taken at the start of the step; out of rest (U = 0) the layer
             * speeds up within one step, so a step whose end state breaks CFL 1 is redone
             * with the end state's bound. */
            memcpy(m->h0, m->h, sizeof(double) * (size_t)m->N);
            memcpy(m->U0, m->U, sizeof(double) * (size_t)(m->N + 1));
            const double th0 = m->theta, t0 = m->t;
            for (int redo = 0;; redo++) {
                step(m, dt);
                const double ct = cos(m->theta);
                const double c = max_speed(m, ct, m->Dc0 * pow(ct, -0.2));
                if (redo == 8 || c * dt <= m->dx) break;
                memcpy(m->h, m->h0, sizeof(double) * (size_t)m->N);
                memcpy(m->U, m->U0, sizeof(double) * (size_t)(m->N + 1));
                m->theta = th0;
                m->t = t0;
                m->redone++;
                dt = m->cfl * m->dx / c;
            }
        }
        if (dt == left) m->t = t_end; /* exact landing on the grid */
        int all_zero = 1;
        for (int j = 1; j < m->N && all_zero; j++) all_zero = m->U[j] == 0.0;
        if (all_zero && is_static(m)) enter_rest(m);
        if (!isfinite(m->theta)) return 1;
    }
    return 0;
}

static void ex_set_omega(void *ctx, double w) { ((ex *)ctx)->omega = w; }

static void ex_outputs(void *ctx, double y[DRUM_Y_COUNT])
{
    const ex *m = ctx;
    const int N = m->N;
    const double ct = cos(m->theta), st = sin(m->theta);
    double mass = 0.0, moment = 0.0, h2 = 0.0;
    for (int i = 0; i < N; i++) {
        mass += m->h[i];
        moment += m->x[i] * m->h[i];
        h2 += m->h[i] * m->h[i];
    }
    mass *= m->dx;
    moment *= m->dx;
    h2 *= m->dx;
    const double dcoef = m->Dc0 * pow(ct, -0.2);
    const double U0 = m->U[N / 2];
    double F = 0.0;
    for (int j = 1; j < N; j++) F += m->U[j] * D_of(m, dcoef, m->U[j]);
    F *= m->dx;
    for (int k = 0; k < DRUM_Y_COUNT; k++) y[k] = 0.0;
    y[DRUM_Y_theta] = m->theta;
    y[DRUM_Y_flux] = U0 * D_of(m, dcoef, U0);
    y[DRUM_Y_torque] = m->rho_b * m->g * m->W * ((2.0 / 3.0) * m->R * m->R * m->R * st - ct * moment - 0.5 * st * h2);
    y[DRUM_Y_theta_dot] = m->omega - F / m->M2;
    y[DRUM_Y_flowing] = m->flowing;
    y[DRUM_Y_avalanches] = (double)m->avalanches;
    y[DRUM_Y_theta_stop] = m->theta_stop;
    y[DRUM_Y_depth] = D_of(m, dcoef, U0);
    y[DRUM_Y_mass] = mass;
    y[DRUM_Y_moment] = moment;
    y[DRUM_Y_steps] = y[DRUM_Y_rhs_evals] = (double)m->steps;
}

static int ex_state(void *ctx, int *N, const double **h, const double **U, double *theta, double *dx)
{
    const ex *m = ctx;
    *N = m->N;
    *h = m->h;
    *U = m->U;
    *theta = m->theta;
    *dx = m->dx;
    return 0;
}

static void ex_counters(void *ctx, double *steps, double *rhs, double *jac)
{
    const ex *m = ctx;
    *steps = *rhs = (double)m->steps;
    *jac = 0.0;
}

static int ex_extra(const char *name, double v, void *ctx)
{
    ex *m = ctx;
    if (!strcmp(name, "dt"))
        m->dt_fixed = v;
    else if (!strcmp(name, "cmin"))
        m->cmin = v;
    else if (!strcmp(name, "wall"))
        m->wall_implicit = v != 0.0;
    else
        return 0;
    return 1;
}

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    static ex m;
    m.cmin = NAN;
    m.wall_implicit = 1;
    br_opts o;
    if (br_parse(argc, argv, p, &o, "explicit_ref", ex_extra, &m)) return 2;
    m.cfl = p[DRUM_P_cfl]; /* the model's parameter, so that cfl=VALUE reaches both codes alike */
    m.N = (int)p[DRUM_P_N];
    if (m.N < 4 || m.N % 2) {
        fprintf(stderr, "explicit_ref: N must be even and >= 4\n");
        return 2;
    }
    m.R = p[DRUM_P_R];
    m.dx = 2.0 * m.R / m.N;
    m.mu1 = tan(p[DRUM_P_theta1]);
    const double dmu = tan(p[DRUM_P_theta2]) - m.mu1;
    m.delta = p[DRUM_P_mu_w] / p[DRUM_P_W];
    m.g = p[DRUM_P_g];
    m.W = p[DRUM_P_W];
    m.rho_b = p[DRUM_P_rho_b];
    m.theta_start = p[DRUM_P_theta_start];
    /* D = (35 |U| / (4 K))^(2/5), K = delta I0 sqrt(g cos theta) / (d dmu) */
    m.Dc0 = pow(35.0 * p[DRUM_P_d] * dmu / (4.0 * m.delta * p[DRUM_P_I0] * sqrt(m.g)), 0.4);
    if (isnan(m.cmin)) m.cmin = 0.1 * sqrt(m.g * m.R);
    m.x = malloc(sizeof(double) * (size_t)m.N);
    m.h = calloc((size_t)m.N, sizeof(double));
    m.U = calloc((size_t)m.N + 1, sizeof(double));
    m.Un = calloc((size_t)m.N + 1, sizeof(double));
    m.Q = calloc((size_t)m.N + 1, sizeof(double));
    m.h0 = calloc((size_t)m.N, sizeof(double));
    m.U0 = calloc((size_t)m.N + 1, sizeof(double));
    if (!m.x || !m.h || !m.U || !m.Un || !m.Q || !m.h0 || !m.U0) return 1;
    for (int i = 0; i < m.N / 2; i++) {
        m.x[i] = -m.R + (i + 0.5) * m.dx;
        m.x[m.N - 1 - i] = -m.x[i];
    }
    for (int i = 0; i < m.N; i++) m.M2 += m.x[i] * m.x[i] * m.dx;
    m.theta = p[DRUM_P_theta_0];
    m.theta_stop = m.theta;
    release_angles(&m);
    /* exact rest: any nonzero speed is motion */
    br_model mdl = {&m, ex_advance, ex_set_omega, ex_outputs, ex_state, m.mu1, 1e-300};
    char extra[160];
    snprintf(extra, sizeof extra, " method=explicit cfl=%g dt=%g cmin=%g wall_implicit=%d", m.cfl, m.dt_fixed, m.cmin,
             m.wall_implicit);
    const int st = br_run(&mdl, &o, p, extra, ex_counters);
    fprintf(stderr, "explicit_ref: %ld steps, %ld redone for the CFL bound\n", m.steps, m.redone);
    free(m.x);
    free(m.h);
    free(m.U);
    free(m.Un);
    free(m.Q);
    free(m.h0);
    free(m.U0);
    return st;
}
