/* SPDX-License-Identifier: BSD-2-Clause */
/* The CVODE variants other than the product's, for the work-precision study
 * (docs/accuracy.md): a library of their own (drum_study), which tools/bench links and the
 * FMU does not. The product's set-up, VAR_BAND_MIRROR, lives in src/drum_solver.c.
 *
 * theta = r^T y with r_k = -dx x_k / M2 on the g entries (drum_internal.h), so the full
 * Jacobian is J = J_band + c r^T, c = df/dtheta. The default leaves c r^T out of the Newton
 * matrix; BDF_BAND_EXACT adds it with the Sherman-Morrison formula
 *   (B - gamma c r^T)^{-1} b = B^{-1} b + z (r^T B^{-1} b) / (1 - r^T z),  z = B^{-1} gamma c,
 * B = I - gamma J_band; BDF_GMRES lets GMRES see the whole Jacobian through difference
 * quotients, preconditioned by B. */
#include "drum_study.h"

#include "../drum_internal.h"
#include "../drum_root5.h"

#include <math.h>
#include <stdlib.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

/* c = df/dtheta at y, into m->jac_c (called with every Jacobian evaluation). */
static void dtheta_column(drum *m, const double *Y)
{
    const drum_const *c = &m->c;
    const int N = c->N;
    const double theta = drum_theta_of(m, Y);
    const drum_frame f = drum_frame_of(c, theta);
    const double ct = f.ct, st = f.st, tt = f.tt;
    const double dcoef = f.dcoef;
    const double eps2 = c->eps * c->eps, inv_dx = 1.0 / c->dx, inv_eps = 1.0 / c->eps;
    const double G = (5.0 / 7.0) * c->g * ct, dG = -(5.0 / 7.0) * c->g * st;
    const double drive = tt - theta, ddrive = tt * tt;
    double *col = N_VGetArrayPointer(m->jac_c);
    double dQ_prev = 0.0; /* dQ/dtheta on face 0, a wall */
    for (int j = 1; j <= N; j++) {
        double dQ = 0.0;
        if (j < N) {
            const double U = Y[IDX_U(j)];
            const double D = dcoef * drum_root5(U * U + eps2);
            const double dD = 0.2 * tt * D; /* D grows like (cos theta)^(-1/5) */
            double ds;
            const double s = sigma_reg(U * inv_eps, &ds);
            const double slope = (Y[IDX_G(j)] - Y[IDX_G(j - 1)]) * inv_dx;
            dQ = U * dD;
            col[IDX_U(j)] = dG * (drive - slope - s * (c->mu1 + c->delta * D)) + G * (ddrive - s * c->delta * dD);
        }
        col[IDX_G(j - 1)] = -(dQ - dQ_prev) * inv_dx;
        dQ_prev = dQ;
    }
}

/* ---- BDF_BAND_EXACT: a direct linear solver wrapping the band LU ---- */
typedef struct {
    drum_ls_head head;
    drum *m;
    SUNLinearSolver band;
    N_Vector z;
    double denom;
} smw_content;

static int smw_setup(SUNLinearSolver S, SUNMatrix A)
{
    smw_content *k = S->content;
    int flag = SUNLinSolSetup(k->band, A);
    k->head.last_flag = flag;
    if (flag != 0) return flag;
    double gamma = 0.0;
    if (CVodeGetCurrentGamma(k->m->cvode, &gamma) < 0) return SUNLS_PSET_FAIL_UNREC;
    /* z = B^{-1} (gamma c): c belongs to the Jacobian that A was built from */
    N_VScale(gamma, k->m->jac_c, k->z);
    flag = SUNLinSolSolve(k->band, A, k->z, k->z, 0.0);
    if (flag != 0) return flag;
    k->denom = 1.0 - drum_theta_of(k->m, N_VGetArrayPointer(k->z)); /* r^T z */
    return k->denom != 0.0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

static int smw_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    smw_content *k = S->content;
    int flag = SUNLinSolSolve(k->band, A, x, b, tol);
    if (flag != 0) return flag;
    const double w = drum_theta_of(k->m, N_VGetArrayPointer(x)) / k->denom; /* r^T x */
    N_VLinearSum(1.0, x, w, k->z, x);
    return SUNLS_SUCCESS;
}

static void smw_free(drum_ls_head *h)
{
    smw_content *k = (smw_content *)h;
    if (k->band) SUNLinSolFree(k->band);
    if (k->z) N_VDestroy(k->z);
    free(k);
}

