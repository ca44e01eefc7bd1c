/* terminal.c: parameters, one breakwater layout's ship response, and the parametric study.
 * Modelling choices (see also terminal_hull.c and terminal_mooring.c):
 *  - Wave field: wavefield.h per layout (diffraction, transmission with the sea state's H_s and
 *    T_p in the empirical formulae, coast reflection).  Breakwater length 0 = open sea: the
 *    incident wave plus its mirror image in the coast with the same K_r (long waves K_r = 1).
 *    The local gradient at each strip is a central difference over +-0.05 m (truncation
 *    (k dx)^2/6 < 1e-4) from wavefield.h; analytic for the open sea.
 *  - First order: per sea-state component, strip forces (terminal_hull.c) times the offshore
 *    amplitude; random phases, so components add in variance.
 *  - Second order, per difference-frequency pair (p, q) of first-order components (same random
 *    phase psi_p - psi_q for both parts, so they add coherently):
 *      free long wave: the released bound wave of the pair (seastate_components.h), continuous
 *        with the bound wave where its ray through the ship crosses the breakwater line
 *        (lw_terminal_release_phase; issue 14: it was referenced at the coast origin), at each
 *        strip with the FULL strip-theory sectional force (terminal_hull.c: the FEM's
 *        Froude-Krylov + diffraction, i.e. (rho A + mu_11) dv/dt for k B << 1; issue 14: it
 *        was Froude-Krylov alone, 3.5-5 x too small), no long-wave diffraction round the ends;
 *        the long-wave field is sampled at 9 points along the ship and interpolated linearly to
 *        the strips (spacing L/8 ~ 35 m against long-wave lengths of 230 m and more);
 *      slow drift, Newman (1974): at each strip the mean drift per unit length,
 *        D = (rho g / 2) n (1 + |R|^2 - |T|^2) sin^2 beta (docs/verification.md 1.8; R, T of the
 *        section's problem at the across-ship wavenumber k sin beta, terminal_hull.c) at the
 *        pair's mean frequency, acting across the ship, with the local amplitudes of the parts
 *        travelling toward the coast (-y) and toward the sea (+y):
 *        Q = sum_i dx_i 2 D a_p a_q [-A-_p conj(A-_q) + A+_p conj(A+_q)], sin^2 beta taken as
 *        sin beta_p sin beta_q; cross terms of opposite waves (standing-wave drift) neglected;
 *        no surge drift (strip theory).
 *  - Low-frequency response: the pair forces are collected into a 6x6 cross-spectral force
 *    matrix on the pairs' frequency lines mu_n = n df, interpolated linearly in mu and
 *    integrated with |H(mu)|^2 on a grid of 20 points per df (the resonance of the soft
 *    mooring is narrower than df).
 *  - Equations of motion in all six modes (e^{-i omega t}, about the ship centre on the
 *    waterline):  [-omega^2 (M + A(omega)) - i omega (B(omega) + B_lf + B_44,visc) + C + K] xi = F,
 *    M the rigid-body mass with G at z_G = KG - T (surge: + the surge added-mass fraction),
 *    A the strip sums of the FEM sections' sway/heave/roll added mass (couplings included),
 *    B the radiation damping (terminal.radiation_damping: the 3D Haskind relation on the strip
 *    forces by default, or the strip sum of the 2D damping), C the hull hydrostatics
 *    (terminal_hull.c), K the linearised mooring in surge, sway, yaw (terminal_mooring.c; its
 *    roll, pitch and heave terms are not modelled), B_lf diagonal in surge, sway, yaw,
 *    2 zeta sqrt(K_ii (M_ii + A_ii(omega_min))) with zeta the stated fraction of critical
 *    (low-frequency viscous and wave-drift damping, as TERMSIM's input), B_44,visc Ikeda's
 *    viscous roll damping (roll_damping.h) linearised stochastically for the Gaussian roll
 *    velocity of the first-order response (fixed-point iteration).
 *  - Significant values 4 sqrt(m0) of first + low-frequency spectra. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dispersion.h"
#include "linearisation.h"
#include "lw_alloc.h"
#include "water.h"
#include "lw_runner.h"
#include "roll_damping.h"
#include "setdown.h"
#include "spectrum.h"
#include "terminal.h"

#define GRADIENT_STEP 0.05 /* m */
#define LF_POINTS_PER_LINE 20
#define LONG_WAVE_POINTS 9 /* long-wave field samples along the ship, interpolated to the strips */

void lw_terminal_shore_name(const lw_terminal_shore *s, char *buf, int size)
{
    if (s->rocky)
        snprintf(buf, (size_t)size, "rocky");
    else
        snprintf(buf, (size_t)size, "1:%g", 1.0 / s->slope);
}

void lw_terminal_params_defaults(lw_terminal_params *p)
{
    memset(p, 0, sizeof *p);
    p->water = (lw_water){.depth = 14.0, .density = LW_SEA_WATER_DENSITY, .gravity = 9.81};
    p->breakwater = (lw_breakwater){.length = 800.0, .distance_from_coast = 600.0,
                                    .crest_height = 2.0, .crest_width = 5.0,
                                    .seaward_slope = 1.0 / 1.5, .type = LW_BREAKWATER_RUBBLE_MOUND,
                                    .reflection = 1.0};
    p->shore = (lw_terminal_shore){0, 1.0 / 40.0};
    p->jetty_distance = 350.0;
    p->ship_x = 0.0;
    lw_sea_state_defaults(&p->sea);
    p->sea.hs = 2.5;
    p->sea.tp = 13.0;
    p->sea.direction_deg = -45.0;
    p->ship = (lw_terminal_ship){.length_pp = 276.15, .beam = 41.15, .draft = 11.0,
                                 .block_coefficient = 96361.0 / (276.15 * 41.15 * 11.0),
                                 .midship_coefficient = 0.99, .parallel_midbody = 0.4,
                                 .n_strips = 24, .yaw_gyradius = 0.25, .surge_added_mass = 0.05,
                                 .kg = 13.5, .roll_gyradius = 0.36, .pitch_gyradius = 0.25,
                                 .bilge_keel_height = 0.4, .bilge_keel_length = 0.3};
    p->mooring = (lw_terminal_mooring_params){.pretension = 150e3, .wire_ea = 9.0e7,
                                              .tail_length = 11.0, .tail_mbl = 1.5e6,
                                              .tail_break_strain = 0.20, .tail_exponent = 1.5,
                                              .fairlead_height = 12.0, .bollard_height = 5.0,
                                              .n_fenders = 4, .fender_stiffness = 2.0e6,
                                              .fender_contact = 0.5};
    p->damping_surge = 0.10;
    p->damping_sway = 0.10;
    p->damping_yaw = 0.10;
    p->radiation_model = LW_TERMINAL_RADIATION_HASKIND_3D;
    p->mesh_refinement = 0;
    p->n_hydro_frequencies = 40;
    p->hydro_f_min = 0.02;
    p->hydro_f_max = 0.30;
    p->n_hydro_low = 9;
    p->hydro_f_low = 0.002;
    p->n_transfer = 100;
    p->transfer_f_min = 0.02;
    p->transfer_f_max = 0.25;
    p->transfer_direction_deg = 45.0;
    p->n_lengths = 3;
    p->lengths[0] = 600, p->lengths[1] = 800, p->lengths[2] = 1000;
    p->n_crests = 3;
    p->crests[0] = 1, p->crests[1] = 2, p->crests[2] = 3;
    p->n_shores = 4;
    p->shores[0] = (lw_terminal_shore){0, 1.0 / 40.0};
    p->shores[1] = (lw_terminal_shore){0, 1.0 / 20.0};
    p->shores[2] = (lw_terminal_shore){0, 1.0 / 10.0};
    p->shores[3] = (lw_terminal_shore){1, 0.5}; /* rocky coast, 1:2 rubble/rock face */
    p->n_directions = 2;
    p->directions_deg[0] = 45, p->directions_deg[1] = 90;
    p->threads = 0;
}

/* Messages name the case key a user writes (README.md, "Case file reference"):
 * RANGE for keys under 'terminal', RANGE_AT for a full key path (the case's water and
 * breakwater, list entries). */
#define RANGE_AT(key, v, lo, hi)                                                             \
    do {                                                                                     \
        if (!((v) >= (lo) && (v) <= (hi)))                                                   \
            return lw_fail_key(err, LW_EINVAL, key, "%s = %g: must be in [%g, %g]", key,     \
                               (double)(v), (double)(lo), (double)(hi));                     \
    } while (0)
#define RANGE(key, v, lo, hi) RANGE_AT("terminal." key, v, lo, hi)
/* the entry count of a list: the error is about the list's key */
#define RANGE_COUNT(key, v, lo, hi)                                                          \
    do {                                                                                     \
        if (!((v) >= (lo) && (v) <= (hi)))                                                   \
            return lw_fail_key(err, LW_EINVAL, "terminal." key,                              \
                               "terminal." key " (count) = %g: must be in [%g, %g]",          \
                               (double)(v), (double)(lo), (double)(hi));                     \
    } while (0)

/* "terminal.ship.offsets[i].field" into buf */
static const char *key_of(char *buf, size_t size, int i, const char *field)
{
    snprintf(buf, size, "terminal.ship.offsets[%d].%s", i, field);
    return buf;
}

int lw_terminal_params_validate(const lw_terminal_params *p, lw_error *err)
{
    if (!p)
        return lw_fail(err, LW_EINVAL, "terminal parameters: NULL");
    RANGE_AT("water.depth", p->water.depth, 1.0, 200.0);
    RANGE_AT("water.density", p->water.density, 500.0, 2000.0);
    RANGE_AT("water.gravity", p->water.gravity, 1.0, 20.0);
    RANGE_AT("breakwater.distance_from_coast", p->breakwater.distance_from_coast, 10.0, 1e5);
    RANGE_AT("breakwater.crest_width", p->breakwater.crest_width, 0.1, 1000.0);
    RANGE_AT("breakwater.seaward_slope", p->breakwater.seaward_slope, 0.01, 10.0);
    if (p->breakwater.type != LW_BREAKWATER_RUBBLE_MOUND && p->breakwater.type != LW_BREAKWATER_IMPERMEABLE)
        return lw_fail_key(err, LW_EINVAL, "terminal.breakwater.type",
                           "terminal.breakwater.type = %d: must be rubble_mound (0) or "
                           "impermeable (1)", (int)p->breakwater.type);
    const lw_terminal_ship *s = &p->ship;
    RANGE("ship.length_pp", s->length_pp, 10.0, 600.0);
    RANGE("ship.beam", s->beam, 1.0, 100.0);
    RANGE("ship.draft", s->draft, 0.5, 0.98 * p->water.depth);
    RANGE("ship.block_coefficient", s->block_coefficient, 0.3, 0.98 * s->midship_coefficient);
    RANGE("ship.midship_coefficient", s->midship_coefficient, 0.8, 1.0);
    RANGE("ship.parallel_midbody", s->parallel_midbody, 0.0,
          s->block_coefficient / s->midship_coefficient - 0.01);
    RANGE("ship.yaw_gyradius", s->yaw_gyradius, 0.1, 0.5);
    RANGE("ship.surge_added_mass", s->surge_added_mass, 0.0, 1.0);
    RANGE("ship.kg", s->kg, 0.0, 3.0 * s->draft);
    RANGE("ship.roll_gyradius", s->roll_gyradius, 0.2, 0.6);
    RANGE("ship.pitch_gyradius", s->pitch_gyradius, 0.1, 0.5);
    RANGE("ship.bilge_keel_height", s->bilge_keel_height, 0.0, 0.1 * s->beam);
    RANGE("ship.bilge_keel_length", s->bilge_keel_length, 0.0, 1.0);
    if (p->radiation_model != LW_TERMINAL_RADIATION_HASKIND_3D &&
        p->radiation_model != LW_TERMINAL_RADIATION_STRIP)
        return lw_fail_key(err, LW_EINVAL, "terminal.radiation_damping",
                           "terminal.radiation_damping = %d: must be haskind_3d or strip",
                           p->radiation_model);
    if (s->n_offsets == 1 || s->n_offsets > LW_TERMINAL_MAX_OFFSETS || s->n_offsets < 0)
        return lw_fail_key(err, LW_EINVAL, "terminal.ship.offsets",
                           "terminal.ship.offsets: %d stations (must be 0 or 2..%d)",
                           s->n_offsets, LW_TERMINAL_MAX_OFFSETS);
    if (s->n_offsets == 0 && (s->n_strips < 4 || s->n_strips > 200))
        return lw_fail_key(err, LW_EINVAL, "terminal.ship.strips",
                           "terminal.ship.strips = %d: must be in [4, 200]", s->n_strips);
    for (int i = 0; i < s->n_offsets; ++i) {
        const double *o = s->offsets[i];
        char key[80];
        if (i > 0 && !(o[0] > s->offsets[i - 1][0]))
            return lw_fail_key(err, LW_EINVAL, key_of(key, sizeof key, i, "x"),
                               "%s = %g m: must exceed the previous station's %g m", key, o[0],
                               s->offsets[i - 1][0]);
        if (!(o[1] > 0 && o[1] <= 100))
            return lw_fail_key(err, LW_EINVAL, key_of(key, sizeof key, i, "beam"),
                               "%s = %g m: must be in (0, 100]", key, o[1]);
        if (!(o[2] > 0 && o[2] < p->water.depth))
            return lw_fail_key(err, LW_EINVAL, key_of(key, sizeof key, i, "draft"),
                               "%s = %g m: must be in (0, %g)", key, o[2], p->water.depth);
        if (!(o[3] >= 0 && o[3] < fmin(0.5 * o[1], o[2])))
            return lw_fail_key(err, LW_EINVAL, key_of(key, sizeof key, i, "bilge_radius"),
                               "%s = %g m: must be in [0, %g)", key, o[3],
                               fmin(0.5 * o[1], o[2]));
    }
    const lw_terminal_mooring_params *m = &p->mooring;
    RANGE("mooring.pretension", m->pretension, 1e3, 0.5 * m->tail_mbl);
    RANGE("mooring.wire_axial_stiffness", m->wire_ea, 1e6, 1e10);
    RANGE("mooring.tail_length", m->tail_length, 0.5, 50.0);
    RANGE("mooring.tail_mbl", m->tail_mbl, 1e4, 1e8);
    RANGE("mooring.tail_break_strain", m->tail_break_strain, 0.01, 1.0);
    RANGE("mooring.tail_exponent", m->tail_exponent, 0.5, 5.0);
    RANGE("mooring.fairlead_height", m->fairlead_height, 0.0, 50.0);
    RANGE("mooring.bollard_height", m->bollard_height, 0.0, 50.0);
    RANGE("mooring.n_fenders", m->n_fenders, 2, 8);
    RANGE("mooring.fender_stiffness", m->fender_stiffness, 0.0, 1e9);
    RANGE("mooring.fender_contact", m->fender_contact, 0.0, 1.0);
    RANGE("jetty_distance", p->jetty_distance, 0.5 * s->beam + 1.0,
          p->breakwater.distance_from_coast - 0.5 * s->beam - 1.0);
    RANGE("ship_x", p->ship_x, -1e5, 1e5);
    RANGE("low_frequency_damping.surge", p->damping_surge, 0.001, 1.0);
    RANGE("low_frequency_damping.sway", p->damping_sway, 0.001, 1.0);
    RANGE("low_frequency_damping.yaw", p->damping_yaw, 0.001, 1.0);
    RANGE("mesh_refinement", p->mesh_refinement, 0, 4);
    RANGE("hydro.n_frequencies", p->n_hydro_frequencies, 2, 1000);
    RANGE("hydro.f_min", p->hydro_f_min, 0.001, p->hydro_f_max * 0.999);
    RANGE("hydro.n_low", p->n_hydro_low, 0, 200);
    RANGE("hydro.f_low", p->hydro_f_low, 1e-4, 0.999 * p->hydro_f_min);
    RANGE("hydro.f_max", p->hydro_f_max, 0.01, 2.0);
    RANGE("transfer.count", p->n_transfer, 1, 100000);
    RANGE("transfer.from_hz", p->transfer_f_min, 1e-4, p->transfer_f_max);
    RANGE("transfer.to_hz", p->transfer_f_max, 1e-4, 5.0);
    RANGE("transfer.direction_deg", p->transfer_direction_deg, 1.0, 179.0);
    RANGE_COUNT("study.breakwater_lengths", p->n_lengths, 1, LW_TERMINAL_MAX_LIST);
    RANGE_COUNT("study.crest_heights", p->n_crests, 1, LW_TERMINAL_MAX_LIST);
    RANGE_COUNT("study.shores", p->n_shores, 1, LW_TERMINAL_MAX_LIST);
    RANGE_COUNT("study.directions_deg", p->n_directions, 1, LW_TERMINAL_MAX_LIST);
    for (int i = 0; i < p->n_lengths; ++i) {
        char key[80];
        snprintf(key, sizeof key, "terminal.study.breakwater_lengths[%d]", i);
        RANGE_AT(key, p->lengths[i], 0.0, 1e5);
    }
    for (int i = 0; i < p->n_crests; ++i) {
        char key[80];
        snprintf(key, sizeof key, "terminal.study.crest_heights[%d]", i);
        RANGE_AT(key, p->crests[i], -10.0, 20.0);
    }
    for (int i = 0; i < p->n_shores; ++i) {
        char key[80];
        snprintf(key, sizeof key, "terminal.study.shores[%d].slope", i);
        RANGE_AT(key, p->shores[i].slope, 1e-3, 10.0);
    }
    for (int i = 0; i < p->n_directions; ++i) {
        char key[80];
        snprintf(key, sizeof key, "terminal.study.directions_deg[%d]", i);
        RANGE_AT(key, p->directions_deg[i], 1.0, 179.0);
    }
    RANGE("threads", p->threads, 0, 64);
    lw_sea_state sea = p->sea;
    LW_TRY(lw_sea_state_validate(&sea, err));
    return LW_OK;
}

