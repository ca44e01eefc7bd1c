/* motion_run.h: one motion analysis of a case, kept together so that `motion`, `run`
 * and `compare` (and programs embedding the library) share the pipeline: hydrodynamics -> mooring -> equations of motion ->
 * natural frequencies -> (sea state) response statistics. */
#ifndef LW_MOTION_RUN_H
#define LW_MOTION_RUN_H

#include "analysis.h"
#include "case.h"
#include "mooring.h"
#include "motion.h"
#include "response.h"
#include "spectrum.h"
#include "linearisation.h"
#include "viscous.h"

/* Vertical imbalance (weight + mooring pull - buoyancy)/buoyancy: a warning above 0.5 %,
 * refused above 5 % (exit 4) unless body.allow_imbalance. */
#define LW_IMBALANCE_WARN 0.005
#define LW_IMBALANCE_REFUSE 0.05
#define LW_MOTION_RUN_MAX_WARNINGS 40

/* A warning of the run: printed on stderr whatever -q says, and written to warnings.csv. */
typedef struct lw_run_warning {
    char kind[40];     /* vertical_imbalance, static_tension_over_breaking_load, ... */
    char unit[8];
    double value, limit;
    char message[400]; /* no commas or quotes (one CSV field) */
} lw_run_warning;

typedef struct lw_motion_run {
    lw_analysis *analysis;
    lw_hydro_point *hydro;   /* per case frequency */
    lw_mooring *mooring;     /* NULL without lines */
    lw_motion *system;
    lw_motion_point *points; /* per case frequency */
    int n;
    lw_natural_modes modes;      /* of the moored system */
    lw_natural_modes free_modes; /* of the same body floating free (no mooring) */
    double vertical_imbalance;   /* (weight + mooring pull down - buoyancy) / buoyancy */
    lw_response_result *response; /* NULL without a sea state */
    /* damping beyond potential flow (issue 12) */
    int has_viscous;             /* damping.viscous: separation */
    lw_viscous_model viscous;
    int has_quadratic;           /* any quadratic coefficient (user + separation) > 0 */
    double quadratic[3];         /* B2 per mode, whole structure */
    int regular;                 /* RAOs linearised at waves.height */
    double wave_height;          /* that height, m */
    int *iterations;             /* regular: per case frequency (NULL otherwise) */
    double *equivalent;          /* regular: B_eq per case frequency, 3 each */
    int max_iterations_used;     /* regular: the largest over the frequencies */
    int stochastic;              /* response statistics from the stochastic linearisation */
    lw_lin_report lin;           /* its report */
    double critical[3];          /* 2 sqrt(K_jj (M_jj + L mu_jj(omega_n))), NAN without restoring */
    double radiation_fraction[3];/* L lambda_jj(omega_n) / critical */
    double damping_fraction[3];  /* external (linear + friction + equivalent + roll fraction)
                                  * at omega_n / critical; regular: linearised at omega_n */
    int n_warnings;
    lw_run_warning warnings[LW_MOTION_RUN_MAX_WARNINGS];
    struct lw_drift_run *drift;   /* mean/slow drift, offset, line loads (drift_run.h) */
    int borrowed_analysis;        /* the analysis belongs to an lw_analysis_pool */
    /* the spectrum integration's final partition at rest (with room for the three natural
     * frequencies after it): the offset pass starts its integration from it, so the nodes it
     * shares with the rest pass come from the analysis' memo (response.h, edges) */
    double *warm_breaks;
    int n_warm_breaks;
} lw_motion_run;

int lw_motion_run_compute(const lw_case *c, int with_response, lw_motion_run *r, lw_error *err);

/* Analyses shared by the motion runs of one command (compare: configurations x seas x damping
 * models): a run whose case has the same section, water, rotation centre, method, FEM options
 * and mesh size (the sweep's top and the sea state's band) borrows the pool's analysis -- its
 * mesh, condensation and remembered evaluations -- instead of building its own; every result is
 * the same bit for bit (the same mesh, the same solves). */
#define LW_ANALYSIS_POOL_MAX 8
typedef struct lw_analysis_pool {
    int n;
    struct {
        lw_analysis *analysis;
        lw_case key; /* a shallow copy: only the fields above are read */
        double max_hz;
    } entry[LW_ANALYSIS_POOL_MAX];
} lw_analysis_pool;
void lw_analysis_pool_free(lw_analysis_pool *pool);
/* lw_motion_run_compute with the pool's analyses (pool may be NULL: a run of its own). */
int lw_motion_run_compute_pooled(const lw_case *c, int with_response, lw_analysis_pool *pool,
                                 lw_motion_run *r, lw_error *err);
int lw_motion_run_write(const lw_motion_run *r, const char *dir, lw_error *err);
void lw_motion_run_free(lw_motion_run *r);

/* The run's motions at any omega (rad/s): hydrodynamics evaluated there, eq. 39 solved. */
int lw_motion_run_solve_at(lw_motion_run *r, double omega, lw_motion_point *mp, lw_error *err);

/* The case's sea state as a spectrum. */
int lw_case_spectrum(const lw_case *c, lw_spectrum *sp, lw_error *err);

#endif
