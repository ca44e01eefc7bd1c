/* drift_run.c: the mooring-design analysis of a motion run (see drift_run.h).
 * Choices, stated:
 *  - the per-frequency mean drift in rao.csv: sway from the far field (momentum flux, exact for
 *    the fluid force and independent of the body-surface resolution), heave and roll from the
 *    near field; the near-field sway is written beside it (they agree to ~1e-3, test_drift);
 *  - irregular seas: the drift coefficients on a table of 121 frequencies over the response
 *    band (0.4 to 6 f_p) plus 41 in +-8 % around each natural frequency inside it; the mean
 *    drift 2 \int S D.  The near field at each frequency is kept as its quadratic form in the
 *    motions (drift.h), so motions re-solved with another linearised mooring need no new
 *    hydrodynamic solve;
 *  - the offset and the motions are solved together (issue 13 point 3): the drift of the
 *    motions with the mooring linearised at the rest position gives a first offset, the lines
 *    are linearised again there, the motions and the drift re-solved on the table, and so on
 *    until the offset moves by less than 1e-6 m (1e-7 rad) + 1e-5 of itself (a warning if
 *    not in 30 passes); the run then redoes its first-order analysis (rao.csv, statistics,
 *    natural frequencies) with the mooring linearised at that offset (motion_run.c); the
 *    hydrostatics and the hydrodynamic coefficients stay those of the rest position (a
 *    translation changes neither; the heave and heel of the offset are small, warned above
 *    20 % of the draft or 10 deg); the table's motions use the damping of the run's rest
 *    pass (the stochastic equivalent damping is recomputed only by that final analysis);
 *  - the steady loads: mean drift + current drag 0.5 rho C_d T U|U| (T the mean draft A/B_wp)
 *    + the given wind force, per metre times the structure length;
 *  - the offset equilibrium (offset.h) from the stated rest position; the still-water
 *    equilibrium (no environment) too, so the offset caused by the environment is reported
 *    apart from any imbalance of the stated particulars;
 *  - the slow-drift sway about the offset: the mooring's tangent sway stiffness there, mass
 *    M + L mu_11 at the sway natural frequency, damping drift.low_frequency_damping of
 *    critical (a user value: potential flow gives almost none at these frequencies);
 *  - drift.qtf: full: the slow-drift force spectrum from the QTF's quadratic part (qtf.h) of
 *    the table's frequencies, the motions those linearised at the offset (the table's last
 *    motion solve); Newman's figure is kept beside it; the second-order potential's part is
 *    not computed and a note says so on every such run;
 *  - line loads: mean = the catenary tension at the offset; WF = the first-order motions with
 *    the mooring linearised at the offset (the table's hydrodynamics, eq. 39 solved again);
 *    LF = dT/dsway at the offset times the slow-drift sway. */
#include "drift_run.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drift.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "qtf.h"
#include "csv.h"

#define TABLE_UNIFORM 121
#define TABLE_RESONANCE 41

void lw_drift_run_free(lw_drift_run **d)
{
    if (!d || !*d)
        return;
    lw_offset_result_free(&(*d)->offset);
    lw_qtf_body_free(&(*d)->qtf_moored);
    lw_qtf_body_free(&(*d)->qtf_fixed);
    lw_free((*d)->qtf_sway);
    lw_free((*d)->rao_forms);
    lw_free((*d)->rao_fixed_sway);
    lw_free(*d);
    *d = NULL;
}

static void note(lw_drift_run *d, const char *fmt, ...)
{
    if (d->n_notes >= LW_DRIFT_MAX_NOTES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(d->notes[d->n_notes++], sizeof d->notes[0], fmt, ap);
    va_end(ap);
}

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* hydrodynamics (and the body field when f) at omega, through the analysis' memo (after
 * prefetch: no solve here) */
static int eval_at(lw_motion_run *r, lw_hydro_plan *plan, lw_body_field *f, double omega,
                   lw_hydro_point *hp, lw_error *err)
{
    if (plan && f)
        return lw_analysis_eval_field(r->analysis, omega, hp, f, err);
    return lw_analysis_eval_fn(r->analysis)(lw_analysis_eval_ctx(r->analysis), omega, hp, err);
}

