/* SPDX-License-Identifier: BSD-2-Clause */
/* The quasi_steady fidelity level (model = 2; docs/model.md, "The quasi_steady level"): no
 * PDE. At rest the pile turns with the drum until theta_start, as in the inertial model; once
 * released, theta relaxes towards the steady TSS angle of the current drum rate,
 *     d(theta)/dt = (theta_ss(Omega) - theta) / tau(Omega),
 * solved exactly over each advance (Omega is constant between calls). theta_ss is the low-flux
 * (eq. 66) least-squares TSS angle, the inertial model's own steady angle (docs/model.md,
 * fact 6); tau is the decay time of the inertial model's linearised relaxation, a damped
 * oscillator whose two rates are written down below and whose one constant was measured.
 * Every call is O(1): the only table is one constant of the low-flux surface, made once. */
#include "drum_internal.h"
#include "drum_tss.h"

#include <float.h>
#include <math.h>

/* The inertial model's relaxation after a small step in Omega, linearised about steady
 * continuous flow, is that of a damped oscillator x'' + gamma x' + w0^2 x = 0 (x = theta -
 * theta_ss). The damping is the wall friction's on the layer's momentum: eq. 84 linearised in U
 * at the centre gives gamma = (5/7) g cos(theta) delta dD/dU = (2/7) g cos(theta) delta D / U,
 * U = Q / D, i.e. gamma = 2 / tau_w with tau_w = 7 Q / (g cos(theta) delta D^2). Without inertia
 * (gamma -> infinity) the angle relaxes kinematically, d(theta)/dt = Omega - Omega_ss(theta),
 * at the rate 1 / tau_k with tau_k = d(theta_ss)/d(Omega); so w0^2 = gamma / tau_k. The slower
 * decay rate is gamma/2 - sqrt(gamma^2/4 - w0^2) when that is real (overdamped: the narrow
 * drums at low flux), gamma/2 otherwise (the oscillation's envelope).
 * Measured on the inertial model (N = 200 and 400, steps of Omega by 1 to 10 %, the envelope
 * fitted through the extrema of theta): the envelope's decay time is KAPPA tau_w with
 * KAPPA = 0.921, 0.921, 0.935 at W = 0.11 m, Omega = 0.3 rad/s; 0.919 at 0.6; 0.927 at 1.0;
 * 0.922 at W = 0.056 m, 0.1 rad/s; 0.900 at W = 0.205 m, 0.5 rad/s; 1.02 at W = 0.017 m,
 * 0.3 rad/s; and the oscillation periods agree with 2 pi / sqrt(w0^2 - gamma^2/4) to 4 %. In the
 * overdamped cases (W = 0.017 and 0.031 m at 0.03 rad/s, 0.017 m at 0.1 rad/s) the formula
 * gives 0.925, 0.584, 0.250 s against 0.860, 0.539, 0.217 s fitted. */
#define KAPPA 0.92

/* Omega below which the inertial model, started from rest, keeps avalanching (docs/model.md,
 * "The quasi_steady level"): measured for the default material and R = 144 mm with the
 * projection stepper (N = 200, order 2), by bisection to 0.4 % (the threshold itself moves by
 * about 2.5 % with the grid, docs/accuracy.md), as a function of W alone; 0 where no avalanche
 * stops (W = 0.07 m: none down to 0.01 rad/s). Linear in between and beyond. */
static const double OMEGA_AV_W[] = {0.07, 0.09, 0.11, 0.15, 0.205};
static const double OMEGA_AV[] = {0.0, 0.0992, 0.1686, 0.2406, 0.2946};

static double omega_av_estimate(double W)
{
    const int n = (int)(sizeof OMEGA_AV_W / sizeof *OMEGA_AV_W);
    if (W <= OMEGA_AV_W[0]) return 0.0;
    int k = 1;
    while (k < n - 1 && W > OMEGA_AV_W[k]) k++;
    const double a = (W - OMEGA_AV_W[k - 1]) / (OMEGA_AV_W[k] - OMEGA_AV_W[k - 1]);
    return OMEGA_AV[k - 1] + a * (OMEGA_AV[k] - OMEGA_AV[k - 1]);
}

/* Does the parameter set differ from the defaults other than in W (where the estimate's
 * measurements were made)? */
static int material_differs(const double *p)
{
    double d[DRUM_P_COUNT];
    drum_params_default(d);
    static const drum_param_id ids[] = {DRUM_P_R,  DRUM_P_d,    DRUM_P_theta1,      DRUM_P_theta2,
                                        DRUM_P_I0, DRUM_P_mu_w, DRUM_P_theta_start, DRUM_P_g};
    for (size_t i = 0; i < sizeof ids / sizeof *ids; i++)
        if (p[ids[i]] != d[ids[i]]) return 1;
    return 0;
}

