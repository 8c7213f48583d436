/* SPDX-License-Identifier: BSD-2-Clause */
/* narrow_decay: the narrow drum (W = 0.017 m) released at Omega = 0.02 rad/s and left at
 * Omega = 0 from t = 4.5 s; prints the largest face velocity against time, to test
 * docs/model.md's claim that the flow there never stops and decays like 1/t.
 * Usage: narrow_decay [W=0.017] */
#include "drum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_W] = (argc > 1 && !strncmp(argv[1], "W=", 2)) ? atof(argv[1] + 2) : 0.017;
    drum *m = drum_create(p, 0.0, NULL, NULL);
    if (!m) return 1;
    drum_set_omega(m, 0.02);
    if (drum_advance(m, 4.5) != DRUM_OK) return 1;
    drum_set_omega(m, 0.0);
    const double ts[] = {5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000};
    printf(
        "| t [s] | flowing | D at x = 0 [mm] | flux at x = 0 [mm2/s] | t x flux | theta [deg] |\n|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < sizeof ts / sizeof ts[0]; k++) {
        if (drum_advance(m, ts[k]) != DRUM_OK) return 1;
        double y[DRUM_Y_COUNT];
        drum_outputs(m, y);
        printf("| %.0f | %d | %.3f | %.4g | %.3g | %.4f |\n", ts[k], (int)y[DRUM_Y_flowing], y[DRUM_Y_depth] * 1e3,
               y[DRUM_Y_flux] * 1e6, ts[k] * y[DRUM_Y_flux] * 1e6, y[DRUM_Y_theta] * 180.0 / M_PI);
    }
    drum_free(m);
    return 0;
}
