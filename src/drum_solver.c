/* SPDX-License-Identifier: BSD-2-Clause */
/* CVODE set-up and stepping for the flowing regime (BDF, Newton, banded direct solver).
 * Every SUNDIALS return code is checked and turned into a logged DRUM_ERROR/DRUM_DISCARD;
 * SUNDIALS' own messages are routed to the instance's logger, never to stderr. */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define FIRST_STEP 1e-6 /* s, against avalanche time scales of 0.01 to 1 s */

/* CVODE's error weights 1 / (rtol |v| + atol) with v = h for the surface unknowns: g is of
 * size R theta, and a tolerance relative to it (5e-4 m at rtol 1e-2) let slope errors of 0.3
 * through, so that the stop test never passed and the pile crept for ever. */
static int error_weights(N_Vector y, N_Vector ewt, void *data)
{
    drum *m = data;
    const double *Y = N_VGetArrayPointer(y), *a = N_VGetArrayPointer(m->atol);
    double *w = N_VGetArrayPointer(ewt);
    const double rtol = m->p[DRUM_P_rtol];
    const double theta = drum_theta_of(m, Y);
    for (int i = 0; i < m->c.N; i++) w[IDX_G(i)] = 1.0 / (rtol * fabs(Y[IDX_G(i)] + m->x[i] * theta) + a[IDX_G(i)]);
    for (int j = 1; j < m->c.N; j++) w[IDX_U(j)] = 1.0 / (rtol * fabs(Y[IDX_U(j)]) + a[IDX_U(j)]);
    return 0;
}

/* CVODE failures after which a shorter step or another state may succeed: the FMU answers
 * them with fmi2Discard, the others with fmi2Error. */
static int discard_worthy(int flag)
{
    switch (flag) {
    case CV_TOO_MUCH_WORK:
    case CV_TOO_MUCH_ACC:
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
    case CV_RHSFUNC_FAIL:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
    case CV_FIRST_RHSFUNC_ERR: /* the state the run starts from is one the model refuses (theta past 90 deg) */
        return 1;
    default: return 0;
    }
}

static void err_handler(int code, const char *module, const char *function, char *msg, void *data)
{
    drum *m = data;
    drum_logf(m, code < 0 && !discard_worthy(code) ? DRUM_LOG_ERROR : DRUM_LOG_WARNING, "%s %s (%d): %s", module,
              function, code, msg);
}

/* SUNDIALS 6.4 returns the flag's name in memory the caller must free. */
static void log_flag(drum *m, drum_log_kind kind, const char *what, int flag)
{
    char *name = CVodeGetReturnFlagName(flag);
    drum_logf(m, kind, "%s: %s", what, name ? name : "unknown flag");
    free(name);
}

/* Logs a failed set-up call and tells the caller to give up. */
static int failed(drum *m, const char *call, int flag)
{
    if (flag >= 0) return 0;
    char what[160];
    snprintf(what, sizeof what, "%s failed", call);
    log_flag(m, DRUM_LOG_ERROR, what, flag);
    return 1;
}

