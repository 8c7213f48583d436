/* SPDX-License-Identifier: BSD-2-Clause */
/* The default linear solver (src/drum_mirror_ls.c) on its own, on matrices shaped like
 * CVODE's Newton matrices M = I - gamma J (half-bandwidth 2, interleaved g and U):
 *  - it solves: the residual of M x = b is at round-off,
 *    |M x - b| <= B = 1e3 eps max_i (|M| |x|)_i (the factor covers the growth of partial
 *    pivoting on these small bands). The maximum is over the rows of both kinds, g and U, in
 *    the units the solver is handed (SI, as CVODE's), and it has to be: partial pivoting
 *    compares entries of g rows with entries of U rows in those units, and the elimination
 *    subtracts multiples (at most 1 in them) of U rows from g rows and of g rows from U rows,
 *    so the round-off a g row's residual carries is bounded by the U rows' scale as much as
 *    by its own (|dM| <= gamma_k |L| |U| in the backward-error analysis). A bound per kind of
 *    row would have to carry that cross term and comes back to the same maximum. Measured:
 *    the g rows' residuals reach 16 eps of their own rows' scale at gamma = 0.025 (SUNDIALS'
 *    band LU 11 eps), the U rows' at most 1.5 eps. Nor is the check blind to an error in one
 *    kind of unknown: the U rows couple to g through gamma G / dx, the g rows to U through
 *    gamma dQ/dU / dx, and a relative error of 1e-12 in the g unknowns alone (or in the U
 *    unknowns alone) fails it in 19 of the 20 cases;
 *  - it is mirror-exact: with P the signed reversal (drum_mirror_ls.c), the solution of
 *    (P M P) x' = P b is P x bit for bit, the property fact 5 rests on. No tolerance is
 *    involved: one ulp more in the U unknowns of one half alone fails it in all 20 cases;
 *  - its answers agree with a plain band LU (SUNDIALS' own) to what the two residuals allow,
 *    unknown by unknown: x - x_p = M^-1 (r_p - r) with r = b - M x, r_p = b - M x_p, so with
 *    both residuals within B, |x_i - x_p,i| <= 2 B sum_j |(M^-1)_ij|. Each unknown gets the
 *    bound its own row of M^-1 gives it, in its own unit (m for g, m/s for U); the row sums
 *    are computed column by column with the plain LU (n solves; their own rounding, relative
 *    ~eps cond(M) <= 1e-9 here, is inside the factor 1e3 of B). This check is no sharper than
 *    the residual's (measured at 1e-3 of its bound or less: B's factor, and row sums that add
 *    where M^-1 (r_p - r) cancels); it says the two solvers agree as far as their residuals
 *    let them. It replaces a bound of 1e3 eps max|x| (1 + max_i (|M| |x|)_i), one number for
 *    both kinds of unknown, which added 1 to a quantity in units of b and so changed its
 *    verdict with the size of b;
 *  - x and b may be the same vector (CVODE passes them so): the answer is the same bit for bit;
 *  - a zero column, in either half, is reported by the set-up flag 1 + its index, not a crash.
 * For N = 4 (the smallest grid: one unknown per side), 6, 8, 200 and 1602, with matrices
 * from diagonally dominant (small gamma) to far from it (gamma G / dx ~ 100). */
#include "drum_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sunlinsol/sunlinsol_band.h>

#include "testkit.h"

static unsigned long long rng = 88172645463325252ULL;
static double urand(void) /* in [-1, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double sgn(sunindextype k) { return k % 2 == 0 ? 1.0 : -1.0; }

/* Entries shaped like drum_jac: U rows carry the slope coupling +-G/dx to the two cells and
 * a large friction diagonal, g rows the flux coupling dQ/dU/dx to the two faces. */
static void fill(SUNMatrix M, double gamma)
{
    const sunindextype n = SM_COLUMNS_B(M);
    SUNMatZero(M);
    for (sunindextype r = 0; r < n; r++) {
        SM_ELEMENT_B(M, r, r) = 1.0;
        if (r % 2 == 1) { /* a face */
            /* a creeping face (friction stiffness G mu1 sigma' / u_reg) or a flowing one
             * (sigma' = 0: only advection), which is where partial pivoting has to act */
            if (urand() > 0.0)
                SM_ELEMENT_B(M, r, r) += gamma * 1e4 * (0.5 + 0.5 * urand());
            else
                SM_ELEMENT_B(M, r, r) += gamma * 20.0 * fabs(urand());
            SM_ELEMENT_B(M, r, r - 1) = gamma * 4e3 * (1.0 + 0.1 * urand());
            SM_ELEMENT_B(M, r, r + 1) = -gamma * 4e3 * (1.0 + 0.1 * urand());
            if (r >= 3) SM_ELEMENT_B(M, r, r - 2) = gamma * 50.0 * urand();
            if (r + 2 < n) SM_ELEMENT_B(M, r, r + 2) = gamma * 50.0 * urand();
        } else { /* a cell */
            if (r >= 1) SM_ELEMENT_B(M, r, r - 1) = gamma * 10.0 * urand();
            if (r + 1 < n) SM_ELEMENT_B(M, r, r + 1) = gamma * 10.0 * urand();
        }
    }
}

