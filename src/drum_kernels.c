/* SPDX-License-Identifier: BSD-2-Clause */
/* Optimised kernels for the serial vector and the band matrix that CVODE calls on every
 * step. Debian's static SUNDIALS libraries are compiled without optimisation (their inner
 * loops keep every index on the stack); with theirs CVODE runs take 3.4 times the CPU time
 * (docs/architecture.md, "Why src/drum_kernels.c"). We keep SUNDIALS' data structures and
 * replace only the operations in the ops tables, so every vector CVODE clones from ours
 * inherits them. */
#include "drum_internal.h"

#include <math.h>
#include <string.h>

#define LEN(v) NV_LENGTH_S(v)
#define DAT(v) NV_DATA_S(v)

static void v_linearsum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x), *yd = DAT(y);
    double *zd = DAT(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}
static void v_const(sunrealtype c, N_Vector z)
{
    const sunindextype n = LEN(z);
    double *zd = DAT(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = c;
}
static void v_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x), *yd = DAT(y);
    double *zd = DAT(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}
static void v_div(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x), *yd = DAT(y);
    double *zd = DAT(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}
static void v_scale(sunrealtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x);
    double *zd = DAT(z);
    if (c == 1.0) {
        if (zd != xd) memcpy(zd, xd, sizeof(double) * (size_t)n);
        return;
    }
    for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}
/* Summed in mirror pairs (i, n-1-i): the model's unknowns reversed are its mirror image,
 * and a norm that does not see the order keeps Omega -> -Omega runs on the same steps. */
static sunrealtype v_wsqrsum(N_Vector x, N_Vector w)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x), *wd = DAT(w);
    double s = 0.0;
    for (sunindextype i = 0; i < n / 2; i++) {
        const double p = xd[i] * wd[i], q = xd[n - 1 - i] * wd[n - 1 - i];
        s += p * p + q * q;
    }
    if (n % 2) {
        const double p = xd[n / 2] * wd[n / 2];
        s += p * p;
    }
    return s;
}
static sunrealtype v_wrmsnorm(N_Vector x, N_Vector w) { return sqrt(v_wsqrsum(x, w) / (double)LEN(x)); }
static int v_linearcombination(int nv, sunrealtype *c, N_Vector *X, N_Vector z)
{
    const sunindextype n = LEN(z);
    double *zd = DAT(z);
    const double *x0 = DAT(X[0]);
    if (x0 == zd) {
        for (sunindextype i = 0; i < n; i++) zd[i] *= c[0];
    } else {
        for (sunindextype i = 0; i < n; i++) zd[i] = c[0] * x0[i];
    }
    for (int k = 1; k < nv; k++) {
        const double *xk = DAT(X[k]);
        const double ck = c[k];
        for (sunindextype i = 0; i < n; i++) zd[i] += ck * xk[i];
    }
    return 0;
}
static int v_scaleaddmulti(int nv, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    const sunindextype n = LEN(x);
    const double *xd = DAT(x);
    for (int k = 0; k < nv; k++) {
        const double *yd = DAT(Y[k]);
        double *zd = DAT(Z[k]);
        const double ak = a[k];
        for (sunindextype i = 0; i < n; i++) zd[i] = ak * xd[i] + yd[i];
    }
    return 0;
}
static int v_scalevectorarray(int nv, sunrealtype *c, N_Vector *X, N_Vector *Z)
{
    for (int k = 0; k < nv; k++) v_scale(c[k], X[k], Z[k]);
    return 0;
}

/* Only the operations CVODE calls with the model's set-up (user error weights, the band or
 * GMRES linear solvers, Newton or fixed-point iteration): counted over the five variants of
 * src/study, no call reached abs, inv, addconst, maxnorm, min or linearsumvectorarray, which
 * stay SUNDIALS' own. */
void drum_kernels_vector(N_Vector v)
{
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = v_linearsum;
    o->nvconst = v_const;
    o->nvprod = v_prod;
    o->nvdiv = v_div;
    o->nvscale = v_scale;
    o->nvwrmsnorm = v_wrmsnorm;
    o->nvlinearcombination = v_linearcombination;
    o->nvscaleaddmulti = v_scaleaddmulti;
    o->nvscalevectorarray = v_scalevectorarray;
}

