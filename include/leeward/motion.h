/* motion.h: the equations of motion of the moored floating section (seed 001 eq. 39 in the
 * e^{-i omega t} form of docs/conventions.md)
 *   [-omega^2 (M + mu) - i omega (lambda + lambda_ext) + C + K_M] xi = F
 * for the whole structure (hydrodynamic coefficients and forces per unit length times L, the
 * mooring stiffness K_M of all lines), the moored reflection/transmission including the
 * radiated waves, the energy balance, line tension amplitudes (seed eq. 40) and the undamped
 * natural frequencies of the coupled moored system.
 * Hydrodynamics come from any lw_hydro_eval_fn; the mooring as plain matrices, so this module
 * depends on neither solver nor the mooring module.  The rotation centre (x_c, z_c) must be the
 * one the hydrodynamic solver used for mode 3. */
#ifndef LW_MOTION_H
#define LW_MOTION_H

#include <complex.h>

#include "lw_error.h"
#include "hydro_types.h"
#include "body.h"

/* the case file limit (LW_CASE_MAX_LINES): every mooring the reader accepts can move */
#define LW_MOTION_MAX_LINES 64
#define LW_MOTION_LINE_NAME 64

/* The linearised mooring, whole structure, about (x_c, z_c). */
typedef struct lw_mooring_matrices {
    double stiffness[3][3]; /* K_M, N/m, N/rad, N m/rad (restoring force -K_M xi) */
    int n_lines;            /* 0 .. LW_MOTION_MAX_LINES */
    /* dT_i/dxi_j: change of line i's tension per unit body motion j, N/m and N/rad */
    double tension_sensitivity[LW_MOTION_MAX_LINES][3];
    char line_names[LW_MOTION_MAX_LINES][LW_MOTION_LINE_NAME]; /* letters, digits, _ - . */
} lw_mooring_matrices;

typedef struct lw_motion lw_motion; /* the assembled system (opaque) */

/* Response at one frequency, per unit incident wave amplitude. */
typedef struct lw_motion_point {
    double f_hz, omega, k0;
    double nondim_freq;     /* omega^2 B / (2 g), B = waterplane breadth */
    double complex xi[3];   /* sway m/m, heave m/m, roll rad/m */
    double rao[3];          /* |xi_j| */
    double phase_deg[3];    /* arg xi_j, deg, relative to the incident crest at x = 0 */
    /* moored R, T: fixed-body values plus the radiated far field (omega^2/g) sum_j xi_j A_j^-+ */
    double complex reflection, transmission;
    double kr, kt;
    double complex reflection_fixed, transmission_fixed;
    /* omega^2 Re(xi^H B_ext xi) / (L rho g c_g): fraction of incident energy flux dissipated
     * by lambda_ext (0 without it) */
    double dissipated_fraction;
    double energy_residual; /* 1 - |R|^2 - |T|^2 - dissipated_fraction (0 in exact theory) */
    int n_lines;
    double complex tension[LW_MOTION_MAX_LINES]; /* dT_i/dxi . xi, N per m of wave amplitude */
    double equivalent[3];   /* equivalent linear damping of quadratic terms used (linearisation.h) */
    int linearisation_iterations; /* iterations that gave it (0: none) */
    /* mean wave drift per unit length per m^2 of wave amplitude (drift.h), filled by the
     * drift analysis (NAN when not computed): [0] sway far field of the moored body,
     * [1] heave N/m and [2] roll N m/m near field; the near-field sway and the fixed-body
     * far-field sway beside them */
    double drift_per_m[3];
    double drift_sway_near_per_m, drift_sway_fixed_per_m;
    /* the static state the mooring was linearised about (issue 13): sway m, heave m, roll rad
     * from the rest position; 0 (lw_motion_solve's value) = the rest position */
    double linearised_at[3];
} lw_motion_point;

/* Undamped natural modes of the coupled moored system. */
typedef struct lw_natural_mode {
    char name[8];     /* "sway", "heave", "roll": the dominant motion */
    int dominant;     /* LW_SWAY, LW_HEAVE, LW_ROLL */
    double omega;     /* rad/s; 0 for a mode without restoring */
    double f_hz;      /* Hz (0 likewise) */
    double period_s;  /* s (INFINITY for 0 Hz) */
    double shape[3];  /* mode shape (m, m, rad), normalised to v^T (M + L mu) v = 1 */
    int iterations;   /* frequency iterations used */
} lw_natural_mode;

typedef struct lw_natural_modes {
    int n;                   /* 3 */
    lw_natural_mode mode[3]; /* indexed by dominant motion: [0] sway, [1] heave, [2] roll */
    long evaluations;        /* hydrodynamic evaluations used */
} lw_natural_modes;

/* Assemble M (lw_body_mass_matrix), C (lw_body_hydrostatics) and K_M; mooring may be NULL
 * (a free body).  Line names must be unique and non-empty. */
