/* hydro_types.h: the data every hydrodynamic solver (FEM, eigenfunction) returns
 * for one frequency, in the conventions of docs/conventions.md:
 * time factor e^{-i omega t}, modes 1 sway, 2 heave, 3 roll about the rotation centre,
 * per unit length of the section, per unit incident wave amplitude. */
#ifndef LW_HYDRO_TYPES_H
#define LW_HYDRO_TYPES_H

#include <complex.h>

/* C11's CMPLX: glibc defines it for GCC only; clang (the fuzz build) gets this form,
 * which is exact for finite parts. */
#ifndef CMPLX
#define CMPLX(x, y) ((double complex)((double)(x) + I * (double)(y)))
#endif

#include "lw_error.h"

typedef struct lw_water {
    double depth;   /* h, m (bed at z = -h) */
    double density; /* rho, kg/m^3 */
    double gravity; /* g, m/s^2 */
} lw_water;

/* Mode indices 0, 1, 2 stand for the paper's 1 (sway), 2 (heave), 3 (roll). */
enum { LW_SWAY = 0, LW_HEAVE = 1, LW_ROLL = 2, LW_NMODES = 3 };

typedef struct lw_hydro_point {
    double f_hz;  /* frequency, Hz */
    double omega; /* rad/s */
    double k0;    /* propagating wavenumber, rad/m */
    /* mu_kj + (i/omega) lambda_kj = -rho \int_S phi_j n_k dS  (index [k][j]) */
    double added_mass[3][3];        /* kg/m, kg (m/m), kg m^2/m */
    double radiation_damping[3][3]; /* same units per second */
    /* F_j = -\int_S p n_j dS with p = i omega rho (phi_I + phi_S); per m of wave amplitude */
    double complex exciting_force[3];
    /* fixed-body reflection and transmission (T includes the incident wave) */
    double complex reflection, transmission;
    /* far-field amplitudes of the unit-velocity radiation potentials:
     * phi_j -> amp_plus[j] Z0(z) e^{ik x} (x -> +inf), amp_minus[j] Z0(z) e^{-ik x} (x -> -inf),
     * Z0 = cosh k(z+h)/cosh kh.  Units m^2/s per (m/s or rad/s). */
    double complex radiation_amp_plus[3], radiation_amp_minus[3];
    double energy_residual; /* |R|^2 + |T|^2 - 1 (fixed body) */
    double solver_residual; /* max relative residual ||Ax-b||/||b|| over the solves, 0 if n/a */
    double flops;           /* factorisation flop count (UMFPACK), 0 if n/a */
} lw_hydro_point;

/* Geometry of the floating section that the hydrostatics need, per unit length. */
typedef struct lw_section_props {
    double displaced_area;      /* A, m^2 (volume per unit length) */
    double centre_of_buoyancy_x, centre_of_buoyancy_z; /* m */
    double waterline_left, waterline_right; /* outermost x where the body meets z = 0, m */
    double waterplane_breadth;  /* overall breadth B = right - left, m (the B of nondim_freq) */
    /* The waterplane is the part of z = 0 inside the body: one segment per hull (a twin hull
     * or catamaran has two, the free surface of the gap between them is not waterplane). */
    int n_waterplane_segments;
    double waterplane_area;     /* sum of the segments' lengths, m^2 per m (heave stiffness) */
    double waterplane_centre_x; /* centroid of the segments, m */
    /* second moment of the segments about x = waterplane_centre_x, per unit length, m^3
     * (one segment of length B: B^3/12) */
    double waterplane_inertia;
} lw_section_props;

/* The first-order potentials on the body's wetted surface at one frequency, at the solver's
 * body quadrature points (for the near-field mean drift force, drift.h).  Layout [j n + q]:
 * j = 0, 1, 2 the radiation potentials per unit body velocity (sway, heave, roll), j = 3 the
 * diffraction potential phi_I + phi_S per m of incident amplitude.  dphi_ds is the derivative
 * along the unit tangent (tx, tz); the normal derivative is the body condition itself
 * (n_j for the radiation potentials, 0 for the diffraction potential).  The waterline points
 * are where the body meets z = 0 (0 to 2 of them), with the potentials there. */
typedef struct lw_body_field {
    int n_points;
    const double *x, *z, *nx, *nz, *tx, *tz, *weight; /* borrowed from the solver */
    double complex *phi, *dphi_ds;                    /* 4 n_points each */
    int n_waterline;
    double waterline_x[2], waterline_nx[2], waterline_nz[2];
    double complex waterline_phi[2][4];
    int waterline_node[2]; /* the solver's own node numbers */
    struct lw_body_field_private *priv; /* the solver's (point map, corner fits) */
} lw_body_field;

/* Evaluate the hydrodynamics of a section at one frequency (FEM plan, eigenfunction
 * method, or anything else): fills *out, returns a status.  ctx is the solver's own. */
typedef int (*lw_hydro_eval_fn)(void *ctx, double omega, lw_hydro_point *out, lw_error *err);
/* The same at n frequencies omega[0..n-1] into out[0..n-1] (the solver may run them in
 * parallel; each out[i] equals what the single evaluation gives). */
typedef int (*lw_hydro_batch_fn)(void *ctx, const double *omega, int n, lw_hydro_point *out,
                                 lw_error *err);

#endif
