/* terminal.h: the moored LNG carrier behind a detached breakwater (seed 000, issue 6).
 * Strip theory in the non-homogeneous wave field of wavefield.h with sectional hydrodynamics
 * from leeward's FEM (hydro_fem.h) on rounded-bilge stations (station_mesh.h), second-order
 * forcing (free long waves by the full strip-theory force, slow drift by Newman's
 * approximation), a 16-line wire + polypropylene-tail mooring with fenders, the six motions
 * (issue 14; spectra written for surge, sway and yaw), and the seed's parametric study.
 *
 * Axes (docs/conventions.md, "Ship behind the detached breakwater"): plan view x-y, coast
 * y = 0, sea y > 0; ship centre (ship_x, jetty_distance), axis parallel to the coast; modes
 * 1 surge (x), 2 sway (y), 3 heave (z up), 4 roll (about +x), 5 pitch (about +y), 6 yaw
 * (about +z); moments about the ship centre at the waterline.  e^{-i omega t}; forces per m of
 * OFFSHORE incident wave amplitude, phase relative to the incident crest at the origin.
 * Directions: the seed's angle alpha between the wave direction and the breakwater
 * (90 = normal incidence) maps to docs/conventions.md's theta = -alpha (waves travel toward the
 * coast and, for alpha < 90, toward +x). */
#ifndef LW_TERMINAL_H
#define LW_TERMINAL_H

#include "lw_error.h"
#include "hydro_types.h"
#include "wavefield.h"

#define LW_TERMINAL_MAX_OFFSETS 64
#define LW_TERMINAL_MAX_LIST 8
#define LW_TERMINAL_N_LINES 16

typedef struct lw_terminal_ship {
    double length_pp, beam, draft;   /* m */
    double block_coefficient;        /* C_b */
    double midship_coefficient;      /* C_m: sets the bilge radius, r^2 = (1-C_m) B T / (2 - pi/2) */
    double parallel_midbody;         /* fraction of L_pp with the midship section (< C_b / C_m) */
    int n_strips;                    /* strips of the parametric hull (4..200) */
    double yaw_gyradius;             /* k_zz / L_pp (0.25) */
    double surge_added_mass;         /* surge added mass / ship mass (0.05) */
    double kg;                       /* centre of gravity above the keel, m (13.5: GM_T 2.75 m, assumed) */
    double roll_gyradius;            /* k_xx / B (0.36) */
    double pitch_gyradius;           /* k_yy / L_pp (0.25) */
    double bilge_keel_height;        /* bilge keel breadth b_BK, m (0 = none; 0.4) */
    double bilge_keel_length;        /* bilge keel length each side, fraction of L_pp (0.3) */
    /* table of station offsets (n_offsets >= 2 replaces the parametric hull): x from the
     * ship centre (increasing), local beam, draft and bilge radius, m */
    int n_offsets;
    double offsets[LW_TERMINAL_MAX_OFFSETS][4];
} lw_terminal_ship;

typedef struct lw_terminal_mooring_params {
    double pretension;        /* per line, N */
    double wire_ea;           /* axial stiffness EA of the steel wire, N */
    double tail_length;       /* polypropylene tail, m (11) */
    double tail_mbl;          /* tail minimum breaking load, N */
    double tail_break_strain; /* tail strain at MBL */
    double tail_exponent;     /* T / MBL = (strain / break strain)^n */
    double fairlead_height;   /* above the waterline, m */
    double bollard_height;    /* above the waterline, m */
    int n_fenders;            /* fenders along the jetty face (2..8) */
    double fender_stiffness;  /* per fender, N/m */
    double fender_contact;    /* fraction of the time in contact, weights the fender stiffness (0..1) */
} lw_terminal_mooring_params;

/* A shore type of the study: a beach (Battjes) of slope tan(beta), or a rocky coast
 * (Seelig & Ahrens rubble, slope tan(beta)). */
typedef struct lw_terminal_shore {
    int rocky;
    double slope;
} lw_terminal_shore;