/* ---- wave field of one layout ---- */
typedef struct field {
    const lw_terminal_params *p;
    lw_wavefield *wf; /* NULL: open sea */
    int part;         /* 0 incident only (open), 1 diffracted, 2 total */
} field;

static int field_create(field *f, const lw_terminal_params *p, double length, double crest,
                        const lw_terminal_shore *shore, int part, lw_error *err)
{
    f->p = p;
    f->wf = NULL;
    f->part = part;
    lw_breakwater bw = p->breakwater;
    bw.length = length > 0 ? length : 1.0; /* the open sea still needs the coast's K_r */
    bw.crest_height = crest;
    lw_coast coast = {.type = shore->rocky ? LW_COAST_ROCKY : LW_COAST_BEACH, .slope = shore->slope,
                      .reflection = 0};
    LW_TRY(lw_wavefield_create(&f->wf, &p->water, &bw, &coast, err));
    f->part = length > 0 ? part : (part == 0 ? 0 : 3); /* 3: open sea with coast */
    return LW_OK;
}

static double complex select_part(const lw_wf_parts *w, int part)
{
    return part == 1 ? w->diffracted : w->total;
}

/* the local wave at n points (xs, y) for one component */
static void field_local(const field *f, const lw_wf_coefficients *c, int n, const double *xs,
                        double y, lw_local_wave *out)
{
    double k = c->wavenumber, cx = cos(c->direction), sy = sin(c->direction);
    if (f->part == 0 || f->part == 3) {
        double kr = f->part == 3 ? c->coast_reflection : 0.0;
        for (int i = 0; i < n; ++i) {
            double complex inc = cexp(I * k * (xs[i] * cx + y * sy));
            double complex ref = kr * cexp(I * k * (xs[i] * cx - y * sy));
            out[i].eta = inc + ref;
            out[i].eta_x = I * k * cx * (inc + ref);
            out[i].eta_y = I * k * sy * (inc - ref);
            out[i].eta_xx = -k * k * cx * cx * (inc + ref);
        }
        return;
    }
    const double d = GRADIENT_STEP;
    for (int i = 0; i < n; ++i) {
        lw_wf_parts c0, xp, xm, yp, ym;
        lw_wavefield_point(f->wf, c, xs[i], y, &c0);
        lw_wavefield_point(f->wf, c, xs[i] + d, y, &xp);
        lw_wavefield_point(f->wf, c, xs[i] - d, y, &xm);
        lw_wavefield_point(f->wf, c, xs[i], y + d, &yp);
        lw_wavefield_point(f->wf, c, xs[i], y - d, &ym);
        out[i].eta = select_part(&c0, f->part);
        out[i].eta_x = (select_part(&xp, f->part) - select_part(&xm, f->part)) / (2 * d);
        out[i].eta_y = (select_part(&yp, f->part) - select_part(&ym, f->part)) / (2 * d);
        out[i].eta_xx =
            (select_part(&xp, f->part) - 2.0 * out[i].eta + select_part(&xm, f->part)) / (d * d);
    }
}

/* ---- equations of motion: six degrees of freedom ---- */
/* table position of omega: omega[j] <= omega < omega[j+1], weight w of j+1 (held outside) */
static void table_weight(const lw_terminal_hull *h, double omega, int *j, double *w)
{
    int n = h->n_freq;
    if (n == 1 || omega <= h->omega[0]) {
        *j = 0, *w = 0;
        return;
    }
    if (omega >= h->omega[n - 1]) {
        *j = n - 2, *w = 1;
        return;
    }
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (h->omega[mid] < omega)
            lo = mid;
        else
            hi = mid;
    }
    *j = lo;
    *w = (omega - h->omega[lo]) / (h->omega[lo + 1] - h->omega[lo]);
}

/* 6 x 6 added mass and radiation damping of the ship at omega (tables of terminal_hull.c) */
static void ship_matrices(const lw_terminal_hull *h, int radiation_model, double omega,
                          double A[36], double B[36])
{
    int j;
    double w;
    table_weight(h, omega, &j, &w);
    int j1 = h->n_freq > 1 ? j + 1 : j;
    const double *Bt = radiation_model == LW_TERMINAL_RADIATION_STRIP ? h->B6_strip : h->B6_3d;
    for (int q = 0; q < 36; ++q) {
        A[q] = (1 - w) * h->A6[36 * j + q] + w * h->A6[36 * j1 + q];
        B[q] = (1 - w) * Bt[36 * j + q] + w * Bt[36 * j1 + q];
    }
}

static const int horizontal[3] = {0, 1, 5}; /* surge, sway, yaw: the mooring's modes */

typedef struct motion_model {
    const lw_terminal_hull *hull;
    int radiation_model;
    double M[6][6], C[6][6];
    double B_lf[6];
    lw_roll_damping roll;
    /* Ikeda's roll damping as linearised: friction sqrt(omega) + roll_linear omega +
     * roll_equivalent (the quadratic parts' stochastic equivalent) */
    double roll_linear, roll_equivalent;
} motion_model;

static double roll_viscous(const motion_model *mm, double omega)
{
    return mm->roll.friction * sqrt(fmax(omega, 0.0)) + mm->roll_linear * omega +
           mm->roll_equivalent;
}

static int motion_model_init(motion_model *mm, const lw_terminal_params *p,
                             const lw_terminal_hull *h, const double K[3][3], lw_error *err)
{
    memset(mm, 0, sizeof *mm);
    mm->hull = h;
    mm->radiation_model = p->radiation_model;
    /* rigid-body mass about the ship centre on the waterline, G at (0, 0, z_G) */
    double m = h->mass, zg = h->z_g;
    double kxx = p->ship.roll_gyradius * p->ship.beam, kyy = p->ship.pitch_gyradius * p->ship.length_pp;
    mm->M[0][0] = m * (1.0 + p->ship.surge_added_mass);
    mm->M[1][1] = m;
    mm->M[2][2] = m;
    mm->M[3][3] = m * (kxx * kxx + zg * zg);
    mm->M[4][4] = m * (kyy * kyy + zg * zg);
    mm->M[5][5] = h->yaw_inertia;
    mm->M[0][4] = mm->M[4][0] = m * zg;
    mm->M[1][3] = mm->M[3][1] = -m * zg;
    memcpy(mm->C, h->C6, sizeof mm->C);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            mm->C[horizontal[r]][horizontal[c]] += K[r][c];
    /* the lines' heave, roll and pitch stiffness and their couplings with every mode
     * (terminal_mooring.c); the surge-sway-yaw block is the caller's stiffness */
    {
        lw_terminal_mooring moor;
        double K6[6][6];
        LW_TRY(lw_terminal_mooring_create(&moor, &p->ship, &p->mooring, err));
        LW_TRY(lw_terminal_mooring_stiffness6(&moor, K6, err));
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) {
                int hr = r == 0 || r == 1 || r == 5, hc = c == 0 || c == 1 || c == 5;
                if (!(hr && hc))
                    mm->C[r][c] += K6[r][c];
            }
    }
    double A[36], B[36];
    ship_matrices(h, p->radiation_model, h->omega[0], A, B);
    double zeta[3] = {p->damping_surge, p->damping_sway, p->damping_yaw};
    for (int i = 0; i < 3; ++i) {
        int d = horizontal[i];
        mm->B_lf[d] = 2.0 * zeta[i] * sqrt(fmax(K[i][i], 0.0) * (mm->M[d][d] + A[7 * d]));
    }
    lw_roll_hull rh = {.length = p->ship.length_pp, .beam = p->ship.beam, .draft = p->ship.draft,
                       .block_coefficient = h->displacement / (p->ship.length_pp * p->ship.beam * p->ship.draft),
                       .midship_coefficient = p->ship.midship_coefficient,
                       .bilge_radius = sqrt((1.0 - p->ship.midship_coefficient) * p->ship.beam *
                                            p->ship.draft / (2.0 - M_PI / 2.0)),
                       .og = -zg, .bilge_keel_height = p->ship.bilge_keel_height,
                       .bilge_keel_length = p->ship.bilge_keel_length * p->ship.length_pp,
                       .density = p->water.density,
                       .kinematic_viscosity = 1.19e-6 /* sea water at 15 C (ITTC 2011) */};
    /* the strips' sections for the eddy component */
    lw_roll_section *sec = lw_malloc((size_t)h->n_strips * sizeof *sec);
    if (!sec)
        return lw_fail(err, LW_ENOMEM, "roll damping: out of memory");
    for (int i = 0; i < h->n_strips; ++i)
        sec[i] = (lw_roll_section){.beam = h->beam[i], .draft = h->draft[i],
                                   .bilge_radius = h->bilge[i], .area = h->area[i],
                                   .length = h->dx[i]};
    rh.n_sections = h->n_strips;
    rh.sections = sec;
    int st = lw_roll_damping_ikeda(&rh, &mm->roll, err);
    lw_free(sec);
    return st;
}

/* xi = H(omega) F, six modes: Gaussian elimination with partial pivoting */
static void motion_solve(const motion_model *mm, double omega, const double complex F[6],
                         double complex xi[6])
{
    double A[36], B[36];
    ship_matrices(mm->hull, mm->radiation_model, omega, A, B);
    double b44 = roll_viscous(mm, omega);
    double complex Z[6][7];
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
            double damp = B[6 * r + c] + (r == c ? mm->B_lf[r] : 0.0) + (r == 3 && c == 3 ? b44 : 0.0);
            Z[r][c] = -omega * omega * (A[6 * r + c] + mm->M[r][c]) - I * omega * damp + mm->C[r][c];
        }
        Z[r][6] = F[r];
    }
    for (int c = 0; c < 6; ++c) {
        int piv = c;
        for (int r = c + 1; r < 6; ++r)
            if (cabs(Z[r][c]) > cabs(Z[piv][c]))
                piv = r;
        if (piv != c)
            for (int q = 0; q < 7; ++q) {
                double complex t = Z[c][q];
                Z[c][q] = Z[piv][q];
                Z[piv][q] = t;
            }
        for (int r = c + 1; r < 6; ++r) {
            double complex f = Z[r][c] / Z[c][c];
            for (int q = c; q < 7; ++q)
                Z[r][q] -= f * Z[c][q];
        }
    }
    for (int r = 5; r >= 0; --r) {
        double complex s = Z[r][6];
        for (int q = r + 1; q < 6; ++q)
            s -= Z[r][q] * xi[q];
        xi[r] = s / Z[r][r];
    }
}

