/* SPDX-License-Identifier: BSD-2-Clause */
/* A drum rate far past the model's validity drives theta to 90 deg, where the model has no
 * meaning (src/drum_rhs.c). drum_advance must then give up with a discard, logged, and soon: the
 * recoverable failure it used to answer there made CVODE shrink its steps below an ulp of t and
 * take every one of max_steps (500000 by default) before the discard, 17 s for one step of
 * 0.05 s at N = 200 (fuzz_drum_state found it through a forged state, as a 10 s timeout).
 * "Soon" is counted in CVODE steps, read from the steps output, not timed: about 35 are
 * needed to reach 90 deg from rest at 1000 rad/s, and 1000 is allowed. The instance must stay
 * usable: finite outputs, theta still below 90 deg, and a smaller rate runs on from there. */
#include "drum.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testkit.h"

static int said_90;
static void logger(void *ctx, drum_log_kind kind, const char *message)
{
    (void)ctx;
    if (kind == DRUM_LOG_WARNING && strstr(message, "theta reached 90 deg")) said_90++;
}

static void steep(int N, double omega)
{
    double p[DRUM_P_COUNT], y[DRUM_Y_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    said_90 = 0;
    drum *m = drum_create(p, 0.0, logger, NULL);
    if (!m) {
        FAIL("N = %d: no instance", N);
        return;
    }
    drum_set_omega(m, omega);
    const drum_status st = drum_advance(m, 0.05);
    drum_outputs(m, y);
    int finite = 1;
    for (int i = 0; i < DRUM_Y_COUNT; i++) finite = finite && isfinite(y[i]);
    printf("N = %d, Omega = %g rad/s: status %d at t = %.6g s, theta = %.6f rad, %g CVODE steps\n", N, omega, (int)st,
           drum_time(m), y[DRUM_Y_theta], y[DRUM_Y_steps]);
    if (st != DRUM_DISCARD) FAIL("N = %d, Omega = %g: status %d, not a discard", N, omega, (int)st);
    if (!(y[DRUM_Y_steps] <= 1000))
        FAIL("N = %d, Omega = %g: %g CVODE steps before giving up", N, omega, y[DRUM_Y_steps]);
    if (!said_90) FAIL("N = %d, Omega = %g: no warning that theta reached 90 deg", N, omega);
    if (!finite || !(fabs(y[DRUM_Y_theta]) < M_PI / 2))
        FAIL("N = %d, Omega = %g: left at theta = %g, outputs %s", N, omega, y[DRUM_Y_theta],
             finite ? "finite" : "not finite");
    /* the state it stopped in is one to go on from, with a rate back in range */
    drum_set_omega(m, 0.0);
    const double t = drum_time(m);
    const drum_status st2 = drum_advance(m, t + 0.05);
    if (st2 > DRUM_WARNING) FAIL("N = %d: Omega = 0 after the discard: status %d", N, (int)st2);
    drum_free(m);
}

int main(void)
{
    steep(8, 1000.0);
    steep(8, -1000.0);
    steep(200, 1000.0);
    return test_done("test_steep");
}