/* the n frequencies solved together on both threads (with the field when f) before a loop
 * of eval_at takes them one by one (perf: the loops below were ~450 sequential solves) */
static int prefetch(lw_motion_run *r, const lw_body_field *f, const double *omega, int n,
                    lw_error *err)
{
    return lw_analysis_eval_batch(r->analysis, omega, n, NULL, f != NULL, NULL, NULL, err);
}

/* drift per unit length per a^2 of the moored body at one frequency: sway far field,
 * heave and roll near field from the frequency's quadratic form (NAN without it) and the
 * near-field sway */
static void drift_at(const lw_case *c, double k0, const lw_motion_point *mp,
                     const lw_drift_form *form, double out[3], double *near_sway)
{
    out[0] = lw_drift_far_field(&c->water, k0, mp->reflection, mp->transmission);
    out[1] = out[2] = *near_sway = NAN;
    if (!form)
        return;
    double t[3];
    lw_drift_form_eval(form, mp->xi, t);
    out[1] = t[1];
    out[2] = t[2];
    *near_sway = t[0];
}

static int mooring_matrices_of(const lw_case *c, const lw_mooring *m, lw_mooring_matrices *mm)
{
    memset(mm, 0, sizeof *mm);
    lw_mooring_stiffness(m, mm->stiffness);
    mm->n_lines = c->n_lines;
    for (int i = 0; i < c->n_lines; ++i) {
        lw_mooring_tension_sensitivity(m, i, mm->tension_sensitivity[i]);
        snprintf(mm->line_names[i], sizeof mm->line_names[i], "%s", c->lines[i].name);
    }
    return LW_OK;
}

/* The run's system (mass, hydrostatics, damping) with the mooring linearised about the solved
 * lines m; a roll damping fraction is set again for the roll stiffness there. */
static int system_with(const lw_case *c, lw_motion_run *r, const lw_mooring *m, lw_motion **out,
                       lw_mooring_matrices *mm, lw_error *err)
{
    mooring_matrices_of(c, m, mm);
    LW_TRY(lw_motion_clone(out, r->system, err));
    int st = lw_motion_set_mooring(*out, mm, err);
    double zeta = lw_motion_roll_damping_fraction(r->system);
    if (st == LW_OK && zeta > 0)
        st = lw_motion_set_roll_damping_fraction(*out, zeta, lw_analysis_eval_fn(r->analysis),
                                                 lw_analysis_eval_ctx(r->analysis), err);
    if (st < 0)
        lw_motion_free(out);
    return st;
}

/* the table's drift coefficients (whole structure) of the system sys */
static int table_drift(const lw_case *c, const lw_motion *sys, int n, const lw_hydro_point *hps,
                       const lw_drift_form *forms, double *D, lw_error *err)
{
    for (int i = 0; i < n; ++i) {
        lw_motion_point mp;
        double ns;
        LW_TRY(lw_motion_solve(sys, &hps[i], &mp, err));
        drift_at(c, hps[i].k0, &mp, forms ? &forms[i] : NULL, D + 3 * i, &ns);
        for (int j = 0; j < 3; ++j)
            D[3 * i + j] = isfinite(D[3 * i + j]) ? c->body.length * D[3 * i + j] : 0.0;
    }
    return LW_OK;
}

/* the fixed point of the offset stops when no component moves by more than this */
static int offset_settled(const double a[3], const double b[3], double change[3])
{
    static const double abs_tol[3] = {1e-6, 1e-6, 1e-7}; /* m, m, rad */
    int ok = 1;
    for (int j = 0; j < 3; ++j) {
        change[j] = fabs(a[j] - b[j]);
        if (change[j] > abs_tol[j] + 1e-5 * fabs(b[j]))
            ok = 0;
    }
    return ok;
}

#define OFFSET_MAX_PASSES 30

/* drift.qtf: full: table frequency i's first-order state of the moored body (motions xi) and
 * of the fixed body, from its body field (the memo's copy: no solve) */
