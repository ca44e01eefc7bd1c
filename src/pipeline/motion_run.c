/* motion_run.c: one motion analysis of a case (motion_run.h), the library half of `leeward
 * motion` and `leeward run`: the moored section's equations of motion (RAOs, moored K_r/K_t,
 * line tensions, natural frequencies) and, with a sea state, response spectra and significant
 * values; the tables for a person are printed by src/cli/motion_commands.c. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"
#include "csv.h"
#include "drift_run.h"
#include "lw_alloc.h"
#include "mooring.h"
#include "mooring_output.h"
#include "motion.h"
#include "motion_run.h"
#include "pipeline.h"
#include "motion_output.h"
#include "response.h"
#include "spectrum.h"

/* The solves a motion run expects when it builds its analysis: many (the RAO sweep, the
 * spectra's adaptive integration, the natural frequencies, the drift table, typically 1,000 to
 * 2,000), so fem.solver auto takes the condensed path (analysis.h, LW_ANALYSIS_SPARSE_BELOW). */
#define LW_MOTION_RUN_EXPECTED_SOLVES 100000

_Static_assert(LW_CASE_MAX_MOTION_LINES == LW_MOTION_MAX_LINES,
               "the case checks the motion analysis' line limit at its key");

void lw_motion_run_free(lw_motion_run *r)
{
    if (!r)
        return;
    lw_drift_run_free(&r->drift);
    lw_response_free(&r->response);
    lw_free(r->warm_breaks);
    lw_free(r->iterations);
    lw_free(r->equivalent);
    lw_free(r->points);
    lw_free(r->hydro);
    lw_motion_free(&r->system);
    lw_mooring_free(&r->mooring);
    if (!r->borrowed_analysis)
        lw_analysis_free(&r->analysis);
    memset(r, 0, sizeof *r);
}

void lw_analysis_pool_free(lw_analysis_pool *pool)
{
    if (!pool)
        return;
    for (int i = 0; i < pool->n; ++i)
        lw_analysis_free(&pool->entry[i].analysis);
    pool->n = 0;
}

/* the case fields lw_analysis_create reads (and the mesh size it is given) */
static int same_analysis(const lw_case *a, const lw_case *b, double max_a, double max_b)
{
    return max_a == max_b && a->method == b->method && a->water.depth == b->water.depth &&
           a->water.density == b->water.density && a->water.gravity == b->water.gravity &&
           a->section.shape == b->section.shape && a->section.breadth == b->section.breadth &&
           a->section.draft == b->section.draft &&
           strcmp(a->section.mesh_file, b->section.mesh_file) == 0 &&
           a->rotation_x == b->rotation_x && a->rotation_z == b->rotation_z &&
           a->fem.refinement == b->fem.refinement && a->fem.radiation == b->fem.radiation &&
           a->fem.radiation_distance == b->fem.radiation_distance &&
           a->fem.evanescent_modes == b->fem.evanescent_modes &&
           a->fem.threads == b->fem.threads && a->fem.solver == b->fem.solver &&
           a->fem.max_unknowns == b->fem.max_unknowns && a->eigen_modes == b->eigen_modes;
}

/* the motion run's analysis: lw_hydro_prepare's, from the pool when one matches */
static int motion_analysis(const lw_case *c, double mesh_hz, lw_analysis_pool *pool,
                           lw_motion_run *r, lw_error *err)
{
    if (!pool || c->n_frequencies <= 0)
        return lw_hydro_prepare(c, LW_MOTION_RUN_EXPECTED_SOLVES, mesh_hz, &r->analysis, err);
    double max_hz = fmax(c->frequencies_hz[c->n_frequencies - 1], mesh_hz);
    for (int i = 0; i < pool->n; ++i)
        if (same_analysis(c, &pool->entry[i].key, max_hz, pool->entry[i].max_hz)) {
            r->analysis = pool->entry[i].analysis;
            r->borrowed_analysis = 1;
            return LW_OK;
        }
    LW_TRY(lw_hydro_prepare(c, LW_MOTION_RUN_EXPECTED_SOLVES, mesh_hz, &r->analysis, err));
    if (pool->n < LW_ANALYSIS_POOL_MAX) {
        pool->entry[pool->n].analysis = r->analysis;
        pool->entry[pool->n].key = *c;
        pool->entry[pool->n].max_hz = max_hz;
        pool->n++;
        r->borrowed_analysis = 1;
    }
    return LW_OK;
}

