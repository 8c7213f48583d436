/* SPDX-License-Identifier: BSD-2-Clause */
/* scene.h: a scene is a small hand-written text file naming an experiment:
 *
 *   # comments run from '#' to the end of the line
 *   [run]
 *   start_time = 0            # s
 *   stop_time = 120
 *   step = 0.05               # communication step
 *   output_interval = 0.5
 *   outputs = theta, flux     # default: every output
 *   tolerance = 1e-6          # passed to fmi2SetupExperiment
 *   refine = 0.01             # finer steps while `refine_on` (default flowing) is nonzero
 *   refine_on = flowing
 *   input_file = omega.csv    # relative to the scene's folder
 *   [parameters]
 *   W = 110mm                 # a unit of the variable, or a plain number in its unit
 *   [input]
 *   Omega = steps 0.005, 60: 0.3, 90: 0.005
 *
 * Signals: constant V | steps V0, T: V, ... | ramp T: V, T: V | table T: V, ... |
 * sine mean=V, amplitude=V, period=T, phase=P. Anything not named keeps its default. */
#ifndef DRUMSIM_SCENE_H
#define DRUMSIM_SCENE_H

#include "input_signal.h"

#include <stddef.h>

typedef struct {
    char *name, *value;
    char *origin; /* "FILE line N" or "--set", for messages */
} ds_assign;

typedef struct {
    char *name;
    ds_sigspec sig;
    char *origin;
} ds_input_spec;

typedef struct {
    char *path, *dir; /* the scene file and its folder; NULL for a scene built from options */
    int has_start, has_stop, has_step, has_output_interval, has_tolerance, has_refine;
    double start_time, stop_time, step, output_interval, tolerance, refine;
    char *refine_on; /* the output whose nonzero value asks for the fine step; NULL: "flowing" */
    char **outputs;
    size_t noutputs, cap_outputs;
    char *input_file; /* as written; resolve with ds_scene_path */
    char *description;
    ds_assign *params;
    size_t nparams, cap_params;
    ds_input_spec *inputs;
    size_t ninputs, cap_inputs;
} ds_scene;

int ds_scene_parse(const char *text, size_t len, const char *what, ds_scene *sc, char *err);
int ds_scene_read(const char *path, ds_scene *sc, char *err);
void ds_scene_free(ds_scene *sc);

/* A file named in the scene, relative to the scene's folder unless absolute. */
char *ds_scene_path(const ds_scene *sc, const char *file);

/* Adds "NAME=VALUE" as from the command line (later assignments win over earlier ones). */
int ds_scene_add_set(ds_scene *sc, const char *arg, char *err);
/* Splits a comma-separated list into sc->outputs. */
int ds_scene_add_outputs(ds_scene *sc, const char *list, const char *what, char *err);

#endif
