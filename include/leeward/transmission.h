/* transmission.h: wave transmission over and through a breakwater.
 * Empirical low-crested rubble-mound formulae (d'Angremond, Van der Meer & De Jong 1996;
 * Briganti, Van der Meer, Buccino & Calabrese 2003) with the oblique-wave treatment of
 * Van der Meer, Briganti, Zanuttigh & Wang (2005), or a floating breakwater whose complex
 * transmission T(omega) is supplied by the caller (leeward's own hydro + motion modules).
 * Validity warnings are returned as flags (LW_KT_*), never printed. */
#ifndef LW_TRANSMISSION_H
#define LW_TRANSMISSION_H

#include <complex.h>

#include "lw_error.h"

/* Warning flags (bitwise or). */
enum {
    LW_KT_CLIPPED_LOW = 1u << 0,   /* formula gave less than the lower limit; limit used */
    LW_KT_CLIPPED_HIGH = 1u << 1,  /* formula gave more than the upper limit; limit used */
    LW_KT_FREEBOARD_RANGE = 1u << 2, /* R_c/H_i outside the data range [-2.5, 2.5] */
    LW_KT_WIDTH_RANGE = 1u << 3,   /* B/H_i outside the formula's data range */
    LW_KT_XI_RANGE = 1u << 4,      /* surf similarity outside the data range [1, 8] */
    LW_KT_STEEPNESS_RANGE = 1u << 5, /* H_i/L_0 outside [0.002, 0.06] (unbroken waves) */
    LW_KT_OBLIQUE_RANGE = 1u << 6  /* angle of incidence above 70 deg (Van der Meer 2005 data) */
};

/* Surf similarity (Iribarren) number xi = tan(alpha) / sqrt(H / L_0), L_0 = g T^2 / (2 pi). */
double lw_iribarren(double slope_tan, double wave_height, double period, double gravity);

/* d'Angremond et al. (1996), normal incidence:
 *   K_t = -0.4 R_c/H_i + C (B/H_i)^-0.31 (1 - e^{-0.5 xi}),  C = 0.64 permeable, 0.80 impermeable,
 * clipped to [0.075, 0.8].  Returns K_t; *flags receives the warnings (may be NULL). */
double lw_transmission_dangremond(double freeboard, double crest_width, double slope_tan,
                                  double wave_height, double period, double gravity,
                                  int permeable, unsigned *flags);

/* Briganti et al. (2003), wide crests (B/H_i > 10), rubble mound:
 *   K_t = -0.35 R_c/H_i + 0.51 (B/H_i)^-0.65 (1 - e^{-0.41 xi}),
 * clipped to [0.05, -0.006 B/H_i + 0.93]. */
double lw_transmission_briganti(double freeboard, double crest_width, double slope_tan,
                                double wave_height, double period, double gravity,
                                unsigned *flags);

/* Rubble-mound (permeable) or impermeable low-crested breakwater, any direction:
 * d'Angremond for B/H_i <= 10, Briganti above (permeable only; the impermeable case keeps
 * d'Angremond with C = 0.80 and flags LW_KT_WIDTH_RANGE), times the oblique factor
 * cos^(2/3) beta (Van der Meer et al. 2005, beta = angle between the wave direction and the
 * breakwater normal, up to 70 deg; larger angles use 70 deg and are flagged).
 * *beta_transmitted receives the angle of the transmitted wave to the normal:
 * 0.8 beta for rubble mounds (Van der Meer et al. 2005), beta for impermeable (smooth)
 * structures.  Result clipped as the base formula. */
double lw_transmission_low_crested(double freeboard, double crest_width, double slope_tan,
                                   double wave_height, double period, double gravity,
                                   int permeable, double beta, double *beta_transmitted,
                                   unsigned *flags);

/* Complex transmission of a floating breakwater at angular frequency omega for normally
 * incident waves (docs/conventions.md: T = transmitted amplitude / incident, phase referenced to the
 * section centre, includes the incident wave).  Returns a status; fills *transmission. */
typedef int (*lw_transmission_fn)(void *ctx, double omega, double complex *transmission,
                                  lw_error *err);

/* A tabulated T(omega) usable as an lw_transmission_fn context: linear interpolation of the
 * real and imaginary parts, omega strictly increasing; outside the table the end values are
 * used (omega below the first: long waves, usually T -> 1).  Arrays are not copied. */
typedef struct lw_transmission_table {
    int n;
    const double *omega;
    const double complex *transmission;
} lw_transmission_table;

int lw_transmission_table_eval(void *table, double omega, double complex *transmission,
                               lw_error *err);

#endif
