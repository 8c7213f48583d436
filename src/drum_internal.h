/* SPDX-License-Identifier: BSD-2-Clause */
/* Internal layout of a drum instance, shared by the files of src/ only. */
#ifndef DRUMFMU_DRUM_INTERNAL_H
#define DRUMFMU_DRUM_INTERNAL_H

#include "drum.h"

#include <math.h>
#include <stdint.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

/* The pile-frame state is h_i in cell i (centre x_i), U_j on face j (x = -R + j dx) and
 * theta; U_0 = U_N = 0 are the walls (Q = 0 there).
 *
 * CVODE's unknowns are not h but g_i = h_i - x_i theta, the surface measured from a line
 * of slope theta through the axis, interleaved with U so that the coupling is banded
 * (half-bandwidth 2):  y = [g_0, U_1, g_1, U_2, ..., U_{N-1}, g_{N-1}].
 * theta = -(dx / M2) sum_i x_i g_i is then a function of y, not an unknown, so
 * integral(x h dx) = 0 holds by construction; and dg_i/dt = -(Q_{i+1} - Q_i)/dx - x_i Omega
 * (the report's eq. 85, frozen frame) has no global term, so integral(h dx) = 0 survives
 * even an approximate Newton matrix (its columns sum to zero) -- in exact arithmetic. In
 * floating point CVODE's update g += correction drops the corrections below half an ulp of
 * the large g_i on the deposit side, one-signed; drum_remove_mass_defect (drum_rhs.c)
 * takes the defect out of h at every stop. */
#define IDX_G(i) (2 * (i))
#define IDX_U(j) (2 * (j)-1)
#define BAND_HALF 2

typedef enum { REGIME_REST = 0, REGIME_FLOWING = 1 } drum_regime;
/* CVODE's linear-algebra variants: the product uses VAR_BAND_MIRROR; the others serve the
 * work-precision study (src/study/, docs/accuracy.md), a library of its own that the FMU does
 * not link, reached through drum_study_create (src/study/drum_study.h). */
typedef enum {
    VAR_BAND_MIRROR = 0, /* BDF, Newton, banded direct LU from both ends (exact mirror symmetry);
                           theta's coupling left out of the matrix */
    VAR_BAND_EXACT,      /* the same with theta's rank-one coupling added (Sherman-Morrison) */
    VAR_GMRES,           /* BDF, Newton-Krylov (GMRES) preconditioned by the band */
    VAR_ADAMS,           /* Adams-Moulton with fixed-point iteration (non-stiff) */
    VAR_BAND_PLAIN,      /* banded LU in the natural order: mirror symmetric only to the tolerance */
    VAR_COUNT
} drum_cv_variant;

/* A study variant attaches its own linear or nonlinear solver to m->cvode and may add to
 * each banded Jacobian. */
typedef struct {
    drum_cv_variant variant;
    int (*attach)(drum *m);                      /* 0 on success */
    void (*jac_extra)(drum *m, const double *y); /* or NULL */
} drum_cv_study;

/* Who integrates while the pile flows (docs/model.md, "Regimes and integrators"). */
typedef enum { INTEG_PROJ = 0, INTEG_CVODE = 1 } drum_integ;

/* Constants derived from the parameters once, so the right-hand side does no trig
 * beyond theta's own. */
typedef struct {
    int N;
    double R, dx, M2; /* M2 = sum of x_i^2 dx, the discrete second moment (see drum_rhs.c) */
    double mu1, dmu, delta;
    double g, d, I0;
    double eps;        /* u_reg: velocity scale of the regularisation [m/s] */
    double u_stop;     /* all faces slower than this (and statically stable): rest */
    double u_hi, u_lo; /* auto: CVODE takes over when every face is faster than u_hi, hands
                              back when one is slower than u_lo (drum.c) */
    double dwell;      /* auto: ... for this long [s] */
    double D_coef0;    /* D(U) = D_coef0 (cos theta)^(-1/5) (U^2 + eps^2)^(1/5), eq. 82 */
} drum_const;

/* The coefficients that depend on theta, computed once per evaluation. */
typedef struct {
    double ct, st, tt; /* cos, sin, tan of theta */
    double G;          /* (5/7) g cos(theta), the momentum balance's gravity */
    double dcoef;      /* D_coef0 (cos theta)^(-1/5): D = dcoef |U|^(2/5) */
} drum_frame;

static inline drum_frame drum_frame_of(const drum_const *c, double theta)
{
    drum_frame f;
    f.ct = cos(theta);
    f.st = sin(theta);
    f.tt = f.st / f.ct;
    f.G = (5.0 / 7.0) * c->g * f.ct;
    f.dcoef = c->D_coef0 * pow(f.ct, -0.2);
    return f;
}

struct drum {
    double p[DRUM_P_COUNT];
    const drum_cv_study *study; /* NULL: the product's CVODE set-up */
    drum_const c;
    drum_logger log;
    void *log_ctx;

