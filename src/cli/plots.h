/* plots.h: the plots and summary.md parts of the motion and hydro analyses, for `motion`,
 * `run`, `hydro` and `compare` on any case: the scripts are built from the run's own
 * columns (its line count, its natural frequencies), never from the seed's layout. */
#ifndef LW_PLOTS_H
#define LW_PLOTS_H

#include "motion_run.h"
#include "summary.h"

/* One plot into DIR/png_name: drawn, or a warning on stderr and in the summary (never
 * silent, never fatal).  *no_gnuplot is set after the first "not installed" so the
 * message is given once per command.  1 when drawn. */
int lw_plot_one(const char *command, const char *dir, const char *png_name, const char *script,
                lw_summary *s, int *no_gnuplot);

/* Plots drawn together: queued (the script copied), then drawn by gnuplot processes two at a
 * time on the two cores -- each plot its own process, as lw_plot_one -- with the summary
 * entries and warnings given afterwards in queue order, as lw_plot_one would give them. */
#define LW_PLOT_BATCH_MAX 16
typedef struct lw_plot_batch {
    int n;
    char png[LW_PLOT_BATCH_MAX][64];
    char *script[LW_PLOT_BATCH_MAX];
} lw_plot_batch;
/* Queue one plot; when the queue is full or the copy fails it is drawn at once instead. */
void lw_plot_batch_add(lw_plot_batch *b, const char *command, const char *dir,
                       const char *png_name, const char *script, lw_summary *s, int *no_gnuplot);
/* Draw the queued plots and empty the queue; the number drawn. */
int lw_plot_batch_draw(lw_plot_batch *b, const char *command, const char *dir, lw_summary *s,
                       int *no_gnuplot);

/* rao_sway.png, rao_heave.png, rao_roll.png (rad/m and deg/m), kt_kr_frequency.png,
 * kt_kr_period.png, tension_rao.png (with lines), response_spectra.png (with a sea state),
 * from DIR/rao.csv and DIR/response_spectra.csv. */
void lw_motion_run_plots(const lw_motion_run *r, const char *command, const char *dir,
                         lw_summary *s);

/* The motion run's parts of summary.md: natural periods, K_t < 0.5, significant values,
 * warnings. */
void lw_motion_run_summarise(const lw_motion_run *r, lw_summary *s);

/* The CSV files lw_motion_run_write wrote into dir, under "Files written". */
void lw_motion_run_list_files(const lw_motion_run *r, const char *dir, lw_summary *s);

/* The intervals where kt < 0.5 over a sweep (f ascending, values at stride bytes apart),
 * with linear interpolation at the crossings, as summary lines of `part`. */
void lw_summary_kt_ranges(lw_summary *s, const char *what, int n, const double *f_hz,
                          const double *kt, size_t stride);

#endif