typedef struct lw_terminal_params {
    lw_water water;             /* depth 14 m */
    lw_breakwater breakwater;   /* the default layout: L_b 800, y_bw 600, R_c 2, rubble mound */
    lw_terminal_shore shore;    /* the default layout's coast (1:40 beach) */
    double jetty_distance;      /* ship centre line from the coast, m (350) */
    double ship_x;              /* ship centre x, m (0: behind the breakwater's middle) */
    lw_sea_state sea;           /* PM H_s 2.5 m, T_p 13 s (direction set per study row) */
    lw_terminal_ship ship;
    lw_terminal_mooring_params mooring;
    double damping_surge, damping_sway, damping_yaw; /* low-frequency damping, fraction of critical */
    /* wave radiation damping of the ship (issue 14): LW_TERMINAL_RADIATION_HASKIND_3D (default,
     * the 3D Haskind relation on the strip forces) or LW_TERMINAL_RADIATION_STRIP (sum of the 2D
     * strips' damping, which overstates 3D radiation at wavelengths of the ship length) */
    int radiation_model;
    int mesh_refinement;        /* station meshes (0..4) */
    int n_hydro_frequencies;    /* FEM table, f_min..f_max */
    int n_hydro_low;            /* FEM table below f_min: f_low .. f_min (long waves) */
    double hydro_f_low;         /* Hz (0.002) */
    double hydro_f_min, hydro_f_max; /* Hz */
    /* transfer.csv: frequencies, direction (seed alpha, deg), layout = breakwater above */
    int n_transfer;
    double transfer_f_min, transfer_f_max, transfer_direction_deg;
    /* the study: every combination of the lists (length 0 = no breakwater) */
    int n_lengths, n_crests, n_shores, n_directions;
    double lengths[LW_TERMINAL_MAX_LIST], crests[LW_TERMINAL_MAX_LIST];
    lw_terminal_shore shores[LW_TERMINAL_MAX_LIST];
    double directions_deg[LW_TERMINAL_MAX_LIST];
    int threads;                /* study threads (0 = 2) */
} lw_terminal_params;

enum { LW_TERMINAL_RADIATION_HASKIND_3D = 0, LW_TERMINAL_RADIATION_STRIP = 1 };

/* The seed's terminal (docs/reference-data.md B) and its whole parametric study. */
void lw_terminal_params_defaults(lw_terminal_params *p);
/* LW_EINVAL with "terminal.KEY = value: must be RANGE" on the first bad value. */
int lw_terminal_params_validate(const lw_terminal_params *p, lw_error *err);
/* "1:40" or "rocky" into buf. */
void lw_terminal_shore_name(const lw_terminal_shore *s, char *buf, int size);

/* ---- hull and sectional hydrodynamics (computed once per hull and depth) ---- */
typedef struct lw_terminal_hull {
    int n_strips;
    double *x, *dx, *beam, *draft, *bilge, *area; /* per strip */
    int *shape;          /* strip -> distinct station index */
    int n_shapes;
    int n_freq;
    double *omega;       /* FEM table frequencies, rad/s */
    lw_hydro_point *hydro; /* [shape * n_freq + j], FEM section about (0, 0) */
    double displacement, mass, yaw_inertia; /* m^3, kg, kg m^2 */
    double density, gravity, depth, rho_g;
    /* per table frequency, 6 x 6 row-major in ship modes 1..6 about the ship centre on the
     * waterline: strip added mass, strip radiation damping, 3D Haskind radiation damping */
    double *A6, *B6_strip, *B6_3d;
    double C6[6][6];     /* hydrostatic restoring from the hull (terminal_hull.c) */
    double z_b, z_g;     /* centre of buoyancy and of gravity, m above the waterline */
    double gm_t, gm_l;   /* metacentric heights, m */
} lw_terminal_hull;

int lw_terminal_hull_create(lw_terminal_hull **hull, const lw_terminal_params *p, lw_error *err);
void lw_terminal_hull_free(lw_terminal_hull **hull);

/* Sectional values of strip i at omega (linear interpolation in the FEM table; below the
 * table linear to the exact omega -> 0 limits, above it the last): exciting force sway/heave/roll for a beam
 * wave travelling in +x of the 2D section (= -y), added mass and damping in sway, R and T. */
typedef struct lw_strip_section {
    double complex force[3];
    double added_mass[3][3], damping[3][3]; /* 2D section frame (FEM index [k][j]) */
    double added_mass_sway, damping_sway;
    double complex reflection, transmission;
} lw_strip_section;
void lw_terminal_strip_section(const lw_terminal_hull *hull, int strip, double omega,
                               lw_strip_section *out);

/* Local wave at a strip: elevation and its gradient, per unit offshore amplitude. */
typedef struct lw_local_wave {
    double complex eta, eta_x, eta_y, eta_xx;
} lw_local_wave;

