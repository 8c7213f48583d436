/* SPDX-License-Identifier: BSD-2-Clause */
/* fmi2_motor.h: one DCMotorPI instance and the checks every fmi2 function makes first. */
#ifndef DCMOTOR_FMI2_MOTOR_H
#define DCMOTOR_FMI2_MOTOR_H

#include "fmi2.h"
#include "motor.h"

typedef enum { PH_INSTANTIATED, PH_INIT, PH_STEP, PH_TERMINATED, PH_ERROR } motor_phase;

typedef struct {
    motor m;
    double t;
    motor_phase phase;
    int logging;
    char *name;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
} motor_inst;

/* The bytes of a saved state: the motor and the instant, behind a tag and a size. */
typedef struct {
    char tag[8];
    unsigned size;
    motor m;
    double t;
    int phase;
} motor_saved;

void motor_log(motor_inst *in, fmi2Status s, const char *category, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* The instance, or NULL (with a logged error) when c is NULL or the call is not allowed in
 * its phase; allowed is a bit mask of (1 << phase). */
motor_inst *motor_enter(fmi2Component c, unsigned allowed, const char *fn);

#define PH(x) (1u << (x))

#endif
