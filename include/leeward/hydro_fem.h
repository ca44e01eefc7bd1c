/* hydro_fem.h: the FEM hydrodynamic engine of a 2D section as an FFTW-like plan.
 * lw_hydro_plan_create does everything that does not depend on frequency (mesh checks,
 * CSC pattern and scatter maps, K1 and the edge mass matrices, body loads, tabulated
 * boundary quadrature, UMFPACK symbolic analysis); the plan is read-only afterwards and
 * may be shared by any number of threads.  The per-frequency scratch lives in workspaces
 * the caller owns (lw_hydro_ws_create, one per thread, FFTW's "plan on caller data");
 * lw_hydro_execute then costs one linear combination of value arrays, the DtN
 * update, one numeric factorisation, four solves (sway, heave, roll, diffraction) and
 * vector post-processing: no element loop and no allocation in leeward's code (the
 * sparse solver's UMFPACK allocates its numeric factors internally).  By default the
 * frequency-independent interior is condensed out once (condense.h), so the
 * per-frequency factorisation is of a small dense system; LW_FEM_SOLVER_SPARSE
 * factorises the full sparse matrix per frequency instead (same result).
 * Conventions: docs/conventions.md. */
#ifndef LW_HYDRO_FEM_H
#define LW_HYDRO_FEM_H

#include "lw_error.h"
#include "hydro_types.h"
#include "mesh.h"
#include "lw_runner.h"
#include "progress.h"

typedef struct lw_fem_options {
    int radiation;    /* LW_RADIATION_DTN (default 0) or LW_RADIATION_DAMPER (mesh.h) */
    int n_evanescent; /* DtN evanescent modes; 0 = automatic (e^{-2 k_N d} <= 1e-8, d the
                         gap between body and radiation boundary) */
    int threads;      /* threads of the set-up's condensation; 0 = 1 (the sweep's threads
                         are lw_hydro_sweep_options.threads) */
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
    LW_FEM_SOLVER_SPARSE = 1,
    /* a case's choice (fem.solver: auto, the default): the pipeline picks one of the two by
     * the number of frequencies it will solve (analysis.h, LW_ANALYSIS_SPARSE_BELOW); a plan
     * refuses it */
    LW_FEM_SOLVER_AUTO = 2
};

typedef struct lw_hydro_plan lw_hydro_plan;
/* Per-frequency scratch of one plan for one thread at a time: values, numeric factors,
 * DtN and dense work arrays, and its own timers. */
typedef struct lw_hydro_ws lw_hydro_ws;

/* Time split, seconds.  setup is wall time of lw_hydro_plan_create; the others are
 * summed over the frequencies a workspace (lw_hydro_ws_timing) or a sweep
 * (lw_hydro_sweep_options.timing) executed. */
typedef struct lw_fem_timing {
    double setup;    /* assembly, pattern, symbolic analysis, workspaces */
    double system;   /* per-frequency matrix values, DtN blocks and diffraction load */
    double factor;   /* numeric factorisation */
    double solve;    /* four solves and their residuals */
    double post;     /* coefficients, forces, R, T, far-field amplitudes */
    long frequencies;
    long complex_fallbacks; /* condensed DtN: frequencies the Woodbury path's residual check
                               sent to the complex factorisation (zsytrf) */
} lw_fem_timing;

typedef struct lw_fem_plan_info {
    long unknowns, nnz;  /* full sparse matrix: size (mesh nodes) and stored entries */
    int solver;          /* enum lw_fem_solver */
    int kept;            /* condensed system order (kept nodes), 0 for the sparse solver */
    int n_evanescent;    /* DtN modes used (0 for the damper) */
    int threads;         /* threads of the condensation (lw_fem_options.threads, 0 -> 1) */
    int radiation;
    double x_left, x_right;
    lw_fem_timing timing; /* setup only: per-frequency times are the workspaces' */
} lw_fem_plan_info;

/* Keep OpenBLAS to one thread, process-wide: the host's choice when it runs sweeps on several
 * threads (each thread's small LAPACK calls would otherwise start BLAS threads of their own and
 * oversubscribe the cores).  The library never calls it by itself. */
