/* SPDX-License-Identifier: BSD-2-Clause */
/* The default linear solver: a band LU run from both ends towards the centre, so that
 * Omega -> -Omega mirrors the discrete solution to round-off (docs/model.md section 5, fact 5).
 *
 * The mirror x -> -x maps unknown k of y (drum_internal.h) to unknown n-1-k with sign
 * sigma_k = +1 for g (even k) and -1 for U (odd k); n-1 is even, so both ends of a pair
 * have the same sign, and the centre face U_{N/2} (k = c = N-1) maps to minus itself.
 * A plain LU of the mirrored matrix eliminates in the opposite order and rounds
 * differently; in the stop phase of an avalanche those last-bit differences grew to
 * 1e-8 rad in theta and changed the step sequence.
 *
 * Here the unknowns are split into a top T = [0, nT), five central ones I = [c-2, c+2] and
 * a bottom B, the mirror image of T (nT = c - 2). With half-bandwidth 2, T and B meet only
 * through I. T's block A is factored top-down; B's block is read through the mirror
 * (Bh = P L P, P the signed reversal) and factored top-down too, by the same code. The
 * mirrored matrix swaps the two factorisations exactly (sign flips commute with IEEE
 * arithmetic and with partial pivoting). What is left is the 5 x 5 Schur complement
 *   S = M_II - F A^-1 E - P (Fh Bh^-1 Eh) P,
 * each entry formed as M_II - (top + bottom) so that the mirror only reorders a
 * commutative addition, and solved in the mirror-adapted basis e = (y + s y') / 2,
 * o = (y - s y') / 2 of its pairs, in which the mirror only flips the o's.
 *
 * The elimination pivots within T, within B and within I, never across them, so it needs the
 * blocks A and Bh themselves to be regular, not only M. For CVODE's matrices M = I - gamma J
 * they are: the g rows have a diagonal of exactly 1 and the U rows 1 plus gamma times the
 * friction and advection stiffness, so only cancellation could make a block singular; a
 * check of the solves on CVODE's own matrices measured them to 4e-15 relative (43 000 solves
 * at N = 4 to 200, rtol 1e-3 to 1e-8). Should a block ever be singular, the set-up returns
 * SUNLS_LUFACT_FAIL and CVODE retries with a smaller step (a recoverable failure).
 *
 * Against one band LU of the whole matrix in that basis (half-bandwidth 5 and fill to 10)
 * this needs the flops of a natural-order band LU (half-bandwidth 2,
 * fill to 4) plus two solves per side at each set-up and two short updates per solve. */
#include "drum_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NI 5 /* central unknowns c-2 .. c+2 */
#define NE 2 /* of which T couples to the first two (and B to the last two) */

typedef struct {
    SUNMatrix X; /* the side's block, factored in place */
    sunindextype *piv;
    double *W;        /* X^-1 E, nT x NE, column after column */
    double *y;        /* work: the side's part of a solve */
    double F[NI][NE]; /* M_IT restricted to T's last two unknowns */
} side;

typedef struct {
    drum_ls_head head;
    sunindextype n, nT;
    side s[2];        /* 0: top, 1: bottom read through the mirror */
    double S[NI][NI]; /* folded Schur complement, LU-factored in place */
    int piv[NI];
    double sg[NI]; /* mirror sign of each central unknown */
} mirror_ls;

static inline double sig(sunindextype k) { return (k % 2 == 0) ? 1.0 : -1.0; }

static inline double band_get(const SUNMatrixContent_Band a, sunindextype r, sunindextype c)
{
    if (r - c > a->ml || c - r > a->mu || r < 0 || c < 0 || r >= a->N || c >= a->N) return 0.0;
    return a->cols[c][r - c + a->s_mu];
}

/* Element (r, c) of the matrix as seen from side 0 (as it is) or side 1 (through the
 * mirror: sigma_r sigma_c M[n-1-r][n-1-c]). */