/* The sea state's key as the case wrote it, its value and unit, for messages. */
static const char *peak_key_name(const lw_case *c)
{
    return c->sea_state.tp_s > 0 ? "sea_state.tp_s" : "sea_state.fp_hz";
}

static void peak_key(const lw_case *c, char *buf, size_t size)
{
    if (c->sea_state.tp_s > 0)
        snprintf(buf, size, "sea_state.tp_s = %g s (peak %.4g Hz)", c->sea_state.tp_s,
                 c->sea_state.fp_hz);
    else
        snprintf(buf, size, "sea_state.fp_hz = %g Hz", c->sea_state.fp_hz);
}

/* Before any hydrodynamics: the response integration evaluates the model from 0.4 f_p to
 * 6 f_p (response.h), and the model (its mesh) is built for the case's frequency sweep.
 * A spectral peak outside the sweep is a sea state the sweep does not describe -- most
 * often a period typed as a frequency or the reverse: refuse it, saying both ranges. */
static int check_sea_state_in_sweep(const lw_case *c, lw_error *err)
{
    if (c->n_frequencies < 1)
        return LW_OK;
    double lo = c->frequencies_hz[0], hi = c->frequencies_hz[c->n_frequencies - 1];
    double fp = c->sea_state.fp_hz;
    if (fp >= lo * (1 - 1e-9) && fp <= hi * (1 + 1e-9))
        return LW_OK;
    char key[128];
    peak_key(c, key, sizeof key);
    return lw_fail_key(err, LW_EINVAL, peak_key_name(c),
                   "%s: the spectral peak lies outside the frequency sweep %g to %g Hz "
                   "('frequencies'), which the model covers; the response spectra are "
                   "integrated from 0.4 f_p to 6 f_p = %.4g to %.4g Hz. Extend 'frequencies' "
                   "over the peak, or check the sea state (tp_s in s, fp_hz in Hz)",
                   key, lo, hi, 0.4 * fp, 6.0 * fp);
}

/* The case's damping on the system: user linear (diagonal matrix), the separation model's
 * skin friction and quadratic coefficients, user quadratic coefficients. */
static int setup_damping(const lw_case *c, lw_motion_run *r, lw_error *err)
{
    const double *lin = c->damping.linear;
    if (lin[0] > 0 || lin[1] > 0 || lin[2] > 0) {
        double m[3][3] = {{lin[0], 0, 0}, {0, lin[1], 0}, {0, 0, lin[2]}};
        LW_TRY(lw_motion_set_external_damping(r->system, m, err));
    }
    for (int j = 0; j < 3; ++j)
        r->quadratic[j] = c->damping.quadratic[j];
    if (c->damping.viscous == LW_VISCOUS_SEPARATION) {
        const lw_section_props *sec = lw_analysis_section(r->analysis);
        lw_viscous_params vp = {
            .density = c->water.density,
            .kinematic_viscosity = c->damping.kinematic_viscosity,
            .length = c->body.length,
            .x_c = c->rotation_x,
            .z_c = c->rotation_z,
            .waterline_left = sec->waterline_left,
            .waterline_right = sec->waterline_right,
        };
        double *seg = NULL, corners[32];
        int n_seg = 0;
        LW_TRY(lw_analysis_body_contour(r->analysis, c, &seg, &n_seg, err));
        for (int k = 0; k < c->damping.n_corners; ++k) {
            corners[2 * k] = c->damping.corner_x[k];
            corners[2 * k + 1] = c->damping.corner_z[k];
        }
        int st = lw_viscous_separation(&r->viscous, &vp, seg, n_seg,
                                       c->damping.n_corners ? corners : NULL,
                                       c->damping.n_corners, err);
        lw_free(seg);
        if (st < 0)
            return lw_error_prefix(err, "%s: damping.viscous: ", c->source), st;
        r->has_viscous = 1;
        LW_TRY(lw_motion_set_friction_damping(r->system, r->viscous.friction_sqrt, err));
        for (int j = 0; j < 3; ++j)
            r->quadratic[j] += r->viscous.b2[j];
    }
    r->has_quadratic = r->quadratic[0] > 0 || r->quadratic[1] > 0 || r->quadratic[2] > 0;
    return LW_OK;
}

