/* SPDX-License-Identifier: BSD-2-Clause */
/* The pile-frame profile of docs/model.md section 3 (the surface h_i on the cells, the layer
 * depth D(U_j) of eq. 82 on the faces), for hosts that draw it; the FMU reports scalars only. */
#include "drum_internal.h"

#include <math.h>

/* The exact depth of eq. 82 (not CVODE's regularised one): what the output depth reports. */
static double depth_of(const drum_frame *f, double U, int flowing)
{
    return flowing ? f->dcoef * pow(fabs(U), 0.4) : 0.0;
}

int drum_profile(const drum *m, double *x, double *h, double *D)
{
    const int N = m->c.N;
    const int flowing = m->regime == REGIME_FLOWING;
    /* Inside a projection step the stored state is at ts and the outputs interpolate towards the
     * look-ahead step's end (drum_outputs.c); the profile does the same, so that it matches them. */
    const int inside = flowing && m->integ == INTEG_PROJ && m->t > m->ts && m->pj_valid;
    const double w = inside ? (m->t - m->ts) / (drum_proj_next_time(m) - m->ts) : 0.0;
    const drum_frame f = drum_frame_of(&m->c, m->theta);
    const drum_frame fn = drum_frame_of(&m->c, inside ? m->pj_theta : m->theta);
    for (int i = 0; i < N; i++) {
        if (x) x[i] = m->x[i];
        if (h) h[i] = inside ? m->h[i] + w * (m->pj_h[i] - m->h[i]) : m->h[i];
    }
    if (D)
        for (int j = 0; j <= N; j++) {
            const double a = depth_of(&f, m->U[j], flowing);
            D[j] = inside ? a + w * (depth_of(&fn, m->pj_U[j], !m->pj_stop) - a) : a;
        }
    return N;
}
