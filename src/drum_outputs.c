/* SPDX-License-Identifier: BSD-2-Clause */
/* Outputs and diagnostics of docs/model.md section 2, computed from the state on demand. */
#include "drum_internal.h"

#include <math.h>
#include <string.h>

/* The outputs of a pile state (h, U, theta), flowing or not. */
static void outputs_of_state(const drum *m, const double *hh, const double *UU, double theta, int flowing,
                             double out[DRUM_Y_COUNT])
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const drum_frame f = drum_frame_of(c, theta);
    double mass = 0.0, moment = 0.0, h2 = 0.0, x2h = 0.0, h3 = 0.0;
    for (int i = 0; i < N; i++) {
        const double h = hh[i];
        mass += h;
        moment += m->x[i] * h;
        h2 += h * h;
        x2h += m->x[i] * m->x[i] * h;
        h3 += h * h * h;
    }
    mass *= c->dx;
    moment *= c->dx;
    h2 *= c->dx;
    x2h *= c->dx;
    h3 *= c->dx;
    const double F = flowing ? drum_total_flux(m, UU, &f) : 0.0;
    const double U0 = UU[N / 2];
    /* the depth of eq. 82 as the integrator sees it: regularised under CVODE, exact under
     * the projection stepper */
    const double D0 = !flowing ? 0.0 : m->integ == INTEG_CVODE ? drum_D(&f, c, U0) : f.dcoef * pow(fabs(U0), 0.4);

    out[DRUM_Y_theta] = theta;
    out[DRUM_Y_flux] = U0 * D0;
    /* bed weight times the horizontal offset of its centroid */
    out[DRUM_Y_torque] = m->p[DRUM_P_rho_b] * c->g * m->p[DRUM_P_W] *
                         ((2.0 / 3.0) * c->R * c->R * c->R * f.st - f.ct * moment - 0.5 * f.st * h2);
    /* The bed is the half disc under the pile line plus the layer between the line and the
     * surface h, as for the torque: integral of r^2 = x^2 + z^2 over the half disc, pi R^4 / 4,
     * and over the layer, integral(x^2 h + h^3 / 3 dx). It does not depend on theta. */
    out[DRUM_Y_inertia] =
        m->p[DRUM_P_rho_b] * m->p[DRUM_P_W] * (0.25 * M_PI * c->R * c->R * c->R * c->R + x2h + h3 / 3.0);
    out[DRUM_Y_theta_dot] = m->omega - F / c->M2;
    out[DRUM_Y_flowing] = flowing;
    out[DRUM_Y_avalanches] = (double)m->avalanches;
    out[DRUM_Y_theta_stop] = m->theta_stop;
    /* unregularised D(U) of eq. 82 */
    out[DRUM_Y_depth] = flowing ? f.dcoef * pow(fabs(U0), 0.4) : 0.0;
    out[DRUM_Y_mass] = mass;
    out[DRUM_Y_moment] = moment;
    long s, r, j;
    drum_solver_counters(m, &s, &r, &j);
    out[DRUM_Y_steps] = (double)(s + m->pj_steps);
    out[DRUM_Y_rhs_evals] = (double)(r + m->pj_evals);
    out[DRUM_Y_jac_evals] = (double)j;
}

void drum_outputs_of(const drum *m, double out[DRUM_Y_COUNT])
{
    if ((int)m->p[DRUM_P_model] == DRUM_MODEL_QUASI_STEADY) {
        drum_qs_outputs(m, out);
        return;
    }
    const int flowing = m->regime == REGIME_FLOWING;
    outputs_of_state(m, m->h, m->U, m->theta, flowing, out);
    /* Inside a projection step (drum_proj.c): the outputs interpolate linearly between the
     * stored state at ts and the look-ahead step's end, which drum_advance computed. */
    if (!flowing || m->integ != INTEG_PROJ || !(m->t > m->ts) || !m->pj_valid) return;
    const double t_next = drum_proj_next_time(m);
    const double w = (m->t - m->ts) / (t_next - m->ts);
    double nx[DRUM_Y_COUNT];
    outputs_of_state(m, m->pj_h, m->pj_U, m->pj_theta, !m->pj_stop, nx);
    if (m->pj_stop) nx[DRUM_Y_theta] = m->theta + m->omega * (t_next - m->ts);
    static const drum_output_id cont[] = {DRUM_Y_theta, DRUM_Y_flux, DRUM_Y_torque, DRUM_Y_theta_dot,
                                          DRUM_Y_depth, DRUM_Y_mass, DRUM_Y_moment, DRUM_Y_inertia};
    for (size_t k = 0; k < sizeof cont / sizeof cont[0]; k++)
        out[cont[k]] += w * (nx[cont[k]] - out[cont[k]]); /* exact where the two ends agree */
}

const char *drum_output_name(drum_output_id id)
{
    /* the FMU's variable names (modelDescription/), for messages */
    static const char *const names[DRUM_Y_COUNT] = {
        [DRUM_Y_theta] = "theta",           [DRUM_Y_flux] = "flux",       [DRUM_Y_torque] = "torque",
        [DRUM_Y_theta_dot] = "theta_dot",   [DRUM_Y_flowing] = "flowing", [DRUM_Y_avalanches] = "avalanches",
        [DRUM_Y_theta_stop] = "theta_stop", [DRUM_Y_depth] = "depth",     [DRUM_Y_mass] = "mass",
        [DRUM_Y_moment] = "moment",         [DRUM_Y_steps] = "steps",     [DRUM_Y_rhs_evals] = "rhs_evals",
        [DRUM_Y_jac_evals] = "jac_evals",   [DRUM_Y_inertia] = "inertia",
    };
    return (int)id >= 0 && id < DRUM_Y_COUNT ? names[id] : "?";
}

void drum_outputs(drum *m, double out[DRUM_Y_COUNT])
{
    if (!m->out_valid) {
        drum_outputs_of(m, m->out_cache);
        m->out_valid = 1;
    }
    memcpy(out, m->out_cache, sizeof m->out_cache);
}