static void response_options(const lw_motion_run *r, double *grid, double *breaks,
                             lw_response_options *opt)
{
    for (int i = 0; i < r->n; ++i)
        grid[i] = r->hydro[i].omega;
    int n_break = 0;
    if (r->warm_breaks) { /* the rest pass's partition, then this pass's natural frequencies */
        breaks = r->warm_breaks;
        n_break = r->n_warm_breaks;
    }
    for (int m = 0; m < 3; ++m)
        if (r->modes.mode[m].omega > 0)
            breaks[n_break++] = r->modes.mode[m].omega;
    lw_response_options_default(opt);
    opt->start_omegas = grid;
    opt->n_start = r->n;
    opt->break_omegas = breaks;
    opt->n_break = n_break;
    opt->omega_valid_max = lw_analysis_max_omega(r->analysis);
    opt->batch = lw_analysis_batch_fn(r->analysis); /* the nodes solved on both threads */
    opt->batch_ctx = lw_analysis_eval_ctx(r->analysis);
}

/* Stochastic linearisation in the case's sea state: the response statistics and the
 * equivalent damping the RAO table then uses. */
static int stochastic_response(const lw_case *c, lw_motion_run *r, lw_hydro_eval_fn eval,
                               void *ctx, lw_error *err)
{
    lw_spectrum sp;
    LW_TRY(lw_case_spectrum(c, &sp, err));
    double *grid = lw_malloc((size_t)r->n * sizeof *grid), breaks[3];
    if (!grid)
        return lw_fail(err, LW_ENOMEM, "out of memory");
    lw_response_options opt;
    response_options(r, grid, breaks, &opt);
    int st = lw_motion_linearise_stochastic(r->system, &sp, eval, ctx, &opt, r->hydro, r->n,
                                            lw_quadratic_constant, r->quadratic, 0, 0,
                                            &r->response, &r->lin, err);
    lw_free(grid);
    if (st == LW_OK)
        r->stochastic = 1;
    return st;
}

/* A damping row of statistics.csv (no peak period); the table holds LW_RESPONSE_MAX_EXTRA,
 * more than the damping and drift rows together. */
static void extra_row(lw_response_result *res, const char *name, const char *unit, double v)
{
    lw_error ignored;
    (void)lw_response_add_row(res, name, unit, v, NAN, &ignored);
}

/* statistics.csv rows of the damping model (README "Output files") */
static void statistics_rows(lw_motion_run *r)
{
    static const char *const modes[3] = {"sway", "heave", "roll"};
    static const char *const b_unit[3] = {"N s/m", "N s/m", "N m s/rad"};
    lw_response_result *res = r->response;
    char name[48];
    extra_row(res, "linearisation_iterations", "-", r->stochastic ? r->lin.iterations : 0);
    for (int j = 0; j < 3; ++j) {
        snprintf(name, sizeof name, "damping_fraction_%s", modes[j]);
        extra_row(res, name, "-", r->damping_fraction[j]);
    }
    for (int j = 0; j < 3; ++j) {
        snprintf(name, sizeof name, "radiation_fraction_%s", modes[j]);
        extra_row(res, name, "-", r->radiation_fraction[j]);
    }
    for (int j = 0; j < 3; ++j) {
        snprintf(name, sizeof name, "b_eq_%s", modes[j]);
        extra_row(res, name, b_unit[j], r->stochastic ? r->lin.equivalent[j] : 0.0);
    }
    if (r->stochastic) {
        extra_row(res, "reflected_share", "-", r->lin.reflected_share);
        extra_row(res, "transmitted_share", "-", r->lin.transmitted_share);
    }
    extra_row(res, "dissipated_share", "-", r->stochastic ? r->lin.dissipated_share : 0.0);
}

