/* drift_run.h: the mooring-design part of a motion run (issue 13): the mean wave drift per
 * frequency (far and near field), in the case's sea state the mean and slow drift, the offset
 * equilibrium under drift, current and wind, the mooring linearised there and the design line
 * loads.  Glue between the case, the hydrodynamic solver, the motion system and the modules
 * drift.h, slow_drift.h, offset.h, line_loads.h. */
#ifndef LW_DRIFT_RUN_H
#define LW_DRIFT_RUN_H

#include <complex.h>

#include "line_loads.h"
#include "motion_run.h"
#include "offset.h"
#include "slow_drift.h"

#define LW_DRIFT_MAX_NOTES 8

typedef struct lw_drift_run {
    int near_field;            /* 1: near-field drift (FEM body field) available */
    int has_sea;               /* the irregular-sea part was computed */
    lw_slow_drift slow;        /* mean drift (whole structure) and LF sway at the offset */
    double current_force;      /* steady current drag, whole structure, N */
    double wind_force;         /* steady wind, whole structure, N */
    double external[3];        /* all steady loads: sway N, heave N, roll N m */
    int has_offset;
    lw_offset_result offset;   /* under all steady loads */
    double still_xi[3];        /* still-water equilibrium (no environment) */
    int n_lines;
    lw_line_load loads[LW_MOTION_MAX_LINES];
    double anchor_uplift[LW_MOTION_MAX_LINES]; /* at the offset, ONE line, N */
    int n_table;               /* frequencies of the irregular-sea table */
    int offset_passes;         /* passes of the drift / offset / relinearisation fixed point */
    int offset_settled;        /* 1: the last pass moved the offset by less than its tolerance */
    double offset_change[3];   /* the last pass's change of the offset (m, m, rad) */
    int linearised_at_offset;  /* 1: the run's first-order analysis (rao.csv, statistics)
                                * uses the mooring linearised at the offset */
    double linearised_xi[3];   /* that offset (m, m, rad; 0 at rest) */
    int n_rao;
    struct lw_drift_form *rao_forms; /* near-field quadratic form per RAO frequency (or NULL) */
    double *rao_fixed_sway;    /* fixed-body far-field sway drift per m, per RAO frequency */
    /* drift.qtf: full: the slow drift from the QTF's quadratic part (qtf.h) on the table */
    int qtf_full;
    lw_slow_drift slow_newman; /* Newman's slow drift at the offset, for comparison (full) */
    struct lw_qtf_body *qtf_moored, *qtf_fixed; /* first-order states per table frequency */
    double complex *qtf_sway;  /* n_table^2: moored sway T(w_i, w_j), whole structure N/m^2 */
    double qtf_diag_far_rel;   /* max |T_ii - far-field D_i| / max |D| over the table */
    int n_notes;
    char notes[LW_DRIFT_MAX_NOTES][400]; /* validity warnings (screen) */
} lw_drift_run;

/* After the run's first-order analysis at rest: the drift per RAO frequency (kept as forms),
 * with a sea state the table, the offset equilibrium (a fixed point with the motions, see
 * drift_run.c), the slow drift and the line loads; r->drift is allocated. */
int lw_drift_run_compute(const lw_case *c, lw_motion_run *r, lw_error *err);
/* The mooring linearised at the offset, for the run's final first-order analysis: returns 1
 * and fills mm (and marks d as linearised there) when an offset was solved, else 0. */
int lw_drift_run_offset_mooring(const lw_case *c, lw_drift_run *d, lw_mooring_matrices *mm);
/* After the final first-order analysis: r->points[].drift_* and linearised_at from its
 * motions, and the statistics rows. */
int lw_drift_run_finish(const lw_case *c, lw_motion_run *r, lw_error *err);
void lw_drift_run_free(lw_drift_run **d);
/* line_loads.csv (with mooring lines and a sea state); qtf.csv with drift.qtf: full */
int lw_drift_run_write(const lw_motion_run *r, const char *dir, lw_error *err);
/* the tables for a person: lw_drift_run_print, src/cli/motion_print.h */

#endif