static inline double seen(const SUNMatrixContent_Band a, int side_no, sunindextype r, sunindextype c)
{
    if (side_no == 0) return band_get(a, r, c);
    const sunindextype n = a->N;
    return sig(r) * sig(c) * band_get(a, n - 1 - r, n - 1 - c);
}

/* Factors one side and forms its contribution Z = F X^-1 E to the Schur complement. */
static sunindextype side_setup(mirror_ls *k, const SUNMatrixContent_Band a, int no, double Z[NI][NI])
{
    side *s = &k->s[no];
    const sunindextype nT = k->nT;
    SUNMatrixContent_Band x = SM_CONTENT_B(s->X);
    memset(x->data, 0, sizeof(double) * (size_t)x->ldata);
    /* column by column, straight from the band storage: side 1's column j is M's column
     * n-1-j read backwards, entries an odd distance off the diagonal negated
     * (sigma_i sigma_j = (-1)^(i-j)) */
    const sunindextype n = a->N;
    for (sunindextype j = 0; j < nT; j++) {
        const sunindextype lo = j - 2 < 0 ? 0 : j - 2, hi = j + 2 >= nT ? nT - 1 : j + 2;
        double *dst = x->cols[j] + x->s_mu - j;
        if (no == 0) {
            const double *src = a->cols[j] + a->s_mu - j;
            for (sunindextype i = lo; i <= hi; i++) dst[i] = src[i];
        } else {
            const double *src = a->cols[n - 1 - j] + a->s_mu - (n - 1 - j);
            for (sunindextype i = lo; i <= hi; i++) dst[i] = ((i - j) % 2 == 0) ? src[n - 1 - i] : -src[n - 1 - i];
        }
    }
    const sunindextype flag = drum_band_lu(x, s->piv);
    if (flag != 0) return flag;
    for (int q = 0; q < NE; q++) {
        double *w = s->W + (size_t)q * (size_t)nT;
        memset(w, 0, sizeof(double) * (size_t)nT);
        for (sunindextype i = nT - 2 < 0 ? 0 : nT - 2; i < nT; i++) w[i] = seen(a, no, i, nT + q);
    }
    if (drum_band_solve2(x, s->piv, s->W, x, s->piv, s->W + nT) != 0) return -1;
    for (int r = 0; r < NI; r++)
        for (int q = 0; q < NE; q++) {
            const sunindextype col = nT - NE + q;
            s->F[r][q] = col >= 0 ? seen(a, no, nT + r, col) : 0.0;
        }
    for (int r = 0; r < NI; r++)
        for (int q = 0; q < NI; q++) {
            double z = 0.0;
            if (q < NE)
                for (int m = 0; m < NE; m++) {
                    const sunindextype row = nT - NE + m;
                    if (row >= 0) z += s->F[r][m] * s->W[(size_t)q * (size_t)nT + (size_t)row];
                }
            Z[r][q] = z;
        }
    return 0;
}

/* The basis change of the central block: pairs (p, 4-p) for p = 0, 1 become (e_p, o_p) at
 * folded positions (2p, 2p+1); the centre (a U, its own mirror with sign -1) is o_2 at 4. */
static void fold(const double X[NI][NI], const double sg[NI], double Fo[NI][NI])
{
    const int c = NI / 2;
    for (int p = 0; p <= c; p++) {
        const int pm = NI - 1 - p;
        const double sp = sg[p];
        for (int l = 0; l <= c; l++) {
            const int lm = NI - 1 - l;
            const double sl = sg[l], s = sp * sl;
            if (p < c && l < c) {
                const double A1 = X[p][l], A2 = X[pm][lm], B1 = X[p][lm], B2 = X[pm][l];
                const double even = A1 + s * A2, odd = A1 - s * A2;
                const double cross_e = sl * B1 + sp * B2, cross_o = sp * B2 - sl * B1;
                Fo[2 * p][2 * l] = 0.5 * (even + cross_e);
                Fo[2 * p][2 * l + 1] = 0.5 * (odd + cross_o);
                Fo[2 * p + 1][2 * l] = 0.5 * (odd - cross_o);
                Fo[2 * p + 1][2 * l + 1] = 0.5 * (even - cross_e);
            } else if (p == c && l < c) {
                const double A1 = X[c][l], B1 = X[c][lm];
                Fo[2 * c][2 * l] = A1 + sl * B1;
                Fo[2 * c][2 * l + 1] = A1 - sl * B1;
            } else if (p < c && l == c) {
                const double A1 = X[p][c], B2 = X[pm][c];
                Fo[2 * p][2 * c] = 0.5 * (A1 + sp * B2);
                Fo[2 * p + 1][2 * c] = 0.5 * (A1 - sp * B2);
            } else {
                Fo[2 * c][2 * c] = X[c][c];
            }
        }
    }
}

