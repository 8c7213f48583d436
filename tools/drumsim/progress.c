/* SPDX-License-Identifier: BSD-2-Clause */
/* progress.c: see progress.h. */
#include "progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

double ds_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void ds_progress_begin(ds_progress *p, int wanted)
{
    p->enabled = wanted && isatty(STDERR_FILENO);
    p->start = p->last = p->enabled ? ds_now() : 0;
    p->drawn = 0;
}

void ds_progress_update(ds_progress *p, double fraction, double t, double tstop)
{
    if (!p->enabled) return;
    double now = ds_now();
    if (now - p->start < 1.0 || now - p->last < 0.1) return;
    p->last = now;
    int width = 30, filled = (int)(fraction * width + 0.5);
    if (filled > width) filled = width;
    if (filled < 0) filled = 0;
    char bar[32];
    for (int i = 0; i < width; i++) bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    double eta = fraction > 0 ? (now - p->start) * (1 - fraction) / fraction : 0;
    fprintf(stderr, "\r[%s] %3.0f%%  t = %.6g / %.6g s  %.0f s left ", bar, 100 * fraction, t, tstop, eta);
    fflush(stderr);
    p->drawn = 1;
}

void ds_progress_end(ds_progress *p)
{
    if (p->drawn) {
        fprintf(stderr, "\r\033[K");
        fflush(stderr);
    }
    p->drawn = 0;
}
