/* SPDX-License-Identifier: BSD-2-Clause */
/* The projection stepper on forged states: the CFL bound caught.
 *
 * The states start as real ones of the default scene (N = 200, solver = projection, Omega =
 * 0.02 rad/s): the pile flowing in its first avalanche (and the theta_stop it reaches). Fields
 * are edited through the layout documented in src/drum_state.c.
 *
 * 1. The CFL bound caught. The flowing state is forged to a step point (t := ts) with its
 *    stored wave speed set to 0, so the first step is taken with dt = cfl dx / c_min, too
 *    long for its velocities (c > c_min / cfl there). That step must be rejected and redone
 *    with the speed it met (the redone counter of the state grows), and the run must stay
 *    finite and end the avalanche. The redone step is shorter than the normal one, so the
 *    continuation is not bit-identical to the real run; its theta_stop is checked to lie
 *    within 1e-3 deg of the real run's, which is 14 times the measured time error of the
 *    whole avalanche between cfl 0.4 and 0.2 (test_orders: 7.4e-5 deg). Measured: one step
 *    redone, theta_stop 1.3e-6 deg from the real run's.
 * 2. A step that cannot be made: the flowing state with a face velocity of 1e150 m/s (its
 *    square is finite, so the state loads), whose step overflows. drum_advance must return
 *    DRUM_DISCARD with a logged warning, not move the time, and leave the state as loaded
 *    (its bytes unchanged, but for the flux-evaluation counter, which counts the attempt).
 *    Measured: discarded with "theta reached 90 deg", time and state as loaded. */
#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proj_state_kit.h"

/* The flowing state moved to a step point (ts = t) with a stored wave speed of 0. */
static void cfl_caught(void)
{
    unsigned char *b = malloc(len);
    memcpy(b, flow_state, len);
    put_f64(b, OFF_T, get_f64(b, OFF_TS));
    put_f64(b, OFF_PJ_C, 0.0);
    const long redone0 = (long)get_u64(b, OFF_PJ(2));
    log_seen l = {0};
    drum *m = instance(&l);
    CHECK_MSG(drum_state_load(m, b, len) == DRUM_OK, "forged step-point state refused: %s", l.last);
    const double t0 = drum_time(m);
    int ok = 1, finite = 1;
    double y[DRUM_Y_COUNT];
    drum_status st = drum_advance(m, t0 + 1e-3);
    unsigned char *now = save(m);
    const long redone = (long)get_u64(now, OFF_PJ(2)) - redone0;
    free(now);
    for (int k = 1; k <= 200 && st == DRUM_OK && out(m, DRUM_Y_flowing) == 1.0; k++) {
        st = drum_advance(m, t0 + 0.05 * k);
        drum_outputs(m, y);
        for (int i = 0; i < DRUM_Y_COUNT; i++) finite = finite && isfinite(y[i]);
    }
    const double stop = out(m, DRUM_Y_theta_stop) * DEG;
    ok = st == DRUM_OK && finite && redone >= 1 && out(m, DRUM_Y_flowing) == 0.0 && fabs(stop - real_stop) <= 1e-3;
    printf("%s: stored wave speed forged to 0 at t = ts = %.9g s: %ld step(s) redone, %s, theta_stop = %.9f deg "
           "(real run %.9f, difference %.2e deg, bound 1e-3), %d warning(s)\n",
           ok ? "ok" : "FAIL", t0, redone, finite ? "finite" : "NOT FINITE", stop, real_stop, stop - real_stop,
           l.warnings);
    if (!ok) test_failures++;
    free(b);
    drum_free(m);
}

static void cannot_step(void)
{
    unsigned char *b = malloc(len);
    memcpy(b, flow_state, len);
    put_f64(b, OFF_T, get_f64(b, OFF_TS));
    put_f64(b, OFF_U(N / 2), 1e150);
    log_seen l = {0};
    drum *m = instance(&l);
    const drum_status ld = drum_state_load(m, b, len);
    CHECK_MSG(ld == DRUM_OK, "state with U = 1e150 refused at load: %s", l.last);
    if (ld != DRUM_OK) {
        free(b);
        drum_free(m);
        return;
    }
    const double t0 = drum_time(m);
    const drum_status st = drum_advance(m, t0 + 0.01);
    unsigned char *now = save(m);
    /* the attempt counts as a flux evaluation: compare with that counter taken out */
    put_u64(now, OFF_PJ(1), get_u64(b, OFF_PJ(1)));
    const int same = memcmp(now, b, len) == 0;
    const int ok = st == DRUM_DISCARD && l.warnings >= 1 && drum_time(m) == t0 && same && l.errors == 0;
    printf("%s: U = 1e150 m/s: drum_advance returned %d (want %d, discard), time %s, state %s, warning: %s\n",
           ok ? "ok" : "FAIL", (int)st, (int)DRUM_DISCARD, drum_time(m) == t0 ? "unchanged" : "MOVED",
           same ? "as loaded" : "CHANGED", l.warnings ? l.last : "none");
    if (!ok) test_failures++;
    free(now);
    free(b);
    drum_free(m);
}

int main(void)
{
    make_states();
    cfl_caught();
    cannot_step();
    free(rest_state);
    free(flow_state);
    return test_done("test_proj_cfl");
}