int lw_motion_create(lw_motion **sys, const lw_body *body, const lw_section_props *section,
                     const lw_water *water, double x_c, double z_c,
                     const lw_mooring_matrices *mooring, lw_error *err);
void lw_motion_free(lw_motion **sys);
/* A copy of the system with everything set on it (damping included). */
int lw_motion_clone(lw_motion **dst, const lw_motion *src, lw_error *err);
/* Replace the linearised mooring (checked as by lw_motion_create): the mooring linearised about
 * another static state, e.g. the offset equilibrium under steady loads (issue 13).  A roll
 * damping fraction keeps its lambda_ext_33; set it again to follow the new roll stiffness. */
int lw_motion_set_mooring(lw_motion *sys, const lw_mooring_matrices *mooring, lw_error *err);

/* Optional external linear damping, whole structure (N s/m, N s, N m s/rad), symmetric with
 * non-negative diagonal; replaces any matrix given before (a roll fraction stays added). */
int lw_motion_set_external_damping(lw_motion *sys, const double damping[3][3], lw_error *err);
/* Roll damping as a fraction zeta of critical (0 <= zeta < 1):
 * lambda_ext_33 += 2 zeta sqrt((C_33 + K_33)(M_33 + L mu_33(omega_n))) at the roll natural
 * frequency omega_n of the coupled system (found with eval).  Calling again replaces it. */
int lw_motion_set_roll_damping_fraction(lw_motion *sys, double zeta, lw_hydro_eval_fn eval,
                                        void *ctx, lw_error *err);
/* The external damping in use (whole structure); returns 1 if any is set, else 0. */
int lw_motion_external_damping(const lw_motion *sys, double damping[3][3]);
/* zeta given to lw_motion_set_roll_damping_fraction (0 if none). */
double lw_motion_roll_damping_fraction(const lw_motion *sys);

/* Viscous damping on the diagonal of lambda_ext (whole structure), added to the above:
 * sqrt_omega_j sqrt(omega) (laminar skin friction, viscous.h) and equivalent_j (the
 * equivalent linearisation of quadratic damping, linearisation.h).  Each call replaces the
 * earlier values; all >= 0 and finite.  Zero (the default) leaves eq. 39 exactly as without. */
int lw_motion_set_friction_damping(lw_motion *sys, const double sqrt_omega[3], lw_error *err);
int lw_motion_set_equivalent_damping(lw_motion *sys, const double equivalent[3], lw_error *err);
void lw_motion_equivalent_damping(const lw_motion *sys, double equivalent[3]);
/* The whole lambda_ext used at omega: external matrix + roll fraction + the two above. */
void lw_motion_damping_at(const lw_motion *sys, double omega, double damping[3][3]);

/* Solve eq. 39 at hp->omega for the whole structure (zgesv); fills *out. */
int lw_motion_solve(const lw_motion *sys, const lw_hydro_point *hp, lw_motion_point *out,
                    lw_error *err);
/* Evaluate and solve at each omega[i] (rad/s, > 0): the RAO table. */
int lw_motion_sweep(const lw_motion *sys, lw_hydro_eval_fn eval, void *ctx, int n,
                    const double *omega, lw_motion_point *out, lw_error *err);

/* Undamped natural frequencies: det[C + K_M - omega^2 (M + L mu(omega))] = 0, each mode at
 * its own frequency.  At a trial omega the generalised symmetric eigenproblem (dsygv) gives
 * three eigenpairs; the mode is followed by its shape (largest |v_old^T (M+L mu) v|) and omega
 * updated by secant iteration on omega - sqrt(lambda(omega)) to relative tol_rel (<= 0:
 * 1e-10).  omega_start <= 0: sqrt(C_22/M_22) (the dry heave frequency).  A mode whose
 * eigenvalue is below 1e-10 of the largest (free sway) is reported as 0 Hz. */
int lw_motion_natural_frequencies(const lw_motion *sys, lw_hydro_eval_fn eval, void *ctx,
                                  double omega_start, double tol_rel, lw_natural_modes *out,
                                  lw_error *err);

/* Matrices and data of the system (whole structure). */
void lw_motion_mass_matrix(const lw_motion *sys, double mass_matrix[3][3]);
void lw_motion_restoring(const lw_motion *sys, double restoring[3][3]);  /* hydrostatic C */
void lw_motion_mooring_stiffness(const lw_motion *sys, double stiffness[3][3]);
const lw_hydrostatics *lw_motion_hydrostatic_info(const lw_motion *sys); /* GM etc. */
int lw_motion_line_count(const lw_motion *sys);
const char *lw_motion_line_name(const lw_motion *sys, int line);
const lw_body *lw_motion_body(const lw_motion *sys);
const lw_water *lw_motion_water(const lw_motion *sys);
double lw_motion_breadth(const lw_motion *sys); /* waterplane breadth B used for nondim_freq */

#endif
