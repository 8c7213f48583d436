/* SPDX-License-Identifier: BSD-2-Clause */
/* cli.c: drumsim's command line. `drumsim help` lists the commands and options. */
#include "commands.h"
#include "fmu_archive.h"
#include "master.h"
#include "numparse.h"
#include "input_signal.h"
#include "util.h"

#include <dlfcn.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__SANITIZE_ADDRESS__)
#define DS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DS_ASAN 1
#endif
#endif

static const char usage[] =
    "usage: drumsim COMMAND FMU [options]\n"
    "\n"
    "commands:\n"
    "  validate FMU [--xsd DIR | --no-xsd]   check modelDescription.xml against the FMI 2.0 rules and schema\n"
    "  info FMU                              model, capabilities, inputs, outputs, parameters\n"
    "  run FMU [options]                     co-simulate and write CSV (standard output by default)\n"
    "  verify FMU --reference REF.csv        run REF.scene, compare with REF.csv, exercise reset/instances/state\n"
    "  steady [options]                      the steady TSS model's theta(Q) as CSV, no FMU (drumsim steady --help)\n"
    "  system FILE.ssp [options]             co-simulate an SSP system of FMUs and write CSV (every connector)\n"
    "\n"
    "run and verify options:\n"
    "  --scene FILE            experiment from a scene file (see tools/scenes/)\n"
    "  --start-time T --stop-time T --step H --output-interval H   (seconds)\n"
    "  --set NAME=VALUE        a parameter or start value; a display unit may follow (W=31mm, theta_start=35deg)\n"
    "  --input-file CSV        inputs over time (time first; linear, a repeated time is a jump)\n"
    "  --output NAME           record NAME (repeatable or comma-separated; default every output)\n"
    "  --output-file CSV       where the results go\n"
    "  --display               run: values in display units (deg, mm), the unit in each column header\n"
    "  --refine H_FINE         step by H_FINE (the step over a whole number) while the output named by\n"
    "                          --refine-on (default flowing) is nonzero, and record every fine point\n"
    "  --refine-on NAME        the output that asks for the fine step\n"
    "  --tolerance X           relative tolerance passed to fmi2SetupExperiment\n"
    "  --no-stop-time          call fmi2SetupExperiment with stopTimeDefined false\n"
    "  --log-fmi-calls         print every fmi2 call and its status to standard error\n"
    "  --log                   instantiate with loggingOn and print every message the FMU logs\n"
    "  --preload LIB           dlopen LIB globally before the FMU (e.g. the libpython a pythonfmu FMU needs)\n"
    "  --no-progress           never draw the progress bar\n"
    "verify: --tol X (sets both), --rtol X (default 1e-6), --atol X (default 1e-9)\n"
    "system: the run options but --refine; --set INSTANCE.NAME=VALUE for a component, NAME=VALUE for a system\n"
    "        input; --algorithm gauss-seidel (default) or jacobi; --stats (wall time, each FMU's share)\n";

enum {
    O_SCENE = 256,
    O_START,
    O_STOP,
    O_STEP,
    O_OI,
    O_SET,
    O_INPUT,
    O_OUTPUT,
    O_OUTFILE,
    O_TOL,
    O_NOSTOP,
    O_LOGCALLS,
    O_LOG,
    O_PRELOAD,
    O_NOPROGRESS,
    O_REF,
    O_TOLBOTH,
    O_RTOL,
    O_ATOL,
    O_XSD,
    O_NOXSD,
    O_HELP,
    O_DISPLAY,
    O_REFINE,
    O_REFINE_ON,
    O_ALGORITHM,
    O_STATS
};