/* spread variance v at frequency f (Hz) into the spectrum bins (linear between bin centres) */
static void spectrum_add(double *spec, double f, double v)
{
    const double df = LW_TERMINAL_SPECTRUM_DF;
    double u = f / df - 0.5;
    int j = (int)floor(u);
    double w = u - j;
    if (j >= 0 && j < LW_TERMINAL_N_SPECTRUM)
        spec[j] += (1 - w) * v / df;
    if (j + 1 >= 0 && j + 1 < LW_TERMINAL_N_SPECTRUM)
        spec[j + 1] += w * v / df;
    if (j < 0 && j + 1 < LW_TERMINAL_N_SPECTRUM)
        spec[0] += (1 - w) * v / df;
}

double complex lw_terminal_release_phase(double kp, double theta_p, double kq, double theta_q,
                                         double k_free, double x_s, double y_s, double y_release)
{
    double dkx = kp * cos(theta_p) - kq * cos(theta_q), dky = kp * sin(theta_p) - kq * sin(theta_q);
    double dk = hypot(dkx, dky);
    if (!(dk > 0))
        return 1.0;
    double ex = dkx / dk, ey = dky / dk;
    /* back along the ray from the ship to the release line (ey < 0: toward the coast) */
    double s = fabs(ey) > 1e-12 ? (y_s - y_release) / ey : 0.0;
    double xr = x_s - s * ex, yr = y_s - s * ey;
    return cexp(I * (dk - k_free) * (ex * xr + ey * yr));
}

void lw_terminal_long_wave_forces(const lw_terminal_hull *hull, const lw_water *water,
                                  double omega, double k, int n_samples, double x_first,
                                  double spacing, const lw_local_wave *samples,
                                  lw_local_wave *scratch, double complex force[6])
{
    for (int i = 0; i < hull->n_strips; ++i) {
        double u = (hull->x[i] - x_first) / spacing;
        int s0 = (int)floor(u);
        if (s0 < 0)
            s0 = 0;
        if (s0 > n_samples - 2)
            s0 = n_samples - 2;
        double wgt = u - s0;
        const lw_local_wave *a = &samples[s0], *b = &samples[s0 + 1];
        scratch[i].eta = (1 - wgt) * a->eta + wgt * b->eta;
        scratch[i].eta_x = (1 - wgt) * a->eta_x + wgt * b->eta_x;
        scratch[i].eta_y = (1 - wgt) * a->eta_y + wgt * b->eta_y;
        scratch[i].eta_xx = (1 - wgt) * a->eta_xx + wgt * b->eta_xx;
    }
    lw_terminal_strip_forces(hull, water, omega, k, scratch, force);
}


/* ---- the wave field of a group of layouts sharing the breakwater length and direction ----
 * The study varies the crest height and the shore for every length and direction; the
 * diffracted field (the strip BEMs and their point values, most of the study's time) depends
 * on neither.  By wavefield.h (lw_wavefield_point) the total field of a layout is
 *     total = d + T X + K_r (d' + T X'),
 * d and X the diffracted and the transmitted (per unit transmission coefficient) fields at the
 * point, d' and X' the same at its coast image (x, -y), T and K_r the layout's transmission and
 * coast reflection.  The transmitted direction theta_t depends on the breakwater type and the
 * wave direction only (transmission.h), so d, X, d', X' are evaluated once per group at every
 * stencil point of field_local and combined per layout; the combination is the one
 * lw_wavefield_point makes (the results agree to round-off: bench-terminal's dump).  Long waves
 * of equal frequency and direction (the difference frequencies of evenly spaced components
 * repeat) share one field evaluation and one unit-amplitude force.
 * The layout's own T, K_r and warning flags come from a wave field with its crest and shore and
 * the longest allowed breakwater ("coefficient field"): the coefficients do not depend on the
 * length (wavefield.c, coefficients()), and at that length no strip BEM is solved for them. */
#define COEFFICIENT_FIELD_LENGTH 1.0e5 /* m, the largest breakwater.length wavefield accepts */
#define STENCIL 5                      /* centre, x + d, x - d, y + d, y - d */
#define LONG_BASIS_MAX_BYTES (64u << 20) /* long-wave parts kept per group; beyond: per layout */

typedef struct stencil_parts {
    double complex v[STENCIL][4]; /* d, X, d', X' at the stencil points */
} stencil_parts;

typedef struct layout_group {
    const lw_terminal_params *p;
    const lw_terminal_hull *hull;
    double length, direction_deg;
    lw_sea_state sea;
    lw_sea_components *comps;
    lw_wavefield *geom;      /* the breakwater's field (its BEM cache); NULL: open sea */
    lw_wf_coefficients *c1;  /* per first-order component, from geom (or open sea) */
    stencil_parts *s1;       /* [j * (ns + 1) + i], i = ns the ship centre (centre point only) */
    int n_slots;             /* distinct (frequency, direction) of the long waves */
    int *long_slot;          /* long wave m -> slot */
    int *slot_first;         /* slot -> its first long wave */
    lw_wf_coefficients *cl;  /* per slot, from geom */
    stencil_parts *sl;       /* [slot * (LONG_WAVE_POINTS + 1) + q] or NULL: evaluated per layout */
    double xl[LONG_WAVE_POINTS];
} layout_group;

static void layout_group_free(layout_group *g)
{
    lw_sea_components_free(&g->comps);
    lw_wavefield_free(&g->geom);
    lw_free(g->c1);
    lw_free(g->s1);
    lw_free(g->long_slot);
    lw_free(g->slot_first);
    lw_free(g->cl);
    lw_free(g->sl);
    memset(g, 0, sizeof *g);
}

/* d, X, d', X' at the stencil of (x, y) (only the centre when centre_only) */
static void stencil_eval(const lw_wavefield *wf, const lw_wf_coefficients *c_geom, double x,
                         double y, int centre_only, stencil_parts *out)
{
    lw_wf_coefficients cb = *c_geom;
    cb.transmission = 1.0;     /* X per unit T */
    cb.coast_reflection = 0.0; /* the image is evaluated explicitly below */
    const double d = GRADIENT_STEP;
    const double sx[STENCIL] = {x, x + d, x - d, x, x}, sy[STENCIL] = {y, y, y, y + d, y - d};
    memset(out, 0, sizeof *out);
    for (int s = 0; s < (centre_only ? 1 : STENCIL); ++s) {
        lw_wf_parts a, b;
        lw_wavefield_point(wf, &cb, sx[s], sy[s], &a);
        lw_wavefield_point(wf, &cb, sx[s], -sy[s], &b);
        out->v[s][0] = a.diffracted;
        out->v[s][1] = a.transmitted;
        out->v[s][2] = b.diffracted;
        out->v[s][3] = b.transmitted;
    }
}

/* the layout's local wave from the group's parts (field_local's differences of the total) */
static void stencil_combine(const stencil_parts *sp, double complex T, double kr, int centre_only,
                            lw_local_wave *out)
{
    double complex tot[STENCIL];
    for (int s = 0; s < (centre_only ? 1 : STENCIL); ++s) {
        const double complex *v = sp->v[s];
        double complex reflected = kr * (v[2] + T * v[3]);
        tot[s] = v[0] + T * v[1] + reflected;
    }
    const double d = GRADIENT_STEP;
    out->eta = tot[0];
    if (centre_only) {
        out->eta_x = out->eta_y = out->eta_xx = 0;
        return;
    }
    out->eta_x = (tot[1] - tot[2]) / (2 * d);
    out->eta_y = (tot[3] - tot[4]) / (2 * d);
    out->eta_xx = (tot[1] - 2.0 * out->eta + tot[2]) / (d * d);
}

typedef struct long_key {
    double omega, direction;
    int index;
} long_key;

static int compare_long_key(const void *pa, const void *pb)
{
    const long_key *a = pa, *b = pb;
    if (a->omega != b->omega)
        return a->omega < b->omega ? -1 : 1;
    if (a->direction != b->direction)
        return a->direction < b->direction ? -1 : 1;
    return a->index - b->index;
}

/* the long-wave parts of slot s at the LONG_WAVE_POINTS points and the centre */
static void long_slot_eval(const layout_group *g, int s, stencil_parts *out)
{
    const double y = g->p->jetty_distance, x0 = g->p->ship_x;
    for (int q = 0; q < LONG_WAVE_POINTS; ++q)
        stencil_eval(g->geom, &g->cl[s], g->xl[q], y, 0, &out[q]);
    stencil_eval(g->geom, &g->cl[s], x0, y, 1, &out[LONG_WAVE_POINTS]);
}

/* crest: the crest height the group's field prepares the BEMs with (the transmitted direction's
 * BEM is solved up front only where that crest transmits; elsewhere on first use) */
static int layout_group_create_with(layout_group *g, const lw_terminal_params *p,
                                    const lw_terminal_hull *hull, double length, double crest,
                                    double direction_deg, lw_sea_components *given,
                                    lw_error *err);

static int layout_group_create(layout_group *g, const lw_terminal_params *p,
                               const lw_terminal_hull *hull, double length, double crest,
                               double direction_deg, lw_error *err)
{
    return layout_group_create_with(g, p, hull, length, crest, direction_deg, NULL, err);
}

/* given: the components to use (adopted, freed with the group); NULL: the sea state's */
static int layout_group_create_with(layout_group *g, const lw_terminal_params *p,
                                    const lw_terminal_hull *hull, double length, double crest,
                                    double direction_deg, lw_sea_components *given,
                                    lw_error *err)
{
    memset(g, 0, sizeof *g);
    g->p = p;
    g->hull = hull;
    g->length = length;
    g->direction_deg = direction_deg;
    g->sea = p->sea;
    g->sea.direction_deg = -direction_deg;
    const lw_water *w = &p->water;
    int ns = hull->n_strips, status;
    long_key *keys = NULL;
    if (given) {
        g->comps = given;
        status = LW_OK;
    } else
        status = lw_sea_components_create(&g->comps, &g->sea, w->depth, w->gravity, err);
    if (status < 0)
        goto fail;
    const lw_sea_components *comps = g->comps;
    int n1 = comps->n_first, nl = comps->n_long;
    double x_aft = hull->x[0] - 0.5 * hull->dx[0], x_fwd = hull->x[ns - 1] + 0.5 * hull->dx[ns - 1];
    for (int q = 0; q < LONG_WAVE_POINTS; ++q)
        g->xl[q] = p->ship_x + x_aft + (x_fwd - x_aft) * q / (LONG_WAVE_POINTS - 1);
    /* long waves of equal (frequency, direction) to rounding, as wavefield.c's BEM cache */
    g->long_slot = lw_malloc((size_t)(nl > 0 ? nl : 1) * sizeof *g->long_slot);
    g->slot_first = lw_malloc((size_t)(nl > 0 ? nl : 1) * sizeof *g->slot_first);
    keys = lw_malloc((size_t)(nl > 0 ? nl : 1) * sizeof *keys);
    if (!g->long_slot || !g->slot_first || !keys) {
        status = lw_fail(err, LW_ENOMEM, "terminal layout: out of memory (%d long waves)", nl);
        goto fail;
    }
    for (int m = 0; m < nl; ++m)
        keys[m] = (long_key){comps->long_omega[m], comps->long_direction[m], m};
    qsort(keys, (size_t)nl, sizeof *keys, compare_long_key);
    g->n_slots = 0;
    for (int i = 0; i < nl; ++i) {
        int s = g->n_slots - 1;
        if (s >= 0) {
            double om = comps->long_omega[g->slot_first[s]], th = comps->long_direction[g->slot_first[s]];
            if (fabs(keys[i].omega - om) <= 1e-12 * om && fabs(keys[i].direction - th) <= 1e-12) {
                g->long_slot[keys[i].index] = s;
                continue;
            }
        }
        g->slot_first[g->n_slots] = keys[i].index;
        g->long_slot[keys[i].index] = g->n_slots++;
    }
    lw_free(keys);
    keys = NULL;
    int ns1 = ns + 1;
    g->c1 = lw_calloc((size_t)(n1 > 0 ? n1 : 1), sizeof *g->c1);
    g->cl = lw_calloc((size_t)(g->n_slots > 0 ? g->n_slots : 1), sizeof *g->cl);
    if (!g->c1 || !g->cl) {
        status = lw_fail(err, LW_ENOMEM, "terminal layout: out of memory");
        goto fail;
    }
    if (!(length > 0))
        return LW_OK; /* open sea: analytic, per layout (field_local) */
    lw_breakwater bw = p->breakwater;
    bw.length = length;
    lw_coast coast = {.type = LW_COAST_BEACH, .slope = p->shore.slope, .reflection = 0};
    if (p->shore.rocky)
        coast.type = LW_COAST_ROCKY; /* unused: the coast enters through K_r alone */
    bw.crest_height = crest;
    status = lw_wavefield_create(&g->geom, &p->water, &bw, &coast, err);
    if (status < 0)
        goto fail;
    g->s1 = lw_malloc((size_t)(n1 > 0 ? n1 : 1) * ns1 * sizeof *g->s1);
    if (!g->s1) {
        status = lw_fail(err, LW_ENOMEM, "terminal layout: out of memory (%d components)", n1);
        goto fail;
    }
    for (int j = 0; j < n1; ++j) {
        /* solves the BEMs of (k, theta) and (k, theta_t) and reports their failures */
        status = lw_wavefield_coefficients(g->geom, comps->omega[j], comps->direction[j],
                                           g->sea.hs, g->sea.tp, 0, &g->c1[j], err);
        if (status < 0)
            goto fail;
        for (int i = 0; i < ns1; ++i)
            stencil_eval(g->geom, &g->c1[j], i < ns ? p->ship_x + hull->x[i] : p->ship_x,
                         p->jetty_distance, i == ns, &g->s1[(size_t)j * ns1 + i]);
    }
    size_t per_slot = (size_t)(LONG_WAVE_POINTS + 1) * sizeof(stencil_parts);
    if (g->n_slots > 0 && (size_t)g->n_slots * per_slot <= LONG_BASIS_MAX_BYTES)
        g->sl = lw_malloc((size_t)g->n_slots * per_slot);
    for (int s = 0; s < g->n_slots; ++s) {
        int m = g->slot_first[s];
        status = lw_wavefield_coefficients(g->geom, comps->long_omega[m], comps->long_direction[m],
                                           g->sea.hs, g->sea.tp, 1, &g->cl[s], err);
        if (status < 0)
            goto fail;
        if (g->sl)
            long_slot_eval(g, s, g->sl + (size_t)s * (LONG_WAVE_POINTS + 1));
    }
    return LW_OK;
fail:
    lw_free(keys);
    layout_group_free(g);
    return status;
}

