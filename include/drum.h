/* SPDX-License-Identifier: BSD-2-Clause */
/* drum.h: the rotating-drum model's C API (docs/model.md section 2). It knows nothing of FMI:
 * the FMU glue in fmu/, the host tools and the tests all drive the model through this header.
 * SI units everywhere (angles in rad). Each instance owns all of its memory: no global state. */
#ifndef DRUMFMU_DRUM_H
#define DRUMFMU_DRUM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Parameters, indexed so that a generated value-reference table can name them.
 * The FMU variable of each has the name after DRUM_P_ (modelDescription/ is the source of
 * truth for names, ranges and start values; drum_params_default must agree with it and a
 * test checks that it does). Integer parameters (N, max_steps) are held as doubles. */
typedef enum {
    DRUM_P_R,           /* drum radius [m] */
    DRUM_P_W,           /* drum width [m] */
    DRUM_P_d,           /* grain diameter [m] */
    DRUM_P_theta1,      /* static friction angle, mu1 = tan(theta1) [rad] */
    DRUM_P_theta2,      /* dynamic friction angle, mu2 = tan(theta2) [rad] */
    DRUM_P_I0,          /* mu(I) rate constant [1] */
    DRUM_P_mu_w,        /* wall friction coefficient [1] */
    DRUM_P_theta_start, /* release angle [rad] */
    DRUM_P_theta_0,     /* initial pile angle, pile at rest and flat [rad] */
    DRUM_P_g,           /* gravity [m/s2] */
    DRUM_P_rho_b,       /* bulk density [kg/m3], torque only */
    DRUM_P_N,           /* number of cells, even [1] */
    DRUM_P_rtol,        /* CVODE relative tolerance [1] */
    DRUM_P_u_reg,       /* velocity scale of the friction regularisation [m/s] */
    DRUM_P_max_steps,   /* integrator steps allowed within one drum_advance, whichever
                           integrator runs; past it the advance is discarded [1] */
    DRUM_P_solver,      /* integrator of the flowing regime, see drum_solver [1] */
    DRUM_P_cfl,         /* projection stepper: Courant number of its time step [1] */
    DRUM_P_order,       /* projection stepper: order of the advection term, 1 or 2 [1] */
    DRUM_P_model,       /* fidelity level, see drum_model_level [1] */
    DRUM_P_start,       /* initial state, see drum_start [1] */
    DRUM_P_COUNT
} drum_param_id;

/* Outputs and diagnostics, read with drum_outputs. */
typedef enum {
    DRUM_Y_theta,      /* pile angle [rad] */
    DRUM_Y_flux,       /* Q at x = 0 [m2/s] */
    DRUM_Y_torque,     /* load torque on the drive [N m] */
    DRUM_Y_theta_dot,  /* d(theta)/dt [rad/s] */
    DRUM_Y_flowing,    /* 1 while flowing, 0 at rest */
    DRUM_Y_avalanches, /* releases so far */
    DRUM_Y_theta_stop, /* theta at the end of the last avalanche [rad]; theta_0 before any */
    DRUM_Y_depth,      /* layer depth D at x = 0 [m] */
    DRUM_Y_mass,       /* integral(h dx) [m2], 0 to round-off */
    DRUM_Y_moment,     /* integral(x h dx) [m3], 0 to round-off */
    DRUM_Y_steps,      /* integrator steps taken so far (both integrators) */
    DRUM_Y_rhs_evals,  /* right-hand-side (or projection flux) evaluations so far */
    DRUM_Y_jac_evals,  /* Jacobian evaluations so far */
    DRUM_Y_inertia,    /* the bed's moment of inertia about the drum axis [kg m2] */
    DRUM_Y_COUNT
} drum_output_id;

/* The integrator of the flowing regime (DRUM_P_solver; docs/model.md, "Regimes and
 * integrators"), the values of the FMU's parameter solver. */
typedef enum {
    DRUM_SOLVER_AUTO = 1,       /* the projection stepper while faces arrest, CVODE once every face
                                     has slid for a while (continuous flow) */
    DRUM_SOLVER_PROJECTION = 2, /* the projection stepper only: exact Coulomb friction */
    DRUM_SOLVER_CVODE = 3,      /* CVODE only: BDF with regularised friction (the cross-check) */
} drum_solver;

/* The fidelity level (DRUM_P_model; docs/model.md, "The quasi_steady level"), the values of the
 * FMU's parameter model. */
typedef enum {
    DRUM_MODEL_INERTIAL = 1,     /* the depth-averaged inertial avalanche model (the PDE) */
    DRUM_MODEL_QUASI_STEADY = 2, /* no PDE: theta relaxes towards the steady TSS angle of the current
                                    Omega; O(1) per advance */
} drum_model_level;

/* The initial state (DRUM_P_start), the values of the FMU's parameter start. */
typedef enum {
    DRUM_START_REST = 1,   /* the pile at rest and flat at theta_0 */
    DRUM_START_STEADY = 2, /* steady continuous flow at the Omega set before the first advance
                              (docs/model.md, "Starting in steady flow") */
} drum_start;

