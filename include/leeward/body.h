/* body.h: the rigid floating body of the motion problem: whole-structure mass, centre of
 * gravity, roll inertia and length; its mass matrix and hydrostatic restoring matrix about the
 * rotation centre (x_c, z_c) that the hydrodynamic solver used (docs/conventions.md:
 * modes 1 sway, 2 heave, 3 roll about (x_c, z_c), counter-clockwise positive). */
#ifndef LW_BODY_H
#define LW_BODY_H

#include "lw_error.h"
#include "hydro_types.h"

typedef struct lw_body {
    double mass;         /* whole structure, kg */
    double cog_x, cog_z; /* centre of gravity, m (z up from the still water line) */
    double roll_inertia; /* about the axis through the CoG along the breakwater, kg m^2 */
    double length;       /* L, length of the structure along its axis, m */
} lw_body;

/* What the hydrostatics give besides the matrix, for printing and checks. */
typedef struct lw_hydrostatics {
    double metacentric_height; /* GM = I_wp/A + z_B - z_G, m (from the section geometry) */
    double metacentric_radius; /* BM = I_wp/A, m */
    double displaced_mass;     /* rho A L, kg (compare with the body mass) */
    double mass_mismatch;      /* (mass - rho A L)/(rho A L): nonzero means the body is not in
                                  vertical equilibrium at this draft */
} lw_hydrostatics;

/* Validate a body: mass, inertia, length > 0, all finite. */
int lw_body_check(const lw_body *body, lw_error *err);

/* Section properties of a rectangle of breadth B and draft T centred at x = x_centre. */
int lw_section_props_rectangle(double breadth, double draft, double x_centre,
                               lw_section_props *props, lw_error *err);

/* Rigid-body mass matrix of the whole structure about (x_c, z_c) (output M[3][3]).
 * A body point moves by dx = xi1 - theta (z - z_c), dz = xi2 + theta (x - x_c), so the kinetic
 * energy of the mass m at G and the inertia I_G give
 *   M = [ m            0              -m (z_G - z_c)                      ]
 *       [ 0            m               m (x_G - x_c)                      ]
 *       [ -m(z_G-z_c)  m (x_G - x_c)   I_G + m((x_G-x_c)^2 + (z_G-z_c)^2) ]. */
int lw_body_mass_matrix(const lw_body *body, double x_c, double z_c, double mass_matrix[3][3],
                        lw_error *err);

/* Hydrostatic restoring matrix C of the whole structure about (x_c, z_c) (restoring force
 * -C xi).  With the waterline from x_l to x_r (centre x_f, breadth B_wp, second moment
 * I_wp = B_wp^3/12 about x_f), displaced area A and centre of buoyancy z_B, per unit length:
 *   C_22 = rho g B_wp                       (the waterplane rises by xi2 + theta (x - x_c))
 *   C_23 = C_32 = rho g B_wp (x_f - x_c)    (heave-roll coupling, zero when x_f = x_c)
 *   C_33 = rho g (I_wp + B_wp (x_f - x_c)^2 + A (z_B - z_c)) - (m g / L)(z_G - z_c)
 * (the waterplane term is rho g \int (x - x_c)^2 dx over the waterline; the buoyancy acting at
 * B and the weight at G rotate with the body about (x_c, z_c), their moments change by
 * rho g A (z_B - z_c) theta and -(m/L) g (z_G - z_c) theta).  Sway has no restoring.
 * The matrix returned is these values times L (the mass term uses the whole mass m).
 * info (may be NULL) receives GM and the displaced mass. */
int lw_body_hydrostatics(const lw_body *body, const lw_section_props *section,
                         const lw_water *water, double x_c, double z_c, double restoring[3][3],
                         lw_hydrostatics *info, lw_error *err);

#endif