static int qtf_state_at(lw_motion_run *r, lw_hydro_plan *plan, lw_body_field *field,
                        lw_drift_run *d, int i, double omega, const double complex xi[3],
                        lw_error *err)
{
    lw_hydro_point hp;
    static const double complex zero[3] = {0, 0, 0};
    LW_TRY(eval_at(r, plan, field, omega, &hp, err));
    LW_TRY(lw_qtf_body_set(d->qtf_moored, i, omega, field, xi, err));
    return lw_qtf_body_set(d->qtf_fixed, i, omega, field, zero, err);
}

/* the moored sway QTF on the table, whole structure (L per metre), and how far its diagonal
 * (near field) is from the far-field mean drift the Newman table D uses */
static int qtf_table(lw_drift_run *d, int n, double L, const double *D, lw_error *err)
{
    d->qtf_sway = lw_malloc((size_t)n * (size_t)n * sizeof *d->qtf_sway);
    if (!d->qtf_sway)
        return lw_fail(err, LW_ENOMEM, "drift.qtf = full: out of memory for the %d x %d QTF",
                       n, n);
    double worst = 0, scale = 0;
    for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
            lw_qtf_terms t;
            LW_TRY(lw_qtf_pair(d->qtf_moored, i, j, &t, err));
            d->qtf_sway[(size_t)i * n + j] = L * t.total[0];
            d->qtf_sway[(size_t)j * n + i] = L * conj(t.total[0]);
        }
        worst = fmax(worst, fabs(creal(d->qtf_sway[(size_t)i * n + i]) - D[3 * i]));
        scale = fmax(scale, fabs(D[3 * i]));
    }
    d->qtf_diag_far_rel = scale > 0 ? worst / scale : 0.0;
    return LW_OK;
}