/* Band storage (sunmatrix_band.h): element (i, j) is cols[j][i - j + s_mu]. */
static int m_zero(SUNMatrix A)
{
    memset(SM_CONTENT_B(A)->data, 0, sizeof(double) * (size_t)SM_CONTENT_B(A)->ldata);
    return 0;
}
static int m_copy(SUNMatrix A, SUNMatrix B)
{
    SUNMatrixContent_Band a = SM_CONTENT_B(A), b = SM_CONTENT_B(B);
    if (a->ldata != b->ldata || a->s_mu != b->s_mu) return 1;
    memcpy(b->data, a->data, sizeof(double) * (size_t)a->ldata);
    return 0;
}
static int m_scaleaddi(sunrealtype c, SUNMatrix A)
{
    SUNMatrixContent_Band a = SM_CONTENT_B(A);
    const sunindextype n = a->N;
    double *d = a->data;
    for (sunindextype k = 0; k < a->ldata; k++) d[k] *= c;
    for (sunindextype j = 0; j < n; j++) a->cols[j][a->s_mu] += 1.0;
    return 0;
}

/* LU with partial pivoting within the band (fill-in uses the extra ml superdiagonals that
 * SUNBandMatrix reserves); the multipliers are stored negated below the diagonal, the
 * diagonal of U as reciprocals. Only the model's bandwidth is built, with its
 * bounds fixed at compile time. */
static inline __attribute__((always_inline)) sunindextype lu_fixed(SUNMatrixContent_Band a, sunindextype *piv,
                                                                   const int ML, const int SMU)
{
    const sunindextype n = a->N;
    for (sunindextype k = 0; k < n - 1; k++) {
        double *ck = a->cols[k] + SMU; /* ck[i - k] is element (i, k) */
        const int nl = (k + ML < n - 1) ? ML : (int)(n - 1 - k);
        int l = 0;
        double big = fabs(ck[0]);
        for (int t = 1; t <= ML; t++)
            if (t <= nl && fabs(ck[t]) > big) {
                big = fabs(ck[t]);
                l = t;
            }
        piv[k] = k + l;
        if (big == 0.0) return k + 1;
        const double tmp = ck[l];
        ck[l] = ck[0];
        ck[0] = tmp;
        const double mult = -1.0 / ck[0];
        for (int t = 1; t <= ML; t++)
            if (t <= nl) ck[t] *= mult;
        const int nj = (k + SMU < n - 1) ? SMU : (int)(n - 1 - k);
        for (int dj = 1; dj <= nj; dj++) {
            double *cj = a->cols[k + dj] + SMU - dj; /* cj[i - k] is element (i, k + dj) */
            const double akj = cj[l];
            cj[l] = cj[0];
            cj[0] = akj;
            if (akj != 0.0)
                for (int t = 1; t <= ML; t++)
                    if (t <= nl) cj[t] += akj * ck[t];
        }
    }
    piv[n - 1] = n - 1;
    if (a->cols[n - 1][SMU] == 0.0) return n;
    for (sunindextype k = 0; k < n; k++) a->cols[k][SMU] = 1.0 / a->cols[k][SMU];
    return 0;
}

/* LU with partial pivoting within the band. The diagonal is kept as its reciprocal: back
 * substitution is a chain of dependent rows, and a division in each link was a third of the
 * solve's time. Only the model's shape (BAND_HALF = 2: ml = 2, s_mu = 4) is built. */
sunindextype drum_band_lu(SUNMatrixContent_Band a, sunindextype *piv)
{
    if (!drum_band_shape_ok(a)) return -1;
    return lu_fixed(a, piv, 2, 4);
}

/* SUNDIALS' convention for a direct solver: a singular matrix is the recoverable
 * SUNLS_LUFACT_FAIL (CVODE retries with a smaller step), with 1 + the zero column kept as the
 * last flag; a matrix of another shape is an unrecoverable SUNLS_ILL_INPUT. */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    SUNLinearSolverContent_Band s = (SUNLinearSolverContent_Band)S->content;
    const sunindextype flag = drum_band_lu(SM_CONTENT_B(A), s->pivots);
    s->last_flag = flag < 0 ? SUNLS_ILL_INPUT : flag;
    return flag == 0 ? SUNLS_SUCCESS : (flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_ILL_INPUT);
}

/* Substitutions for the one shape the model builds, ml = 2 and s_mu = 4 (CVODE's matrix and
 * the two halves of drum_mirror_ls.c): one row of the forward substitution (the pivot swap,
 * then cnt multipliers) and one of the backward (the diagonal is stored as its reciprocal,
 * then cnt entries above it). With the counts fixed in the body of the band the compiler
 * unrolls the inner loops; the rows near the ends, where the band is cut, pass smaller ones. */
