/* criteria.h: motion criteria of a moored ship (issue 17, point 2): the PIANC (1995) table
 * (data/pianc_1995_motion_criteria.csv, embedded in the program at build time) and the
 * user's limits.  Each limit keeps the definition its source gives: peak-to-peak or single
 * (zero-to-peak) amplitude. */
#ifndef LW_CRITERIA_H
#define LW_CRITERIA_H

#include "lw_error.h"

/* the terminal's mode order (terminal.h): 1 surge .. 6 yaw */
enum { LW_DT_SURGE = 0, LW_DT_SWAY, LW_DT_HEAVE, LW_DT_ROLL, LW_DT_PITCH, LW_DT_YAW,
       LW_DT_N_MOTIONS };
extern const char *const lw_dt_motion_names[LW_DT_N_MOTIONS]; /* surge .. yaw */

typedef struct lw_motion_criteria {
    char source[160];                   /* "PIANC 1995 gas_carrier loading_arms", "user" */
    int has[LW_DT_N_MOTIONS];
    double limit[LW_DT_N_MOTIONS];      /* m or deg */
    int peak_to_peak[LW_DT_N_MOTIONS];  /* 1 peak-to-peak, 0 single amplitude */
    int user[LW_DT_N_MOTIONS];          /* 1: the limit came from the case */
} lw_motion_criteria;

/* The text of data/pianc_1995_motion_criteria.csv (generated at build time). */
extern const char lw_pianc_1995_table[];

/* The row of ship_type in a criteria table text (the data file's format): LW_EINVAL naming
 * the types it has when ship_type is not there.  name is the table's name for messages. */
int lw_motion_criteria_from_table(const char *text, const char *name, const char *ship_type,
                                  lw_motion_criteria *out, lw_error *err);

#endif
