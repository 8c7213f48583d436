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

enum { N = 200 };
#define DEG (180.0 / M_PI)

static int failures;
#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            printf("FAIL: " __VA_ARGS__);                                                          \
            printf("\n");                                                                          \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

/* src/drum_state.c's layout */
#define OFF_REGIME 12u
#define OFF_T (16u + 8u * DRUM_P_COUNT)
#define OFF_OMEGA (OFF_T + 8u)
#define OFF_THETA (OFF_T + 56u)
#define OFF_H(i) (OFF_THETA + 8u + 8u * (i))
#define OFF_U(j) (OFF_H(N) + 8u * ((j) - 1u))
#define OFF_INTEG OFF_U(N)
#define OFF_TS (OFF_INTEG + 8u)
#define OFF_DWELL (OFF_TS + 8u)
#define OFF_PJ(k) (OFF_TS + 16u + 8u * (k)) /* projection steps, evaluations, redone */
#define OFF_PJ_C OFF_PJ(3)
#define OFF_MOVED (OFF_PJ_C + 8u)

typedef struct {
    int warnings, errors, stops;
    char last[512];
} log_seen;

static void logger(void *ctx, drum_log_kind kind, const char *message)
{
    log_seen *l = ctx;
    if (kind == DRUM_LOG_WARNING) l->warnings++;
    if (kind == DRUM_LOG_ERROR) l->errors++;
    if (kind == DRUM_LOG_EVENT && strstr(message, "pile at rest")) l->stops++;
    if (kind != DRUM_LOG_SOLVER) snprintf(l->last, sizeof l->last, "%s", message);
}

static drum *instance(log_seen *l)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    p[DRUM_P_solver] = DRUM_SOLVER_PROJECTION;
    drum *m = drum_create(p, 0.0, logger, l);
    if (!m) {
        printf("FAIL: no instance\n");
        exit(1);
    }
    return m;
}

static size_t len;

static unsigned char *save(const drum *m)
{
    unsigned char *b = malloc(len);
    if (!b || drum_state_save(m, b, len) != DRUM_OK) {
        printf("FAIL: cannot save\n");
        exit(1);
    }
    return b;
}

static uint64_t get_u64(const unsigned char *b, size_t at)
{
    uint64_t u = 0;
    for (int k = 0; k < 8; k++) u |= (uint64_t)b[at + k] << (8 * k);
    return u;
}
static void put_u64(unsigned char *b, size_t at, uint64_t v)
{
    for (int k = 0; k < 8; k++) b[at + k] = (unsigned char)(v >> (8 * k));
}
static double get_f64(const unsigned char *b, size_t at)
{
    uint64_t u = get_u64(b, at);
    double v;
    memcpy(&v, &u, 8);
    return v;
}
static void put_f64(unsigned char *b, size_t at, double v)
{
    uint64_t u;
    memcpy(&u, &v, 8);
    put_u64(b, at, u);
}

static double out(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

static unsigned char *rest_state, *flow_state;
static double real_stop; /* theta_stop [deg] of the real run's first avalanche */

static void make_states(void)
{
    log_seen l = {0};
    drum *m = instance(&l);
    len = drum_state_size(m);
    drum_set_omega(m, 0.02);
    /* flowing: 0.3 s after the release at 4.36 s, mid-avalanche */
    drum_advance(m, 4.66);
    if (out(m, DRUM_Y_flowing) != 1.0) {
        printf("FAIL: not flowing at t = 4.66 s\n");
        exit(1);
    }
    flow_state = save(m);
    for (int k = 1; k <= 100 && out(m, DRUM_Y_flowing) == 1.0; k++) drum_advance(m, 4.66 + 0.05 * k);
    if (out(m, DRUM_Y_flowing) != 0.0) {
        printf("FAIL: the first avalanche did not stop by 9.66 s\n");
        exit(1);
    }
    real_stop = out(m, DRUM_Y_theta_stop) * DEG;
    rest_state = save(m);
    printf("real run: flowing state at t = 4.66 s (ts = %.17g s), at rest at t = %.17g s, theta_stop = %.9f deg\n",
           get_f64(flow_state, OFF_TS), drum_time(m), real_stop);
    drum_free(m);
}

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
    for (unsigned j = 1; j < N; j++) CHECK(get_f64(b, OFF_U(j)) == 0.0, "rest state with U_%u != 0", j);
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
    CHECK(drum_state_load(m, b, len) == DRUM_OK, "forged flowing rest state refused: %s", l.last);
    const double t0 = get_f64(b, OFF_T), th0 = get_f64(b, OFF_THETA);
    const long steps0 = (long)get_u64(b, OFF_PJ(0));
    CHECK(out(m, DRUM_Y_flowing) == 1.0, "forged state is not flowing");
    const drum_status st = drum_advance(m, t0 + 1.0);
    const double th = out(m, DRUM_Y_theta);
    unsigned char *now = save(m);
    const long steps = (long)get_u64(now, OFF_PJ(0));
    const int ok = st == DRUM_OK && out(m, DRUM_Y_flowing) == 0.0 && l.stops == 1 && steps == steps0 + 1 &&
                   surface_as(m, b, "exact rest") && th == th0 + 0.02 * 1.0;
    printf("%s: exact rest: after 1 s flowing = %g, %d stop event(s) (\"%s\"), %ld step(s), theta - theta0 - "
           "Omega 1 s = %.3g rad\n",
           ok ? "ok" : "FAIL", out(m, DRUM_Y_flowing), l.stops, l.last, steps - steps0, th - th0 - 0.02);
    if (!ok) failures++;
    char want[64];
    snprintf(want, sizeof want, "at t = %.9g s", t0);
    CHECK(strstr(l.last, want) != NULL, "the stop was not at the loaded time %.17g s: %s", t0, l.last);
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
        CHECK(drum_state_load(m, b, len) == DRUM_OK, "forged state refused: %s", l.last);
        uint64_t seed = 12345;
        int ok = 1;
        double worst_theta = 0.0, worst_flux = 0.0;
        for (double t = t0; t < t0 + 20.0 && ok;) {
            double h;
            if (v < 3) h = hs[v];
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
               ok ? "ok" : "FAIL", v == 0 ? "1 ms" : v == 1 ? "0.1 s" : v == 2 ? "20 s" : "random", steps,
               worst_theta, worst_flux);
        if (!ok) failures++;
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
    printf("%s\n", failures ? "FAILED" : "passed");
    return failures != 0;
}
