/* SPDX-License-Identifier: BSD-2-Clause */
/* input_signal.h: input signals. A scene writes them as text (constant, steps, ramp, table, sine) with
 * values in any unit of the input; resolved against the FMU they become ds_signal in its units.
 * Tables interpolate linearly (or hold, for discrete inputs); a repeated time is a jump, and at
 * the jump's time the value after it applies. Before the first and after the last point the end
 * values hold. */
#ifndef DRUMSIM_SIGNAL_H
#define DRUMSIM_SIGNAL_H

#include "units.h"

#include <stddef.h>

typedef enum { DS_SIG_TABLE, DS_SIG_SINE } ds_sig_kind;

typedef struct {
    double t;
    ds_quantity v;
} ds_sig_point;

/* A signal as written, values not yet converted. */
typedef struct {
    ds_sig_kind kind;
    const char *form; /* "constant", "steps", "ramp", "table" or "sine", for messages */
    ds_sig_point *pts;
    size_t n, cap;
    ds_quantity mean, amplitude;
    double period, phase; /* s, rad */
} ds_sigspec;

/* A signal ready to evaluate, in the variable's unit. */
typedef struct {
    ds_sig_kind kind;
    int hold; /* discrete input: no interpolation */
    double *t, *v;
    size_t n;
    double mean, amplitude, period, phase;
} ds_signal;

/* Parses the text after "NAME =" in a scene's [input] section. */
int ds_sigspec_parse(const char *text, ds_sigspec *s, char *err);
void ds_sigspec_free(ds_sigspec *s);

/* Converts the values to v's unit. */
int ds_signal_from_spec(const model_description *md, const md_variable *v, const ds_sigspec *s, ds_signal *out,
                        char *err);
/* A table from arrays (copied). */
void ds_signal_from_table(const double *t, const double *v, size_t n, size_t stride, int hold, ds_signal *out);
double ds_signal_eval(const ds_signal *s, double t);
void ds_signal_free(ds_signal *s);

/* Time with an optional unit s, min or h, converted to seconds. */
int ds_parse_time(const char *text, double *seconds, char *err);

#endif