enum { SOLVE_ML = 2, SOLVE_SMU = 4 };

static inline __attribute__((always_inline)) void fwd_row(const SUNMatrixContent_Band a, const sunindextype *piv,
                                                          double *x, sunindextype k, sunindextype cnt)
{
    const double *ck = a->cols[k] + SOLVE_SMU;
    const sunindextype l = piv[k];
    const double mult = x[l];
    x[l] = x[k];
    x[k] = mult;
    for (sunindextype i = 1; i <= cnt; i++) x[k + i] += mult * ck[i];
}

static inline __attribute__((always_inline)) void back_row(const SUNMatrixContent_Band a, double *x, sunindextype k,
                                                           sunindextype cnt)
{
    const double *ck = a->cols[k] + SOLVE_SMU;
    const double xk = x[k] * ck[0];
    x[k] = xk;
    for (sunindextype i = 1; i <= cnt; i++) x[k - i] -= xk * ck[-i];
}

/* The body of the band, rows ML .. n-1-SMU away from the ends, with the few entries a row
 * touches held in registers: in memory each row waited for the store of the row before it
 * (store-to-load forwarding on the substitution's chain). The same operations in the same
 * order as fwd_row and back_row, so the same results to the bit. */
typedef struct {
    const SUNMatrixContent_Band a;
    const sunindextype *piv;
    double *x;
    double w[SOLVE_SMU + 1]; /* forward: x[k .. k+2]; backward: x[k], x[k-1] .. x[k-4] */
} chain;

static inline __attribute__((always_inline)) void fwd_load(chain *c)
{
    for (int i = 0; i <= SOLVE_ML; i++) c->w[i] = c->x[i];
}

/* row k of the forward substitution, k + ML + 1 < n */
static inline __attribute__((always_inline)) void fwd_reg(chain *c, sunindextype k)
{
    const double *ck = c->a->cols[k] + SOLVE_SMU;
    const sunindextype l = c->piv[k] - k; /* 0 .. ML */
    /* constant indices only, so that the window stays in registers */
    const double v0 = c->w[0], v1 = c->w[1], v2 = c->w[2];
    const double mult = l == 0 ? v0 : (l == 1 ? v1 : v2);
    const double u1 = l == 1 ? v0 : v1, u2 = l == 2 ? v0 : v2;
    c->x[k] = mult;
    const double w1 = u1 + mult * ck[1], w2 = u2 + mult * ck[2];
    c->w[0] = w1;
    c->w[1] = w2;
    c->w[2] = c->x[k + 3];
}

static inline __attribute__((always_inline)) void fwd_store(chain *c, sunindextype k) /* k: next row */
{
    for (int i = 0; i < SOLVE_ML; i++) c->x[k + i] = c->w[i];
}

static inline __attribute__((always_inline)) void back_load(chain *c, sunindextype k)
{
    for (int i = 0; i <= SOLVE_SMU; i++) c->w[i] = c->x[k - i];
}

/* row k of the backward substitution, k > SMU */
static inline __attribute__((always_inline)) void back_reg(chain *c, sunindextype k)
{
    const double *ck = c->a->cols[k] + SOLVE_SMU;
    const double xk = c->w[0] * ck[0];
    c->x[k] = xk;
    const double w1 = c->w[1] - xk * ck[-1], w2 = c->w[2] - xk * ck[-2];
    const double w3 = c->w[3] - xk * ck[-3], w4 = c->w[4] - xk * ck[-4];
    c->w[0] = w1;
    c->w[1] = w2;
    c->w[2] = w3;
    c->w[3] = w4;
    c->w[4] = c->x[k - 5];
}

static inline __attribute__((always_inline)) void back_store(chain *c, sunindextype k) /* k: next row */
{
    for (int i = 0; i < SOLVE_SMU; i++) c->x[k - i] = c->w[i];
}

/* Solves nc systems of one size together (nc = 1 or 2), interleaved row by row: the
 * substitutions are latency-bound chains, and two independent chains run in about the time
 * of one (drum_mirror_ls.c solves its two halves so). */
