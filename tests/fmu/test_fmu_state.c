/* SPDX-License-Identifier: BSD-2-Clause */
/* FMU state: get, set, serialize and deserialize. Restoring the same state twice and
 * running on gives bit-identical outputs, in this instance or in a fresh one, from a copy
 * or from its bytes; and a restored run continues the uninterrupted one (two identical
 * restores prove nothing if the restore itself is wrong): to 1e-12 rad from a state saved at
 * rest before the first release; to the bit from one saved while the projection stepper
 * flows; within the solver's two-run tolerance from one saved while CVODE flows; and, every
 * output and counter, to round-off from one saved at rest after a stop. Damaged,
 * short, foreign or other-version bytes are refused; a state the model cannot load puts
 * the instance in the error state, from which it is still freed or reset cleanly. */
#include "testkit.h"
#include "fmu_vars.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { STEPS = 120, NOUT = 13 };
static const double H = 0.05;
static const char *const outputs[NOUT] = {"theta",      "flux",       "torque",   "theta_dot", "flowing",
                                          "avalanches", "theta_stop", "depth",    "mass",      "moment",
                                          "steps",      "rhs_evals",  "jac_evals"};
static fmu_api api;
static test_log lg;
/* The outputs and mass, moment must be bit-identical; with --counters also the solver
 * counters (steps, rhs_evals, jac_evals), which the model restores from the state too. */
static int ncompare = 10;

typedef struct {
    double y[STEPS][NOUT];
} trace;

/* Runs STEPS steps from the instance's current time. */
static void run(fmi2Component c, trace *tr)
{
    double t = 0.0;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
    for (int k = 0; k < STEPS; k++) {
        fmi2Status st = api.DoStep(c, t, H, fmi2False);
        CHECK_MSG(st == fmi2OK, "DoStep at t = %g returned %d", t, (int)st);
        CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
        for (int j = 0; j < NOUT; j++) tr->y[k][j] = test_get(&api, c, outputs[j]);
    }
}

/* Bit for bit; the first difference is printed, to tell a glue fault from a model one. */
static int same(const trace *a, const trace *b)
{
    for (int k = 0; k < STEPS; k++)
        for (int j = 0; j < ncompare; j++)
            if (memcmp(&a->y[k][j], &b->y[k][j], sizeof(double)) != 0) {
                fprintf(stderr, "step %d: %s = %.17g vs %.17g\n", k, outputs[j], a->y[k][j], b->y[k][j]);
                return 0;
            }
    return 1;
}

/* Positions in outputs[]. */
enum {
    O_THETA,
    O_FLUX,
    O_TORQUE,
    O_THETA_DOT,
    O_FLOWING,
    O_AVALANCHES,
    O_THETA_STOP,
    O_DEPTH,
    O_MASS,
    O_MOMENT,
    O_STEPS,
    O_RHS,
    O_JAC
};

/* A state saved at rest, restored: the rest motion is exact (theta advances by Omega dt, no
 * solver runs), and the release that follows happens at theta_start from the same surface,
 * with CVODE started afresh there in both runs. The restored run re-bases its rest motion
 * on the saved (t, theta), which can move theta by an ulp (1.1e-16 rad measured) and the
 * release by ulp / Omega ~ 1e-14 s, i.e. by ~1e-14 rad at |theta_dot| <= 1 rad/s: 1e-12 rad
 * holds with room, at rest and through the avalanche after it. */
static void continues_from_rest(const trace *uninterrupted, const trace *restored)
{
    double worst = 0.0;
    int at = 0, flowing = 0;
    for (int k = 0; k < STEPS; k++) {
        const double d = fabs(uninterrupted->y[k][O_THETA] - restored->y[k][O_THETA]);
        flowing += uninterrupted->y[k][O_FLOWING] != 0.0;
        if (d > worst || isnan(d)) worst = d, at = k;
    }
    printf("test_fmu_state: restored at rest vs uninterrupted, %d steps (%d flowing): worst |dtheta| = %.3g rad "
           "at step %d (bound 1e-12)\n",
           STEPS, flowing, worst, at);
    CHECK_MSG(flowing > 0, "the runs from the rest state never reached the release");
    CHECK_MSG(worst <= 1e-12, "restored at rest: |theta - theta_uninterrupted| = %.3g rad at step %d > 1e-12 rad",
              worst, at);
}

