/* wavefield.h: the complex wave field between a straight coast and a detached breakwater
 * (seed 000, "Wave field"): diffraction (sommerfeld.h), transmission (transmission.h), coast
 * reflection (coast.h) and the second-order long waves of an irregular sea
 * (seastate_components.h), per unit offshore incident amplitude.
 *
 * Plan view (docs/conventions.md, "Ship behind the detached breakwater"): coast y = 0, sea
 * y > 0, breakwater on y = y_bw from x = -L_b/2 to +L_b/2; direction theta = travel direction
 * from +x, counter-clockwise (-90 deg travels straight at the coast).  Time factor e^{-i omega t};
 * every complex value is relative to the offshore incident wave exp(i k (x cos theta + y sin theta)),
 * i.e. PHASE REFERENCED TO THE INCIDENT CREST AT THE ORIGIN (0, 0) (on the coastline, midway along
 * the breakwater).
 *
 * The parts at a point (x, y), incident wave direction theta:
 *  diffracted  U(x, y; theta): breakwater alone, incident + scattered, no transmission, no coast:
 *              for k L_b < LW_WF_BEM_MAX_KL the boundary-element solution of the rigid strip
 *              (strip_bem.h, exact to ~1e-4), above it the two-head Sommerfeld superposition
 *              (sommerfeld.h), whose error against the BEM is 0.33 / 0.19 / 0.087 / 0.039 / 0.030
 *              at k L_b = 2 / 5 / 10 / 20 / 30 (tests/wavefield/test_detached_bem.c).  Every part
 *              below (transmission, coast image, long waves) uses this U.
 *  transmitted T e^{i k y_bw sin theta} [I_t(x, y) - U(x, y; theta_t) e^{-i k y_bw sin theta_t}]
 *              in the lee (y < y_bw), 0 on the sea side: the plane wave I_t = exp(i k (x cos theta_t
 *              + (y - y_bw) sin theta_t)) passed through the breakwater strip and diffracted by the
 *              same heads (the field of the strip acting as an aperture: the wave the breakwater
 *              removed, I_t - U, is about I_t deep in the shadow and vanishes outside it).  T is the
 *              complex transmission: real K_t >= 0 for the empirical formulae (the transmitted wave is
 *              IN PHASE WITH THE INCIDENT WAVE AT THE BREAKWATER AXIS (0, y_bw); phase shifts of
 *              overtopping are unknown, seed 000), or the caller's T(omega) of a floating breakwater
 *              (phase referenced to the section centre, which is (0, y_bw)).  theta_t: direction of
 *              the transmitted wave (transmission.h; theta for floating breakwaters).
 *  reflected   K_r [diffracted + transmitted](x, -y): the coast y = 0 as a mirror.  The image-point
 *              field is the field of the image breakwater (y = -y_bw) for the reflected incident
 *              direction -theta, so diffracted + reflected satisfies the wall condition d/dy = 0 at
 *              y = 0 exactly when K_r = 1.  Waves reflected by the coast are not diffracted again by
 *              the breakwater's lee face (no multiple reflections between coast and breakwater).
 *  total       the sum.
 * Long waves (second order, released as free waves behind the breakwater): the same with the free
 * wavenumber of their frequency, K_r = 1, and the transmission of the short waves that force them
 * (the empirical K_t of (H_s, T_p), or T(omega) of the floating breakwater at the long-wave
 * frequency). */
#ifndef LW_WAVEFIELD_H
#define LW_WAVEFIELD_H

#include <complex.h>

#include "progress.h"
#include "lw_error.h"
#include "hydro_types.h"
#include "seastate_components.h"
#include "transmission.h"

typedef enum lw_breakwater_type {
    LW_BREAKWATER_RUBBLE_MOUND = 0, /* permeable, d'Angremond C = 0.64 / Briganti */
    LW_BREAKWATER_IMPERMEABLE = 1,  /* impermeable core, d'Angremond C = 0.80 */
    LW_BREAKWATER_FLOATING = 2      /* caller's T(omega) */
} lw_breakwater_type;

typedef struct lw_breakwater {
    double length;              /* L_b, m */
    double distance_from_coast; /* y_bw, m */
    double crest_height;        /* freeboard R_c above still water, m (< 0: submerged) */
    double crest_width;         /* B, m */
    double seaward_slope;       /* tan(alpha) of the seaward face: a 1:1.5 slope is 1/1.5 */
    lw_breakwater_type type;
    /* reflection factor of the faces applied to the Sommerfeld reflected terms: 1 = fully
     * reflecting (default, exact rigid breakwater), < 1 = an absorbing rubble-mound face */
    double reflection;
    lw_transmission_fn floating_transmission; /* type floating: T(omega), ctx below */
    void *floating_ctx;
    /* type floating, optional: the section's own complex R(omega) (docs/conventions.md, phase
     * referenced to the section centre (0, y_bw)), same ctx.  When given it replaces
     * `reflection` as the factor of the waves reflected by the seaward face, so the field seaward
     * is incident + R x reflected and in the lee T x transmitted: |R|^2 + |T|^2 <= 1 (energy
     * conserved) by construction.  When NULL, `reflection` is used and checked against |T|
     * (LW_WF_ENERGY_GAIN). */
    lw_transmission_fn floating_reflection;
} lw_breakwater;

