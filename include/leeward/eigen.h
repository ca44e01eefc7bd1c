/* eigen.h: matched eigenfunction expansion solver for a floating rectangle (2D,
 * finite depth): radiation (sway, heave, roll) and diffraction, exact as the number
 * of modes grows.  Conventions: docs/conventions.md (e^{-i omega t}, z up, n into
 * the fluid, roll about (x_c, z_c)).  The independent oracle of docs/verification.md §1.9. */
#ifndef LW_EIGEN_H
#define LW_EIGEN_H

#include "lw_error.h"
#include "hydro_types.h"

/* Largest accepted number of outer modes (the dense systems grow like M^2 memory). */
#define LW_EIGEN_MAX_MODES 2000

/* Number of outer modes the automatic choice (n_modes = 0) uses for this geometry. */
int lw_eigen_auto_modes(double depth, double breadth, double draft);

/* Solve at one frequency for a rectangle of breadth B and draft T (0 < T < h) centred
 * at x = 0, roll about (x_c, z_c).  n_modes = outer-region modes M (0 = automatic
 * choice that gives the docs/verification.md public target to ~3e-4); the region under
 * the body uses about M (h - T)/h modes.  Fills every field of *out (f_hz, omega, k0,
 * added_mass, radiation_damping, exciting_force (per m of wave amplitude), reflection,
 * transmission, radiation_amp_plus/minus, energy_residual; solver_residual and
 * flops = 0).  Returns 0, or LW_EINVAL / LW_EPHYSICS (bad input), LW_ENOMEM,
 * LW_ESINGULAR (LAPACK failure) with a message in *err (may be NULL). */
int lw_eigen_solve(const lw_water *water, double breadth, double draft, double x_c, double z_c,
                   double omega, int n_modes, lw_hydro_point *out, lw_error *err);

/* A workspace for repeated solves of one geometry (FFTW-style plan: create once, solve per
 * frequency): the arrays of the expansion (O(M N + N^2)) are allocated once; each solve
 * overwrites all of them and allocates nothing, and gives exactly what lw_eigen_solve gives (which
 * is create + solve + free).  A mutex serialises solves on one workspace (one per thread is
 * faster).  Arguments as lw_eigen_solve; LW_EINVAL, LW_EPHYSICS, LW_ENOMEM. */
typedef struct lw_eigen_workspace lw_eigen_workspace;
int lw_eigen_workspace_create(lw_eigen_workspace **ws, const lw_water *water, double breadth,
                              double draft, double x_c, double z_c, int n_modes, lw_error *err);
int lw_eigen_workspace_solve(lw_eigen_workspace *ws, double omega, lw_hydro_point *out,
                             lw_error *err);
void lw_eigen_workspace_free(lw_eigen_workspace **ws);
/* The same solve by the unstructured path: the matching matrices formed by a dense product of
 * the projections (O(N^2 M)) and factorised as two complex LUs (zgesv), the algorithm before the
 * structured solve (eigen.c); ~20x slower, kept as the reference the structured path is tested
 * and benchmarked against (tests/eigen/test_eigen_structured.c, bench-eigen-motion). */
int lw_eigen_workspace_solve_dense(lw_eigen_workspace *ws, double omega, lw_hydro_point *out,
                                   lw_error *err);
int lw_eigen_workspace_modes(const lw_eigen_workspace *ws); /* outer modes M used */

/* Context for lw_hydro_eval_fn (hydro_types.h), so the motion module can use this solver. */
typedef struct lw_eigen_ctx {
    lw_water water;
    double breadth, draft, x_c, z_c;
    int n_modes;
} lw_eigen_ctx;

/* lw_hydro_eval_fn adapter: ctx is a const lw_eigen_ctx *. */
int lw_eigen_eval(void *ctx, double omega, lw_hydro_point *out, lw_error *err);

/* Context of lw_eigen_workspace_eval: the motion module's repeated evaluations (sweep, natural
 * frequencies, adaptive spectra: thousands) in one workspace, counted for a progress line. */
typedef struct lw_eigen_workspace_ctx {
    lw_eigen_workspace *workspace;
    long evaluations; /* solves so far */
    /* may be NULL: called after each solve with (user, evaluations, 0: total not known) */
    void (*progress)(void *user, long done, long total);
    void *progress_user;
} lw_eigen_workspace_ctx;

/* lw_hydro_eval_fn adapter: ctx is an lw_eigen_workspace_ctx *. */
int lw_eigen_workspace_eval(void *ctx, double omega, lw_hydro_point *out, lw_error *err);

#endif
