/* SPDX-License-Identifier: BSD-2-Clause */
/* commands.h: the drumsim subcommands, each called by cli.c with its parsed options. */
#ifndef DRUMSIM_COMMANDS_H
#define DRUMSIM_COMMANDS_H

#include "scene.h"

#include <stdio.h>

typedef struct {
    const char *fmu;
    const char *scene;       /* --scene */
    const char *output_file; /* --output-file, NULL: stdout */
    const char *reference;   /* verify --reference */
    const char *xsd;         /* validate --xsd */
    int no_xsd;
    int log_calls, logging_on, no_stop_time, progress;
    int display; /* run --display: values and headers in display units */
    int jacobi;  /* system --algorithm jacobi (default gauss-seidel) */
    int stats;   /* system --stats: wall time and each component's share on stderr */
    double rtol, atol;
    ds_scene overrides; /* options that amend the scene (times, --set, --input-file, --output) */
    int has_input_file;
} ds_options;

/* Exit codes: 0 success, 1 the FMU failed or disagrees, 2 bad input (file, option, value). */
int ds_cmd_validate(const ds_options *o, FILE *out);
int ds_cmd_info(const ds_options *o, FILE *out);
int ds_cmd_run(const ds_options *o);
int ds_cmd_verify(const ds_options *o, FILE *out);
/* drumsim steady: parses its own options (argv[0] is "steady"); needs no FMU. */
int ds_cmd_steady(int argc, char **argv);
int ds_cmd_system(const ds_options *o);

/* The scene to run: --scene FILE (or the given path), amended by the options. */
int ds_build_scene(const ds_options *o, const char *scene_path, ds_scene *sc, char *err);

#endif
