/* spectrum.h: one-sided wave spectra for irregular seas, normalised so that the zeroth moment
 * is exactly m0 = H_s^2/16 (4 sqrt(m0) = H_s).  Densities are given per Hz (m^2/Hz) and per
 * rad/s (m^2 s/rad); S(omega) = S(f) / (2 pi). */
#ifndef LW_SPECTRUM_H
#define LW_SPECTRUM_H

#include "lw_error.h"

typedef enum lw_spectrum_kind {
    LW_SPECTRUM_BRETSCHNEIDER = 0,
    LW_SPECTRUM_PIERSON_MOSKOWITZ = 1,
    LW_SPECTRUM_JONSWAP = 2
} lw_spectrum_kind;

typedef struct lw_spectrum {
    lw_spectrum_kind kind;
    double hs;            /* significant wave height H_s, m */
    double fp_hz;         /* peak frequency, Hz (T_p = 1/f_p) */
    double gamma;         /* JONSWAP peak enhancement (1 for the others) */
    double sigma_a;       /* JONSWAP width below the peak (0.07) */
    double sigma_b;       /* JONSWAP width above the peak (0.09) */
    double normalisation; /* factor that makes m0 = H_s^2/16 exactly (1 unless JONSWAP) */
} lw_spectrum;

/* Bretschneider: S(f) = (5/16) H_s^2 f_p^4 f^-5 exp(-5/4 (f_p/f)^4). */
int lw_spectrum_bretschneider(lw_spectrum *s, double hs, double fp_hz, lw_error *err);
/* Pierson-Moskowitz in its (H_s, T_p) form: the same shape as Bretschneider. */
int lw_spectrum_pierson_moskowitz(lw_spectrum *s, double hs, double tp_s, lw_error *err);
/* JONSWAP: the PM shape times gamma^exp(-(f - f_p)^2 / (2 sigma^2 f_p^2)), sigma = 0.07 for
 * f <= f_p and 0.09 above, scaled (numerically, to ~1e-13) so that m0 = H_s^2/16. */
int lw_spectrum_jonswap(lw_spectrum *s, double hs, double tp_s, double gamma, lw_error *err);
/* JONSWAP with chosen widths sigma_a (f <= f_p) and sigma_b (f > f_p). */
int lw_spectrum_jonswap_widths(lw_spectrum *s, double hs, double tp_s, double gamma,
                               double sigma_a, double sigma_b, lw_error *err);

/* Spectral density S(f), m^2/Hz (0 for f <= 0). */
double lw_spectrum_density_hz(const lw_spectrum *s, double f_hz);
/* Spectral density S(omega), m^2 s/rad (0 for omega <= 0). */
double lw_spectrum_density_omega(const lw_spectrum *s, double omega);
/* Zeroth moment of the whole spectrum, m^2 (= H_s^2/16). */
double lw_spectrum_m0(const lw_spectrum *s);
/* Fraction of m0 between f_lo and f_hi (0 <= f_lo < f_hi), for reporting what a band misses. */
double lw_spectrum_band_fraction(const lw_spectrum *s, double f_lo_hz, double f_hi_hz);
/* "bretschneider", "pierson_moskowitz", "jonswap" */
const char *lw_spectrum_name(lw_spectrum_kind kind);

#endif