static int ml_setup(SUNLinearSolver S, SUNMatrix A)
{
    mirror_ls *k = S->content;
    const SUNMatrixContent_Band a = SM_CONTENT_B(A);
    const sunindextype nT = k->nT;
    double Z0[NI][NI], Z1[NI][NI], X[NI][NI];
    if (!drum_band_shape_ok(a) || a->N != k->n) {
        k->head.last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    sunindextype flag = side_setup(k, a, 0, Z0);
    if (flag == 0) {
        flag = side_setup(k, a, 1, Z1);
        /* side 1's column j is y's column n-1-j: report it in y's numbering (1 + index) */
        if (flag > 0) flag = k->n + 1 - flag;
    }
    if (flag != 0) { /* the blocks are built here in the one shape the kernels take: flag > 0 */
        k->head.last_flag = flag > 0 ? flag : SUNLS_ILL_INPUT;
        return flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_ILL_INPUT;
    }
    for (int r = 0; r < NI; r++)
        for (int q = 0; q < NI; q++)
            X[r][q] = band_get(a, nT + r, nT + q) - (Z0[r][q] + k->sg[r] * k->sg[q] * Z1[NI - 1 - r][NI - 1 - q]);
    fold(X, k->sg, k->S);
    /* dense LU with partial pivoting; the diagonal kept as its reciprocal */
    for (int j = 0; j < NI; j++) {
        int l = j;
        for (int i = j + 1; i < NI; i++)
            if (fabs(k->S[i][j]) > fabs(k->S[l][j])) l = i;
        k->piv[j] = l;
        if (k->S[l][j] == 0.0) {
            k->head.last_flag = nT + j + 1; /* a column of the central block (folded basis) */
            return SUNLS_LUFACT_FAIL;
        }
        /* only the columns still to be eliminated: the multipliers stay where the forward
         * solve, which swaps as it goes, expects them */
        if (l != j)
            for (int q = j; q < NI; q++) {
                const double t = k->S[j][q];
                k->S[j][q] = k->S[l][q];
                k->S[l][q] = t;
            }
        const double inv = 1.0 / k->S[j][j];
        k->S[j][j] = inv;
        for (int i = j + 1; i < NI; i++) {
            const double f = k->S[i][j] * inv;
            k->S[i][j] = f;
            for (int q = j + 1; q < NI; q++) k->S[i][q] -= f * k->S[j][q];
        }
    }
    k->head.last_flag = 0;
    return SUNLS_SUCCESS;
}

/* r_I minus the side's coupling F y. */
static double coupling(const side *s, sunindextype nT, int r)
{
    double f = 0.0;
    for (int m = 0; m < NE; m++) {
        const sunindextype row = nT - NE + m;
        if (row >= 0) f += s->F[r][m] * s->y[row];
    }
    return f;
}

static int ml_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    (void)A;
    (void)tol;
    mirror_ls *k = S->content;
    const sunindextype n = k->n, nT = k->nT;
    const double *bd = NV_DATA_S(b);
    double *xd = NV_DATA_S(x);
    side *top = &k->s[0], *bot = &k->s[1];
    /* sigma_i alternates +, -, + ... from i = 0 */
    for (sunindextype i = 0; i < nT; i++) top->y[i] = bd[i];
    for (sunindextype i = 0; i < nT; i += 2) bot->y[i] = bd[n - 1 - i];
    for (sunindextype i = 1; i < nT; i += 2) bot->y[i] = -bd[n - 1 - i];
    double r[NI], w[NI], xi[NI], xh[NI];
    for (int q = 0; q < NI; q++) r[q] = bd[nT + q];
    if (drum_band_solve2(SM_CONTENT_B(top->X), top->piv, top->y, SM_CONTENT_B(bot->X), bot->piv, bot->y) != 0) {
        k->head.last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    for (int q = 0; q < NI; q++) r[q] -= coupling(top, nT, q) + k->sg[q] * coupling(bot, nT, NI - 1 - q);
    /* fold, solve, unfold the central block */
    for (int p = 0; p < NI / 2; p++) {
        const double u = r[p], v = k->sg[p] * r[NI - 1 - p];
        w[2 * p] = 0.5 * (u + v);
        w[2 * p + 1] = 0.5 * (u - v);
    }
    w[NI - 1] = r[NI / 2];
    for (int j = 0; j < NI; j++) {
        const int l = k->piv[j];
        const double t = w[l];
        w[l] = w[j];
        w[j] = t;
        for (int i = j + 1; i < NI; i++) w[i] -= k->S[i][j] * w[j];
    }
    for (int j = NI - 1; j >= 0; j--) {
        double v = w[j];
        for (int q = j + 1; q < NI; q++) v -= k->S[j][q] * w[q];
        w[j] = v * k->S[j][j];
    }
    for (int p = 0; p < NI / 2; p++) {
        xi[p] = w[2 * p] + w[2 * p + 1];
        xi[NI - 1 - p] = k->sg[p] * (w[2 * p] - w[2 * p + 1]);
    }
    xi[NI / 2] = w[NI - 1];
    for (int q = 0; q < NI; q++) xh[q] = k->sg[q] * xi[NI - 1 - q];
    const double *w0 = top->W, *w1 = top->W + nT, *v0 = bot->W, *v1 = bot->W + nT;
    const double *yt = top->y, *yb = bot->y;
    for (sunindextype i = 0; i < nT; i++) xd[i] = yt[i] - (w0[i] * xi[0] + w1[i] * xi[1]);
    for (sunindextype i = 0; i < nT; i += 2) xd[n - 1 - i] = yb[i] - (v0[i] * xh[0] + v1[i] * xh[1]);
    for (sunindextype i = 1; i < nT; i += 2) xd[n - 1 - i] = -(yb[i] - (v0[i] * xh[0] + v1[i] * xh[1]));
    for (int q = 0; q < NI; q++) xd[nT + q] = xi[q];
    k->head.last_flag = 0;
    return SUNLS_SUCCESS;
}

static void ml_free(drum_ls_head *h)
{
    mirror_ls *k = (mirror_ls *)h;
    for (int i = 0; i < 2; i++) {
        if (k->s[i].X) SUNMatDestroy(k->s[i].X);
        free(k->s[i].piv);
        free(k->s[i].W);
        free(k->s[i].y);
    }
    free(k);
}

SUNLinearSolver drum_mirror_ls_create(drum *m)
{
    const sunindextype n = 2 * m->c.N - 1, nT = m->c.N - 3; /* N >= 4: nT >= 1 */
    mirror_ls *k = calloc(1, sizeof *k);
    if (!k) return NULL;
    k->head.free_content = ml_free;
    k->n = n;
    k->nT = nT;
    for (int q = 0; q < NI; q++) k->sg[q] = sig(nT + q);
    for (int i = 0; i < 2; i++) {
        side *s = &k->s[i];
        s->X = SUNBandMatrix(nT, BAND_HALF, BAND_HALF, m->sunctx);
        s->piv = malloc(sizeof(sunindextype) * (size_t)nT);
        s->W = malloc(sizeof(double) * (size_t)nT * NE);
        s->y = malloc(sizeof(double) * (size_t)nT);
        if (!s->X || !s->piv || !s->W || !s->y) {
            ml_free(&k->head);
            return NULL;
        }
    }
    return drum_direct_ls(m->sunctx, &k->head, ml_setup, ml_solve);
}