/* Each mode's damping as a fraction of critical at its undamped natural frequency. */
static int damping_fractions(const lw_case *c, lw_motion_run *r, lw_hydro_eval_fn eval,
                             void *ctx, lw_error *err)
{
    double mass[3][3], cr[3][3], km[3][3];
    lw_motion_mass_matrix(r->system, mass);
    lw_motion_restoring(r->system, cr);
    lw_motion_mooring_stiffness(r->system, km);
    for (int j = 0; j < 3; ++j) {
        r->critical[j] = r->radiation_fraction[j] = r->damping_fraction[j] = NAN;
        double wn = r->modes.mode[j].omega;
        double k = cr[j][j] + km[j][j];
        if (!(wn > 0) || !(k > 0))
            continue;
        lw_hydro_point hp;
        memset(&hp, 0, sizeof hp);
        LW_TRY(eval(ctx, wn, &hp, err));
        hp.omega = wn;
        double inertia = mass[j][j] + c->body.length * hp.added_mass[j][j];
        r->critical[j] = 2.0 * sqrt(k * inertia);
        r->radiation_fraction[j] = c->body.length * hp.radiation_damping[j][j] / r->critical[j];
        double keep[3], ext[3][3];
        lw_motion_equivalent_damping(r->system, keep);
        if (r->regular) {
            lw_motion_point mp;
            lw_lin_report rep;
            LW_TRY(lw_motion_linearise_regular(r->system, &hp, c->wave_height,
                                               lw_quadratic_constant, r->quadratic, 0, 0, &mp,
                                               &rep, err));
        }
        lw_motion_damping_at(r->system, wn, ext);
        LW_TRY(lw_motion_set_equivalent_damping(r->system, keep, err));
        r->damping_fraction[j] = ext[j][j] / r->critical[j];
    }
    return LW_OK;
}

static void add_warning(lw_motion_run *r, const char *kind, const char *unit, double value,
                        double limit, const char *fmt, ...)
{
    if (r->n_warnings >= LW_MOTION_RUN_MAX_WARNINGS)
        return;
    lw_run_warning *w = &r->warnings[r->n_warnings++];
    snprintf(w->kind, sizeof w->kind, "%s", kind);
    snprintf(w->unit, sizeof w->unit, "%s", unit);
    w->value = value;
    w->limit = limit;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->message, sizeof w->message, fmt, ap);
    va_end(ap);
    for (char *p = w->message; *p; ++p)
        if (*p == ',' || *p == '"' || *p == '\n')
            *p = *p == ',' ? ';' : ' '; /* one CSV field */
}

static int first_order(const lw_case *c, lw_motion_run *r, const lw_mooring_matrices *mm,
                       int with_response, int has_sea, const lw_spectrum *sea, lw_error *err);
static void first_order_reset(lw_motion_run *r, int n_warnings_before);

int lw_motion_run_compute(const lw_case *c, int with_response, lw_motion_run *r, lw_error *err)
{
    return lw_motion_run_compute_pooled(c, with_response, NULL, r, err);
}