drum_status drum_solver_create(drum *m)
{
    const int n = 2 * m->c.N - 1;
    if (SUNContext_Create(NULL, &m->sunctx) != 0) {
        drum_logf(m, DRUM_LOG_ERROR, "SUNContext_Create failed");
        return DRUM_ERROR;
    }
    m->y = N_VNew_Serial(n, m->sunctx);
    m->atol = N_VNew_Serial(n, m->sunctx);
    if (!m->y || !m->atol) {
        drum_logf(m, DRUM_LOG_ERROR, "N_VNew_Serial(%d) failed: out of memory", n);
        return DRUM_ERROR;
    }
    drum_kernels_vector(m->y);
    drum_kernels_vector(m->atol);
    N_VConst(0.0, m->y);
    /* Absolute tolerances: the surface to rtol dx, so that its slope, which decides the
     * friction balance tan(theta) - slope against mu1, is good to about rtol; U to a tenth of
     * the free-fall speed sqrt(g R), but never coarser than a tenth of u_reg: a coarser one
     * cannot tell creep (|U| < u_reg) from flow, and the stop test would not be met (seen at
     * rtol 1e-4, u_reg 1e-5: no stop, two million steps). The relative part is taken of h,
     * not of g = h - x theta (error_weights). drum_atol_u states atol_u; the tests derive
     * their bounds from it. */
    const double rtol = m->p[DRUM_P_rtol];
    double *a = N_VGetArrayPointer(m->atol);
    for (int i = 0; i < m->c.N; i++) a[IDX_G(i)] = rtol * m->c.dx;
    const double atol_u = drum_atol_u(m->p);
    for (int j = 1; j < m->c.N; j++) a[IDX_U(j)] = atol_u;

    const int variant = m->study ? (int)m->study->variant : VAR_BAND_MIRROR;
    m->cvode = CVodeCreate(variant == VAR_ADAMS ? CV_ADAMS : CV_BDF, m->sunctx);
    if (!m->cvode) {
        drum_logf(m, DRUM_LOG_ERROR, "CVodeCreate failed: out of memory");
        return DRUM_ERROR;
    }
    if (failed(m, "CVodeSetErrHandlerFn", CVodeSetErrHandlerFn(m->cvode, err_handler, m)) ||
        failed(m, "CVodeInit", CVodeInit(m->cvode, drum_rhs, m->t, m->y)) ||
        failed(m, "CVodeSetUserData", CVodeSetUserData(m->cvode, m)) ||
        failed(m, "CVodeWFtolerances", CVodeWFtolerances(m->cvode, error_weights)))
        return DRUM_ERROR;
    m->A = SUNBandMatrix(n, BAND_HALF, BAND_HALF, m->sunctx);
    m->jac_c = variant == VAR_BAND_EXACT ? N_VClone(m->y) : NULL;
    if (!m->A || (variant == VAR_BAND_EXACT && !m->jac_c)) {
        drum_logf(m, DRUM_LOG_ERROR, "band matrix of size %d: out of memory", n);
        return DRUM_ERROR;
    }
    if (variant == VAR_BAND_MIRROR) {
        m->LS = drum_mirror_ls_create(m);
        if (!m->LS) {
            drum_logf(m, DRUM_LOG_ERROR, "band solver of size %d: out of memory", n);
            return DRUM_ERROR;
        }
        drum_kernels_band(m->A, NULL);
        if (failed(m, "CVodeSetLinearSolver", CVodeSetLinearSolver(m->cvode, m->LS, m->A)) ||
            failed(m, "CVodeSetJacFn", CVodeSetJacFn(m->cvode, drum_jac)))
            return DRUM_ERROR;
    } else if (m->study->attach(m) != 0) {
        drum_logf(m, DRUM_LOG_ERROR, "setting up solver variant %d failed", variant);
        return DRUM_ERROR;
    }
    if (failed(m, "CVodeRootInit", CVodeRootInit(m->cvode, 2, drum_root)) ||
        /* BDF orders 3 to 5 are not A-stable; the avalanche fronts are advection dominated. */
        (variant != VAR_ADAMS && failed(m, "CVodeSetStabLimDet", CVodeSetStabLimDet(m->cvode, SUNTRUE))))
        return DRUM_ERROR;
    /* the stop root rises through zero; the slow-face root (auto only) falls through it */
    int dir[2] = {1, -1};
    if (failed(m, "CVodeSetRootDirection", CVodeSetRootDirection(m->cvode, dir))) return DRUM_ERROR;
    /* The stop root starts negative at a release (U = 0 but faces past Coulomb); a zero
     * there is not an event. */
    if (failed(m, "CVodeSetNoInactiveRootWarn", CVodeSetNoInactiveRootWarn(m->cvode))) return DRUM_ERROR;
    m->need_reinit = 1;
    return DRUM_OK;
}

void drum_solver_free(drum *m)
{
    if (m->cvode) CVodeFree(&m->cvode);
    if (m->LS) SUNLinSolFree(m->LS);
    if (m->Pls) SUNLinSolFree(m->Pls);
    if (m->NLS) SUNNonlinSolFree(m->NLS);
    if (m->Psaved) SUNMatDestroy(m->Psaved);
    if (m->A) SUNMatDestroy(m->A);
    if (m->jac_c) N_VDestroy(m->jac_c);
    if (m->y) N_VDestroy(m->y);
    if (m->atol) N_VDestroy(m->atol);
    if (m->sunctx) SUNContext_Free(&m->sunctx);
    m->cvode = NULL;
    m->LS = NULL;
    m->A = NULL;
    m->y = NULL;
    m->atol = NULL;
    m->sunctx = NULL;
    m->Pls = NULL;
    m->NLS = NULL;
    m->Psaved = NULL;
    m->jac_c = NULL;
}

double drum_atol_u(const double p[DRUM_P_COUNT])
{
    return fmin(p[DRUM_P_rtol] * (0.1 * sqrt(p[DRUM_P_g] * p[DRUM_P_R])), 0.1 * p[DRUM_P_u_reg]);
}

double drum_solver_lead(const drum *m)
{
    sunrealtype tcur = m->t;
    if (m->need_reinit || CVodeGetCurrentTime(m->cvode, &tcur) < 0) return 0.0;
    return tcur > m->t ? tcur - m->t : 0.0;
}

void drum_solver_counters(const drum *m, long *steps, long *rhs, long *jac)
{
    *steps = m->tot_steps;
    *rhs = m->tot_rhs;
    *jac = m->tot_jac;
}