    /* Pile-frame state, current at every return to the caller. */
    double t;
    double omega;
    drum_regime regime;
    double theta;
    /* At rest theta = rest_theta + omega (t - rest_t): measured from where the pile came to
     * rest or omega last changed, not summed step by step, so that the release time does not
     * depend on the communication grid. */
    double rest_t, rest_theta;
    double *h;       /* N cells */
    double *U;       /* N+1 faces, U[0] = U[N] = 0 */
    double *x;       /* cell centres, N, exactly antisymmetric */
    double *Dw, *Qw; /* work on the N+1 faces: D and Q (drum_rhs), wave speed and Q (drum_proj) */
    N_Vector y;      /* CVODE's unknowns, length 2N-1 */
    long avalanches;
    double theta_stop;

    /* Solver. */
    SUNContext sunctx;
    void *cvode;
    SUNMatrix A;
    SUNLinearSolver LS;
    /* only for the variants of drum_variants.c */
    N_Vector jac_c;         /* df/dtheta at the last Jacobian */
    SUNMatrix Psaved;       /* GMRES: the banded Jacobian the preconditioner was built from */
    SUNLinearSolver Pls;    /* GMRES: band LU of the preconditioner */
    SUNNonlinearSolver NLS; /* Adams: fixed-point iteration */
    N_Vector atol;
    double out_cache[DRUM_Y_COUNT];
    int out_valid;       /* out_cache holds the outputs of the current state */
    int warned_validity; /* the validity warning is given once until Omega is back in range */
    int need_reinit;     /* set at a regime switch, an input jump or after a failure */
    int start_pending;   /* start = steady and no advance yet: a new Omega makes a new steady state */
    /* Solver counters accumulated over every CVODE run. CVodeReInit clears the step and RHS
     * counts at once but the Jacobian count only inside the next CVode call, so totals are
     * advanced by differences read after each CVode call, from zero after each ReInit. */
    long tot_steps, tot_rhs, tot_jac;
    long seen_steps, seen_rhs, seen_jac;

    /* Flowing: who integrates, and the projection stepper (drum_proj.c). */
    drum_integ integ;
    double ts;             /* time of the stored state h, U, theta (= t but inside a projection step) */
    double dwell_t;        /* since when every face slides faster than u_hi (auto), or NAN */
    int pj_valid, pj_stop; /* the look-ahead step from ts is computed; it ends at rest */
    double pj_dt, pj_theta, pj_alpha, pj_umin;
    double pj_cend, pj_cnext; /* wave speed at the end of the last step computed, of the look-ahead */
    double pj_c;              /* wave speed of the stored state; NAN: not known */
    int pj_moved;             /* a face has moved since the release */
    int pj_moves;             /* one moves at the end of the look-ahead step */
    double *pj_h, *pj_U, *pj_Uh, *pj_phi, *pj_psi;
    double *pj_V, *pj_R, *pj_F, *pj_W0, *pj_Wh, *pj_Ue;
    long pj_steps, pj_evals, pj_redone; /* quasi_steady: pj_steps counts its advances */

    /* The quasi_steady level (drum_qs.c), constants made at creation. */
    double qs_C1;       /* C of eq. 63 per unit |Omega| at theta = 0 */
    double qs_kw;       /* <s>_w / s(0) of the low-flux surface, (3/4) B(1/2, 16/7) */
    double qs_J;        /* integral(h^2 dx) / (2 R^3 dmu^2 s(0)^2) of the low-flux surface */
    double qs_omega_av; /* estimate of the Omega below which the inertial model avalanches */
    int qs_warned;      /* its validity warning is given once until Omega is back in range */
};

/* Counters stop at 2^53: beyond it a count is no longer exact in the double output that
 * reports it, and the state loader refuses it (no run gets there: 9e15 steps). Saturating
 * keeps every state the model makes loadable. */
#define DRUM_COUNT_MAX (INT64_C(1) << 53)
static inline long drum_count_add(long count, long by)
{
    return count >= DRUM_COUNT_MAX - by ? DRUM_COUNT_MAX : count + by;
}

/* The regularised sign of the Coulomb term (drum_rhs.c explains the choice). */
static inline double sigma_reg(double u, double *dsigma)
{
    /* clamped rather than branched (faces near rest flip between the cases unpredictably);
     * the polynomial gives exactly +-1 and 0 at u = +-1 */
    u = u > 1.0 ? 1.0 : (u < -1.0 ? -1.0 : u);
    const double u2 = u * u;
    const double w = 1.0 - u2;
    *dsigma = 1.875 * w * w;
    return u * (15.0 - 10.0 * u2 + 3.0 * u2 * u2) * 0.125;
}