int lw_motion_run_compute_pooled(const lw_case *c, int with_response, lw_analysis_pool *pool,
                                 lw_motion_run *r, lw_error *err)
{
    memset(r, 0, sizeof *r);
    if (!c->has_body)
        return lw_fail(err, LW_EINVAL,
                       "%s: the motion analysis needs 'body: {mass, centre_of_gravity, "
                       "roll_inertia, length}'",
                       c->source);
    if (with_response && c->sea_state.spectrum != LW_SEA_NONE)
        LW_TRY(check_sea_state_in_sweep(c, err));
    /* The spectrum integration evaluates the hydrodynamics over its whole band, which
     * reaches beyond the sweep (0.4 to 6 f_p, response.h): the mesh is sized for the sweep
     * and that band, so the statistics do not depend on where the sweep stops. */
    int st = LW_OK;
    double mesh_hz = 0.0;
    lw_spectrum sea;
    /* any sea state sizes the mesh: the stochastic linearisation of quadratic damping
     * integrates over the band even when no statistics are asked for */
    int sea_given = c->sea_state.spectrum != LW_SEA_NONE;
    int has_sea = with_response && sea_given;
    if (sea_given) {
        LW_TRY(lw_case_spectrum(c, &sea, err));
        double band_lo, band_hi;
        lw_response_band(&sea, NULL, &band_lo, &band_hi);
        mesh_hz = band_hi / (2.0 * M_PI);
    }
    /* the motion analysis re-evaluates the hydrodynamics many times (natural frequencies,
     * adaptive spectra): the condensed path */
    LW_TRY(motion_analysis(c, mesh_hz, pool, r, err));
    r->n = c->n_frequencies;
    double resolved = lw_analysis_max_omega(r->analysis);
    if (sea_given && resolved > 0 && 2.0 * M_PI * mesh_hz > resolved * (1 + 1e-9)) {
        /* a user's mesh (section.file) too coarse for the band: refuse before the sweep */
        st = lw_fail(err, LW_EINVAL,
                     "%s: key 'section.file': the sea state's spectrum integration needs the "
                     "hydrodynamics up to %.4g Hz (6 times the peak frequency %.4g Hz), but the "
                     "mesh resolves waves only up to %.4g Hz (8 elements per wavelength along "
                     "the free surface); give a finer mesh (free-surface elements at most %.3g "
                     "m) or a sea state with a lower peak frequency",
                     c->source, mesh_hz, sea.fp_hz, resolved / (2.0 * M_PI),
                     2.0 * M_PI * c->water.gravity / pow(2.0 * M_PI * mesh_hz, 2) / 8.0);
        goto fail;
    }

    lw_mooring_matrices mm;
    memset(&mm, 0, sizeof mm);
    if (c->n_lines > 0) {
        _Static_assert(LW_MOTION_MAX_LINES >= LW_CASE_MAX_LINES,
                       "the motion analysis must take every mooring the case file allows");
        if (c->n_lines > LW_MOTION_MAX_LINES) {
            st = lw_fail_key(err, LW_EINVAL, "mooring.lines",
                             "mooring.lines: %d mooring lines; the motion analysis "
                             "takes at most %d", c->n_lines, LW_MOTION_MAX_LINES);
            goto fail;
        }
        st = lw_mooring_from_case(c, &r->mooring, err);
        if (st < 0)
            goto fail;
        lw_mooring_stiffness(r->mooring, mm.stiffness);
        mm.n_lines = c->n_lines;
        for (int i = 0; i < c->n_lines; ++i) {
            lw_mooring_tension_sensitivity(r->mooring, i, mm.tension_sensitivity[i]);
            snprintf(mm.line_names[i], sizeof mm.line_names[i], "%s", c->lines[i].name);
        }
    }
    {
        /* vertical equilibrium at the stated draft, before the expensive sweep */
        double pull[3] = {0, 0, 0};
        if (r->mooring)
            lw_mooring_static_force(r->mooring, pull);
        double buoyancy = c->water.density * c->water.gravity *
                          lw_analysis_section(r->analysis)->displaced_area * c->body.length;
        double weight = c->body.mass * c->water.gravity;
        r->vertical_imbalance = (weight - pull[1] - buoyancy) / buoyancy;
        if (fabs(r->vertical_imbalance) > LW_IMBALANCE_REFUSE && !c->body.allow_imbalance) {
            st = lw_fail(err, LW_EPHYSICS,
                         "%s: key 'body.mass' = %g kg: weight + mooring pull down (%.6g N + "
                         "%.6g N) differ from the buoyancy at the stated draft (%.6g N, "
                         "displacement %.6g kg) by %+.2f %%, more than %.0f %%: the body cannot "
                         "float at this draft (a mass in tonnes? values are SI).  Correct the "
                         "mass or the draft, or set 'body.allow_imbalance: true' to linearise "
                         "about the stated draft anyway",
                         c->body.mass_where[0] ? c->body.mass_where : c->source, c->body.mass,
                         weight, 0.0 - pull[1] + 0.0, buoyancy, buoyancy / c->water.gravity,
                         100.0 * r->vertical_imbalance, 100.0 * LW_IMBALANCE_REFUSE);
            goto fail;
        }
        if (fabs(r->vertical_imbalance) > LW_IMBALANCE_WARN)
            add_warning(r, "vertical_imbalance", "%", 100.0 * r->vertical_imbalance,
                        100.0 * (fabs(r->vertical_imbalance) > LW_IMBALANCE_REFUSE
                                     ? LW_IMBALANCE_REFUSE
                                     : LW_IMBALANCE_WARN),
                        "weight + mooring pull differ from the buoyancy at the stated draft by "
                        "%+.2f %%%s: the body is not in vertical equilibrium as stated; motions "
                        "are linearised about the stated draft",
                        100.0 * r->vertical_imbalance,
                        fabs(r->vertical_imbalance) > LW_IMBALANCE_REFUSE
                            ? " (allowed by body.allow_imbalance)" : "");
    }
    /* the drift analysis (drift_run.c) needs the body field at these frequencies: one solve */
    lw_analysis_sweep_keeps_fields(r->analysis);
    st = lw_hydro_sweep_case(c, r->analysis, &r->hydro, err);
    if (st < 0)
        goto fail;
    int n_warnings_rest = r->n_warnings;
    /* the offset analysis below asks for most of the same frequencies again: the analysis
     * remembers every evaluation by omega (analysis.h), so those are not solved twice */
    if ((st = first_order(c, r, c->n_lines ? &mm : NULL, with_response, has_sea, &sea, err)) < 0)
        goto fail;
    /* mean and slow drift, offset equilibrium, line loads (issue 13) */
    if ((st = lw_drift_run_compute(c, r, err)) < 0)
        goto fail;
    /* issue 13 point 3: the first-order analysis again with the mooring linearised at the
     * offset equilibrium (drift_run.h); without an offset (no sea state or no lines) the rest
     * analysis above stands unchanged */
    if (lw_drift_run_offset_mooring(c, r->drift, &mm)) {
        first_order_reset(r, n_warnings_rest);
        if ((st = first_order(c, r, &mm, with_response, has_sea, &sea, err)) < 0)
            goto fail;
    }
    if ((st = lw_drift_run_finish(c, r, err)) < 0)
        goto fail;
    return LW_OK;
fail:
    lw_motion_run_free(r);
    return st;
}

