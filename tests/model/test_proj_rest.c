/* SPDX-License-Identifier: BSD-2-Clause */
/* The projection stepper on forged states: exact rest.
 *
 * The states start as real ones of the default scene (N = 200, solver = projection, Omega =
 * 0.02 rad/s): the pile at rest after its first avalanche, and the pile flowing in it. Fields
 * are edited through the layout documented in src/drum_state.c.
 *
 * 1. Exact rest. The rest state is forged into a flowing one under the projection stepper,
 *    at a step point (ts = t), U = 0 on every face, the wave speed unknown and "a face has
 *    moved" set. Every face holds (the pile stopped there), so the first step must end at
 *    rest at its start: the stop time is the loaded t, the surface h the loaded one to the
 *    bit, U all zero, and one step taken. Nothing here is approximate: a face that holds is
 *    set to U = 0 exactly and the drift of a face at rest adds exactly 0 to h, so any ulp of
 *    difference is a defect (the well-balanced property of docs/model.md).
 * 2. Rest in name. The same state with "a face has moved" clear and Omega = 0 is a pile
 *    that is flowing as far as the regime goes while every face is below the Coulomb limit:
 *    it may never move. Run for 20 s with communication steps of 1 ms, 0.1 s, 20 s and
 *    random ones: h stays the loaded h to the bit, U stays 0, theta the loaded theta. */
#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proj_state_kit.h"

/* The rest state as a flowing one at a step point with U = 0; moved as given. */
static unsigned char *forged_rest(int moved, double omega)
{
    unsigned char *b = malloc(len);
    memcpy(b, rest_state, len);
    b[OFF_REGIME] = 1;
    put_u64(b, OFF_INTEG, 0);
    put_f64(b, OFF_TS, get_f64(b, OFF_T));
    put_f64(b, OFF_OMEGA, omega);
    put_f64(b, OFF_DWELL, NAN);
    put_f64(b, OFF_PJ_C, NAN);
    put_u64(b, OFF_MOVED, (uint64_t)moved);
    for (unsigned j = 1; j < N; j++) CHECK_MSG(get_f64(b, OFF_U(j)) == 0.0, "rest state with U_%u != 0", j);
    return b;
}

/* h bit-identical to the state b's, and U all zero, in the instance's own saved state. */
static int surface_as(const drum *m, const unsigned char *b, const char *what)
{
    unsigned char *now = save(m);
    int ok = memcmp(now + OFF_H(0), b + OFF_H(0), 8u * N) == 0;
    if (!ok)
        for (unsigned i = 0; i < N; i++)
            if (get_u64(now, OFF_H(i)) != get_u64(b, OFF_H(i))) {
                printf("%s: h_%u = %.17g, loaded %.17g\n", what, i, get_f64(now, OFF_H(i)), get_f64(b, OFF_H(i)));
                break;
            }
    for (unsigned j = 1; j < N; j++)
        if (get_f64(now, OFF_U(j)) != 0.0) {
            printf("%s: U_%u = %g\n", what, j, get_f64(now, OFF_U(j)));
            ok = 0;
            break;
        }
    free(now);
    return ok;
}

static void exact_rest(void)
{
    unsigned char *b = forged_rest(1, 0.02);
    log_seen l = {0};
    drum *m = instance(&l);
    CHECK_MSG(drum_state_load(m, b, len) == DRUM_OK, "forged flowing rest state refused: %s", l.last);
    const double t0 = get_f64(b, OFF_T), th0 = get_f64(b, OFF_THETA);
    const long steps0 = (long)get_u64(b, OFF_PJ(0));
    CHECK_MSG(out(m, DRUM_Y_flowing) == 1.0, "forged state is not flowing");
    const drum_status st = drum_advance(m, t0 + 1.0);
    const double th = out(m, DRUM_Y_theta);
    unsigned char *now = save(m);
    const long steps = (long)get_u64(now, OFF_PJ(0));
    const int ok = st == DRUM_OK && out(m, DRUM_Y_flowing) == 0.0 && l.stops == 1 && steps == steps0 + 1 &&
                   surface_as(m, b, "exact rest") && th == th0 + 0.02 * 1.0;
    printf("%s: exact rest: after 1 s flowing = %g, %d stop event(s) (\"%s\"), %ld step(s), theta - theta0 - "
           "Omega 1 s = %.3g rad\n",
           ok ? "ok" : "FAIL", out(m, DRUM_Y_flowing), l.stops, l.last, steps - steps0, th - th0 - 0.02);
    if (!ok) test_failures++;
    char want[64];
    snprintf(want, sizeof want, "at t = %.9g s", t0);
    CHECK_MSG(strstr(l.last, want) != NULL, "the stop was not at the loaded time %.17g s: %s", t0, l.last);
    free(now);
    free(b);
    drum_free(m);
}

static void rest_in_name(void)
{
    unsigned char *b = forged_rest(0, 0.0);
    const double th0 = get_f64(b, OFF_THETA), t0 = get_f64(b, OFF_T);
    static const double hs[3] = {1e-3, 0.1, 20.0};
    for (int v = 0; v < 4; v++) {
        log_seen l = {0};
        drum *m = instance(&l);
        CHECK_MSG(drum_state_load(m, b, len) == DRUM_OK, "forged state refused: %s", l.last);
        uint64_t seed = 12345;
        int ok = 1;
        double worst_theta = 0.0, worst_flux = 0.0;
        for (double t = t0; t < t0 + 20.0 && ok;) {
            double h;
            if (v < 3)
                h = hs[v];
            else {
                seed = seed * 6364136223846793005u + 1442695040888963407u;
                h = 0.5 * (double)(seed >> 11) / 9007199254740992.0 + 1e-6;
            }
            t = fmin(t + h, t0 + 20.0);
            ok = drum_advance(m, t) == DRUM_OK;
            worst_theta = fmax(worst_theta, fabs(out(m, DRUM_Y_theta) - th0));
            worst_flux = fmax(worst_flux, fabs(out(m, DRUM_Y_flux)));
        }
        unsigned char *now = save(m);
        const long steps = (long)(get_u64(now, OFF_PJ(0)) - get_u64(b, OFF_PJ(0)));
        ok = ok && surface_as(m, b, "rest in name") && worst_theta == 0.0 && worst_flux == 0.0 && l.stops == 0;
        printf("%s: every face below the limit, Omega = 0, 20 s with %s steps: %ld projection steps, max |theta - "
               "theta0| = %g rad, max |flux| = %g, h and U unchanged\n",
               ok ? "ok" : "FAIL",
               v == 0   ? "1 ms"
               : v == 1 ? "0.1 s"
               : v == 2 ? "20 s"
                        : "random",
               steps, worst_theta, worst_flux);
        if (!ok) test_failures++;
        free(now);
        drum_free(m);
    }
    free(b);
}

int main(void)
{
    make_states();
    exact_rest();
    rest_in_name();
    free(rest_state);
    free(flow_state);
    return test_done("test_proj_rest");
}
