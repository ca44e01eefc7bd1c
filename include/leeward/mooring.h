/* mooring.h: a set of mooring line groups attached to a 2D body, solved once at the rest
 * position, and the linearised restoring stiffness they give the body in sway (x),
 * heave (z) and roll (about (x_c, z_c), counter-clockwise; docs/conventions.md).
 * Stiffness, static force and tension sensitivity are for the WHOLE STRUCTURE: every line
 * of a group counts (the group has `count` identical lines in parallel).
 *
 * Body stiffness of one line (seed 001 eqs. 33-38, derived exactly here): with the lever
 * arm r = (x_f - x_c, z_f - z_c), the fairlead moves by G xi, G = [[1, 0, -r_z], [0, 1, r_x]],
 * and the generalised force is Q = (f_x, f_z, r' x f) with r' the lever arm rotated by the
 * roll angle.  K = -dQ/dxi = G^T K_f G + diag(0, 0, r . f): the last term is the geometric
 * stiffness of the line force f acting on the rotated lever arm (docs/verification.md §2).
 * K is symmetric. */
#ifndef LW_MOORING_H
#define LW_MOORING_H

#include "catenary.h"
#include "lw_error.h"

typedef struct lw_mooring lw_mooring;

/* Copy and solve the n_lines definitions (n_lines >= 0; lines may be NULL when 0) at the
 * rest position; (x_c, z_c) is the roll centre.  On error *m is NULL and err says which
 * line failed and why (codes of lw_catenary_solve, LW_ENOMEM). */
int lw_mooring_create(lw_mooring **m, const lw_line_spec *lines, int n_lines, double x_c,
                      double z_c, lw_error *err);
void lw_mooring_free(lw_mooring **m);

int lw_mooring_n_lines(const lw_mooring *m);
/* Line group i (0-based) at rest: its definition and the state of ONE of its lines;
 * NULL when i is out of range. */
const lw_line_spec *lw_mooring_line_spec(const lw_mooring *m, int i);
const lw_line_state *lw_mooring_line(const lw_mooring *m, int i);
void lw_mooring_rotation_centre(const lw_mooring *m, double *x_c, double *z_c);

/* Total restoring stiffness, whole structure: K[i][j] = -dQ_i/dxi_j, (sway, heave, roll);
 * units N/m, N/rad (= N m/m), N m/rad. */
void lw_mooring_stiffness(const lw_mooring *m, double K[3][3]);
/* The same for line group i (count lines); zero when i is out of range. */
void lw_mooring_line_stiffness(const lw_mooring *m, int i, double K[3][3]);
/* Change of the fairlead tension of ONE line of group i per unit body sway, heave, roll
 * (N/m, N/m, N/rad): the mooring force amplitude is dT . xi (seed eq. 40). */
void lw_mooring_tension_sensitivity(const lw_mooring *m, int i, double dT_dxi[3]);
/* Total static force of all lines on the body at rest: F_x, F_z (N) and the moment about
 * (x_c, z_c) (N m, counter-clockwise positive). */
void lw_mooring_static_force(const lw_mooring *m, double F[3]);
/* Static fairlead tension of one line of group i over its breaking load; NAN when the line
 * has no breaking load (or i is out of range). */
double lw_mooring_line_utilisation(const lw_mooring *m, int i);

#endif
