/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_state_load against forged states. The states start as real ones, saved by the model at
 * rest and while flowing on N = 16; each case changes one field and says whether the loader must
 * take it or refuse it. A refused state must be refused with a logged error naming what is
 * wrong, and must leave the instance as it was; a taken one must save back to the same bytes.
 * The cases are the values a fuzzer or a review found taken as fmi2OK although the model then
 * misbehaved (see the git log of src/drum_state.c), and legal edge values next to them, so that
 * a check cannot be made so strict that states the model itself saves are refused.
 *
 * Fields are addressed through the layout documented in src/drum_state.c. */
#include "drum.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { N = 16 };

#include "testkit.h"

/* src/drum_state.c: 16-byte header, P parameters, t, Omega, theta_stop, four counters, theta,
 * h_0..h_{N-1}, U_1..U_{N-1} */
#define OFF_T (16u + 8u * DRUM_P_COUNT)
#define OFF_OMEGA (OFF_T + 8u)
#define OFF_THETA_STOP (OFF_T + 16u)
#define OFF_COUNT(k) (OFF_T + 24u + 8u * (k))
#define OFF_THETA (OFF_T + 56u)
#define OFF_H(i) (OFF_THETA + 8u + 8u * (i))
#define OFF_U(j) (OFF_H(N) + 8u * ((j)-1u))
#define OFF_INTEG OFF_U(N)
#define OFF_TS (OFF_INTEG + 8u)
#define OFF_PJ(k) (OFF_TS + 16u + 8u * (k)) /* projection steps, evaluations, redone */
#define OFF_PJ_C OFF_PJ(3)
#define OFF_REST (OFF_PJ_C + 16u) /* the rest anchor t_r, theta_r, after the moved flag */

typedef struct {
    int errors;
    char last[512];
} log_seen;

static void logger(void *ctx, drum_log_kind kind, const char *message)
{
    log_seen *l = ctx;
    if (kind != DRUM_LOG_ERROR) return;
    l->errors++;
    snprintf(l->last, sizeof l->last, "%s", message);
}

static drum *instance_at(double t0, log_seen *l)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    drum *m = drum_create(p, t0, logger, l);
    if (!m) {
        printf("FAIL: no instance at N = %d\n", N);
        exit(1);
    }
    return m;
}

static drum *instance(log_seen *l) { return instance_at(0.0, l); }

static unsigned char *save(const drum *m)
{
    unsigned char *b = malloc(drum_state_size(m));
    if (!b || drum_state_save(m, b, drum_state_size(m)) != DRUM_OK) {
        printf("FAIL: cannot save a state\n");
        exit(1);
    }
    return b;
}

static void put_f64(unsigned char *b, size_t at, double v)
{
    uint64_t u;
    memcpy(&u, &v, 8);
    for (int k = 0; k < 8; k++) b[at + k] = (unsigned char)(u >> (8 * k));
}

static double get_f64(const unsigned char *b, size_t at)
{
    uint64_t u = 0;
    for (int k = 0; k < 8; k++) u |= (uint64_t)b[at + k] << (8 * k);
    double v;
    memcpy(&v, &u, 8);
    return v;
}

static void put_u64(unsigned char *b, size_t at, uint64_t v)
{
    for (int k = 0; k < 8; k++) b[at + k] = (unsigned char)(v >> (8 * k));
}

