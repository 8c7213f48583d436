/* SPDX-License-Identifier: BSD-2-Clause */
/* What the physics tests share, on top of tests/fmu's fmu_testkit: an instance opened with
 * a list of parameter values, stepped by the host's clock, and all outputs read at once.
 * Everything goes through the FMI API of the built RotatingDrum.so. */
#ifndef DRUMFMU_TEST_PHYS_H
#define DRUMFMU_TEST_PHYS_H

#include "testkit.h"

/* Outputs and the diagnostics (locals) of modelDescription.xml. */
typedef struct {
    double theta, flux, torque, theta_dot, theta_stop, depth, mass, moment, omega;
    int flowing;
    long avalanches, steps, rhs_evals, jac_evals;
} phys_out;

typedef struct {
    fmu_api *api;
    fmi2Component c;
    test_log log;
    double t;   /* the FMU's time: the host adds h exactly as the FMU does (t + h) */
    int failed; /* a DoStep did not return fmi2OK */
} phys_inst;

/* Loads the .so named by argv[1] (exit code 2 on failure, as tests/fmu does). */
int phys_load(fmu_api *api, int argc, char **argv);

/* Instantiates, sets up at t = 0, sets the (name, value) pairs that follow (NULL-terminated;
 * "Omega" included) in initialization mode and leaves it. 0 on success. */
int phys_open(phys_inst *s, fmu_api *api, const char *name, ...);
void phys_close(phys_inst *s);

/* fmi2DoStep(t, h); t becomes t + h. 0 on fmi2OK; prints and counts a failure otherwise. */
int phys_step(phys_inst *s, double h);
void phys_set_omega(phys_inst *s, double omega);
void phys_read(phys_inst *s, phys_out *y);

double phys_wall(void); /* monotonic clock [s] */
double phys_param(phys_inst *s, const char *name);

#define DEG (180.0 / 3.14159265358979323846)

/* One run's avalanches, followed from its own communication points. Release and stop times
 * are reconstructed from the rest motion, which is exact (fact 1, test_phys_rest): a release
 * at sign(Omega) theta_start happens at t_prev + (theta_rel - theta_prev) / Omega after the
 * last rest point, and a stop at t - (theta - theta_stop) / Omega before the first rest point
 * after it. Constant Omega only. */
enum { PHYS_MAX_AVAL = 64 };
typedef struct {
    double omega, theta_rel;
    long aval;
    int flowing, consistent;
    double t_prev, theta_prev;
    double t_rel[PHYS_MAX_AVAL + 1], t_stop[PHYS_MAX_AVAL + 1], theta_stop[PHYS_MAX_AVAL + 1];
} phys_track;

void phys_track_init(phys_track *tr, double omega, double theta_start, double t0, double theta0);
void phys_track_point(phys_track *tr, double t, const phys_out *y);

/* Two runs of the same scene (or of mirrored scenes: sign = -1) compared at a common time.
 * Equal-phase tolerance tol = 10 rtol (|theta| + 3 / N) rad (the derivation is in
 * test_phys_comm_step.c); while either run flows, the runs may also be shifted in time by the
 * difference dt of their current avalanche's release times, which adds dt * max|theta_dot|. */
typedef struct {
    double rtol, sign;
    int N;
    double max_diff, t_max_diff;       /* |theta_b - sign theta_a| */
    double max_rest_diff;              /* the same, where both are at rest */
    double worst_plain, t_worst_plain; /* max |diff| / tol */
    double worst_shift, t_worst_shift; /* max |diff| / (tol + |dt| max|theta_dot|) */
    double max_dt;                     /* largest release-time shift seen */
    int points, discrete_mismatch;
} phys_twin;

void phys_twin_init(phys_twin *tw, double rtol, int N, double sign);
void phys_twin_point(phys_twin *tw, double t, const phys_out *a, const phys_track *ta, const phys_out *b,
                     const phys_track *tb);
double phys_twin_tol(const phys_twin *tw, double theta);
#endif