drum_status drum_qs_init(drum *m)
{
    const drum_const *c = &m->c;
    m->qs_C1 = drum_tss_C(m->p, 1.0, 0.0);
    m->qs_kw = 0.75 * exp(lgamma(0.5) + lgamma(16.0 / 7.0) - lgamma(0.5 + 16.0 / 7.0));
    /* The low-flux surface is one shape scaled by s(0): h = R dmu s0 (k_w xi - integral_0^xi
     * (1 - u^2)^(2/7) du), so integral(h^2 dx) = 2 R^3 dmu^2 s0^2 J with J a pure number,
     * taken from one solution. */
    drum_tss t;
    char msg[512];
    if (drum_tss_solve(&t, m->p, 1e-6 / m->qs_C1, DRUM_TSS_LEAST_SQUARES, DRUM_TSS_LOW_FLUX, msg, sizeof msg) !=
        DRUM_OK) {
        drum_logf(m, DRUM_LOG_ERROR, "quasi_steady: %s", msg);
        return DRUM_ERROR;
    }
    double x_h, h2;
    drum_tss_moments(&t, &x_h, &h2);
    m->qs_J = h2 / (2.0 * c->R * c->R * c->R * c->dmu * c->dmu * t.s0 * t.s0);
    m->qs_omega_av = omega_av_estimate(m->p[DRUM_P_W]);
    m->qs_warned = 0;
    return DRUM_OK;
}

/* The steady angle at |omega| by its fixed point tan(theta) = mu1 + dmu k_w (35 C / 2)^(2/7),
 * C = C1 |omega| / sqrt(cos theta), which contracts by cos^2 S tan / 7 <= 0.04 a step (S =
 * tan(theta) - mu1 < dmu); and the relaxation rate 1/tau there. */
static void steady_of(const drum *m, double omega, double *theta_ss, double *rate)
{
    const drum_const *c = &m->c;
    const double w = fabs(omega);
    if (w == 0.0) {
        *theta_ss = m->p[DRUM_P_theta1];
        *rate = 0.0; /* tau_k = d(theta_ss)/d(Omega) grows without bound as Omega -> 0 */
        return;
    }
    double th = m->p[DRUM_P_theta1];
    for (int k = 0; k < 100; k++) {
        const double next = atan(c->mu1 + c->dmu * m->qs_kw * pow(17.5 * m->qs_C1 * w / sqrt(cos(th)), 2.0 / 7.0));
        const double d = fabs(next - th);
        th = next;
        if (d <= 2.0 * DBL_EPSILON * th) break;
    }
    const double S = tan(th) - c->mu1, ct = cos(th);
    const double s0 = S / (c->dmu * m->qs_kw), D0 = c->dmu * s0 / c->delta, Q = 0.5 * w * c->R * c->R;
    /* tau_k: differentiate the fixed point, d(theta)/d(Omega) = (2/7) S / (Omega (sec^2 - S tan / 7)) */
    const double tau_k = (2.0 / 7.0) * S / (w * (1.0 / (ct * ct) - S * tan(th) / 7.0));
    const double tau_w = KAPPA * 7.0 * Q / (c->g * ct * c->delta * D0 * D0);
    const double gamma = 2.0 / tau_w, w02 = gamma / tau_k, disc = 0.25 * gamma * gamma - w02;
    *rate = disc > 0.0 ? w02 / (0.5 * gamma + sqrt(disc)) : 0.5 * gamma; /* the slower root, without cancellation */
    *theta_ss = omega < 0.0 ? -th : th;
}

void drum_qs_steady(const drum *m, double omega, double *theta_ss, double *tau)
{
    double rate;
    steady_of(m, omega, theta_ss, &rate);
    *tau = rate > 0.0 ? 1.0 / rate : INFINITY;
}

drum_status drum_qs_check_omega(drum *m, double omega)
{
    const double w = fabs(omega);
    /* the low-flux closure's s(0) = (35 C / 2)^(2/7) must stay below 1, at the least angle */
    const double C1 = m->qs_C1 * w / sqrt(cos(m->p[DRUM_P_theta1]));
    if (!(C1 < 2.0 / 35.0)) {
        drum_logf(m, DRUM_LOG_ERROR,
                  "quasi_steady: Omega = %g rad/s has no steady TSS solution: C = %.6g at theta1 "
                  "is not below 2/35, where the low-flux closure's s(0) = (35 C / 2)^(2/7) reaches 1 (valid range "
                  "|Omega| < %.6g rad/s); Omega keeps %g rad/s",
                  omega, C1, (2.0 / 35.0) * sqrt(cos(m->p[DRUM_P_theta1])) / m->qs_C1, m->omega);
        return DRUM_ERROR;
    }
    int outside = 0;
    if (w == 0.0) {
        outside = 1;
        if (!m->qs_warned)
            drum_logf(m, DRUM_LOG_WARNING,
                      "quasi_steady: Omega = 0 is outside this level's validity (continuous "
                      "flow): the steady flux is zero and the relaxation time infinite, so a flowing pile keeps its "
                      "angle, and one at rest stays at rest");
    } else if (w < m->qs_omega_av) {
        outside = 1;
        if (!m->qs_warned)
            drum_logf(m, DRUM_LOG_WARNING,
                      "quasi_steady: Omega = %g rad/s is outside this level's validity: below "
                      "about %.3g rad/s the inertial model started from rest avalanches (at W = %g m, measured for "
                      "the default material and R = 144 mm%s), and quasi_steady flows continuously there, as the "
                      "inertial model does only when slowed down from continuous flow",
                      omega, m->qs_omega_av, m->p[DRUM_P_W],
                      material_differs(m->p) ? "; these parameters differ from those, so the "
                                               "estimate is uncertain"
                                             : "");
    }
    const int warn = outside && !m->qs_warned;
    m->qs_warned = outside;
    return warn ? DRUM_WARNING : DRUM_OK;
}