/* the layout's coefficients agree with the group field's in everything but T, K_r, flags */
static int check_coefficients(const lw_wf_coefficients *lay, const lw_wf_coefficients *geom,
                              lw_error *err)
{
    if (lay->wavenumber != geom->wavenumber || lay->direction != geom->direction ||
        lay->transmitted_direction != geom->transmitted_direction ||
        lay->face_reflection != geom->face_reflection)
        return lw_fail(err, LW_ENUMERIC,
                       "terminal layout: the wave field's coefficients at omega = %g rad/s depend "
                       "on more than the crest and the shore (transmitted direction %g / %g rad)",
                       lay->omega, lay->transmitted_direction, geom->transmitted_direction);
    return LW_OK;
}

/* Newman's slow-drift pair force of components j and q on the strips (sway Q[1] and yaw
 * Q[5] added): per strip the local waves split into their +y and -y travelling parts
 * (across-ship wavenumber fractions kyr), times the strip's drift coefficient at the mean
 * frequency; scale carries the pair's amplitudes (2 a_j a_q, or 2 per unit amplitudes). */
static void newman_strip_forces(const lw_terminal_hull *hull, int ns, const double *kyr,
                                const lw_local_wave *wf1, int j, int q, double om_mean,
                                double k_mean, double kj, double kq, double scale,
                                double complex *Q)
{
    for (int i = 0; i < ns; ++i) {
        double sj = kyr[(size_t)j * ns + i], sq = kyr[(size_t)q * ns + i];
        double D = lw_terminal_drift_coefficient(hull, i, om_mean, k_mean, k_mean * sqrt(sj * sq));
        const lw_local_wave *a = &wf1[(size_t)j * ns + i], *b = &wf1[(size_t)q * ns + i];
        double complex am = 0.5 * (a->eta - a->eta_y / (I * kj * sj));
        double complex ap = 0.5 * (a->eta + a->eta_y / (I * kj * sj));
        double complex bm = 0.5 * (b->eta - b->eta_y / (I * kq * sq));
        double complex bp = 0.5 * (b->eta + b->eta_y / (I * kq * sq));
        double complex fy = scale * D * (-am * conj(bm) + ap * conj(bp)) * hull->dx[i];
        Q[1] += fy;
        Q[5] += hull->x[i] * fy;
    }
}

/* Point t of the fine difference-frequency grid mu = dom/2 + (t + 1/2) dmu over the lines
 * n = 1 .. n_lines (spacing dom), and its hat weights: the value there is
 * (1 - wgt) line n0 + wgt line n1 (held at the end lines). */
static double lf_fine_point(int t, double dom, double dmu, int n_lines, int *n0, int *n1,
                            double *wgt)
{
    double mu = 0.5 * dom + (t + 0.5) * dmu;
    double u = mu / dom;
    int lo = (int)floor(u);
    double w = u - lo;
    if (lo < 1)
        lo = 1, w = 0;
    *n1 = lo + 1 <= n_lines ? lo + 1 : n_lines;
    if (lo > n_lines)
        lo = n_lines;
    *n0 = lo;
    *wgt = w;
    return mu;
}

static int group_layout(const layout_group *g, const double stiffness[3][3], double crest,
                        const lw_terminal_shore *shore, lw_terminal_row *row, double *spectra,
                        lw_error *err)
{
    const lw_terminal_params *p = g->p;
    const lw_terminal_hull *hull = g->hull;
    double length = g->length, direction_deg = g->direction_deg;
    memset(row, 0, sizeof *row);
    row->breakwater_length = length;
    row->crest_height = crest;
    row->direction_deg = direction_deg;
    row->shore = *shore;
    lw_sea_state sea = g->sea;
    const lw_water *w = &p->water;
    const lw_sea_components *comps = g->comps;
    field fld = {0};
    int ns = hull->n_strips, ns1 = ns + 1, status;
    double *xs = NULL, *lf_freq = NULL, *kyr = NULL;
    lw_local_wave *wf1 = NULL, *wfl = NULL, *wstrip = NULL, centre;
    double complex *F1 = NULL, *Flong = NULL, *pairQ = NULL, *xi1 = NULL, *Fslot = NULL;
    double *slot_eta = NULL;
    stencil_parts *scratch = NULL;
    double *S_lf = NULL; /* cross-spectral matrix per line: 6x6 complex stored as 72 doubles */
    /* open sea: the analytic field; otherwise the coefficients alone (see layout_group) */
    status = field_create(&fld, p, length > 0 ? COEFFICIENT_FIELD_LENGTH : 0.0, crest, shore, 2,
                          err);
    if (status < 0)
        goto done;
    int n1 = comps->n_first, nl = comps->n_long, nsl = g->n_slots;
    xs = lw_malloc((size_t)ns * sizeof *xs);
    kyr = lw_malloc((size_t)(n1 > 0 ? n1 : 1) * ns * sizeof *kyr);
    wf1 = lw_malloc((size_t)(n1 > 0 ? n1 : 1) * ns * sizeof *wf1);
    wfl = lw_malloc((size_t)LONG_WAVE_POINTS * sizeof *wfl);
    wstrip = lw_malloc((size_t)ns * sizeof *wstrip);
    F1 = lw_malloc((size_t)(n1 > 0 ? n1 : 1) * 6 * sizeof *F1);
    xi1 = lw_malloc((size_t)(n1 > 0 ? n1 : 1) * 6 * sizeof *xi1);
    Flong = lw_malloc((size_t)(nl > 0 ? nl : 1) * 6 * sizeof *Flong);
    Fslot = lw_malloc((size_t)(nsl > 0 ? nsl : 1) * 6 * sizeof *Fslot);
    slot_eta = lw_malloc((size_t)(nsl > 0 ? nsl : 1) * 2 * sizeof *slot_eta); /* |eta|, k */
    scratch = lw_malloc((size_t)(LONG_WAVE_POINTS + 1) * sizeof *scratch);
    if (!xs || !kyr || !wf1 || !wfl || !wstrip || !F1 || !xi1 || !Flong || !Fslot || !slot_eta ||
        !scratch) {
        status = lw_fail(err, LW_ENOMEM, "terminal layout: out of memory");
        goto done;
    }
    for (int i = 0; i < ns; ++i)
        xs[i] = p->ship_x + hull->x[i];
    double y = p->jetty_distance, x0 = p->ship_x;
    double var_short = 0, var_long = 0;
    const double *xl = g->xl;
    /* first-order components */
    double fp = 1.0 / sea.tp, df_comp = (sea.f_max_over_fp - sea.f_min_over_fp) * fp / sea.n_frequencies;
    for (int j = 0; j < n1; ++j) {
        lw_wf_coefficients c;
        status = lw_wavefield_coefficients(fld.wf, comps->omega[j], comps->direction[j], sea.hs,
                                           sea.tp, 0, &c, err);
        if (status < 0)
            goto done;
        row->flags |= c.flags;
        if (g->geom) {
            status = check_coefficients(&c, &g->c1[j], err);
            if (status < 0)
                goto done;
            for (int i = 0; i < ns; ++i)
                stencil_combine(&g->s1[(size_t)j * ns1 + i], c.transmission, c.coast_reflection, 0,
                                &wf1[(size_t)j * ns + i]);
            stencil_combine(&g->s1[(size_t)j * ns1 + ns], c.transmission, c.coast_reflection, 1,
                            &centre);
        } else {
            field_local(&fld, &c, ns, xs, y, wf1 + (size_t)j * ns);
            field_local(&fld, &c, 1, &x0, y, &centre);
        }
        double a = comps->amplitude[j] * cabs(centre.eta);
        var_short += 0.5 * a * a;
        lw_terminal_strip_forces(hull, w, comps->omega[j], c.wavenumber, wf1 + (size_t)j * ns,
                                 F1 + 6 * j);
        for (int i = 0; i < ns; ++i)
            kyr[(size_t)j * ns + i] =
                lw_terminal_across_wavenumber(&wf1[(size_t)j * ns + i], c.wavenumber) / c.wavenumber;
    }
    /* long waves: the full strip-theory force of the released free wave (issue 14: the FEM's
     * sectional force, i.e. (rho A + mu_11) dv/dt for k B << 1, not Froude-Krylov alone), the
     * wave continuous with the bound wave where it is released on the breakwater line; the
     * unit-amplitude field and force once per (frequency, direction) slot */
    for (int s = 0; s < nsl; ++s) {
        int m0 = g->slot_first[s];
        lw_wf_coefficients c;
        status = lw_wavefield_coefficients(fld.wf, comps->long_omega[m0], comps->long_direction[m0],
                                           sea.hs, sea.tp, 1, &c, err);
        if (status < 0)
            goto done;
        row->flags |= c.flags;
        if (g->geom) {
            status = check_coefficients(&c, &g->cl[s], err);
            if (status < 0)
                goto done;
            const stencil_parts *sp = g->sl ? g->sl + (size_t)s * (LONG_WAVE_POINTS + 1) : scratch;
            if (!g->sl)
                long_slot_eval(g, s, scratch);
            for (int q = 0; q < LONG_WAVE_POINTS; ++q)
                stencil_combine(&sp[q], c.transmission, c.coast_reflection, 0, &wfl[q]);
            stencil_combine(&sp[LONG_WAVE_POINTS], c.transmission, c.coast_reflection, 1, &centre);
        } else {
            field_local(&fld, &c, LONG_WAVE_POINTS, xl, y, wfl);
            field_local(&fld, &c, 1, &x0, y, &centre);
        }
        slot_eta[2 * s] = cabs(centre.eta);
        slot_eta[2 * s + 1] = c.wavenumber;
        lw_terminal_long_wave_forces(hull, w, comps->long_omega[m0], c.wavenumber, LONG_WAVE_POINTS,
                                     xl[0] - x0, xl[1] - xl[0], wfl, wstrip, Fslot + 6 * s);
    }
    for (int m = 0; m < nl; ++m) {
        int s = g->long_slot[m];
        int jp = comps->long_first[m], jq = comps->long_second[m];
        double kp = lw_wavenumber(comps->omega[jp], w->depth, w->gravity);
        double kq = lw_wavenumber(comps->omega[jq], w->depth, w->gravity);
        double complex phase = lw_terminal_release_phase(kp, comps->direction[jp], kq,
                                                         comps->direction[jq], slot_eta[2 * s + 1],
                                                         x0, y, p->breakwater.distance_from_coast);
        double a = comps->long_amplitude[m] * slot_eta[2 * s];
        var_long += 0.5 * a * a;
        for (int d = 0; d < 6; ++d)
            Flong[6 * m + d] = Fslot[6 * s + d] * comps->long_amplitude[m] * phase;
    }
    row->hs_short = 4.0 * sqrt(var_short);
    row->hs_long = 4.0 * sqrt(var_long);

    motion_model mm;
    status = motion_model_init(&mm, p, hull, stiffness, err);
    if (status < 0)
        goto done;
    const double deg = 180.0 / M_PI;
    /* first order, with Ikeda's roll damping linearised for the Gaussian roll by the shared
     * stochastic linearisation (src/motion/linearisation.h): B_eq = sqrt(8/pi) B_q sigma_rate,
     * the amplitude-dependent coefficients at the significant roll amplitude 2 sigma_roll,
     * iterated by lw_lin_iteration (the low-frequency roll is left out of sigma) */
    {
        lw_lin_iteration it;
        lw_lin_iteration_init(&it, 1, NULL, 0, 0);
        double quad;
        lw_roll_damping_coefficients(&mm.roll, 0.0, &mm.roll_linear, &quad);
        for (;;) {
            mm.roll_equivalent = it.damping[0];
            double var_rate = 0, var_roll = 0;
            for (int j = 0; j < n1; ++j) {
                double complex F[6];
                for (int d = 0; d < 6; ++d)
                    F[d] = comps->amplitude[j] * F1[6 * j + d];
                motion_solve(&mm, comps->omega[j], F, xi1 + 6 * j);
                double x2 = 0.5 * creal(xi1[6 * j + 3] * conj(xi1[6 * j + 3]));
                var_roll += x2;
                var_rate += comps->omega[j] * comps->omega[j] * x2;
            }
            double sigma_rate = sqrt(var_rate), lin_next, target;
            lw_roll_damping_coefficients(&mm.roll, 2.0 * sqrt(var_roll), &lin_next, &quad);
            target = lw_lin_stochastic_damping(quad, sigma_rate);
            int step = lw_lin_iteration_step(&it, &sigma_rate, &target, err);
            if (step < 0) {
                lw_error_prefix(err, "roll damping: ");
                status = step;
                goto done;
            }
            if (step == 1)
                break;
            mm.roll_linear = lin_next;
        }
    }
    double var1[6] = {0}, varlf[6] = {0};
    double *spec[3] = {spectra, spectra ? spectra + LW_TERMINAL_N_SPECTRUM : NULL,
                       spectra ? spectra + 2 * LW_TERMINAL_N_SPECTRUM : NULL};
    if (spectra)
        memset(spectra, 0, 3 * LW_TERMINAL_N_SPECTRUM * sizeof *spectra);
    for (int j = 0; j < n1; ++j) {
        double complex F[6], xi[6];
        for (int d = 0; d < 6; ++d)
            F[d] = comps->amplitude[j] * F1[6 * j + d];
        motion_solve(&mm, comps->omega[j], F, xi);
        for (int d = 0; d < 6; ++d) {
            double sc = d >= 3 ? deg : 1.0;
            var1[d] += 0.5 * creal(xi[d] * conj(xi[d])) * sc * sc;
        }
        for (int e = 0; e < 3; ++e)
            if (spectra)
                spectrum_add(spec[e], comps->omega[j] / (2 * M_PI),
                             0.5 * creal(xi[horizontal[e]] * conj(xi[horizontal[e]])) *
                                 (e == 2 ? deg * deg : 1.0));
    }
    {
        /* the roll damping actually used, as a fraction of critical at the roll natural frequency */
        double A[36], B[36];
        double om = sqrt(mm.C[3][3] / (mm.M[3][3] + hull->A6[36 * 0 + 21]));
        for (int it = 0; it < 20; ++it) {
            ship_matrices(hull, mm.radiation_model, om, A, B);
            om = sqrt(mm.C[3][3] / (mm.M[3][3] + A[21]));
        }
        ship_matrices(hull, mm.radiation_model, om, A, B);
        double b44 = B[21] + roll_viscous(&mm, om);
        row->roll_damping_ratio = b44 / (2.0 * sqrt(mm.C[3][3] * (mm.M[3][3] + A[21])));
    }
    /* low-frequency force lines mu_n = n df */
    double dom = 2 * M_PI * df_comp;
    int n_lines = 0;
    for (int j = 0; j < n1; ++j)
        for (int q = 0; q < n1; ++q) {
            int n = (int)lround((comps->omega[j] - comps->omega[q]) / dom);
            if (n > n_lines)
                n_lines = n;
        }
    if (n_lines >= 1) {
        S_lf = lw_calloc((size_t)(n_lines + 1) * 72, sizeof *S_lf);
        pairQ = lw_malloc((size_t)n1 * n1 * 6 * sizeof *pairQ);
        if (!S_lf || !pairQ) {
            status = lw_fail(err, LW_ENOMEM, "terminal layout: out of memory (%d pairs)", n1 * n1);
            goto done;
        }
        /* pair forces: slow drift, Newman (1974) with the local across-ship wavenumbers */
        for (int j = 0; j < n1; ++j)
            for (int q = 0; q < n1; ++q) {
                double complex *Q = pairQ + 6 * ((size_t)j * n1 + q);
                for (int d = 0; d < 6; ++d)
                    Q[d] = 0;
                if (!(comps->omega[j] > comps->omega[q] + 0.5 * dom))
                    continue;
                double om_mean = 0.5 * (comps->omega[j] + comps->omega[q]);
                double k_mean = lw_wavenumber(om_mean, w->depth, w->gravity);
                double kj = lw_wavenumber(comps->omega[j], w->depth, w->gravity);
                double kq = lw_wavenumber(comps->omega[q], w->depth, w->gravity);
                double scale = 2.0 * comps->amplitude[j] * comps->amplitude[q];
                newman_strip_forces(hull, ns, kyr, wf1, j, q, om_mean, k_mean, kj, kq, scale, Q);
            }
        /* plus the long wave of the same pair (coherent) */
        for (int m = 0; m < nl; ++m) {
            int j = comps->long_first[m], q = comps->long_second[m];
            double complex *Q = pairQ + 6 * ((size_t)j * n1 + q);
            for (int d = 0; d < 6; ++d)
                Q[d] += Flong[6 * m + d];
        }
        /* cross-spectral matrix on the lines, per rad/s */
        for (int j = 0; j < n1; ++j)
            for (int q = 0; q < n1; ++q) {
                if (!(comps->omega[j] > comps->omega[q] + 0.5 * dom))
                    continue;
                int n = (int)lround((comps->omega[j] - comps->omega[q]) / dom);
                const double complex *Q = pairQ + 6 * ((size_t)j * n1 + q);
                double *S = S_lf + 72 * (size_t)n;
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 6; ++c) {
                        double complex v = 0.5 * Q[r] * conj(Q[c]) / dom;
                        S[2 * (6 * r + c)] += creal(v);
                        S[2 * (6 * r + c) + 1] += cimag(v);
                    }
            }
        /* integrate |H|^2 S over mu in [dom/2, (n_lines + 1/2) dom] */
        int n_fine = LF_POINTS_PER_LINE * n_lines;
        double dmu = n_lines * dom / n_fine;
        for (int t = 0; t < n_fine; ++t) {
            int n0, n1_;
            double wgt, mu = lf_fine_point(t, dom, dmu, n_lines, &n0, &n1_, &wgt);
            double complex S[6][6];
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) {
                    const double *a = S_lf + 72 * (size_t)n0 + 2 * (6 * r + c);
                    const double *b = S_lf + 72 * (size_t)n1_ + 2 * (6 * r + c);
                    S[r][c] = (1 - wgt) * (a[0] + I * a[1]) + wgt * (b[0] + I * b[1]);
                }
            /* response cross spectrum H S H^H: columns of H from unit forces */
            double complex H[6][6];
            for (int c = 0; c < 6; ++c) {
                double complex e[6] = {0, 0, 0, 0, 0, 0}, col[6];
                e[c] = 1.0;
                motion_solve(&mm, mu, e, col);
                for (int r = 0; r < 6; ++r)
                    H[r][c] = col[r];
            }
            for (int d = 0; d < 6; ++d) {
                double complex s = 0;
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 6; ++c)
                        s += H[d][r] * S[r][c] * conj(H[d][c]);
                double sc = d >= 3 ? deg : 1.0;
                double v = creal(s) * dmu * sc * sc;
                varlf[d] += v;
                for (int e = 0; e < 3; ++e)
                    if (spectra && horizontal[e] == d)
                        spectrum_add(spec[e], mu / (2 * M_PI), v);
            }
        }
    }
    row->surge_sig = 4.0 * sqrt(var1[0] + varlf[0]);
    row->sway_sig = 4.0 * sqrt(var1[1] + varlf[1]);
    row->yaw_sig_deg = 4.0 * sqrt(var1[5] + varlf[5]);
    row->surge_sig_lf = 4.0 * sqrt(varlf[0]);
    row->sway_sig_lf = 4.0 * sqrt(varlf[1]);
    row->yaw_sig_lf_deg = 4.0 * sqrt(varlf[5]);
    row->heave_sig = 4.0 * sqrt(var1[2] + varlf[2]);
    row->roll_sig_deg = 4.0 * sqrt(var1[3] + varlf[3]);
    row->pitch_sig_deg = 4.0 * sqrt(var1[4] + varlf[4]);
    row->heave_sig_lf = 4.0 * sqrt(varlf[2]);
    row->roll_sig_lf_deg = 4.0 * sqrt(varlf[3]);
    row->pitch_sig_lf_deg = 4.0 * sqrt(varlf[4]);
    status = LW_OK;
