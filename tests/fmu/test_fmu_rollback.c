/* SPDX-License-Identifier: BSD-2-Clause */
/* Rollback that continues exactly. The projection stepper is a one-step method whose state is
 * all of its history (src/drum_state.c), and it never shortens a step to land on a
 * communication point (the look-ahead step; outputs between steps interpolate). So a state
 * saved mid-avalanche, at a communication point inside a projection step, and restored, must
 * continue bit-identical to the run that was never interrupted, whatever the communication
 * steps after the restore, in the same instance (fmi2SetFMUstate) and in a fresh one (from
 * the serialized bytes), as a Maestro-like master rolls back.
 *
 * Scene: the defaults (N = 200, Omega = 0.02 rad/s, solver = auto, which is the projection
 * stepper throughout an avalanche of this scene), the first avalanche (released at 4.36 s,
 * at rest by 4.91 s). Communication steps are binary fractions, 1/1024 s (about 1 ms), 1/128
 * s (about 10 ms) and random multiples of 1/1024 s up to 1/64 s, so that every communication
 * time is exact and the same double in every run: the comparison is then bit for bit, with no
 * tolerance, at every point two runs share. The state is saved at t = 4.5 s, where a projection
 * step of about 0.7 ms is under way. Compared: theta, flux, torque, theta_dot, theta_stop,
 * depth, mass, moment, flowing, avalanches and the steps counter. */
#include "testkit.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static fmu_api api;
static test_log lg;
enum { NOUT = 11, PER_S = 1024 };
#define T_SAVE 4.5
#define T_END 5.5
static const char *const names[NOUT] = {"theta", "flux",   "torque",  "theta_dot",  "theta_stop", "depth",
                                        "mass",  "moment", "flowing", "avalanches", "steps"};
static double (*ref)[NOUT]; /* the uninterrupted run at every 1/1024 s */
static const int NPTS = (int)(T_END * PER_S) + 1;

static fmi2Component open_one(void)
{
    static const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    fmi2Component c = test_init_mode(&api, "rollback", &cb);
    if (!c) {
        printf("FAIL: no instance\n");
        exit(1);
    }
    CHECK(test_set(&api, c, "Omega", 0.02) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    return c;
}

static void read_out(fmi2Component c, double *y)
{
    for (int j = 0; j < NOUT; j++) y[j] = test_get(&api, c, names[j]);
}

/* Steps c from t to T_END with steps of `ticks`/1024 s (ticks 0: random 1..16), comparing with
 * the reference at every point. Returns the number of points compared, -1 on a difference. */
static int follow(fmi2Component c, double t, int ticks, const char *what, uint64_t seed)
{
    int k = (int)(t * PER_S), points = 0;
    while (k < NPTS - 1) {
        int d = ticks;
        if (!d) {
            seed = seed * 6364136223846793005u + 1442695040888963407u;
            d = 1 + (int)((seed >> 33) % 16);
        }
        if (k + d > NPTS - 1) d = NPTS - 1 - k;
        const double h = (double)d / PER_S;
        if (api.DoStep(c, (double)k / PER_S, h, fmi2True) != fmi2OK) {
            printf("FAIL: %s: DoStep at t = %g refused: %s\n", what, (double)k / PER_S, lg.last);
            test_failures++;
            return -1;
        }
        k += d;
        double y[NOUT];
        read_out(c, y);
        points++;
        for (int j = 0; j < NOUT; j++)
            if (memcmp(&y[j], &ref[k][j], sizeof(double)) != 0) {
                printf("FAIL: %s: at t = %.9g s %s = %.17g, uninterrupted %.17g\n", what, (double)k / PER_S, names[j],
                       y[j], ref[k][j]);
                test_failures++;
                return -1;
            }
    }
    printf("ok: %s: %d points from t = %g s to %g s bit-identical\n", what, points, t, T_END);
    return points;
}

int main(int argc, char **argv)
{
    if (argc < 2 || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "rollback");
    ref = calloc((size_t)NPTS, sizeof *ref);
    fmi2Component a = open_one();
    read_out(a, ref[0]);
    for (int k = 0; k < NPTS - 1; k++) {
        CHECK(api.DoStep(a, (double)k / PER_S, 1.0 / PER_S, fmi2True) == fmi2OK);
        read_out(a, ref[k + 1]);
    }
    const int ks = (int)(T_SAVE * PER_S);
    printf("uninterrupted run: flowing at %g s: %g, theta = %.9f rad; at %g s flowing %g, theta_stop %.9f rad, "
           "%.0f steps\n",
           T_SAVE, ref[ks][8], ref[ks][0], T_END, ref[NPTS - 1][8], ref[NPTS - 1][4], ref[NPTS - 1][10]);
    CHECK(ref[ks][8] == 1.0 && ref[NPTS - 1][8] == 0.0);
    api.FreeInstance(a);

    /* to the save point with 1/128 s steps, save, go on */
    fmi2Component b = open_one();
    for (int k = 0; k < ks; k += 8) CHECK(api.DoStep(b, (double)k / PER_S, 8.0 / PER_S, fmi2True) == fmi2OK);
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(b, &s) == fmi2OK);
    size_t size = 0;
    CHECK(api.SerializedFMUstateSize(b, s, &size) == fmi2OK);
    fmi2Byte *bytes = malloc(size);
    CHECK(api.SerializeFMUstate(b, s, bytes, size) == fmi2OK);
    follow(b, T_SAVE, 8, "saved at 4.5 s, on with 1/128 s", 0);
    CHECK(api.SetFMUstate(b, s) == fmi2OK);
    follow(b, T_SAVE, 1, "restored in the same instance, 1/1024 s", 0);
    CHECK(api.SetFMUstate(b, s) == fmi2OK);
    follow(b, T_SAVE, 0, "restored in the same instance, random steps", 7);

    fmi2Component c = open_one();
    fmi2FMUstate s2 = NULL;
    CHECK(api.DeSerializeFMUstate(c, bytes, size, &s2) == fmi2OK);
    CHECK(api.SetFMUstate(c, s2) == fmi2OK);
    follow(c, T_SAVE, 8, "restored in a fresh instance, 1/128 s", 0);
    CHECK(api.SetFMUstate(c, s2) == fmi2OK);
    follow(c, T_SAVE, 0, "restored in a fresh instance, random steps", 99);
    CHECK(api.SetFMUstate(c, s2) == fmi2OK);
    follow(c, T_SAVE, 1, "restored in a fresh instance, 1/1024 s", 0);
    api.FreeFMUstate(b, &s);
    api.FreeFMUstate(c, &s2);
    api.FreeInstance(b);
    api.FreeInstance(c);
    free(bytes);
    free(ref);
    return test_done("test_fmu_rollback");
}