static const struct option long_opts[] = {
    {"scene", required_argument, 0, O_SCENE},
    {"start-time", required_argument, 0, O_START},
    {"stop-time", required_argument, 0, O_STOP},
    {"step", required_argument, 0, O_STEP},
    {"output-interval", required_argument, 0, O_OI},
    {"set", required_argument, 0, O_SET},
    {"input-file", required_argument, 0, O_INPUT},
    {"output", required_argument, 0, O_OUTPUT},
    {"output-file", required_argument, 0, O_OUTFILE},
    {"tolerance", required_argument, 0, O_TOL},
    {"no-stop-time", no_argument, 0, O_NOSTOP},
    {"log-fmi-calls", no_argument, 0, O_LOGCALLS},
    {"log", no_argument, 0, O_LOG},
    {"preload", required_argument, 0, O_PRELOAD},
    {"no-progress", no_argument, 0, O_NOPROGRESS},
    {"reference", required_argument, 0, O_REF},
    {"tol", required_argument, 0, O_TOLBOTH},
    {"rtol", required_argument, 0, O_RTOL},
    {"atol", required_argument, 0, O_ATOL},
    {"xsd", required_argument, 0, O_XSD},
    {"no-xsd", no_argument, 0, O_NOXSD},
    {"help", no_argument, 0, O_HELP},
    {"display", no_argument, 0, O_DISPLAY},
    {"refine", required_argument, 0, O_REFINE},
    {"refine-on", required_argument, 0, O_REFINE_ON},
    {"algorithm", required_argument, 0, O_ALGORITHM},
    {"stats", no_argument, 0, O_STATS},
    {0, 0, 0, 0},
};

/* In the simulation loop a signal ends the run cleanly through the flag. Elsewhere (unpacking,
 * parsing, validating) nothing checks the flag, so the signal takes its default action, after the
 * temporary folders are removed with system calls only. A closed pipe always just sets the flag:
 * the write that follows fails and says so. */
static void on_signal(int sig)
{
    if (ds_stepping || sig == SIGPIPE) {
        ds_interrupted = 1;
        return;
    }
    fmu_archive_remove_all_now();
    signal(sig, SIG_DFL);
    raise(sig);
}

static int time_opt(const char *name, const char *arg, double *dst, int *has)
{
    char err[DS_ERRLEN];
    if (ds_parse_time(arg, dst, err)) {
        fprintf(stderr, "drumsim: --%s: %s\n", name, err);
        return -1;
    }
    *has = 1;
    return 0;
}