/* First-order forces (modes 1..6 in force[0..5]) from the local waves at every strip at
 * omega (wavenumber k): see terminal_hull.c for the strip-theory model. */
void lw_terminal_strip_forces(const lw_terminal_hull *hull, const lw_water *water, double omega,
                              double k, const lw_local_wave *waves, double complex force[6]);

/* Froude-Krylov force (2D section frame: sway, heave, roll about the waterline centre) per m
 * of amplitude of the incident pressure rho g cosh k(z+h)/cosh kh e^{i ky x_2D} on a
 * rounded-bilge station: exact in the width w(z) (Gauss in z). */
void lw_terminal_froude_krylov(double beam, double draft, double bilge, double depth, double k,
                               double ky, double rho_g, double complex force[3]);
/* Sectional exciting force (2D frame) of strip i in a wave of wavenumber k whose across-section
 * wavenumber is ky (strip theory in oblique waves, terminal_hull.c). */
void lw_terminal_section_force(const lw_terminal_hull *hull, int strip, double omega, double k,
                               double ky, double complex force[3]);
/* Mean drift force per unit length and per m^2 of local amplitude of strip i for a wave of
 * wavenumber k, across-section ky (Newman's approximation uses it at the pair's mean
 * frequency): (rho g / 2) n (1 + |R|^2 - |T|^2) (ky/k)^2 with R, T of the section's problem at
 * ky (docs/verification.md 1.8; sin^2 beta for oblique waves). */
double lw_terminal_drift_coefficient(const lw_terminal_hull *hull, int strip, double omega,
                                     double k, double ky);

/* The same for n_sets sets of strip waves (waves[set * n_strips + i]) sharing the across-ship
 * wavenumber of each strip, ky[n_strips] (NULL: from the first set's waves; n_sets 1), into
 * force[set * 6 + mode]: with ky given the force is linear in the waves, so the force of a sum
 * of wave parts is the sum of the parts' forces (the transfer functions below split the field
 * so). */
void lw_terminal_strip_forces_ky(const lw_terminal_hull *hull, const lw_water *water,
                                 double omega, double k, int n_sets, const lw_local_wave *waves,
                                 const double *ky, double complex *force);

/* Forces (modes 1..6) of a free long wave sampled at n_samples >= 2 points x_first + q spacing
 * along the ship axis (ship axes), interpolated linearly to the strips (scratch: n_strips) and
 * applied with the full strip-theory sectional force (lw_terminal_strip_forces). */
void lw_terminal_long_wave_forces(const lw_terminal_hull *hull, const lw_water *water,
                                  double omega, double k, int n_samples, double x_first,
                                  double spacing, const lw_local_wave *samples,
                                  lw_local_wave *scratch, double complex force[6]);

/* Across-ship wavenumber k_y of a local wave: sqrt(k^2 - k_x^2) with k_x^2 = -Re(eta_xx /
 * eta) (exact for any superposition of plane waves sharing |k_x|: a wave and its coast image,
 * the two heads' diffracted waves symmetric about the ship), at least 1e-3 k. */
double lw_terminal_across_wavenumber(const lw_local_wave *w, double k);

/* Phase factor of a released long wave (issue 14): the bound difference wave of the pair
 * (k_p, theta_p), (k_q, theta_q), phase exp(i (k_p - k_q) . x) referenced at the origin, is
 * released as a free wave of wavenumber k_free in the direction of k_p - k_q where its ray
 * through the point (x_s, y_s) crosses the breakwater line y = y_release; the free wave is
 * continuous with the bound one there.  Returns the factor by which a free wave referenced at
 * the origin, exp(i k_free e . x), must be multiplied. */
double complex lw_terminal_release_phase(double kp, double theta_p, double kq, double theta_q,
                                         double k_free, double x_s, double y_s, double y_release);

/* \int_section cosh k(z+h) / cosh kh dA of a rounded-bilge station, m^2. */
double lw_terminal_depth_integral(double beam, double draft, double bilge, double depth, double k);

/* ---- mooring ---- */
typedef struct lw_terminal_mooring {
    int n_lines;
    double fairlead[LW_TERMINAL_N_LINES][3]; /* ship axes, m */
    double bollard[LW_TERMINAL_N_LINES][3];  /* relative to the ship centre at rest, m */
    double unstretched[LW_TERMINAL_N_LINES]; /* wire + tail unstretched length, m */
    double tail_unstretched[LW_TERMINAL_N_LINES];
    int n_fenders;
    double fender_x[8], fender_y, fender_preload; /* ship axes; preload per fender, N */
    double fender_stiffness;
    lw_terminal_mooring_params par;
    char kind[LW_TERMINAL_N_LINES][8]; /* head, breast, spring, stern */
} lw_terminal_mooring;