/* drum_rhs.c */
int drum_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
int drum_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1, N_Vector t2, N_Vector t3);
int drum_root(sunrealtype t, N_Vector y, sunrealtype *g, void *user);
double drum_D(const drum_frame *f, const drum_const *c, double U);
double drum_total_flux(const drum *m, const double *U, const drum_frame *f);
double drum_theta_of(const drum *m, const double *y);
void drum_pile_to_solver(drum *m);
void drum_solver_to_pile(drum *m);
void drum_remove_mass_defect(drum *m);

/* drum_kernels.c */
void drum_kernels_vector(N_Vector v);
void drum_kernels_band(SUNMatrix A, SUNLinearSolver LS);
/* The kernels handle the model's band only, half-bandwidth BAND_HALF with the fill-in rows
 * SUNBandMatrix reserves (ml = 2, s_mu = 4). */
static inline int drum_band_shape_ok(const SUNMatrixContent_Band a) { return a->ml == 2 && a->s_mu == 4; }
/* 0; 1 + the first zero column when singular; -1 for a matrix of another shape. */
sunindextype drum_band_lu(SUNMatrixContent_Band a, sunindextype *piv);
/* Solve with drum_band_lu's factors in place of x: 0, or -1 for a matrix of another shape. */
int drum_band_solve(const SUNMatrixContent_Band a, const sunindextype *piv, double *x);
int drum_band_solve2(const SUNMatrixContent_Band a, const sunindextype *pa, double *xa, const SUNMatrixContent_Band b,
                     const sunindextype *pb, double *xb);

/* The first member of a custom direct solver's content (drum_direct_ls). */
typedef struct drum_ls_head {
    sunindextype last_flag;
    void (*free_content)(struct drum_ls_head *content);
} drum_ls_head;
SUNLinearSolver drum_direct_ls(SUNContext ctx, drum_ls_head *content, int (*setup)(SUNLinearSolver, SUNMatrix),
                               int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, sunrealtype));

/* drum_proj.c */
typedef enum { PROJ_RUNNING = 0, PROJ_STOPPED, PROJ_DWELLED } drum_proj_event;
drum_status drum_proj_lookahead(drum *m);
drum_status drum_proj_advance(drum *m, double t_end, long *budget, drum_proj_event *ev);
int drum_proj_settle(drum *m);
/* The stepper starts afresh from the stored state at t: no look-ahead, the wave speed to be
 * computed, no dwell; `moved` whether a face has moved since the release. */
void drum_proj_begin(drum *m, int moved);

/* Where the look-ahead step from ts ends: its end, or the stop inside it. */
static inline double drum_proj_next_time(const drum *m)
{
    return m->pj_stop ? m->ts + m->pj_alpha * m->pj_dt : m->ts + m->pj_dt;
}

/* drum_steady.c: the steady continuous flow at omega of the discrete equations of the integrator
 * that carries it (solver and order), into h, U and theta; *umin the slowest face. On DRUM_ERROR
 * (logged) the state is unchanged. */
drum_status drum_steady_state(drum *m, double omega, double *umin);

/* drum_mirror_ls.c */
SUNLinearSolver drum_mirror_ls_create(drum *m);

/* drum_solver.c */
drum_status drum_solver_create(drum *m);
void drum_solver_free(drum *m);
/* What ended a CVode call short of t_end. */
typedef enum { CV_EV_NONE = 0, CV_EV_STOPPED, CV_EV_SLOW } drum_cv_event;
drum_status drum_solver_advance(drum *m, double t_end, long *budget, double *t_reached, drum_cv_event *ev);
void drum_solver_counters(const drum *m, long *steps, long *rhs, long *jac);
/* How far CVODE's internal time runs ahead of the pile's time t [s] (0 before its first step). */
double drum_solver_lead(const drum *m);
int drum_solver_reinit(drum *m);

/* drum_outputs.c: the outputs of m's state, uncached (drum_state_load asks them of a state it
 * has not taken yet) */
void drum_outputs_of(const drum *m, double out[DRUM_Y_COUNT]);
const char *drum_output_name(drum_output_id id);

/* drum_qs.c: the quasi_steady level */
drum_status drum_qs_init(drum *m);
/* DRUM_ERROR (logged, nothing changed) for an Omega without a steady solution; DRUM_WARNING,
 * once, for one outside the level's validity. */
drum_status drum_qs_check_omega(drum *m, double omega);
drum_status drum_qs_advance(drum *m, double t_end);
void drum_qs_outputs(const drum *m, double out[DRUM_Y_COUNT]);
/* The steady angle and relaxation time the level uses at omega (tau = INFINITY at 0). */
void drum_qs_steady(const drum *m, double omega, double *theta_ss, double *tau);

/* drum_log.c */
void drum_logf(const drum *m, drum_log_kind kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* drum.c */
void drum_enter_rest(drum *m);
/* drum_create with a study variant of CVODE's set-up (NULL: the product's). */
drum *drum_create_with(const double p[DRUM_P_COUNT], double t0, drum_logger log, void *log_ctx,
                       const drum_cv_study *study);

#endif
