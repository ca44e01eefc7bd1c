/* interop_cli.h: the commands' side of issue 18's exports (src/interop): which ones a run
 * asks for (--netcdf / output.netcdf, --wamit PREFIX / output.wamit), the check before
 * anything is computed, and the files written beside the CSVs. */
#ifndef LW_INTEROP_CLI_H
#define LW_INTEROP_CLI_H

#include "analysis.h"
#include "commands.h"
#include "motion_run.h"

/* Refuse, before computing, an export this build or this case cannot give: NetCDF without
 * the library (LW_ENOTSUP), a WAMIT prefix that is no plain file name, WAMIT files without
 * the structure's length (LW_EINVAL). */
int lw_interop_check_request(const lw_case *c, const lw_cli_options *o, lw_error *err);

/* hydro: coefficients.nc, PREFIX.1, PREFIX.3 (those asked for). */
int lw_interop_write_hydro(const lw_case *c, const lw_cli_options *o, const lw_analysis *a,
                           const lw_hydro_point *p, int n, lw_error *err);
/* motion: rao.nc, PREFIX.1, .3, .hst; with_coefficients (run) also coefficients.nc. */
int lw_interop_write_motion(const lw_case *c, const lw_cli_options *o, const lw_motion_run *r,
                            int with_coefficients, lw_error *err);

/* List the export files that exist in DIR under summary.md's "Files written". */
struct lw_summary;
void lw_interop_list_files(const lw_case *c, const lw_cli_options *o, struct lw_summary *s);

#endif