static SUNLinearSolver smw_create(drum *m)
{
    smw_content *k = calloc(1, sizeof *k);
    if (!k) return NULL;
    k->head.free_content = smw_free;
    k->m = m;
    k->band = SUNLinSol_Band(m->y, m->A, m->sunctx);
    k->z = N_VClone(m->y);
    if (!k->band || !k->z || SUNLinSolInitialize(k->band) != 0) {
        smw_free(&k->head);
        return NULL;
    }
    drum_kernels_band(m->A, k->band);
    return drum_direct_ls(m->sunctx, &k->head, smw_setup, smw_solve);
}

/* ---- BDF_GMRES: the band matrix as preconditioner ---- */
static int prec_setup(sunrealtype t, N_Vector y, N_Vector fy, sunbooleantype jok, sunbooleantype *jcur,
                      sunrealtype gamma, void *user)
{
    drum *m = user;
    if (!jok) {
        int flag = drum_jac(t, y, fy, m->Psaved, m, NULL, NULL, NULL);
        if (flag != 0) return flag;
        *jcur = SUNTRUE;
    } else {
        *jcur = SUNFALSE;
    }
    if (SUNMatCopy(m->Psaved, m->A) != 0 || SUNMatScaleAddI(-gamma, m->A) != 0) return -1;
    return SUNLinSolSetup(m->Pls, m->A) == 0 ? 0 : 1; /* singular: recoverable */
}

static int prec_solve(sunrealtype t, N_Vector y, N_Vector fy, N_Vector r, N_Vector z, sunrealtype gamma,
                      sunrealtype delta, int lr, void *user)
{
    (void)t;
    (void)y;
    (void)fy;
    (void)gamma;
    (void)delta;
    (void)lr;
    drum *m = user;
    return SUNLinSolSolve(m->Pls, m->A, z, r, 0.0) == 0 ? 0 : 1;
}

static int attach_exact(drum *m)
{
    m->LS = smw_create(m);
    if (!m->LS) return -1;
    if (CVodeSetLinearSolver(m->cvode, m->LS, m->A) < 0) return -1;
    return CVodeSetJacFn(m->cvode, drum_jac) < 0 ? -1 : 0;
}

static int attach_gmres(drum *m)
{
    m->Psaved = SUNMatClone(m->A);
    m->Pls = SUNLinSol_Band(m->y, m->A, m->sunctx);
    m->LS = SUNLinSol_SPGMR(m->y, SUN_PREC_LEFT, 0, m->sunctx);
    if (!m->Psaved || !m->Pls || !m->LS) return -1;
    drum_kernels_band(m->A, m->Pls);
    if (CVodeSetLinearSolver(m->cvode, m->LS, NULL) < 0) return -1;
    return CVodeSetPreconditioner(m->cvode, prec_setup, prec_solve) < 0 ? -1 : 0;
}

static int attach_plain(drum *m)
{
    m->LS = SUNLinSol_Band(m->y, m->A, m->sunctx);
    if (!m->LS) return -1;
    drum_kernels_band(m->A, m->LS);
    if (CVodeSetLinearSolver(m->cvode, m->LS, m->A) < 0) return -1;
    return CVodeSetJacFn(m->cvode, drum_jac) < 0 ? -1 : 0;
}

static int attach_adams(drum *m)
{
    m->NLS = SUNNonlinSol_FixedPoint(m->y, 0, m->sunctx);
    if (!m->NLS) return -1;
    return CVodeSetNonlinearSolver(m->cvode, m->NLS) < 0 ? -1 : 0;
}

static const drum_cv_study studies[VAR_COUNT] = {
    [VAR_BAND_EXACT] = {VAR_BAND_EXACT, attach_exact, dtheta_column},
    [VAR_GMRES] = {VAR_GMRES, attach_gmres, NULL},
    [VAR_ADAMS] = {VAR_ADAMS, attach_adams, NULL},
    [VAR_BAND_PLAIN] = {VAR_BAND_PLAIN, attach_plain, NULL},
};

drum *drum_study_create(const double p[DRUM_P_COUNT], int variant, double t0, drum_logger log, void *log_ctx)
{
    if (variant < 0 || variant >= VAR_COUNT) {
        if (log) log(log_ctx, DRUM_LOG_ERROR, "unknown CVODE study variant (valid: 0 to 4)");
        return NULL;
    }
    return drum_create_with(p, t0, log, log_ctx, variant == VAR_BAND_MIRROR ? NULL : &studies[variant]);
}
