/* SPDX-License-Identifier: BSD-2-Clause */
/* Serialized FMU states whose FMU-level fields contradict each other, resealed so that the
 * checksum holds: fmi2DeSerializeFMUstate refuses each with fmi2Error and a message naming the
 * fields, makes no FMU state, and leaves the instance as it was. What is refused is what
 * fmi2SetupExperiment and the state table never let an instance get to: a stopTime before the
 * startTime, a time before the startTime or past the stopTime, an instantiated or
 * initialization-mode code with a model that has moved, a stepping code with parameters that
 * do not form a valid set. A genuine state at the stopTime still loads. */
#include "testkit.h"
#include "fmu_vars.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static fmu_api api;
static test_log lg;

/* Offsets of format 1 (fmu/fmu_serialize.c): length at 12, guid length at 20, then the guid,
 * the state code, the parameter count and parameters, the input count and inputs, start, stop
 * and current time, the stop-defined byte, the model length. */
typedef struct {
    size_t code, params, start, stop, time, stop_defined;
} layout;

static uint64_t get_le(const unsigned char *p, int n)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++) v |= (uint64_t)p[i] << (8 * i);
    return v;
}

static void put_le(unsigned char *p, uint64_t v, int n)
{
    for (int i = 0; i < n; i++) p[i] = (unsigned char)(v >> (8 * i));
}

static void put_real(unsigned char *p, double x)
{
    uint64_t v;
    memcpy(&v, &x, sizeof v);
    put_le(p, v, 8);
}

static layout layout_of(const unsigned char *b)
{
    layout l;
    l.code = 24 + (size_t)get_le(b + 20, 4);
    l.params = l.code + 8;
    l.start = l.params + 8 * DRUM_P_COUNT + 4 + 8 * FMU_IN_COUNT;
    l.stop = l.start + 8;
    l.time = l.stop + 8;
    l.stop_defined = l.time + 8;
    return l;
}

static void reseal(unsigned char *b, size_t n)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n - 8; i++) h = (h ^ b[i]) * 0x100000001b3ull;
    put_le(b + n - 8, h, 8);
}

static unsigned char *serialized(fmi2Component c, size_t *n)
{
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(c, &s) == fmi2OK);
    CHECK(api.SerializedFMUstateSize(c, s, n) == fmi2OK);
    unsigned char *b = malloc(*n);
    CHECK(b && api.SerializeFMUstate(c, s, (fmi2Byte *)b, *n) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);
    return b;
}

/* Refused with a message holding every needle; the instance steps on as if never asked. */
static void refused(fmi2Component c, const unsigned char *b, size_t n, const char *what, const char *needle1,
                    const char *needle2)
{
    fmi2Real t0 = NAN, t1 = NAN;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t0) == fmi2OK);
    const double theta0 = test_get(&api, c, "theta");
    fmi2FMUstate s = NULL;
    const int errors = lg.errors;
    const fmi2Status st = api.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, &s);
    CHECK_MSG(st == fmi2Error, "%s: fmi2DeSerializeFMUstate returned %d", what, (int)st);
    CHECK_MSG(s == NULL, "%s: an FMU state was made", what);
    CHECK_MSG(lg.errors == errors + 1 && strstr(lg.last, needle1) && strstr(lg.last, needle2),
              "%s: logged \"%s\" (%d errors), expected \"%s\" and \"%s\"", what, lg.last, lg.errors - errors, needle1,
              needle2);
    if (s) CHECK(api.SetFMUstate(c, s) == fmi2OK && api.FreeFMUstate(c, &s) == fmi2OK);
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t1) == fmi2OK);
    CHECK_MSG(t1 == t0 && test_get(&api, c, "theta") == theta0, "%s: the instance changed", what);
}

static fmi2Component at_one_second(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_instantiate(&api, "forged", cb, 0);
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "Omega", 0.05) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    for (int k = 0; k < 8; k++) CHECK(api.DoStep(c, 0.125 * k, 0.125, fmi2True) == fmi2OK);
    return c;
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "forged");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    fmi2Component c = at_one_second(&cb);
    size_t n = 0;
    unsigned char *good = serialized(c, &n), *b = malloc(n);
    const layout l = layout_of(good);
    CHECK(get_le(good + 12, 8) == n && get_le(good + l.code, 4) == 3); /* stepComplete */

    /* the genuine state loads (and the forgeries below differ from it in one field each) */
    fmi2FMUstate s = NULL;
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)good, n, &s) == fmi2OK && s != NULL);
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);

#define FORGE(stmt, what, n1, n2)                                                                                      \
    do {                                                                                                               \
        memcpy(b, good, n);                                                                                            \
        stmt;                                                                                                          \
        reseal(b, n);                                                                                                  \
        refused(c, b, n, what, n1, n2);                                                                                \
    } while (0)

    FORGE(put_real(b + l.stop, 0.5), "stopTime 0.5 < time 1", "past stopTime = 0.5", "time 1");
    FORGE(put_real(b + l.start, 20.0), "startTime 20 > stopTime 10", "stopTime = 10", "startTime = 20");
    FORGE(put_real(b + l.start, 2.0), "startTime 2 > time 1", "before startTime = 2", "time 1");
    FORGE(put_le(b + l.code, 1, 4), "instantiated at t = 1", "instantiated", "time 1");
    FORGE(put_le(b + l.code, 2, 4), "initializationMode at t = 1", "initializationMode", "time 1");
    FORGE(put_real(b + l.params + 8 * DRUM_P_theta1, 0.69);
          put_real(b + l.params + 8 * DRUM_P_theta2, 0.5), "theta1 > theta2 in stepComplete", "theta1", "stepComplete");

    /* terminated exactly at stopTime, as a run that went to its end: accepted */
    memcpy(b, good, n);
    put_real(b + l.stop, 1.0);
    put_le(b + l.code, 5, 4);
    reseal(b, n);
    s = NULL;
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, &s) == fmi2OK && s != NULL);
    CHECK(api.SetFMUstate(c, s) == fmi2OK && api.FreeFMUstate(c, &s) == fmi2OK);
    CHECK(api.DoStep(c, 1.0, 0.1, fmi2True) == fmi2Error); /* terminated */
    CHECK(api.Reset(c) == fmi2OK);

    free(b);
    free(good);
    api.FreeInstance(c);
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_forged_state");
}
