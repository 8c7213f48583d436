/* SPDX-License-Identifier: BSD-2-Clause */
/* Life cycle of a drum instance and its regimes (docs/model.md, "Regimes and integrators"):
 * at rest the pile turns with the drum and no solver runs; at theta_start the flow is
 * released and the projection stepper (drum_proj.c) or CVODE (drum_solver.c) integrates it
 * until every face is at rest again. With solver = auto, CVODE takes over once every face
 * has slid faster than u_hi for a dwell time (continuous flow, where its steps are long)
 * and hands back as soon as one face is slower than u_lo (an arrest coming). */
#include "drum_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void derive_constants(drum *m)
{
    const double *p = m->p;
    drum_const *c = &m->c;
    c->N = (int)p[DRUM_P_N];
    c->R = p[DRUM_P_R];
    c->dx = 2.0 * c->R / c->N;
    c->mu1 = tan(p[DRUM_P_theta1]);
    c->dmu = tan(p[DRUM_P_theta2]) - c->mu1;
    c->delta = p[DRUM_P_mu_w] / p[DRUM_P_W]; /* eq. 39 */
    c->g = p[DRUM_P_g];
    c->d = p[DRUM_P_d];
    c->I0 = p[DRUM_P_I0];
    c->eps = p[DRUM_P_u_reg];
    c->u_stop = 2.0 * c->eps;
    /* Above u_reg the regularised law is the exact one (sigma = +-1, D off by (u_reg/U)^2 / 5),
     * so CVODE integrates the same model as the projection stepper while every face is faster
     * than u_lo; u_hi > u_lo keeps the switch from chattering. The dwell, 8 free-fall times
     * sqrt(R/g) (0.97 s at the defaults), is about three times the 0.35 s for which every face
     * slides in an avalanche at the defaults, so an avalanche does not get there; a dwell of
     * 2 sqrt(R/g) switches inside avalanches and moves theta_stop by 0.01 deg. */
    c->u_hi = 5.0 * c->eps;
    c->u_lo = 3.0 * c->eps;
    c->dwell = (int)p[DRUM_P_solver] == DRUM_SOLVER_AUTO ? 8.0 * sqrt(c->R / c->g) : INFINITY;
    /* eq. 82: U = (4/35) K D^(5/2), K = delta I0 sqrt(g cos theta) / (d dmu) */
    c->D_coef0 = pow(35.0 * c->d * c->dmu / (4.0 * c->delta * c->I0 * sqrt(c->g)), 0.4);
    /* Exactly antisymmetric centres, so that sum_i x_i = 0 to round-off. */
    for (int i = 0; i < c->N / 2; i++) {
        m->x[i] = -c->R + (i + 0.5) * c->dx;
        m->x[c->N - 1 - i] = -m->x[i];
    }
    c->M2 = 0.0;
    for (int i = 0; i < c->N; i++) c->M2 += m->x[i] * m->x[i] * c->dx;
}

void drum_enter_rest(drum *m)
{
    drum_proj_begin(m, 0);
    /* the creep below u_stop is the regularisation's, not motion */
    for (int j = 0; j <= m->c.N; j++) m->U[j] = 0.0;
    /* the rounding defect of integral(h dx) that CVODE's updates leave, taken out once per
     * avalanche it ends (drum_rhs.c); the projection stepper updates h itself, in flux form,
     * and a pile it brings to rest keeps its surface to the bit */
    if (m->regime == REGIME_FLOWING && m->integ == INTEG_CVODE) drum_remove_mass_defect(m);
    m->regime = REGIME_REST;
    m->rest_t = m->t;
    m->rest_theta = m->theta;
    if (m->avalanches > 0) {
        m->theta_stop = m->theta;
        drum_logf(m, DRUM_LOG_EVENT, "pile at rest at t = %.9g s, theta_stop = %.6f deg", m->t,
                  m->theta_stop * 180.0 / M_PI);
        /* once per avalanche, so that a host can follow the integrators' work (logSolver) */
        long steps, rhs, jac;
        drum_solver_counters(m, &steps, &rhs, &jac);
        drum_logf(m, DRUM_LOG_SOLVER,
                  "after avalanche %ld: projection stepper %ld steps, %ld flux evaluations "
                  "(%ld steps redone); CVODE %ld steps, %ld right-hand sides, %ld Jacobians",
                  m->avalanches, m->pj_steps, m->pj_evals, m->pj_redone, steps, rhs, jac);
    }
}

