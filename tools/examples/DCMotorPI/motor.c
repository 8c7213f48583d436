/* SPDX-License-Identifier: BSD-2-Clause */
/* motor.c: see motor.h. In each limiter mode the state obeys x' = A x + c with A fixed by
 * the parameters and c by the held inputs; over a time t, x(t) = exp(A t) x(0) + Phi(t) c with
 * Phi(t) the integral of exp(A s) over [0, t]. Both come from one exponential of the 6x6 block
 * matrix [[A, I], [0, 0]], whose top right block is Phi (Van Loan's construction). */
#include "motor.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define P(m, id) ((m)->p[MOTOR_P_##id])

const char *motor_param_check(motor_param_id id, double v)
{
    if (!isfinite(v)) return "a finite number";
    switch (id) {
    case MOTOR_P_R: return v > 0 && v <= 1e4 ? NULL : "0 < R <= 1e4 Ohm";
    case MOTOR_P_L: return v > 0 && v <= 10 ? NULL : "0 < L <= 10 H";
    case MOTOR_P_Kt: return v > 0 && v <= 1e3 ? NULL : "0 < Kt <= 1e3 N.m/A";
    case MOTOR_P_J: return v > 0 && v <= 1e6 ? NULL : "0 < J <= 1e6 kg.m2";
    case MOTOR_P_J_load: return v >= 0 && v <= 1e6 ? NULL : "0 <= J_load <= 1e6 kg.m2";
    case MOTOR_P_B: return v >= 0 && v <= 1e6 ? NULL : "0 <= B <= 1e6 N.m.s/rad";
    case MOTOR_P_Kp: return v >= 0 && v <= 1e6 ? NULL : "0 <= Kp <= 1e6 V.s/rad";
    case MOTOR_P_Ki: return v > 0 && v <= 1e8 ? NULL : "0 < Ki <= 1e8 V/rad";
    case MOTOR_P_V_max: return v > 0 && v <= 1e5 ? NULL : "0 < V_max <= 1e5 V";
    case MOTOR_P_T_aw: return v > 0 && v <= 1e4 ? NULL : "0 < T_aw <= 1e4 s";
    default: return "a known parameter";
    }
}

/* A and c of mode s (row-major A). */
static void system_of(const motor *m, int s, double a[9], double c[3])
{
    double jt = P(m, J) + P(m, J_load), L = P(m, L), kt = P(m, Kt), kp = P(m, Kp), ki = P(m, Ki);
    double r = m->w_ref, vmax = P(m, V_max), taw = P(m, T_aw);
    memset(a, 0, 9 * sizeof *a);
    a[0] = -P(m, R) / L;
    a[3] = kt / jt, a[4] = -P(m, B) / jt;
    c[1] = -m->t_load / jt;
    if (s == 0) { /* V = Kp (r - w) + Ki z */
        a[1] = (-kt - kp) / L, a[2] = ki / L;
        c[0] = kp * r / L;
        a[7] = -1;
        c[2] = r;
    } else { /* V = s V_max; z' = e + (V - v) / (Ki T_aw) */
        a[1] = -kt / L;
        c[0] = s * vmax / L;
        double g = kp / (ki * taw);
        a[7] = -1 + g, a[8] = -1 / taw;
        c[2] = r * (1 - g) + s * vmax / (ki * taw);
    }
}

/* exp(M) of an n x n matrix (n <= 6) by scaling and squaring with a Taylor series: scaled to
 * a norm below 1/2, 18 terms leave a truncation under 2^-18 / 18! (far below round-off). */
