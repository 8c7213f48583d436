/* drum_state_load against forged states. The states start as real ones, saved by the model at
 * rest and while flowing on N = 8; each case changes one field and says whether the loader must
 * take it or refuse it. A refused state must be refused with a logged error naming what is
 * wrong, and must leave the instance as it was; a taken one must save back to the same bytes.
 * The cases are the values a fuzzer or a review found taken as fmi2OK although the model then
 * misbehaved (see the git log of src/drum_state.c), and legal edge values next to them, so that
 * a check cannot be made so strict that states the model itself saves are refused.
 *
 * Fields are addressed through the layout documented in src/drum_state.c. */
#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { N = 8 };

static int failures;
#define FAIL(...) do { printf("FAIL: " __VA_ARGS__); printf("\n"); failures++; } while (0)

/* src/drum_state.c: 16-byte header, P parameters, t, Omega, theta_stop, four counters, theta,
 * h_0..h_{N-1}, U_1..U_{N-1} */
#define OFF_T (16u + 8u * DRUM_P_COUNT)
#define OFF_OMEGA (OFF_T + 8u)
#define OFF_THETA_STOP (OFF_T + 16u)
#define OFF_COUNT(k) (OFF_T + 24u + 8u * (k))
#define OFF_THETA (OFF_T + 56u)
#define OFF_H(i) (OFF_THETA + 8u + 8u * (i))
#define OFF_U(j) (OFF_H(N) + 8u * ((j) - 1u))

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

static drum *instance(log_seen *l)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_N] = N;
    drum *m = drum_create(p, 0.0, logger, l);
    if (!m) {
        printf("FAIL: no instance at N = %d\n", N);
        exit(1);
    }
    return m;
}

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
        if (st != DRUM_OK) FAIL("%s: refused (%s)", what, l.last);
        else if (memcmp(after, b, state_len) != 0) FAIL("%s: does not save back to the same bytes", what);
        else if (!finite) FAIL("%s: taken with non-finite outputs", what);
        else printf("ok: %s: taken\n", what);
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
/* a finite centre velocity whose flux overflows */
static void u_huge(unsigned char *b) { put_f64(b, OFF_U(N / 2), 1e250); }
static void theta_stop_nan(unsigned char *b) { put_f64(b, OFF_THETA_STOP, NAN); }
static void theta_stop_inf(unsigned char *b) { put_f64(b, OFF_THETA_STOP, INFINITY); }
/* legal: a surface a centimetre high, which the model can hold (tests/model/test_torque.c) */
static void h_cm(unsigned char *b)
{
    for (unsigned i = 0; i < N; i++) put_f64(b, OFF_H(i), (i < N / 2 ? -0.01 : 0.01) * (i % 2 ? 1 : -1));
}

int main(void)
{
    make_real_states();
    expect("the initial state", S_START, as_saved, 1, "");
    expect("a state flowing", S_FLOWING, as_saved, 1, "");
    expect("a state at rest after an avalanche", S_STOPPED, as_saved, 1, "");
    expect("at rest, h_3 = -9.8e184", S_STOPPED, h_huge, 0, "torque");
    expect("flowing, U at the centre = 1e250", S_FLOWING, u_huge, 0, "flux");
    expect("theta_stop = NaN", S_STOPPED, theta_stop_nan, 0, "theta_stop");
    expect("theta_stop = inf", S_FLOWING, theta_stop_inf, 0, "theta_stop");
    expect("at rest, h = +-1 cm", S_STOPPED, h_cm, 1, "");
    if (failures) printf("%d failure(s)\n", failures);
    return failures != 0;
}