typedef enum lw_coast_type {
    LW_COAST_BEACH = 0,  /* Battjes (1974) */
    LW_COAST_ROCKY = 1,  /* Seelig & Ahrens (1981), rubble/rocky a = 0.6, b = 6.6 */
    LW_COAST_GIVEN = 2,  /* K_r = reflection */
    LW_COAST_SMOOTH = 3  /* Seelig & Ahrens (1981), smooth slope a = 1.0, b = 5.5 */
} lw_coast_type;

typedef struct lw_coast {
    lw_coast_type type;
    double slope;      /* tan(beta) of the coast (1:40 is 0.025); beach, rocky, smooth */
    double reflection; /* K_r for type given */
} lw_coast;

typedef struct lw_regular_waves {
    int n_periods;
    const double *periods_s;
    int n_directions;
    const double *directions_deg;
    double height; /* H_i, m: enters the transmission and reflection formulae only */
} lw_regular_waves;

typedef struct lw_probe {
    char name[64]; /* no commas (CSV) */
    double x, y;   /* m */
} lw_probe;

typedef struct lw_map_grid {
    double x_min, x_max, y_min, y_max; /* m */
    int nx, ny;                        /* points per axis (>= 2, or 1 with min = max) */
} lw_map_grid;

/* Everything the wavefield command needs; arrays are the caller's. */
typedef struct lw_wavefield_params {
    lw_water water;
    lw_breakwater breakwater;
    lw_coast coast;
    lw_regular_waves regular; /* n_periods = 0: none */
    int has_sea_state;
    lw_sea_state sea_state;
    int n_probes;
    const lw_probe *probes;
    int has_map;
    lw_map_grid map;
    /* progress of the sea-state evaluations (lw_wavefield_set_progress); NULL: none */
    lw_progress_fn progress;
    void *progress_user;
} lw_wavefield_params;

/* Defaults: fresh structures with the documented defaults (rubble mound, reflection 1,
 * beach, PM sea state defaults, water 1025 kg/m^3, g 9.81); sizes to be filled. */
void lw_wavefield_params_defaults(lw_wavefield_params *p);

/* Check every value; on failure LW_EINVAL and a message "KEY = value: must be RANGE", KEY the
 * case-file key (e.g. "breakwater.length"), so the caller can add file:line. */
int lw_wavefield_params_validate(const lw_wavefield_params *p, lw_error *err);
/* The same with options: LW_WF_CHECK_DEFER_TRANSMISSION accepts a floating breakwater whose
 * transmission T(omega) is not set yet (case validation: the command builds it from the case's
 * own section, body and mooring before the wave field is created, which checks it again). */
#define LW_WF_CHECK_DEFER_TRANSMISSION 1u
int lw_wavefield_params_check(const lw_wavefield_params *p, unsigned flags, lw_error *err);

/* The configured geometry and coefficients (copied from the parameters), and a cache of the
 * solved strip BEMs per (k, theta) (a mutex guards it: a handle may be shared by threads, which
 * then take turns; one handle per thread is faster). */
typedef struct lw_wavefield lw_wavefield;

/* Diffraction switch: the strip BEM below this k L_b, the superposition above.  Worst complex
 * error of the superposition in the lee (test_detached_bem.c): 0.33 / 0.19 / 0.087 / 0.039 / 0.030
 * / 0.026 / 0.015 at k L_b = 2 / 5 / 10 / 20 / 30 / 40 / 60, i.e. it falls below ~0.025 only
 * slowly above 40, where it is smaller than the uncertainty of the other parts of the model
 * (empirical transmission, coast image); a BEM solve costs ~7 ms at k L_b = 40 and grows as
 * (k L_b)^3, and the study's short-wave components lie mostly above 40. */
#define LW_WF_BEM_MAX_KL 40.0

/* 1 when the wave field uses the BEM at wavenumber k (k L_b < LW_WF_BEM_MAX_KL). */
int lw_wavefield_uses_bem(const lw_wavefield *wf, double k);

/* The diffracted field U(x, y; theta) at wavenumber k (see top of file): BEM (cached per (k, theta),
 * solved on first use) or superposition.  Prefer lw_wavefield_coefficients + lw_wavefield_point,
 * which solve the BEM up front and report failures. */
double complex lw_wavefield_diffraction(const lw_wavefield *wf, double k, double theta, double x,
                                        double y);

int lw_wavefield_create(lw_wavefield **wf, const lw_water *water,
                        const lw_breakwater *breakwater, const lw_coast *coast, lw_error *err);
