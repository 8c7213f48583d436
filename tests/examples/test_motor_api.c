/* SPDX-License-Identifier: BSD-2-Clause */
/* DCMotorPI.so through its FMI API, as a host loads it (dlopen): what it refuses and that a
 * refusal changes nothing, its saved states (a forged one is refused), and instances in
 * threads, which must not meet (each must give the bits of a run alone).
 * Usage: test_motor_api DCMotorPI.so */
#include "fmi2_motor.h"
#include "testkit.h"

#include <math.h>
#include <stddef.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GUID "{5f3e2a64-9d1c-4b7e-a0f2-6c1d8e4b9a31}"
enum { VR_OMEGA_REF = 0, VR_T_LOAD = 1, VR_OMEGA = 2, VR_CURRENT = 3, VR_R = 5, VR_L = 6 };

static fmu_api api;

static fmi2Component make(const char *name, const fmi2CallbackFunctions *cb)
{
    return api.Instantiate(name, fmi2CoSimulation, GUID, "", cb, fmi2False, fmi2False);
}

static double get(fmi2Component c, fmi2ValueReference vr)
{
    double v = NAN;
    api.GetReal(c, &vr, 1, &v);
    return v;
}

static int start(fmi2Component c, double w_ref, double t_load)
{
    fmi2ValueReference vr[2] = {VR_OMEGA_REF, VR_T_LOAD};
    double v[2] = {w_ref, t_load};
    return api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) || api.EnterInitializationMode(c) ||
           api.SetReal(c, vr, 2, v) || api.ExitInitializationMode(c);
}

/* n steps of h with the set point stepped at step n/2; the speed at the end. */
static double run(fmi2Component c, int n, double h, double w0, double w1)
{
    fmi2ValueReference vr = VR_OMEGA_REF;
    for (int k = 0; k < n; k++) {
        double w = k < n / 2 ? w0 : w1;
        if (api.SetReal(c, &vr, 1, &w) || api.DoStep(c, k * h, (k + 1) * h - k * h, fmi2True)) return NAN;
    }
    return get(c, VR_OMEGA);
}

static void refusals(void)
{
    test_log log;
    test_log_init(&log, NULL);
    fmi2CallbackFunctions cb = TEST_CALLBACKS(&log);
    CHECK_MSG(api.Instantiate("m", fmi2CoSimulation, "{wrong}", "", &cb, fmi2False, fmi2False) == NULL,
              "a wrong GUID was accepted");
    CHECK_MSG(log.errors == 1 && strstr(log.last, "GUID"), "the wrong GUID was not named: %s", log.last);
    CHECK_MSG(api.Instantiate("m", fmi2ModelExchange, GUID, "", &cb, fmi2False, fmi2False) == NULL,
              "Model Exchange was accepted");
    CHECK_MSG(api.DoStep(NULL, 0, 0.01, fmi2True) == fmi2Error && api.SetReal(NULL, NULL, 0, NULL) == fmi2Error,
              "a NULL instance was not refused");
    fmi2Component c = make("m", &cb);
    CHECK_MSG(c != NULL, "fmi2Instantiate failed: %s", log.last);
    if (!c) return;
    CHECK_MSG(api.DoStep(c, 0, 0.01, fmi2True) == fmi2Error, "fmi2DoStep before initialization was accepted");
    /* One bad value among good ones: nothing is stored. */
    fmi2ValueReference vr[2] = {VR_R, VR_L};
    double v[2] = {2.0, -1.0};
    CHECK_MSG(api.SetReal(c, vr, 2, v) == fmi2Error, "L = -1 was accepted");
    CHECK_MSG(get(c, VR_R) == 1.0 && get(c, VR_L) == 1e-3, "a refused call changed R or L: %g %g", get(c, VR_R),
              get(c, VR_L));
    CHECK_MSG(strstr(log.last, "L = -1") && strstr(log.last, "0 < L <= 10 H"),
              "the message does not name L and its "
              "range: %s",
              log.last);
    double nan = NAN;
    fmi2ValueReference in = VR_T_LOAD;
    CHECK_MSG(api.SetReal(c, &in, 1, &nan) == fmi2Error && get(c, VR_T_LOAD) == 0.0, "T_load = NaN was accepted");
    fmi2ValueReference unknown = 999;
    CHECK_MSG(api.SetReal(c, &unknown, 1, v) == fmi2Error, "value reference 999 was accepted");
    CHECK_MSG(start(c, 0.02, 1.6) == 0, "the start failed: %s", log.last);
    double one = 2.0;
    fmi2ValueReference r = VR_R;
    CHECK_MSG(api.SetReal(c, &r, 1, &one) == fmi2Error && get(c, VR_R) == 1.0,
              "a fixed parameter changed in step mode");
    CHECK_MSG(api.DoStep(c, 0.5, 0.01, fmi2True) == fmi2Error, "a step from the wrong time was accepted");
    CHECK_MSG(api.DoStep(c, 0, 0, fmi2True) == fmi2Error, "a step of 0 s was accepted");
    CHECK_MSG(api.DoStep(c, 0, NAN, fmi2True) == fmi2Error, "a step of NaN s was accepted");
    CHECK_MSG(api.DoStep(c, 0, 0.01, fmi2True) == fmi2OK, "a good step after refused ones failed: %s", log.last);
    CHECK_MSG(log.bad_calls == 0, "the logger got %d malformed calls", log.bad_calls);
    api.FreeInstance(c);
}