done:
    lw_wavefield_free(&fld.wf);
    lw_free(Fslot);
    lw_free(slot_eta);
    lw_free(scratch);
    lw_free(xs);
    lw_free(kyr);
    lw_free(wf1);
    lw_free(wfl);
    lw_free(wstrip);
    lw_free(F1);
    lw_free(xi1);
    lw_free(Flong);
    lw_free(pairQ);
    lw_free(S_lf);
    lw_free(lf_freq);
    return status;
}

int lw_terminal_layout(const lw_terminal_params *p, const lw_terminal_hull *hull,
                       const double stiffness[3][3], double length, double crest,
                       const lw_terminal_shore *shore, double direction_deg,
                       lw_terminal_row *row, double *spectra, lw_error *err)
{
    layout_group g;
    LW_TRY(layout_group_create(&g, p, hull, length, crest, direction_deg, err));
    int st = group_layout(&g, stiffness, crest, shore, row, spectra, err);
    layout_group_free(&g);
    return st;
}

int lw_terminal_transfer(const lw_terminal_params *p, const lw_terminal_hull *hull,
                         double length, double crest, const lw_terminal_shore *shore,
                         double direction_deg, int which, int n, const double *f_hz,
                         double complex *force, lw_error *err)
{
    field fld;
    if (which == 0)
        length = 0; /* incident wave alone */
    LW_TRY(field_create(&fld, p, length, crest, shore, which, err));
    int ns = hull->n_strips, status = LW_OK;
    double *xs = lw_malloc((size_t)ns * sizeof *xs);
    lw_local_wave *waves = lw_malloc((size_t)ns * sizeof *waves);
    if (!xs || !waves) {
        status = lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory");
        goto done;
    }
    for (int i = 0; i < ns; ++i)
        xs[i] = p->ship_x + hull->x[i];
    for (int j = 0; j < n; ++j) {
        double omega = 2 * M_PI * f_hz[j];
        lw_wf_coefficients c;
        status = lw_wavefield_coefficients(fld.wf, omega, -direction_deg * M_PI / 180.0, p->sea.hs,
                                           p->sea.tp, 0, &c, err);
        if (status < 0)
            goto done;
        field_local(&fld, &c, ns, xs, p->jetty_distance, waves);
        double complex F[6];
        lw_terminal_strip_forces(hull, &p->water, omega, c.wavenumber, waves, F);
        for (int m = 0; m < 6; ++m)
            force[(size_t)m * n + j] = F[m];
    }
done:
    lw_wavefield_free(&fld.wf);
    lw_free(xs);
    lw_free(waves);
    return status;
}

void lw_terminal_result_free(lw_terminal_result **result)
{
    if (!result || !*result)
        return;
    lw_terminal_result *r = *result;
    lw_free(r->f_hz);
    for (int m = 0; m < 6; ++m) {
        lw_free(r->open[m]);
        lw_free(r->sheltered[m]);
        lw_free(r->total[m]);
    }
    lw_free(r->rows);
    for (int d = 0; d < 3; ++d)
        lw_free(r->spectrum[d]);
    lw_free(r);
    *result = NULL;
}

/* ---- the study on threads ---- */
typedef struct study_job {
    const lw_terminal_params *p;
    const lw_terminal_hull *hull;
    lw_terminal_result *r;
    double (*K)[3];
    pthread_mutex_t lock; /* guards the result rows */
    int chunks, n_items; /* work items: chunks per (length, direction) group x groups */
} study_job;

static void row_layout(const lw_terminal_params *p, int idx, double *len, double *crest,
                       lw_terminal_shore *shore, double *dir)
{
    int i = idx;
    int id = i % p->n_directions;
    i /= p->n_directions;
    int is = i % p->n_shores;
    i /= p->n_shores;
    int ic = i % p->n_crests;
    i /= p->n_crests;
    *len = p->lengths[i];
    *crest = p->crests[ic];
    *shore = p->shores[is];
    *dir = p->directions_deg[id];
}

/* one work item: the layouts [first, last) of the crest x shore list of one (length,
 * direction) group, sharing its wave field (layout_group) */
static int study_item(study_job *job, int item, double *spec, lw_error *err)
{
    const lw_terminal_params *p = job->p;
    int per_group = p->n_crests * p->n_shores;
    int group = item / job->chunks, chunk = item % job->chunks;
    int il = group / p->n_directions, id = group % p->n_directions;
    int first = per_group * chunk / job->chunks, last = per_group * (chunk + 1) / job->chunks;
    if (first >= last)
        return LW_OK;
    double crest_min = p->crests[0];
    for (int c = 1; c < p->n_crests; ++c)
        crest_min = fmin(crest_min, p->crests[c]); /* the most transmitting: its BEMs up front */
    layout_group g;
    int st = layout_group_create(&g, p, job->hull, p->lengths[il], crest_min,
                                 p->directions_deg[id], err);
    if (st < 0) {
        lw_error_prefix(err, "study (L_b %g, direction %g deg): ", p->lengths[il],
                        p->directions_deg[id]);
        return st;
    }
    for (int q = first; q < last && st >= 0; ++q) {
        int ic = q / p->n_shores, is = q % p->n_shores;
        int idx = ((il * p->n_crests + ic) * p->n_shores + is) * p->n_directions + id;
        double len, crest, dir;
        lw_terminal_shore shore;
        row_layout(p, idx, &len, &crest, &shore, &dir);
        lw_terminal_row row;
        st = group_layout(&g, (const double (*)[3])job->K, crest, &shore, &row, spec, err);
        if (st < 0) {
            lw_error_prefix(err, "study row %d (L_b %g, R_c %g, direction %g deg): ", idx, len,
                            crest, dir);
            break;
        }
        pthread_mutex_lock(&job->lock);
        job->r->rows[idx] = row;
        for (int d = 0; d < 3; ++d)
            memcpy(job->r->spectrum[d] + (size_t)idx * LW_TERMINAL_N_SPECTRUM,
                   spec + d * LW_TERMINAL_N_SPECTRUM, LW_TERMINAL_N_SPECTRUM * sizeof(double));
        pthread_mutex_unlock(&job->lock);
    }
    layout_group_free(&g);
    return st;
}

