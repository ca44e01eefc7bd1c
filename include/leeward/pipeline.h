/* pipeline.h: a case turned into results without the command line (issue 16): case ->
 * mesh -> plan -> sweep (analysis.h), the mooring lines at rest, the sea state's spectrum,
 * and the moored floating breakwater as the wave field's T(omega).  The motion run (motion ->
 * statistics -> drift, src/pipeline/motion_run.h) is the library's too but not installed yet:
 * its result struct exposes the motion module's internals. */
#ifndef LW_PIPELINE_H
#define LW_PIPELINE_H

#include "analysis.h"
#include "case.h"
#include "hydro_output.h"
#include "hydro_types.h"
#include "lw_error.h"
#include "mooring.h"
#include "spectrum.h"

/* The case's sweep: the solver (kept for reuse, *analysis) and the per-frequency results
 * (*points, c->n_frequencies of them, lw_free); expected_solves as in lw_analysis_create. */
int lw_hydro_compute(const lw_case *c, long expected_solves, lw_analysis **analysis,
                     lw_hydro_point **points, lw_error *err);
/* The same in two steps: the solver with its mesh sized for the sweep and at least up to
 * mesh_max_hz (0: the sweep only), then the case's sweep on it. */
int lw_hydro_prepare(const lw_case *c, long expected_solves, double mesh_max_hz,
                     lw_analysis **analysis, lw_error *err);
int lw_hydro_sweep_case(const lw_case *c, lw_analysis *analysis, lw_hydro_point **points,
                        lw_error *err);

/* The case's mooring lines solved at rest (LW_EINVAL when the case has none). */
int lw_mooring_from_case(const lw_case *c, lw_mooring **m, lw_error *err);

/* The case's sea state as a spectrum (LW_EINVAL without one). */
int lw_case_spectrum(const lw_case *c, lw_spectrum *sp, lw_error *err);

#endif
