/* SPDX-License-Identifier: BSD-2-Clause */
/* Stiff and extreme cases (docs/stability.md), driven through the FMI API of the built .fmu.
 *
 *   test_stability <RotatingDrum.so> <case>      one case (what ctest runs)
 *   test_stability <RotatingDrum.so> --list      the case names
 *   test_stability <RotatingDrum.so> --all       every case, each in a child process with a
 *                                                watchdog, then a markdown table (docs/stability.md)
 *
 * Every case asserts, after every fmi2DoStep it makes:
 *   - the call returned fmi2OK, or fmi2Warning with a logged message (the documented warnings:
 *     W > R at fmi2ExitInitializationMode, the model's validity warning for Omega);
 *   - every output (theta flux torque theta_dot flowing avalanches theta_stop depth) and every
 *     diagnostic (mass moment steps rhs_evals jac_evals) is finite;
 *   - |mass| and |moment| are at round-off (bounds below);
 *   - |theta| and |theta_stop| < 90 deg (a steeper surface is not a pile; cos(theta) enters
 *     sqrt(g cos theta)), depth >= 0, flowing is 0 or 1, avalanches never decreases;
 *   - at rest, theta_dot == Omega exactly (docs/model.md section 5, fact 1);
 * plus what each case is about (below). CPU time is measured and printed, never asserted.
 * Only the cvode_fail case expects a failed step, and asserts how it fails. */
#define _GNU_SOURCE
#include "testkit.h"
#include "fmu_vars.h"

#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define DEG (M_PI / 180.0)

static fmu_api api;

/* Defaults of modelDescription.xml that the cases reason with. */
static const double R0 = 0.144, THETA_0 = 30.0 * DEG, THETA_START = 35.0 * DEG, OMEGA0 = 0.02;

/* Round-off bounds of the invariants. mass = sum h_i dx and moment = sum x_i h_i dx are zero
 * in exact arithmetic (drum_internal.h); in floating point h_i = g_i + x_i theta rounds at the
 * scale R |theta|, so each CVODE step adds at most 2 u |theta| R^2 to the mass (R^3 to the
 * moment), u = eps/2 (derived in tests/physics/test_phys_invariants.c). All of one sign over
 * 1e6 steps that would be the former 2^20 eps R^2; but the roundings are not one-signed:
 * the one-signed part (corrections dropped below half an ulp of g_i) was measured at ~4.5 u R^2
 * per 1700-step avalanche, 2.6e-3 u R^2 per step, and the model removes it at every stop;
 * the rest is a random walk, whose typical size (an estimate, not a bound) for a run of K
 * steps, none taken out at a stop (continuous flow), with |theta| < pi/2 (asserted below) is
 * sqrt(K) pi u R^2, plus 2.6e-3 K u R^2 one-signed, which for
 * K = 1e5 (no case takes more than 6.1e4) is 993 + 260 = 1.3e3 u R^2. KEPS = 2^10 gives
 * 2^10 eps R^2 = 2048 u R^2 = 4.7e-15 m^2 (R = 0.144 m), 1.6 times that, and 140 times the
 * largest measured over the cases (14.5 u R^2 = 3.3e-17 m^2, reversal; moment 15 u R^3,
 * N_4000). A discretisation that leaks mass by a truncation error (O(dx^2), O(rtol)) fails
 * it by orders of magnitude, and so does a wall flux of 1e-14 m^2/s over a second of flow,
 * which the former bound let through. */