/* The first-order analysis of the run with the mooring linearised as mm (NULL: no lines):
 * the system and its damping, natural frequencies, the RAO table, the sea-state response and
 * the breaking-load warnings.  Run at rest, then (issue 13 point 3) again at the offset. */
static int first_order(const lw_case *c, lw_motion_run *r, const lw_mooring_matrices *mm,
                       int with_response, int has_sea, const lw_spectrum *sea, lw_error *err)
{
    int st = LW_OK;
    lw_body body = {.mass = c->body.mass, .cog_x = c->body.cog_x, .cog_z = c->body.cog_z,
                    .roll_inertia = c->body.roll_inertia, .length = c->body.length};
    st = lw_motion_create(&r->system, &body, lw_analysis_section(r->analysis), &c->water,
                          c->rotation_x, c->rotation_z, mm, err);
    if (st < 0)
        return st;
    lw_hydro_eval_fn eval = lw_analysis_eval_fn(r->analysis);
    void *ctx = lw_analysis_eval_ctx(r->analysis);
    if (c->roll_damping_fraction > 0) {
        st = lw_motion_set_roll_damping_fraction(r->system, c->roll_damping_fraction, eval, ctx,
                                                 err);
        if (st < 0)
            return st;
    }
    st = setup_damping(c, r, err);
    if (st < 0)
        return st;
    r->points = lw_calloc((size_t)r->n, sizeof *r->points);
    if (!r->points) {
        st = lw_fail(err, LW_ENOMEM, "out of memory for %d motion points", r->n);
        return st;
    }
    st = lw_motion_natural_frequencies(r->system, eval, ctx, 0.0, 0.0, &r->modes, err);
    if (st == LW_EPHYSICS) {
        /* point at what sets the instability: the centre of gravity for roll (GM), the
         * mooring for sway and heave (main adds the file:line:column) */
        const char *key = strstr(err->message, "unstable in roll") ? "body.centre_of_gravity.z"
                          : c->n_lines > 0                          ? "mooring.lines"
                                                                    : "body";
        if (strstr(err->message, "unstable in roll"))
            lw_error_prefix(err, "body.centre_of_gravity.z = %g m: ", c->body.cog_z);
        else
            lw_error_prefix(err, "%s: ", key);
        lw_error_set_key(err, key);
    }
    if (st < 0)
        return st;
    /* with any damping beyond potential flow the sea-state statistics go through the
     * linearisation driver (a single pass without quadratic terms), which also gives the
     * shares of the incident energy */
    double ext_now[3][3];
    int damped = lw_motion_external_damping(r->system, ext_now) || r->has_viscous ||
                 r->has_quadratic;
    int want_stochastic = damped && c->sea_state.spectrum != LW_SEA_NONE;
    if (r->has_quadratic && !c->has_wave_height && !want_stochastic) {
        st = lw_fail(err, LW_EINVAL,
                     "%s: quadratic damping (damping.quadratic or damping.viscous: separation) "
                     "depends on the motion amplitude: give 'waves: {height: H}' (regular-wave "
                     "RAOs) or a 'sea_state' (stochastic linearisation)",
                     c->source);
        return st;
    }
    if (want_stochastic && (with_response || (r->has_quadratic && !c->has_wave_height))) {
        st = stochastic_response(c, r, eval, ctx, err);
        if (st < 0)
            return st;
    }
    if (r->has_quadratic && c->has_wave_height) {
        r->regular = 1;
        r->wave_height = c->wave_height;
        r->iterations = lw_calloc((size_t)r->n, sizeof *r->iterations);
        r->equivalent = lw_calloc((size_t)r->n * 3, sizeof *r->equivalent);
        if (!r->iterations || !r->equivalent) {
            st = lw_fail(err, LW_ENOMEM, "out of memory for %d linearised points", r->n);
            return st;
        }
        double keep[3];
        lw_motion_equivalent_damping(r->system, keep);
        for (int i = 0; i < r->n && st == LW_OK; ++i) {
            lw_lin_report rep;
            st = lw_motion_linearise_regular(r->system, &r->hydro[i], c->wave_height,
                                             lw_quadratic_constant, r->quadratic, 0, 0,
                                             &r->points[i], &rep, err);
            if (st == LW_OK) {
                r->iterations[i] = rep.iterations;
                memcpy(r->equivalent + 3 * i, rep.equivalent, 3 * sizeof(double));
                if (rep.iterations > r->max_iterations_used)
                    r->max_iterations_used = rep.iterations;
            }
        }
        if (st == LW_OK)
            st = lw_motion_set_equivalent_damping(r->system, keep, err);
    } else {
        for (int i = 0; i < r->n && st == LW_OK; ++i)
            st = lw_motion_solve(r->system, &r->hydro[i], &r->points[i], err);
    }
    if (st < 0)
        return st;
    st = damping_fractions(c, r, eval, ctx, err);
    if (st < 0)
        return st;
    if (r->stochastic && !r->regular)
        for (int i = 0; i < r->n; ++i)
            r->points[i].linearisation_iterations = r->lin.iterations;
    {
        /* the same body without its mooring: what a free-decay test of the model measures */
        lw_motion *free_body = NULL;
        st = lw_motion_create(&free_body, &body, lw_analysis_section(r->analysis), &c->water,
                              c->rotation_x, c->rotation_z, NULL, err);
        if (st == LW_OK)
            st = lw_motion_natural_frequencies(free_body, eval, ctx, 0.0, 0.0, &r->free_modes,
                                               err);
        lw_motion_free(&free_body);
        if (st < 0)
            return st;
    }
    if (has_sea && !r->response) {
        double *grid = lw_malloc((size_t)r->n * sizeof *grid);
        if (!grid) {
            st = lw_fail(err, LW_ENOMEM, "out of memory");
            return st;
        }
        double breaks[3];
        lw_response_options opt;
        response_options(r, grid, breaks, &opt);
        st = lw_response_compute(&r->response, r->system, sea, eval, ctx, &opt, err);
        lw_free(grid);
        if (st < 0 && st != LW_ENOMEM && st != LW_EINTR) {
            char key[128];
            peak_key(c, key, sizeof key);
            lw_error_prefix(err, "%s: the response spectra (0.4 f_p to 6 f_p = %.4g to %.4g Hz; "
                                 "the sweep covers %g to %g Hz): ",
                            key, 0.4 * c->sea_state.fp_hz, 6.0 * c->sea_state.fp_hz,
                            c->frequencies_hz[0], c->frequencies_hz[c->n_frequencies - 1]);
            lw_error_set_key(err, peak_key_name(c));
        }
        if (st < 0)
            return st;
    }
    if (r->response)
        statistics_rows(r);
    /* line tension against the stated breaking load: static, and static + the significant
     * amplitude of the dynamic tension (2 sqrt(m0), half the significant value) in the sea */
    for (int i = 0; r->mooring && i < c->n_lines; ++i) {
        double mbl = c->lines[i].breaking_load, t0 = lw_mooring_line(r->mooring, i)->tension_fairlead;
        if (!(mbl > 0))
            continue;
        if (t0 > mbl)
            add_warning(r, "static_tension_over_breaking_load", "N", t0, mbl,
                        "line '%s': static tension %.6g N exceeds its breaking load %.6g N "
                        "(utilisation %.3f)", c->lines[i].name, t0, mbl, t0 / mbl);
        else if (r->response) {
            double dyn = 0.5 * r->response->significant[LW_RESPONSE_FIRST_LINE + i];
            if (t0 + dyn > mbl)
                add_warning(r, "tension_over_breaking_load", "N", t0 + dyn, mbl,
                            "line '%s': static + significant dynamic tension %.6g N + %.6g N "
                            "exceed its breaking load %.6g N (utilisation %.3f)",
                            c->lines[i].name, t0, dyn, mbl, (t0 + dyn) / mbl);
        }
    }
    return LW_OK;
}

