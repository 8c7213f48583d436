/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_tss.h: the steady "thin, shallow, slippy" (TSS) model of the report's sections 4.1 and
 * 4.2 (eqs. 56 to 72; docs/model.md, "The steady TSS model"). No FMI and no state beyond the
 * caller's drum_tss value: the same code serves the FMU's quasi_steady level, drumsim steady and
 * the tests. SI units, angles in rad. */
#ifndef DRUMFMU_DRUM_TSS_H
#define DRUMFMU_DRUM_TSS_H

#include "drum.h"

#ifdef __cplusplus
extern "C" {
#endif

/* q(1) = 2/15: a steady solution needs C < 2/15 (eq. 59). */
#define DRUM_TSS_Q_MAX (2.0 / 15.0)
/* Below this s, q(s) is summed from its series (the closed form cancels there); at and above
 * it, the closed form is used. */
#define DRUM_TSS_Q_SWITCH 0.75

/* eq. 57, for s in [0, 1]; NaN outside. Relative error below 1e-14 (tests/model/test_tss_q.c). */
double drum_tss_q(double s);
/* Its two evaluations, exposed so that the tests can check each on both sides of the switch. */
double drum_tss_q_series(double s);
double drum_tss_q_closed(double s);
/* q'(s) = (3/4) integral_0^s sqrt(s - t) t / (1 - t) dt, for Newton's method. */
double drum_tss_dq(double s);
/* The s in [0, 1] with q(s) = c, for c in [0, 2/15]; NaN outside. Newton's method from above,
 * kept inside a bracket that shrinks at every step (q is increasing and convex). */
double drum_tss_q_inverse(double c);

/* Which straight line defines theta. */
typedef enum {
    DRUM_TSS_MEAN_SLOPE = 0,    /* the report's: h(R) = h(-R), eq. 41; tan(theta) = mu1 + dmu <s> */
    DRUM_TSS_LEAST_SQUARES = 1, /* the experiment's and the FMU's: integral(x h dx) = 0;
                                   tan(theta) = mu1 + dmu <s>_w, weight (3/(4R^3)) (R^2 - x^2) */
} drum_tss_angle;

/* Which flux law q. */
typedef enum {
    DRUM_TSS_FULL = 0,     /* eq. 57 */
    DRUM_TSS_LOW_FLUX = 1, /* its leading term (2/35) s^(7/2) (eqs. 58, 65, 66): the velocity profile
                              the inertial model uses (eq. 80), so that its steady least-squares
                              angle is this one exactly (docs/model.md, fact 6) */
} drum_tss_closure;

/* A steady solution. Filled by drum_tss_solve; the profile functions below read it. */
typedef struct {
    /* from the parameters */
    double R, mu1, dmu, delta, I0, d, g;
    double omega; /* drum rate [rad/s]; its sign mirrors the solution */
    drum_tss_angle angle;
    drum_tss_closure closure;
    /* the solution, for |omega| (theta carries omega's sign) */
    double theta;   /* pile angle [rad] */
    double C;       /* eq. 63's C at that angle [1] */
    double s0;      /* s at x = 0 [1] */
    double mean_s;  /* <s> (mean slope) or <s>_w (least squares) [1] */
    int iterations; /* of the root finder in theta */
} drum_tss;

/* C of eq. 63 at angle theta: Omega R^2 d / (4 I0 sqrt(g cos theta)) (delta / dmu)^(5/2). */
double drum_tss_C(const double p[DRUM_P_COUNT], double omega, double theta);

/* Solves tan(theta) = mu1 + dmu <s> (the chosen mean) for theta, where s(x) = q^-1(C(theta)
 * (1 - (x/R)^2)) (eq. 70) and C depends on theta through cos(theta). DRUM_ERROR, with a message
 * that names C and the bound, when no steady solution exists (C >= 2/15, eq. 59; for the low-flux
 * closure s(0) >= 1, i.e. C >= 2/35), and for parameters drum_params_check refuses. */
drum_status drum_tss_solve(drum_tss *t, const double p[DRUM_P_COUNT], double omega, drum_tss_angle angle,
                           drum_tss_closure closure, char *msg, size_t len);

/* <s> of the chosen definition for a given C (at a given angle), C in [0, bound]: the function
 * whose fixed point the angle is; what a table of theta(Omega) interpolates. NaN past the bound. */
double drum_tss_mean_s(double C, drum_tss_angle angle, drum_tss_closure closure);

/* The solution's profiles, x in [-R, R] (NaN outside), z in the frame tilted at theta. */
double drum_tss_s(const drum_tss *t, double x);    /* (tan(theta) - mu1 - dh/dx) / dmu, eq. 70 */
double drum_tss_h(const drum_tss *t, double x);    /* free surface from the line, eq. 71 [m] */
double drum_tss_D(const drum_tss *t, double x);    /* layer depth h - Y = dmu s / delta [m] */
double drum_tss_Y(const drum_tss *t, double x);    /* yield surface, eq. 50 [m] */
double drum_tss_flux(const drum_tss *t, double x); /* Q(x) of eq. 56 [m2/s]; Omega (R^2 - x^2)/2 */
/* Velocity u(z) [m/s] at x: eq. 53 integrated from the yield surface (0 below Y, NaN above h). */
double drum_tss_u(const drum_tss *t, double x, double z);

/* integral(x h dx) [m3] and integral(h^2 dx) [m3] over [-R, R]. */
void drum_tss_moments(const drum_tss *t, double *x_h, double *h2);
/* Load torque of the steady bed on the drive [N m] (docs/model.md section 2, "Outputs"). */
double drum_tss_torque(const drum_tss *t, double W, double rho_b);

#ifdef __cplusplus
}
#endif
#endif