static void account(drum *m)
{
    long s = 0, r = 0, j = 0, lr = 0;
    const int variant = m->study ? (int)m->study->variant : VAR_BAND_MIRROR;
    const int uses_ls = variant != VAR_ADAMS;
    /* GMRES builds its banded Jacobians in the preconditioner set-up: those count */
    if (failed(m, "CVodeGetNumSteps", CVodeGetNumSteps(m->cvode, &s)) ||
        failed(m, "CVodeGetNumRhsEvals", CVodeGetNumRhsEvals(m->cvode, &r)) ||
        (uses_ls && variant != VAR_GMRES && failed(m, "CVodeGetNumJacEvals", CVodeGetNumJacEvals(m->cvode, &j))) ||
        (variant == VAR_GMRES && failed(m, "CVodeGetNumPrecEvals", CVodeGetNumPrecEvals(m->cvode, &j))) ||
        /* GMRES' difference-quotient products are right-hand sides too */
        (uses_ls && failed(m, "CVodeGetNumLinRhsEvals", CVodeGetNumLinRhsEvals(m->cvode, &lr))))
        return; /* the counters stay as they were; the reason is logged */
    r += lr;
    m->tot_steps = drum_count_add(m->tot_steps, s - m->seen_steps);
    m->tot_rhs = drum_count_add(m->tot_rhs, r - m->seen_rhs);
    m->tot_jac = drum_count_add(m->tot_jac, j - m->seen_jac);
    m->seen_steps = s;
    m->seen_rhs = r;
    m->seen_jac = j;
}

/* Restarts CVODE from the pile-frame state at m->t. */
int drum_solver_reinit(drum *m)
{
    drum_pile_to_solver(m);
    int flag = CVodeReInit(m->cvode, m->t, m->y);
    if (failed(m, "CVodeReInit", flag)) return -1;
    /* CVODE's own first-step estimate depends on the next output time, so the step sequence
     * after a release would depend on the master's communication grid; a fixed first step
     * (grown by CVODE within a few steps) keeps the results independent of it. */
    if (failed(m, "CVodeSetInitStep", CVodeSetInitStep(m->cvode, FIRST_STEP))) return -1;
    m->seen_steps = m->seen_rhs = m->seen_jac = 0;
    m->need_reinit = 0;
    return 0;
}

/* Integrates the flowing regime towards t_end with at most *budget steps (taken off it).
 * Returns DRUM_OK with *t_reached = t_end, or with *t_reached < t_end and *ev saying what
 * ended the call there (the pile came to rest, or a face slowed below u_lo), or a failure
 * with *t_reached the last time CVODE reached. */
drum_status drum_solver_advance(drum *m, double t_end, long *budget, double *t_reached, drum_cv_event *ev)
{
    *ev = CV_EV_NONE;
    *t_reached = m->t;
    if (*budget <= 0) {
        drum_logf(m, DRUM_LOG_WARNING,
                  "max_steps = %.0f integrator steps taken by t = %.17g s, short of "
                  "t = %.17g s: the step is discarded there",
                  m->p[DRUM_P_max_steps], m->t, t_end);
        return DRUM_DISCARD;
    }
    if (m->need_reinit && drum_solver_reinit(m) != 0) return DRUM_ERROR;
    if (failed(m, "CVodeSetMaxNumSteps", CVodeSetMaxNumSteps(m->cvode, *budget))) return DRUM_ERROR;
    const long steps_before = m->tot_steps;
    sunrealtype tret = m->t;
    int flag = CVode(m->cvode, t_end, m->y, &tret, CV_NORMAL);
    account(m);
    *budget -= m->tot_steps - steps_before;
    *t_reached = tret;
    /* A failure before the first step leaves the pile holding the state at m->t, and that is
     * kept: CVODE's y is then its history with the failed prediction taken back, y + h f - h f,
     * which loses y where h f is large: a flowing state with U_4 = 1e150 m/s would come back
     * from its discard with theta moved from 0.6117 to 0.6044 rad and mass in the pile. */
    if (flag >= 0 || tret > m->t) drum_solver_to_pile(m);
    if (flag == CV_SUCCESS) {
        *t_reached = t_end;
        return DRUM_OK;
    }
    if (flag == CV_ROOT_RETURN) {
        int found[2] = {0, 0};
        if (failed(m, "CVodeGetRootInfo", CVodeGetRootInfo(m->cvode, found))) return DRUM_ERROR;
        *ev = found[0] ? CV_EV_STOPPED : CV_EV_SLOW;
        /* the next CVODE run starts afresh from the pile state */
        m->need_reinit = 1;
        return DRUM_OK;
    }
    /* CVODE leaves y at tret, its last successful internal time: restart from there. */
    m->need_reinit = 1;
    const drum_status st = discard_worthy(flag) ? DRUM_DISCARD : DRUM_ERROR;
    /* A discard is recoverable (a shorter step, other tolerances): a warning, not an error. */
    char what[160];
    snprintf(what, sizeof what, "CVode failed at t = %.17g (asked for t = %.17g)", tret, t_end);
    log_flag(m, st == DRUM_DISCARD ? DRUM_LOG_WARNING : DRUM_LOG_ERROR, what, flag);
    return st;
}