static void mirror_matrix(SUNMatrix M, SUNMatrix Mm)
{
    const sunindextype n = SM_COLUMNS_B(M);
    SUNMatZero(Mm);
    for (sunindextype j = 0; j < n; j++)
        for (sunindextype i = j - 2; i <= j + 2; i++)
            if (i >= 0 && i < n) SM_ELEMENT_B(Mm, n - 1 - i, n - 1 - j) = sgn(i) * sgn(j) * SM_ELEMENT_B(M, i, j);
}

/* sum_j |(M^-1)_ij| for every row i, from the columns of M^-1 (Lp holds M's band LU). */
static void inverse_row_sums(SUNLinearSolver Lp, SUNMatrix Mp, N_Vector e, double *rowsum)
{
    const sunindextype n = N_VGetLength(e);
    double *ed = N_VGetArrayPointer(e);
    for (sunindextype i = 0; i < n; i++) rowsum[i] = 0.0;
    for (sunindextype j = 0; j < n; j++) {
        for (sunindextype i = 0; i < n; i++) ed[i] = 0.0;
        ed[j] = 1.0;
        SUNLinSolSolve(Lp, Mp, e, e, 0.0);
        for (sunindextype i = 0; i < n; i++) rowsum[i] += fabs(ed[i]);
    }
}