drum_status drum_qs_advance(drum *m, double t_end)
{
    while (m->t < t_end) {
        if (m->regime == REGIME_REST) {
            /* the inertial model's rest (drum.c): theta turns with the drum to theta_start */
            const double w = m->omega;
            const double target = w > 0.0 ? m->p[DRUM_P_theta_start] : -m->p[DRUM_P_theta_start];
            const double t_rel = (w != 0.0) ? m->rest_t + (target - m->rest_theta) / w : INFINITY;
            if (!(t_rel < t_end)) {
                m->theta = m->rest_theta + w * (t_end - m->rest_t);
                m->t = m->ts = t_end;
                break;
            }
            if (t_rel > m->t) {
                m->theta = target;
                m->t = m->ts = t_rel;
            }
            m->regime = REGIME_FLOWING;
            m->avalanches = drum_count_add(m->avalanches, 1);
            drum_logf(m, DRUM_LOG_EVENT,
                      "release %ld at t = %.9g s, theta = %.6f deg (quasi_steady: continuous "
                      "flow from here on)",
                      m->avalanches, m->t, m->theta * 180.0 / M_PI);
        } else {
            double th_ss, rate;
            steady_of(m, m->omega, &th_ss, &rate);
            m->theta = th_ss + (m->theta - th_ss) * exp(-rate * (t_end - m->t));
            m->t = m->ts = t_end;
            m->pj_steps = drum_count_add(m->pj_steps, 1);
        }
    }
    return DRUM_OK;
}

void drum_qs_outputs(const drum *m, double out[DRUM_Y_COUNT])
{
    const drum_const *c = &m->c;
    const int flowing = m->regime == REGIME_FLOWING;
    const double theta = m->theta, ct = cos(theta), st = sin(theta), R3 = c->R * c->R * c->R;
    double theta_dot = m->omega, Q0 = 0.0, D0 = 0.0, h2 = 0.0;
    if (flowing) {
        double th_ss, rate;
        steady_of(m, m->omega, &th_ss, &rate);
        theta_dot = rate * (th_ss - theta);
        /* the steady surface's flux Q(x) = Q0 (1 - (x/R)^2) carries F = (4/3) R Q0 across, and
         * d(theta)/dt = Omega - F / ((2/3) R^3) (docs/model.md section 2): Q0 follows */
        Q0 = 0.5 * (m->omega - theta_dot) * c->R * c->R;
        const double K = c->delta * c->I0 * sqrt(c->g * ct) / (c->d * c->dmu);
        D0 = pow(35.0 * fabs(Q0) / (4.0 * K), 2.0 / 7.0); /* Q = (4/35) K D^(7/2), eq. 82 */
        const double s0 = c->delta * D0 / c->dmu;
        h2 = 2.0 * R3 * c->dmu * c->dmu * s0 * s0 * m->qs_J;
    }
    out[DRUM_Y_theta] = theta;
    out[DRUM_Y_flux] = Q0;
    out[DRUM_Y_torque] = m->p[DRUM_P_rho_b] * c->g * m->p[DRUM_P_W] * ((2.0 / 3.0) * R3 - 0.5 * h2) * st;
    out[DRUM_Y_theta_dot] = theta_dot;
    out[DRUM_Y_flowing] = flowing;
    out[DRUM_Y_avalanches] = (double)m->avalanches;
    out[DRUM_Y_theta_stop] = m->theta_stop;
    out[DRUM_Y_depth] = D0;
    out[DRUM_Y_mass] = 0.0;
    out[DRUM_Y_moment] = 0.0;
    out[DRUM_Y_steps] = (double)m->pj_steps;
    out[DRUM_Y_rhs_evals] = 0.0;
    out[DRUM_Y_jac_evals] = 0.0;
    /* The steady surface is odd in x about the chord (its slope is even, as the flux
     * Q0 (1 - (x/R)^2) is), so x^2 h and h^3 integrate to zero over the drum: the bed's
     * moment of inertia is that of the flat half-filled cylinder (drum_outputs.c). */
    out[DRUM_Y_inertia] = m->p[DRUM_P_rho_b] * m->p[DRUM_P_W] * 0.25 * M_PI * R3 * c->R;
}