/* The documented arrangement (terminal_mooring.c) for the ship, pretensioned. */
int lw_terminal_mooring_create(lw_terminal_mooring *m, const lw_terminal_ship *ship,
                               const lw_terminal_mooring_params *par, lw_error *err);
/* Line tension at stretched length L (nonlinear tail in series with the wire), and dT/dL. */
int lw_terminal_line_tension(const lw_terminal_mooring *m, int line, double length,
                             double *tension, double *stiffness, lw_error *err);
/* Nonlinear restoring force (surge, sway force; yaw moment) at the offset q = (X, Y, psi). */
int lw_terminal_mooring_force(const lw_terminal_mooring *m, const double q[3], double force[3],
                              lw_error *err);
/* Linearised stiffness K = -dF/dq at q = 0 (row = force, column = displacement). */
int lw_terminal_mooring_stiffness(const lw_terminal_mooring *m, double K[3][3], lw_error *err);
/* All six modes: the restoring forces and moments (modes 1..6, moments about the displaced
 * ship centre on the waterline) at the offset q = (X, Y, Z, roll, pitch, yaw) (m, rad; rotation
 * R_z(yaw) R_y(pitch) R_x(roll)); the fenders' contact points lie on the waterline and push
 * along y.  With heave, roll and pitch zero it is lw_terminal_mooring_force. */
int lw_terminal_mooring_force6(const lw_terminal_mooring *m, const double q[6], double force[6],
                               lw_error *err);
/* K = -dF/dq at q = 0 in all six modes (central differences of lw_terminal_mooring_force6, steps
 * 1e-3 m and 1e-5 rad): the surge-sway-yaw block is lw_terminal_mooring_stiffness's; the rest
 * adds the lines' heave, roll and pitch stiffness and their couplings (issue 14). */
int lw_terminal_mooring_stiffness6(const lw_terminal_mooring *m, double K[6][6], lw_error *err);

/* ---- the study ---- */
typedef struct lw_terminal_row {
    double breakwater_length, crest_height, direction_deg;
    lw_terminal_shore shore;
    double surge_sig, sway_sig, yaw_sig_deg;          /* 4 sqrt(m0), first + low frequency */
    double surge_sig_lf, sway_sig_lf, yaw_sig_lf_deg; /* low-frequency part alone */
    double hs_short, hs_long;                         /* at the ship centre, m */
    double heave_sig, roll_sig_deg, pitch_sig_deg;    /* 4 sqrt(m0), first + low frequency */
    double heave_sig_lf, roll_sig_lf_deg, pitch_sig_lf_deg;
    double roll_damping_ratio;                        /* linearised roll damping / critical */
    unsigned flags;                                   /* wave-field validity warnings */
} lw_terminal_row;

#define LW_TERMINAL_N_SPECTRUM 60 /* motion spectrum bins of LW_TERMINAL_SPECTRUM_DF from 0 */
#define LW_TERMINAL_SPECTRUM_DF 0.005 /* Hz */
typedef struct lw_terminal_result {
    /* transfer functions (transfer.csv): f, |F| open (incident wave alone) and sheltered
     * (the seed's Fig. 2: diffraction only) for the 6 modes, and with the full field
     * (diffraction + transmission + coast reflection) of the default layout */
    int n_transfer;
    double *f_hz;
    double *open[6], *sheltered[6], *total[6];
    /* the study */
    int n_rows;
    lw_terminal_row *rows;
    /* motion spectra per row, m^2/Hz and deg^2/Hz: [row * N_SPECTRUM + bin] */
    double *spectrum[3];
    /* mooring */
    double stiffness[3][3];
    double natural_period[3]; /* s: surge, sway, yaw (diagonal terms) */
    double line_tension[LW_TERMINAL_N_LINES];
    double displacement, mass;
    double gm_t, gm_l, roll_period; /* m, m, s (hull hydrostatics; roll natural period with
                                     * the hydrostatic and the mooring roll stiffness) */
    double roll_stiffness_mooring;  /* the lines' K_44, N m/rad (lw_terminal_mooring_stiffness6) */
    /* wave radiation damping / critical at the surge, sway, yaw natural periods:
     * [0] 3D Haskind, [1] strip sum (whichever terminal.radiation_damping selects is used) */
    double radiation_zeta[2][3];
    double time_hydro, time_study; /* s */
} lw_terminal_result;