static int case_run(drum *m, double gamma)
{
    const int N = m->c.N;
    const sunindextype n = 2 * N - 1;
    SUNContext ctx = m->sunctx;
    SUNMatrix M = SUNBandMatrix(n, 2, 2, ctx), Mm = SUNBandMatrix(n, 2, 2, ctx);
    SUNMatrix Mp = SUNBandMatrix(n, 2, 2, ctx);
    N_Vector b = N_VNew_Serial(n, ctx), bm = N_VNew_Serial(n, ctx), x = N_VNew_Serial(n, ctx);
    N_Vector xm = N_VNew_Serial(n, ctx), xp = N_VNew_Serial(n, ctx), e = N_VNew_Serial(n, ctx);
    double *rowsum = malloc(sizeof(double) * (size_t)n);
    SUNLinearSolver L = drum_mirror_ls_create(m), Lm = drum_mirror_ls_create(m);
    SUNLinearSolver Lp = SUNLinSol_Band(xp, Mp, ctx);
    if (!M || !Mm || !Mp || !b || !bm || !x || !xm || !xp || !e || !rowsum || !L || !Lm || !Lp) {
        FAIL("out of memory at N = %d", N);
        return 1;
    }
    fill(M, gamma);
    mirror_matrix(M, Mm);
    SUNMatCopy(M, Mp);
    double *bd = N_VGetArrayPointer(b), *bmd = N_VGetArrayPointer(bm);
    for (sunindextype k = 0; k < n; k++) bd[k] = urand();
    for (sunindextype k = 0; k < n; k++) bmd[n - 1 - k] = sgn(k) * bd[k];
    if (SUNLinSolSetup(L, M) != 0 || SUNLinSolSetup(Lm, Mm) != 0 || SUNLinSolSetup(Lp, Mp) != 0) {
        FAIL("set-up failed at N = %d, gamma = %g", N, gamma);
        return 1;
    }
    SUNLinSolSolve(L, M, x, b, 0.0);
    SUNLinSolSolve(Lm, Mm, xm, bm, 0.0);
    N_VScale(1.0, b, xp);
    SUNLinSolSolve(Lp, Mp, xp, xp, 0.0);
    N_Vector xa = N_VClone(b);
    N_VScale(1.0, b, xa);
    SUNLinSolSolve(L, M, xa, xa, 0.0);
    const double *xad = N_VGetArrayPointer(xa);
    long alias_bad = 0;
    for (sunindextype i = 0; i < n; i++)
        if (xad[i] != N_VGetArrayPointer(x)[i]) alias_bad++;
    if (alias_bad) FAIL("%ld entries differ when x and b are one vector at N = %d, gamma = %g", alias_bad, N, gamma);
    N_VDestroy(xa);
    const double *xd = N_VGetArrayPointer(x), *xmd = N_VGetArrayPointer(xm), *xpd = N_VGetArrayPointer(xp);
    double res = 0.0, res_p = 0.0, scale = 0.0;
    long mirror_bad = 0;
    for (sunindextype i = 0; i < n; i++) {
        double r = -bd[i], rp = -bd[i], s = 0.0;
        for (sunindextype j = i - 2; j <= i + 2; j++)
            if (j >= 0 && j < n) {
                r += SM_ELEMENT_B(M, i, j) * xd[j];
                rp += SM_ELEMENT_B(M, i, j) * xpd[j];
                s += fabs(SM_ELEMENT_B(M, i, j) * xd[j]);
            }
        if (fabs(r) > res) res = fabs(r);
        if (fabs(rp) > res_p) res_p = fabs(rp);
        if (s > scale) scale = s;
        if (xmd[n - 1 - i] != sgn(i) * xd[i]) mirror_bad++;
    }
    const double tol = 1e3 * 2.2e-16 * scale;
    /* per kind of unknown (0: g, 1: U): largest difference, largest |x|, worst difference / bound */
    double dp[2] = {0.0, 0.0}, xk[2] = {0.0, 0.0}, worst[2] = {0.0, 0.0};
    long plain_bad = 0;
    inverse_row_sums(Lp, Mp, e, rowsum);
    for (sunindextype i = 0; i < n; i++) {
        const double d = fabs(xd[i] - xpd[i]), bound = 2.0 * tol * rowsum[i];
        dp[i % 2] = fmax(dp[i % 2], d);
        xk[i % 2] = fmax(xk[i % 2], fabs(xd[i]));
        worst[i % 2] = fmax(worst[i % 2], d / bound);
        if (!(d <= bound)) plain_bad++;
    }
    printf("N = %4d, gamma = %-6g: residual %.2e (plain LU %.2e, bound %.2e); against plain band LU: g %.2e of max "
           "|x_g| %.2e (%.1e of its bound), U %.2e of max |x_U| %.2e (%.1e of its bound); mirror mismatches %ld\n",
           N, gamma, res, res_p, tol, dp[0], xk[0], worst[0], dp[1], xk[1], worst[1], mirror_bad);
    if (!(res <= tol)) FAIL("residual %.3g above %.3g at N = %d, gamma = %g", res, tol, N, gamma);
    if (!(res_p <= tol))
        FAIL("the plain band LU's residual %.3g is above %.3g at N = %d, gamma = %g", res_p, tol, N, gamma);
    if (plain_bad)
        FAIL("%ld unknowns differ from the plain band LU beyond 2 B sum_j |(M^-1)_ij| at N = %d, gamma = %g "
             "(worst g %.3g, U %.3g of the bound)",
             plain_bad, N, gamma, worst[0], worst[1]);
    if (mirror_bad) FAIL("%ld entries not mirrored bit for bit at N = %d, gamma = %g", mirror_bad, N, gamma);

    /* singular: a zero column, first in T, then in B (there the elimination meets it
     * exactly; a zero pivot that rounding would have to produce is not promised by any LU) */
    const sunindextype zs[2] = {0, n - 1};
    for (int q = 0; q < 2; q++) {
        fill(M, gamma);
        for (sunindextype i = zs[q] - 2; i <= zs[q] + 2; i++)
            if (i >= 0 && i < n) SM_ELEMENT_B(M, i, zs[q]) = 0.0;
        const int flag = SUNLinSolSetup(L, M);
        /* SUNDIALS' convention: the recoverable SUNLS_LUFACT_FAIL, with 1 + the index of the
         * singular column, in y's numbering, as the last flag */
        const long last = (long)SUNLinSolLastFlag(L);
        if (flag != SUNLS_LUFACT_FAIL || last != zs[q] + 1)
            FAIL("a matrix with column %ld zero gave flag %d (last flag %ld), not SUNLS_LUFACT_FAIL (%ld), at "
                 "N = %d",
                 (long)zs[q], flag, last, (long)zs[q] + 1, N);
    }

    SUNLinSolFree(L);
    SUNLinSolFree(Lm);
    SUNLinSolFree(Lp);
    SUNMatDestroy(M);
    SUNMatDestroy(Mm);
    SUNMatDestroy(Mp);
    N_VDestroy(b);
    N_VDestroy(bm);
    N_VDestroy(x);
    N_VDestroy(xm);
    N_VDestroy(xp);
    N_VDestroy(e);
    free(rowsum);
    return 0;
}

int main(void)
{
    const int grids[] = {4, 6, 8, 200, 1602};
    for (size_t g = 0; g < sizeof grids / sizeof grids[0]; g++) {
        double p[DRUM_P_COUNT];
        drum_params_default(p);
        p[DRUM_P_N] = grids[g];
        drum *m = drum_create(p, 0.0, NULL, NULL);
        if (!m) {
            FAIL("drum_create at N = %d", grids[g]);
            continue;
        }
        const double gammas[] = {1e-6, 1e-4, 1e-3, 2.5e-2};
        for (size_t k = 0; k < sizeof gammas / sizeof gammas[0]; k++) case_run(m, gammas[k]);
        drum_free(m);
    }
    return test_done("test_mirror_ls");
}