typedef enum { DRUM_OK = 0, DRUM_WARNING = 1, DRUM_DISCARD = 2, DRUM_ERROR = 3 } drum_status;

/* What a message is about; the FMU maps these to its log categories. */
typedef enum { DRUM_LOG_EVENT, DRUM_LOG_SOLVER, DRUM_LOG_WARNING, DRUM_LOG_ERROR } drum_log_kind;
typedef void (*drum_logger)(void *ctx, drum_log_kind kind, const char *message);

typedef struct drum drum;

/* Static facts about each parameter: name, valid open/closed range, default. */
typedef struct {
    const char *name;
    double min, max; /* bounds of the valid range */
    int min_open;    /* 1: value must be > min, 0: >= min */
    int max_open;    /* 1: value must be < max, 0: <= max */
    int is_integer;
    double start;
} drum_param_info;

const drum_param_info *drum_param_table(void); /* DRUM_P_COUNT entries */
void drum_params_default(double p[DRUM_P_COUNT]);

/* Checks one value against its range: DRUM_OK or DRUM_ERROR with a message naming the
 * variable, the value and the valid range. */
drum_status drum_param_check_one(drum_param_id id, double value, char *msg, size_t len);
/* Checks the whole set, including the relations between parameters (theta1 < theta2,
 * mu_w <= mu1, abs(theta_0) < theta_start, N even) and the combinations whose arithmetic would
 * leave the double range (the grid's second moment from R and N, mu_w / W, the layer depth
 * scale). DRUM_WARNING for legal but doubtful values (W > R). */
drum_status drum_params_check(const double p[DRUM_P_COUNT], char *msg, size_t len);

/* CVODE's absolute tolerance on the face velocities U for a parameter set [m/s]:
 * min(rtol 0.1 sqrt(g R), 0.1 u_reg) (docs/model.md section 4, CVODE). Tests derive
 * their bounds from it. */
double drum_atol_u(const double p[DRUM_P_COUNT]);

/* Creates a model at the initial state (pile at rest, flat, theta = theta_0; with start =
 * steady, that state until drum_set_omega or drum_advance puts it in steady flow) at time t0.
 * Returns NULL, after logging why, when the parameters are invalid or memory runs out. */
drum *drum_create(const double p[DRUM_P_COUNT], double t0, drum_logger log, void *log_ctx);
void drum_free(drum *m);
/* Back to the initial state at time t0 (counters cleared). */
drum_status drum_restart(drum *m, double t0);

/* The rule for the drum rate Omega [rad/s]: any finite value. DRUM_OK, or DRUM_ERROR with a
 * message naming the value and the valid range. */
drum_status drum_omega_check(double omega, char *msg, size_t len);
/* Drum rate [rad/s]; held constant until the next call. A value drum_omega_check refuses is
 * refused (logged); DRUM_WARNING when the rate leaves the model's validity (logged once). With
 * start = steady, each call before the first drum_advance puts the pile in steady continuous
 * flow at the new rate: DRUM_WARNING (and the pile at rest at theta_0) at Omega = 0, where no
 * such flow exists; DRUM_ERROR (the state left as it was) where the steady angle lies beyond
 * 86 deg. */
drum_status drum_set_omega(drum *m, double omega);

/* Advances to t_end >= drum_time(m): DRUM_OK, DRUM_DISCARD or DRUM_ERROR (never DRUM_WARNING).
 * On DRUM_DISCARD/DRUM_ERROR the model stays at the last time it reached (drum_time) with a
 * consistent state. */
drum_status drum_advance(drum *m, double t_end);
double drum_time(const drum *m);

/* Computed once per state and cached: a master reading its outputs with several fmi2Get
 * calls per step pays for one evaluation. */
void drum_outputs(drum *m, double y[DRUM_Y_COUNT]);

/* The profile at drum_time(m), in the frame that turns with the pile (docs/model.md section 3):
 * the cell centres x_i and the surface h_i measured from the least-squares line of slope theta
 * [m], N values each, and the layer depth D(U_j) of eq. 82 on the faces x = -R + j dx, j = 0..N
 * (N + 1 values, 0 at rest) [m]. Inside a step of the projection stepper both interpolate as the
 * outputs do. Any pointer may be NULL. Returns N. */
int drum_profile(const drum *m, double *x, double *h, double *D);

/* Serialized state: a versioned, explicit byte format (no pointers), see src/drum_state.c.
 * Loading re-initialises the solver from the stored state. It loads only into an instance
 * made with the state's parameters, N included, and only a state the model could be in;
 * anything else is refused with DRUM_ERROR, logged, and leaves the instance as it was. */
size_t drum_state_size(const drum *m);
drum_status drum_state_save(const drum *m, unsigned char *buf, size_t len);
drum_status drum_state_load(drum *m, const unsigned char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