static int positive_opt(const char *name, const char *arg, double *dst)
{
    if (ds_parse_double(arg, dst, 0) || !(*dst >= 0)) {
        fprintf(stderr, "drumsim: --%s %s: expected a non-negative number like 1e-9\n", name, arg);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    ds_use_c_locale();
    if (argc < 2 || strcmp(argv[1], "help") == 0 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "steady") == 0) return ds_cmd_steady(argc - 1, argv + 1);
    if (strcmp(cmd, "validate") && strcmp(cmd, "info") && strcmp(cmd, "run") && strcmp(cmd, "verify") &&
        strcmp(cmd, "system")) {
        fprintf(stderr,
                "drumsim: unknown command '%s': expected validate, info, run, verify, system or steady "
                "(drumsim help)\n",
                cmd);
        return 2;
    }
    ds_options o;
    memset(&o, 0, sizeof o);
    o.progress = 1;
    o.rtol = 1e-6;
    o.atol = 1e-9;
    char err[DS_ERRLEN];
    int status = 2, c;
    optind = 2;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":h", long_opts, NULL)) != -1) {
        switch (c) {
        case O_SCENE: o.scene = optarg; break;
        case O_START:
            if (time_opt("start-time", optarg, &o.overrides.start_time, &o.overrides.has_start)) goto out;
            break;
        case O_STOP:
            if (time_opt("stop-time", optarg, &o.overrides.stop_time, &o.overrides.has_stop)) goto out;
            break;
        case O_STEP:
            if (time_opt("step", optarg, &o.overrides.step, &o.overrides.has_step)) goto out;
            if (!(o.overrides.step > 0)) {
                fprintf(stderr, "drumsim: --step %s: expected a positive time\n", optarg);
                goto out;
            }
            break;
        case O_OI:
            if (time_opt("output-interval", optarg, &o.overrides.output_interval, &o.overrides.has_output_interval))
                goto out;
            if (!(o.overrides.output_interval > 0)) {
                fprintf(stderr, "drumsim: --output-interval %s: expected a positive time\n", optarg);
                goto out;
            }
            break;
        case O_SET:
            if (ds_scene_add_set(&o.overrides, optarg, err)) {
                fprintf(stderr, "drumsim: %s\n", err);
                goto out;
            }
            break;
        case O_INPUT:
            free(o.overrides.input_file);
            o.overrides.input_file = ds_strdup(optarg);
            break;
        case O_OUTPUT:
            if (ds_scene_add_outputs(&o.overrides, optarg, "--output", err)) {
                fprintf(stderr, "drumsim: %s\n", err);
                goto out;
            }
            break;
        case O_OUTFILE: o.output_file = optarg; break;
        case O_TOL:
            if (ds_parse_double(optarg, &o.overrides.tolerance, 0) || !(o.overrides.tolerance > 0)) {
                fprintf(stderr, "drumsim: --tolerance %s: expected a positive number like 1e-6\n", optarg);
                goto out;
            }
            o.overrides.has_tolerance = 1;
            break;
        case O_NOSTOP: o.no_stop_time = 1; break;
        case O_DISPLAY: o.display = 1; break;
        case O_REFINE:
            if (time_opt("refine", optarg, &o.overrides.refine, &o.overrides.has_refine)) goto out;
            if (!(o.overrides.refine > 0)) {
                fprintf(stderr, "drumsim: --refine %s: expected a positive time, the step over a whole number\n",
                        optarg);
                goto out;
            }
            break;
        case O_REFINE_ON:
            free(o.overrides.refine_on);
            o.overrides.refine_on = ds_strdup(optarg);
            break;
        case O_ALGORITHM:
            if (strcmp(optarg, "jacobi") == 0)
                o.jacobi = 1;
            else if (strcmp(optarg, "gauss-seidel") == 0)
                o.jacobi = 0;
            else {
                fprintf(stderr, "drumsim: --algorithm %s: expected gauss-seidel or jacobi\n", optarg);
                goto out;
            }
            break;
        case O_STATS: o.stats = 1; break;
        case O_LOGCALLS: o.log_calls = 1; break;
        case O_LOG: o.logging_on = 1; break;
        case O_PRELOAD:
            if (!dlopen(optarg, RTLD_NOW | RTLD_GLOBAL)) {
                fprintf(stderr, "drumsim: --preload %s: %s\n", optarg, dlerror());
                goto out;
            }
            break;
        case O_NOPROGRESS: o.progress = 0; break;
        case O_REF: o.reference = optarg; break;
        case O_TOLBOTH:
            if (positive_opt("tol", optarg, &o.rtol)) goto out;
            o.atol = o.rtol;
            break;
        case O_RTOL:
            if (positive_opt("rtol", optarg, &o.rtol)) goto out;
            break;
        case O_ATOL:
            if (positive_opt("atol", optarg, &o.atol)) goto out;
            break;
        case O_XSD: o.xsd = optarg; break;
        case O_NOXSD: o.no_xsd = 1; break;
        case 'h':
        case O_HELP:
            fputs(usage, stdout);
            status = 0;
            goto out;
        case ':': fprintf(stderr, "drumsim: option %s needs a value (drumsim help)\n", argv[optind - 1]); goto out;
        default:
            fprintf(stderr, "drumsim: unknown option '%s' (drumsim help lists the options)\n", argv[optind - 1]);
            goto out;
        }
    }
    if (optind >= argc) {
        int ssp = strcmp(cmd, "system") == 0;
        fprintf(stderr, "drumsim: %s needs %s: drumsim %s %s [options]\n", cmd, ssp ? "an SSP file" : "an FMU", cmd,
                ssp ? "FILE.ssp" : "FMU");
        goto out;
    }
    if (optind + 1 < argc) {
        fprintf(stderr, "drumsim: unexpected argument '%s' after the FMU '%s'\n", argv[optind + 1], argv[optind]);
        goto out;
    }
    o.fmu = argv[optind];
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    sigaction(SIGPIPE, &sa, NULL); /* a closed pipe (| head) stops the run cleanly */
#ifndef DS_ASAN
    fmu_archive_cleanup_on_crash(); /* sanitizers keep their own crash reports */
#endif
    if (strcmp(cmd, "validate") == 0)
        status = ds_cmd_validate(&o, stdout);
    else if (strcmp(cmd, "info") == 0)
        status = ds_cmd_info(&o, stdout);
    else if (strcmp(cmd, "run") == 0)
        status = ds_cmd_run(&o);
    else if (strcmp(cmd, "system") == 0)
        status = ds_cmd_system(&o);
    else
        status = ds_cmd_verify(&o, stdout);
out:
    ds_scene_free(&o.overrides);
    return status;
}