/* Run everything: hull and FEM once, transfer functions, every study row. */
int lw_terminal_run(const lw_terminal_params *p, lw_terminal_result **result, lw_error *err);
void lw_terminal_result_free(lw_terminal_result **result);

/* One layout with a given hull and mooring (the study's inner step; length 0 = open sea
 * with coast reflection).  Fills row (and spectra[3][N_SPECTRUM] when not NULL). */
int lw_terminal_layout(const lw_terminal_params *p, const lw_terminal_hull *hull,
                       const double stiffness[3][3], double length, double crest,
                       const lw_terminal_shore *shore, double direction_deg,
                       lw_terminal_row *row, double *spectra, lw_error *err);

/* First-order force transfer per m of offshore amplitude at n frequencies (Hz) for one
 * layout and direction: which = 0 incident wave alone, 1 diffracted part, 2 total field.
 * force[mode * n + j]. */
int lw_terminal_transfer(const lw_terminal_params *p, const lw_terminal_hull *hull,
                         double length, double crest, const lw_terminal_shore *shore,
                         double direction_deg, int which, int n, const double *f_hz,
                         double complex *force, lw_error *err);

/* ---- transfer functions once per layout (issue 17: a wave climate of many sea states) ----
 * lw_terminal_layout recomputes everything for one sea state; a climate of thousands of rows
 * instead stores, per layout and direction, what does not depend on the sea state, on one
 * frequency grid of n bins f_j = f_lo + (j + 1/2) df (Hz) shared by every row, and evaluates a
 * row by quadratures over the stored frequencies (lw_terminal_transfer_eval):
 *  - first order: per bin the ship's motion transfer xi_0 = H_0(omega) F per unit offshore
 *    amplitude for each of the four parts of the wave field at the strips, F = F_d + T F_X +
 *    K_r (F_d' + T F_X') (diffracted, transmitted per unit T, and their coast images: the
 *    layout group's decomposition), H_0 the 6-mode receptance without the amplitude-dependent
 *    viscous roll damping, and H_0's roll column; a row takes its own K_t = T(R_c/H_s, xi) and
 *    coast K_r(H_s, T_p) (frequency-independent for the rubble-mound and impermeable
 *    breakwaters the terminal takes), and solves the stochastic roll-damping linearisation
 *    again for its own spectrum (the viscous roll term enters H as a rank-one update of H_0,
 *    Sherman-Morrison: exact).  What is frozen: the across-ship wavenumber of each strip's
 *    local wave (it depends on the mix of the parts) is that of the node (below);
 *  - low frequency: per pair of bins (j > q) the pair's slow-drift (Newman) plus released
 *    long-wave force per unit amplitudes, Q_jq, and its response variance
 *    R_jq = (1 / (2 domega)) \int hat_n(mu) |H(mu) Q_jq|^2 dmu on the terminal's line
 *    interpolation (mu_n = n domega, n = j - q), and the same with mu^2 (for T_z); a row's
 *    low-frequency variance is sum_{j>q} a_j^2 a_q^2 R_jq.  Q depends on the row's T and K_r
 *    quadratically through the drift and H on the roll linearisation, so these are computed at
 *    n_nodes sea states (H_k, T_p,k) and a row interpolates linearly between the two nodes
 *    that bracket its own transmission coefficient T (its coast K_r for the open sea, length
 *    0), which carries the row's dependence on both H_s and T_p; between nodes of equal T
 *    (K_t clipped at its floor) linearly in H_s; held outside the nodes.  The first-order
 *    part is interpolated between the same two nodes (their across-ship wavenumbers).
 * At a node (H_s = H_k, T_p = T_p,k, with the grid of that T_p: f_lo = f_min_over_fp f_p,
 * df = (f_max_over_fp - f_min_over_fp) f_p / n_frequencies) a row equals lw_terminal_layout to
 * round-off.  Long-crested seas only (sea.s_max = 0); the long-wave cutoff is not applied
 * (all pairs kept). */