int lw_drift_run_compute(const lw_case *c, lw_motion_run *r, lw_error *err)
{
    lw_drift_run *d = lw_calloc(1, sizeof *d);
    if (!d)
        return lw_fail_key(err, LW_ENOMEM, "drift", "drift: out of memory");
    r->drift = d;
    const lw_section_props *sec = lw_analysis_section(r->analysis);
    lw_hydro_plan *plan = lw_analysis_plan(r->analysis);
    lw_body_field *field = NULL;
    int st = LW_OK;
    if (plan) {
        st = lw_body_field_create(plan, &field, err);
        if (st < 0 && st != LW_ENOMEM) { /* a section the near field does not handle */
            note(d, "near-field drift not available for this section (%s): heave and roll "
                    "drift forces are not computed (nan) and left out of the offset",
                 err->message);
            lw_error_clear(err);
            st = LW_OK;
            field = NULL;
        }
        if (st < 0)
            return st;
    } else {
        note(d, "eigenfunction method: no body-surface field, so the heave and roll drift "
                "forces are not computed (nan) and left out of the offset");
    }
    d->near_field = field != NULL;
    d->qtf_full = c->drift.qtf == LW_QTF_FULL;
    if (d->qtf_full && !field) {
        lw_body_field_free(&field);
        return lw_fail(err, LW_EINVAL, "drift.qtf = full: the difference-frequency QTF needs "
                       "the body-surface field of the FEM (method: fem, a section meeting the "
                       "free surface at two points); use drift.qtf: newman here");
    }
    /* 1. per RAO frequency: the fixed-body far field and the near-field quadratic form (the
     * columns are filled by lw_drift_run_finish from the final motions) */
    d->n_rao = r->n;
    d->rao_fixed_sway = lw_malloc((size_t)(r->n > 0 ? r->n : 1) * sizeof *d->rao_fixed_sway);
    if (field)
        d->rao_forms = lw_malloc((size_t)(r->n > 0 ? r->n : 1) * sizeof *d->rao_forms);
    if (!d->rao_fixed_sway || (field && !d->rao_forms)) {
        lw_body_field_free(&field);
        return lw_fail_key(err, LW_ENOMEM, "drift", "drift: out of memory");
    }
    /* the RAO frequencies' fields in one batch on both threads (the sweep kept them: no
     * solve), then taken one by one below */
    {
        double *rao_omega = lw_malloc((size_t)(r->n > 0 ? r->n : 1) * sizeof *rao_omega);
        if (!rao_omega)
            st = lw_fail_key(err, LW_ENOMEM, "drift", "drift: out of memory");
        for (int i = 0; st == LW_OK && i < r->n; ++i)
            rao_omega[i] = r->hydro[i].omega;
        if (st == LW_OK)
            st = prefetch(r, field, rao_omega, r->n, err);
        lw_free(rao_omega);
    }
    for (int i = 0; i < r->n && st == LW_OK; ++i) {
        lw_hydro_point hp;
        if ((st = eval_at(r, plan, field, r->hydro[i].omega, &hp, err)) < 0)
            break;
        if (field)
            st = lw_drift_near_field_form(&c->water, hp.omega, c->rotation_x, c->rotation_z,
                                          sec->displaced_area, field, &d->rao_forms[i], err);
        d->rao_fixed_sway[i] = lw_drift_far_field(&c->water, hp.k0, hp.reflection,
                                                  hp.transmission);
    }
    if (st == LW_OK && d->qtf_full && !r->response)
        note(d, "drift.qtf = full has no effect without a sea state (no slow drift computed)");
    if (st < 0 || !r->response) {
        lw_body_field_free(&field);
        return st;
    }

    /* 2. the irregular-sea table */
    lw_spectrum sp;
    if ((st = lw_case_spectrum(c, &sp, err)) < 0) {
        lw_body_field_free(&field);
        return st;
    }
    const double L = c->body.length;
    const double w0 = r->response->omega_min, w1 = r->response->omega_max;
    int cap = TABLE_UNIFORM + 3 * TABLE_RESONANCE;
    double *omega = lw_malloc((size_t)cap * sizeof *omega);
    double *D = lw_malloc(3 * (size_t)cap * sizeof *D);
    lw_hydro_point *hps = lw_malloc((size_t)cap * sizeof *hps);
    lw_drift_form *forms = field ? lw_malloc((size_t)cap * sizeof *forms) : NULL;
    lw_motion *osys = NULL;
    if (!omega || !D || !hps || (field && !forms)) {
        st = lw_fail_key(err, LW_ENOMEM, "drift", "drift: out of memory for the sea-state table");
        goto done;
    }
    int n = 0;
    for (int i = 0; i < TABLE_UNIFORM; ++i)
        omega[n++] = w0 + (w1 - w0) * i / (TABLE_UNIFORM - 1);
    for (int m = 0; m < 3; ++m) {
        double wn = r->modes.mode[m].omega;
        if (!(wn > w0 && wn < w1))
            continue;
        for (int i = 0; i < TABLE_RESONANCE; ++i) {
            double w = wn * (0.92 + 0.16 * i / (TABLE_RESONANCE - 1));
            if (w > w0 && w < w1)
                omega[n++] = w;
        }
    }
    qsort(omega, (size_t)n, sizeof *omega, cmp_double);
    int u = 0;
    for (int i = 0; i < n; ++i)
        if (u == 0 || omega[i] > omega[u - 1] * (1 + 1e-12))
            omega[u++] = omega[i];
    n = u;
    d->n_table = n;
    if (d->qtf_full &&
        ((st = lw_qtf_body_create(&d->qtf_moored, n, &c->water, c->rotation_x, c->rotation_z,
                                  sec->displaced_area, field, err)) < 0 ||
         (st = lw_qtf_body_create(&d->qtf_fixed, n, &c->water, c->rotation_x, c->rotation_z,
                                  sec->displaced_area, field, err)) < 0)) {
        lw_error_prefix(err, "drift.qtf = full: ");
        goto done;
    }
    if ((st = prefetch(r, field, omega, n, err)) < 0)
        goto done;
    for (int i = 0; i < n; ++i) {
        if ((st = eval_at(r, plan, field, omega[i], &hps[i], err)) < 0)
            goto done;
        if (field && (st = lw_drift_near_field_form(&c->water, omega[i], c->rotation_x,
                                                    c->rotation_z, sec->displaced_area, field,
                                                    &forms[i], err)) < 0)
            goto done;
    }
    d->has_sea = 1;
    double draft = sec->displaced_area / sec->waterplane_breadth;
    {
        double U = c->environment.current_speed;
        d->current_force = 0.5 * c->water.density * c->environment.drag_coefficient * draft * U *
                           fabs(U) * L;
        d->wind_force = c->environment.wind_force * L;
    }
    /* 3. the mean drift of the motions, the steady loads and the offset equilibrium: a fixed
     * point, since the motions (and so the drift) depend on the mooring linearised at the
     * offset: the first pass with the rest linearisation, each further pass with the lines
     * linearised at the previous offset, until the offset settles */
    lw_offset_loads ld;
    memset(&ld, 0, sizeof ld);
    if (c->n_lines > 0) {
        lw_motion_restoring(r->system, ld.restoring);
        double rho_g = c->water.density * c->water.gravity, A = sec->displaced_area;
        double W = c->body.mass * c->water.gravity, Bf = rho_g * A * L;
        ld.hydrostatic0[1] = Bf - W;
        ld.hydrostatic0[2] = Bf * (sec->centre_of_buoyancy_x - c->rotation_x) -
                             W * (c->body.cog_x - c->rotation_x);
        lw_offset_result still;
        if ((st = lw_offset_solve(c->lines, c->n_lines, c->rotation_x, c->rotation_z, &ld, 0,
                                  &still, err)) < 0) {
            lw_error_prefix(err, "still-water equilibrium: ");
            goto done;
        }
        memcpy(d->still_xi, still.xi, sizeof d->still_xi);
        lw_offset_result_free(&still);
    }
    lw_mooring_matrices mm;
    memset(&mm, 0, sizeof mm);
    for (int pass = 0; pass < OFFSET_MAX_PASSES; ++pass) {
        if ((st = table_drift(c, osys ? osys : r->system, n, hps, forms, D, err)) < 0)
            goto done;
        lw_slow_drift tmp;
        if ((st = lw_slow_drift_compute(&sp, n, omega, D, 1.0, 1.0, 0.5, &tmp, err)) < 0)
            goto done;
        memcpy(d->slow.mean_force, tmp.mean_force, sizeof tmp.mean_force);
        d->external[0] = d->slow.mean_force[0] + d->current_force + d->wind_force;
        d->external[1] = d->slow.mean_force[1];
        d->external[2] = d->slow.mean_force[2];
        if (c->n_lines == 0)
            break;
        memcpy(ld.external, d->external, sizeof ld.external);
        lw_offset_result next;
        if ((st = lw_offset_solve(c->lines, c->n_lines, c->rotation_x, c->rotation_z, &ld, 0,
                                  &next, err)) < 0) {
            lw_error_prefix(err, "offset equilibrium under %.6g N of steady sway load: ",
                            d->external[0]);
            goto done;
        }
        int settled = pass > 0 && offset_settled(d->offset.xi, next.xi, d->offset_change);
        if (pass == 0)
            memcpy(d->offset_change, next.xi, sizeof d->offset_change);
        lw_offset_result_free(&d->offset);
        d->offset = next;
        d->has_offset = 1;
        d->offset_passes = pass + 1;
        /* the system linearised at this offset: the next pass's motions, or the final ones */
        lw_motion_free(&osys);
        if ((st = system_with(c, r, d->offset.mooring, &osys, &mm, err)) < 0)
            goto done;
        if (settled || c->drift.linearise_about == LW_LINEARISE_REST) {
            /* rest: the motions stay linearised at rest, one pass (the offset of the rest
             * motions' drift) */
            d->offset_settled = 1;
            break;
        }
    }
    if (c->n_lines == 0) {
        note(d, "no mooring lines: no offset equilibrium (a free body drifts away under a mean "
                "force of %.4g N)", d->external[0]);
        if (d->qtf_full)
            note(d, "drift.qtf = full has no effect without mooring lines (no slow drift "
                    "computed)");
        goto done;
    }
    if (!d->offset_settled)
        note(d, "the offset equilibrium did not settle in %d passes of drift and relinearised "
                "mooring (last change sway %.3g m, heave %.3g m, roll %.3g rad): the offset and "
                "the motions linearised there are those of the last pass", d->offset_passes,
             d->offset_change[0], d->offset_change[1], d->offset_change[2]);
    if (fabs(d->offset.xi[1]) > 0.2 * draft || fabs(d->offset.xi[2]) > 10.0 * M_PI / 180)
        note(d, "the offset (heave %.4g m, roll %.3g deg) is beyond the linear hydrostatics "
                "used for the equilibrium (20 %% of the draft, 10 deg)",
             d->offset.xi[1], d->offset.xi[2] * 180 / M_PI);
    /* 4. the mooring linearised at the offset: WF tensions, LF sway */
    {
        double m0_wf[LW_MOTION_MAX_LINES] = {0}, m2_wf[LW_MOTION_MAX_LINES] = {0};
        double prev0[LW_MOTION_MAX_LINES] = {0}, prev2[LW_MOTION_MAX_LINES] = {0};
        for (int i = 0; i < n && st == LW_OK; ++i) {
            lw_motion_point mp;
            if ((st = lw_motion_solve(osys, &hps[i], &mp, err)) < 0)
                break;
            if (d->qtf_full && (st = qtf_state_at(r, plan, field, d, i, omega[i], mp.xi, err)) < 0)
                break;
            double s = lw_spectrum_density_omega(&sp, omega[i]);
            for (int l = 0; l < c->n_lines; ++l) {
                double t2 = creal(mp.tension[l] * conj(mp.tension[l])) * s;
                double v0 = t2, v2 = omega[i] * omega[i] * t2;
                if (i > 0) {
                    double h = omega[i] - omega[i - 1];
                    m0_wf[l] += 0.5 * h * (prev0[l] + v0);
                    m2_wf[l] += 0.5 * h * (prev2[l] + v2);
                }
                prev0[l] = v0;
                prev2[l] = v2;
            }
        }
        if (st < 0)
            goto done;
        /* LF: sway stiffness at the offset, M + L mu_11 at the sway natural frequency */
        double K = d->offset.stiffness[0][0], M = c->body.mass, wn = sqrt(K / M);
        for (int it = 0; it < 4 && K > 0; ++it) {
            lw_hydro_point hp;
            if ((st = lw_analysis_eval_fn(r->analysis)(lw_analysis_eval_ctx(r->analysis), wn, &hp,
                                                      err)) < 0)
                goto done;
            M = c->body.mass + L * hp.added_mass[0][0];
            wn = sqrt(K / M);
        }
        if ((st = lw_slow_drift_compute(&sp, n, omega, D, K, M, c->drift.low_frequency_damping,
                                        &d->slow, err)) < 0)
            goto done;
        if (d->qtf_full) {
            d->slow_newman = d->slow;
            if ((st = qtf_table(d, n, L, D, err)) < 0)
                goto done;
            lw_qtf_grid grid = {n, omega, d->qtf_sway};
            if ((st = lw_slow_drift_compute_with(&sp, n, omega, D, lw_qtf_force_spectrum_fn,
                                                 &grid, K, M, c->drift.low_frequency_damping,
                                                 &d->slow, err)) < 0)
                goto done;
            note(d, "drift.qtf = full: the slow-drift force spectrum uses the difference-"
                    "frequency QTF's quadratic part only (first-order products on the body, "
                    "near field); the second-order potential's force (free-surface forcing, "
                    "bound set-down wave) is NOT included, so the QTF off its diagonal is "
                    "incomplete, increasingly with the difference frequency");
        }
        if (d->slow.in_band && !d->qtf_full)
            note(d, "the sway natural frequency (%.4g Hz) lies inside the wave band (above "
                    "0.4 f_p = %.4g Hz): Newman's approximation of the slow-drift force is rough "
                    "there and the LF and WF sway overlap (drift.qtf: full uses the QTF's "
                    "quadratic part instead; the second-order potential's part is not "
                    "implemented)", d->slow.omega_n / (2 * M_PI), 0.4 * sp.fp_hz);
        else if (d->slow.in_band)
            note(d, "the sway natural frequency (%.4g Hz) lies inside the wave band (above "
                    "0.4 f_p = %.4g Hz): the LF and WF sway overlap, and the slow-drift force "
                    "there lacks the second-order potential's part of the QTF (not implemented)",
                 d->slow.omega_n / (2 * M_PI), 0.4 * sp.fp_hz);
        double duration = 3600.0 * c->design.duration_h;
        d->n_lines = c->n_lines;
        for (int l = 0; l < c->n_lines; ++l) {
            const lw_line_state *ls = lw_mooring_line(d->offset.mooring, l);
            lw_line_load_input in;
            memset(&in, 0, sizeof in);
            snprintf(in.name, sizeof in.name, "%s", c->lines[l].name);
            in.mean = ls->tension_fairlead;
            double dTdx = mm.tension_sensitivity[l][0];
            in.m0_lf = dTdx * dTdx * d->slow.m0;
            in.m2_lf = dTdx * dTdx * d->slow.m2;
            in.m0_wf = m0_wf[l];
            in.m2_wf = m2_wf[l];
            in.breaking_load = c->lines[l].breaking_load;
            if ((st = lw_line_load_compute(&in, duration, c->design.safety_factor, &d->loads[l],
                                           err)) < 0)
                goto done;
            d->anchor_uplift[l] = lw_line_anchor_uplift(&c->lines[l], ls);
        }
    }
done:
    lw_motion_free(&osys);
    lw_free(omega);
    lw_free(D);
    lw_free(hps);
    lw_free(forms);
    lw_body_field_free(&field);
    return st;
}

