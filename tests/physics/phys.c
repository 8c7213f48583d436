/* SPDX-License-Identifier: BSD-2-Clause */
#include "phys.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int phys_load(fmu_api *api, int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s path/to/RotatingDrum.so\n", argv[0]);
        return 2;
    }
    return fmu_api_load(api, argv[1]) ? 2 : 0;
}

int phys_open(phys_inst *s, fmu_api *api, const char *name, ...)
{
    memset(s, 0, sizeof *s);
    s->api = api;
    test_log_init(&s->log, name);
    /* the callbacks struct must outlive the instance: keep it with the instance */
    static fmi2CallbackFunctions cbs[16];
    static int ncb;
    if (ncb == 16) abort();
    fmi2CallbackFunctions *cb = &cbs[ncb++];
    const fmi2CallbackFunctions tmp = TEST_CALLBACKS(&s->log);
    memcpy(cb, &tmp, sizeof tmp);
    s->c = test_init_mode(api, name, cb);
    if (!s->c) return 1;
    va_list ap;
    va_start(ap, name);
    for (const char *n; (n = va_arg(ap, const char *)) != NULL;) {
        const double v = va_arg(ap, double);
        fmi2Status st = test_set(api, s->c, n, v);
        CHECK_MSG(st == fmi2OK, "setting %s = %g returned %d: %s", n, v, (int)st, s->log.last);
    }
    va_end(ap);
    fmi2Status st = api->ExitInitializationMode(s->c);
    CHECK_MSG(st == fmi2OK, "fmi2ExitInitializationMode returned %d: %s", (int)st, s->log.last);
    return st != fmi2OK;
}

void phys_close(phys_inst *s)
{
    if (!s->c) return;
    CHECK_MSG(s->log.errors == 0 && s->log.bad_calls == 0, "%s logged %d errors: %s", s->log.expect_name, s->log.errors,
              s->log.last);
    s->api->Terminate(s->c);
    s->api->FreeInstance(s->c);
    s->c = NULL;
}

int phys_step(phys_inst *s, double h)
{
    fmi2Status st = s->api->DoStep(s->c, s->t, h, fmi2True);
    if (st != fmi2OK) {
        if (!s->failed)
            fprintf(stderr, "%s: fmi2DoStep(%.17g, %g) returned %d: %s\n", s->log.expect_name, s->t, h, (int)st,
                    s->log.last);
        s->failed = 1;
        test_failures++;
        return 1;
    }
    s->t = s->t + h;
    return 0;
}

void phys_set_omega(phys_inst *s, double omega)
{
    static fmi2ValueReference vr;
    static int have;
    if (!have) vr = test_vr("Omega"), have = 1;
    CHECK(s->api->SetReal(s->c, &vr, 1, &omega) == fmi2OK);
}

enum { NR = 9, NI = 4 };
static const char *const real_names[NR] = {"theta", "flux", "torque", "theta_dot", "theta_stop",
                                           "depth", "mass", "moment", "Omega"};
static const char *const int_names[NI] = {"avalanches", "steps", "rhs_evals", "jac_evals"};

void phys_read(phys_inst *s, phys_out *y)
{
    static fmi2ValueReference rv[NR], iv[NI], bv;
    static int have;
    if (!have) {
        for (int i = 0; i < NR; i++) rv[i] = test_vr(real_names[i]);
        for (int i = 0; i < NI; i++) iv[i] = test_vr(int_names[i]);
        bv = test_vr("flowing");
        have = 1;
    }
    fmi2Real r[NR];
    fmi2Integer n[NI];
    fmi2Boolean b = 0;
    CHECK(s->api->GetReal(s->c, rv, NR, r) == fmi2OK);
    CHECK(s->api->GetInteger(s->c, iv, NI, n) == fmi2OK);
    CHECK(s->api->GetBoolean(s->c, &bv, 1, &b) == fmi2OK);
    y->theta = r[0], y->flux = r[1], y->torque = r[2], y->theta_dot = r[3], y->theta_stop = r[4];
    y->depth = r[5], y->mass = r[6], y->moment = r[7], y->omega = r[8];
    y->avalanches = n[0], y->steps = n[1], y->rhs_evals = n[2], y->jac_evals = n[3];
    y->flowing = b != fmi2False;
}

