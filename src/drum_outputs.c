/* Outputs and diagnostics of MODEL.md section 2, computed from the state on demand. */
#include "drum_internal.h"

#include <math.h>
#include <string.h>

void drum_outputs_of(const drum *m, double out[DRUM_Y_COUNT])
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const double theta = m->theta;
    const double ct = cos(theta), st = sin(theta);
    double mass = 0.0, moment = 0.0, h2 = 0.0;
    for (int i = 0; i < N; i++) {
        const double h = m->h[i];
        mass += h;
        moment += m->x[i] * h;
        h2 += h * h;
    }
    mass *= c->dx;
    moment *= c->dx;
    h2 *= c->dx;
    const int flowing = m->regime == REGIME_FLOWING;
    const double F = flowing ? drum_total_flux(m, m->U, ct) : 0.0;
    const double U0 = m->U[N / 2];

    out[DRUM_Y_theta] = theta;
    out[DRUM_Y_flux] = flowing ? U0 * drum_D(c, ct, U0) : 0.0;
    /* bed weight times the horizontal offset of its centroid */
    out[DRUM_Y_torque] = m->p[DRUM_P_rho_b] * c->g * m->p[DRUM_P_W] *
                         ((2.0 / 3.0) * c->R * c->R * c->R * st - ct * moment - 0.5 * st * h2);
    out[DRUM_Y_theta_dot] = m->omega - F / c->M2;
    out[DRUM_Y_flowing] = flowing;
    out[DRUM_Y_avalanches] = (double)m->avalanches;
    out[DRUM_Y_theta_stop] = m->theta_stop;
    /* unregularised D(U) of eq. 82 */
    out[DRUM_Y_depth] = flowing ? c->D_coef0 * pow(ct, -0.2) * pow(fabs(U0), 0.4) : 0.0;
    out[DRUM_Y_mass] = mass;
    out[DRUM_Y_moment] = moment;
    long s, r, j;
    drum_solver_counters(m, &s, &r, &j);
    out[DRUM_Y_steps] = (double)s;
    out[DRUM_Y_rhs_evals] = (double)r;
    out[DRUM_Y_jac_evals] = (double)j;
}

const char *drum_output_name(drum_output_id id)
{
    /* the FMU's variable names (modelDescription/), for messages */
    static const char *const names[DRUM_Y_COUNT] = {
        [DRUM_Y_theta] = "theta",         [DRUM_Y_flux] = "flux",           [DRUM_Y_torque] = "torque",
        [DRUM_Y_theta_dot] = "theta_dot", [DRUM_Y_flowing] = "flowing",     [DRUM_Y_avalanches] = "avalanches",
        [DRUM_Y_theta_stop] = "theta_stop", [DRUM_Y_depth] = "depth",       [DRUM_Y_mass] = "mass",
        [DRUM_Y_moment] = "moment",       [DRUM_Y_steps] = "steps",         [DRUM_Y_rhs_evals] = "rhs_evals",
        [DRUM_Y_jac_evals] = "jac_evals",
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