static void expm(int n, const double *mat, double *out)
{
    double norm = 0;
    for (int i = 0; i < n; i++) {
        double row = 0;
        for (int j = 0; j < n; j++) row += fabs(mat[i * n + j]);
        norm = fmax(norm, row);
    }
    int sq = 0;
    double scale = 1;
    while (norm * scale > 0.5 && sq < 200) scale *= 0.5, sq++;
    double a[36], term[36], tmp[36];
    for (int i = 0; i < n * n; i++) a[i] = mat[i] * scale;
    for (int i = 0; i < n * n; i++) out[i] = term[i] = (i / n == i % n);
    for (int k = 1; k <= 18; k++) {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int l = 0; l < n; l++) s += term[i * n + l] * a[l * n + j];
                tmp[i * n + j] = s / k;
            }
        memcpy(term, tmp, (size_t)(n * n) * sizeof *tmp);
        for (int i = 0; i < n * n; i++) out[i] += term[i];
    }
    for (int q = 0; q < sq; q++) {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int l = 0; l < n; l++) s += out[i * n + l] * out[l * n + j];
                tmp[i * n + j] = s;
            }
        memcpy(out, tmp, (size_t)(n * n) * sizeof *tmp);
    }
}

/* exp(A t) and Phi(t) of mode s, 9 numbers each, into e[0..17]. */
static void propagator(const motor *m, int s, double t, double e[18])
{
    double a[9], c[3], big[36], ex[36];
    system_of(m, s, a, c);
    memset(big, 0, sizeof big);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) big[i * 6 + j] = a[i * 3 + j] * t;
        big[i * 6 + 3 + i] = t;
    }
    expm(6, big, ex);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) e[i * 3 + j] = ex[i * 6 + j], e[9 + i * 3 + j] = ex[i * 6 + 3 + j];
}

static void apply(const motor *m, int s, const double e[18], const double x[3], double y[3])
{
    double a[9], c[3];
    system_of(m, s, a, c);
    for (int i = 0; i < 3; i++)
        y[i] = e[i * 3] * x[0] + e[i * 3 + 1] * x[1] + e[i * 3 + 2] * x[2] + e[9 + i * 3] * c[0] +
               e[9 + i * 3 + 1] * c[1] + e[9 + i * 3 + 2] * c[2];
}

static double v_of(const motor *m, const double x[3]) { return P(m, Kp) * (m->w_ref - x[1]) + P(m, Ki) * x[2]; }

double motor_v_unsat(const motor *m) { return v_of(m, m->x); }

static int mode_of(const motor *m, double v)
{
    double vmax = P(m, V_max);
    return v > vmax ? 1 : v < -vmax ? -1 : 0;
}

double motor_voltage(const motor *m)
{
    double v = v_of(m, m->x), vmax = P(m, V_max);
    return v > vmax ? vmax : v < -vmax ? -vmax : v;
}

/* How far the state is past the edge of mode s (> 0: it has left the mode). */
static double exit_margin(const motor *m, int s, const double x[3], int *to)
{
    double v = v_of(m, x), vmax = P(m, V_max);
    if (s > 0) return *to = 0, vmax - v;
    if (s < 0) return *to = 0, v + vmax;
    if (v >= 0) return *to = 1, v - vmax;
    return *to = -1, -vmax - v;
}

/* The spectral radius of mode s's A, by the growth of repeated products: the geometric mean
 * of the growth over many products converges to it for real and complex dominant pairs. */
static double spectral_radius(const motor *m, int s)
{
    double a[9], c[3], x[3] = {1, 0.7, 0.3}, sum = 0;
    system_of(m, s, a, c);
    int counted = 0;
    for (int k = 0; k < 400; k++) {
        double y[3], n = 0;
        for (int i = 0; i < 3; i++) y[i] = a[i * 3] * x[0] + a[i * 3 + 1] * x[1] + a[i * 3 + 2] * x[2];
        for (int i = 0; i < 3; i++) n += y[i] * y[i];
        n = sqrt(n);
        if (!(n > 0)) return 0;
        for (int i = 0; i < 3; i++) x[i] = y[i] / n;
        if (k >= 200) sum += log(n), counted++;
    }
    return exp(sum / counted);
}