static double output(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

/* Real states: the initial one, one flowing in the first avalanche, and one at rest after it. */
enum { S_START, S_FLOWING, S_STOPPED, S_COUNT };
static unsigned char *real[S_COUNT];
static size_t state_len;

static void make_real_states(void)
{
    log_seen l = {0};
    drum *m = instance(&l);
    state_len = drum_state_size(m);
    drum_set_omega(m, 0.1);
    real[S_START] = save(m);
    for (int want = 1, k = 0; want >= 0 && k < 400; k++) {
        drum_advance(m, drum_time(m) + 0.05);
        if (output(m, DRUM_Y_flowing) == want) real[want == 1 ? S_FLOWING : S_STOPPED] = save(m), want--;
    }
    if (!real[S_FLOWING] || !real[S_STOPPED]) {
        printf("FAIL: the N = %d run did not flow and stop within 20 s\n", N);
        exit(1);
    }
    drum_free(m);
}

/* Loads a copy of real state `from` with `forge` applied; must_load says what the loader must do,
 * `says` a part of the error message it must give when it refuses. */
typedef void (*forgery)(unsigned char *b);

static void expect(const char *what, int from, forgery forge, int must_load, const char *says)
{
    unsigned char *b = malloc(state_len);
    memcpy(b, real[from], state_len);
    forge(b);
    log_seen l = {0};
    drum *m = instance(&l);
    unsigned char *before = save(m);
    const drum_status st = drum_state_load(m, b, state_len);
    unsigned char *after = save(m);
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    int finite = 1;
    for (int i = 0; i < DRUM_Y_COUNT; i++) finite = finite && isfinite(y[i]);
    if (must_load) {
        if (st != DRUM_OK)
            FAIL("%s: refused (%s)", what, l.last);
        else if (memcmp(after, b, state_len) != 0)
            FAIL("%s: does not save back to the same bytes", what);
        else if (!finite)
            FAIL("%s: taken with non-finite outputs", what);
        else
            printf("ok: %s: taken\n", what);
    } else {
        if (st == DRUM_OK) {
            FAIL("%s: taken (outputs %s: torque %g, flux %g, theta_stop %g)", what, finite ? "finite" : "NOT finite",
                 y[DRUM_Y_torque], y[DRUM_Y_flux], y[DRUM_Y_theta_stop]);
        } else if (l.errors == 0 || !strstr(l.last, says)) {
            FAIL("%s: refused, but the error '%s' does not say '%s'", what, l.last, says);
        } else if (memcmp(before, after, state_len) != 0) {
            FAIL("%s: refused, but the instance changed", what);
        } else {
            printf("ok: %s: refused: %s\n", what, l.last);
        }
    }
    free(before);
    free(after);
    free(b);
    drum_free(m);
}

static void as_saved(unsigned char *b) { (void)b; }
/* a finite height whose square overflows: torque = inf */
static void h_huge(unsigned char *b) { put_f64(b, OFF_H(3), -9.8e184); }
/* a finite centre velocity whose flux overflows (its square too, which is what the loader checks) */
static void u_huge(unsigned char *b) { put_f64(b, OFF_U(N / 2), 1e250); }
/* a velocity whose square overflows: D(U) = ... (U^2 + u_reg^2)^(1/5) is then garbage, finite
 * (drum_root5 is valid for finite arguments), and so were the outputs made of it */
static void u_square_overflows(unsigned char *b) { put_f64(b, OFF_U(5), -1.1e227); }
/* A flowing state saved between two projection steps holds the step's start (ts < t), and
 * the loader makes that step again to reach t: a forged velocity makes it another step, which
 * need not reach t, and the state is refused. The forgeries meant to be taken are moved to a
 * step point, ts = t, with the stored state's wave speed left to be computed. */
static void at_step_point(unsigned char *b)
{
    put_f64(b, OFF_TS, get_f64(b, OFF_T));
    put_f64(b, OFF_PJ_C, NAN);
}
/* legal: the largest such velocity whose square is finite */
static void u_square_finite(unsigned char *b)
{
    put_f64(b, OFF_U(5), 1e154);
    at_step_point(b);
}
static void theta_stop_nan(unsigned char *b) { put_f64(b, OFF_THETA_STOP, NAN); }
/* a state of format version 1 (before the integrator and the projection stepper's time were
 * part of it) cannot be continued exactly: refused, with the versions named */
static void version_1(unsigned char *b)
{
    b[4] = 1;
    b[5] = b[6] = b[7] = 0;
}
/* an integrator the model does not have */
static void integ_unknown(unsigned char *b) { put_u64(b, OFF_INTEG, 7); }
static void theta_stop_inf(unsigned char *b) { put_f64(b, OFF_THETA_STOP, INFINITY); }
/* legal: a surface a centimetre high, which the model can hold (tests/model/test_torque.c) */
static void h_cm(unsigned char *b)
{
    for (unsigned i = 0; i < N; i++) put_f64(b, OFF_H(i), (i < N / 2 ? -0.01 : 0.01) * (i % 2 ? 1 : -1));
}

static double theta_start(void) { return drum_param_table()[DRUM_P_theta_start].start; }
/* At rest the pile turns with the drum between -theta_start and theta_start */
static void rest_beyond(unsigned char *b) { put_f64(b, OFF_THETA, theta_start() + 0.1); }
static void rest_beyond_neg(unsigned char *b) { put_f64(b, OFF_THETA, -theta_start() - 0.1); }
static void rest_beyond_1e9(unsigned char *b) { put_f64(b, OFF_THETA, theta_start() + 1e-9); }
/* legal: the release angle itself, and two ulps past it, which the rest motion's rounding can
 * leave (drum_advance at a step ending on the release time) */
/* a pile at rest at theta, its rest anchor moved with it, so that the anchor gives theta at t */
static void rest_at(unsigned char *b, double theta)
{
    put_f64(b, OFF_THETA, theta);
    put_f64(b, OFF_REST, get_f64(b, OFF_T));
    put_f64(b, OFF_REST + 8u, theta);
}
static void rest_at_start(unsigned char *b) { rest_at(b, theta_start()); }
static void rest_2ulp(unsigned char *b) { rest_at(b, nextafter(nextafter(theta_start(), 1.0), 1.0)); }
/* the anchor is what theta at rest and the release time are computed from: one that does not
 * give the state's theta is none the model makes */
static void rest_anchor_off(unsigned char *b) { put_f64(b, OFF_REST + 8u, get_f64(b, OFF_REST + 8u) + 1e-3); }
static void rest_anchor_late(unsigned char *b) { put_f64(b, OFF_REST, get_f64(b, OFF_T) + 1.0); }
static void rest_anchor_nan(unsigned char *b) { put_f64(b, OFF_REST, NAN); }
/* Omega t overflowing must not widen the rounding allowance past theta_start */
static void rest_beyond_huge_omega(unsigned char *b)
{
    put_f64(b, OFF_OMEGA, 1e300);
    put_f64(b, OFF_T, 1e300);
    put_f64(b, OFF_THETA, theta_start() + 0.1);
}
static void rest_moving(unsigned char *b) { put_f64(b, OFF_U(4), 1e-3); }
/* legal: a flowing pile may be steeper than theta_start (continuous flow at a high rate) */
static void flowing_steep(unsigned char *b) { put_f64(b, OFF_THETA, theta_start() + 0.1); }

/* States the model saves on the release time itself, where the rest motion rounds to either side
 * of theta_start: all must load. Over a sweep of drum rates, and of start times up to 1e7 s
 * (where an ulp of t is 2e-9 s), some end past theta_start, so the rounding allowance is
 * exercised, not just assumed. */
static void rest_on_release_time(void)
{
    int past = 0, refused = 0;
    double worst = 0.0, worst_units = 0.0;
    for (int k = 0; k < 400; k++) {
        log_seen l = {0};
        const double t0 = (k % 4) * 3.3e6;
        drum *m = instance_at(t0, &l);
        const double omega = (k % 2 ? -1.0 : 1.0) * (0.01 + 0.0025 * k);
        drum_set_omega(m, omega);
        const double th0 = drum_param_table()[DRUM_P_theta_0].start;
        const double target = omega > 0.0 ? theta_start() : -theta_start();
        const double t_rel = t0 + (target - th0) / omega; /* as drum_advance forms it, rest_t = t0 */
        drum_advance(m, t_rel);
        double y[DRUM_Y_COUNT];
        drum_outputs(m, y);
        if (y[DRUM_Y_flowing] == 0.0) {
            const double over = fabs(y[DRUM_Y_theta]) - theta_start();
            /* in units of the loader's allowance, 8 eps (theta_start + |Omega t|) */
            const double units = over / (8.0 * DBL_EPSILON * (theta_start() + fabs(omega) * fabs(drum_time(m))));
            past += over > 0.0;
            if (over > worst) worst = over;
            if (units > worst_units) worst_units = units;
            unsigned char *b = save(m);
            log_seen l2 = {0};
            drum *m2 = instance(&l2);
            if (drum_state_load(m2, b, state_len) != DRUM_OK) refused++, printf("  refused: %s\n", l2.last);
            drum_free(m2);
            free(b);
        }
        drum_free(m);
    }
    printf("%s: 400 states at rest on the release time, %d past theta_start (by up to %.3g rad, %.3g of the "
           "allowance), %d refused\n",
           refused ? "FAIL" : "ok", past, worst, worst_units, refused);
    if (refused) test_failures++;
}

/* Counters the next release or CVODE step would overflow (signed, so undefined behaviour), and
 * the largest count a double output still reports exactly, which must load. */
static void avalanches_max(unsigned char *b) { put_u64(b, OFF_COUNT(0), INT64_MAX); }
static void steps_max(unsigned char *b) { put_u64(b, OFF_COUNT(1), INT64_MAX - 10); }
static void jac_2p53p1(unsigned char *b) { put_u64(b, OFF_COUNT(3), (UINT64_C(1) << 53) + 1); }
static void avalanches_2p53(unsigned char *b) { put_u64(b, OFF_COUNT(0), UINT64_C(1) << 53); }

/* A state the loader takes although CVODE cannot make a step from it (U_4 = 1e150 m/s drives
 * theta to 90 deg in the first trial step): the discard must leave it as it was loaded, byte for
 * byte, time included, with finite outputs. */
static void discard_keeps_state(void)
{
    unsigned char *b = malloc(state_len);
    memcpy(b, real[S_FLOWING], state_len);
    put_f64(b, OFF_U(4), 1e150);
    at_step_point(b);
    log_seen l = {0};
    drum *m = instance(&l);
    if (drum_state_load(m, b, state_len) != DRUM_OK) {
        FAIL("flowing, U_4 = 1e150: refused (%s)", l.last);
    } else {
        const double t = drum_time(m);
        const drum_status st = drum_advance(m, t + 0.05);
        unsigned char *after = save(m);
        size_t differ = state_len;
        for (size_t k = OFF_T; k < state_len && differ == state_len; k++)
            if (after[k] != b[k] && !(k >= OFF_COUNT(1) && k < OFF_THETA) && !(k >= OFF_PJ(0) && k < OFF_PJ(3)))
                differ = k; /* solver counts move */
        double y[DRUM_Y_COUNT];
        drum_outputs(m, y);
        int finite = 1;
        for (int i = 0; i < DRUM_Y_COUNT; i++) finite = finite && isfinite(y[i]);
        if (st != DRUM_DISCARD)
            FAIL("flowing, U_4 = 1e150: the step returned %d, not a discard", (int)st);
        else if (differ != state_len)
            FAIL("flowing, U_4 = 1e150: the discard changed the state from byte %zu on (theta %.17g, was %.17g)",
                 differ, y[DRUM_Y_theta], get_f64(b, OFF_THETA));
        else if (!finite)
            FAIL("flowing, U_4 = 1e150: outputs not finite after the discard");
        else
            printf("ok: flowing, U_4 = 1e150: taken, and its discarded step left it as loaded\n");
        free(after);
    }
    drum_free(m);
    free(b);
}

/* A state saved at rest, part way from a stop to the next release, continues as the run that
 * was never saved: to the bit, through the release and the avalanche after it. The rest motion
 * and the release time are computed from the rest anchor; a load that re-based it on the saved
 * (t, theta) moved theta by a rounding, and the release and everything after it with it
 * (measured with the loader re-basing the anchor: theta up to 4.4e-16 rad apart, other outputs
 * differing too, over the 4 s after the load). */
static void restore_at_rest_continues(void)
{
    log_seen l1 = {0}, l2 = {0};
    drum *a = instance(&l1), *b = instance(&l2);
    drum_set_omega(a, 0.1);
    for (double t = 0.0; t < 1.8; t += 0.0137) drum_advance(a, t); /* past the first stop, an odd grid */
    const int at_rest = output(a, DRUM_Y_flowing) == 0.0 && output(a, DRUM_Y_avalanches) >= 1.0;
    unsigned char *s = save(a);
    const int loaded = drum_state_load(b, s, state_len) == DRUM_OK;
    int same = 1;
    double worst = 0.0;
    for (int k = 1; k <= 300 && loaded; k++) {
        const double t = drum_time(a) + 0.0137;
        drum_advance(a, t);
        drum_advance(b, t);
        double ya[DRUM_Y_COUNT], yb[DRUM_Y_COUNT];
        drum_outputs(a, ya);
        drum_outputs(b, yb);
        if (memcmp(ya, yb, sizeof ya) != 0) same = 0;
        worst = fmax(worst, fabs(ya[DRUM_Y_theta] - yb[DRUM_Y_theta]));
    }
    const double av = output(a, DRUM_Y_avalanches);
    printf("%s: restored at rest at t = 1.8 s, continued to %.2f s (%g avalanches): outputs %s, theta %.3g rad apart\n",
           at_rest && loaded && same && av >= 2.0 ? "ok" : "FAIL", drum_time(a), av, same ? "bit-identical" : "differ",
           worst);
    if (!(at_rest && loaded && same && av >= 2.0)) test_failures++;
    free(s);
    drum_free(a);
    drum_free(b);
}

int main(void)
{
    make_real_states();
    restore_at_rest_continues();
    expect("the initial state", S_START, as_saved, 1, "");
    expect("a state flowing", S_FLOWING, as_saved, 1, "");
    expect("a state at rest after an avalanche", S_STOPPED, as_saved, 1, "");
    expect("at rest, h_3 = -9.8e184", S_STOPPED, h_huge, 0, "torque");
    expect("flowing, U at the centre = 1e250", S_FLOWING, u_huge, 0, "velocity");
    expect("flowing, U_5 = -1.1e227", S_FLOWING, u_square_overflows, 0, "velocity");
    expect("flowing, U_5 = 1e154", S_FLOWING, u_square_finite, 1, "");
    expect("theta_stop = NaN", S_STOPPED, theta_stop_nan, 0, "theta_stop");
    expect("format version 1", S_FLOWING, version_1, 0, "version 1, this model reads version 3");
    expect("integrator 7", S_FLOWING, integ_unknown, 0, "unknown integrator");
    expect("theta_stop = inf", S_FLOWING, theta_stop_inf, 0, "theta_stop");
    expect("at rest, h = +-1 cm", S_STOPPED, h_cm, 1, "");
    expect("at rest, theta = theta_start + 0.1", S_STOPPED, rest_beyond, 0, "theta_start");
    expect("at rest, theta = -theta_start - 0.1", S_START, rest_beyond_neg, 0, "theta_start");
    expect("at rest, theta = theta_start + 1e-9", S_STOPPED, rest_beyond_1e9, 0, "theta_start");
    expect("at rest, theta = theta_start + 0.1, Omega = t = 1e300", S_STOPPED, rest_beyond_huge_omega, 0,
           "theta_start");
    expect("at rest, theta = theta_start", S_STOPPED, rest_at_start, 1, "");
    expect("at rest, theta = theta_start + 2 ulp", S_STOPPED, rest_2ulp, 1, "");
    expect("at rest, the rest anchor's angle off by 1e-3 rad", S_STOPPED, rest_anchor_off, 0, "rest anchor");
    expect("at rest, the rest anchor after t", S_STOPPED, rest_anchor_late, 0, "rest anchor");
    expect("flowing, the rest anchor NaN", S_FLOWING, rest_anchor_nan, 0, "rest anchor");
    expect("at rest, U_4 = 1 mm/s", S_STOPPED, rest_moving, 0, "at rest");
    expect("flowing, theta = theta_start + 0.1", S_FLOWING, flowing_steep, 1, "");
    expect("avalanches = 2^63 - 1", S_START, avalanches_max, 0, "counter");
    expect("steps = 2^63 - 11, flowing", S_FLOWING, steps_max, 0, "counter");
    expect("jac_evals = 2^53 + 1", S_FLOWING, jac_2p53p1, 0, "counter");
    expect("avalanches = 2^53", S_STOPPED, avalanches_2p53, 1, "");
    rest_on_release_time();
    discard_keeps_state();
    return test_done("test_state_load");
}