/* docs/model.md eq. 82: K = delta I0 sqrt(g cos theta) / (d dmu), U = (4/35) K D^(5/2), so
 * D(U) = (35 |U| / (4 K))^(2/5) and, with Q = U D, D = (35 |Q| / (4 K))^(2/7). */
static double K_at(fmi2Component c, double theta)
{
    const double dmu = tan(test_get(&api, c, "theta2")) - tan(test_get(&api, c, "theta1"));
    const double delta = test_get(&api, c, "mu_w") / test_get(&api, c, "W");
    return delta * test_get(&api, c, "I0") * sqrt(test_get(&api, c, "g") * cos(theta)) / (test_get(&api, c, "d") * dmu);
}
static double depth_at(fmi2Component c, double U, double theta)
{
    return pow(35.0 * fabs(U) / (4.0 * K_at(c, theta)), 0.4);
}
static double depth_of_flux(fmi2Component c, double Q, double theta)
{
    return pow(35.0 * fabs(Q) / (4.0 * K_at(c, theta)), 2.0 / 7.0);
}

/* A state saved while flowing under CVODE (solver = cvode), restored: CVODE restarts cold
 * from it (src/drum_state.c), so the restored run follows another step sequence and the two
 * differ by what two error-controlled solutions differ by. theta: 10 rtol |theta| + 1e-7
 * rad, the two-run bound of tests/physics/test_phys_comm_step.c. flux = U D(U) at the
 * centre, D regularised as D(sqrt(U^2 + u_reg^2)), so d(flux)/dU <= (7/5) D and D <= D0 +
 * D(u_reg), D0 the depth that carries the uninterrupted run's flux (eq. 82, from the
 * parameters: the depth output is not used, it is under test): the same two-run allowance
 * on U, 10 (rtol |U| + atol_U), with atol_U = drum_atol_u (include/drum.h), gives
 * 14 (rtol |flux| + atol_U (D0 + D(u_reg))).
 * flowing must agree at each point: the stop times differ by about the theta difference
 * over Omega (~1e-6 s), and a 0.05 s grid point falls between them with probability ~2e-5. */
static void continues_from_flow(fmi2Component c, const trace *uninterrupted, const trace *restored, int n)
{
    const double rtol = test_get(&api, c, "rtol"), u_reg = test_get(&api, c, "u_reg");
    const double atol_u = test_atol_u(&api, c);
    double worst_th = 0.0, ratio_th = 0.0, worst_q = 0.0, ratio_q = 0.0;
    int flowing = 0;
    for (int k = 0; k < n; k++) {
        const double *a = uninterrupted->y[k], *b = restored->y[k];
        const double dth = fabs(a[O_THETA] - b[O_THETA]), tol_th = 10.0 * rtol * fabs(a[O_THETA]) + 1e-7;
        const double depth = depth_of_flux(c, a[O_FLUX], a[O_THETA]) + depth_at(c, u_reg, a[O_THETA]);
        const double dq = fabs(a[O_FLUX] - b[O_FLUX]);
        const double tol_q = 14.0 * (rtol * fabs(a[O_FLUX]) + atol_u * depth);
        flowing += a[O_FLOWING] != 0.0;
        if (dth > worst_th) worst_th = dth;
        if (dth / tol_th > ratio_th) ratio_th = dth / tol_th;
        if (dq > worst_q) worst_q = dq;
        if (dq / tol_q > ratio_q) ratio_q = dq / tol_q;
        CHECK_MSG(dth <= tol_th, "restored while flowing, step %d: |dtheta| = %.3g rad > %.3g rad", k, dth, tol_th);
        CHECK_MSG(dq <= tol_q, "restored while flowing, step %d: |dflux| = %.3g m2/s > %.3g m2/s (flux %.6g)", k, dq,
                  tol_q, a[O_FLUX]);
        CHECK_MSG(a[O_FLOWING] == b[O_FLOWING], "restored while flowing, step %d: flowing %g vs %g", k, a[O_FLOWING],
                  b[O_FLOWING]);
    }
    printf("test_fmu_state: cvode, restored while flowing vs uninterrupted, %d steps (%d flowing): worst |dtheta| = "
           "%.3g rad (%.3g of its bound), worst |dflux| = %.3g m2/s (%.3g of its bound)\n",
           n, flowing, worst_th, ratio_th, worst_q, ratio_q);
    CHECK_MSG(uninterrupted->y[0][O_FLOWING] == 1.0, "the state was not saved while flowing");
}

