/* SPDX-License-Identifier: BSD-2-Clause */
/* motor.h: a DC motor under PI speed control, solved exactly between limiter switches.
 *
 * Plant (armature resistance R, inductance L, torque constant Kt = back-emf constant, rotor J
 * plus the load's J_load, viscous friction B), states current i and speed w:
 *     L di/dt       = V - R i - Kt w
 *     (J + J_load) dw/dt = Kt i - T_load - B w          (T_load > 0 opposes w > 0)
 * Controller, state z (the integral of the speed error e = w_ref - w, in rad):
 *     v = Kp e + Ki z,   V = clamp(v, -V_max, V_max)
 *     dz/dt = e + (V - v) / (Ki T_aw)                   (back-calculation anti-windup)
 * The vector field is affine in (i, w, z) in each of the three limiter modes and continuous
 * across them, so a step is a product of matrix exponentials with the switch instants located
 * in between (tools/examples/DCMotorPI/readme.md). No FMI types here. */
#ifndef DCMOTOR_MOTOR_H
#define DCMOTOR_MOTOR_H

typedef enum {
    MOTOR_P_R,
    MOTOR_P_L,
    MOTOR_P_Kt,
    MOTOR_P_J,
    MOTOR_P_J_load,
    MOTOR_P_B,
    MOTOR_P_Kp,
    MOTOR_P_Ki,
    MOTOR_P_V_max,
    MOTOR_P_T_aw,
    MOTOR_P_COUNT
} motor_param_id;

typedef struct {
    double p[MOTOR_P_COUNT];
    double w_ref, t_load;  /* inputs, held over a step */
    double x[3];           /* i [A], w [rad/s], z [rad] */
    int mode;              /* -1, 0, +1: the limiter's state at x */
    double probe;          /* sub-interval of a step short enough to see every switch [s] */
    double cache_h[3];     /* per mode, the sub-interval its cached propagator is for; 0 none */
    double cache_e[3][18]; /* per mode: exp(A hs) and its integral over [0, hs], row-major 3x3 */
    long switches;         /* limiter switches so far */
} motor;

/* Checks one parameter value; returns NULL when it is valid, else the valid range as text. */
const char *motor_param_check(motor_param_id id, double v);
/* After the parameters are set: the probe interval and a clear cache. 0, or -1 when the
 * parameters are inconsistent (a message in why). */
int motor_prepare(motor *m, char *why, unsigned n);
/* The balanced start: w = w_ref, the current that holds T_load, the integral that makes the
 * voltage of that current with zero error. Returns 1 when that voltage is beyond V_max (the
 * motor starts saturated), else 0. */
int motor_balance(motor *m);
/* Advances by h > 0 with the inputs held; returns the number of limiter switches in it. */
long motor_step(motor *m, double h);

double motor_voltage(const motor *m); /* V at the current state and inputs */
double motor_v_unsat(const motor *m); /* v, before the limiter */

#endif
