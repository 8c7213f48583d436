/* SPDX-License-Identifier: BSD-2-Clause */
/* What the projection stepper's model tests share (test_proj_cfl.c, test_proj_rest.c): a
 * CHECK_MSG of tests/testkit.h, src/drum_state.c's byte layout at N = 200, an instance with
 * solver = projection and a logger that counts, byte access to a saved state, and two real
 * states of the default scene: mid-avalanche (t = 4.66 s, inside a projection step) and at
 * rest after the first avalanche. Header-only, included by one translation unit per test. */
#ifndef DRUMFMU_TEST_PROJ_STATE_KIT_H
#define DRUMFMU_TEST_PROJ_STATE_KIT_H

#include "drum.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { N = 200 };
#define DEG (180.0 / M_PI)

#include "testkit.h"

/* src/drum_state.c's layout */
#define OFF_REGIME 12u
#define OFF_T (16u + 8u * DRUM_P_COUNT)
#define OFF_OMEGA (OFF_T + 8u)
#define OFF_THETA (OFF_T + 56u)
#define OFF_H(i) (OFF_THETA + 8u + 8u * (i))
#define OFF_U(j) (OFF_H(N) + 8u * ((j)-1u))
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

static inline void logger(void *ctx, drum_log_kind kind, const char *message)
{
    log_seen *l = ctx;
    if (kind == DRUM_LOG_WARNING) l->warnings++;
    if (kind == DRUM_LOG_ERROR) l->errors++;
    if (kind == DRUM_LOG_EVENT && strstr(message, "pile at rest")) l->stops++;
    if (kind != DRUM_LOG_SOLVER) snprintf(l->last, sizeof l->last, "%s", message);
}

static inline drum *instance(log_seen *l)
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

static inline unsigned char *save(const drum *m)
{
    unsigned char *b = malloc(len);
    if (!b || drum_state_save(m, b, len) != DRUM_OK) {
        printf("FAIL: cannot save\n");
        exit(1);
    }
    return b;
}

static inline uint64_t get_u64(const unsigned char *b, size_t at)
{
    uint64_t u = 0;
    for (int k = 0; k < 8; k++) u |= (uint64_t)b[at + k] << (8 * k);
    return u;
}
static inline void put_u64(unsigned char *b, size_t at, uint64_t v)
{
    for (int k = 0; k < 8; k++) b[at + k] = (unsigned char)(v >> (8 * k));
}
static inline double get_f64(const unsigned char *b, size_t at)
{
    uint64_t u = get_u64(b, at);
    double v;
    memcpy(&v, &u, 8);
    return v;
}
static inline void put_f64(unsigned char *b, size_t at, double v)
{
    uint64_t u;
    memcpy(&u, &v, 8);
    put_u64(b, at, u);
}

static inline double out(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

static unsigned char *rest_state, *flow_state;
static double real_stop; /* theta_stop [deg] of the real run's first avalanche */

static inline void make_states(void)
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

#endif