/* one work item on a runner worker (lw_runner_item_fn): its own wave field and scratch */
static int study_runner_item(void *user, int thread, long item, lw_error *err)
{
    (void)thread;
    double spec[3 * LW_TERMINAL_N_SPECTRUM];
    return study_item(user, (int)item, spec, err);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int lw_terminal_run(const lw_terminal_params *p, lw_terminal_result **result, lw_error *err)
{
    if (!p || !result)
        return lw_fail(err, LW_EINVAL, "lw_terminal_run: NULL argument");
    *result = NULL;
    LW_TRY(lw_terminal_params_validate(p, err));
    lw_terminal_result *r = lw_calloc(1, sizeof *r);
    if (!r)
        return lw_fail(err, LW_ENOMEM, "terminal result: out of memory");
    lw_terminal_hull *hull = NULL;
    double complex *F = NULL;
    int status;
    double t0 = now_s();
    status = lw_terminal_hull_create(&hull, p, err);
    if (status < 0)
        goto fail;
    r->time_hydro = now_s() - t0;
    r->displacement = hull->displacement;
    r->mass = hull->mass;
    r->gm_t = hull->gm_t;
    r->gm_l = hull->gm_l;
    {
        double A[36], Bm[36], kxx = p->ship.roll_gyradius * p->ship.beam, zg = hull->z_g;
        /* hydrostatic + mooring roll stiffness (the lines' K_44, terminal_mooring.c) */
        lw_terminal_mooring m6;
        double K6[6][6];
        status = lw_terminal_mooring_create(&m6, &p->ship, &p->mooring, err);
        if (status >= 0)
            status = lw_terminal_mooring_stiffness6(&m6, K6, err);
        if (status < 0)
            goto fail;
        r->roll_stiffness_mooring = K6[3][3];
        double c44 = hull->C6[3][3] + K6[3][3];
        double i44 = hull->mass * (kxx * kxx + zg * zg), om = sqrt(c44 / i44);
        for (int it = 0; it < 30; ++it) {
            ship_matrices(hull, p->radiation_model, om, A, Bm);
            om = sqrt(c44 / (i44 + A[21]));
        }
        r->roll_period = 2 * M_PI / om;
    }
    /* mooring */
    lw_terminal_mooring moor;
    status = lw_terminal_mooring_create(&moor, &p->ship, &p->mooring, err);
    if (status < 0)
        goto fail;
    status = lw_terminal_mooring_stiffness(&moor, r->stiffness, err);
    if (status < 0)
        goto fail;
    for (int i = 0; i < moor.n_lines; ++i) {
        double len = 0, k;
        for (int c = 0; c < 3; ++c)
            len += (moor.bollard[i][c] - moor.fairlead[i][c]) * (moor.bollard[i][c] - moor.fairlead[i][c]);
        status = lw_terminal_line_tension(&moor, i, sqrt(len), &r->line_tension[i], &k, err);
        if (status < 0)
            goto fail;
    }
    {
        double A[36], Bm[36];
        ship_matrices(hull, p->radiation_model, hull->omega[0], A, Bm);
        double mass[3] = {hull->mass * (1 + p->ship.surge_added_mass), hull->mass, hull->yaw_inertia};
        for (int d = 0; d < 3; ++d)
            r->natural_period[d] = r->stiffness[d][d] > 0
                                       ? 2 * M_PI * sqrt((mass[d] + A[7 * horizontal[d]]) / r->stiffness[d][d])
                                       : INFINITY;
        for (int d = 0; d < 3; ++d)
            for (int model = 0; model < 2; ++model) {
                double om = 2 * M_PI / r->natural_period[d], Am[36], Bmod[36];
                int h = horizontal[d];
                ship_matrices(hull, model, om, Am, Bmod);
                r->radiation_zeta[model][d] =
                    isfinite(om) && r->stiffness[d][d] > 0
                        ? Bmod[7 * h] / (2.0 * sqrt(r->stiffness[d][d] * (mass[d] + Am[7 * h])))
                        : 0.0;
            }
    }
    /* transfer functions */
    int n = p->n_transfer;
    r->n_transfer = n;
    r->f_hz = lw_malloc((size_t)n * sizeof *r->f_hz);
    F = lw_malloc((size_t)n * 6 * sizeof *F);
    int missing = 0;
    for (int m = 0; m < 6; ++m) {
        r->open[m] = lw_malloc((size_t)n * sizeof(double));
        r->sheltered[m] = lw_malloc((size_t)n * sizeof(double));
        r->total[m] = lw_malloc((size_t)n * sizeof(double));
        if (!r->open[m] || !r->sheltered[m] || !r->total[m])
            missing = 1;
    }
    if (!r->f_hz || !F || missing) {
        status = lw_fail(err, LW_ENOMEM, "terminal transfer functions: out of memory");
        goto fail;
    }
    for (int j = 0; j < n; ++j)
        r->f_hz[j] = n > 1 ? p->transfer_f_min + (p->transfer_f_max - p->transfer_f_min) * j / (n - 1)
                           : p->transfer_f_min;
    for (int which = 0; which < 3; ++which) {
        status = lw_terminal_transfer(p, hull, p->breakwater.length, p->breakwater.crest_height,
                                      &p->shore, p->transfer_direction_deg, which, n, r->f_hz, F, err);
        if (status < 0)
            goto fail;
        double **dst = which == 0 ? r->open : which == 1 ? r->sheltered : r->total;
        for (int m = 0; m < 6; ++m)
            for (int j = 0; j < n; ++j)
                dst[m][j] = cabs(F[(size_t)m * n + j]);
    }
    /* the study */
    r->n_rows = p->n_lengths * p->n_crests * p->n_shores * p->n_directions;
    r->rows = lw_calloc((size_t)r->n_rows, sizeof *r->rows);
    for (int d = 0; d < 3; ++d)
        r->spectrum[d] = lw_calloc((size_t)r->n_rows * LW_TERMINAL_N_SPECTRUM, sizeof(double));
    if (!r->rows || !r->spectrum[0] || !r->spectrum[1] || !r->spectrum[2]) {
        status = lw_fail(err, LW_ENOMEM, "terminal study of %d rows: out of memory", r->n_rows);
        goto fail;
    }
    double t1 = now_s();
    study_job job = {.p = p, .hull = hull, .r = r, .K = r->stiffness};
    pthread_mutex_init(&job.lock, NULL);
    int nt = p->threads > 0 ? p->threads : 2;
    if (nt > r->n_rows)
        nt = r->n_rows;
    /* one item per group when the groups share out evenly over the threads, else each group
     * split in nt parts (each part evaluates the group's field again) */
    int n_groups = p->n_lengths * p->n_directions, per_group = p->n_crests * p->n_shores;
    job.chunks = (n_groups % nt == 0 || n_groups >= 4 * nt) ? 1 : (nt < per_group ? nt : per_group);
    job.n_items = n_groups * job.chunks;
    lw_runner_options ro = {.threads = nt};
    status = lw_runner_for(job.n_items, study_runner_item, &job, &ro, NULL, err);
    pthread_mutex_destroy(&job.lock);
    r->time_study = now_s() - t1;
    if (status < 0)
        goto fail;
    lw_free(F);
    lw_terminal_hull_free(&hull);
    *result = r;
    return LW_OK;
fail:
    lw_free(F);
    lw_terminal_hull_free(&hull);
    lw_terminal_result_free(&r);
    return status;
}

/* ---- transfer functions once per layout (terminal.h; issue 17) ---- */
struct lw_terminal_group {
    layout_group g;
    int n;           /* grid bins */
    double f_lo, df; /* Hz */
};

/* the grid as first-order components of unit amplitude, and every pair's bound long wave
 * per unit amplitudes, in the order and by the formulas of lw_sea_components_create (a
 * long-crested sea, no cutoff) */
static int unit_components(const lw_terminal_params *p, double theta, int n, double f_lo,
                           double df, lw_sea_components **out, lw_error *err)
{
    *out = NULL;
    lw_sea_components *c = lw_calloc(1, sizeof *c);
    size_t npairs = (size_t)n * (size_t)(n - 1) / 2;
    if (c) {
        c->omega = lw_malloc((size_t)n * sizeof *c->omega);
        c->direction = lw_malloc((size_t)n * sizeof *c->direction);
        c->amplitude = lw_malloc((size_t)n * sizeof *c->amplitude);
        size_t np = npairs > 0 ? npairs : 1;
        c->long_omega = lw_malloc(np * sizeof *c->long_omega);
        c->long_direction = lw_malloc(np * sizeof *c->long_direction);
        c->long_amplitude = lw_malloc(np * sizeof *c->long_amplitude);
        c->long_first = lw_malloc(np * sizeof *c->long_first);
        c->long_second = lw_malloc(np * sizeof *c->long_second);
    }
    if (!c || !c->omega || !c->direction || !c->amplitude || !c->long_omega ||
        !c->long_direction || !c->long_amplitude || !c->long_first || !c->long_second) {
        lw_sea_components_free(&c);
        return lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory (%d bins)", n);
    }
    const double depth = p->water.depth, grav = p->water.gravity;
    for (int i = 0; i < n; ++i) {
        double f = f_lo + (i + 0.5) * df;
        c->omega[i] = 2.0 * M_PI * f;
        c->direction[i] = theta;
        c->amplitude[i] = 1.0;
    }
    c->n_first = n;
    size_t m = 0;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            if (!(c->omega[a] > c->omega[b]))
                continue;
            double kp = lw_wavenumber(c->omega[a], depth, grav);
            double kq = lw_wavenumber(c->omega[b], depth, grav);
            double kx = kp * cos(c->direction[a]) - kq * cos(c->direction[b]);
            double ky = kp * sin(c->direction[a]) - kq * sin(c->direction[b]);
            if (ky >= -1e-12 * (kp + kq))
                continue;
            c->long_omega[m] = c->omega[a] - c->omega[b];
            c->long_direction[m] = atan2(ky, kx);
            c->long_amplitude[m] = lw_setdown_transfer(c->omega[a], c->direction[a], c->omega[b],
                                                       c->direction[b], depth, grav);
            c->long_first[m] = a;
            c->long_second[m] = b;
            ++m;
        }
    c->n_long = (int)m;
    *out = c;
    return LW_OK;
}

int lw_terminal_group_create(const lw_terminal_params *p, const lw_terminal_hull *hull,
                             double length, double crest_min, double direction_deg, int n,
                             double f_lo, double df, lw_terminal_group **out, lw_error *err)
{
    *out = NULL;
    if (!(n >= 2 && f_lo > 0 && df > 0))
        return lw_fail(err, LW_EINVAL, "terminal transfer grid: %d bins from %g Hz by %g Hz "
                       "(need >= 2 bins, f > 0)", n, f_lo, df);
    if (p->sea.s_max > 0 && p->sea.n_directions > 1)
        return lw_fail(err, LW_EINVAL, "terminal transfer functions: long-crested seas only "
                       "(sea_state spreading s_max = %g)", p->sea.s_max);
    lw_terminal_group *t = lw_calloc(1, sizeof *t);
    if (!t)
        return lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory");
    t->n = n;
    t->f_lo = f_lo;
    t->df = df;
    lw_sea_components *comps = NULL;
    int st = unit_components(p, -direction_deg * M_PI / 180.0, n, f_lo, df, &comps, err);
    if (st >= 0)
        st = layout_group_create_with(&t->g, p, hull, length, crest_min, direction_deg, comps, err);
    if (st < 0) {
        lw_free(t);
        return st;
    }
    *out = t;
    return LW_OK;
}

void lw_terminal_group_free(lw_terminal_group **g)
{
    if (!g || !*g)
        return;
    layout_group_free(&(*g)->g);
    lw_free(*g);
    *g = NULL;
}

/* Simpson integral of the spectrum over [a, b], 8 panels (seastate_components.c's bins) */
static double simpson_variance(const lw_spectrum *s, double a, double b)
{
    double h = (b - a) / 8, sum = 0.0;
    for (int i = 0; i <= 8; ++i) {
        double w = (i == 0 || i == 8) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * lw_spectrum_density_hz(s, a + i * h);
    }
    return sum * h / 3.0;
}

int lw_terminal_grid_amplitudes(const lw_sea_state *sea, int n, double f_lo, double df,
                                double *amp, int *first, int *last, lw_error *err)
{
    lw_spectrum s;
    LW_TRY(sea->spectrum == LW_WF_SPECTRUM_JONSWAP
               ? lw_spectrum_jonswap(&s, sea->hs, sea->tp, sea->gamma, err)
               : lw_spectrum_pierson_moskowitz(&s, sea->hs, sea->tp, err));
    double fp = 1.0 / sea->tp;
    double band_lo = sea->f_min_over_fp * fp, band_hi = sea->f_max_over_fp * fp;
    double tol = 1e-9 * df; /* a bin edge on the band's edge to rounding is inside */
    *first = n;
    *last = 0;
    for (int i = 0; i < n; ++i) {
        double f = f_lo + (i + 0.5) * df, a = f - 0.5 * df, b = f + 0.5 * df;
        double var = 0;
        if (a >= band_lo - tol && b <= band_hi + tol)
            var = simpson_variance(&s, a, b);
        else if (b > band_lo && a < band_hi)
            var = simpson_variance(&s, fmax(a, band_lo), fmin(b, band_hi));
        amp[i] = var > 0 ? sqrt(2.0 * var) : 0.0;
        if (amp[i] > 0) {
            if (i < *first)
                *first = i;
            *last = i + 1;
        }
    }
    if (*first >= *last)
        *first = *last = 0;
    return LW_OK;
}

/* the horizontal motions' pairs of the cross terms (lw_terminal_moments.cross1): surge-sway,
 * surge-yaw, sway-yaw (modes 0, 1, 5), in m and rad */
static const int cross_a[3] = {0, 0, 1}, cross_b[3] = {1, 5, 5};
#define TF_R_STRIDE 18
#define TF_G_OUT 9 /* G's outputs: the six modes' auto terms and the three cross terms */
struct lw_terminal_tf {
    const lw_terminal_group *grp;
    const lw_terminal_params *p;
    int n, n_nodes;
    double node_hs[LW_TERMINAL_MAX_NODES], node_tp[LW_TERMINAL_MAX_NODES];
    double node_u[LW_TERMINAL_MAX_NODES]; /* the interpolation variable: T (open sea: K_r) */
    int order[LW_TERMINAL_MAX_NODES];     /* nodes by (node_u, node_hs) */
    int open_sea;
    double theta;
    field coef;           /* the layout's T, K_r and flags for a sea state */
    lw_roll_damping roll;
    double *omega;        /* [n] rad/s */
    double complex *h3;   /* [j * 6 + d]: H_0's roll column */
    double complex *xi0;  /* [((k * n + j) * 4 + part) * 6 + d]: H_0 F_part per unit amplitude */
    double *R;            /* [(k * npairs + pair) * TF_R_STRIDE + d]: R_jq (d < 6), with mu^2
                           * (6 + d), and the horizontal cross terms (12 + c, with mu^2 15 + c) */
    size_t npairs;
    unsigned flags;
};

