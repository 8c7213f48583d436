/* SPDX-License-Identifier: BSD-2-Clause */
/* cmd_steady.c: `drumsim steady`, tables of the steady TSS angle theta(Q) for a list of drum
 * widths (src/drum_tss.c; docs/model.md, "The steady TSS model"), and the report's Fig. 9
 * collapse, theta against Q / W^(5/2). It needs no FMU: it is the one command that links the
 * model's own code, and it takes every parameter's default from the model (the defaults of
 * modelDescription.xml, which a test holds the model's table to). */
#include "commands.h"
#include "drum_tss.h"
#include "numparse.h"
#include "units.h"
#include "util.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char steady_usage[] =
    "usage: drumsim steady [options]\n"
    "  --width LIST            drum widths, comma-separated, a unit may follow each (default 17,31,56,110,205mm)\n"
    "  --flux LIST|A:B:N       fluxes Q = Omega R^2 / 2 (m2/s, or with mm2/s), a list or N log-spaced from A to B\n"
    "                          (default 1e-6:1e-2:41)\n"
    "  --collapse LIST|A:B:N   instead of --flux: values of Q / W^(5/2) [m^-1/2 s^-1] (Fig. 9's abscissa);\n"
    "                          each width gets the fluxes Q = value W^(5/2)\n"
    "  --angle WHICH           mean-slope (eq. 41), least-squares, or both (default both)\n"
    "  --closure WHICH         full (q of eq. 57, default) or low-flux (eq. 66, the inertial model's)\n"
    "  --set NAME=VALUE        a model parameter (R=69mm, theta1=24.5deg, mu_w=0.2)\n"
    "  --output-file CSV       where the table goes (default standard output)\n"
    "  --profile N             instead of the table: the solution for one width and one flux on N + 1\n"
    "                          points across the drum: x, s, h, Y, D, u at the surface, theta\n"
    "                          (one --angle, default mean-slope: the report's)\n"
    "  --display               W in mm, Q in mm2/s, Q/W^(5/2) in mm^-1/2 s^-1, theta in deg\n"
    "                          (--profile: x, h, Y, D in mm, u in mm/s)\n"
    "One row per width and flux: W, Q, Q_W52 = Q / W^(5/2), Omega, then theta and C for each angle.\n"
    "A width or flux without a steady solution (C >= 2/15, report eq. 59) is an error (exit 2).\n";

/* The unit a value may carry, and its factor to SI. */
typedef struct {
    const char *unit;
    double factor;
} unit_factor;

static const unit_factor LENGTH[] = {{"m", 1.0}, {"mm", 1e-3}, {NULL, 0}};
static const unit_factor ANGLE[] = {{"rad", 1.0}, {"deg", M_PI / 180.0}, {NULL, 0}};
static const unit_factor FLUX[] = {{"m2/s", 1.0}, {"mm2/s", 1e-6}, {NULL, 0}};
static const unit_factor ACCEL[] = {{"m/s2", 1.0}, {NULL, 0}};
static const unit_factor DENSITY[] = {{"kg/m3", 1.0}, {NULL, 0}};
static const unit_factor SPEED[] = {{"m/s", 1.0}, {NULL, 0}};
static const unit_factor NONE[] = {{NULL, 0}};

static const unit_factor *param_units(int id)
{
    switch (id) {
    case DRUM_P_R:
    case DRUM_P_W:
    case DRUM_P_d: return LENGTH;
    case DRUM_P_theta1:
    case DRUM_P_theta2:
    case DRUM_P_theta_start:
    case DRUM_P_theta_0: return ANGLE;
    case DRUM_P_g: return ACCEL;
    case DRUM_P_rho_b: return DENSITY;
    case DRUM_P_u_reg: return SPEED;
    default: return NONE;
    }
}

/* A number with an optional unit among units; SI out. */
static int parse_value(const char *what, const char *s, const unit_factor *units, double *out, char *err)
{
    ds_quantity q;
    char why[DS_ERRLEN];
    if (ds_parse_quantity(s, &q, why)) return ds_fail(err, "%s: %s", what, why);
    if (!q.unit[0]) {
        *out = q.num;
        return 0;
    }
    for (const unit_factor *u = units; u->unit; u++)
        if (strcmp(u->unit, q.unit) == 0) {
            *out = q.num * u->factor;
            return 0;
        }
    char list[128] = "";
    for (const unit_factor *u = units; u->unit; u++) {
        strncat(list, list[0] ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, u->unit, sizeof list - strlen(list) - 1);
    }
    return ds_fail(err, "%s: '%s' has the unit '%s', expected %s", what, ds_clip(s, 40), q.unit,
                   list[0] ? list : "no unit");
}

