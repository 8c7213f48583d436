/* SPDX-License-Identifier: BSD-2-Clause */
/* progress.h: a progress bar on stderr, drawn only when stderr is a terminal and the run has
 * lasted more than a second; otherwise nothing is written. */
#ifndef DRUMSIM_PROGRESS_H
#define DRUMSIM_PROGRESS_H

typedef struct {
    int enabled; /* asked for and stderr is a terminal */
    double start, last;
    int drawn;
} ds_progress;

double ds_now(void); /* monotonic seconds */
void ds_progress_begin(ds_progress *p, int wanted);
void ds_progress_update(ds_progress *p, double fraction, double t, double tstop);
void ds_progress_end(ds_progress *p); /* erases the bar if one was drawn */

#endif
