/* SPDX-License-Identifier: BSD-2-Clause */
/* The integrator counters (steps, rhs_evals, jac_evals) against CVODE's own.
 *
 * The model sums CVODE's counters over its restarts: CVodeReInit sets CVODE's counters back
 * to zero, and the model restarts CVODE at every release (solver = cvode) and at every
 * hand-over to it (solver = auto). Here the test keeps its own sum of what CVODE reports
 * (CVodeGetNumSteps, CVodeGetNumRhsEvals + CVodeGetNumLinRhsEvals, CVodeGetNumJacEvals),
 * read after every drum_advance, starting a new term whenever the log says CVODE was
 * restarted, and the outputs must equal that sum exactly at every point. Besides:
 *  - jac_evals moves when it must: a restart of CVODE is followed by at least one Jacobian
 *    (its first Newton iteration sets the linear system up), so each avalanche under
 *    cvode adds at least one; at rest nothing changes;
 *    and CVODE takes one at least every 71 steps;
 *  - and only then: the projection stepper evaluates no Jacobian (solver = projection:
 *    jac_evals stays 0 while steps grows), nor does auto before CVODE takes over.
 * Scenes at the defaults (N = 200): A, solver = cvode at Omega = 0.02 rad/s for 30 s (three
 * releases); B, solver = projection, the same for 6 s; C, solver = auto at Omega = 0.3 rad/s
 * for 5 s (continuous flow: CVODE takes over at 2.0 s). 0.01 s communication steps. */
#include "drum_internal.h"
#include "testkit.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    int restarts; /* releases and hand-overs to CVODE logged so far */
} events;

static void logger(void *ctx, drum_log_kind kind, const char *msg)
{
    events *e = ctx;
    if (kind != DRUM_LOG_EVENT) return;
    if (strstr(msg, "CVODE takes over") || strstr(msg, "release")) e->restarts++;
}

static drum *make(int solver, double omega, events *e)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    p[DRUM_P_solver] = solver;
    drum *m = drum_create(p, 0.0, logger, e);
    if (!m) {
        printf("FAIL: no instance\n");
        exit(1);
    }
    drum_set_omega(m, omega);
    return m;
}

typedef struct {
    long steps, rhs, jac;
} counts;

/* CVODE's counters since its last restart (zero before it ever ran). */
static counts cvode_counts(const drum *m)
{
    counts c = {0, 0, 0};
    long lr = 0;
    if (!m->cvode) return c;
    if (CVodeGetNumSteps(m->cvode, &c.steps) < 0 || CVodeGetNumRhsEvals(m->cvode, &c.rhs) < 0 ||
        CVodeGetNumJacEvals(m->cvode, &c.jac) < 0 || CVodeGetNumLinRhsEvals(m->cvode, &lr) < 0)
        FAIL("CVODE's counters cannot be read");
    c.rhs += lr;
    return c;
}

static double out(drum *m, drum_output_id id)
{
    double y[DRUM_Y_COUNT];
    drum_outputs(m, y);
    return y[id];
}

/* Runs to t_end in 0.01 s steps, summing CVODE's counters; with check_steps_rhs the steps and
 * rhs_evals outputs must equal CVODE's sums too (no projection stepper in the run). */
