/* SPDX-License-Identifier: BSD-2-Clause */
/* How exactly the FMU holds a master to its clock (fmu_clock.c says why). */
#ifndef DRUMFMU_FMU_CLOCK_H
#define DRUMFMU_FMU_CLOCK_H

/* How far fmi2DoStep's currentCommunicationPoint may lie from the FMU's time now for a step h. */
double fmu_time_tolerance(double now, double h);
/* How far past a defined stopTime a step may end. */
double fmu_stop_margin(double t_stop);

#endif