static fmi2Component started_with(const fmi2CallbackFunctions *cb, double solver)
{
    fmi2Component c = test_init_mode(&api, "state", cb);
    CHECK(test_set(&api, c, "Omega", 0.02) == fmi2OK);
    CHECK(test_set(&api, c, "solver", solver) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    return c;
}

static fmi2Component started(const fmi2CallbackFunctions *cb) { return started_with(cb, 1.0); }

static void advance_to(fmi2Component c, double t_end)
{
    double t = 0.0;
    CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
    while (t < t_end - 1e-9) {
        CHECK(api.DoStep(c, t, H, fmi2True) == fmi2OK);
        CHECK(api.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK);
    }
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

static void put_le(unsigned char *p, uint64_t v, int n)
{
    for (int i = 0; i < n; i++) p[i] = (unsigned char)(v >> (8 * i));
}

static uint64_t get_le(const unsigned char *p, int n)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++) v |= (uint64_t)p[i] << (8 * i);
    return v;
}

static void reseal(unsigned char *b, size_t n)
{
    put_le(b + 12, n, 8);
    put_le(b + n - 8, fnv1a(b, n - 8), 8);
}

static unsigned char *serialize(fmi2Component c, fmi2FMUstate s, size_t *n)
{
    *n = 0;
    CHECK(api.SerializedFMUstateSize(c, s, n) == fmi2OK);
    unsigned char *b = malloc(*n);
    CHECK(api.SerializeFMUstate(c, s, (fmi2Byte *)b, *n) == fmi2OK);
    return b;
}

static void refused_bytes(fmi2Component c, const unsigned char *b, size_t n, const char *needle)
{
    fmi2FMUstate s = NULL;
    int errors = lg.errors;
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, &s) == fmi2Error);
    CHECK(s == NULL);
    CHECK_MSG(lg.errors == errors + 1 && strstr(lg.last, needle), "expected \"%s\", got \"%s\"", needle, lg.last);
}

/* Offsets of format 1 (fmu/fmu_serialize.c): magic 0, version 8, length 12, guid 20. */
static void bad_buffers(fmi2Component c, const unsigned char *good, size_t n)
{
    unsigned char *b = malloc(n + 16);
    memcpy(b, good, n);
    b[n / 2] ^= 0x40;
    refused_bytes(c, b, n, "checksum");
    memcpy(b, good, n);
    refused_bytes(c, b, n - 1, "long");
    refused_bytes(c, b, 10, "too short");
    refused_bytes(c, NULL, n, "too short");
    memcpy(b + n, "\0\0\0\0\0\0\0\0", 8);
    refused_bytes(c, b, n + 8, "long");
    b[0] = 'X';
    refused_bytes(c, b, n, "magic");
    memcpy(b, good, n);
    put_le(b + 8, 2, 4);
    reseal(b, n);
    refused_bytes(c, b, n, "version 2");
    memcpy(b, good, n);
    b[24 + 3] ^= 1;
    reseal(b, n);
    refused_bytes(c, b, n, "guid");
    free(b);
}

/* A well-formed buffer whose model part is cut to 3 bytes: the glue accepts its shape,
 * the model refuses its content. */
static unsigned char *truncated_model(const unsigned char *good, size_t n, size_t *out_n)
{
    size_t g = (size_t)get_le(good + 20, 4);
    size_t at = 24 + g + 4 + 4 + 8 * DRUM_P_COUNT + 4 + 8 * FMU_IN_COUNT + 3 * 8 + 1; /* model length */
    CHECK(at + 8 < n);
    size_t m = 3, total = at + 8 + m + 8;
    unsigned char *b = calloc(1, total);
    memcpy(b, good, at + 8 + m);
    put_le(b + at, m, 8);
    reseal(b, total);
    *out_n = total;
    return b;
}

