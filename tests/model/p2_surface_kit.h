/* SPDX-License-Identifier: BSD-2-Clause */
/* What the model tests of the outputs over a shaped pile share (test_inertia.c, test_torque.c):
 * a surface h_i = A P2(x_i / R) minus its discrete mean on the N cells, so that integral(h dx)
 * holds at zero, written into an instance's state, whose cached outputs it invalidates.
 * Header-only, included by one translation unit per test. */
#ifndef DRUMFMU_TEST_P2_SURFACE_KIT_H
#define DRUMFMU_TEST_P2_SURFACE_KIT_H

#include "drum_internal.h"

static void set_p2_surface(drum *m, double A)
{
    const int N = m->c.N;
    const double R = m->c.R;
    double mean = 0.0;
    for (int i = 0; i < N; i++) {
        const double s = m->x[i] / R;
        m->h[i] = A * (3.0 * s * s - 1.0) * 0.5;
        mean += m->h[i];
    }
    mean /= N;
    for (int i = 0; i < N; i++) m->h[i] -= mean;
    m->out_valid = 0;
}
#endif
