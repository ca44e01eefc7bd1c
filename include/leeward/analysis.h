/* analysis.h: turns a case into a ready hydrodynamic solver (FEM plan on the built-in
 * or Gmsh mesh, or the eigenfunction method) plus the section's hydrostatic
 * properties.  Shared by every command that needs section hydrodynamics. */
#ifndef LW_ANALYSIS_H
#define LW_ANALYSIS_H

#include "case.h"
#include "hydro_types.h"
#include "lw_error.h"
#include "progress.h"

typedef struct lw_analysis lw_analysis;

/* Build the solver for the case's section; max_hz sizes the default mesh (the shortest
 * wave of the sweep); expected_solves (how many frequencies will be solved) picks the FEM
 * path when the case says fem: {solver: auto} (bench/README.md, "The engine's choice"). */
int lw_analysis_create(lw_analysis **a, const lw_case *c, double max_hz, long expected_solves,
                       lw_error *err);

/* The automatic choice: the condensed path pays a setup that a few sparse factorisations
 * cost; the measured break-even is 2-5 frequencies for the default flume mesh (`leeward
 * hydro`, README "Benchmarks") and 6-48 on finer meshes (bench/README.md), so fewer than
 * this many solves use the sparse UMFPACK path. */
#define LW_ANALYSIS_SPARSE_BELOW 5
void lw_analysis_free(lw_analysis **a);

/* Hydrodynamics at n frequencies (rad/s), in parallel where the method allows. */
int lw_analysis_sweep(lw_analysis *a, const double *omega, int n, lw_hydro_point *out,
                      lw_progress_fn progress, void *progress_user, lw_error *err);

/* Every evaluation through the analysis is remembered by its omega (exactly): asked again, it
 * is copied, not solved (the same values bit for bit: the solve is deterministic).  The batch
 * solves the frequencies not yet known together on the analysis' sweep threads (fem.threads,
 * each with its own workspace); with_field also keeps the body field of each (FEM only;
 * LW_ENOTSUP from lw_body_field_create otherwise).  out may be NULL (only remember them).
 * Not for concurrent use on one analysis. */
int lw_analysis_eval_batch(lw_analysis *a, const double *omega, int n, lw_hydro_point *out,
                           int with_field, lw_progress_fn progress, void *progress_user,
                           lw_error *err);
/* One frequency with its body field into f (created by lw_body_field_create on this
 * analysis' plan), remembered like the others. */
int lw_analysis_eval_field(lw_analysis *a, double omega, lw_hydro_point *out, lw_body_field *f,
                           lw_error *err);
/* From now on lw_analysis_sweep keeps the body field of its frequencies too (for a drift
 * analysis that asks for them next); a section without one (the eigenfunction method, a body
 * meeting the surface more than twice) keeps none. */
void lw_analysis_sweep_keeps_fields(lw_analysis *a);
/* Evaluations actually solved so far (the others came from the memo). */
long lw_analysis_solved(const lw_analysis *a);

/* The evaluation callbacks and their context (for the motion module's adaptive
 * integration): one frequency, or many at once (in parallel); both through the memo. */
lw_hydro_eval_fn lw_analysis_eval_fn(const lw_analysis *a);
lw_hydro_batch_fn lw_analysis_batch_fn(const lw_analysis *a);
void *lw_analysis_eval_ctx(lw_analysis *a);

const lw_section_props *lw_analysis_section(const lw_analysis *a);
/* A one-line description of the solver and mesh ("fem, 2345 nodes, 720 elements, dtn"). */
const char *lw_analysis_describe(const lw_analysis *a);
/* The wetted contour of the section as straight segments (x0, z0, x1, z1 each; a mesh's
 * curved body edges as two chords), allocated (*segments, lw_free); for the viscous model. */
int lw_analysis_body_contour(const lw_analysis *a, const lw_case *c, double **segments,
                             int *n_segments, lw_error *err);
/* Breadth used for the nondimensional frequency omega^2 B / 2g (waterplane breadth). */
double lw_analysis_breadth(const lw_analysis *a);
/* fem.max_unknowns when the case gives 0: half the physical memory (sysconf) divided by
 * the measured peak memory per unknown. */
long lw_analysis_default_max_unknowns(void);
/* Highest omega (rad/s) the FEM mesh resolves (8 elements per wavelength along the free
 * surface); 0 for the eigenfunction method (no mesh, no limit). */
double lw_analysis_max_omega(const lw_analysis *a);
/* The FEM plan (NULL for the eigenfunction method): the drift analysis needs its body field. */
struct lw_hydro_plan *lw_analysis_plan(lw_analysis *a);

#endif