double phys_param(phys_inst *s, const char *name) { return test_get(s->api, s->c, name); }

double phys_wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void phys_track_init(phys_track *tr, double omega, double theta_start, double t0, double theta0)
{
    memset(tr, 0, sizeof *tr);
    tr->omega = omega;
    tr->theta_rel = omega > 0.0 ? theta_start : -theta_start;
    tr->consistent = 1;
    tr->t_prev = t0;
    tr->theta_prev = theta0;
}

void phys_track_point(phys_track *tr, double t, const phys_out *y)
{
    if (y->avalanches != tr->aval) {
        const long k = y->avalanches;
        /* one release per communication step, from rest */
        if (k != tr->aval + 1 || tr->flowing || k > PHYS_MAX_AVAL) {
            tr->consistent = 0;
        } else {
            tr->t_rel[k] = tr->t_prev + (tr->theta_rel - tr->theta_prev) / tr->omega;
            /* the release lies in this step */
            if (!(tr->t_rel[k] > tr->t_prev - 1e-12 && tr->t_rel[k] <= t + 1e-12)) tr->consistent = 0;
        }
        tr->aval = k;
    }
    if (tr->flowing && !y->flowing && tr->aval >= 1 && tr->aval <= PHYS_MAX_AVAL) {
        tr->theta_stop[tr->aval] = y->theta_stop;
        tr->t_stop[tr->aval] = t - (y->theta - y->theta_stop) / tr->omega;
    }
    tr->flowing = y->flowing;
    tr->t_prev = t;
    tr->theta_prev = y->theta;
}

void phys_twin_init(phys_twin *tw, double rtol, int N, double sign)
{
    memset(tw, 0, sizeof *tw);
    tw->rtol = rtol;
    tw->N = N;
    tw->sign = sign;
}

double phys_twin_tol(const phys_twin *tw, double theta)
{
    /* no grid read (N <= 0): a zero tolerance fails the comparisons rather than passing them all */
    return tw->N > 0 ? 10.0 * tw->rtol * (fabs(theta) + 3.0 / tw->N) : 0.0;
}

void phys_twin_point(phys_twin *tw, double t, const phys_out *a, const phys_track *ta, const phys_out *b,
                     const phys_track *tb)
{
    const double s = tw->sign;
    tw->points++;
    if (a->avalanches != b->avalanches || a->flowing != b->flowing) {
        if (tw->discrete_mismatch++ < 5)
            fprintf(stderr, "t = %.3f: avalanches %ld / %ld, flowing %d / %d\n", t, a->avalanches, b->avalanches,
                    a->flowing, b->flowing);
        return;
    }
    const double d = fabs(b->theta - s * a->theta);
    const double tol = phys_twin_tol(tw, a->theta);
    double dt = 0.0;
    const long k = a->avalanches;
    if (k >= 1 && k <= PHYS_MAX_AVAL) dt = fabs(tb->t_rel[k] - ta->t_rel[k]);
    if (dt > tw->max_dt) tw->max_dt = dt;
    const double rate = (a->flowing || b->flowing) ? fmax(fabs(a->theta_dot), fabs(b->theta_dot)) : 0.0;
    if (d > tw->max_diff) tw->max_diff = d, tw->t_max_diff = t;
    if (!a->flowing && !b->flowing && d > tw->max_rest_diff) tw->max_rest_diff = d;
    if (d / tol > tw->worst_plain) tw->worst_plain = d / tol, tw->t_worst_plain = t;
    const double r = d / (tol + dt * rate);
    if (r > tw->worst_shift) tw->worst_shift = r, tw->t_worst_shift = t;
}