/* Forget the first-order results (kept: the hydrodynamics, the lines at rest, the vertical
 * balance warning), before first_order runs again. */
static void first_order_reset(lw_motion_run *r, int n_warnings_before)
{
    if (r->response && r->response->edges && !r->warm_breaks) {
        /* the integration at the offset starts from this one's partition: the integrands
         * change only near the resonances the new stiffness moves, so most subintervals
         * are already converged and their nodes solved (a cold start would bisect to new
         * nodes: ~700 more solves in the default run).  Same tolerance either way. */
        int n = r->response->n_intervals + 1;
        r->warm_breaks = lw_malloc(((size_t)n + 3) * sizeof *r->warm_breaks);
        if (r->warm_breaks) { /* out of memory: a cold start, the same answer */
            memcpy(r->warm_breaks, r->response->edges, (size_t)n * sizeof *r->warm_breaks);
            r->n_warm_breaks = n;
        }
    }
    lw_response_free(&r->response);
    lw_free(r->iterations);
    lw_free(r->equivalent);
    lw_free(r->points);
    lw_motion_free(&r->system);
    r->iterations = NULL;
    r->equivalent = NULL;
    r->points = NULL;
    r->regular = r->stochastic = r->has_viscous = r->has_quadratic = 0;
    r->max_iterations_used = 0;
    memset(&r->lin, 0, sizeof r->lin);
    r->n_warnings = n_warnings_before;
}

