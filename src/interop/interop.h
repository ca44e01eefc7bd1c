/* interop.h: leeward's results in other tools' formats (issue 18): a NetCDF file in the
 * layout of Capytaine's assemble_dataset (netcdf_out.c) and WAMIT's numeric output files
 * .1, .3 and .hst (wamit_out.c).  docs/interop.md states the conventions and the mapping of
 * the section's three modes onto a 3D body's; in short: sway -> Surge (WAMIT mode 1),
 * heave -> Heave (3), roll -> Pitch (5) with the sign reversed (roll is counter-clockwise
 * in the x-z plane, pitch is the right-handed rotation about +y, which is clockwise there).
 * Each file is written through a temporary and renamed into place (csv.h). */
#ifndef LW_INTEROP_H
#define LW_INTEROP_H

#include <complex.h>

#include "hydro_types.h"
#include "lw_error.h"
#include "motion.h"

/* Capytaine's dof labels and WAMIT's mode numbers of the section's modes 1, 2, 3, and the
 * sign that turns a section value of the mode into the 3D one (pitch = -roll). */
extern const char *const lw_interop_dof_label[3];
extern const int lw_interop_wamit_mode[3];
extern const double lw_interop_dof_sign[3];

/* What the writers need besides the results. */
typedef struct lw_interop_meta {
    const char *case_source;  /* the case file's path, or "(built-in)" */
    const char *version;      /* leeward's version */
    lw_water water;
    double rotation_x, rotation_z; /* the rotation centre of roll = pitch, m */
    double body_length;       /* L along the axis, m; 0 when the case gives none */
    double wamit_ulen;        /* WAMIT's ULEN, m (> 0) */
    /* the wetted contour as straight segments (x0, z0, x1, z1 each), for the Froude-Krylov
     * force; mesh_chords: a mesh's curved edges are chords (said in the file) */
    const double *contour;
    int n_contour;
    int mesh_chords;
} lw_interop_meta;

/* leeward's version (meson's project version), for the files' attributes. */
const char *lw_interop_version(void);

/* 1 when this leeward was built with the NetCDF-C library (meson -Dnetcdf). */
int lw_netcdf_available(void);

/* The Froude-Krylov force of the incident wave alone, F_j = -\int_S p_I n_j dS with
 * p_I = rho g cosh k(z+h)/cosh kh e^{ikx} (docs/conventions.md), section modes, per unit
 * length and m of wave amplitude, e^{-i omega t}; integrated on the contour's segments
 * (Gauss-Legendre, at most 0.5 rad of kx per piece). */
int lw_interop_froude_krylov(const lw_interop_meta *m, double k0, double complex fk[3],
                             lw_error *err);

/* DIR/coefficients.nc from a hydro sweep (n frequencies). */
int lw_netcdf_write_coefficients(const char *dir, const lw_interop_meta *m,
                                 const lw_hydro_point *p, int n, lw_error *err);
/* DIR/rao.nc from a motion sweep: RAO, moored Kt, Kr, R, T, and the whole structure's
 * inertia, hydrostatic and mooring matrices (3D dofs). */
int lw_netcdf_write_rao(const char *dir, const lw_interop_meta *m, const lw_motion_point *mp,
                        int n, const double mass[3][3], const double restoring[3][3],
                        const double mooring[3][3], lw_error *err);

/* DIR/PREFIX.1 (added mass, damping) and DIR/PREFIX.3 (exciting forces) of the 3D body of
 * length m->body_length (> 0), nondimensionalised with ULEN = m->wamit_ulen. */
int lw_wamit_write_coefficients(const char *dir, const char *prefix, const lw_interop_meta *m,
                                const lw_hydro_point *p, int n, lw_error *err);
/* DIR/PREFIX.hst: the hydrostatic and gravitational restoring (whole structure, restoring[][]
 * of the section's modes, lw_body_hydrostatics). */
int lw_wamit_write_hst(const char *dir, const char *prefix, const lw_interop_meta *m,
                       const double restoring[3][3], lw_error *err);

/* A WAMIT prefix is a file name: not empty, no '/', not starting with '.', printable. */
int lw_wamit_check_prefix(const char *prefix, lw_error *err);

#endif