void lw_wavefield_free(lw_wavefield **wf);

/* Progress of the long batch evaluations (lw_wavefield_hs, lw_wavefield_component_transfer):
 * fn(user, done, total) in (component x point) units after each block; NULL: none. */
void lw_wavefield_set_progress(lw_wavefield *wf, lw_progress_fn fn, void *user);

/* Warning flags in lw_wf_coefficients.flags: LW_KT_* of transmission.h, and: */
enum {
    LW_WF_KR_CAPPED = 1u << 16,  /* Battjes gave K_r > 1; 1 used */
    /* the breakwater's face reflection K_r and transmission K_t have K_r^2 + K_t^2 > 1: the set
     * creates energy (e.g. the default fully reflecting face, reflection 1, with the empirical
     * K_t of an overtopped rubble mound).  Kept as given, warned and flagged. */
    LW_WF_ENERGY_GAIN = 1u << 17
};

/* The frequency- and direction-dependent coefficients of one wave component. */
typedef struct lw_wf_coefficients {
    double omega;                  /* rad/s */
    double wavenumber;             /* free wavenumber k(omega), rad/m */
    double direction;              /* theta, rad */
    double complex transmission;   /* T (see top of this file) */
    /* factor of the waves reflected by the breakwater's seaward face: `breakwater.reflection`
     * (real) for the empirical types, the section's own R(omega) for a floating breakwater
     * with floating_reflection; 1 - |face_reflection|^2 - |T|^2 is the fraction of the incident
     * energy assumed dissipated in the breakwater (< 0: LW_WF_ENERGY_GAIN) */
    double complex face_reflection;
    double transmitted_direction;  /* theta_t, rad */
    double coast_reflection;       /* K_r */
    unsigned flags;                /* validity warnings (LW_KT_*, LW_WF_*) */
} lw_wf_coefficients;

/* Coefficients for a component of angular frequency omega and direction theta (rad, sin < 0).
 * Also solves (and caches in wf) the strip BEMs this component needs when k L_b is small
 * (LW_ENOMEM / LW_ESINGULAR from there).
 * wave_height and coefficient_period are the H_i and T of the empirical formulae (the height and
 * period of a regular wave; H_s and T_p for the components of a sea state).  long_wave != 0: a
 * released second-order wave (K_r = 1).  Calls the floating T(omega) at omega. */
int lw_wavefield_coefficients(const lw_wavefield *wf, double omega, double theta,
                              double wave_height, double coefficient_period, int long_wave,
                              lw_wf_coefficients *coeffs, lw_error *err);

typedef struct lw_wf_parts {
    double complex diffracted, transmitted, reflected, total;
} lw_wf_parts;

/* The parts at (x, y) per unit offshore amplitude (see top of file).  No allocation when the
 * coefficients came from lw_wavefield_coefficients on this wf and fewer than 256 other
 * (frequency, direction) pairs were prepared since (otherwise the BEM is solved again here,
 * falling back to the superposition if that fails). */
void lw_wavefield_point(const lw_wavefield *wf, const lw_wf_coefficients *coeffs, double x,
                        double y, lw_wf_parts *parts);

/* Ship-module interface: complex transfer at every probe for every frequency, one direction.
 * out[p * n_omega + j] is probe p at omegas[j].  *flags (may be NULL) ors the warnings. */
int lw_wavefield_probe_transfer(const lw_wavefield *wf, int n_probes, const lw_probe *probes,
                                int n_omega, const double *omegas, double theta,
                                double wave_height, double coefficient_period, int long_wave,
                                lw_wf_parts *out, unsigned *flags, lw_error *err);

/* Ship-module interface for an irregular sea: the transfer of every first-order component
 * (first[p * n_first + j]) and every long-wave component (longw[p * n_long + m]) at each probe;
 * multiply by the component's offshore complex amplitude (seastate_components.h).  The empirical
 * coefficients use the sea state's H_s and T_p.  Either output may be NULL. */
int lw_wavefield_component_transfer(const lw_wavefield *wf, const lw_sea_components *comps,
                                    const lw_sea_state *sea, int n_probes,
                                    const lw_probe *probes, lw_wf_parts *first,
                                    lw_wf_parts *longw, unsigned *flags, lw_error *err);

/* Significant wave heights 4 sqrt(m0) of the short (first-order) and long (second-order) waves
 * at n points (xs[i], ys[i]); random phases, so the components add in variance.  Components are
 * evaluated in batches of equal wavenumber (one strip-BEM factorisation per wavenumber, one pass
 * over the quadrature nodes per point for all of its directions: see wavefield.c); the result
 * equals the sum over lw_wavefield_point to round-off. */
int lw_wavefield_hs(const lw_wavefield *wf, const lw_sea_components *comps,
                    const lw_sea_state *sea, int n_points, const double *xs, const double *ys,
                    double *hs_short, double *hs_long, unsigned *flags, lw_error *err);

#endif