int lw_motion_run_solve_at(lw_motion_run *r, double omega, lw_motion_point *mp, lw_error *err)
{
    lw_hydro_point hp;
    LW_TRY(lw_analysis_eval_fn(r->analysis)(lw_analysis_eval_ctx(r->analysis), omega, &hp, err));
    hp.omega = omega;
    if (r->regular) { /* amplitude-dependent: linearised at the case's wave height there */
        double keep[3];
        lw_motion_equivalent_damping(r->system, keep);
        LW_TRY(lw_motion_linearise_regular(r->system, &hp, r->wave_height, lw_quadratic_constant,
                                           r->quadratic, 0, 0, mp, NULL, err));
        return lw_motion_set_equivalent_damping(r->system, keep, err);
    }
    return lw_motion_solve(r->system, &hp, mp, err);
}

int lw_motion_run_write(const lw_motion_run *r, const char *dir, lw_error *err)
{
    /* warnings.csv: kind,unit,value,limit,message (header only when there is none) */
    lw_csv *w = NULL;
    LW_TRY(lw_csv_open(&w, dir, "warnings.csv", "kind,unit,value,limit,message", err));
    int bad = 0;
    for (int i = 0; i < r->n_warnings; ++i) {
        const lw_run_warning *rw = &r->warnings[i];
        bad |= lw_csv_str(w, rw->kind) < 0;
        bad |= lw_csv_str(w, rw->unit) < 0;
        bad |= lw_csv_num(w, rw->value) < 0;
        bad |= lw_csv_num(w, rw->limit) < 0;
        bad |= lw_csv_str(w, rw->message) < 0;
        bad |= lw_csv_end_row(w) < 0;
    }
    if (bad) {
        lw_csv_abort(&w);
        return lw_fail(err, LW_EIO, "writing %s/warnings.csv failed", dir);
    }
    LW_TRY(lw_csv_commit(&w, err));
    LW_TRY(lw_motion_write_rao_csv(dir, r->system, (size_t)r->n, r->points, err));
    LW_TRY(lw_motion_write_natural_frequencies_csv(dir, &r->modes, err));
    if (r->response) {
        LW_TRY(lw_response_write_statistics_csv(dir, r->response, err));
        LW_TRY(lw_response_write_spectra_csv(dir, r->response, err));
    }
    LW_TRY(lw_drift_run_write(r, dir, err));
    return LW_OK;
}
