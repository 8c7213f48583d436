/* SPDX-License-Identifier: BSD-2-Clause */
/* Parameter table and the validation of parameters and input (docs/model.md section 1). Ranges here must match
 * modelDescription/modelDescription.xml; tests/fmu checks the two agree. */
#include "drum.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#define RAD_PER_DEG (M_PI / 180.0)

/* name, min, max, min_open, max_open, is_integer, start */
static const drum_param_info table[DRUM_P_COUNT] = {
    [DRUM_P_R] = {"R", 0.0, 10.0, 1, 0, 0, 0.144},
    [DRUM_P_W] = {"W", 0.0, 10.0, 1, 0, 0, 0.110},
    [DRUM_P_d] = {"d", 0.0, 0.1, 1, 0, 0, 0.003},
    [DRUM_P_theta1] = {"theta1", 0.0, M_PI / 2, 1, 1, 0, 0.4276056667386107}, /* 24.5 deg */
    [DRUM_P_theta2] = {"theta2", 0.0, M_PI / 2, 1, 1, 0, 0.6981317007977318}, /* 40 deg */
    [DRUM_P_I0] = {"I0", 0.0, 100.0, 1, 0, 0, 0.279},
    [DRUM_P_mu_w] = {"mu_w", 0.0, 100.0, 1, 0, 0, 0.17317597710238217},                 /* 0.38 mu1 */
    [DRUM_P_theta_start] = {"theta_start", 0.0, M_PI / 2, 1, 1, 0, 0.6108652381980153}, /* 35 deg */
    [DRUM_P_theta_0] = {"theta_0", -M_PI / 2, M_PI / 2, 1, 1, 0, 0.5235987755982988},   /* 30 deg */
    [DRUM_P_g] = {"g", 0.0, 1000.0, 1, 0, 0, 9.81},
    [DRUM_P_rho_b] = {"rho_b", 0.0, 1e5, 1, 0, 0, 1500.0},
    [DRUM_P_N] = {"N", 4.0, 100000.0, 0, 0, 1, 200.0},
    [DRUM_P_rtol] = {"rtol", 1e-14, 0.1, 0, 0, 0, 1e-6},
    [DRUM_P_u_reg] = {"u_reg", 1e-9, 0.01, 0, 0, 0, 1e-4}, /* below 1e-9 m/s the creep is round-off */
    [DRUM_P_max_steps] = {"max_steps", 1.0, 1e9, 0, 0, 1, 500000.0},
    [DRUM_P_solver] = {"solver", DRUM_SOLVER_AUTO, DRUM_SOLVER_CVODE, 0, 0, 1, DRUM_SOLVER_AUTO},
    /* above 0.6 the arrest fails: at 0.8 the pile never stops at N = 100 to 400 */
    [DRUM_P_cfl] = {"cfl", 0.0, 0.6, 1, 0, 0, 0.4},
    [DRUM_P_order] = {"order", 1.0, 2.0, 0, 0, 1, 2.0},
    [DRUM_P_model] = {"model", DRUM_MODEL_INERTIAL, DRUM_MODEL_QUASI_STEADY, 0, 0, 1, DRUM_MODEL_INERTIAL},
    [DRUM_P_start] = {"start", DRUM_START_REST, DRUM_START_STEADY, 0, 0, 1, DRUM_START_REST},
};

const drum_param_info *drum_param_table(void) { return table; }

void drum_params_default(double p[DRUM_P_COUNT])
{
    for (int i = 0; i < DRUM_P_COUNT; i++) p[i] = table[i].start;
}

drum_status drum_param_check_one(drum_param_id id, double v, char *msg, size_t len)
{
    if ((int)id < 0 || id >= DRUM_P_COUNT) {
        snprintf(msg, len, "unknown parameter index %d", (int)id);
        return DRUM_ERROR;
    }
    const drum_param_info *t = &table[id];
    int bad = !isfinite(v) || (t->min_open ? v <= t->min : v < t->min) || (t->max_open ? v >= t->max : v > t->max) ||
              (t->is_integer && v != floor(v));
    if (!bad && id == DRUM_P_N && fmod(v, 2.0) != 0.0) {
        snprintf(msg, len,
                 "N = %.17g must be even (a face sits at x = 0 for the flux output), "
                 "valid range [4, 100000]",
                 v);
        return DRUM_ERROR;
    }
    if (!bad) return DRUM_OK;
    snprintf(msg, len, "%s = %.17g is outside its valid range %s%.17g, %.17g%s%s", t->name, v, t->min_open ? "(" : "[",
             t->min, t->max, t->max_open ? ")" : "]", t->is_integer ? " (an integer)" : "");
    return DRUM_ERROR;
}

drum_status drum_omega_check(double omega, char *msg, size_t len)
{
    if (isfinite(omega)) return DRUM_OK;
    snprintf(msg, len, "Omega = %g rad/s is not finite (valid range: any finite value)", omega);
    return DRUM_ERROR;
}

