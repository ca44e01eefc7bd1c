/* hydro_fem.h: the FEM hydrodynamic engine of a 2D section as an FFTW-like plan.
 * lw_hydro_plan_create does everything that does not depend on frequency (mesh checks,
 * CSC pattern and scatter maps, K1 and the edge mass matrices, body loads, tabulated
 * boundary quadrature, UMFPACK symbolic analysis, per-thread workspaces);
 * lw_hydro_plan_execute then costs one linear combination of value arrays, the DtN
 * update, one numeric factorisation, four solves (sway, heave, roll, diffraction) and
 * vector post-processing: no element loop and no allocation in leeward's code (the
 * sparse solver's UMFPACK allocates its numeric factors internally).  By default the
 * frequency-independent interior is condensed out once (condense.h), so the
 * per-frequency factorisation is of a small dense system; LW_FEM_SOLVER_SPARSE
 * factorises the full sparse matrix per frequency instead (same result).
 * Conventions: docs/conventions.md. */
#ifndef LW_HYDRO_FEM_H
#define LW_HYDRO_FEM_H

#include "lw_error.h" /* before hydro_types.h, which uses lw_error */
#include "hydro_types.h"
#include "mesh.h"
#include "progress.h"

typedef struct lw_fem_options {
    int radiation;    /* LW_RADIATION_DTN (default 0) or LW_RADIATION_DAMPER (mesh.h) */
    int n_evanescent; /* DtN evanescent modes; 0 = automatic (e^{-2 k_N d} <= 1e-8, d the
                         gap between body and radiation boundary) */
    int threads;      /* sweep threads; 0 = all cores */
    int solver;       /* LW_FEM_SOLVER_CONDENSED (default 0) or LW_FEM_SOLVER_SPARSE */
    /* may be NULL: called during lw_hydro_plan_create with (setup_progress_user, done,
     * total) over the condensation of the interior (minutes for a fine mesh) */
    lw_progress_fn setup_progress;
    void *setup_progress_user;
    /* user argument of setup_progress over the assembly's element loop (a label for
     * lw_progress_tty); NULL: the assembly reports no progress */
    void *assembly_progress_user;
    /* condensed DtN plans: 1 factorises the complex kept system at every frequency (zsytrf),
     * 0 (default) its real part with the Woodbury update of the propagating mode, checked
     * by its residual (dense.h; tests and benchmarks compare the two) */
    int complex_factor;
} lw_fem_options;

/* How each frequency's system is solved.  Both give the same answer to round-off. */
enum lw_fem_solver {
    /* the interior is eliminated once per plan (condense.h); per frequency a dense complex
     * symmetric system on the free-surface, radiation-boundary and body nodes (LAPACK) */
    LW_FEM_SOLVER_CONDENSED = 0,
    /* the full sparse system: UMFPACK numeric factorisation per frequency (splu.h) */
    LW_FEM_SOLVER_SPARSE = 1
};

typedef struct lw_hydro_plan lw_hydro_plan;

/* Time split, seconds.  setup is wall time of lw_hydro_plan_create; the others are
 * summed over the frequencies (and threads) executed since the last reset. */
typedef struct lw_fem_timing {
    double setup;    /* assembly, pattern, symbolic analysis, workspaces */
    double system;   /* per-frequency matrix values, DtN blocks and diffraction load */
    double factor;   /* numeric factorisation */
    double solve;    /* four solves and their residuals */
    double post;     /* coefficients, forces, R, T, far-field amplitudes */
    long frequencies;
} lw_fem_timing;

typedef struct lw_fem_plan_info {
    long unknowns, nnz;  /* full sparse matrix: size (mesh nodes) and stored entries */
    int solver;          /* enum lw_fem_solver */
    int kept;            /* condensed system order (kept nodes), 0 for the sparse solver */
    int n_evanescent;    /* DtN modes used (0 for the damper) */
    int threads;         /* workspaces allocated */
    int radiation;
    double x_left, x_right;
    lw_fem_timing timing;
    long complex_fallbacks; /* frequencies the Woodbury path's residual check sent to zsytrf */
} lw_fem_plan_info;

/* Build the plan for a mesh (validated here) in water *water (water->depth must equal
 * mesh->depth), roll about (x_c, z_c).  opt may be NULL (defaults).  The mesh is
 * borrowed and must outlive the plan.  Sets OpenBLAS to one thread (process-wide): the
 * sweep parallelises over frequencies. */
int lw_hydro_plan_create(lw_hydro_plan **plan, const lw_mesh *mesh, const lw_water *water,
                         double x_c, double z_c, const lw_fem_options *opt, lw_error *err);

/* One frequency omega > 0 (rad/s) on the calling thread (uses workspace 0: do not call
 * concurrently on one plan).  Fills every field of *out; out->flops is UMFPACK's count
 * (sparse solver) or 8 n^3/3 for the dense factorisation of order n (condensed). */
