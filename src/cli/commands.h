/* commands.h: the leeward subcommands.  Each runs one analysis of a validated case and
 * writes its outputs (atomically) to out_dir; it prints a short table for a person to
 * stdout.  Errors come back as a status with the message in err; main() prints them. */
#ifndef LW_COMMANDS_H
#define LW_COMMANDS_H

#include "case.h"
#include "lw_error.h"
#include "pipeline.h"

typedef struct lw_cli_options {
    const char *case_path;   /* NULL = built-in case */
    const char *out_dir;       /* where the command writes (the run's staging folder) */
    const char *out_dir_shown; /* the folder the user named (-o), for messages; may be NULL */
    const char *measured;    /* compare: --measured FILE */
    int quiet;               /* no tables on stdout */
    int netcdf;              /* --netcdf: coefficients.nc / rao.nc (issue 18) */
    const char *wamit;       /* --wamit PREFIX: PREFIX.1, .3, .hst (NULL = none) */
    /* run: one summary.md for all its analyses (NULL: each command writes its own) */
    struct lw_summary *summary;
} lw_cli_options;

/* The output folder as the user named it, for what a command prints. */
#define LW_SHOWN_DIR(o) ((o)->out_dir_shown ? (o)->out_dir_shown : (o)->out_dir)

int lw_cmd_hydro(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_mooring(const lw_case *c, const lw_cli_options *o, lw_error *err);
/* the same with the lines' offset state from a motion run (os may be NULL) */
struct lw_mooring_offset_state;
int lw_cmd_mooring_offset(const lw_case *c, const lw_cli_options *o,
                          const struct lw_mooring_offset_state *os, lw_error *err);
int lw_cmd_motion(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_compare(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_wavefield(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_terminal(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_downtime(const lw_case *c, const lw_cli_options *o, lw_error *err);
int lw_cmd_run(const lw_case *c, const lw_cli_options *o, lw_error *err);

/* The pipeline's steps (lw_hydro_compute, lw_mooring_from_case, ...) and the coefficients.csv
 * writer are the library's: pipeline.h. */

#endif