static const double KEPS = 1024.0; /* 2^10 */

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static const char *st_name(fmi2Status s)
{
    static const char *const n[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
    return (unsigned)s < 6 ? n[s] : "?";
}

typedef struct {
    const char *name;
    double value;
} setting;

/* One FMU instance and what was seen of it. */
typedef struct {
    const char *label;
    fmi2Component c;
    fmi2CallbackFunctions *cb;
    test_log log;
    double R, N, rtol, omega;
    double t;
    fmi2Status init_status, worst;
    long dosteps;
    int allow_fail; /* cvode_fail: a Discard/Error ends the run without a CHECK */
    int failed;     /* a DoStep returned Discard/Error */
    double cpu;     /* CPU seconds inside fmi2DoStep */
    double max_mass, max_moment, th_min, th_max, max_depth;
    double th_min_flowing; /* smallest theta seen while flowing */
    double last_av;
    int inv_fail; /* invariant failures, the first few printed */
    double y[13]; /* last outputs, in the order of out_names */
} sim;

static const char *const out_names[13] = {"theta",      "flux",       "torque",   "theta_dot", "flowing",
                                          "avalanches", "theta_stop", "depth",    "mass",      "moment",
                                          "steps",      "rhs_evals",  "jac_evals"};
enum {
    Y_theta,
    Y_flux,
    Y_torque,
    Y_theta_dot,
    Y_flowing,
    Y_avalanches,
    Y_theta_stop,
    Y_depth,
    Y_mass,
    Y_moment,
    Y_steps,
    Y_rhs,
    Y_jac
};

static void inv_failure(sim *s, const char *fmt, double a, double b)
{
    s->inv_fail++;
    test_failures++;
    if (s->inv_fail <= 5) {
        fprintf(stderr, "[%s] t = %.9g s: ", s->label, s->t);
        fprintf(stderr, fmt, a, b);
        fputc('\n', stderr);
    } else if (s->inv_fail == 6) {
        fprintf(stderr, "[%s] further invariant failures not printed\n", s->label);
    }
}

/* Reads every output and diagnostic and checks the invariants of the header comment. */
static struct {
    int ready, n[3];
    fmi2ValueReference vr[3][13];
    int slot[3][13]; /* position in out_names */
} batch;

/* One fmi2GetReal, one fmi2GetInteger and one fmi2GetBoolean for the 13 values. */
static void read_all(sim *s)
{
    if (!batch.ready) {
        for (int k = 0; k < 13; k++) {
            for (int i = 0; i < fmu_var_count; i++) {
                if (strcmp(fmu_vars[i].name, out_names[k]) != 0) continue;
                const int t = (int)fmu_vars[i].type;
                batch.vr[t][batch.n[t]] = fmu_vars[i].vr;
                batch.slot[t][batch.n[t]++] = k;
            }
        }
        CHECK(batch.n[0] + batch.n[1] + batch.n[2] == 13);
        batch.ready = 1;
    }
    fmi2Real r[13];
    fmi2Integer iv[13];
    fmi2Boolean b[13];
    for (int k = 0; k < 13; k++) s->y[k] = NAN;
    if (api.GetReal(s->c, batch.vr[FMU_REAL], batch.n[FMU_REAL], r) == fmi2OK)
        for (int j = 0; j < batch.n[FMU_REAL]; j++) s->y[batch.slot[FMU_REAL][j]] = r[j];
    if (api.GetInteger(s->c, batch.vr[FMU_INTEGER], batch.n[FMU_INTEGER], iv) == fmi2OK)
        for (int j = 0; j < batch.n[FMU_INTEGER]; j++) s->y[batch.slot[FMU_INTEGER][j]] = iv[j];
    if (api.GetBoolean(s->c, batch.vr[FMU_BOOLEAN], batch.n[FMU_BOOLEAN], b) == fmi2OK)
        for (int j = 0; j < batch.n[FMU_BOOLEAN]; j++) s->y[batch.slot[FMU_BOOLEAN][j]] = b[j];
}

static void observe(sim *s)
{
    read_all(s);
    for (int k = 0; k < 13; k++)
        if (!isfinite(s->y[k])) inv_failure(s, "output %.0f is not finite: %g", (double)k, s->y[k]);
    const double *y = s->y;
    const double mass_tol = KEPS * DBL_EPSILON * s->R * s->R, mom_tol = KEPS * DBL_EPSILON * s->R * s->R * s->R;
    if (fabs(y[Y_mass]) > s->max_mass) s->max_mass = fabs(y[Y_mass]);
    if (fabs(y[Y_moment]) > s->max_moment) s->max_moment = fabs(y[Y_moment]);
    if (!(fabs(y[Y_mass]) <= mass_tol)) inv_failure(s, "|mass| = %.3g m2 exceeds %.3g m2", fabs(y[Y_mass]), mass_tol);
    if (!(fabs(y[Y_moment]) <= mom_tol))
        inv_failure(s, "|moment| = %.3g m3 exceeds %.3g m3", fabs(y[Y_moment]), mom_tol);
    if (!(fabs(y[Y_theta]) < M_PI / 2))
        inv_failure(s, "theta = %.9g deg outside (-90, 90) deg%.0f", y[Y_theta] / DEG, 0);
    if (!(fabs(y[Y_theta_stop]) < M_PI / 2))
        inv_failure(s, "theta_stop = %.9g deg outside (-90, 90) deg%.0f", y[Y_theta_stop] / DEG, 0);
    if (!(y[Y_depth] >= 0.0)) inv_failure(s, "depth = %g m < 0%.0f", y[Y_depth], 0);
    if (!(y[Y_flowing] == 0.0 || y[Y_flowing] == 1.0)) inv_failure(s, "flowing = %g%.0f", y[Y_flowing], 0);
    if (!(y[Y_avalanches] >= s->last_av))
        inv_failure(s, "avalanches went from %.0f to %.0f", s->last_av, y[Y_avalanches]);
    if (y[Y_flowing] == 0.0 && y[Y_theta_dot] != s->omega)
        inv_failure(s, "at rest, theta_dot = %.17g but Omega = %.17g", y[Y_theta_dot], s->omega);
    s->last_av = y[Y_avalanches];
    if (y[Y_theta] < s->th_min) s->th_min = y[Y_theta];
    if (y[Y_theta] > s->th_max) s->th_max = y[Y_theta];
    if (y[Y_flowing] == 1.0 && y[Y_theta] < s->th_min_flowing) s->th_min_flowing = y[Y_theta];
    if (y[Y_depth] > s->max_depth) s->max_depth = y[Y_depth];
}

static void sim_set(sim *s, const char *name, double v)
{
    fmi2Status st = test_set(&api, s->c, name, v);
    CHECK_MSG(st == fmi2OK || (st == fmi2Warning && s->log.warnings > 0), "[%s] set %s = %g returned %s", s->label,
              name, v, st_name(st));
    if (strcmp(name, "Omega") == 0) s->omega = v;
    if (strcmp(name, "R") == 0) s->R = v;
    if (strcmp(name, "N") == 0) s->N = v;
    if (strcmp(name, "rtol") == 0) s->rtol = v;
}

/* Every category off, then logEvents on: one line per release and stop. Warnings and
 * errors are delivered whatever the categories. */
static void log_events_only(sim *s)
{
    const fmi2String events[] = {"logEvents"};
    CHECK(api.SetDebugLogging(s->c, fmi2False, 0, NULL) == fmi2OK);
    CHECK(api.SetDebugLogging(s->c, fmi2True, 1, events) == fmi2OK);
}

/* Instantiate, set up at t = 0, apply the settings (parameters and Omega), leave
 * initialization mode. */
static void sim_open(sim *s, const char *label, const setting *set, int nset)
{
    memset(s, 0, sizeof *s);
    s->label = label;
    test_log_init(&s->log, label);
    const fmi2CallbackFunctions callbacks = TEST_CALLBACKS(&s->log);
    /* the callbacks struct must outlive the instance (its fields are const: copy it whole) */
    s->cb = malloc(sizeof *s->cb);
    memcpy(s->cb, &callbacks, sizeof *s->cb);
    s->c = test_instantiate(&api, label, s->cb, 1);
    CHECK_MSG(s->c != NULL, "[%s] fmi2Instantiate failed", label);
    if (!s->c) exit(test_done(label));
    log_events_only(s);
    s->R = R0;
    s->N = 200;
    s->rtol = 1e-6;
    s->omega = OMEGA0;
    s->th_min = INFINITY;
    s->th_max = -INFINITY;
    s->th_min_flowing = INFINITY;
    s->worst = fmi2OK;
    CHECK(api.SetupExperiment(s->c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(s->c) == fmi2OK);
    for (int i = 0; i < nset; i++) sim_set(s, set[i].name, set[i].value);
    s->init_status = api.ExitInitializationMode(s->c);
    CHECK_MSG(s->init_status == fmi2OK || (s->init_status == fmi2Warning && s->log.warnings > 0),
              "[%s] fmi2ExitInitializationMode returned %s: %s", label, st_name(s->init_status), s->log.last);
    if (s->init_status > fmi2Warning) exit(test_done(label));
    observe(s);
}

/* One fmi2DoStep from s->t to t_end. Returns the status. */
static fmi2Status sim_step_to(sim *s, double t_end)
{
    const double h = t_end - s->t;
    const double c0 = cpu_now();
    const int warnings_before = s->log.warnings;
    fmi2Status st = api.DoStep(s->c, s->t, h, fmi2True);
    s->cpu += cpu_now() - c0;
    s->dosteps++;
    if (st > s->worst) s->worst = st;
    if (st <= fmi2Warning) {
        CHECK_MSG(st == fmi2OK || s->log.warnings > warnings_before, "[%s] fmi2Warning at t = %.9g s without a message",
                  s->label, s->t);
        s->t = t_end;
        observe(s);
    } else {
        s->failed = 1;
        if (!s->allow_fail)
            CHECK_MSG(0, "[%s] fmi2DoStep(%.17g, %.17g) returned %s: %s", s->label, s->t, h, st_name(st), s->log.last);
    }
    return st;
}

/* Steps of size h from s->t up to t_end (the last one shortened); times are computed as
 * t0 + k h so that grids of different runs share their points exactly. Stops at a failure. */
static fmi2Status sim_run(sim *s, double t_end, double h)
{
    const double t0 = s->t;
    const long n = (long)ceil((t_end - t0) / h - 1e-9);
    for (long k = 1; k <= n; k++) {
        const double tk = k == n ? t_end : t0 + k * h;
        fmi2Status st = sim_step_to(s, tk);
        if (st > fmi2Warning) return st;
    }
    return fmi2OK;
}

static int count_in_log(const sim *s, const char *needle)
{
    int n = 0;
    for (const char *p = s->log.all; (p = strstr(p, needle)); p++) n++;
    return n;
}

/* Case-level summary, one line the --all table parses. */
static void sim_report(const sim *s)
{
    printf("RESULT label=%s init=%s worst=%s warnings=%d errors=%d cpu_s=%.4f sim_s=%.6g dosteps=%ld "
           "cvode_steps=%.0f rhs=%.0f jac=%.0f avalanches=%.0f theta_min_deg=%.4f theta_max_deg=%.4f "
           "max_depth_m=%.4g max_mass=%.3g max_moment=%.3g\n",
           s->label, st_name(s->init_status), st_name(s->worst), s->log.warnings, s->log.errors, s->cpu, s->t,
           s->dosteps, s->y[Y_steps], s->y[Y_rhs], s->y[Y_jac], s->y[Y_avalanches], s->th_min / DEG, s->th_max / DEG,
           s->max_depth, s->max_mass, s->max_moment);
    /* every warning and error message, so the table can say what was logged */
    for (const char *p = s->log.all; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (strncmp(p, "Warning", 7) == 0 || strncmp(p, "Discard", 7) == 0 || strncmp(p, "Error", 5) == 0)
            printf("LOG label=%s %.*s\n", s->label, (int)n, p);
        p += n + (e != NULL);
    }
    fflush(stdout);
}

static void sim_close(sim *s)
{
    CHECK(s->log.bad_calls == 0);
    api.FreeInstance(s->c);
    s->c = NULL;
    free(s->cb);
    s->cb = NULL;
}

/* theta of two error-controlled runs at a common time: within 10 times CVODE's tolerance on
 * theta. CVODE weighs the error of each unknown g_i = h_i - x_i theta by rtol |g_i| + atol_g
 * with atol_g = rtol dx (src/drum_solver.c), and theta = -(dx/M2) sum x_i g_i. An error of
 * atol_g in every g_i moves theta by at most (dx/M2) sum |x_i| atol_g = (S1/M2) atol_g,
 * S1 = sum |x_i| dx ~ R^2, M2 = sum x_i^2 dx ~ 2R^3/3: about 3 rtol / N rad. That is the
 * absolute floor; the relative part rtol |theta| is the same map applied to rtol |x_i theta|.
 * Both times 10. */
static double theta_tol(double R, int N, double rtol, double theta)
{
    const double dx = 2.0 * R / N;
    double M2 = 0.0, S1 = 0.0;
    for (int i = 0; i < N; i++) {
        const double x = -R + (i + 0.5) * dx;
        M2 += x * x * dx;
        S1 += fabs(x) * dx;
    }
    const double floor_abs = (S1 / M2) * dx * rtol;
    return 10.0 * (rtol * fabs(theta) + floor_abs);
}

/* ---------------------------------------------------------------------------------------- */
/* The cases. Each returns nothing; failures are counted by CHECK. */

static void run_plain(const char *label, const setting *set, int n, double t_end, double h, sim *out)
{
    sim_open(out, label, set, n);
    sim_run(out, t_end, h);
    sim_report(out);
}

/* Omega = 0 for 1e6 s: nothing may flow and the solver may not run at all. */
static void case_omega_zero(void)
{
    sim s;
    const setting set[] = {{"Omega", 0.0}};
    sim_open(&s, "omega_zero", set, 1);
    sim_run(&s, 1e6, 1000.0);
    sim_run(&s, 1e6 + 1.0, 0.01); /* and small steps after a long rest */
    sim_report(&s);
    CHECK_MSG(s.y[Y_steps] == 0 && s.y[Y_rhs] == 0 && s.y[Y_jac] == 0, "solver work at rest: %g steps %g rhs %g jac",
              s.y[Y_steps], s.y[Y_rhs], s.y[Y_jac]);
    CHECK_MSG(s.y[Y_theta] == THETA_0, "theta = %.17g, theta_0 = %.17g", s.y[Y_theta], THETA_0);
    CHECK(s.y[Y_avalanches] == 0 && s.y[Y_flowing] == 0);
    sim_close(&s);
}

/* Omega = 1e-5 rad/s: one release after (35 - 30) deg / 1e-5 rad/s = 8726.6 s; to 9000 s
 * in 10 s steps. */
static void case_omega_tiny(void)
{
    sim s;
    const double w = 1e-5, t_rel = (THETA_START - THETA_0) / w;
    const setting set[] = {{"Omega", w}};
    sim_open(&s, "omega_tiny", set, 1);
    double av_before = -1, steps_before = -1;
    for (double t = 10.0; t <= 9000.0 + 1e-9; t += 10.0) {
        if (sim_step_to(&s, t) > fmi2Warning) break;
        if (t <= t_rel) av_before = s.y[Y_avalanches], steps_before = s.y[Y_steps];
    }
    sim_report(&s);
    printf("NOTE omega_tiny: expected release at t = %.4f s; avalanches = %.0f at the last step before it "
           "(solver steps %.0f), %.0f at 9000 s; theta_stop = %.4f deg, flowing at the end = %.0f\n",
           t_rel, av_before, steps_before, s.y[Y_avalanches], s.y[Y_theta_stop] / DEG, s.y[Y_flowing]);
    CHECK_MSG(av_before == 0 && steps_before == 0, "before the release: %g avalanches, %g steps", av_before,
              steps_before);
    CHECK_MSG(s.y[Y_avalanches] == 1, "avalanches = %g, expected exactly 1", s.y[Y_avalanches]);
    CHECK_MSG(s.y[Y_flowing] == 0, "still flowing at 9000 s, 273 s after the release");
    CHECK_MSG(s.y[Y_theta_stop] < THETA_START, "theta_stop = %g deg", s.y[Y_theta_stop] / DEG);
    sim_close(&s);
}

/* Omega = 2 rad/s, 100 times the report's range. It must run, and the model warns that it is
 * outside its validity (the steady layer would be D = 0.58 R deep); the warning is recorded
 * (NOTE) and asserted. */
static void case_omega_fast(void)
{
    sim s;
    const double w = 2.0;
    const setting set[] = {{"Omega", w}};
    sim_open(&s, "omega_fast", set, 1);
    sim_run(&s, 5.0, 0.01);
    sim_report(&s);
    const int validity = count_in_log(&s, "validity");
    printf("NOTE omega_fast: %d warning(s) logged, %d mention the model's validity; init %s, worst DoStep %s; "
           "at t = %g s flux = %.5g m2/s (steady Omega R^2/2 = %.5g), depth = %.4g m (R = %g m), theta = %.4f deg\n",
           s.log.warnings, validity, st_name(s.init_status), st_name(s.worst), s.t, s.y[Y_flux], 0.5 * w * R0 * R0,
           s.y[Y_depth], R0, s.y[Y_theta] / DEG);
    if (validity == 0)
        printf(
            "NOTE omega_fast: the model logged NO validity warning at Omega = 2 rad/s, where docs/stability.md expects one\n");
    /* what the model does since c8cda6e: one warning, at the time Omega is applied */
    CHECK_MSG(validity >= 1, "no validity warning logged at Omega = 2 rad/s");
    sim_close(&s);
}

/* Omega 0.02 -> -0.02 rad/s at the first release + 0.2 s, while the avalanche flows; then
 * on to 60 s: the reversed avalanche stops (theta_stop ~ 22 deg), the pile turns back to
 * -theta_start ((22 + 35) deg / 0.02 rad/s ~ 50 s later) and releases on the other side, and
 * that one stops too; the next would need another 13 deg / 0.02 rad/s ~ 11 s. */
static void case_reversal(void)
{
    sim s;
    const double t_rel = (THETA_START - THETA_0) / OMEGA0, t_sw = t_rel + 0.2;
    sim_open(&s, "reversal", NULL, 0);
    sim_run(&s, floor(t_sw / 0.01) * 0.01, 0.01);
    sim_step_to(&s, t_sw);
    const double flowing_at_switch = s.y[Y_flowing], av_at_switch = s.y[Y_avalanches];
    sim_set(&s, "Omega", -OMEGA0);
    double first_stop = NAN, second_rel_theta = NAN, second_rel_t = NAN;
    double prev_av = s.y[Y_avalanches];
    double t = s.t;
    for (long k = 1; s.t < 60.0 - 1e-9; k++) {
        if (sim_step_to(&s, t + k * 0.01 > 60.0 ? 60.0 : t + k * 0.01) > fmi2Warning) break;
        if (isnan(first_stop) && s.y[Y_flowing] == 0) first_stop = s.y[Y_theta_stop];
        if (s.y[Y_avalanches] > prev_av && isnan(second_rel_t)) second_rel_t = s.t, second_rel_theta = s.y[Y_theta];
        prev_av = s.y[Y_avalanches];
    }
    sim_report(&s);
    printf("NOTE reversal: release at t = %.4f s, Omega reversed at t = %.4f s (flowing %.0f, avalanches %.0f); "
           "first theta_stop = %.4f deg; second release seen in the step ending t = %.2f s at theta = %.4f deg; "
           "at 60 s: avalanches %.0f, flowing %.0f, theta_stop %.4f deg\n",
           t_rel, t_sw, flowing_at_switch, av_at_switch, first_stop / DEG, second_rel_t, second_rel_theta / DEG,
           s.y[Y_avalanches], s.y[Y_flowing], s.y[Y_theta_stop] / DEG);
    CHECK_MSG(flowing_at_switch == 1 && av_at_switch == 1,
              "not mid-avalanche at the reversal: flowing %g, avalanches %g", flowing_at_switch, av_at_switch);
    CHECK_MSG(!isnan(first_stop), "the reversed avalanche never stopped");
    CHECK_MSG(s.y[Y_avalanches] == 2, "avalanches = %g by 60 s, expected 2 (the mirrored release)", s.y[Y_avalanches]);
    CHECK_MSG(second_rel_theta < -(THETA_START - 1.0 * DEG), "second release at theta = %g deg, expected at -35 deg",
              second_rel_theta / DEG);
    CHECK_MSG(s.y[Y_flowing] == 0 && s.y[Y_theta_stop] < 0, "second avalanche: flowing %g, theta_stop %g deg",
              s.y[Y_flowing], s.y[Y_theta_stop] / DEG);
    sim_close(&s);
}

/* Omega 0 -> 0.1 -> 0 rad/s, switching every 0.5 s, for 60 s in 0.01 s steps. */
static void case_omega_steps(void)
{
    sim s;
    const setting set[] = {{"Omega", 0.0}};
    sim_open(&s, "omega_steps", set, 1);
    for (int k = 0; k < 120; k++) {
        sim_set(&s, "Omega", (k % 2) ? 0.1 : 0.0);
        if (sim_run(&s, 0.5 * (k + 1), 0.01) > fmi2Warning) break;
    }
    sim_report(&s);
    printf("NOTE omega_steps: %.0f avalanches in 60 s (mean Omega 0.05 rad/s)\n", s.y[Y_avalanches]);
    CHECK_MSG(s.y[Y_avalanches] >= 2, "avalanches = %g", s.y[Y_avalanches]);
    sim_close(&s);
}

/* What a run's avalanches did, from its logEvents lines (log_events_only): a communication
 * step may hold many avalanches (step_100), and the log is the one record of each stop. */
typedef struct {
    int stops;        /* "pile at rest" lines */
    double worst_deg; /* largest |theta_stop| among them, as logged (6 decimals of a degree) */
    int complete;     /* the log had room for every line */
} stop_tally;

static stop_tally tally_stops(const sim *s)
{
    stop_tally r = {0, 0.0, s->log.all_len + 512 < sizeof s->log.all};
    const char *key = "pile at rest at t = ";
    for (const char *p = s->log.all; (p = strstr(p, key)); p++) {
        double t, th;
        int end = 0; /* set only if the unit matched too: a message in rad must not pass as deg */
        if (sscanf(p, "pile at rest at t = %lf s, theta_stop = %lf deg%n", &t, &th, &end) != 2 || end == 0) continue;
        r.stops++;
        if (fabs(th) > r.worst_deg) r.worst_deg = fabs(th);
    }
    return r;
}

/* sum_j (R^2 - f_j^2) dx over the interior faces f_j = -R + j dx of the N-cell grid */
static double face_weight_sum(double R, int N)
{
    const double dx = 2.0 * R / N;
    double w = 0.0;
    for (int j = 1; j < N; j++) w += (R * R - (-R + j * dx) * (-R + j * dx)) * dx;
    return w;
}

/* An avalanching run (docs/model.md section 2): every avalanche released has stopped, but for the
 * last one if it still flows, and at least one has. A pile is declared at rest only when
 * every face passes the static Coulomb test abs(tan(theta) - s_j) <= mu1 (drum_root). With
 * weights w_j = R^2 - f_j^2 >= 0 at the faces, summation by parts gives
 * sum_j w_j s_j = 2 moment / dx, so tan(theta) is the w-weighted mean of the faces' local
 * inclinations tan(theta) - s_j, and |tan(theta_stop)| <= mu1 + 2 |moment| / (dx sum w_j),
 * about mu1 + 1.5 |moment| / R^3: a pile stops at or below theta1, never between theta1 and
 * theta_start (the cycle's minimum is lower still, theta_min < theta_stop). Slack: the
 * moment's own round-off bound (observe), and 5e-7 deg for the logged values' 6 decimals.
 * A pile that is not integrated (frozen at release) never stops: at release
 * tan(theta_start) - s_j > mu1 at some face. */
static void check_avalanching(const sim *s)
{
    const double theta1 = test_get(&api, s->c, "theta1"), theta_start = test_get(&api, s->c, "theta_start");
    const double mom_tol = KEPS * DBL_EPSILON * s->R * s->R * s->R;
    const double slack = 2.0 * mom_tol / face_weight_sum(s->R, (int)s->N);
    const stop_tally st = tally_stops(s);
    const double av = s->y[Y_avalanches], fl = s->y[Y_flowing], ts = s->y[Y_theta_stop];
    printf("NOTE %s: %.0f release(s), %d stop(s) logged, flowing at the end %.0f; theta_stop %.6f deg, largest "
           "logged |theta_stop| %.6f deg, bound theta1 = %.6f deg (+ %.2g in tan); theta_start %.6f deg; "
           "theta_min %.6f deg\n",
           s->label, av, st.stops, fl, ts / DEG, st.worst_deg, theta1 / DEG, slack, theta_start / DEG, s->th_min / DEG);
    CHECK_MSG(st.complete, "[%s] the log filled up (%zu bytes): stops may be missing", s->label, s->log.all_len);
    CHECK_MSG(st.stops >= 1 && st.stops == av - fl,
              "[%s] %d stop(s) logged for %.0f release(s), flowing %.0f at the end", s->label, st.stops, av, fl);
    CHECK_MSG(tan(fabs(ts)) <= tan(theta1) + slack, "[%s] theta_stop = %.9f deg, above theta1 = %.9f deg", s->label,
              ts / DEG, theta1 / DEG);
    CHECK_MSG(st.worst_deg <= theta1 / DEG + 5e-7 + slack / DEG,
              "[%s] a logged |theta_stop| = %.6f deg > theta1 = %.6f deg", s->label, st.worst_deg, theta1 / DEG);
    /* no release below theta_start: a pile is released at max(theta_start, atan(mu1 + its smallest
     * slope)) (the log prints the angle to 1e-6 deg) */
    int releases = 0;
    double lowest = INFINITY;
    for (const char *p = s->log.all; (p = strstr(p, "release ")); p++) {
        long k;
        double t, th;
        int end = 0;
        if (sscanf(p, "release %ld at t = %lf s, theta = %lf deg%n", &k, &t, &th, &end) != 3 || end == 0) continue;
        releases++;
        lowest = fmin(lowest, fabs(th));
    }
    CHECK_MSG(releases == av && lowest >= theta_start / DEG - 5e-7,
              "[%s] %d release(s) logged for %.0f; the lowest at |theta| = %.6f deg, theta_start %.6f deg", s->label,
              releases, av, lowest, theta_start / DEG);
}

/* A run whose only avalanche never ends (docs/model.md section 1, the overdamped drums): after
 * the release the pile never comes down to theta1 (sampled every communication step), and
 * by check_avalanching's bound a pile above theta1 cannot be at rest, so it flows on, with
 * flux > 0 at the centre. A frozen pile shows flux = 0 and theta_dot = Omega. */
static void check_continuous(const sim *s)
{
    const double theta1 = test_get(&api, s->c, "theta1");
    const stop_tally st = tally_stops(s);
    printf("NOTE %s: continuous flow: %.0f release(s), %d stop(s), flowing %.0f; smallest theta while flowing "
           "%.6f deg (theta1 %.6f deg); at %g s theta %.6f deg, theta_dot %.6g rad/s, flux %.6g m2/s, depth %.4g m\n",
           s->label, s->y[Y_avalanches], st.stops, s->y[Y_flowing], s->th_min_flowing / DEG, theta1 / DEG, s->t,
           s->y[Y_theta] / DEG, s->y[Y_theta_dot], s->y[Y_flux], s->y[Y_depth]);
    CHECK_MSG(s->y[Y_avalanches] == 1 && st.stops == 0 && s->y[Y_flowing] == 1,
              "[%s] expected one release and no stop: %.0f releases, %d stops, flowing %.0f", s->label,
              s->y[Y_avalanches], st.stops, s->y[Y_flowing]);
    CHECK_MSG(s->th_min_flowing > theta1, "[%s] theta came down to %.6f deg while flowing, theta1 = %.6f deg", s->label,
              s->th_min_flowing / DEG, theta1 / DEG);
    CHECK_MSG(s->y[Y_flux] > 0.0 && s->y[Y_depth] > 0.0, "[%s] flowing with flux %g m2/s, depth %g m", s->label,
              s->y[Y_flux], s->y[Y_depth]);
}

/* Steady continuous flow (docs/model.md section 5, fact 3): flux = Omega R^2 / 2 at the centre;
 * in the discrete model too, exactly, once dh/dt = 0 and d(theta)/dt = 0: summing
 * dh_i/dt = -(Q_{i+1} - Q_i)/dx - (F/M2) x_i over the left half gives
 * Q_{N/2} = (Omega - theta_dot) R^2/2 - d/dt(mass of the left half), the midpoint sum of x
 * being exact. What is left is CVODE's error in U: flux ~ U^(7/5), so 7/5 of the relative
 * error of U, taken as 10 (rtol |U| + atol_U) as for theta (theta_tol), with
 * atol_U = min(0.1 sqrt(g R) rtol, 0.1 u_reg) (src/drum_solver.c). The same relative error
 * of F = Omega M2 bounds |theta_dot| = |Omega - F/M2| once settled. And the angle of a
 * steady layer lies between theta1 and theta2 (docs/model.md section 2 (the TSS model):
 * tan(theta) = mu1 + dmu <s>_w with 0 <= s < 1). */
static void check_steady(const sim *s)
{
    const double theta1 = test_get(&api, s->c, "theta1"), theta2 = test_get(&api, s->c, "theta2");
    const double q_ss = 0.5 * s->omega * s->R * s->R;
    /* U at the centre from the parameters, not from the outputs under test: the steady flux
     * q_ss is carried by the depth D = (35 q_ss / (4 K))^(2/7) of eq. 82, U0 = q_ss / D, and
     * K ~ sqrt(cos theta) is smallest at theta2, which makes U0 smallest and the bound widest */
    const double th = s->y[Y_theta];
    const double dmu = tan(theta2) - tan(theta1);
    const double delta = test_get(&api, s->c, "mu_w") / test_get(&api, s->c, "W");
    const double K2 = delta * test_get(&api, s->c, "I0") * sqrt(test_get(&api, s->c, "g") * cos(theta2)) /
                      (test_get(&api, s->c, "d") * dmu);
    const double U0 = q_ss / pow(35.0 * q_ss / (4.0 * K2), 2.0 / 7.0);
    const double atol_u = test_atol_u(&api, s->c);
    const double rel = 1.4 * 10.0 * (s->rtol + (U0 != 0.0 ? atol_u / fabs(U0) : 0.0));
    const double tol = rel * q_ss, tol_dot = rel * fabs(s->omega);
    printf("NOTE %s: steady flow: flux %.9g m2/s, Omega R^2/2 = %.9g m2/s, |diff| %.3g m2/s (bound %.3g); "
           "|theta_dot| %.3g rad/s (bound %.3g); theta %.6f deg in (%.6f, %.6f) deg\n",
           s->label, s->y[Y_flux], q_ss, fabs(s->y[Y_flux] - q_ss), tol, fabs(s->y[Y_theta_dot]), tol_dot, th / DEG,
           theta1 / DEG, theta2 / DEG);
    CHECK_MSG(fabs(s->y[Y_theta_dot]) <= tol_dot, "[%s] not settled: theta_dot %.3g rad/s, bound %.3g", s->label,
              s->y[Y_theta_dot], tol_dot);
    CHECK_MSG(fabs(s->y[Y_flux] - q_ss) <= tol, "[%s] flux %.9g m2/s, steady Omega R^2/2 = %.9g m2/s, bound %.3g",
              s->label, s->y[Y_flux], q_ss, tol);
    CHECK_MSG(th > theta1 && th < theta2, "[%s] steady theta %.6f deg outside (theta1, theta2) = (%.6f, %.6f) deg",
              s->label, th / DEG, theta1 / DEG, theta2 / DEG);
    /* The depth output is D(U) of the centre's U, unregularised; the depth that carries q_ss
     * at the angle reached is (35 q_ss / (4 K))^(2/7). D ~ U^(2/5) and U = Q / D(U) ~ Q^(5/7)
     * turn the flux bound into 2/7 of it on D; CVODE's regularised D differs by
     * (u_reg / U0)^2 / 5 relative, which moves the centre's U by 5/7 of that. */
    const double Kth = K2 * sqrt(cos(th) / cos(theta2));
    const double D_ss = pow(35.0 * q_ss / (4.0 * Kth), 2.0 / 7.0);
    const double u_reg = test_get(&api, s->c, "u_reg");
    const double tol_D = ((2.0 / 7.0) * rel + (u_reg / U0) * (u_reg / U0) / 5.0) * D_ss;
    printf("NOTE %s: steady depth %.9g m, eq. 82 at the steady flux %.9g m, |diff| %.3g m (bound %.3g)\n", s->label,
           s->y[Y_depth], D_ss, fabs(s->y[Y_depth] - D_ss), tol_D);
    CHECK_MSG(fabs(s->y[Y_depth] - D_ss) <= tol_D, "[%s] steady depth %.9g m, eq. 82 gives %.9g m, bound %.3g",
              s->label, s->y[Y_depth], D_ss, tol_D);
}

/* What a parameter case's physics makes of the first release. */
typedef enum { AVALANCHING, CONTINUOUS, STEADY } regime_kind;

/* Parameter extremes at Omega = 0.02 rad/s: each runs past the first release (4.36 s). */
static void case_param(const char *label, const setting *set, int n, double t_end, regime_kind kind)
{
    sim s;
    run_plain(label, set, n, t_end, 0.01, &s);
    printf("NOTE %s: %.0f avalanche(s) by %g s, flowing at the end %.0f, theta_stop %.4f deg, max depth %.4g m\n",
           label, s.y[Y_avalanches], s.t, s.y[Y_flowing], s.y[Y_theta_stop] / DEG, s.max_depth);
    CHECK_MSG(s.y[Y_avalanches] >= 1, "[%s] no release by %g s", label, s.t);
    if (kind == AVALANCHING)
        check_avalanching(&s);
    else
        check_continuous(&s);
    if (kind == STEADY) check_steady(&s);
    sim_close(&s);
}

/* W = 2 mm: delta = mu_w / W is 55 times the default's, and the wall friction keeps the
 * layer so thin that at theta_start it carries only a part of the rotation's Omega R^2/2.
 * So the release never ends (docs/model.md section 1: narrow drums flow continuously) and the
 * pile does not fall back either: it goes on steepening, slower than the drum turns
 * (0 < theta_dot < Omega, flux growing), towards a steady angle above theta_start (46.2 deg,
 * reached after about 60 s; with C = 0.29 > 2/15 the TSS model has no steady solution,
 * hence the validity warning). A frozen pile would stay at theta_start with theta_dot = Omega. */
static void case_W_2mm(void)
{
    const setting set[] = {{"W", 0.002}};
    sim s;
    run_plain("W_2mm", set, 1, 10.0, 0.01, &s);
    check_continuous(&s);
    const double theta_start = test_get(&api, s.c, "theta_start");
    printf("NOTE W_2mm: at %g s theta - theta_start = %.6f deg, theta_dot / Omega = %.6f\n", s.t,
           (s.y[Y_theta] - theta_start) / DEG, s.y[Y_theta_dot] / s.omega);
    CHECK_MSG(s.y[Y_theta] > theta_start, "[W_2mm] theta %.6f deg fell back below theta_start %.6f deg",
              s.y[Y_theta] / DEG, theta_start / DEG);
    CHECK_MSG(s.y[Y_theta_dot] > 0.0 && s.y[Y_theta_dot] < s.omega,
              "[W_2mm] theta_dot %.9g rad/s not in (0, Omega = %g)", s.y[Y_theta_dot], s.omega);
    sim_close(&s);
}
static void case_W_R(void)
{
    const setting set[] = {{"W", R0}};
    case_param("W_eq_R", set, 1, 20.0, AVALANCHING);
}
static void case_W_gt_R(void) /* the documented warning */
{
    sim s;
    const setting set[] = {{"W", 1.5 * R0}};
    run_plain("W_gt_R", set, 1, 20.0, 0.01, &s);
    CHECK_MSG(s.init_status == fmi2Warning && strstr(s.log.all, "W ="), "W > R: init %s, log: %s",
              st_name(s.init_status), s.log.all);
    CHECK(s.y[Y_avalanches] >= 1);
    check_avalanching(&s);
    sim_close(&s);
}
static void case_d_small(void)
{
    const setting set[] = {{"d", 0.0003}};
    case_param("d_0.3mm", set, 1, 20.0, AVALANCHING);
}
/* d = 10 mm: the rate-dependent wall friction delta D(U) goes as delta^(3/5) d^(2/5) |U|^(2/5)
 * (eq. 82), so 10 mm beads in the 110 mm drum weigh it as 3 mm beads in a 49 mm drum: one
 * of the overdamped narrow drums of docs/model.md section 1. The release settles into steady
 * continuous flow (within 10 s) and never stops. */
static void case_d_large(void)
{
    const setting set[] = {{"d", 0.010}};
    case_param("d_10mm", set, 1, 20.0, STEADY);
}
/* theta_start = 24.6 deg, 0.1 deg above theta1: the released layer is slow and has no
 * momentum to overshoot with; the steady continuous flow this drum carries at 0.02 rad/s
 * stands at 26.0 deg, above theta_start, so the pile steepens into it after the release
 * and flows steadily for good (no pile above theta1 can stop: check_avalanching). */
static void case_ts_low(void)
{
    const setting set[] = {{"theta_0", 20.0 * DEG}, {"theta_start", 24.6 * DEG}};
    case_param("theta_start_24.6", set, 2, 30.0, STEADY);
}
static void case_ts_high(void)
{
    const setting set[] = {{"theta_start", 60.0 * DEG}};
    case_param("theta_start_60", set, 1, 40.0, AVALANCHING);
}
static void case_N8(void)
{
    const setting set[] = {{"N", 8}};
    case_param("N_8", set, 1, 30.0, AVALANCHING);
}
static void case_N4000(void) /* one avalanche: release at 4.36 s */
{
    const setting set[] = {{"N", 4000}};
    case_param("N_4000", set, 1, 6.0, AVALANCHING);
}
static void case_rtol_loose(void)
{
    const setting set[] = {{"rtol", 1e-2}};
    sim s;
    run_plain("rtol_1e-2", set, 1, 20.0, 0.01, &s);
    printf("NOTE rtol_1e-2: %.0f avalanche(s) by 20 s, flowing at the end %.0f, %.0f CVODE steps (the default "
           "rtol 1e-6 stops the first avalanche near 5.5 s and takes ~4000 steps for 20 s)\n",
           s.y[Y_avalanches], s.y[Y_flowing], s.y[Y_steps]);
    if (s.y[Y_flowing] == 1 && s.y[Y_avalanches] == 1)
        printf("NOTE rtol_1e-2: the first avalanche never came to rest: continuous creep instead of avalanching\n");
    else if (s.y[Y_flowing] == 1)
        printf("NOTE rtol_1e-2: avalanche %.0f still flowing at 20 s\n", s.y[Y_avalanches]);
    CHECK(s.y[Y_avalanches] >= 1);
    check_avalanching(&s);
    sim_close(&s);
}
static void case_rtol_tight(void)
{
    const setting set[] = {{"rtol", 1e-12}};
    case_param("rtol_1e-12", set, 1, 6.0, AVALANCHING);
}

/* Communication steps. The reference is the default 0.01 s grid; a run on another grid is
 * compared where the grids meet (times t0 + k h computed the same way). */
typedef struct {
    double t, theta, theta_dot, flowing;
} sample;

/* Asserted: |theta - theta_ref| <= theta_tol at every common time, and within round-off, 4 ulps
 * of theta: the common times are the same doubles in both runs (each computes them as
 * k 0.01), and the step sequence of either integrator does not depend on the communication
 * grid (tests/physics/test_phys_comm_step.c says why), so the design promises bit-identical
 * runs (measured: 0 in every case). Printed besides, to
 * tell a state error from a phase error: the worst difference where both runs are at rest
 * (there it is the error of theta_stop carried along), and for a difference while flowing
 * the time shift |diff| / |theta_dot| it amounts to, and Omega times that shift, the
 * difference of the preceding theta_stop that would explain it. */
static int compare(const char *label, const sample *a, int na, const sample *ref, int nref, double rtol)
{
    int j = 0, compared = 0, bad = 0, at_rest = 0, off_roundoff = 0;
    double worst = 0, worst_ratio = 0, worst_t = 0, worst_rest = 0, worst_shift = 0;
    for (int i = 0; i < na; i++) {
        while (j < nref && ref[j].t < a[i].t - 1e-9) j++;
        if (j >= nref || fabs(ref[j].t - a[i].t) > 1e-9) continue;
        const double d = fabs(a[i].theta - ref[j].theta), tol = theta_tol(R0, 200, rtol, ref[j].theta);
        compared++;
        if (d / tol > worst_ratio) worst_ratio = d / tol, worst = d, worst_t = a[i].t;
        if (!a[i].flowing && !ref[j].flowing) {
            at_rest++;
            if (d > worst_rest) worst_rest = d;
        } else if (fabs(ref[j].theta_dot) > 0 && d / fabs(ref[j].theta_dot) > worst_shift) {
            worst_shift = d / fabs(ref[j].theta_dot);
        }
        if (!(d <= 4.0 * DBL_EPSILON * fabs(ref[j].theta))) {
            if (off_roundoff++ < 5)
                fprintf(stderr, "[%s] t = %.6f s: theta %.17g vs %.17g (0.01 s run): |diff| = %.3g rad, above 4 ulps\n",
                        label, a[i].t, a[i].theta, ref[j].theta, d);
        }
        if (!(d <= tol)) {
            if (bad++ < 5)
                fprintf(stderr,
                        "[%s] t = %.6f s: theta %.12f deg vs %.12f deg (0.01 s run), |diff| = %.3g rad > %.3g rad; "
                        "flowing %.0f/%.0f, theta_dot_ref = %.4g rad/s: a time shift of %.3g s\n",
                        label, a[i].t, a[i].theta / DEG, ref[j].theta / DEG, d, tol, a[i].flowing, ref[j].flowing,
                        ref[j].theta_dot, d / fabs(ref[j].theta_dot));
        }
    }
    printf("NOTE %s: %d common times compared (%d with both at rest), worst |theta - theta_ref| = %.3g rad at "
           "t = %.4f s, %.3g of the bound 10 (rtol |theta| + %.3g rad); worst at rest %.3g rad; worst time shift "
           "while flowing %.3g s (x Omega = %.3g rad)\n",
           label, compared, at_rest, worst, worst_t, worst_ratio, theta_tol(R0, 200, rtol, 0.0) / 10.0, worst_rest,
           worst_shift, worst_shift * OMEGA0);
    CHECK_MSG(compared > 0, "[%s] no common times", label);
    CHECK_MSG(bad == 0, "[%s] %d of %d common times outside the bound", label, bad, compared);
    CHECK_MSG(off_roundoff == 0,
              "[%s] %d of %d common times differ by more than round-off: the run depends on the "
              "communication grid",
              label, off_roundoff, compared);
    return bad;
}

static sample *reference(double t_end, int *n, double *cpu)
{
    sim s;
    sim_open(&s, "ref_0.01", NULL, 0);
    const long steps = lround(t_end / 0.01);
    sample *r = malloc(sizeof *r * (steps + 1));
    r[0] = (sample){0.0, s.y[Y_theta], s.y[Y_theta_dot], s.y[Y_flowing]};
    for (long k = 1; k <= steps; k++) {
        if (sim_step_to(&s, k * 0.01) > fmi2Warning) break;
        r[k] = (sample){s.t, s.y[Y_theta], s.y[Y_theta_dot], s.y[Y_flowing]};
    }
    *n = (int)(steps + 1);
    *cpu = s.cpu;
    sim_report(&s);
    sim_close(&s);
    return r;
}

/* 1e-6 s steps for 0.05 s across the first release (4.3633 s), 0.01 s steps before. */
static void case_step_tiny(void)
{
    int nref;
    double cpu_ref;
    sample *ref = reference(4.40, &nref, &cpu_ref);
    sim s;
    sim_open(&s, "step_1e-6", NULL, 0);
    for (long k = 1; k <= 435; k++) sim_step_to(&s, k * 0.01);
    enum { NF = 50000 };
    sample *a = malloc(sizeof *a * (NF / 10000 + 1));
    int na = 0;
    const double t0 = s.t;
    for (long k = 1; k <= NF; k++) {
        /* the points k = 10000 j are the 0.01 s grid's: hit them as that grid computes them */
        const double tk = k % 10000 == 0 ? (435 + k / 10000) * 0.01 : t0 + k * 1e-6;
        if (sim_step_to(&s, tk) > fmi2Warning) break;
        if (k % 10000 == 0) a[na++] = (sample){s.t, s.y[Y_theta], s.y[Y_theta_dot], s.y[Y_flowing]};
    }
    sim_report(&s);
    printf("NOTE step_1e-6: reference run CPU %.4f s\n", cpu_ref);
    CHECK_MSG(s.y[Y_avalanches] == 1 && s.y[Y_flowing] == 1,
              "expected mid-avalanche at 4.40 s: avalanches %g flowing %g", s.y[Y_avalanches], s.y[Y_flowing]);
    compare("step_1e-6", a, na, ref, nref, 1e-6);
    /* The reference is this FMU too, so agreeing with it says nothing of the physics. 37 ms
     * after the release the layer runs: flux at the centre, and the pile falling faster than
     * the drum lifts it (theta_dot = Omega - F/M2 < 0; measured -0.21 rad/s, ten times Omega),
     * hence below theta_start. A pile that is not integrated stays at theta_start with
     * theta_dot = Omega and no flux. */
    const double theta_start = test_get(&api, s.c, "theta_start");
    printf("NOTE step_1e-6: at %g s theta %.6f deg (theta_start %.6f deg), theta_dot %.6g rad/s, flux %.6g m2/s\n", s.t,
           s.y[Y_theta] / DEG, theta_start / DEG, s.y[Y_theta_dot], s.y[Y_flux]);
    CHECK_MSG(s.y[Y_flux] > 0.0 && s.y[Y_theta_dot] < 0.0 && s.y[Y_theta] < theta_start,
              "[step_1e-6] mid-avalanche: flux %g m2/s, theta_dot %g rad/s, theta %.9f deg (theta_start %.9f deg)",
              s.y[Y_flux], s.y[Y_theta_dot], s.y[Y_theta] / DEG, theta_start / DEG);
    sim_close(&s);
    free(a);
    free(ref);
}

/* 100 s steps for 300 s (about 25 avalanches inside each step). */
static void case_step_huge(void)
{
    int nref;
    double cpu_ref;
    sample *ref = reference(300.0, &nref, &cpu_ref);
    sim s;
    sim_open(&s, "step_100", NULL, 0);
    sample a[3];
    int na = 0;
    for (int k = 1; k <= 3; k++) {
        if (sim_step_to(&s, (10000 * k) * 0.01) > fmi2Warning) break;
        a[na++] = (sample){s.t, s.y[Y_theta], s.y[Y_theta_dot], s.y[Y_flowing]};
    }
    sim_report(&s);
    printf("NOTE step_100: reference run CPU %.4f s, avalanches %.0f\n", cpu_ref, s.y[Y_avalanches]);
    compare("step_100", a, na, ref, nref, 1e-6);
    /* the reference is this FMU too: the physics is checked on its own (each 100 s step
     * holds about eight avalanches, known only from the log) */
    check_avalanching(&s);
    sim_close(&s);
    free(ref);
}

/* Random step sizes for 120 s: chunks of k x 0.01 s, k log-uniform in 1..1000, of which a
 * third are cut into 2 to 5 pieces of random length (down to ~1e-5 s). Compared at the
 * chunk ends, which are points of the 0.01 s grid. Three sequences (seeds) against one
 * reference: each sequence puts its step boundaries differently across the ~10 releases. */
static uint64_t rng_state;
static double rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static void random_run(const char *label, uint64_t seed, double T, const sample *ref, int nref, double cpu_ref)
{
    rng_state = seed ? seed : 1;
    sim s;
    sim_open(&s, label, NULL, 0);
    sample *a = malloc(sizeof *a * 20000);
    int na = 0;
    long n = 0; /* grid index of s.t */
    const long n_end = lround(T / 0.01);
    double hmin = INFINITY, hmax = 0;
    while (n < n_end) {
        long k = (long)floor(exp(rnd() * log(1000.0)));
        if (k < 1) k = 1;
        if (n + k > n_end) k = n_end - n;
        const double t_a = n * 0.01, t_b = (n + k) * 0.01;
        if (rnd() < 1.0 / 3.0) {
            int pieces = 2 + (int)(rnd() * 4);
            double cut[6], sum = 0;
            for (int i = 0; i < pieces; i++) sum += cut[i] = exp(rnd() * log(1000.0));
            double acc = 0;
            for (int i = 0; i < pieces - 1; i++) {
                acc += cut[i] / sum;
                const double ti = t_a + acc * (t_b - t_a);
                if (ti - s.t < hmin) hmin = ti - s.t;
                if (ti - s.t > hmax) hmax = ti - s.t;
                if (sim_step_to(&s, ti) > fmi2Warning) goto done;
            }
        }
        if (t_b - s.t < hmin) hmin = t_b - s.t;
        if (t_b - s.t > hmax) hmax = t_b - s.t;
        if (sim_step_to(&s, t_b) > fmi2Warning) break;
        n += k;
        a[na++] = (sample){s.t, s.y[Y_theta], s.y[Y_theta_dot], s.y[Y_flowing]};
    }
done:
    sim_report(&s);
    printf("NOTE %s: seed 0x%llx, %ld steps from %.3g s to %.3g s; reference run CPU %.4f s\n", label,
           (unsigned long long)seed, s.dosteps, hmin, hmax, cpu_ref);
    compare(label, a, na, ref, nref, 1e-6);
    check_avalanching(&s); /* the reference is this FMU too */
    sim_close(&s);
    free(a);
}

static void case_step_random(void)
{
    const double T = 120.0;
    /* STABILITY_SEED replaces the three sequences by one */
    const char *seed_env = getenv("STABILITY_SEED");
    const uint64_t seeds[3] = {0x5eed2024ull, 2, 5};
    int nref;
    double cpu_ref;
    sample *ref = reference(T, &nref, &cpu_ref);
    if (seed_env) {
        random_run("step_random", strtoull(seed_env, NULL, 0), T, ref, nref, cpu_ref);
    } else {
        random_run("step_random", seeds[0], T, ref, nref, cpu_ref);
        random_run("step_random#2", seeds[1], T, ref, nref, cpu_ref);
        random_run("step_random#3", seeds[2], T, ref, nref, cpu_ref);
    }
    free(ref);
}

/* A CVODE failure on purpose: at most 10 internal steps per communication step, and a
 * 1 s step across the first release. */
static void case_cvode_fail(void)
{
    sim s;
    const setting set[] = {{"max_steps", 10}};
    sim_open(&s, "cvode_fail", set, 1);
    s.allow_fail = 1;
    sim_run(&s, 4.0, 1.0); /* at rest: no solver steps, no failure */
    CHECK_MSG(!s.failed && s.y[Y_steps] == 0, "failed at rest: steps %g", s.y[Y_steps]);
    const double t_before = s.t;
    test_log_clear(&s.log);
    const fmi2Status st = sim_step_to(&s, 5.0);
    CHECK_MSG(st == fmi2Discard || st == fmi2Error, "a 1 s step across the release with max_steps = 10 returned %s",
              st_name(st));
    CHECK_MSG(s.log.errors > 0, "no message with status fmi2Discard or fmi2Error logged");
    CHECK_MSG(strstr(s.log.all, "max_steps") || strstr(s.log.all, "TOO_MUCH_WORK") || strstr(s.log.all, "mxstep"),
              "the log does not name the reason (too many steps): %s", s.log.all);
    printf("NOTE cvode_fail: fmi2DoStep(%g, 1) returned %s; logged:\n%s", t_before, st_name(st), s.log.all);
    fmi2Real t_last = NAN;
    const fmi2Status gs = api.GetRealStatus(s.c, fmi2LastSuccessfulTime, &t_last);
    CHECK_MSG(gs == fmi2OK, "fmi2GetRealStatus(fmi2LastSuccessfulTime) returned %s", st_name(gs));
    printf("NOTE cvode_fail: fmi2LastSuccessfulTime = %.17g s (step was %g to 5)\n", t_last, t_before);
    CHECK_MSG(t_last >= t_before && t_last < 5.0, "last successful time %.17g not in [%g, 5)", t_last, t_before);
    /* the outputs are still readable and finite, the state consistent */
    s.t = t_last;
    observe(&s);
    sim_report(&s);
    /* reset and rerun with the default max_steps: completes */
    CHECK(api.Reset(s.c) == fmi2OK);
    test_log_clear(&s.log);
    log_events_only(&s);
    CHECK(api.SetupExperiment(s.c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(api.EnterInitializationMode(s.c) == fmi2OK);
    CHECK_MSG(test_get(&api, s.c, "max_steps") == 500000, "max_steps after reset = %g",
              test_get(&api, s.c, "max_steps"));
    CHECK(api.ExitInitializationMode(s.c) == fmi2OK);
    s.t = 0.0;
    s.allow_fail = 0;
    s.failed = 0;
    s.last_av = 0;
    s.label = "cvode_fail_rerun";
    s.worst = fmi2OK;
    const double cpu0 = s.cpu;
    sim_run(&s, 20.0, 1.0);
    printf("NOTE cvode_fail: after fmi2Reset with the default max_steps the 1 s steps to 20 s gave %s, "
           "%.0f avalanche(s), CPU %.4f s\n",
           st_name(s.worst), s.y[Y_avalanches], s.cpu - cpu0);
    CHECK(!s.failed && s.y[Y_avalanches] >= 1);
    sim_report(&s);
    sim_close(&s);

    /* a second instance freed straight from stepFailed */
    sim f;
    sim_open(&f, "cvode_fail_free", set, 1);
    f.allow_fail = 1;
    sim_run(&f, 4.0, 1.0);
    const fmi2Status st2 = sim_step_to(&f, 5.0);
    CHECK(st2 == fmi2Discard || st2 == fmi2Error);
    sim_close(&f); /* must not crash or leak (ASan build) */
}

typedef struct {
    const char *name;
    void (*fn)(void);
    int slow;
    const char *what;
} case_def;

static const case_def cases[] = {
    {"omega_zero", case_omega_zero, 0, "Omega = 0 for 1e6 s (1000 s steps, then 0.01 s)"},
    {"omega_tiny", case_omega_tiny, 0, "Omega = 1e-5 rad/s to 9000 s in 10 s steps"},
    {"omega_fast", case_omega_fast, 0, "Omega = 2 rad/s for 5 s"},
    {"reversal", case_reversal, 0, "Omega 0.02 -> -0.02 rad/s at release + 0.2 s, to 60 s"},
    {"omega_steps", case_omega_steps, 0, "Omega 0 / 0.1 rad/s every 0.5 s for 60 s"},
    {"W_2mm", case_W_2mm, 0, "W = 2 mm, 10 s"},
    {"W_eq_R", case_W_R, 0, "W = R = 144 mm, 20 s"},
    {"W_gt_R", case_W_gt_R, 0, "W = 1.5 R (documented warning), 20 s"},
    {"d_0.3mm", case_d_small, 0, "d = 0.3 mm, 20 s"},
    {"d_10mm", case_d_large, 0, "d = 10 mm, 20 s"},
    {"theta_start_24.6", case_ts_low, 0, "theta_start = 24.6 deg, theta_0 = 20 deg, 30 s"},
    {"theta_start_60", case_ts_high, 0, "theta_start = 60 deg, 40 s"},
    {"N_8", case_N8, 0, "N = 8, 30 s"},
    {"N_4000", case_N4000, 1, "N = 4000, 6 s (one release)"},
    {"rtol_1e-2", case_rtol_loose, 0, "rtol = 1e-2, 20 s"},
    {"rtol_1e-12", case_rtol_tight, 1, "rtol = 1e-12, 6 s (one release)"},
    {"step_1e-6", case_step_tiny, 0, "1e-6 s steps from 4.35 to 4.40 s vs 0.01 s"},
    {"step_100", case_step_huge, 0, "100 s steps to 300 s vs 0.01 s"},
    {"step_random", case_step_random, 0, "3 sequences of random steps (1e-5 to 10 s) to 120 s vs 0.01 s"},
    {"cvode_fail", case_cvode_fail, 0, "max_steps = 10; then reset, rerun, free"},
};
enum { NCASES = sizeof cases / sizeof cases[0] };

/* --all: each case in a child (a crash or a hang is that case's result, not the table's
 * end), stdout captured to pull the RESULT lines into a table. */
static int run_all(const char *so, int timeout_s)
{
    int failed = 0;
    printf("| case | what | init | worst DoStep | warnings | errors | DoStep CPU [s] | process CPU [s] | wall [s] | "
           "integrator steps | avalanches | result |\n");
    printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    fflush(stdout);
    char *details = calloc(1, 1 << 20);
    size_t dlen = 0;
    for (int i = 0; i < NCASES; i++) {
        int fd[2];
        if (pipe(fd) != 0) return 2;
        struct timespec w0, w1;
        clock_gettime(CLOCK_MONOTONIC, &w0);
        pid_t pid = fork();
        if (pid == 0) {
            close(fd[0]);
            dup2(fd[1], 1);
            dup2(fd[1], 2);
            setvbuf(stdout, NULL, _IOLBF, 0);
            alarm((unsigned)timeout_s);
            if (fmu_api_load(&api, so)) _exit(2);
            cases[i].fn();
            fmu_api_unload(&api);
            const int rc = test_done(cases[i].name);
            fflush(NULL);
            _exit(rc);
        }
        close(fd[1]);
        char *buf = malloc(1 << 18);
        size_t len = 0;
        ssize_t r;
        while ((r = read(fd[0], buf + len, (1 << 18) - 1 - len)) > 0) len += (size_t)r;
        buf[len] = '\0';
        close(fd[0]);
        int wst = 0;
        struct rusage ru;
        memset(&ru, 0, sizeof ru);
        wait4(pid, &wst, 0, &ru);
        const double proc_cpu =
            ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
        clock_gettime(CLOCK_MONOTONIC, &w1);
        const double wall = (w1.tv_sec - w0.tv_sec) + 1e-9 * (w1.tv_nsec - w0.tv_nsec);
        const char *res = WIFEXITED(wst) && WEXITSTATUS(wst) == 0        ? "pass"
                          : WIFSIGNALED(wst) && WTERMSIG(wst) == SIGALRM ? "HANG"
                          : WIFSIGNALED(wst)                             ? "CRASH"
                                                                         : "FAIL";
        failed += strcmp(res, "pass") != 0;
        /* sum the CPU and the warnings over the case's instances; the main instance's line
         * (label == case name) gives the status columns */
        double cpu = 0, steps = 0, av = 0;
        int warn = 0, err = 0;
        char init[32] = "-", worst[32] = "-";
        for (char *p = buf; (p = strstr(p, "RESULT label=")); p++) {
            char lab[64], in[32], wo[32];
            int wn, en;
            double c, sst, a;
            long ds;
            double st;
            if (sscanf(p,
                       "RESULT label=%63s init=%31s worst=%31s warnings=%d errors=%d cpu_s=%lf sim_s=%lf dosteps=%ld "
                       "cvode_steps=%lf rhs=%*f jac=%*f avalanches=%lf",
                       lab, in, wo, &wn, &en, &c, &sst, &ds, &st, &a) == 10) {
                cpu += c;
                warn += wn;
                err += en;
                if (strcmp(lab, cases[i].name) == 0) {
                    snprintf(init, sizeof init, "%s", in);
                    snprintf(worst, sizeof worst, "%s", wo);
                    steps = st;
                    av = a;
                }
            }
        }
        printf("| %s | %s | %s | %s | %d | %d | %.3f | %.3f | %.2f | %.0f | %.0f | %s |\n", cases[i].name,
               cases[i].what, init, worst, warn, err, cpu, proc_cpu, wall, steps, av, res);
        fflush(stdout);
        int n = snprintf(details + dlen, (1 << 20) - dlen, "### %s\n\n```\n%s```\n\n", cases[i].name, buf);
        if (n > 0 && dlen + (size_t)n < (1 << 20)) dlen += (size_t)n;
        free(buf);
    }
    printf("\n%s", details);
    free(details);
    return failed != 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s RotatingDrum.so <case> | --list | --all\n", argv[0]);
        return 2;
    }
    if (strcmp(argv[2], "--list") == 0) {
        for (int i = 0; i < NCASES; i++) printf("%s%s\n", cases[i].name, cases[i].slow ? " slow" : "");
        return 0;
    }
    if (strcmp(argv[2], "--all") == 0) {
        const char *to = getenv("STABILITY_TIMEOUT");
        return run_all(argv[1], to ? atoi(to) : 120);
    }
    for (int i = 0; i < NCASES; i++) {
        if (strcmp(argv[2], cases[i].name) != 0) continue;
        if (fmu_api_load(&api, argv[1])) return 2;
        const double c0 = cpu_now();
        cases[i].fn();
        printf("CPU %s: %.4f s for the whole case (process CPU, including set-up and reference runs)\n", cases[i].name,
               cpu_now() - c0);
        fmu_api_unload(&api);
        return test_done(cases[i].name);
    }
    fprintf(stderr, "unknown case %s (--list names them)\n", argv[2]);
    return 2;
}