/* A well-formed, resealed buffer whose model part claims a grid of n_forged cells (and has
 * the length that grid needs, zeros past the real data) while its parameters keep this
 * instance's N: the model must refuse it before writing a single cell. */
static unsigned char *forged_grid(const unsigned char *good, size_t n, uint32_t n_forged, size_t *out_n)
{
    size_t g = (size_t)get_le(good + 20, 4);
    size_t at = 24 + g + 4 + 4 + 8 * DRUM_P_COUNT + 4 + 8 * FMU_IN_COUNT + 3 * 8 + 1; /* model length */
    size_t m_old = (size_t)get_le(good + at, 8);
    size_t m_new = 16 + 8 * (DRUM_P_COUNT + 3 + 4 + 2 * (size_t)n_forged + 10); /* src/drum_state.c */
    size_t total = at + 8 + m_new + 8;
    unsigned char *b = calloc(1, total);
    CHECK(b && at + 8 + m_old + 8 == n);
    memcpy(b, good, at + 8 + (m_old < m_new ? m_old : m_new));
    put_le(b + at, m_new, 8);
    put_le(b + at + 8 + 8, n_forged, 4);
    reseal(b, total);
    *out_n = total;
    return b;
}

static void forged_grids(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = started(cb);
    advance_to(c, 1.0);
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(c, &s) == fmi2OK);
    size_t n = 0;
    unsigned char *good = serialize(c, s, &n);
    const uint32_t forged[] = {100, 400};
    for (int k = 0; k < 2; k++) {
        size_t bad_n = 0;
        unsigned char *bad = forged_grid(good, n, forged[k], &bad_n);
        fmi2FMUstate f = NULL;
        CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)bad, bad_n, &f) == fmi2OK);
        int errors = lg.errors;
        CHECK(api.SetFMUstate(c, f) == fmi2Error);
        CHECK_MSG(lg.errors > errors &&
                      strstr(lg.all, forged[k] == 100 ? "holds N = 100 cells" : "holds N = 400 cells"),
                  "forged N = %u: \"%s\"", forged[k], lg.last);
        CHECK(api.FreeFMUstate(c, &f) == fmi2OK);
        /* the good state still restores and steps */
        CHECK(api.SetFMUstate(c, s) == fmi2OK);
        CHECK(api.DoStep(c, 1.0, H, fmi2True) == fmi2OK);
        CHECK(api.SetFMUstate(c, s) == fmi2OK);
        free(bad);
    }
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);
    free(good);
    api.FreeInstance(c);
}

