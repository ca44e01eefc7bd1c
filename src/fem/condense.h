/* condense.h: static condensation of the frequency-independent interior.  Only the
 * nodes on the free surface and the radiation boundaries ("kept" nodes, B) carry
 * frequency-dependent matrix terms; the interior block K_II of the Laplacian (eq. 25,
 * everything else, the body included) is factorised once (CHOLMOD, condense.c) and
 * eliminated:  S = K_BB - K_BI K_II^{-1} K_IB  (dense, real symmetric, n_kept^2).
 * A load f on the body becomes g = f_B - H f_b with H = K_BI Y, Y = K_II^{-1} E_b (E_b the
 * interior body nodes' unit vectors), and the body potential is recovered as
 * phi_b = Y_b f_b - H^T phi_B (Y_b = rows of Y on the body; H^T = (K_II^{-1} K_IB) on the
 * body rows since K_II is symmetric).  Per frequency the kept system
 * S - (omega^2/g) M_fs + R(omega) is a small dense complex symmetric matrix (LAPACK
 * zsytrf/zsytrs, dense.h): exactly equivalent to the full sparse system, whose interior
 * potential is never needed (every output is a body or radiation-boundary integral). */
#ifndef LW_CONDENSE_H
#define LW_CONDENSE_H

#include "assemble.h"
#include "progress.h"
#include "lw_error.h"

typedef struct lw_condensed {
    int n_kept;
    int *kept_nodes;  /* n_kept global node numbers */
    int *kept_index;  /* n_nodes: position among the kept nodes, -1 for interior nodes */
    double *schur;    /* n_kept x n_kept, column-major */
    long n_fs;        /* free-surface mass entries (kept x kept) */
    long *fs_pos;     /* dense positions (column-major) */
    double *fs_val;
    long n_rad;       /* radiation-boundary mass entries (plane damper) */
    long *rad_pos;
    double *rad_val;
    long *side_pos[2]; /* n_r^2 dense positions of each radiation side's DtN block */
    int n_interior;
    int n_body;        /* interior body nodes (not on the free surface) */
    int *body_nodes;   /* their global numbers */
    double *H;         /* n_kept x n_body, column-major: K_BI K_II^{-1} E_b */
    double *Yb;        /* n_body x n_body, column-major: E_b^T K_II^{-1} E_b */
} lw_condensed;

/* Condense the assembled system (its K1, M_fs, M_rad and radiation sides). */
int lw_condensed_create(lw_condensed **cond, const lw_fem_system *sys, lw_error *err);
/* The same, reporting (progress_user, done, total) over the columns of the interior solve
 * (the long part for a fine mesh); progress may be NULL. */
int lw_condensed_create_progress(lw_condensed **cond, const lw_fem_system *sys,
                                 lw_progress_fn progress, void *progress_user, lw_error *err);
/* The same with the interior solves (one per kept node and per interior body node, each
 * writing its own column) shared over threads (>= 1): the same result bit for bit.
 * K_II is factorised by CHOLMOD's supernodal Cholesky (the columns solved in blocks),
 * UMFPACK's LU when CHOLMOD refuses it. */
int lw_condensed_create_threads(lw_condensed **cond, const lw_fem_system *sys, int threads,
                                lw_progress_fn progress, void *progress_user, lw_error *err);
/* The same always with UMFPACK's LU, one column at a time (tests compare the two). */
int lw_condensed_create_lu(lw_condensed **cond, const lw_fem_system *sys, int threads,
                           lw_error *err);
void lw_condensed_free(lw_condensed **cond);

#endif