static inline __attribute__((always_inline)) void solve_chains(chain *c, int nc, sunindextype n)
{
    const sunindextype ML = SOLVE_ML, SMU = SOLVE_SMU;
    sunindextype k = 0;
    if (n > 2 * SMU) {
        for (int q = 0; q < nc; q++) fwd_load(&c[q]);
        for (; k + ML + 1 < n; k++)
            for (int q = 0; q < nc; q++) fwd_reg(&c[q], k);
        for (int q = 0; q < nc; q++) fwd_store(&c[q], k);
    }
    for (; k < n - 1; k++)
        for (int q = 0; q < nc; q++) fwd_row(c[q].a, c[q].piv, c[q].x, k, k + ML < n - 1 ? ML : n - 1 - k);
    k = n - 1;
    if (n > 2 * SMU) {
        for (int q = 0; q < nc; q++) back_load(&c[q], k);
        for (; k > SMU; k--)
            for (int q = 0; q < nc; q++) back_reg(&c[q], k);
        for (int q = 0; q < nc; q++) back_store(&c[q], k);
    }
    for (; k >= 0; k--)
        for (int q = 0; q < nc; q++) back_row(c[q].a, c[q].x, k, k < SMU ? k : SMU);
}

int drum_band_solve(const SUNMatrixContent_Band a, const sunindextype *piv, double *xd)
{
    if (!drum_band_shape_ok(a)) return -1; /* drum_band_lu factored no such matrix */
    chain c = {.a = a, .piv = piv, .x = xd};
    solve_chains(&c, 1, a->N);
    return 0;
}

/* Two solves with factors of the same size in one pass; each system sees exactly the
 * operations of drum_band_solve, in the same order. */
int drum_band_solve2(const SUNMatrixContent_Band a, const sunindextype *pa, double *xa, const SUNMatrixContent_Band b,
                     const sunindextype *pb, double *xb)
{
    if (!drum_band_shape_ok(a) || !drum_band_shape_ok(b)) return -1;
    if (b->N != a->N) return drum_band_solve(a, pa, xa) | drum_band_solve(b, pb, xb);
    chain c[2] = {{.a = a, .piv = pa, .x = xa}, {.a = b, .piv = pb, .x = xb}};
    solve_chains(c, 2, a->N);
    return 0;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    (void)tol;
    SUNLinearSolverContent_Band s = (SUNLinearSolverContent_Band)S->content;
    double *xd = DAT(x);
    if (xd != DAT(b)) memcpy(xd, DAT(b), sizeof(double) * (size_t)NV_LENGTH_S(x));
    const int flag = drum_band_solve(SM_CONTENT_B(A), s->pivots, xd) == 0 ? SUNLS_SUCCESS : SUNLS_ILL_INPUT;
    s->last_flag = flag;
    return flag;
}

static SUNMatrix m_clone(SUNMatrix A);

static void set_matrix_ops(SUNMatrix A)
{
    A->ops->clone = m_clone;
    A->ops->zero = m_zero;
    A->ops->copy = m_copy;
    A->ops->scaleaddi = m_scaleaddi;
}

/* CVODE keeps a saved Jacobian cloned from A: the clone must carry our ops too. */
static SUNMatrix m_clone(SUNMatrix A)
{
    SUNMatrix B = SUNMatClone_Band(A);
    if (B) set_matrix_ops(B);
    return B;
}

void drum_kernels_band(SUNMatrix A, SUNLinearSolver LS)
{
    set_matrix_ops(A);
    if (!LS) return;
    LS->ops->setup = ls_setup;
    LS->ops->solve = ls_solve;
}

/* A custom direct linear solver around content whose first member is a drum_ls_head;
 * free_content releases the content (and the solver shell is freed here). */
static SUNLinearSolver_Type dls_gettype(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}
static SUNLinearSolver_ID dls_getid(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}
static int dls_initialize(SUNLinearSolver S)
{
    ((drum_ls_head *)S->content)->last_flag = 0;
    return 0;
}
static sunindextype dls_lastflag(SUNLinearSolver S) { return ((drum_ls_head *)S->content)->last_flag; }
static int dls_free(SUNLinearSolver S)
{
    if (!S) return 0;
    drum_ls_head *h = S->content;
    if (h) h->free_content(h);
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver drum_direct_ls(SUNContext ctx, drum_ls_head *content, int (*setup)(SUNLinearSolver, SUNMatrix),
                               int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, sunrealtype))
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) {
        content->free_content(content);
        return NULL;
    }
    S->content = content;
    S->ops->gettype = dls_gettype;
    S->ops->getid = dls_getid;
    S->ops->initialize = dls_initialize;
    S->ops->setup = setup;
    S->ops->solve = solve;
    S->ops->lastflag = dls_lastflag;
    S->ops->free = dls_free;
    return S;
}