int lw_drift_run_offset_mooring(const lw_case *c, lw_drift_run *d, lw_mooring_matrices *mm)
{
    if (!d || !d->has_offset || !d->offset.mooring || c->n_lines == 0 ||
        c->drift.linearise_about == LW_LINEARISE_REST)
        return 0;
    mooring_matrices_of(c, d->offset.mooring, mm);
    d->linearised_at_offset = 1;
    memcpy(d->linearised_xi, d->offset.xi, sizeof d->linearised_xi);
    return 1;
}

int lw_drift_run_finish(const lw_case *c, lw_motion_run *r, lw_error *err)
{
    lw_drift_run *d = r->drift;
    if (!d)
        return LW_OK;
    /* the drift columns of rao.csv from the final motions */
    for (int i = 0; i < r->n && i < d->n_rao; ++i) {
        lw_motion_point *mp = &r->points[i];
        double D[3], ns;
        drift_at(c, r->hydro[i].k0, mp, d->rao_forms ? &d->rao_forms[i] : NULL, D, &ns);
        for (int j = 0; j < 3; ++j)
            mp->drift_per_m[j] = D[j];
        mp->drift_sway_near_per_m = ns;
        mp->drift_sway_fixed_per_m = d->rao_fixed_sway[i];
        if (d->linearised_at_offset)
            memcpy(mp->linearised_at, d->linearised_xi, sizeof mp->linearised_at);
    }
    if (!d->has_sea || !r->response || !d->has_offset)
        return LW_OK; /* without lines no offset rows (the screen says the mean force) */
    /* the statistics rows */
    lw_response_result *res = r->response;
    const double deg = 180.0 / M_PI;
    double kmoor[3][3];
    lw_motion_mooring_stiffness(r->system, kmoor);
    int st = LW_OK;
    {
        struct { const char *name, *unit; double v, p; } rows[] = {
            {"mean_drift_sway", "N", d->slow.mean_force[0], NAN},
            {"mean_drift_heave", "N", d->near_field ? d->slow.mean_force[1] : NAN, NAN},
            {"mean_drift_roll", "N m", d->near_field ? d->slow.mean_force[2] : NAN, NAN},
            {"current_force", "N", d->current_force, NAN},
            {"wind_force", "N", d->wind_force, NAN},
            {"offset_sway", "m", d->offset.xi[0], NAN},
            {"offset_heave", "m", d->offset.xi[1], NAN},
            {"offset_roll_deg", "deg", d->offset.xi[2] * deg, NAN},
            {"drift_offset_sway", "m", d->offset.xi[0] - d->still_xi[0], NAN},
            {"drift_offset_heave", "m", d->offset.xi[1] - d->still_xi[1], NAN},
            {"drift_offset_roll_deg", "deg", (d->offset.xi[2] - d->still_xi[2]) * deg, NAN},
            {"offset_stiffness_sway", "N/m", d->offset.stiffness[0][0], NAN},
            {"lf_sway", "m", d->slow.significant, 2 * M_PI / d->slow.omega_n},
            {"linearised_at_offset", "-", d->linearised_at_offset, NAN},
            {"linearised_sway", "m", d->linearised_at_offset ? d->linearised_xi[0] : 0.0, NAN},
            {"linearised_heave", "m", d->linearised_at_offset ? d->linearised_xi[1] : 0.0, NAN},
            {"linearised_roll_deg", "deg",
             d->linearised_at_offset ? d->linearised_xi[2] * deg : 0.0, NAN},
            {"linearised_stiffness_sway", "N/m", kmoor[0][0], NAN},
            {"linearised_stiffness_heave", "N/m", kmoor[1][1], NAN},
            {"linearised_stiffness_roll", "N m/rad", kmoor[2][2], NAN},
            {"offset_passes", "-", d->offset_passes, NAN},
        };
        for (size_t k = 0; k < sizeof rows / sizeof rows[0] && st == LW_OK; ++k)
            st = lw_response_add_row(res, rows[k].name, rows[k].unit, rows[k].v, rows[k].p, err);
    }
    /* drift.qtf: full: lf_sway above is from the QTF; Newman's beside it for comparison */
    if (st == LW_OK && d->qtf_sway)
        st = lw_response_add_row(res, "lf_sway_newman", "m", d->slow_newman.significant,
                                 2 * M_PI / d->slow_newman.omega_n, err);
    return st;
}