void lw_dense_single_threaded_blas(void);

/* Build the plan for a mesh (validated here) in water *water (water->depth must equal
 * mesh->depth), roll about (x_c, z_c).  opt may be NULL (defaults).  The mesh is
 * borrowed and must outlive the plan.  The plan changes no process-wide setting: a host
 * that runs sweeps on several threads should keep BLAS to one thread itself
 * (lw_dense_single_threaded_blas below; the CLI does at start). */
int lw_hydro_plan_create(lw_hydro_plan **plan, const lw_mesh *mesh, const lw_water *water,
                         double x_c, double z_c, const lw_fem_options *opt, lw_error *err);

/* A workspace for plan (which must outlive it): everything one frequency needs, allocated
 * here once so that lw_hydro_execute allocates nothing in leeward's code. */
int lw_hydro_ws_create(const lw_hydro_plan *plan, lw_hydro_ws **ws, lw_error *err);
void lw_hydro_ws_free(lw_hydro_ws **ws);
/* The per-frequency times the workspace has spent (setup 0) since creation or reset. */
void lw_hydro_ws_timing(const lw_hydro_ws *ws, lw_fem_timing *timing);
void lw_hydro_ws_reset_timing(lw_hydro_ws *ws);

/* One frequency omega > 0 (rad/s) with workspace ws (created for this plan; one thread at a
 * time per workspace, any number of workspaces at once on one plan).  The plan is not
 * modified.  Fills every field of *out; out->flops is UMFPACK's count (sparse solver) or
 * 8 n^3/3 for the dense factorisation of order n (condensed). */
int lw_hydro_execute(const lw_hydro_plan *plan, lw_hydro_ws *ws, double omega,
                     lw_hydro_point *out, lw_error *err);

/* Convenience for one evaluation: lw_hydro_execute with a workspace created and freed
 * inside (allocates; loops create one workspace and call lw_hydro_execute).  Same result
 * bit for bit.  Safe to call concurrently on one plan. */
int lw_hydro_plan_execute(const lw_hydro_plan *plan, double omega, lw_hydro_point *out,
                          lw_error *err);

/* lw_hydro_eval_fn adapter (hydro_types.h): plan is a const lw_hydro_plan * (one-shot
 * workspace, as lw_hydro_plan_execute). */
int lw_hydro_plan_eval(void *plan, double omega, lw_hydro_point *out, lw_error *err);

/* Options of the sweeps; NULL or all zero: the calling thread alone, no progress. */
typedef struct lw_hydro_sweep_options {
    int threads;              /* 0 or 1: the calling thread; the CLI passes its fem.threads
                                 (0 there = all cores, lw_runner_cores) */
    lw_progress_fn progress;  /* may be NULL: (progress_user, done, n) after each frequency,
                                 serialised */
    void *progress_user;
    lw_runner_spawn_fn spawn; /* may be NULL: POSIX threads; else the host runs the loop on
                                 its own threads (lw_runner.h) */
    void *spawn_user;
    /* may be NULL: the sweep creates a workspace per worker and frees it at the end; else
     * ws[t] (created for this plan) for every worker t < lw_hydro_sweep_workers */
    lw_hydro_ws *const *ws;
    lw_fem_timing *timing;    /* may be NULL: this sweep's per-frequency times added here */
} lw_hydro_sweep_options;

/* Workers (so workspaces and field scratch) a sweep of n frequencies with opt uses. */
int lw_hydro_sweep_workers(int n, const lw_hydro_sweep_options *opt);

/* The sweep: n frequencies omega[0..n-1] into out[0..n-1] (lw_runner: dynamic scheduling,
 * each worker with its own workspace; the plan is shared read-only).  On failure returns the
 * status of the lowest failing frequency, its message prefixed by the frequency. */
int lw_hydro_sweep(const lw_hydro_plan *plan, const double *omega, int n, lw_hydro_point *out,
                   const lw_hydro_sweep_options *opt, lw_error *err);