static void release(drum *m)
{
    m->regime = REGIME_FLOWING;
    m->integ = (int)m->p[DRUM_P_solver] == DRUM_SOLVER_CVODE ? INTEG_CVODE : INTEG_PROJ;
    drum_proj_begin(m, 0);
    m->avalanches = drum_count_add(m->avalanches, 1);
    m->need_reinit = 1;
    drum_logf(m, DRUM_LOG_EVENT, "release %ld at t = %.9g s, theta = %.6f deg", m->avalanches, m->t,
              m->theta * 180.0 / M_PI);
}

/* start = steady (drum_steady.c): the pile in steady continuous flow at omega, handed to the
 * integrator that carries continuous flow, CVODE unless solver = projection. */
static drum_status start_steady(drum *m, double omega)
{
    m->out_valid = 0;
    if (omega == 0.0) {
        if (m->regime == REGIME_FLOWING) {
            memset(m->h, 0, sizeof(double) * (size_t)m->c.N);
            m->theta = m->p[DRUM_P_theta_0];
            drum_enter_rest(m);
        }
        drum_logf(m, DRUM_LOG_WARNING,
                  "start = steady at Omega = 0 rad/s: no continuous flow is steady in a drum "
                  "at rest; the pile starts at rest at theta_0 = %.6g deg",
                  m->p[DRUM_P_theta_0] * 180.0 / M_PI);
        return DRUM_WARNING;
    }
    if ((int)m->p[DRUM_P_model] == DRUM_MODEL_QUASI_STEADY) {
        /* the level's own steady angle, not the PDE's (they differ by the grid's error) */
        double tau;
        drum_qs_steady(m, omega, &m->theta, &tau);
        m->regime = REGIME_FLOWING;
        drum_logf(m, DRUM_LOG_EVENT, "start = steady at Omega = %g rad/s: theta = %.9f deg (quasi_steady)", omega,
                  m->theta * 180.0 / M_PI);
        return DRUM_OK;
    }
    double umin;
    const drum_status st = drum_steady_state(m, omega, &umin);
    if (st != DRUM_OK) return st;
    const int solver = (int)m->p[DRUM_P_solver];
    m->regime = REGIME_FLOWING;
    m->integ = solver == DRUM_SOLVER_PROJECTION ? INTEG_PROJ : INTEG_CVODE;
    drum_proj_begin(m, 1);
    m->need_reinit = 1;
    drum_logf(m, DRUM_LOG_EVENT, "start = steady at Omega = %g rad/s: theta = %.9f deg, slowest face %.3g m/s", omega,
              m->theta * 180.0 / M_PI, umin);
    /* auto hands a face slower than u_lo to the projection stepper, whose steady state differs */
    if (solver == DRUM_SOLVER_AUTO && umin < m->c.u_hi) {
        drum_logf(m, DRUM_LOG_WARNING,
                  "start = steady at Omega = %g rad/s: the slowest face of the steady flow "
                  "slides at %.3g m/s, below the %.3g m/s that keeps CVODE in charge with solver = auto; the run "
                  "will leave this state for the projection stepper's",
                  omega, umin, m->c.u_hi);
        return DRUM_WARNING;
    }
    return DRUM_OK;
}

drum_status drum_restart(drum *m, double t0)
{
    m->out_valid = 0;
    memset(m->h, 0, sizeof(double) * (size_t)m->c.N);
    memset(m->U, 0, sizeof(double) * (size_t)(m->c.N + 1));
    m->theta = m->p[DRUM_P_theta_0];
    m->t = t0;
    m->avalanches = 0;
    m->theta_stop = m->p[DRUM_P_theta_0];
    m->tot_steps = m->tot_rhs = m->tot_jac = 0;
    m->pj_steps = m->pj_evals = m->pj_redone = 0;
    m->integ = INTEG_PROJ;
    drum_enter_rest(m);
    m->start_pending = (int)m->p[DRUM_P_start] == DRUM_START_STEADY;
    return drum_solver_reinit(m) == 0 ? DRUM_OK : DRUM_ERROR;
}