int motor_prepare(motor *m, char *why, unsigned n)
{
    for (int id = 0; id < MOTOR_P_COUNT; id++) {
        const char *range = motor_param_check((motor_param_id)id, m->p[id]);
        if (range) {
            snprintf(why, n, "parameter %d = %g: expected %s", id, m->p[id], range);
            return -1;
        }
    }
    double rho = 0;
    for (int s = -1; s <= 1; s++) rho = fmax(rho, spectral_radius(m, s));
    /* Half the fastest time constant: between two probes the switching function, a sum of
     * exponentials and damped oscillations no faster than rho, cannot cross and re-cross. */
    m->probe = rho > 0 ? 0.5 / rho : 1.0;
    memset(m->cache_h, 0, sizeof m->cache_h);
    return 0;
}

int motor_balance(motor *m)
{
    double w = m->w_ref, i = (m->t_load + P(m, B) * w) / P(m, Kt);
    double v = P(m, R) * i + P(m, Kt) * w, vmax = P(m, V_max);
    int sat = fabs(v) > vmax;
    if (sat) v = v > 0 ? vmax : -vmax;
    m->x[0] = sat ? (v - P(m, Kt) * w) / P(m, R) : i;
    m->x[1] = w;
    m->x[2] = v / P(m, Ki);
    m->mode = 0;
    return sat;
}

/* Advances x by dt in mode *s, following the limiter across every switch it detects at the
 * end of the interval; e is the cached propagator of *s over dt, or NULL. */
static long advance(motor *m, int *s, double dt, const double *e)
{
    long switches = 0;
    double left = dt, buf[18];
    while (left > 0) {
        if (!e) propagator(m, *s, left, buf), e = buf;
        double y[3];
        int to;
        apply(m, *s, e, m->x, y);
        if (exit_margin(m, *s, y, &to) <= 0 || switches >= 64) {
            memcpy(m->x, y, sizeof y);
            return switches;
        }
        /* The switch instant: Illinois false position on the margin, which is <= 0 at 0 and
         * > 0 at left; the field is continuous there, so an error tau in the instant moves
         * the state by O(tau^2 |x''|). */
        double a = 0, b = left, fa = exit_margin(m, *s, m->x, &to), fb = exit_margin(m, *s, y, &to);
        if (fa > 0) fa = 0; /* already on the edge */
        int side = 0;
        double yb[3];
        memcpy(yb, y, sizeof y);
        for (int it = 0; it < 100 && b - a > 1e-14 * dt; it++) {
            double t = fb - fa != 0 ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
            if (!(t > a && t < b)) t = 0.5 * (a + b);
            double et[18], yt[3];
            int to2;
            propagator(m, *s, t, et);
            apply(m, *s, et, m->x, yt);
            double ft = exit_margin(m, *s, yt, &to2);
            if (ft > 0) {
                b = t, fb = ft, memcpy(yb, yt, sizeof yt);
                if (side == 1) fa *= 0.5;
                side = 1;
            } else {
                a = t, fa = ft;
                if (side == -1) fb *= 0.5;
                side = -1;
            }
        }
        memcpy(m->x, yb, sizeof yb);
        left -= b;
        *s = to;
        switches++;
        e = NULL;
    }
    return switches;
}

long motor_step(motor *m, double h)
{
    long nsub = (long)ceil(h / m->probe);
    if (nsub < 1) nsub = 1;
    if (nsub > 1000000) nsub = 1000000;
    double hs = h / (double)nsub;
    int s = mode_of(m, v_of(m, m->x));
    long switches = 0;
    /* A mode's propagator is computed when first needed for this sub-interval: a master's
     * steps t_{n+1} - t_n differ in their last bits, and only the mode in use pays for that. */
    for (long k = 0; k < nsub; k++) {
        if (m->cache_h[s + 1] != hs) propagator(m, s, hs, m->cache_e[s + 1]), m->cache_h[s + 1] = hs;
        switches += advance(m, &s, hs, m->cache_e[s + 1]);
    }
    m->mode = s;
    m->switches += switches;
    return switches;
}
