/* SPDX-License-Identifier: BSD-2-Clause */
/* motor_vars.h: DCMotorPI's variables as its glue sees them: value references, names and
 * start values. They must agree with modelDescription.xml, which the test
 * tests/examples/check_motor_fmu.py holds them to (names, value references, start values). */
#ifndef DCMOTOR_MOTOR_VARS_H
#define DCMOTOR_MOTOR_VARS_H

#include "motor.h"

enum {
    VR_Omega_ref = 0,
    VR_T_load = 1,
    VR_Omega = 2,
    VR_current = 3,
    VR_voltage = 4,
    VR_PARAM0 = 5,                        /* 5 + motor_param_id */
    VR_e_int = VR_PARAM0 + MOTOR_P_COUNT, /* Real local */
    VR_limiter,
    VR_switches, /* Integer locals */
    VR_COUNT
};

static const char *const motor_param_names[MOTOR_P_COUNT] = {"R", "L",  "Kt", "J",     "J_load",
                                                             "B", "Kp", "Ki", "V_max", "T_aw"};
static const double motor_param_start[MOTOR_P_COUNT] = {1.0, 1e-3, 0.5, 0.01, 0.056, 0.0, 100.0, 2000.0, 24.0, 0.05};
#define MOTOR_START_Omega_ref 0.02
#define MOTOR_START_T_load 0.0

#endif