static void round_trips(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = started(cb);
    advance_to(c, 3.0); /* at rest */
    fmi2FMUstate at_rest = NULL, flowing = NULL;
    CHECK(api.GetFMUstate(c, &at_rest) == fmi2OK && at_rest);
    trace first, again, bytes, fresh, flow1, flow2;
    run(c, &first); /* uninterrupted, through the release near t = 4.4 s */

    CHECK(api.SetFMUstate(c, at_rest) == fmi2OK);
    run(c, &again);
    continues_from_rest(&first, &again);
    CHECK(api.SetFMUstate(c, at_rest) == fmi2OK);
    trace again2;
    run(c, &again2);
    CHECK(same(&again, &again2));

    /* The state as bytes, back in this instance. */
    size_t n = 0;
    unsigned char *b = serialize(c, at_rest, &n);
    fmi2FMUstate back = NULL;
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, &back) == fmi2OK && back);
    size_t n2 = 0;
    unsigned char *b2 = serialize(c, back, &n2);
    CHECK(n2 == n && memcmp(b, b2, n) == 0);
    CHECK(api.SetFMUstate(c, back) == fmi2OK);
    run(c, &bytes);
    CHECK(same(&bytes, &again));

    /* ... and in a fresh instance that was never initialized. */
    fmi2Component d = test_instantiate(&api, "state", cb, 0);
    fmi2FMUstate in_d = NULL;
    CHECK(api.DeSerializeFMUstate(d, (const fmi2Byte *)b, n, &in_d) == fmi2OK);
    CHECK(api.SetFMUstate(d, in_d) == fmi2OK);
    run(d, &fresh);
    CHECK(same(&fresh, &again));
    CHECK(api.FreeFMUstate(d, &in_d) == fmi2OK && in_d == NULL);
    api.FreeInstance(d);

    /* A state saved while flowing (the first avalanche, released at 4.36 s, stops near
     * 4.9 s): flow1 goes on uninterrupted. The projection stepper integrates it (solver
     * auto), whose step sequence is a function of the state alone (docs/model.md section 4):
     * the restored run is the uninterrupted one to the bit. */
    CHECK(api.SetFMUstate(c, at_rest) == fmi2OK);
    advance_to(c, 4.6);
    CHECK(api.GetFMUstate(c, &flowing) == fmi2OK);
    run(c, &flow1);
    CHECK_MSG(flow1.y[0][O_FLOWING] == 1.0, "the state was not saved while flowing");
    CHECK(api.SetFMUstate(c, flowing) == fmi2OK);
    run(c, &flow2);
    CHECK_MSG(same(&flow1, &flow2),
              "restored while flowing, the projection stepper's run is not the uninterrupted one");
    trace flow3;
    CHECK(api.SetFMUstate(c, flowing) == fmi2OK);
    run(c, &flow3);
    CHECK(same(&flow2, &flow3));

    /* An existing state handed to fmi2GetFMUstate is overwritten. */
    CHECK(api.GetFMUstate(c, &flowing) == fmi2OK && flowing);

    bad_buffers(c, b, n);
    run(c, &flow1); /* refusals left the instance working */

    CHECK(api.FreeFMUstate(c, &at_rest) == fmi2OK && at_rest == NULL);
    CHECK(api.FreeFMUstate(c, &flowing) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &back) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &back) == fmi2OK); /* NULL: nothing to do */
    free(b);
    free(b2);
    api.FreeInstance(c);
}

/* Restored at rest, the rest motion is re-based on the saved (t, theta), which moves theta by
 * an ulp u (continues_from_rest), and with it the next release time by u / Omega. Bounds:
 *  - the counters, flowing and avalanches: exact;
 *  - theta and theta_stop: 10 u max|theta_dot| / Omega, the angle a release shifted by u / Omega
 *    moves (5e-14 rad here; measured 3.2e-15);
 *  - flux, torque, theta_dot, depth: 3e-13 of the largest value of the run, ten times the
 *    largest measured (2.7e-14, theta_dot and depth), which is a hundred ulps of each;
 *  - mass and moment, round-off themselves: no larger than the uninterrupted run's largest.
 * A state whose h or U were held in single precision misses these by six orders. */
static void after_stop_agree(const trace *a, const trace *b, const char *where)
{
    double worst[NOUT] = {0}, range[NOUT] = {0};
    for (int k = 0; k < STEPS; k++)
        for (int j = 0; j < NOUT; j++) {
            const double d = fabs(a->y[k][j] - b->y[k][j]);
            if (d > worst[j] || isnan(d)) worst[j] = d;
            range[j] = fmax(range[j], fabs(a->y[k][j]));
        }
    const double omega = 0.02, u = DBL_EPSILON * range[O_THETA];
    double tol[NOUT];
    for (int j = 0; j < NOUT; j++) tol[j] = 3e-13 * range[j];
    tol[O_THETA] = tol[O_THETA_STOP] = 10.0 * u * range[O_THETA_DOT] / omega;
    tol[O_MASS] = range[O_MASS], tol[O_MOMENT] = range[O_MOMENT];
    tol[O_FLOWING] = tol[O_AVALANCHES] = tol[O_STEPS] = tol[O_RHS] = tol[O_JAC] = 0.0;
    printf("test_fmu_state: restored after a stop, %s, worst difference (bound):", where);
    for (int j = 0; j < NOUT; j++) {
        printf(" %s %.3g (%.3g)", outputs[j], worst[j], tol[j]);
        CHECK_MSG(worst[j] <= tol[j], "restored after a stop, %s: %s differs by %.3g, bound %.3g", where, outputs[j],
                  worst[j], tol[j]);
    }
    printf("\n");
}