static void free_storage(drum *m)
{
    drum_solver_free(m);
    free(m->x);
    free(m->h);
    free(m->U);
    free(m->Dw);
    free(m->Qw);
    free(m->pj_h);
    free(m->pj_U);
    free(m->pj_phi);
    free(m->pj_psi);
    free(m->pj_Uh);
    free(m->pj_V);
    free(m->pj_R);
    free(m->pj_W0);
    free(m->pj_Ue);
    free(m->pj_F);
    free(m->pj_Wh);
    m->x = m->h = m->U = m->Dw = m->Qw = m->pj_h = m->pj_U = m->pj_phi = m->pj_psi = m->pj_Uh = NULL;
    m->pj_V = m->pj_R = m->pj_F = m->pj_W0 = m->pj_Wh = m->pj_Ue = NULL;
}

/* Allocates everything that depends on the parameters; the state is left zero. */
static drum_status build(drum *m, const double p[DRUM_P_COUNT])
{
    free_storage(m);
    memcpy(m->p, p, sizeof m->p);
    const int N = (int)p[DRUM_P_N];
    m->x = malloc(sizeof(double) * (size_t)N);
    m->h = calloc((size_t)N, sizeof(double));
    m->U = calloc((size_t)N + 1, sizeof(double));
    m->Dw = malloc(sizeof(double) * (size_t)(N + 1));
    m->Qw = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_h = malloc(sizeof(double) * (size_t)N);
    m->pj_U = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_phi = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_psi = malloc(sizeof(double) * (size_t)N);
    m->pj_Uh = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_V = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_R = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_W0 = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_Ue = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_F = malloc(sizeof(double) * (size_t)(N + 1));
    m->pj_Wh = malloc(sizeof(double) * (size_t)(N + 1));
    if (!m->x || !m->h || !m->U || !m->Dw || !m->Qw || !m->pj_h || !m->pj_U || !m->pj_phi || !m->pj_psi || !m->pj_Uh ||
        !m->pj_V || !m->pj_R || !m->pj_F || !m->pj_W0 || !m->pj_Wh || !m->pj_Ue) {
        drum_logf(m, DRUM_LOG_ERROR, "out of memory for N = %d cells", N);
        return DRUM_ERROR;
    }
    derive_constants(m);
    return drum_solver_create(m);
}

drum *drum_create(const double p[DRUM_P_COUNT], double t0, drum_logger log, void *log_ctx)
{
    return drum_create_with(p, t0, log, log_ctx, NULL);
}

drum *drum_create_with(const double p[DRUM_P_COUNT], double t0, drum_logger log, void *log_ctx,
                       const drum_cv_study *study)
{
    char msg[320];
    drum tmp = {.log = log, .log_ctx = log_ctx};
    if (drum_params_check(p, msg, sizeof msg) == DRUM_ERROR) {
        drum_logf(&tmp, DRUM_LOG_ERROR, "%s", msg);
        return NULL;
    }
    if (!isfinite(t0)) {
        drum_logf(&tmp, DRUM_LOG_ERROR, "start time %g is not finite", t0);
        return NULL;
    }
    drum *m = calloc(1, sizeof *m);
    if (!m) {
        drum_logf(&tmp, DRUM_LOG_ERROR, "out of memory for the drum instance");
        return NULL;
    }
    m->log = log;
    m->log_ctx = log_ctx;
    m->study = study;
    m->t = t0;
    if (build(m, p) != DRUM_OK || drum_restart(m, t0) != DRUM_OK ||
        ((int)p[DRUM_P_model] == DRUM_MODEL_QUASI_STEADY && drum_qs_init(m) != DRUM_OK)) {
        drum_free(m);
        return NULL;
    }
    return m;
}

void drum_free(drum *m)
{
    if (!m) return;
    free_storage(m);
    free(m);
}

/* Validity of the closure at the steady flux Omega R^2 / 2 (eq. 62) that Omega asks for:
 * the TSS solution exists only for C < 2/15 (eq. 59); the depth-averaged model assumes a
 * thin layer (D well below the bed depth R under the centre) and the low-flux profile of
 * eq. 80 (delta D / dmu well below 1 in eq. 79's denominator). Past half of either, or past
 * the bound, it warns once until Omega is back in range. */
