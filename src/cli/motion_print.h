/* motion_print.h: the tables of a motion run for a person (stdout) and its warnings
 * (stderr): the CLI half of the pipeline's motion run (motion_run.h). */
#ifndef LW_MOTION_PRINT_H
#define LW_MOTION_PRINT_H

#include "motion_run.h"

void lw_motion_run_print(const lw_case *c, const lw_motion_run *r);
/* The run's warnings on stderr (callers print them even with -q). */
void lw_motion_run_print_warnings(const lw_motion_run *r, int skip_static_lines);
/* The drift part of the run (drift_run.h): mean and slow drift, offset, line loads. */
void lw_drift_run_print(const lw_case *c, const lw_motion_run *r);

#endif