/* The same under CVODE (solver = cvode), which restarts cold from a restored state: the two
 * runs agree within the two-run tolerance of continues_from_flow. */
static void flow_restore_cvode(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = started_with(cb, 3.0);
    advance_to(c, 4.6);
    fmi2FMUstate flowing = NULL;
    CHECK(api.GetFMUstate(c, &flowing) == fmi2OK);
    trace flow1, flow2, flow3;
    run(c, &flow1);
    CHECK(api.SetFMUstate(c, flowing) == fmi2OK);
    run(c, &flow2);
    continues_from_flow(c, &flow1, &flow2, (int)lround(1.0 / H)); /* the following second */
    CHECK(api.SetFMUstate(c, flowing) == fmi2OK);
    run(c, &flow3);
    CHECK(same(&flow2, &flow3));
    CHECK(api.FreeFMUstate(c, &flowing) == fmi2OK);
    api.FreeInstance(c);
}

/* A state saved at rest after a stop carries what the stop wrote: theta_stop, avalanches
 * and the integrator counters. Saved at 14 s (the first avalanche stopped near 4.9 s, the
 * second is released near 16 s) and restored, here and from its bytes in a fresh instance,
 * every output, counters included, follows the uninterrupted run to the bit, through the
 * second avalanche. */
static void after_stop(const fmi2CallbackFunctions *cb)
{
    const int saved_ncompare = ncompare;
    ncompare = NOUT;
    fmi2Component c = started(cb);
    advance_to(c, 14.0);
    CHECK_MSG(test_get(&api, c, "avalanches") == 1.0 && test_get(&api, c, "flowing") == 0.0,
              "not at rest after one avalanche at 14 s");
    CHECK_MSG(test_get(&api, c, "theta_stop") != test_get(&api, c, "theta_0"), "theta_stop not written by the stop");
    CHECK_MSG(test_get(&api, c, "steps") > 0.0, "no integrator steps counted by the stop");
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(c, &s) == fmi2OK);
    trace first, again, fresh;
    run(c, &first);
    CHECK_MSG(first.y[STEPS - 1][O_AVALANCHES] == 2.0 && first.y[STEPS - 1][O_FLOWING] == 0.0,
              "the run from 14 s did not go through the second avalanche (avalanches %g)",
              first.y[STEPS - 1][O_AVALANCHES]);
    CHECK(api.SetFMUstate(c, s) == fmi2OK);
    run(c, &again);
    after_stop_agree(&first, &again, "in this instance");
    size_t n = 0;
    unsigned char *b = serialize(c, s, &n);
    fmi2Component d = test_instantiate(&api, "state", cb, 0);
    fmi2FMUstate in_d = NULL;
    CHECK(api.DeSerializeFMUstate(d, (const fmi2Byte *)b, n, &in_d) == fmi2OK);
    CHECK(api.SetFMUstate(d, in_d) == fmi2OK);
    run(d, &fresh);
    after_stop_agree(&first, &fresh, "in a fresh instance");
    CHECK(api.FreeFMUstate(d, &in_d) == fmi2OK);
    api.FreeInstance(d);
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);
    free(b);
    api.FreeInstance(c);
    ncompare = saved_ncompare;
}

/* A state saved before initialization brings back the start values and that state. */
static void early_state(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = test_instantiate(&api, "state", cb, 0);
    fmi2FMUstate s0 = NULL;
    CHECK(api.GetFMUstate(c, &s0) == fmi2OK);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK);
    CHECK(test_set(&api, c, "R", 0.2) == fmi2OK);
    CHECK(api.ExitInitializationMode(c) == fmi2OK);
    advance_to(c, 1.0);
    CHECK(api.SetFMUstate(c, s0) == fmi2OK);
    CHECK(api.EnterInitializationMode(c) == fmi2OK); /* back in the instantiated state */
    CHECK(test_get(&api, c, "R") == fmu_param_var(DRUM_P_R)->start);
    CHECK(test_get(&api, c, "theta") == fmu_param_var(DRUM_P_theta_0)->start);
    CHECK(api.FreeFMUstate(c, &s0) == fmi2OK);
    api.FreeInstance(c);
}