static int check_validity(drum *m, double omega)
{
    const drum_const *c = &m->c;
    const double ct = cos(m->theta);
    const double K = c->delta * c->I0 * sqrt(c->g * ct) / (c->d * c->dmu);
    const double Q = 0.5 * fabs(omega) * c->R * c->R;
    const double D = pow(35.0 * Q / (4.0 * K), 2.0 / 7.0); /* Q = (4/35) K D^(7/2), eq. 82 */
    const double C = fabs(omega) * c->R * c->R * c->d / (4.0 * c->I0 * sqrt(c->g * ct)) * pow(c->delta / c->dmu, 2.5);
    const double low_flux = c->delta * D / c->dmu;
    const int outside = C >= 2.0 / 15.0 || D > 0.5 * c->R || low_flux > 0.5;
    const int warn = outside && !m->warned_validity;
    if (warn)
        drum_logf(m, DRUM_LOG_WARNING,
                  "Omega = %g rad/s is outside the model's validity: its steady flux needs a layer "
                  "D = %.4g m at the centre, D/R = %.3g and delta D/dmu = %.3g (both must stay below "
                  "0.5), and C = %.3g (below 2/15 for the TSS model, report eq. 59)",
                  omega, D, D / c->R, low_flux, C);
    m->warned_validity = outside;
    return warn;
}

#define DRUM_OMEGA_JUMP 0.05 /* relative change of Omega that restarts CVODE */

drum_status drum_set_omega(drum *m, double omega)
{
    char msg[128];
    if (drum_omega_check(omega, msg, sizeof msg) != DRUM_OK) {
        drum_logf(m, DRUM_LOG_ERROR, "%s", msg);
        return DRUM_ERROR;
    }
    if ((int)m->p[DRUM_P_model] == DRUM_MODEL_QUASI_STEADY) {
        const drum_status qs = drum_qs_check_omega(m, omega);
        if (qs == DRUM_ERROR) return qs;
        const int warned = check_validity(m, omega);
        m->out_valid = 0;
        if (m->regime == REGIME_REST && omega != m->omega) {
            m->rest_t = m->t;
            m->rest_theta = m->theta;
        }
        m->omega = omega;
        return warned || qs == DRUM_WARNING ? DRUM_WARNING : DRUM_OK;
    }
    const int warned = check_validity(m, omega);
    m->out_valid = 0;
    /* Inside a projection step the stored state is at ts < t: the step to t is taken with
     * the old rate before the new one applies (and it may end at rest). */
    if (omega != m->omega && m->regime == REGIME_FLOWING && m->integ == INTEG_PROJ) {
        const double t_now = m->t;
        if (drum_proj_settle(m)) {
            drum_enter_rest(m);
            m->theta = m->rest_theta + m->omega * (t_now - m->rest_t);
            m->t = m->ts = t_now;
        }
    }
    if (m->regime == REGIME_REST && omega != m->omega) {
        m->rest_t = m->t;
        m->rest_theta = m->theta;
    }
    /* A jump in the input is a jump in the right-hand side. A large one restarts the BDF
     * history; a small one is left to BDF's error control, which absorbs it with a shorter
     * step. For changes of 0.1 to 1 percent every communication step, as a motor controller
     * makes them, a restart each step costs 12 percent more steps at 0.01 s and 2.2 times at
     * 1 ms, and is the less accurate (theta_stop off by 7e-5 deg at 0.01 s, 6e-4 deg at 1 ms,
     * against 1e-5 and 7e-6 without); at 10 percent both err alike, and at 50 percent and more
     * (0 <-> 0.1 rad/s) only the restart agrees with tighter tolerances. So: a restart for
     * changes above 5 percent of the larger rate (docs/benchmarks.md, "Input changes"). */
    const double jump = fabs(omega - m->omega);
    if (jump > DRUM_OMEGA_JUMP * fmax(fabs(omega), fabs(m->omega)) && m->regime == REGIME_FLOWING) m->need_reinit = 1;
    /* CVODE steps past the communication point and interpolates back to it, so its solution
     * beyond t was made with the old rate and a new one would act only from its next step on.
     * In steady flow that step is seconds long: a slow ramp of Omega left every output frozen
     * for 36 s. Where ignoring the change moves theta by more than the tolerance, |dOmega|
     * times the lead, CVODE restarts at t. */
    if (m->regime == REGIME_FLOWING && m->integ == INTEG_CVODE && !m->need_reinit &&
        jump * drum_solver_lead(m) > m->p[DRUM_P_rtol] * (fabs(m->theta) + 1.5 * m->c.dx / m->c.R))
        m->need_reinit = 1;
    m->omega = omega;
    const drum_status st = m->start_pending ? start_steady(m, omega) : DRUM_OK;
    return st != DRUM_OK ? st : warned ? DRUM_WARNING : DRUM_OK;
}

