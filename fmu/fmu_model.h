/* SPDX-License-Identifier: BSD-2-Clause */
/* The instance's hold on the drum model: built from the parameters the host set, rebuilt when
 * they change during initialization mode, handed the inputs. */
#ifndef DRUMFMU_FMU_MODEL_H
#define DRUMFMU_FMU_MODEL_H

#include "fmi2.h"

struct fmu;

/* The model for the current parameters: created on first use and re-created when a
 * parameter changed since (initialization mode). fmi2Error, logged, when it cannot be built:
 * drum_create checks the parameters as a set and logs why it refuses them. */
fmi2Status fmu_model_ready(struct fmu *s);
void fmu_model_drop(struct fmu *s);
/* Hands the instance's input values to the model, if it has one. */
fmi2Status fmu_model_apply_inputs(struct fmu *s);
/* The FMU's time: the model's, or the start time before there is a model. */
double fmu_time(const struct fmu *s);

#endif