static void error_state(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = started(cb);
    advance_to(c, 1.0);
    fmi2FMUstate s = NULL;
    CHECK(api.GetFMUstate(c, &s) == fmi2OK);
    size_t n = 0, bad_n = 0;
    unsigned char *b = serialize(c, s, &n);
    unsigned char *bad = truncated_model(b, n, &bad_n);
    fmi2FMUstate broken = NULL;
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)bad, bad_n, &broken) == fmi2OK);
    int errors = lg.errors;
    CHECK(api.SetFMUstate(c, broken) == fmi2Error);
    CHECK(lg.errors > errors);
    CHECK(api.DoStep(c, 1.0, H, fmi2True) == fmi2Error && strstr(lg.last, "state error"));
    /* error: a good state brings it back */
    CHECK(api.SetFMUstate(c, s) == fmi2OK);
    CHECK(api.DoStep(c, 1.0, H, fmi2True) == fmi2OK);
    /* error again, then reset */
    CHECK(api.SetFMUstate(c, broken) == fmi2Error);
    CHECK(api.Reset(c) == fmi2OK);
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
    /* error again, then freed from there */
    CHECK(api.SetFMUstate(c, broken) == fmi2Error);
    CHECK(api.FreeFMUstate(c, &broken) == fmi2OK);
    CHECK(api.FreeFMUstate(c, &s) == fmi2OK);
    api.FreeInstance(c);
    free(b);
    free(bad);
}

/* States the host never frees go with the instance that made them (FMI 2.0, 2.1.5); the
 * fmu_valgrind test and the sanitizer pass see a leak otherwise. A state made by one
 * instance may be freed through another. */
static void left_to_free_instance(const fmi2CallbackFunctions *cb)
{
    fmi2Component c = started(cb), d = started(cb);
    advance_to(c, 1.0);
    fmi2FMUstate a = NULL, b = NULL, e = NULL, lent = NULL;
    CHECK(api.GetFMUstate(c, &a) == fmi2OK);
    CHECK(api.GetFMUstate(c, &a) == fmi2OK); /* overwritten in place */
    CHECK(api.GetFMUstate(c, &lent) == fmi2OK);
    size_t n = 0;
    unsigned char *bytes = serialize(c, a, &n);
    CHECK(api.DeSerializeFMUstate(c, (const fmi2Byte *)bytes, n, &b) == fmi2OK);
    CHECK(api.DeSerializeFMUstate(d, (const fmi2Byte *)bytes, n, &e) == fmi2OK);
    CHECK(api.SetFMUstate(d, lent) == fmi2OK);
    CHECK(api.FreeFMUstate(d, &lent) == fmi2OK && lent == NULL); /* c's state, freed through d */
    CHECK(api.Reset(c) == fmi2OK);                               /* states outlive a reset */
    CHECK(api.SetFMUstate(c, b) == fmi2OK);
    api.FreeInstance(c); /* a and b are still allocated */
    CHECK(api.SetFMUstate(d, e) == fmi2OK);
    CHECK(api.DoStep(d, 1.0, H, fmi2True) == fmi2OK);
    api.FreeInstance(d); /* e too */
    free(bytes);
}

int main(int argc, char **argv)
{
    const int counters = argc == 3 && strcmp(argv[2], "--counters") == 0;
    if ((argc != 2 && !counters) || fmu_api_load(&api, argv[1])) return 2;
    test_log_init(&lg, "state");
    const fmi2CallbackFunctions cb = TEST_CALLBACKS(&lg);
    if (counters) {
        ncompare = NOUT;
        round_trips(&cb);
    } else {
        round_trips(&cb);
        flow_restore_cvode(&cb);
        after_stop(&cb);
        early_state(&cb);
        error_state(&cb);
        forged_grids(&cb);
        left_to_free_instance(&cb);
    }
    CHECK(lg.bad_calls == 0);
    fmu_api_unload(&api);
    return test_done("test_fmu_state");
}