/* qtf.csv: the upper triangle omega_j >= omega_i of the table (the rest is the conjugate),
 * per metre of structure per m^2 of wave amplitude */
static int write_qtf(const lw_drift_run *d, const char *dir, lw_error *err)
{
    lw_csv *csv;
    LW_TRY(lw_csv_open(&csv, dir, "qtf.csv",
                       "omega_i,omega_j,mu,qtf_sway_re,qtf_sway_im,"
                       "qtf_sway_waterline_re,qtf_sway_waterline_im,"
                       "qtf_sway_velocity_re,qtf_sway_velocity_im,"
                       "qtf_sway_motion_re,qtf_sway_motion_im,"
                       "qtf_sway_rotation_re,qtf_sway_rotation_im,"
                       "qtf_sway_hydrostatic_re,qtf_sway_hydrostatic_im,"
                       "qtf_sway_fixed_re,qtf_sway_fixed_im,"
                       "qtf_heave_re,qtf_heave_im,qtf_roll_re,qtf_roll_im", err));
    const int n = lw_qtf_body_count(d->qtf_moored);
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            lw_qtf_terms t, tf;
            int st = lw_qtf_pair(d->qtf_moored, i, j, &t, err);
            if (st == LW_OK)
                st = lw_qtf_pair(d->qtf_fixed, i, j, &tf, err);
            if (st < 0) {
                lw_csv_abort(&csv);
                return st;
            }
            double wi = lw_qtf_body_omega(d->qtf_moored, i);
            double wj = lw_qtf_body_omega(d->qtf_moored, j);
            const double complex v[] = {t.total[0], t.waterline[0], t.velocity[0], t.motion[0],
                                        t.rotation[0], t.hydrostatic[0], tf.total[0],
                                        t.total[1], t.total[2]};
            lw_csv_num(csv, wi);
            lw_csv_num(csv, wj);
            lw_csv_num(csv, wj - wi);
            for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k) {
                lw_csv_num(csv, creal(v[k]));
                lw_csv_num(csv, cimag(v[k]));
            }
            lw_csv_end_row(csv);
        }
    return lw_csv_commit(&csv, err);
}

int lw_drift_run_write(const lw_motion_run *r, const char *dir, lw_error *err)
{
    const lw_drift_run *d = r->drift;
    if (!d)
        return LW_OK;
    if (d->qtf_sway)
        LW_TRY(write_qtf(d, dir, err));
    if (!d->has_offset || d->n_lines == 0)
        return LW_OK;
    return lw_line_loads_write_csv(dir, d->loads, d->n_lines, err);
}