void lw_terminal_transfer_free(lw_terminal_tf **t)
{
    if (!t || !*t)
        return;
    lw_wavefield_free(&(*t)->coef.wf);
    lw_free((*t)->omega);
    lw_free((*t)->h3);
    lw_free((*t)->xi0);
    lw_free((*t)->R);
    lw_free(*t);
    *t = NULL;
}

unsigned lw_terminal_transfer_flags(const lw_terminal_tf *t) { return t->flags; }

/* part (0 d, 1 X, 2 d', 3 X') of the stencil as a local wave (stencil_combine's differences) */
static void stencil_part(const stencil_parts *sp, int part, lw_local_wave *out)
{
    const double d = GRADIENT_STEP;
    out->eta = sp->v[0][part];
    out->eta_x = (sp->v[1][part] - sp->v[2][part]) / (2 * d);
    out->eta_y = (sp->v[3][part] - sp->v[4][part]) / (2 * d);
    out->eta_xx = (sp->v[1][part] - 2.0 * out->eta + sp->v[2][part]) / (d * d);
}

/* the open sea's parts: 0 the incident wave, 2 its coast image (K_r = 1), 1 and 3 none */
static void open_part(double k, double theta, double x, double y, int part, lw_local_wave *out)
{
    memset(out, 0, sizeof *out);
    if (part == 1 || part == 3)
        return;
    double cx = cos(theta), sy = sin(theta);
    double sgn = part == 0 ? 1.0 : -1.0;
    double complex e = cexp(I * k * (x * cx + sgn * y * sy));
    out->eta = e;
    out->eta_x = I * k * cx * e;
    out->eta_y = sgn * I * k * sy * e;
    out->eta_xx = -k * k * cx * cx * e;
}

/* the stochastic roll linearisation of group_layout for one sea state, with the rank-one
 * update of H_0 (Sherman-Morrison): xi = xi_0 + h_3 z xi_0,3 / (1 - z h_33), z = i omega dB,
 * dB = roll_linear omega + roll_equivalent; fills the variances and second moments of the six
 * motions and the converged roll_linear, roll_equivalent */
static int roll_solve(const lw_terminal_tf *t, const double complex *xi0c, const double *amp,
                      int first, int last, double var[6], double m2[6], double cross[3],
                      double cross2[3], double *lin_out, double *eq_out,
                      double complex *x_out, lw_error *err)
{
    lw_lin_iteration it;
    lw_lin_iteration_init(&it, 1, NULL, 0, 0);
    double lin, quad, eq;
    lw_roll_damping_coefficients(&t->roll, 0.0, &lin, &quad);
    for (;;) {
        eq = it.damping[0];
        double var_rate = 0, var_roll = 0;
        for (int j = first; j < last; ++j) {
            double om = t->omega[j];
            double complex z = I * om * (lin * om + eq);
            double complex x3 = amp[j] * xi0c[6 * j + 3] / (1.0 - z * t->h3[6 * j + 3]);
            double x2 = 0.5 * creal(x3 * conj(x3));
            var_roll += x2;
            var_rate += om * om * x2;
        }
        double sigma_rate = sqrt(var_rate), lin_next, target;
        lw_roll_damping_coefficients(&t->roll, 2.0 * sqrt(var_roll), &lin_next, &quad);
        target = lw_lin_stochastic_damping(quad, sigma_rate);
        int step = lw_lin_iteration_step(&it, &sigma_rate, &target, err);
        if (step < 0) {
            lw_error_prefix(err, "roll damping: ");
            return step;
        }
        if (step == 1)
            break;
        lin = lin_next;
    }
    const double deg = 180.0 / M_PI;
    for (int d = 0; d < 6; ++d)
        var[d] = m2[d] = 0;
    for (int c = 0; c < 3; ++c)
        cross[c] = cross2[c] = 0;
    for (int j = first; j < last; ++j) {
        double om = t->omega[j];
        double complex z = I * om * (lin * om + eq);
        const double complex *x0 = xi0c + 6 * j, *h = t->h3 + 6 * j;
        double complex s = z * x0[3] / (1.0 - z * h[3]), xs[6];
        for (int d = 0; d < 6; ++d) {
            double complex x = amp[j] * (x0[d] + h[d] * s);
            double sc = d >= 3 ? deg : 1.0;
            double v = 0.5 * creal(x * conj(x)) * sc * sc;
            xs[d] = x;
            if (x_out) /* lw_terminal_transfer_motions: the very x the sums below use */
                x_out[6 * j + d] = x;
            var[d] += v;
            m2[d] += v * om * om;
        }
        /* the co-spectrum Re(x_a conj(x_b)) / 2 of the pair: the covariance (SI units) */
        for (int c = 0; c < 3; ++c) {
            double v = 0.5 * creal(xs[cross_a[c]] * conj(xs[cross_b[c]]));
            cross[c] += v;
            cross2[c] += v * om * om;
        }
    }
    *lin_out = lin;
    *eq_out = eq;
    return LW_OK;
}

/* xi_0 of the sea state's field: sum of the parts with (1, T, K_r, K_r T) */
static void combine_parts(const lw_terminal_tf *t, int k, double complex T, double kr,
                          int first, int last, double complex *xi0c)
{
    const double complex c[4] = {1.0, T, kr, kr * T};
    for (int j = first; j < last; ++j) {
        const double complex *x = t->xi0 + ((size_t)k * t->n + j) * 24;
        for (int d = 0; d < 6; ++d)
            xi0c[6 * j + d] = c[0] * x[d] + c[1] * x[6 + d] + c[2] * x[12 + d] + c[3] * x[18 + d];
    }
}

/* node k of a transfer: the parts' first-order transfer with the node's across-ship
 * wavenumbers, its roll linearisation, the pairs' low-frequency response */
static int transfer_node(lw_terminal_tf *t, const double stiffness[3][3],
                         const double complex *H0, int k, lw_error *err)
{
    const layout_group *g = &t->grp->g;
    const lw_terminal_params *p = g->p;
    const lw_terminal_hull *hull = g->hull;
    const lw_water *w = &p->water;
    const lw_sea_components *comps = g->comps;
    int n = t->n, ns = hull->n_strips, ns1 = ns + 1, nsl = g->n_slots, nl = comps->n_long;
    double y = p->jetty_distance, x0 = p->ship_x, hs = t->node_hs[k], tp = t->node_tp[k];
    int status = LW_OK;
    lw_local_wave *wf1 = lw_malloc((size_t)n * ns * sizeof *wf1);
    lw_local_wave *part = lw_malloc((size_t)4 * ns * sizeof *part);
    lw_local_wave *wfl = lw_malloc((size_t)LONG_WAVE_POINTS * sizeof *wfl);
    lw_local_wave *wstrip = lw_malloc((size_t)ns * sizeof *wstrip);
    double *kyr = lw_malloc((size_t)n * ns * sizeof *kyr), *ky = lw_malloc((size_t)ns * sizeof *ky);
    double *xs = lw_malloc((size_t)ns * sizeof *xs), *amp = lw_malloc((size_t)n * sizeof *amp);
    double complex *xi0c = lw_malloc((size_t)n * 6 * sizeof *xi0c);
    double complex *Fslot = lw_malloc((size_t)(nsl > 0 ? nsl : 1) * 6 * sizeof *Fslot);
    double *slot_eta = lw_malloc((size_t)(nsl > 0 ? nsl : 1) * 2 * sizeof *slot_eta);
    double complex *Q = lw_malloc(t->npairs * 6 * sizeof *Q);
    double complex *G = lw_calloc((size_t)n * 2 * TF_G_OUT * 36, sizeof *G); /* [(line * 2 + moment) * TF_G_OUT * 36 + d * 36 + r * 6 + c] */
    stencil_parts *scratch = lw_malloc((size_t)(LONG_WAVE_POINTS + 1) * sizeof *scratch);
    if (!wf1 || !part || !wfl || !wstrip || !kyr || !ky || !xs || !amp || !xi0c || !Fslot ||
        !slot_eta || !Q || !G || !scratch) {
        status = lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory (%d bins)", n);
        goto done;
    }
    for (int i = 0; i < ns; ++i)
        xs[i] = x0 + hull->x[i];
    /* first order: the node's field, its across-ship wavenumbers, the parts' forces */
    double complex T = 0;
    double kr = 0;
    for (int j = 0; j < n; ++j) {
        lw_wf_coefficients c;
        status = lw_wavefield_coefficients(t->coef.wf, comps->omega[j], comps->direction[j], hs, tp,
                                           0, &c, err);
        if (status < 0)
            goto done;
        t->flags |= c.flags;
        T = c.transmission;
        kr = c.coast_reflection;
        if (g->geom)
            for (int i = 0; i < ns; ++i)
                stencil_combine(&g->s1[(size_t)j * ns1 + i], c.transmission, c.coast_reflection, 0,
                                &wf1[(size_t)j * ns + i]);
        else
            field_local(&t->coef, &c, ns, xs, y, wf1 + (size_t)j * ns);
        for (int i = 0; i < ns; ++i) {
            ky[i] = lw_terminal_across_wavenumber(&wf1[(size_t)j * ns + i], c.wavenumber);
            kyr[(size_t)j * ns + i] = ky[i] / c.wavenumber;
        }
        for (int a = 0; a < 4; ++a)
            for (int i = 0; i < ns; ++i) {
                if (g->geom)
                    stencil_part(&g->s1[(size_t)j * ns1 + i], a, &part[(size_t)a * ns + i]);
                else
                    open_part(c.wavenumber, comps->direction[j], xs[i], y, a, &part[(size_t)a * ns + i]);
            }
        double complex F4[24];
        lw_terminal_strip_forces_ky(hull, w, comps->omega[j], c.wavenumber, 4, part, ky, F4);
        for (int a = 0; a < 4; ++a) {
            const double complex *F = F4 + 6 * a;
            double complex *x = t->xi0 + (((size_t)k * n + j) * 4 + a) * 6;
            for (int r = 0; r < 6; ++r) {
                double complex s = 0;
                for (int q = 0; q < 6; ++q)
                    s += H0[(size_t)j * 36 + 6 * r + q] * F[q];
                x[r] = s;
            }
        }
    }
    t->node_u[k] = t->open_sea ? kr : creal(T);
    /* the node's roll linearisation for the low-frequency receptance */
    motion_model mm;
    status = motion_model_init(&mm, p, hull, stiffness, err);
    if (status < 0)
        goto done;
    {
        lw_sea_state sea = g->sea;
        sea.hs = hs;
        sea.tp = tp;
        int first, last;
        double var[6], m2[6];
        status = lw_terminal_grid_amplitudes(&sea, n, t->grp->f_lo, t->grp->df, amp, &first, &last, err);
        if (status < 0)
            goto done;
        combine_parts(t, k, T, kr, 0, n, xi0c);
        double cross_unused[3], cross2_unused[3];
        status = roll_solve(t, xi0c, amp, first, last, var, m2, cross_unused, cross2_unused,
                            &mm.roll_linear, &mm.roll_equivalent, NULL, err);
        if (status < 0)
            goto done;
    }
    /* long waves per slot (group_layout) */
    for (int s = 0; s < nsl; ++s) {
        int m0 = g->slot_first[s];
        lw_wf_coefficients c;
        status = lw_wavefield_coefficients(t->coef.wf, comps->long_omega[m0], comps->long_direction[m0],
                                           hs, tp, 1, &c, err);
        if (status < 0)
            goto done;
        t->flags |= c.flags;
        if (g->geom) {
            const stencil_parts *sp = g->sl ? g->sl + (size_t)s * (LONG_WAVE_POINTS + 1) : scratch;
            if (!g->sl)
                long_slot_eval(g, s, scratch);
            for (int q = 0; q < LONG_WAVE_POINTS; ++q)
                stencil_combine(&sp[q], c.transmission, c.coast_reflection, 0, &wfl[q]);
        } else
            field_local(&t->coef, &c, LONG_WAVE_POINTS, g->xl, y, wfl);
        slot_eta[2 * s + 1] = c.wavenumber;
        lw_terminal_long_wave_forces(hull, w, comps->long_omega[m0], c.wavenumber, LONG_WAVE_POINTS,
                                     g->xl[0] - x0, g->xl[1] - g->xl[0], wfl, wstrip, Fslot + 6 * s);
    }
    /* pair forces per unit amplitudes: slow drift (Newman) + the released long wave */
    double dom = 2 * M_PI * t->grp->df;
    for (int j = 0; j < n; ++j)
        for (int q = 0; q < j; ++q) {
            double complex *Qp = Q + 6 * ((size_t)j * (j - 1) / 2 + q);
            for (int d = 0; d < 6; ++d)
                Qp[d] = 0;
            double om_mean = 0.5 * (comps->omega[j] + comps->omega[q]);
            double k_mean = lw_wavenumber(om_mean, w->depth, w->gravity);
            double kj = lw_wavenumber(comps->omega[j], w->depth, w->gravity);
            double kq = lw_wavenumber(comps->omega[q], w->depth, w->gravity);
            newman_strip_forces(hull, ns, kyr, wf1, j, q, om_mean, k_mean, kj, kq, 2.0, Qp);
        }
    for (int m = 0; m < nl; ++m) {
        int s = g->long_slot[m];
        int jp = comps->long_first[m], jq = comps->long_second[m];
        double kp = lw_wavenumber(comps->omega[jp], w->depth, w->gravity);
        double kq = lw_wavenumber(comps->omega[jq], w->depth, w->gravity);
        double complex phase = lw_terminal_release_phase(kp, comps->direction[jp], kq,
                                                         comps->direction[jq], slot_eta[2 * s + 1],
                                                         x0, y, p->breakwater.distance_from_coast);
        double complex *Qp = Q + 6 * ((size_t)jp * (jp - 1) / 2 + jq);
        for (int d = 0; d < 6; ++d)
            Qp[d] += Fslot[6 * s + d] * comps->long_amplitude[m] * phase;
    }
    /* hat-weighted receptance products on the lines n = 1 .. n - 1 (group_layout's grid) */
    const double deg = 180.0 / M_PI;
    int n_lines = n - 1, n_fine = LF_POINTS_PER_LINE * n_lines;
    double dmu = n_lines * dom / n_fine;
    for (int tt = 0; tt < n_fine; ++tt) {
        int n0, n1_;
        double wgt, mu = lf_fine_point(tt, dom, dmu, n_lines, &n0, &n1_, &wgt);
        double complex H[6][6];
        for (int c = 0; c < 6; ++c) {
            double complex e[6] = {0, 0, 0, 0, 0, 0}, col[6];
            e[c] = 1.0;
            motion_solve(&mm, mu, e, col);
            for (int r = 0; r < 6; ++r)
                H[r][c] = col[r];
        }
        for (int d = 0; d < TF_G_OUT; ++d) {
            /* d < 6: mode d's auto term (deg for rotations); d >= 6: the cross term of the
             * pair cross_a, cross_b (SI units) */
            int da = d < 6 ? d : cross_a[d - 6], db = d < 6 ? d : cross_b[d - 6];
            double sc = d >= 3 && d < 6 ? deg : 1.0, base = dmu * sc * sc;
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) {
                    double complex h = H[da][r] * conj(H[db][c]) * base;
                    size_t o = (size_t)d * 36 + 6 * r + c;
                    G[((size_t)n0 * 2 + 0) * TF_G_OUT * 36 + o] += (1 - wgt) * h;
                    G[((size_t)n0 * 2 + 1) * TF_G_OUT * 36 + o] += (1 - wgt) * h * mu * mu;
                    G[((size_t)n1_ * 2 + 0) * TF_G_OUT * 36 + o] += wgt * h;
                    G[((size_t)n1_ * 2 + 1) * TF_G_OUT * 36 + o] += wgt * h * mu * mu;
                }
        }
    }
    /* R_jq = (1 / (2 domega)) sum_rc Re(Q_r conj(Q_c) G_rc), G Hermitian in (r, c) */
    for (int j = 1; j < n; ++j)
        for (int q = 0; q < j; ++q) {
            size_t pi = (size_t)j * (j - 1) / 2 + q;
            const double complex *Qp = Q + 6 * pi;
            double *Rp = t->R + ((size_t)k * t->npairs + pi) * TF_R_STRIDE;
            int line = (int)lround((comps->omega[j] - comps->omega[q]) / dom);
            if (line < 1)
                line = 1;
            if (line > n_lines)
                line = n_lines;
            for (int mo = 0; mo < 2; ++mo) {
                for (int d = 0; d < 6; ++d) {
                    const double complex *Gd = G + ((size_t)line * 2 + mo) * TF_G_OUT * 36 + (size_t)d * 36;
                    double s = 0;
                    for (int r = 0; r < 6; ++r) {
                        s += creal(Qp[r] * conj(Qp[r])) * creal(Gd[7 * r]);
                        for (int c = r + 1; c < 6; ++c)
                            s += 2.0 * creal(Qp[r] * conj(Qp[c]) * Gd[6 * r + c]);
                    }
                    Rp[6 * mo + d] = 0.5 * s / dom;
                }
                /* cross terms: Re sum_rc Q_r conj(Q_c) H_ar conj(H_bc), G not Hermitian */
                for (int c3 = 0; c3 < 3; ++c3) {
                    const double complex *Gd = G + ((size_t)line * 2 + mo) * TF_G_OUT * 36 + (size_t)(6 + c3) * 36;
                    double s = 0;
                    for (int r = 0; r < 6; ++r)
                        for (int c = 0; c < 6; ++c)
                            s += creal(Qp[r] * conj(Qp[c]) * Gd[6 * r + c]);
                    Rp[12 + 3 * mo + c3] = 0.5 * s / dom;
                }
            }
        }
