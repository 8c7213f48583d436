/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_study.h: the model with a CVODE variant of the work-precision study (docs/accuracy.md).
 * Variants: 0 the product's set-up (BDF, banded LU from both ends, mirror exact), 1 the same
 * with theta's rank-one coupling in the Newton matrix (Sherman-Morrison), 2 BDF with GMRES
 * preconditioned by the band, 3 Adams with fixed-point iteration, 4 the band LU in natural
 * order. They matter only while CVODE integrates (solver = cvode, or auto in continuous
 * flow). Linked by tools/bench, not by the FMU. */
#ifndef DRUMFMU_DRUM_STUDY_H
#define DRUMFMU_DRUM_STUDY_H

#include "drum.h"

/* As drum_create; NULL, logged, for an unknown variant. */
drum *drum_study_create(const double p[DRUM_P_COUNT], int variant, double t0, drum_logger log, void *log_ctx);

#endif
