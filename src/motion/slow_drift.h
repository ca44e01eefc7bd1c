/* slow_drift.h: mean and slow-drift sway in irregular long-crested seas (issue 13).
 *   mean force      F = 2 \int S(omega) D(omega) d omega               (per component)
 *   slow-drift force spectrum, Newman's (1974) approximation of the difference-frequency
 *   QTF by the mean drift coefficient at the mid frequency:
 *                   S_F(mu) = 8 \int S(omega) S(omega + mu) D(omega + mu/2)^2 d omega
 *   low-frequency sway  x(mu) = F(mu) / (K - M mu^2 - i mu B),  B = 2 zeta sqrt(K M),
 *   m0 = \int |H|^2 S_F d mu, m2 = \int mu^2 |H|^2 S_F d mu, significant 4 sqrt(m0).
 * D(omega) is tabulated by the caller (whole structure, N per m^2 of wave amplitude) on an
 * ascending grid covering the spectrum; it is interpolated linearly between the samples and
 * taken as 0 outside.  Newman's approximation is good when the sway natural frequency is
 * far below the wave frequencies; slow_drift reports how far (in_band when it is not: the
 * difference-frequency QTF would then be needed: lw_slow_drift_compute_with takes another
 * S_F, e.g. qtf.h's from the QTF table of drift.qtf: full). */
#ifndef LW_SLOW_DRIFT_H
#define LW_SLOW_DRIFT_H

#include "lw_error.h"
#include "spectrum.h"

typedef struct lw_slow_drift {
    double mean_force[3];    /* 2 \int S D: sway N, heave N, roll N m (whole structure) */
    double stiffness;        /* K, N/m (the mooring's sway stiffness) */
    double mass;             /* M, kg (body plus low-frequency added mass) */
    double damping_fraction; /* zeta */
    double damping;          /* B, N s/m */
    double omega_n;          /* sqrt(K / M), rad/s */
    double force_m0;         /* \int S_F, N^2 */
    double m0, m2;           /* low-frequency sway, m^2, m^2/s^2 */
    double significant;      /* 4 sqrt(m0), m */
    int in_band;             /* omega_n inside the wave band (above 0.4 of the peak frequency) */
} lw_slow_drift;

/* n >= 2 samples omega[i] (rad/s, ascending), D[3 i + j] (j = sway, heave, roll). */
int lw_slow_drift_compute(const lw_spectrum *sp, int n, const double *omega, const double *D,
                          double stiffness, double mass, double damping_fraction,
                          lw_slow_drift *out, lw_error *err);

/* A slow-drift force spectrum S_F(mu), N^2 s/rad (ctx: the caller's table). */
typedef double (*lw_force_spectrum_fn)(const void *ctx, const lw_spectrum *sp, double mu);

/* The same with S_F from sf (the mean force still 2 \int S D from the table D, whose omega
 * grid also bounds mu to omega[n-1] - omega[0]). */
int lw_slow_drift_compute_with(const lw_spectrum *sp, int n, const double *omega,
                               const double *D, lw_force_spectrum_fn sf, const void *sf_ctx,
                               double stiffness, double mass, double damping_fraction,
                               lw_slow_drift *out, lw_error *err);

/* S_F(mu) of the table (for tests and the plots), N^2 s/rad. */
double lw_slow_drift_force_spectrum(const lw_spectrum *sp, int n, const double *omega,
                                    const double *D, double mu);

#endif
