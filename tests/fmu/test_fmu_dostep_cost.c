/* SPDX-License-Identifier: BSD-2-Clause */
/* One fmi2DoStep of a pile at rest (Omega = 0, nothing flows) must cost next to nothing:
 * the glue's share is a state check, a time check and two locale switches. The best of a
 * few batches is compared against a bound, so a busy machine does not fail it. */
#include "testkit.h"

#include <stdlib.h>
#include <time.h>

enum { BATCH = 200000, BATCHES = 7 };

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

int main(int argc, char **argv)
{
    fmu_api api;
    if (argc < 2 || fmu_api_load(&api, argv[1])) return 2;
    /* A benchmark, not a test: speed is written down (docs/benchmarks.md), never asserted.
     * With a limit given it says whether the aim was met, and still exits 0. */
    const double limit_ns = argc > 2 ? atof(argv[2]) : 100.0;
    test_log lg;
    test_log_init(&lg, "cost");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    fmi2Component c = test_init_mode(&api, "cost", &cb);
    CHECK(test_set(&api, c, "Omega", 0.0) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);

    const double h = 0.01;
    double t = 0.0, best = 1e30;
    int failures = 0;
    for (int b = 0; b < BATCHES; b++) {
        const double t0 = now_ns();
        for (int k = 0; k < BATCH; k++, t += h) failures += api.DoStep(c, t, h, fmi2True) != fmi2OK;
        const double per = (now_ns() - t0) / BATCH;
        if (per < best) best = per;
    }
    CHECK(failures == 0);
    CHECK(lg.count == 0); /* nothing was logged, so nothing was formatted */
    printf("fmi2DoStep at rest: %.1f ns per call (best of %d batches of %d; limit %.0f ns)\n", best, BATCHES, BATCH,
           limit_ns);
    printf("aim of %.0f ns: %s\n", limit_ns, best < limit_ns ? "met" : "NOT met");
    api.FreeInstance(c);
    fmu_api_unload(&api);
    return test_done("test_fmu_dostep_cost");
}
