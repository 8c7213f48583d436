/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_drum_state.h: the input of fuzz_drum_state, shared with drum_state_seeds, which writes the
 * committed seeds. One byte picks the grid of the instance the state is loaded into; the rest is
 * given to drum_state_load as it is. Mostly N = 8, whose states are 328 bytes and whose steps are
 * cheap; also N = 4 and 16, and the default 200, so that a state made for one grid meets an
 * instance of another (the forged-N overflow of 12209e3 was such a case). */
#ifndef DRUMFMU_FUZZ_DRUM_STATE_H
#define DRUMFMU_FUZZ_DRUM_STATE_H

#include "drum.h"

static inline int fuzz_state_grid(unsigned char selector)
{
    static const int grids[4] = {8, 4, 16, 200};
    return grids[selector & 3u];
}

/* The byte that picks N, for the seed writer. */
static inline unsigned char fuzz_state_selector(int N)
{
    for (unsigned char k = 0; k < 4; k++)
        if (fuzz_state_grid(k) == N) return k;
    return 0;
}

/* Default parameters but N, created at t = 0. */
static inline drum *fuzz_state_instance(int N, drum_logger log, void *ctx)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    return drum_create(p, 0.0, log, ctx);
}

#endif