int lw_hydro_plan_execute(lw_hydro_plan *plan, double omega, lw_hydro_point *out, lw_error *err);

/* lw_hydro_eval_fn adapter (hydro_types.h): plan is an lw_hydro_plan *. */
int lw_hydro_plan_eval(void *plan, double omega, lw_hydro_point *out, lw_error *err);

/* The sweep: n frequencies omega[0..n-1] into out[0..n-1] on the plan's threads
 * (POSIX threads, dynamic scheduling; the symbolic analysis is shared read-only, each
 * thread has its own values, numeric factors and workspace, all allocated by
 * lw_hydro_plan_create).  progress (may be NULL) is called after each frequency with
 * (progress_user, done, n), serialised.  On failure returns the status of the first
 * failing frequency, its message prefixed by the frequency. */
int lw_hydro_sweep(lw_hydro_plan *plan, const double *omega, int n, lw_hydro_point *out,
                   lw_progress_fn progress, void *progress_user, lw_error *err);

/* Export of the full sparse system (for other solvers: bench/bench_solvers.c, tests).
 * The plan must have been created with LW_FEM_SOLVER_SPARSE when the radiation condition
 * is the DtN map (a condensed plan keeps the DtN terms only in its dense kept system):
 * otherwise LW_ENOTSUP.  The pattern is the plan's (0-based CSC, n x n, col_ptr[n + 1],
 * row_idx[nnz], rows ascending in each column; the matrix is complex symmetric with a
 * symmetric pattern), borrowed: valid until lw_hydro_plan_free.  Any pointer may be NULL. */
int lw_hydro_plan_pattern(const lw_hydro_plan *plan, long *n, long *nnz, const long **col_ptr,
                          const long **row_idx, lw_error *err);

/* The system A x_j = b_j of frequency omega (rad/s) exactly as lw_hydro_plan_execute
 * builds it: values[nnz] (packed complex, aligned with the pattern) and rhs[4 n] (column j
 * at rhs + j n: the sway, heave and roll loads P_j and the diffraction load).  Buffers are
 * the caller's.  Uses workspace 0 (do not call concurrently with execute on one plan). */
int lw_hydro_plan_system(lw_hydro_plan *plan, double omega, double complex *values,
                         double complex *rhs, lw_error *err);

/* The post-processing of lw_hydro_plan_execute applied to solutions[4 n] of the exported
 * system (same column order as rhs): every field of *out as execute fills it, except
 * solver_residual and flops (0: not known here).  Works on any plan; uses workspace 0. */
int lw_hydro_plan_postprocess(lw_hydro_plan *plan, double omega, const double complex *solutions,
                              lw_hydro_point *out, lw_error *err);

/* The body-surface field of the plan's mesh: allocated once (outside the frequency loop),
 * filled by lw_hydro_plan_execute_field.  The waterline points are the body nodes at z = 0;
 * the mesh must have at most two (LW_ENOTSUP otherwise). */
int lw_body_field_create(const lw_hydro_plan *plan, lw_body_field **field, lw_error *err);
void lw_body_field_free(lw_body_field **field);

/* lw_hydro_plan_execute and, from the same four solutions, the potentials on the body into
 * *field (created for this plan).  The incident part of the diffraction potential and of its
 * tangential derivative is evaluated exactly (only phi_S comes from the FEM interpolation).
 * Workspace 0, like execute. */
int lw_hydro_plan_execute_field(lw_hydro_plan *plan, double omega, lw_hydro_point *out,
                                lw_body_field *field, lw_error *err);

/* Called by lw_hydro_sweep_fields on the worker thread after frequency i: out and field
 * hold that frequency (field is the thread's own, overwritten by its next frequency).
 * Return a status (negative stops the sweep). */
typedef int (*lw_hydro_field_fn)(void *user, int i, const lw_hydro_point *out,
                                 const lw_body_field *field, lw_error *err);

/* The threaded sweep (as lw_hydro_sweep) with the body field of every frequency:
 * fields[t] (t < lw_hydro_plan_threads, each created for this plan) is thread t's scratch;
 * done (may be NULL) runs on that thread once the frequency's field is filled, so it must
 * only touch data of its own frequency i. */
int lw_hydro_sweep_fields(lw_hydro_plan *plan, const double *omega, int n, lw_hydro_point *out,
                          lw_body_field *const *fields, lw_hydro_field_fn done, void *user,
                          lw_progress_fn progress, void *progress_user, lw_error *err);
/* Workspaces (threads) of the plan's sweeps. */
int lw_hydro_plan_threads(const lw_hydro_plan *plan);

void lw_hydro_plan_info_get(const lw_hydro_plan *plan, lw_fem_plan_info *info);
void lw_hydro_plan_reset_timing(lw_hydro_plan *plan);
void lw_hydro_plan_free(lw_hydro_plan **plan);

#endif