static void states(void)
{
    test_log log;
    test_log_init(&log, NULL);
    fmi2CallbackFunctions cb = TEST_CALLBACKS(&log);
    fmi2Component c = make("s", &cb);
    if (!c || start(c, 0.02, 1.6)) {
        CHECK_MSG(0, "the start failed: %s", log.last);
        return;
    }
    run(c, 100, 0.01, 0.02, 0.3);
    fmi2FMUstate st = NULL;
    CHECK_MSG(api.GetFMUstate(c, &st) == fmi2OK, "fmi2GetFMUstate failed");
    size_t n = 0;
    api.SerializedFMUstateSize(c, st, &n);
    char *buf = malloc(n), *bad = malloc(n);
    CHECK_MSG(api.SerializeFMUstate(c, st, buf, n) == fmi2OK, "fmi2SerializeFMUstate failed");
    fmi2FMUstate back = NULL;
    CHECK_MSG(api.DeSerializeFMUstate(c, buf, n - 1, &back) == fmi2Error, "a short state was accepted");
    for (size_t i = 0; i < n; i++) bad[i] = (char)(i * 37u + 11u);
    CHECK_MSG(api.DeSerializeFMUstate(c, bad, n, &back) == fmi2Error, "bytes of no state were accepted");
    /* A forged state: the right tag and size, a parameter out of range. */
    memcpy(bad, buf, n);
    double neg = -1.0;
    memcpy(bad + offsetof(motor_saved, m.p), &neg, sizeof neg);
    CHECK_MSG(api.DeSerializeFMUstate(c, bad, n, &back) == fmi2Error, "a state with R = -1 was accepted");
    CHECK_MSG(api.DeSerializeFMUstate(c, buf, n, &back) == fmi2OK, "its own state was refused: %s", log.last);
    fmi2ValueReference vr = VR_OMEGA_REF;
    double w = 0.3, a[3], b[3];
    for (int k = 0; k < 50; k++) api.SetReal(c, &vr, 1, &w), api.DoStep(c, 1.0 + k * 0.01, 0.01, fmi2True);
    fmi2ValueReference outs[3] = {VR_OMEGA, VR_CURRENT, 15};
    api.GetReal(c, outs, 3, a);
    CHECK_MSG(api.SetFMUstate(c, back) == fmi2OK, "fmi2SetFMUstate failed");
    for (int k = 0; k < 50; k++) api.SetReal(c, &vr, 1, &w), api.DoStep(c, 1.0 + k * 0.01, 0.01, fmi2True);
    api.GetReal(c, outs, 3, b);
    CHECK_MSG(memcmp(a, b, sizeof a) == 0, "the restored state did not continue bit for bit");
    api.FreeFMUstate(c, &st);
    api.FreeFMUstate(c, &back);
    free(buf), free(bad);
    api.FreeInstance(c);
}

typedef struct {
    double w1, result;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    test_log log;
    test_log_init(&log, NULL);
    fmi2CallbackFunctions cb = TEST_CALLBACKS(&log);
    fmi2Component c = make("t", &cb);
    j->result = c && !start(c, 0.02, 1.6) ? run(c, 2000, 0.001, 0.02, j->w1) : NAN;
    if (c) api.FreeInstance(c);
    return NULL;
}

static void threads(void)
{
    enum { N = 4 };
    job alone[N], together[N];
    pthread_t th[N];
    for (int i = 0; i < N; i++) alone[i].w1 = together[i].w1 = 0.1 * (i + 1) * (i % 2 ? -1 : 1);
    for (int i = 0; i < N; i++) worker(&alone[i]);
    for (int i = 0; i < N; i++) pthread_create(&th[i], NULL, worker, &together[i]);
    for (int i = 0; i < N; i++) pthread_join(th[i], NULL);
    for (int i = 0; i < N; i++)
        CHECK_MSG(memcmp(&alone[i].result, &together[i].result, sizeof(double)) == 0 && isfinite(alone[i].result),
                  "instance %d: %.17g in a thread, %.17g alone", i, together[i].result, alone[i].result);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 1;
    refusals();
    states();
    threads();
    fmu_api_unload(&api);
    printf("test_motor_api: %s\n", test_failures ? "FAILED" : "all checks passed");
    return test_failures ? 1 : 0;
}