drum_status drum_params_check(const double p[DRUM_P_COUNT], char *msg, size_t len)
{
    for (int i = 0; i < DRUM_P_COUNT; i++)
        if (drum_param_check_one((drum_param_id)i, p[i], msg, len) != DRUM_OK) return DRUM_ERROR;
    const double mu1 = tan(p[DRUM_P_theta1]);
    if (!(p[DRUM_P_theta1] < p[DRUM_P_theta2])) {
        snprintf(msg, len, "theta1 = %.6g deg must be below theta2 = %.6g deg (0 < theta1 < theta2 < 90 deg)",
                 p[DRUM_P_theta1] / RAD_PER_DEG, p[DRUM_P_theta2] / RAD_PER_DEG);
        return DRUM_ERROR;
    }
    if (!(p[DRUM_P_mu_w] <= mu1)) {
        snprintf(msg, len, "mu_w = %.6g must not exceed mu1 = tan(theta1) = %.6g (valid range (0, mu1])",
                 p[DRUM_P_mu_w], mu1);
        return DRUM_ERROR;
    }
    if (!(p[DRUM_P_theta_start] > p[DRUM_P_theta1])) {
        snprintf(msg, len, "theta_start = %.6g deg must exceed theta1 = %.6g deg (valid range (theta1, 90 deg))",
                 p[DRUM_P_theta_start] / RAD_PER_DEG, p[DRUM_P_theta1] / RAD_PER_DEG);
        return DRUM_ERROR;
    }
    if (!(fabs(p[DRUM_P_theta_0]) < p[DRUM_P_theta_start])) {
        snprintf(msg, len, "theta_0 = %.6g deg: abs(theta_0) must be below theta_start = %.6g deg",
                 p[DRUM_P_theta_0] / RAD_PER_DEG, p[DRUM_P_theta_start] / RAD_PER_DEG);
        return DRUM_ERROR;
    }
    /* Each value may be in range and the set still leave the double range on the way, at
     * the few places where the model divides by a product of parameters or raises one to a
     * power. Refused here rather than by a range of each: the bound of one depends on others.
     * M2 = sum x_i^2 dx = (2/3) R^3 (1 - 1/N^2) divides theta and theta_dot; its N terms
     * round to multiples of 2^-1074 once subnormal, which stays below half an ulp of M2 while
     * M2 >= N 2^-1074 / 2^-52 = N DBL_MIN (R >= 1.9e-102 m at N = 200, 2.4e-101 m at
     * N = 100000). Below, theta_dot = 0/0 at R = 1e-110 m. */
    const double N = p[DRUM_P_N], R = p[DRUM_P_R];
    const double M2 = (2.0 / 3.0) * R * R * R * (1.0 - 1.0 / (N * N));
    if (!(M2 >= N * DBL_MIN)) {
        snprintf(msg, len,
                 "R = %.17g m with N = %.17g: the grid's second moment sum x_i^2 dx = %.3g m^3 underflows "
                 "(it must be at least N DBL_MIN = %.3g m^3, R >= %.3g m)",
                 R, N, M2, N * DBL_MIN, cbrt(1.5 * N * DBL_MIN / (1.0 - 1.0 / (N * N))));
        return DRUM_ERROR;
    }
    /* delta = mu_w / W (eq. 39) divides the depth scale D0 = (35 d dmu / (4 delta I0 sqrt(g)))^(2/5)
     * of eq. 82; delta = 0 made D0 infinite and the first step's flux 0 * inf = NaN. */
    const double delta = p[DRUM_P_mu_w] / p[DRUM_P_W];
    if (!(delta >= DBL_MIN)) {
        snprintf(msg, len,
                 "mu_w = %.17g with W = %.17g m: the wall friction mu_w / W = %.3g 1/m underflows (it must "
                 "be at least %.3g)",
                 p[DRUM_P_mu_w], p[DRUM_P_W], delta, DBL_MIN);
        return DRUM_ERROR;
    }
    const double dmu = tan(p[DRUM_P_theta2]) - mu1;
    const double D0 = pow(35.0 * p[DRUM_P_d] * dmu / (4.0 * delta * p[DRUM_P_I0] * sqrt(p[DRUM_P_g])), 0.4);
    if (!(D0 >= DBL_MIN && D0 <= DBL_MAX)) {
        snprintf(msg, len,
                 "d = %.17g m, theta2 - theta1 (dmu = %.3g), mu_w / W = %.3g 1/m, I0 = %.17g and g = %.17g "
                 "m/s2 give the layer depth scale (35 d dmu / (4 delta I0 sqrt(g)))^(2/5) = %.3g, which %s",
                 p[DRUM_P_d], dmu, delta, p[DRUM_P_I0], p[DRUM_P_g], D0, D0 > 1.0 ? "overflows" : "underflows");
        return DRUM_ERROR;
    }
    if (p[DRUM_P_W] > p[DRUM_P_R]) {
        snprintf(msg, len,
                 "W = %.6g m exceeds R = %.6g m: the depth-averaged wall-friction model (eq. 39) "
                 "assumes a narrow drum",
                 p[DRUM_P_W], p[DRUM_P_R]);
        return DRUM_WARNING;
    }
    if (msg && len) msg[0] = '\0';
    return DRUM_OK;
}