typedef struct {
    double *v;
    size_t n, cap;
} dlist;

/* "a,b,c" or "A:B:N" (N log-spaced values from A to B, both > 0; N >= 2) */
static int parse_list(const char *what, const char *arg, const unit_factor *units, dlist *out, char *err)
{
    out->n = 0;
    const char *colon = strchr(arg, ':');
    if (colon) {
        const char *colon2 = strchr(colon + 1, ':');
        if (!colon2) return ds_fail(err, "%s '%s': expected A:B:N, like 1e-6:1e-2:41", what, ds_clip(arg, 60));
        char *a = ds_strndup(arg, (size_t)(colon - arg)), *b = ds_strndup(colon + 1, (size_t)(colon2 - colon - 1));
        double lo, hi;
        long n;
        int bad = parse_value(what, a, units, &lo, err) || parse_value(what, b, units, &hi, err);
        free(a);
        free(b);
        if (bad) return -1;
        if (ds_parse_long(colon2 + 1, &n) || n < 2 || n > 100000)
            return ds_fail(err, "%s '%s': N = '%s' must be a whole number in [2, 100000]", what, ds_clip(arg, 60),
                           ds_clip(colon2 + 1, 20));
        if (!(lo > 0 && hi > 0))
            return ds_fail(err, "%s '%s': a log-spaced range needs A > 0 and B > 0", what, ds_clip(arg, 60));
        for (long i = 0; i < n; i++) *DS_PUSH(out->v, out->n, out->cap) = lo * pow(hi / lo, (double)i / (n - 1));
        return 0;
    }
    const char *p = arg;
    for (;;) {
        const char *comma = strchr(p, ',');
        char *tok = comma ? ds_strndup(p, (size_t)(comma - p)) : ds_strdup(p);
        double v;
        const int bad = parse_value(what, tok, units, &v, err);
        free(tok);
        if (bad) return -1;
        *DS_PUSH(out->v, out->n, out->cap) = v;
        if (!comma) break;
        p = comma + 1;
    }
    return 0;
}

static int set_param(double p[DRUM_P_COUNT], const char *arg, char *err)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg) return ds_fail(err, "--set '%s': expected NAME=VALUE, like R=69mm", ds_clip(arg, 60));
    const drum_param_info *info = drum_param_table();
    for (int i = 0; i < DRUM_P_COUNT; i++)
        if (strlen(info[i].name) == (size_t)(eq - arg) && strncmp(info[i].name, arg, (size_t)(eq - arg)) == 0) {
            char what[64];
            snprintf(what, sizeof what, "--set %s", info[i].name);
            if (parse_value(what, eq + 1, param_units(i), &p[i], err)) return -1;
            char why[512];
            if (drum_param_check_one((drum_param_id)i, p[i], why, sizeof why) != DRUM_OK)
                return ds_fail(err, "--set: %s", why);
            return 0;
        }
    return ds_fail(err, "--set '%s': no model parameter named '%.*s'", ds_clip(arg, 60), (int)(eq - arg), arg);
}

/* One solution on n + 1 points across the drum; 0, or 2 with err. */
static int write_profile(const double *p0, double W, double Q, drum_tss_angle angle, drum_tss_closure closure, long n,
                         int display, const char *out_path, char *err)
{
    double p[DRUM_P_COUNT];
    memcpy(p, p0, sizeof p);
    p[DRUM_P_W] = W;
    const double R = p[DRUM_P_R], omega = 2.0 * Q / (R * R);
    drum_tss t;
    char why[1024];
    if (drum_params_check(p, why, sizeof why) == DRUM_ERROR) return ds_fail(err, "W = %g m: %s", W, why), 2;
    if (drum_tss_solve(&t, p, omega, angle, closure, why, sizeof why) != DRUM_OK)
        return ds_fail(err, "W = %g m: %s", W, why), 2;
    double *rows = ds_calloc((size_t)n + 1, 6 * sizeof *rows);
    for (long i = 0; i <= n; i++) {
        /* the end points exactly at the walls */
        const double x = i == n ? R : (i == 0 ? -R : R * (2.0 * i - n) / n);
        double *r = rows + 6 * i;
        r[0] = x, r[1] = drum_tss_s(&t, x), r[2] = drum_tss_h(&t, x), r[3] = drum_tss_Y(&t, x);
        r[4] = drum_tss_D(&t, x), r[5] = drum_tss_u(&t, x, r[2]);
    }
    FILE *out = out_path ? fopen(out_path, "w") : stdout;
    if (!out) {
        free(rows);
        return ds_fail(err, "--output-file %s: cannot open for writing", ds_clip(out_path, 200)), 2;
    }
    const double k = display ? 1e3 : 1.0, k_th = display ? 180.0 / M_PI : 1.0;
    fprintf(out,
            display ? "x [mm],s,h [mm],Y [mm],D [mm],u_surface [mm/s],theta [deg]\n" : "x,s,h,Y,D,u_surface,theta\n");
    for (long i = 0; i <= n; i++) {
        const double *r = rows + 6 * i;
        fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r[0] * k, r[1], r[2] * k, r[3] * k, r[4] * k,
                r[5] * k, t.theta * k_th);
    }
    free(rows);
    const int bad = fflush(out) != 0 || ferror(out);
    if (out != stdout) fclose(out);
    if (bad) return ds_fail(err, "writing %s failed", out_path ? ds_clip(out_path, 200) : "standard output"), 2;
    return 0;
}