double drum_time(const drum *m) { return m->t; }

static void to_cvode(drum *m)
{
    m->integ = INTEG_CVODE;
    m->need_reinit = 1;
    drum_logf(m, DRUM_LOG_EVENT,
              "continuous flow at t = %.9g s: every face has slid faster than %g m/s "
              "for %g s, CVODE takes over",
              m->t, m->c.u_hi, m->c.dwell);
}

static void to_projection(drum *m)
{
    m->integ = INTEG_PROJ;
    drum_proj_begin(m, 1);
    drum_logf(m, DRUM_LOG_EVENT, "a face slower than %g m/s at t = %.9g s: the projection stepper takes over",
              m->c.u_lo, m->t);
}

drum_status drum_advance(drum *m, double t_end)
{
    if (!(t_end >= m->t) || !isfinite(t_end)) {
        drum_logf(m, DRUM_LOG_ERROR, "cannot advance from t = %.17g to t = %.17g", m->t, t_end);
        return DRUM_ERROR;
    }
    if (m->start_pending) {
        /* start = steady without a drum_set_omega since the start: at the rate the model holds */
        m->start_pending = 0;
        if (m->regime == REGIME_REST && m->omega != 0.0 && start_steady(m, m->omega) >= DRUM_DISCARD) {
            m->start_pending = 1;
            return DRUM_ERROR;
        }
    }
    double *theta = &m->theta;
    m->out_valid = 0;
    if ((int)m->p[DRUM_P_model] == DRUM_MODEL_QUASI_STEADY) return drum_qs_advance(m, t_end);
    /* the work of one advance is bounded, whichever integrator does it */
    long budget = (long)m->p[DRUM_P_max_steps];
    while (m->t < t_end) {
        if (m->regime == REGIME_REST) {
            /* Solid-body rotation only moves theta (docs/model.md, fact 1). The flow is
             * released at abs(theta) = theta_start; a face is then past the Coulomb limit,
             * since integral(h) = integral(x h) = 0 make some slope <= 0 (and some >= 0), so
             * tan(theta_start) - slope > mu1 there (theta_start > theta1). */
            const double w = m->omega;
            const double target = w > 0.0 ? m->p[DRUM_P_theta_start] : -m->p[DRUM_P_theta_start];
            const double t_rel = (w != 0.0) ? m->rest_t + (target - m->rest_theta) / w : INFINITY;
            if (!(t_rel < t_end)) {
                *theta = m->rest_theta + w * (t_end - m->rest_t);
                m->t = m->ts = t_end;
                break;
            }
            if (t_rel > m->t) {
                *theta = target;
                m->t = t_rel;
            }
            release(m);
        } else if (m->integ == INTEG_PROJ) {
            drum_proj_event ev;
            const drum_status st = drum_proj_advance(m, t_end, &budget, &ev);
            if (st != DRUM_OK) {
                if (budget <= 0)
                    drum_logf(m, DRUM_LOG_WARNING,
                              "max_steps = %.0f projection steps taken by t = %.17g s, short "
                              "of t = %.17g s: the step is discarded there",
                              m->p[DRUM_P_max_steps], m->t, t_end);
                m->out_valid = 0;
                return st;
            }
            if (ev == PROJ_STOPPED)
                drum_enter_rest(m);
            else if (ev == PROJ_DWELLED)
                to_cvode(m);
        } else {
            double t_reached;
            drum_cv_event ev;
            const drum_status st = drum_solver_advance(m, t_end, &budget, &t_reached, &ev);
            if (st != DRUM_OK) {
                if (t_reached > m->t) m->t = t_reached;
                m->ts = m->t;
                m->out_valid = 0;
                return st;
            }
            m->t = m->ts = t_reached;
            if (ev == CV_EV_STOPPED)
                drum_enter_rest(m);
            else if (ev == CV_EV_SLOW)
                to_projection(m);
        }
    }
    m->out_valid = 0; /* a logger that read the outputs during an event filled the cache */
    return DRUM_OK;
}