static void follow(const char *label, drum *m, events *e, double t_end, int check_steps_rhs, long *min_jac_per_restart,
                   long *jac_at_rest_moves)
{
    counts sum = {0, 0, 0}, base = {0, 0, 0};
    int restarts = e->restarts, mismatches = 0, have_start = 0, flowing_prev = 0;
    long start = 0, jac_prev = 0;
    *min_jac_per_restart = -1;
    *jac_at_rest_moves = 0;
    for (long k = 1; k <= lround(t_end / 0.01); k++) {
        if (drum_advance(m, k * 0.01) > DRUM_WARNING) {
            FAIL("%s: drum_advance to %.2f s failed", label, k * 0.01);
            break;
        }
        const counts now = cvode_counts(m);
        if (e->restarts != restarts) {
            /* CVODE restarted in this interval: its counters began again from zero, and the
             * previous restart's share of Jacobians is complete at the previous point */
            if (have_start && (*min_jac_per_restart < 0 || jac_prev - start < *min_jac_per_restart))
                *min_jac_per_restart = jac_prev - start;
            start = jac_prev, have_start = 1;
            base = (counts){0, 0, 0};
            restarts = e->restarts;
        }
        sum.steps += now.steps - base.steps, sum.rhs += now.rhs - base.rhs, sum.jac += now.jac - base.jac;
        base = now;
        const long jac = (long)out(m, DRUM_Y_jac_evals);
        const int flowing = out(m, DRUM_Y_flowing) != 0.0;
        if (!flowing && !flowing_prev && jac != jac_prev) (*jac_at_rest_moves)++;
        int bad = jac != sum.jac;
        if (check_steps_rhs)
            bad |= (long)out(m, DRUM_Y_steps) != sum.steps || (long)out(m, DRUM_Y_rhs_evals) != sum.rhs;
        if (bad && mismatches++ < 5)
            FAIL("%s, t = %.2f s: outputs steps %.0f, rhs_evals %.0f, jac_evals %ld; CVODE's sums %ld, %ld, %ld", label,
                 k * 0.01, out(m, DRUM_Y_steps), out(m, DRUM_Y_rhs_evals), jac, sum.steps, sum.rhs, sum.jac);
        jac_prev = jac;
        flowing_prev = flowing;
    }
    if (have_start) {
        const long share = (long)out(m, DRUM_Y_jac_evals) - start;
        if (*min_jac_per_restart < 0 || share < *min_jac_per_restart) *min_jac_per_restart = share;
    }
    REPORT(mismatches == 0,
           "%s: to %.0f s, %d CVODE restart(s); outputs steps %.0f, rhs_evals %.0f, jac_evals %.0f; "
           "CVODE's sums %ld, %ld, %ld",
           label, t_end, e->restarts, out(m, DRUM_Y_steps), out(m, DRUM_Y_rhs_evals), out(m, DRUM_Y_jac_evals),
           sum.steps, sum.rhs, sum.jac);
}

int main(void)
{
    long min_share, rest_moves;
    events e = {0};

    drum *m = make(DRUM_SOLVER_CVODE, 0.02, &e);
    follow("A cvode", m, &e, 30.0, 1, &min_share, &rest_moves);
    REPORT(e.restarts == 3 && out(m, DRUM_Y_avalanches) == 3.0, "A cvode: %d restarts, %.0f releases (3 expected)",
           e.restarts, out(m, DRUM_Y_avalanches));
    REPORT(min_share >= 1, "A cvode: each avalanche adds at least one Jacobian (fewest: %ld)", min_share);
    /* CVODE re-evaluates the Jacobian at a set-up once 51 steps have passed since the last
     * (msbj), and calls set-up at least every 20 steps (msbp): one in every 71 steps at least */
    REPORT(out(m, DRUM_Y_jac_evals) >= floor(out(m, DRUM_Y_steps) / 71.0),
           "A cvode: %.0f Jacobians for %.0f steps, at least one every 71 steps", out(m, DRUM_Y_jac_evals),
           out(m, DRUM_Y_steps));
    REPORT(rest_moves == 0, "A cvode: jac_evals unchanged at rest (%ld changes)", rest_moves);
    drum_free(m);

    e = (events){0};
    m = make(DRUM_SOLVER_PROJECTION, 0.02, &e);
    for (long k = 1; k <= 600; k++) drum_advance(m, k * 0.01);
    REPORT(out(m, DRUM_Y_avalanches) == 1.0 && out(m, DRUM_Y_steps) > 0.0 && out(m, DRUM_Y_jac_evals) == 0.0,
           "B projection: %.0f release(s), %.0f steps, %.0f Jacobians (0 expected)", out(m, DRUM_Y_avalanches),
           out(m, DRUM_Y_steps), out(m, DRUM_Y_jac_evals));
    drum_free(m);

    e = (events){0};
    m = make(DRUM_SOLVER_AUTO, 0.3, &e);
    double jac_before = -1.0, t_over = -1.0;
    for (long k = 1; k <= 500 && t_over < 0.0; k++) {
        drum_advance(m, k * 0.01);
        if (e.restarts >= 2)
            t_over = k * 0.01; /* the release, then "CVODE takes over" */
        else
            jac_before = out(m, DRUM_Y_jac_evals);
    }
    REPORT(t_over > 0.0 && jac_before == 0.0, "C auto: no Jacobian before CVODE takes over (%.0f), by %.2f s",
           jac_before, t_over);
    drum_free(m);
    e = (events){0};
    m = make(DRUM_SOLVER_AUTO, 0.3, &e);
    follow("C auto", m, &e, 5.0, 0, &min_share, &rest_moves);
    REPORT(out(m, DRUM_Y_jac_evals) >= 1.0, "C auto: CVODE evaluated %.0f Jacobians in the continuous flow",
           out(m, DRUM_Y_jac_evals));
    drum_free(m);
    return test_done("test_counters");
}