/* Export of the full sparse system (for other solvers: bench/bench_solvers.c, tests).
 * The plan must have been created with LW_FEM_SOLVER_SPARSE when the radiation condition
 * is the DtN map (a condensed plan keeps the DtN terms only in its dense kept system):
 * otherwise LW_ENOTSUP.  The pattern is the plan's (0-based CSC, n x n, col_ptr[n + 1],
 * row_idx[nnz], rows ascending in each column; the matrix is complex symmetric with a
 * symmetric pattern), borrowed: valid until lw_hydro_plan_free.  Any pointer may be NULL. */
int lw_hydro_plan_pattern(const lw_hydro_plan *plan, long *n, long *nnz, const long **col_ptr,
                          const long **row_idx, lw_error *err);

/* The system A x_j = b_j of frequency omega (rad/s) exactly as lw_hydro_execute
 * builds it: values[nnz] (packed complex, aligned with the pattern) and rhs[4 n] (column j
 * at rhs + j n: the sway, heave and roll loads P_j and the diffraction load).  Buffers are
 * the caller's; the DtN scratch is allocated inside (an export, not a frequency loop). */
int lw_hydro_plan_system(const lw_hydro_plan *plan, double omega, double complex *values,
                         double complex *rhs, lw_error *err);

/* The post-processing of lw_hydro_execute applied to solutions[4 n] of the exported
 * system (same column order as rhs): every field of *out as execute fills it, except
 * solver_residual and flops (0: not known here).  Works on any plan; scratch allocated
 * inside. */
int lw_hydro_plan_postprocess(const lw_hydro_plan *plan, double omega, const double complex *solutions,
                              lw_hydro_point *out, lw_error *err);

/* The body-surface field of the plan's mesh: allocated once (outside the frequency loop),
 * filled by lw_hydro_execute_field.  The waterline points are the body nodes at z = 0;
 * the mesh must have at most two (LW_ENOTSUP otherwise). */
int lw_body_field_create(const lw_hydro_plan *plan, lw_body_field **field, lw_error *err);
void lw_body_field_free(lw_body_field **field);

/* lw_hydro_execute and, from the same four solutions, the potentials on the body into
 * *field (created for this plan).  The incident part of the diffraction potential and of its
 * tangential derivative is evaluated exactly (only phi_S comes from the FEM interpolation). */
int lw_hydro_execute_field(const lw_hydro_plan *plan, lw_hydro_ws *ws, double omega,
                           lw_hydro_point *out, lw_body_field *field, lw_error *err);
/* The same with a one-shot workspace (as lw_hydro_plan_execute). */
int lw_hydro_plan_execute_field(const lw_hydro_plan *plan, double omega, lw_hydro_point *out,
                                lw_body_field *field, lw_error *err);

/* Called by lw_hydro_sweep_fields on the worker thread after frequency i: out and field
 * hold that frequency (field is the thread's own, overwritten by its next frequency).
 * Return a status (negative stops the sweep). */
typedef int (*lw_hydro_field_fn)(void *user, int i, const lw_hydro_point *out,
                                 const lw_body_field *field, lw_error *err);

/* The sweep (as lw_hydro_sweep) with the body field of every frequency: fields[t]
 * (t < lw_hydro_sweep_workers(n, opt), each created for this plan) is worker t's scratch;
 * done (may be NULL) runs on that worker once the frequency's field is filled, so it must
 * only touch data of its own frequency i. */
int lw_hydro_sweep_fields(const lw_hydro_plan *plan, const double *omega, int n,
                          lw_hydro_point *out, lw_body_field *const *fields,
                          lw_hydro_field_fn done, void *user, const lw_hydro_sweep_options *opt,
                          lw_error *err);
/* The condensation threads the plan was created with (lw_fem_options.threads, 0 -> 1). */
int lw_hydro_plan_threads(const lw_hydro_plan *plan);

void lw_hydro_plan_info_get(const lw_hydro_plan *plan, lw_fem_plan_info *info);
void lw_hydro_plan_free(lw_hydro_plan **plan);

#endif
