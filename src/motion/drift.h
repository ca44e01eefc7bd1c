/* drift.h: the mean (second-order) wave drift force on a 2D section in regular waves, per
 * unit length and per m^2 of incident wave amplitude, by two independent routes:
 *  - far field (momentum flux through vertical planes far up- and down-wave, finite depth):
 *      F_x = (rho g / 2) n (1 + |R|^2 - |T|^2),  n = c_g / c = (1 + 2kh / sinh 2kh) / 2
 *    with the body's reflection R and transmission T (fixed or moored; docs/verification.md §1.8;
 *    Longuet-Higgins 1977, Maruo 1960 in finite depth, without the set-down of the mean level);
 *  - near field, direct pressure integration over the mean wetted surface S0 of the moving body
 *    (Pinkster 1980; Ogilvie 1983 in 2D), n out of the body into the fluid, F = -\int p n:
 *      waterline   -(rho g / 2) <zeta_r^2> n / |n_x|     at each waterline point,
 *                  zeta_r = (i omega / g) phi - (xi_2 + theta (x - x_c)) the relative elevation;
 *      velocity    +(rho / 2) \int <|grad Phi|^2> n dS;
 *      motion      +rho \int <X . grad Phi_t> n dS,  X = (xi_1 - theta (z - z_c), xi_2 + theta (x - x_c));
 *      rotation    <theta x F1>: F_x -= <theta F1_z>, F_z += <theta F1_x>, F1 = -\int p1 n dS,
 *                  p1 = i omega rho phi - rho g X_z (the first-order pressure force);
 *      hydrostatic the second-order rotation of the points, X_z2 = -theta^2 (z - z_c) / 2, and of
 *                  the static buoyancy rho g A (heave only).
 *    The roll moment is about the body's own (moving) rotation centre, in the body frame, so
 *    it has no rotation term.  <a b> = Re(a conj b) / 2 for complex amplitudes (e^{-i omega t}).
 * The far field gives the horizontal force only; the near field gives all three and is the only
 * source of the heave force and roll moment.  Both agree in sway to the FEM's accuracy on the
 * body (tests/motion/test_drift.c); heave and roll are checked against the control-surface
 * ("middle-field") form of the velocity term, which avoids the keel corners
 * (tests/motion/test_drift_middle_field.c: within 1e-3 on the built-in default mesh). */
#ifndef LW_DRIFT_H
#define LW_DRIFT_H

#include <complex.h>

#include "lw_error.h"
#include "hydro_types.h"

/* Near-field terms, per unit length per m^2 of amplitude: [0] sway N/m, [1] heave N/m,
 * [2] roll N m/m. */
typedef struct lw_drift_terms {
    double waterline[3], velocity[3], motion[3], rotation[3], hydrostatic[3];
    double total[3];
} lw_drift_terms;

/* n = c_g / c of the wave of wavenumber k in depth h. */
double lw_drift_group_factor(double k, double h);

/* Far-field mean sway drift force per unit length per m^2 of amplitude (N/m/m^2). */
double lw_drift_far_field(const lw_water *water, double k, double complex reflection,
                          double complex transmission);

/* Near-field mean drift force of the body moving with xi (sway m, heave m, roll rad per m of
 * wave amplitude; all zero for the fixed body) in the field f of frequency omega (rad/s),
 * rotation centre (x_c, z_c) of the field's radiation potentials, displaced area A (m^2).
 * Refuses a field without its two waterline points (LW_EINVAL). */
int lw_drift_near_field(const lw_water *water, double omega, double x_c, double z_c,
                        double displaced_area, const lw_body_field *f, const double complex xi[3],
                        lw_drift_terms *out, lw_error *err);

/* The near-field drift as the real quadratic function of the motions it is (every term is the
 * mean product of two quantities affine in xi), y = (Re xi_1, Re xi_2, Re xi_3, Im xi_1, Im xi_2,
 * Im xi_3):  D_i(y) = c_i + g_i . y + y^T H_i y / 2.  Built once per frequency from the body field
 * (28 evaluations of lw_drift_near_field: exact differences of a quadratic), it gives the drift of
 * any motion at that frequency without the field: the motions re-solved for another linearised
 * mooring (the offset equilibrium, issue 13) need no further hydrodynamic solve. */
typedef struct lw_drift_form {
    double c[3], g[3][6], H[3][6][6];
} lw_drift_form;

int lw_drift_near_field_form(const lw_water *water, double omega, double x_c, double z_c,
                             double displaced_area, const lw_body_field *f, lw_drift_form *out,
                             lw_error *err);
/* D (total near-field force: sway N/m, heave N/m, roll N m/m per m^2 of amplitude) at xi */
void lw_drift_form_eval(const lw_drift_form *q, const double complex xi[3], double out[3]);

#endif