#define LW_TERMINAL_MAX_NODES 16
typedef struct lw_terminal_group lw_terminal_group;       /* a breakwater length x direction */
typedef struct lw_terminal_tf lw_terminal_tf; /* one layout of a group */

/* The group's wave field (diffraction BEMs and point values) on the grid; direction_deg is
 * the seed's angle (as lw_terminal_layout); crest_min the lowest crest of its layouts. */
int lw_terminal_group_create(const lw_terminal_params *p, const lw_terminal_hull *hull,
                             double length, double crest_min, double direction_deg, int n,
                             double f_lo, double df, lw_terminal_group **out, lw_error *err);
void lw_terminal_group_free(lw_terminal_group **g);

/* n_nodes sea states (node_hs[k], node_tp[k]), node_hs increasing */
int lw_terminal_transfer_create(const lw_terminal_group *g, const double stiffness[3][3],
                                double crest, const lw_terminal_shore *shore, int n_nodes,
                                const double *node_hs, const double *node_tp,
                                lw_terminal_tf **out, lw_error *err);
void lw_terminal_transfer_free(lw_terminal_tf **t);

/* A sea state's bin amplitudes on the grid: amp[j] = sqrt(2 \int S df) over bin j within the
 * components' band [f_min_over_fp, f_max_over_fp] f_p (Simpson, as the terminal's components;
 * 0 outside); [*first, *last) the bins with energy.  sea: spectrum, gamma, hs, tp. */
int lw_terminal_grid_amplitudes(const lw_sea_state *sea, int n, double f_lo, double df,
                                double *amp, int *first, int *last, lw_error *err);

typedef struct lw_terminal_moments {
    /* first-order and low-frequency variances of the six motions (m^2; roll, pitch, yaw
     * deg^2) and their second moments (the same times omega^2, rad^2/s^2) */
    double var1[6], m2_1[6], varlf[6], m2lf[6];
    /* the covariances of the horizontal motions, first order and low frequency, and their
     * second moments (times omega^2): pairs surge-sway, surge-yaw, sway-yaw, SI units (m^2,
     * m rad): the line and fender loads' statistics (downtime) */
    double cross1[3], cross2_1[3], crosslf[3], cross2lf[3];
    unsigned flags; /* the row's wave-field validity warnings (its K_t, K_r) */
} lw_terminal_moments;
/* One sea state (hs, tp) of bin amplitudes amp (lw_terminal_grid_amplitudes). */
int lw_terminal_transfer_eval(const lw_terminal_tf *t, const double *amp, int first,
                              int last, double hs, double tp, lw_terminal_moments *out,
                              lw_error *err);
/* The first-order complex motions of one sea state, as lw_terminal_transfer_eval's
 * first-order sums use them (issue 17: the downtime's covariances checked independently):
 * the row is the weighted sum over (at most) two nodes, weight[e] (0 for an unused node), and
 * x[(e * n + j) * 6 + d] = amp_j xi_d(omega_j) of node e in bin j (m; roll, pitch, yaw rad)
 * after the row's roll linearisation, zero outside [first, last); x holds 2 * n * 6. */
int lw_terminal_transfer_motions(const lw_terminal_tf *t, const double *amp, int first,
                                 int last, double hs, double tp, double weight[2],
                                 double complex *x, lw_error *err);
/* The warning flags of the nodes' runs (first order and long waves). */
unsigned lw_terminal_transfer_flags(const lw_terminal_tf *t);

/* ---- output ---- */
/* DIR/transfer.csv, DIR/study.csv, DIR/spectra.csv, DIR/mooring.csv. */
int lw_terminal_write(const char *dir, const lw_terminal_params *p,
                      const lw_terminal_result *r, lw_error *err);
/* gnuplot script (without terminal/output lines) of plot number which (0: Fig. 2 transfer;
 * 1, 2: significant motions against L_b and R_c, one curve per direction; 3: Fig. 3 motion
 * spectra, one curve per L_b), built from p's own layout lists: the layout values a plot
 * holds fixed are the case's breakwater and shore when the study lists them, else the
 * study's first.  The script reads transfer.csv, study.csv and spectra.csv by these relative
 * names (run it in the output folder); name receives the PNG base name.  1 when the plot
 * does not apply (no study rows), LW_EINVAL past the last or for a too small buffer. */
int lw_terminal_plot_script(int which, const lw_terminal_params *p, char *name, int name_size,
                            char *script, int script_size, lw_error *err);
#define LW_TERMINAL_N_PLOTS 4

#endif