enum { S_WIDTH = 300, S_FLUX, S_COLLAPSE, S_ANGLE, S_CLOSURE, S_SET, S_OUT, S_DISPLAY, S_PROFILE, S_HELP };

static const struct option steady_opts[] = {
    {"width", required_argument, 0, S_WIDTH},
    {"flux", required_argument, 0, S_FLUX},
    {"collapse", required_argument, 0, S_COLLAPSE},
    {"angle", required_argument, 0, S_ANGLE},
    {"closure", required_argument, 0, S_CLOSURE},
    {"set", required_argument, 0, S_SET},
    {"output-file", required_argument, 0, S_OUT},
    {"display", no_argument, 0, S_DISPLAY},
    {"profile", required_argument, 0, S_PROFILE},
    {"help", no_argument, 0, S_HELP},
    {0, 0, 0, 0},
};

int ds_cmd_steady(int argc, char **argv)
{
    double p[DRUM_P_COUNT];
    drum_params_default(p);
    dlist widths = {0}, values = {0};
    int collapse = 0, display = 0, angles = 3, angle_given = 0, status = 2,
        c; /* angles: bit 0 mean slope, bit 1 least squares */
    long profile = 0;
    drum_tss_closure closure = DRUM_TSS_FULL;
    const char *out_path = NULL;
    char err[DS_ERRLEN];
    double *rows = NULL;
    FILE *out = NULL;
    parse_list("--width", "17mm,31mm,56mm,110mm,205mm", LENGTH, &widths, err);
    parse_list("--flux", "1e-6:1e-2:41", FLUX, &values, err);
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":h", steady_opts, NULL)) != -1) {
        switch (c) {
        case S_WIDTH:
            if (parse_list("--width", optarg, LENGTH, &widths, err)) goto fail;
            break;
        case S_FLUX:
            if (parse_list("--flux", optarg, FLUX, &values, err)) goto fail;
            collapse = 0;
            break;
        case S_COLLAPSE:
            if (parse_list("--collapse", optarg, NONE, &values, err)) goto fail;
            collapse = 1;
            break;
        case S_ANGLE:
            if (strcmp(optarg, "mean-slope") == 0)
                angles = 1;
            else if (strcmp(optarg, "least-squares") == 0)
                angles = 2;
            else if (strcmp(optarg, "both") == 0)
                angles = 3;
            else {
                ds_fail(err, "--angle '%s': expected mean-slope, least-squares or both", ds_clip(optarg, 40));
                goto fail;
            }
            angle_given = 1;
            break;
        case S_PROFILE:
            if (ds_parse_long(optarg, &profile) || profile < 2 || profile > 1000000) {
                ds_fail(err, "--profile '%s': expected a whole number of intervals in [2, 1000000]",
                        ds_clip(optarg, 40));
                goto fail;
            }
            break;
        case S_CLOSURE:
            if (strcmp(optarg, "full") == 0)
                closure = DRUM_TSS_FULL;
            else if (strcmp(optarg, "low-flux") == 0)
                closure = DRUM_TSS_LOW_FLUX;
            else {
                ds_fail(err, "--closure '%s': expected full or low-flux", ds_clip(optarg, 40));
                goto fail;
            }
            break;
        case S_SET:
            if (set_param(p, optarg, err)) goto fail;
            break;
        case S_OUT: out_path = optarg; break;
        case S_DISPLAY: display = 1; break;
        case 'h':
        case S_HELP:
            fputs(steady_usage, stdout);
            status = 0;
            goto done;
        case ':': ds_fail(err, "option %s needs a value (drumsim steady --help)", argv[optind - 1]); goto fail;
        default: ds_fail(err, "unknown option '%s' (drumsim steady --help lists them)", argv[optind - 1]); goto fail;
        }
    }
    if (optind < argc) {
        ds_fail(err, "unexpected argument '%s': steady takes options only (drumsim steady --help)", argv[optind]);
        goto fail;
    }
    for (size_t i = 0; i < widths.n; i++)
        if (!(widths.v[i] > 0)) {
            ds_fail(err, "--width: W = %g m must be positive", widths.v[i]);
            goto fail;
        }
    for (size_t i = 0; i < values.n; i++)
        if (!(values.v[i] >= 0)) {
            ds_fail(err, "%s: %g must be >= 0", collapse ? "--collapse" : "--flux", values.v[i]);
            goto fail;
        }
    if (profile) {
        if (!angle_given) angles = 1;
        if (angles == 3 || widths.n != 1 || values.n != 1 || collapse) {
            ds_fail(err,
                    "--profile needs one --width, one --flux and one --angle (mean-slope or least-squares); "
                    "got %zu width(s), %zu flux(es)%s%s",
                    widths.n, values.n, angles == 3 ? ", both angles" : "", collapse ? ", --collapse" : "");
            goto fail;
        }
        status = write_profile(p, widths.v[0], values.v[0], angles == 1 ? DRUM_TSS_MEAN_SLOPE : DRUM_TSS_LEAST_SQUARES,
                               closure, profile, display, out_path, err);
        if (status) goto fail;
        goto done;
    }
    /* Everything is solved before anything is written: an error leaves no partial table. */
    const size_t nrow = widths.n * values.n, ncol = 8;
    rows = ds_calloc(nrow ? nrow : 1, ncol * sizeof *rows);
    const double R = p[DRUM_P_R];
    for (size_t wi = 0; wi < widths.n; wi++) {
        double pw[DRUM_P_COUNT];
        memcpy(pw, p, sizeof pw);
        pw[DRUM_P_W] = widths.v[wi];
        char why[1024];
        if (drum_params_check(pw, why, sizeof why) == DRUM_ERROR) {
            ds_fail(err, "W = %g m: %s", widths.v[wi], why);
            goto fail;
        }
        const double w52 = pow(widths.v[wi], 2.5);
        for (size_t qi = 0; qi < values.n; qi++) {
            double *r = rows + (wi * values.n + qi) * ncol;
            const double Q = collapse ? values.v[qi] * w52 : values.v[qi];
            const double omega = 2.0 * Q / (R * R); /* Q = Omega R^2 / 2 (eq. 62 at x = 0) */
            r[0] = widths.v[wi], r[1] = Q, r[2] = Q / w52, r[3] = omega;
            for (int a = 0; a < 2; a++) {
                if (!(angles & (1 << a))) continue;
                drum_tss t;
                if (drum_tss_solve(&t, pw, omega, (drum_tss_angle)a, closure, why, sizeof why) != DRUM_OK) {
                    ds_fail(err, "W = %g m: %s", widths.v[wi], why);
                    goto fail;
                }
                r[4 + 2 * a] = t.theta;
                r[5 + 2 * a] = t.C;
            }
        }
    }
    out = out_path ? fopen(out_path, "w") : stdout;
    if (!out) {
        ds_fail(err, "--output-file %s: cannot open for writing", ds_clip(out_path, 200));
        goto fail;
    }
    const double k_len = display ? 1e3 : 1.0, k_q = display ? 1e6 : 1.0, k_x = display ? 1e6 / pow(1e3, 2.5) : 1.0;
    const double k_th = display ? 180.0 / M_PI : 1.0;
    fprintf(out, display ? "W [mm],Q [mm2/s],Q_W52 [mm^-1/2 s^-1],Omega [rad/s]" : "W,Q,Q_W52,Omega");
    if (angles & 1) fprintf(out, display ? ",theta_mean_slope [deg],C_mean_slope" : ",theta_mean_slope,C_mean_slope");
    if (angles & 2)
        fprintf(out, display ? ",theta_least_squares [deg],C_least_squares" : ",theta_least_squares,C_least_squares");
    fputc('\n', out);
    for (size_t i = 0; i < nrow; i++) {
        const double *r = rows + i * ncol;
        fprintf(out, "%.17g,%.17g,%.17g,%.17g", r[0] * k_len, r[1] * k_q, r[2] * k_x, r[3]);
        for (int a = 0; a < 2; a++)
            if (angles & (1 << a)) fprintf(out, ",%.17g,%.17g", r[4 + 2 * a] * k_th, r[5 + 2 * a]);
        fputc('\n', out);
    }
    if (fflush(out) != 0 || ferror(out)) {
        ds_fail(err, "writing %s failed", out_path ? ds_clip(out_path, 200) : "standard output");
        goto fail;
    }
    status = 0;
    goto done;
fail:
    fprintf(stderr, "drumsim: steady: %s\n", err);
    status = 2;
done:
    if (out && out != stdout) fclose(out);
    free(rows);
    free(widths.v);
    free(values.v);
    return status;
}
