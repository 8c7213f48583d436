/* SPDX-License-Identifier: BSD-2-Clause */
/* Instances are independent: two side by side, stepped alternately, and two in threads
 * give bit for bit what each gives alone. The instance name is copied, and the logger gets
 * back each instance's own componentEnvironment and name. */
#include "testkit.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

enum { STEPS = 200 };
static const double H = 0.05;

typedef struct {
    double theta_0, omega;
} setup;

typedef struct {
    double theta[STEPS], torque[STEPS], flux[STEPS];
    int avalanches[STEPS];
} trace;

static const setup A = {0.5235987755982988, 0.02}, B = {0.55, -0.05};

static fmi2Component start(fmu_api *api, const char *name, const fmi2CallbackFunctions *cb, setup s)
{
    fmi2Component c = test_init_mode(api, name, cb);
    CHECK(test_set(api, c, "theta_0", s.theta_0) == fmi2OK);
    CHECK(test_set(api, c, "Omega", s.omega) == fmi2OK);
    CHECK(api->ExitInitializationMode(c) == fmi2OK);
    return c;
}

static void step(fmu_api *api, fmi2Component c, int k, trace *tr)
{
    CHECK(api->DoStep(c, k * H, H, fmi2True) == fmi2OK);
    tr->theta[k] = test_get(api, c, "theta");
    tr->torque[k] = test_get(api, c, "torque");
    tr->flux[k] = test_get(api, c, "flux");
    tr->avalanches[k] = (int)test_get(api, c, "avalanches");
}

static void run_alone(fmu_api *api, const char *name, setup s, trace *tr)
{
    test_log lg;
    test_log_init(&lg, name);
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    fmi2Component c = start(api, name, &cb, s);
    for (int k = 0; k < STEPS; k++) step(api, c, k, tr);
    api->FreeInstance(c);
    CHECK(lg.bad_calls == 0);
}

static int same(const trace *x, const trace *y) { return memcmp(x, y, sizeof *x) == 0; }

static fmu_api api;
static trace ref_a, ref_b;

static void side_by_side(void)
{
    test_log la, lb;
    test_log_init(&la, "a");
    test_log_init(&lb, "b");
    const fmi2CallbackFunctions ca = TEST_CALLBACKS(&la), cbb = TEST_CALLBACKS(&lb);
    fmi2Component a = start(&api, "a", &ca, A), b = start(&api, "b", &cbb, B);
    CHECK(a != b);
    trace ta, tb;
    for (int k = 0; k < STEPS; k++) {
        step(&api, a, k, &ta);
        step(&api, b, k, &tb);
    }
    CHECK(same(&ta, &ref_a));
    CHECK(same(&tb, &ref_b));
    /* Errors of one instance go to its own logger, under its own name. */
    CHECK(api.DoStep(a, 0.0, H, fmi2True) == fmi2Error);
    CHECK(la.errors == 1 && lb.errors == 0);
    api.FreeInstance(a);
    CHECK(api.DoStep(b, STEPS * H, H, fmi2True) == fmi2OK); /* b lives on */
    api.FreeInstance(b);
    CHECK(la.bad_calls == 0 && lb.bad_calls == 0);
}

typedef struct {
    const char *name;
    setup s;
    trace tr;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    run_alone(&api, j->name, j->s, &j->tr);
    return NULL;
}

static void threads(void)
{
    for (int round = 0; round < 3; round++) {
        static job ja, jb;
        ja = (job){.name = "thread-a", .s = A};
        jb = (job){.name = "thread-b", .s = B};
        pthread_t pa, pb;
        CHECK(pthread_create(&pa, NULL, worker, &ja) == 0);
        CHECK(pthread_create(&pb, NULL, worker, &jb) == 0);
        pthread_join(pa, NULL);
        pthread_join(pb, NULL);
        CHECK(same(&ja.tr, &ref_a));
        CHECK(same(&jb.tr, &ref_b));
    }
}

static void name_is_copied(void)
{
    test_log lg;
    test_log_init(&lg, "copied-name");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    char *name = malloc(32);
    strcpy(name, "copied-name");
    fmi2Component c = test_instantiate(&api, name, &cb, 0);
    memset(name, 'X', 31);
    free(name);
    CHECK(api.DoStep(c, 0.0, H, fmi2True) == fmi2Error);
    CHECK(lg.errors == 1 && lg.bad_calls == 0);
    api.FreeInstance(c);
}

int main(int argc, char **argv)
{
    if (argc != 2 || fmu_api_load(&api, argv[1])) return 2;
    run_alone(&api, "ref-a", A, &ref_a);
    run_alone(&api, "ref-b", B, &ref_b);
    CHECK(!same(&ref_a, &ref_b));
    for (int k = 0; k < STEPS; k++) CHECK(isfinite(ref_a.theta[k]) && isfinite(ref_b.theta[k]));
    side_by_side();
    threads();
    name_is_copied();
    fmu_api_unload(&api);
    return test_done("test_fmu_instances");
}