done:
    lw_free(wf1);
    lw_free(part);
    lw_free(wfl);
    lw_free(wstrip);
    lw_free(kyr);
    lw_free(ky);
    lw_free(xs);
    lw_free(amp);
    lw_free(xi0c);
    lw_free(Fslot);
    lw_free(slot_eta);
    lw_free(Q);
    lw_free(G);
    lw_free(scratch);
    return status;
}

/* node k before the key (u, hs) */
static int node_key_less(const lw_terminal_tf *t, int k, double u, double hs)
{
    double uk = t->node_u[k], eps = 1e-12 * fmax(fabs(u), 1e-3);
    return uk < u - eps || (fabs(uk - u) <= eps && t->node_hs[k] < hs);
}

/* the two nodes bracketing a row of transmission (K_r) u and height hs, and the weight of b */
static double node_bracket(const lw_terminal_tf *t, double u, double hs, int *a, int *b)
{
    if (t->n_nodes == 1) {
        *a = *b = t->order[0];
        return 0.0;
    }
    int s = 0;
    while (s < t->n_nodes - 2 && node_key_less(t, t->order[s + 1], u, hs))
        s++;
    *a = t->order[s];
    *b = t->order[s + 1];
    double ua = t->node_u[*a], ub = t->node_u[*b], w;
    if (ub - ua > 1e-12 * fmax(fabs(ub), 1e-3))
        w = (u - ua) / (ub - ua);
    else
        w = (hs - t->node_hs[*a]) / (t->node_hs[*b] - t->node_hs[*a]);
    return fmin(fmax(w, 0.0), 1.0);
}

int lw_terminal_transfer_create(const lw_terminal_group *grp, const double stiffness[3][3],
                                double crest, const lw_terminal_shore *shore, int n_nodes,
                                const double *node_hs, const double *node_tp,
                                lw_terminal_tf **out, lw_error *err)
{
    *out = NULL;
    if (!(n_nodes >= 1 && n_nodes <= LW_TERMINAL_MAX_NODES))
        return lw_fail(err, LW_EINVAL, "terminal transfer: %d H_s nodes (1 .. %d)", n_nodes,
                       LW_TERMINAL_MAX_NODES);
    for (int k = 0; k < n_nodes; ++k)
        if (!(node_hs[k] > 0) || (k > 0 && !(node_hs[k] > node_hs[k - 1])))
            return lw_fail(err, LW_EINVAL, "terminal transfer: H_s nodes must be > 0 and "
                           "increasing (node %d: %g m)", k, node_hs[k]);
    const layout_group *g = &grp->g;
    const lw_terminal_params *p = g->p;
    const lw_terminal_hull *hull = g->hull;
    int n = grp->n, status;
    lw_terminal_tf *t = lw_calloc(1, sizeof *t);
    double complex *H0 = NULL;
    if (!t)
        return lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory");
    t->grp = grp;
    t->p = p;
    t->n = n;
    t->n_nodes = n_nodes;
    memcpy(t->node_hs, node_hs, (size_t)n_nodes * sizeof *node_hs);
    memcpy(t->node_tp, node_tp, (size_t)n_nodes * sizeof *node_tp);
    t->open_sea = !(g->length > 0);
    t->theta = g->comps->direction[0];
    t->npairs = (size_t)n * (n - 1) / 2;
    status = field_create(&t->coef, p, g->length > 0 ? COEFFICIENT_FIELD_LENGTH : 0.0, crest, shore,
                          2, err);
    if (status < 0)
        goto fail;
    t->omega = lw_malloc((size_t)n * sizeof *t->omega);
    t->h3 = lw_malloc((size_t)n * 6 * sizeof *t->h3);
    t->xi0 = lw_malloc((size_t)n_nodes * n * 24 * sizeof *t->xi0);
    t->R = lw_malloc((size_t)n_nodes * t->npairs * TF_R_STRIDE * sizeof *t->R);
    H0 = lw_malloc((size_t)n * 36 * sizeof *H0);
    if (!t->omega || !t->h3 || !t->xi0 || !t->R || !H0) {
        status = lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory (%d bins, %d nodes)", n,
                         n_nodes);
        goto fail;
    }
    /* H_0: the receptance with the viscous roll damping's friction part only */
    motion_model mm;
    status = motion_model_init(&mm, p, hull, stiffness, err);
    if (status < 0)
        goto fail;
    t->roll = mm.roll;
    mm.roll_linear = mm.roll_equivalent = 0;
    for (int j = 0; j < n; ++j) {
        t->omega[j] = g->comps->omega[j];
        for (int c = 0; c < 6; ++c) {
            double complex e[6] = {0, 0, 0, 0, 0, 0}, col[6];
            e[c] = 1.0;
            motion_solve(&mm, t->omega[j], e, col);
            for (int r = 0; r < 6; ++r)
                H0[(size_t)j * 36 + 6 * r + c] = col[r];
        }
        for (int r = 0; r < 6; ++r)
            t->h3[6 * j + r] = H0[(size_t)j * 36 + 6 * r + 3];
    }
    for (int k = 0; k < n_nodes; ++k) {
        status = transfer_node(t, stiffness, H0, k, err);
        if (status < 0) {
            lw_error_prefix(err, "terminal transfer (H_s node %g m, T_p %g s): ", node_hs[k], node_tp[k]);
            goto fail;
        }
    }
    /* the nodes by (u, H_s): insertion sort */
    for (int k = 0; k < n_nodes; ++k) {
        int q = k;
        while (q > 0 && node_key_less(t, k, t->node_u[t->order[q - 1]], t->node_hs[t->order[q - 1]]))
            t->order[q] = t->order[q - 1], --q;
        t->order[q] = k;
    }
    lw_free(H0);
    *out = t;
    return LW_OK;
fail:
    lw_free(H0);
    lw_terminal_transfer_free(&t);
    return status;
}

int lw_terminal_transfer_eval(const lw_terminal_tf *t, const double *amp, int first,
                              int last, double hs, double tp, lw_terminal_moments *out,
                              lw_error *err)
{
    memset(out, 0, sizeof *out);
    if (first >= last)
        return LW_OK;
    lw_wf_coefficients c;
    LW_TRY(lw_wavefield_coefficients(t->coef.wf, t->omega[first], t->theta, hs, tp, 0, &c, err));
    out->flags = c.flags;
    int ka, kb;
    double wk = node_bracket(t, t->open_sea ? c.coast_reflection : creal(c.transmission), hs, &ka,
                             &kb);
    double complex xi0c[6 * 512], *buf = xi0c;
    if (t->n > 512) {
        buf = lw_malloc((size_t)t->n * 6 * sizeof *buf);
        if (!buf)
            return lw_fail(err, LW_ENOMEM, "terminal transfer: out of memory");
    }
    int status = LW_OK;
    for (int e = 0; e < 2; ++e) {
        double we = e ? wk : 1.0 - wk;
        if (!(we > 0))
            continue;
        int k = e ? kb : ka;
        double var[6], m2[6], cr[3], cr2[3], lin, eq;
        combine_parts(t, k, c.transmission, c.coast_reflection, first, last, buf);
        status = roll_solve(t, buf, amp, first, last, var, m2, cr, cr2, &lin, &eq, NULL, err);
        if (status < 0)
            break;
        double lf[TF_R_STRIDE] = {0};
        for (int j = first + 1; j < last; ++j) {
            double aj = amp[j] * amp[j];
            const double *Rp = t->R + ((size_t)k * t->npairs + (size_t)j * (j - 1) / 2) * TF_R_STRIDE;
            for (int q = first; q < j; ++q) {
                double wq = aj * amp[q] * amp[q];
                const double *rq = Rp + TF_R_STRIDE * (size_t)q;
                for (int d = 0; d < TF_R_STRIDE; ++d)
                    lf[d] += wq * rq[d];
            }
        }
        for (int d = 0; d < 6; ++d) {
            out->var1[d] += we * var[d];
            out->m2_1[d] += we * m2[d];
            out->varlf[d] += we * lf[d];
            out->m2lf[d] += we * lf[6 + d];
        }
        for (int c3 = 0; c3 < 3; ++c3) {
            out->cross1[c3] += we * cr[c3];
            out->cross2_1[c3] += we * cr2[c3];
            out->crosslf[c3] += we * lf[12 + c3];
            out->cross2lf[c3] += we * lf[15 + c3];
        }
    }
    if (buf != xi0c)
        lw_free(buf);
    return status;
}

int lw_terminal_transfer_motions(const lw_terminal_tf *t, const double *amp, int first,
                                 int last, double hs, double tp, double weight[2],
                                 double complex *x, lw_error *err)
{
    weight[0] = weight[1] = 0;
    memset(x, 0, (size_t)2 * t->n * 6 * sizeof *x);
    if (first >= last)
        return LW_OK;
    /* the same node bracket, field combination and roll linearisation as
     * lw_terminal_transfer_eval's first-order part */
    lw_wf_coefficients c;
    LW_TRY(lw_wavefield_coefficients(t->coef.wf, t->omega[first], t->theta, hs, tp, 0, &c, err));
    int ka, kb;
    double wk = node_bracket(t, t->open_sea ? c.coast_reflection : creal(c.transmission), hs, &ka,
                             &kb);
    double complex *buf = lw_malloc((size_t)t->n * 6 * sizeof *buf);
    if (!buf)
        return lw_fail(err, LW_ENOMEM, "terminal motions: out of memory");
    int status = LW_OK;
    for (int e = 0; e < 2; ++e) {
        double we = e ? wk : 1.0 - wk;
        if (!(we > 0))
            continue;
        double var[6], m2[6], cr[3], cr2[3], lin, eq;
        combine_parts(t, e ? kb : ka, c.transmission, c.coast_reflection, first, last, buf);
        status = roll_solve(t, buf, amp, first, last, var, m2, cr, cr2, &lin, &eq,
                            x + (size_t)e * t->n * 6, err);
        if (status < 0)
            break;
        weight[e] = we;
    }
    lw_free(buf);
    return status;
}
