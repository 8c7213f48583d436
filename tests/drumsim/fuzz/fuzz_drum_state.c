/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_drum_state.c: libFuzzer target for drum_state_load, which reads the model part of the
 * bytes a master hands fmi2DeSerializeFMUstate. The FMU's checksum only catches damage, not a
 * forged or stale state, so every byte here is untrusted.
 *
 * A refused state must be refused with a logged one-line error and leave the instance as it
 * was. An accepted one must be a state the model can live with:
 *  - it is kept exactly: saving it gives back the input (the parameters compared by value, as
 *    the loader compares them, since -0.0 passes for 0.0 and saves as the instance's own);
 *  - save -> load -> save in a fresh instance gives identical bytes;
 *  - its outputs are finite, and so are they after drum_advance by 0.05 s unless that returns
 *    a discard or an error (which it must log);
 *  - the two instances holding it advance identically (the restore is deterministic), to a
 *    state that loads again, since the model made it. */
#include "fuzz_drum_state.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define PARAMS_AT 16u /* src/drum_state.c: the parameters follow the 16-byte header */

typedef struct {
    int errors;    /* DRUM_LOG_ERROR messages seen */
    int malformed; /* a message that is empty or more than one line */
} log_seen;

static void logger(void *ctx, drum_log_kind kind, const char *message)
{
    log_seen *l = ctx;
    if (kind == DRUM_LOG_ERROR) l->errors++;
    if (!message[0] || strchr(message, '\n')) l->malformed = 1;
}

static drum *instance(int N, log_seen *l)
{
    drum *m = fuzz_state_instance(N, logger, l);
    if (!m) __builtin_trap(); /* default parameters must always build */
    return m;
}

static unsigned char *saved(const drum *m)
{
    const size_t n = drum_state_size(m);
    unsigned char *b = malloc(n);
    if (!b || drum_state_save(m, b, n) != DRUM_OK) __builtin_trap();
    return b;
}

static int outputs_finite(drum *m)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    for (int i = 0; i < DRUM_Y_COUNT; i++)
        if (!isfinite(y[i])) return 0;
    return 1;
}

static void refused(drum *m, const log_seen *l, drum_status st, const unsigned char *before)
{
    if (st != DRUM_ERROR || l->errors == 0 || l->malformed) __builtin_trap();
    unsigned char *after = saved(m);
    if (memcmp(before, after, drum_state_size(m)) != 0) __builtin_trap(); /* half loaded */
    free(after);
}

static void accepted(drum *m, int N, const log_seen *l, const unsigned char *state, size_t len)
{
    const size_t n = drum_state_size(m);
    const size_t values_at = PARAMS_AT + 8u * DRUM_P_COUNT;
    if (l->errors || l->malformed || n != len) __builtin_trap();
    unsigned char *a = saved(m);
    if (memcmp(a, state, PARAMS_AT) != 0 || memcmp(a + values_at, state + values_at, n - values_at) != 0)
        __builtin_trap();
    for (size_t k = PARAMS_AT; k < values_at; k += 8) {
        double x, y;
        memcpy(&x, a + k, 8); /* the format is little-endian, and so are the hosts this runs on */
        memcpy(&y, state + k, 8);
        if (!(x == y)) __builtin_trap();
    }

    log_seen l2 = {0, 0};
    drum *m2 = instance(N, &l2);
    if (drum_state_load(m2, a, n) != DRUM_OK) __builtin_trap();
    unsigned char *b = saved(m2);
    if (memcmp(a, b, n) != 0) __builtin_trap();
    if (!outputs_finite(m)) __builtin_trap();

    const double t_end = drum_time(m) + 0.05;
    const int errors = l->errors;
    const drum_status s1 = drum_advance(m, t_end), s2 = drum_advance(m2, t_end);
    if (s1 < DRUM_OK || s1 > DRUM_ERROR || s1 != s2) __builtin_trap();
    if (s1 <= DRUM_WARNING && (drum_time(m) != t_end || !outputs_finite(m))) __builtin_trap();
    /* a discard is logged as a warning, an error as an error */
    if (s1 == DRUM_ERROR && l->errors == errors) __builtin_trap();
    if (l->malformed) __builtin_trap();
    free(a);
    free(b);
    a = saved(m);
    b = saved(m2);
    if (memcmp(a, b, n) != 0) __builtin_trap();
    /* whatever the step did, the model is in a state of its own making, which must load again
     * (a check in the loader stricter than the model would refuse it) */
    drum_free(m2);
    log_seen l3 = {0, 0};
    m2 = instance(N, &l3);
    if (drum_state_load(m2, a, n) != DRUM_OK) __builtin_trap();
    free(a);
    free(b);
    drum_free(m2);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    const int N = fuzz_state_grid(data[0]);
    const unsigned char *state = data + 1;
    const size_t len = size - 1;
    log_seen l = {0, 0};
    drum *m = instance(N, &l);
    unsigned char *before = saved(m);
    const drum_status st = drum_state_load(m, state, len);
    if (st != DRUM_OK)
        refused(m, &l, st, before);
    else
        accepted(m, N, &l, state, len);
    free(before);
    drum_free(m);
    return 0;
}
