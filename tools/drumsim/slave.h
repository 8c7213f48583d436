/* SPDX-License-Identifier: BSD-2-Clause */
/* slave.h: one instance of a loaded FMU (a co-simulation slave, in FMI 2.0's word). Every fmi2
 * call goes through these wrappers, which keep the FMU's last logged message and, when asked,
 * print each call and its status to stderr. */
#ifndef DRUMSIM_SLAVE_H
#define DRUMSIM_SLAVE_H

#include "fmu.h"

#include <stddef.h>

typedef struct {
    ds_fmu *f;
    fmi2Component c;
    char *name;
    int log_calls;       /* print every fmi2 call to stderr */
    int show_messages;   /* print the FMU's fmi2OK messages too (warnings and errors always) */
    int quiet;           /* print nothing from the FMU (used by verify's repeated runs) */
    char last_msg[1024]; /* the FMU's last logged message */
    fmi2Status last_msg_status;
    int broken; /* an fmi2Error or fmi2Fatal was returned */
    int fatal;
    fmi2CallbackFunctions *cb;
} ds_inst;

const char *ds_status_name(fmi2Status s);

/* fmi2Instantiate as a Co-Simulation slave; NULL with err when the FMU returns NULL. */
ds_inst *ds_inst_new(ds_fmu *f, const char *name, int log_calls, int logging_on, char *err);
/* fmi2FreeInstance (skipped after fmi2Fatal, when the standard allows no further call). */
void ds_inst_free(ds_inst *in);

fmi2Status ds_setup(ds_inst *in, int tol_defined, double tol, double t0, int stop_defined, double tstop);
fmi2Status ds_enter_init(ds_inst *in);
fmi2Status ds_exit_init(ds_inst *in);
fmi2Status ds_do_step(ds_inst *in, double t, double h);
fmi2Status ds_terminate(ds_inst *in);
fmi2Status ds_reset(ds_inst *in);
fmi2Status ds_last_successful_time(ds_inst *in, double *t);

fmi2Status ds_set_real(ds_inst *in, const fmi2ValueReference *vr, size_t n, const double *v);
fmi2Status ds_set_integer(ds_inst *in, const fmi2ValueReference *vr, size_t n, const int *v);
fmi2Status ds_set_boolean(ds_inst *in, const fmi2ValueReference *vr, size_t n, const int *v);
fmi2Status ds_set_string(ds_inst *in, const fmi2ValueReference *vr, size_t n, const char *const *v);
fmi2Status ds_get_real(ds_inst *in, const fmi2ValueReference *vr, size_t n, double *v);
fmi2Status ds_get_integer(ds_inst *in, const fmi2ValueReference *vr, size_t n, int *v);
fmi2Status ds_get_boolean(ds_inst *in, const fmi2ValueReference *vr, size_t n, int *v);

fmi2Status ds_get_state(ds_inst *in, fmi2FMUstate *s);
fmi2Status ds_set_state(ds_inst *in, fmi2FMUstate s);
fmi2Status ds_free_state(ds_inst *in, fmi2FMUstate *s);
fmi2Status ds_serialized_size(ds_inst *in, fmi2FMUstate s, size_t *n);
fmi2Status ds_serialize(ds_inst *in, fmi2FMUstate s, char *buf, size_t n);
fmi2Status ds_deserialize(ds_inst *in, const char *buf, size_t n, fmi2FMUstate *s);

/* "fmi2DoStep returned fmi2Discard; the FMU's last message: ..." into err; returns -1. */
int ds_inst_fail(ds_inst *in, char *err, const char *call, fmi2Status s);

#endif
