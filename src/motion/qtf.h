/* qtf.h: the difference-frequency quadratic transfer function (QTF) of the 2D section, sway,
 * heave and roll, per unit length and per m^2 of wave amplitude (issue 13 point 2), and the
 * slow-drift force spectrum it gives.
 *
 * A bichromatic (or irregular) sea of components a_i at omega_i gives the slow force
 *     F(t) = Re sum_i sum_j a_i conj(a_j) T(omega_i, omega_j) e^{-i (omega_i - omega_j) t},
 * T Hermitian, T(omega_j, omega_i) = conj T(omega_i, omega_j), and T(omega, omega) the mean
 * drift coefficient D(omega) of drift.h.
 *
 * What T contains here: its QUADRATIC PART only, the near-field pressure integration of
 * drift.h (Pinkster 1980) generalised to two frequencies: every term of drift.c is the mean of
 * a product of two first-order quantities, <a b> = Re(a conj b) / 2; at two frequencies the
 * product's difference-frequency amplitude is (a_i conj(b_j) + conj(a_j) b_i) / 4 (its
 * Hermitian part), which at omega_i = omega_j is <a b> exactly.  The same five terms:
 *   waterline   -(rho g / 2) zr_i conj(zr_j) / 2 n / |n_x|
 *   velocity    (rho / 2) \int grad phi_i . conj(grad phi_j) / 2 n dS
 *   motion      rho \int (X_i . conj(G_j) + conj(X_j) . G_i) / 4 n dS,  G = grad Phi_t
 *   rotation    -(theta_i conj(F1z_j) + conj(theta_j) F1z_i) / 4 (sway), + with F1x (heave)
 *   hydrostatic rho g X_z2 n, X_z2 = -(theta_i conj(theta_j) / 2)(z - z_c) / 2, and the
 *               buoyancy -(theta_i conj(theta_j) / 2) rho g A / 2 (heave).
 * NOT included: the force of the second-order difference-frequency potential (the free-surface
 * forcing by the first-order products, the bound set-down long wave; Molin 1979).  It vanishes
 * on the diagonal (the mean drift is complete without it) and grows with mu = omega_j -
 * omega_i; the run says so on the screen (src/cli/motion_commands.c) and README.md states it.
 *
 * Force spectrum of the slow-drift force (Pinkster 1980; Newman 1974 for its approximation):
 *     S_F(mu) = 8 \int S(omega) S(omega + mu) |T(omega, omega + mu)|^2 d omega,
 * with T interpolated bilinearly on the table's grid and 0 outside it. */
#ifndef LW_QTF_H
#define LW_QTF_H

#include <complex.h>

#include "lw_error.h" /* before hydro_types.h */
#include "hydro_types.h"
#include "spectrum.h"

/* Terms of one pair, per unit length per m^2: [0] sway N/m, [1] heave N/m, [2] roll N m/m. */
typedef struct lw_qtf_terms {
    double complex waterline[3], velocity[3], motion[3], rotation[3], hydrostatic[3];
    double complex total[3];
} lw_qtf_terms;

/* The first-order state of the body at n frequencies on the body quadrature points (the
 * geometry of one body field; the potentials copied frequency by frequency), so that any
 * pair can be formed after the fields are gone. */
typedef struct lw_qtf_body lw_qtf_body;

/* For n_freq frequencies of the body field geometry (its points and waterline; the field's
 * potentials are not read here), rotation centre (x_c, z_c), displaced area A (m^2).
 * Refuses a field without its two waterline points or with a horizontal surface there. */
int lw_qtf_body_create(lw_qtf_body **out, int n_freq, const lw_water *water, double x_c,
                       double z_c, double displaced_area, const lw_body_field *geometry,
                       lw_error *err);
void lw_qtf_body_free(lw_qtf_body **q);
/* Frequency i (0 <= i < n_freq): omega (rad/s), the field f filled at omega (the same mesh as
 * the geometry), the motions xi (sway m, heave m, roll rad per m of amplitude; 0 = fixed). */
int lw_qtf_body_set(lw_qtf_body *q, int i, double omega, const lw_body_field *f,
                    const double complex xi[3], lw_error *err);
int lw_qtf_body_count(const lw_qtf_body *q);
double lw_qtf_body_omega(const lw_qtf_body *q, int i);
/* T(omega_i, omega_j) term by term (both frequencies set). */
int lw_qtf_pair(const lw_qtf_body *q, int i, int j, lw_qtf_terms *out, lw_error *err);

/* A tabulated QTF component: n >= 2 ascending frequencies omega (rad/s) and T[i n + j]
 * (any unit per m^2, e.g. whole structure N/m^2). */
typedef struct lw_qtf_grid {
    int n;
    const double *omega;
    const double complex *T;
} lw_qtf_grid;

/* T at (w1, w2) by bilinear interpolation, 0 outside the grid. */
double complex lw_qtf_grid_eval(const lw_qtf_grid *g, double w1, double w2);
/* S_F(mu) above (unit^2 s/rad); the same inner rule as slow_drift.c's Newman spectrum. */
double lw_qtf_force_spectrum(const lw_spectrum *sp, const lw_qtf_grid *g, double mu);
/* for lw_slow_drift_compute_with: ctx is a const lw_qtf_grid * */
double lw_qtf_force_spectrum_fn(const void *ctx, const lw_spectrum *sp, double mu);

#endif
