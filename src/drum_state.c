/* SPDX-License-Identifier: BSD-2-Clause */
/* Serialized model state, an explicit byte format (little-endian, fixed width, written
 * byte by byte with include/byte_codec.h, so it does not depend on the host's struct layout):
 *
 *   offset  size      field
 *   0       4         magic "DRMS"
 *   4       4         format version (u32) = 3 (3: with the parameters model and start, and
 *                     the rest anchor)
 *   8       4         N (u32)
 *   12      4         regime (u32): 0 at rest, 1 flowing
 *   16      8 P       parameters in drum_param_id order (f64), P = DRUM_P_COUNT
 *   ...     8 x 3     t, Omega, theta_stop (f64)
 *   ...     8 x 4     avalanches, steps, rhs evals, jac evals (i64)
 *   ...     8         theta (f64)
 *   ...     8 N       h_0 .. h_{N-1} (f64)
 *   ...     8 (N-1)   U_1 .. U_{N-1} (f64)
 *   ...     8         integrator while flowing (u64): 0 projection, 1 CVODE
 *   ...     8 x 2     ts, the time of the stored h, U, theta (f64; below t only inside a
 *                     projection step), and the auto switch's dwell start (f64, NaN: none)
 *   ...     8 x 3     projection steps, flux evaluations, redone steps (i64)
 *   ...     8         the stored state's wave speed as the step that made it computed it
 *                     (f64; NaN: not known, computed from U), which sets the next step
 *   ...     8         whether a face has moved since the release (u64: 0 or 1)
 *   ...     8 x 2     the rest anchor t_r, theta_r (f64): at rest theta = theta_r +
 *                     Omega (t - t_r), and the release time follows from it (while the pile
 *                     flows, the last rest's, unused until the next stop sets a new one)
 *
 * The projection stepper is a one-step method: its state is all of it, and a restored run
 * continues bit-identical to the run that was never interrupted (the look-ahead step from
 * ts is recomputed, the same to the bit). CVODE's history is not part of the state: loading
 * re-initialises it from y, so a restored CVODE run continues identically every time it is
 * restored, but not identically to the uninterrupted run. A state loads only into
 * an instance made with the same parameters (the FMU builds that instance first). */
#include "drum_internal.h"

#include "byte_codec.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define STATE_VERSION 3u
#define HEADER_BYTES 16u
#define COUNT_MAX ((uint64_t)DRUM_COUNT_MAX)

static size_t size_for(int N) { return HEADER_BYTES + 8u * (DRUM_P_COUNT + 3u + 4u + 2u * (size_t)N + 10u); }

size_t drum_state_size(const drum *m) { return size_for(m->c.N); }

drum_status drum_state_save(const drum *m, unsigned char *buf, size_t len)
{
    const int N = m->c.N;
    if (len < size_for(N)) {
        drum_logf(m, DRUM_LOG_ERROR, "state buffer of %zu bytes is too small: %zu needed", len, size_for(N));
        return DRUM_ERROR;
    }
    byte_writer w = {buf, len, 0}, *b = &w;
    put_bytes(b, "DRMS", 4);
    put_u32(b, STATE_VERSION);
    put_u32(b, (uint32_t)N);
    put_u32(b, (uint32_t)m->regime);
    for (int i = 0; i < DRUM_P_COUNT; i++) put_f64(b, m->p[i]);
    put_f64(b, m->t);
    put_f64(b, m->omega);
    put_f64(b, m->theta_stop);
    long s, r, j;
    drum_solver_counters(m, &s, &r, &j);
    put_u64(b, (uint64_t)m->avalanches);
    put_u64(b, (uint64_t)s);
    put_u64(b, (uint64_t)r);
    put_u64(b, (uint64_t)j);
    put_f64(b, m->theta);
    for (int i = 0; i < N; i++) put_f64(b, m->h[i]);
    for (int j = 1; j < N; j++) put_f64(b, m->U[j]);
    put_u64(b, (uint64_t)m->integ);
    put_f64(b, m->ts);
    put_f64(b, m->dwell_t);
    put_u64(b, (uint64_t)m->pj_steps);
    put_u64(b, (uint64_t)m->pj_evals);
    put_u64(b, (uint64_t)m->pj_redone);
    put_f64(b, m->pj_c);
    put_u64(b, (uint64_t)m->pj_moved);
    /* the anchor the rest motion is computed from: re-basing it on (t, theta) at a load would
     * move theta and the release time by a rounding, and the run would no longer be the same */
    put_f64(b, m->rest_t);
    put_f64(b, m->rest_theta);
    return w.pos == size_for(N) ? DRUM_OK : DRUM_ERROR; /* size_for and the fields agree */
}

