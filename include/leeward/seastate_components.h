/* seastate_components.h: an offshore irregular sea discretised into wave components.
 * Pierson-Moskowitz or JONSWAP frequency spectra given by (H_s, T_p, gamma), optional
 * cos^2s directional spreading with Mitsuyasu's s(f) from Goda's s_max, N first-order
 * components and the difference-frequency bound long waves of every pair (setdown.h). */
#ifndef LW_SEASTATE_COMPONENTS_H
#define LW_SEASTATE_COMPONENTS_H

#include "lw_error.h"

typedef enum lw_wf_spectrum_type { LW_WF_SPECTRUM_PM = 0, LW_WF_SPECTRUM_JONSWAP = 1 } lw_wf_spectrum_type;

typedef struct lw_sea_state {
    lw_wf_spectrum_type spectrum;
    double hs;             /* significant wave height H_s = 4 sqrt(m0), m */
    double tp;             /* peak period, s */
    double gamma;          /* JONSWAP peak enhancement (1 = PM); ignored for PM */
    double direction_deg;  /* mean direction (docs/conventions.md: travel, from +x, ccw; -90 = at coast) */
    double s_max;          /* Goda's s_max (10 wind sea, 25 / 75 swell); <= 0: long-crested */
    int n_frequencies;     /* frequency bins (>= 1) */
    int n_directions;      /* direction bins (>= 1; 1 = long-crested) */
    double f_min_over_fp;  /* frequency range of the bins, relative to f_p (e.g. 0.5) */
    double f_max_over_fp;  /* (e.g. 3.0) */
    double spread_half_width_deg; /* direction bins cover mean +- this (e.g. 90) */
    /* long-wave pairs whose |bound amplitude| is below this fraction of the largest are skipped
     * (0 keeps all N(N-1)/2 pairs) */
    double long_wave_cutoff;
} lw_sea_state;

/* Fill a sea state with the defaults above (PM, gamma 3.3, 40 frequencies, 1 direction,
 * 0.5..3 f_p, +-90 deg, cutoff 0); hs, tp and direction still to be set by the caller. */
void lw_sea_state_defaults(lw_sea_state *sea);

/* The frequency spectra are the one spectrum module's (src/core/spectrum.h:
 * Pierson-Moskowitz in (H_s, T_p) and JONSWAP, m0 = H_s^2/16 exactly). */

/* Mitsuyasu's spreading parameter: s = s_max (f/f_p)^5 (f <= f_p), s_max (f/f_p)^-2.5 above
 * (Goda 1985). */
double lw_spreading_s(double f, double fp, double s_max);

/* The discretised sea.  First-order component j: eta_j = Re[a_j e^{i(k_j . x - omega_j t)}]
 * with real a_j = sqrt(2 S(f_j, theta_j) df dtheta) (random phases are the caller's).
 * Long-wave component m from the pair (first[m], second[m]), omega_first > omega_second:
 * offshore complex amplitude amplitude[m] e^{i(psi_first - psi_second)}, amplitude = G a_p a_q
 * (signed, setdown.h), frequency omega_p - omega_q, direction of k_p - k_q.  Pairs of equal
 * frequency (static set-down), pairs whose difference travels away from the coast, and pairs
 * below long_wave_cutoff are left out. */
typedef struct lw_sea_components {
    int n_first;
    double *omega, *direction, *amplitude; /* rad/s, rad, m */
    int n_long;
    double *long_omega, *long_direction, *long_amplitude;
    int *long_first, *long_second;
    double m0_spectrum;   /* H_s^2/16 of the given spectrum, m^2 */
    double m0_components; /* sum a_j^2 / 2 of the kept first-order components, m^2 */
    double hs_long_offshore; /* 4 sqrt(sum amplitude^2/2) of the long waves offshore, m */
} lw_sea_components;

/* Build the components for depth h and gravity g.  The sea state is validated (message names
 * the key and its range).  Free with lw_sea_components_free. */
int lw_sea_components_create(lw_sea_components **out, const lw_sea_state *sea, double depth,
                             double gravity, lw_error *err);
void lw_sea_components_free(lw_sea_components **comps);

/* Validate a sea state: LW_EINVAL with "sea_state.KEY = value: must be ..." on failure. */
int lw_sea_state_validate(const lw_sea_state *sea, lw_error *err);

#endif