drum_status drum_state_load(drum *m, const unsigned char *buf, size_t len)
{
    if (!buf || len < HEADER_BYTES || memcmp(buf, "DRMS", 4) != 0) {
        drum_logf(m, DRUM_LOG_ERROR, "not a drum state: %zu bytes without the DRMS magic", len);
        return DRUM_ERROR;
    }
    byte_reader rd = {buf, len, 4, 0}, *b = &rd;
    const uint32_t version = get_u32(b);
    const uint32_t N = get_u32(b);
    const uint32_t regime = get_u32(b);
    if (version != STATE_VERSION) {
        drum_logf(m, DRUM_LOG_ERROR, "drum state format version %u, this model reads version %u only%s", version,
                  STATE_VERSION,
                  version == 1   ? " (an older build's state: it lacks the integrator "
                                   "in charge and the projection stepper's time, and cannot be continued exactly)"
                  : version == 2 ? " (an older build's state: it lacks the parameter model, the fidelity level)"
                                 : "");
        return DRUM_ERROR;
    }
    if (N < 4 || N > 100000 || len != size_for((int)N) || regime > 1) {
        drum_logf(m, DRUM_LOG_ERROR, "drum state is inconsistent: N = %u, regime %u, %zu bytes", N, regime, len);
        return DRUM_ERROR;
    }
    /* The length only says the buffer is self-consistent; the arrays are this instance's. */
    if ((int)N != m->c.N) {
        drum_logf(m, DRUM_LOG_ERROR, "drum state holds N = %u cells, this instance has N = %d", N, m->c.N);
        return DRUM_ERROR;
    }
    double p[DRUM_P_COUNT];
    for (int i = 0; i < DRUM_P_COUNT; i++) p[i] = get_f64(b);
    for (int i = 0; i < DRUM_P_COUNT; i++)
        if (!(p[i] == m->p[i])) {
            drum_logf(m, DRUM_LOG_ERROR,
                      "drum state was saved with %s = %.17g, this instance has %.17g: "
                      "create the instance with the state's parameters first",
                      drum_param_table()[i].name, p[i], m->p[i]);
            return DRUM_ERROR;
        }
    const double t = get_f64(b), omega = get_f64(b), theta_stop = get_f64(b);
    uint64_t count[4];
    for (int k = 0; k < 4; k++) count[k] = get_u64(b);
    if (!isfinite(t) || !isfinite(omega) || !(fabs(theta_stop) < M_PI / 2)) {
        drum_logf(m, DRUM_LOG_ERROR,
                  "drum state holds t = %g s, Omega = %g rad/s, theta_stop = %g rad: "
                  "t and Omega must be finite, abs(theta_stop) below 90 deg",
                  t, omega, theta_stop);
        return DRUM_ERROR;
    }
    /* A count beyond 2^53 is no longer exact in the double output that reports it, and no run
     * gets there (9e15 CVODE steps). Nearer 2^63 the next release or step would overflow the
     * signed counters (avalanches = 2^63 - 1, then one more release). */
    static const char *const count_name[4] = {"avalanches", "steps", "rhs_evals", "jac_evals"};
    for (int k = 0; k < 4; k++)
        if (count[k] > COUNT_MAX) {
            drum_logf(m, DRUM_LOG_ERROR, "drum state holds the counter %s = %llu, beyond 2^53 (or negative)",
                      count_name[k], (unsigned long long)count[k]);
            return DRUM_ERROR;
        }
    const long av = (long)count[0], s = (long)count[1], r = (long)count[2], j = (long)count[3];
    const double theta = get_f64(b);
    if (!(fabs(theta) < M_PI / 2)) {
        drum_logf(m, DRUM_LOG_ERROR, "drum state holds theta = %g rad: abs(theta) must be below 90 deg", theta);
        return DRUM_ERROR;
    }
    /* At rest the pile turns with the drum and is released on reaching +-theta_start
     * (drum_advance), so a resting pile steeper than that is none the model can be in: with
     * Omega = 0 it would stay so for ever, else be released at once at the wrong angle. The
     * rest motion theta = rest_theta + Omega (t - rest_t) of a step that ends on the release
     * time can round past theta_start by a few ulps of theta_start and of Omega t; 8 of each
     * are allowed, but never more than 1e-6 rad, which Omega t reaches at 5.6e8 rad (18 years
     * at 1 rad/s), so that a forged Omega t of 1e308 cannot allow any theta. */
    const double theta_start = m->p[DRUM_P_theta_start];
    const double slack = fmin(8.0 * DBL_EPSILON * (theta_start + fabs(omega) * fabs(t)), 1e-6);
    if (regime == REGIME_REST && !(fabs(theta) <= theta_start + slack)) {
        drum_logf(m, DRUM_LOG_ERROR,
                  "drum state holds a pile at rest at theta = %.17g rad, steeper than "
                  "theta_start = %.17g rad, where it is released",
                  theta, theta_start);
        return DRUM_ERROR;
    }
    /* Read into a candidate first: the instance takes the state only once all of it is known
     * to be good, so that a refused state leaves it as it was. */
    double *h = malloc(sizeof(double) * N), *U = malloc(sizeof(double) * (N + 1u));
    if (!h || !U) {
        free(h);
        free(U);
        drum_logf(m, DRUM_LOG_ERROR, "out of memory reading a drum state of N = %u cells", N);
        return DRUM_ERROR;
    }
    int finite = 1;
    for (uint32_t i = 0; i < N; i++) {
        h[i] = get_f64(b);
        finite = finite && isfinite(h[i]);
    }
    U[0] = U[N] = 0.0;
    /* U^2 must be finite too: the depth D(U) takes the fifth root of U^2 + u_reg^2 with
     * drum_root5, which is valid for finite arguments only (U_13 = -1.1e227 gives finite but
     * meaningless outputs, theta_dot = 6.7e288, then a NaN after its discard). */
    for (uint32_t k = 1; k < N; k++) {
        U[k] = get_f64(b);
        finite = finite && isfinite(U[k] * U[k]);
    }
    const uint64_t integ = get_u64(b);
    const double ts = get_f64(b), dwell_t = get_f64(b);
    uint64_t pj[3];
    for (int k = 0; k < 3; k++) pj[k] = get_u64(b);
    const double pj_c = get_f64(b);
    const uint64_t moved = get_u64(b);
    const double rest_t = get_f64(b), rest_theta = get_f64(b);
    const int solver = (int)m->p[DRUM_P_solver];
    const char *bad_integ = NULL;
    if (integ > INTEG_CVODE)
        bad_integ = "an unknown integrator";
    else if (regime == REGIME_FLOWING && integ == INTEG_CVODE && solver == DRUM_SOLVER_PROJECTION)
        bad_integ = "CVODE in charge, with solver = projection";
    else if (regime == REGIME_FLOWING && integ == INTEG_PROJ && solver == DRUM_SOLVER_CVODE)
        bad_integ = "the projection stepper in charge, with solver = cvode";
    else if (!(ts <= t) || !isfinite(ts) || ((regime == REGIME_REST || integ == INTEG_CVODE) && ts != t))
        bad_integ = "a step time ts after t, or ts != t where no projection step is under way";
    else if (!isnan(dwell_t) && !(dwell_t <= ts))
        bad_integ = "a dwell start after ts";
    else if (!isnan(pj_c) && !(pj_c >= 0.0 && pj_c < INFINITY))
        bad_integ = "a negative or infinite wave speed";
    else if (moved > 1)
        bad_integ = "a moved flag other than 0 or 1";
    for (int k = 0; k < 3 && !bad_integ; k++)
        if (pj[k] > COUNT_MAX) bad_integ = "a projection counter beyond 2^53";
    /* at rest theta is what the anchor gives, to the bit (drum_advance computes it so) */
    if (!bad_integ && !(isfinite(rest_t) && isfinite(rest_theta)))
        bad_integ = "a rest anchor that is not finite";
    else if (!bad_integ && regime == REGIME_REST && !(rest_t <= t && rest_theta + omega * (t - rest_t) == theta))
        bad_integ = "a rest anchor that does not give theta at t";
    if (bad_integ) {
        drum_logf(m, DRUM_LOG_ERROR, "drum state holds %s (integrator %llu, t = %.17g s, ts = %.17g s)", bad_integ,
                  (unsigned long long)integ, t, ts);
        free(h);
        free(U);
        return DRUM_ERROR;
    }
    /* At rest every face is still: drum_enter_rest sets U = 0 exactly. Velocities there would
     * not show in the outputs, but would start the next avalanche. */
    uint32_t moving = 0;
    for (uint32_t k = 1; k < N && finite && regime == REGIME_REST && !moving; k++)
        if (U[k] != 0.0) moving = k;
    drum cand = *m; /* shares the constants and the grid; only read below */
    cand.h = h;
    cand.U = U;
    cand.theta = theta;
    cand.t = t;
    cand.omega = omega;
    cand.regime = (drum_regime)regime;
    cand.avalanches = av;
    cand.theta_stop = theta_stop;
    cand.tot_steps = s;
    cand.tot_rhs = r;
    cand.tot_jac = j;
    cand.integ = (drum_integ)integ;
    cand.ts = ts;
    cand.dwell_t = dwell_t;
    cand.pj_steps = (long)pj[0];
    cand.pj_evals = (long)pj[1];
    cand.pj_redone = (long)pj[2];
    cand.pj_valid = 0;
    cand.pj_c = pj_c;
    cand.pj_moved = (int)moved;
    /* Finite values can still overflow what is made of them (h = 1e185 makes torque = inf); a
     * state the model reached has finite outputs, so one that has not is refused. */
    double y[DRUM_Y_COUNT];
    int bad_output = -1;
    /* Inside a projection step the outputs need the step from ts, which must reach t. It is
     * computed into the instance's look-ahead buffers, which the instance recomputes below if
     * the state is refused. */
    int beyond_step = 0;
    const int mid_step = regime == REGIME_FLOWING && integ == INTEG_PROJ && t > ts;
    if (finite && !moving && mid_step) {
        const drum_status la = drum_proj_lookahead(&cand);
        const double t_next = drum_proj_next_time(&cand);
        beyond_step = la != DRUM_OK || !(t <= t_next);
    }
    if (finite && !moving && !beyond_step) {
        drum_outputs_of(&cand, y);
        for (int i = 0; i < DRUM_Y_COUNT && bad_output < 0; i++)
            if (!isfinite(y[i])) bad_output = i;
    }
    if (!finite)
        drum_logf(m, DRUM_LOG_ERROR,
                  "drum state holds a non-finite surface height, or a velocity that is "
                  "not finite or beyond 1.3e154 m/s (whose square overflows)");
    else if (moving)
        drum_logf(m, DRUM_LOG_ERROR, "drum state holds a pile at rest with U_%u = %g m/s: at rest every face is still",
                  moving, U[moving]);
    else if (beyond_step)
        drum_logf(m, DRUM_LOG_ERROR, "drum state holds t = %.17g s beyond the projection step from ts = %.17g s", t,
                  ts);
    else if (bad_output >= 0)
        drum_logf(m, DRUM_LOG_ERROR, "drum state gives the non-finite output %s = %g: its values are out of range",
                  drum_output_name((drum_output_id)bad_output), y[bad_output]);
    if (!finite || moving || beyond_step || bad_output >= 0) {
        free(h);
        free(U);
        if (mid_step) {
            /* the look-ahead buffers are the instance's: make them its own again */
            m->pj_valid = 0;
            const long ev = m->pj_evals, rd = m->pj_redone;
            if (m->regime == REGIME_FLOWING && m->integ == INTEG_PROJ && m->t > m->ts) (void)drum_proj_lookahead(m);
            m->pj_evals = ev;
            m->pj_redone = rd;
        }
        return DRUM_ERROR;
    }
    m->out_valid = 0;
    memcpy(m->h, h, sizeof(double) * N);
    memcpy(m->U, U, sizeof(double) * (N + 1u));
    free(h);
    free(U);
    m->theta = theta;
    m->t = t;
    m->omega = omega;
    m->avalanches = av;
    m->regime = (drum_regime)regime;
    m->rest_t = rest_t;
    m->rest_theta = rest_theta;
    m->theta_stop = theta_stop;
    m->integ = (drum_integ)integ;
    m->ts = ts;
    m->dwell_t = dwell_t;
    m->pj_valid = cand.pj_valid;
    m->pj_stop = cand.pj_stop;
    m->pj_dt = cand.pj_dt;
    m->pj_theta = cand.pj_theta;
    m->pj_alpha = cand.pj_alpha;
    m->pj_umin = cand.pj_umin;
    m->pj_cend = cand.pj_cend;
    m->pj_cnext = cand.pj_cnext;
    m->pj_c = cand.pj_c;
    m->pj_moved = cand.pj_moved;
    m->pj_moves = cand.pj_moves;
    m->start_pending = 0; /* the loaded state is the start */
    if (drum_solver_reinit(m) != 0) return DRUM_ERROR;
    m->tot_steps = s;
    m->tot_rhs = r;
    m->tot_jac = j;
    m->pj_steps = (long)pj[0];
    m->pj_evals = (long)pj[1];
    m->pj_redone = (long)pj[2];
    return DRUM_OK;
}
