/* motion_commands.c: `leeward motion` and `leeward run`: the motion run of the case (the
 * pipeline's motion_run.c) written, printed for a person, summarised and plotted. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"
#include "commands.h"
#include "csv.h"
#include "drift_run.h"
#include "interop_cli.h"
#include "lw_alloc.h"
#include "mooring_output.h"
#include "motion_print.h"
#include "motion_run.h"
#include "plots.h"
#include "summary.h"

void lw_motion_run_print_warnings(const lw_motion_run *r, int skip_static_lines)
{
    for (int i = 0; i < r->n_warnings; ++i)
        if (!(skip_static_lines && !strncmp(r->warnings[i].kind, "static_tension", 14)))
            fprintf(stderr, "leeward: warning: %s\n", r->warnings[i].message);
}

void lw_drift_run_print(const lw_case *c, const lw_motion_run *r)
{
    const lw_drift_run *d = r->drift;
    if (!d)
        return;
    for (int k = 0; k < d->n_notes; ++k)
        printf("  warning: %s\n", d->notes[k]);
    if (!d->has_sea)
        return;
    printf("  mean wave drift in this sea (2 int S D): sway %.5g N, heave %.5g N, roll %.5g N m "
           "(whole structure, %d table frequencies)\n", d->slow.mean_force[0],
           d->slow.mean_force[1], d->slow.mean_force[2], d->n_table);
    if (d->current_force != 0 || d->wind_force != 0)
        printf("  steady current %.5g N, wind %.5g N\n", d->current_force, d->wind_force);
    if (!d->has_offset)
        return;
    printf("  offset equilibrium: sway %.5g m, heave %.5g m, roll %.4g deg (from the stated "
           "rest position; still water alone: %.4g m, %.4g m, %.4g deg); sway stiffness there "
           "%.5g N/m\n", d->offset.xi[0], d->offset.xi[1], d->offset.xi[2] * 180 / M_PI,
           d->still_xi[0], d->still_xi[1], d->still_xi[2] * 180 / M_PI,
           d->offset.stiffness[0][0]);
    if (d->qtf_sway)
        printf("  slow-drift sway (drift.qtf full: the QTF's quadratic part, no second-order "
               "potential; %.3g of critical damping, T_n %.4g s): significant %.4g m (Newman's "
               "approximation: %.4g m); the QTF diagonal is within %.2g of the largest far-field "
               "mean drift of the table (qtf.csv)\n", d->slow.damping_fraction,
               2 * M_PI / d->slow.omega_n, d->slow.significant, d->slow_newman.significant,
               d->qtf_diag_far_rel);
    else
        printf("  slow-drift sway (Newman, %.3g of critical damping, T_n %.4g s): significant "
               "%.4g m\n", d->slow.damping_fraction, 2 * M_PI / d->slow.omega_n,
               d->slow.significant);
    printf("  line loads in %.4g h (safety factor %.3g required):\n", c->design.duration_h,
           c->design.safety_factor);
    for (int l = 0; l < d->n_lines; ++l) {
        const lw_line_load *ll = &d->loads[l];
        printf("    %-12s mean %.5g N, LF sig %.4g N, WF sig %.4g N, max %.5g N", ll->name,
               ll->mean, ll->lf_sig, ll->wf_sig, ll->max_expected);
        if (isfinite(ll->utilisation))
            printf(", MBL %.5g N, utilisation %.3f: %s", ll->breaking_load, ll->utilisation,
                   ll->passes ? "passes" : "FAILS the required safety factor");
        else
            printf(" (no breaking_load given: utilisation not checked)");
        if (ll->slack)
            printf("; goes SLACK (expected minimum %.4g N)", ll->min_expected);
        if (d->anchor_uplift[l] > 0)
            printf("; anchor LIFT %.4g N at the offset", d->anchor_uplift[l]);
        printf("\n");
    }
}

void lw_motion_run_print(const lw_case *c, const lw_motion_run *r)
{
    const lw_hydrostatics *hs = lw_motion_hydrostatic_info(r->system);
    printf("leeward motion: %s\n  %s\n", c->source, lw_analysis_describe(r->analysis));
    printf("  body: mass %.6g kg (displacement %.6g kg, %+.2f %%), GM = %.4f m, length %.4g m\n",
           c->body.mass, hs->displaced_mass, 100.0 * hs->mass_mismatch, hs->metacentric_height,
           c->body.length);
    if (c->roll_damping_fraction > 0)
        printf("  external roll damping: %.4g of critical (assumed; the seed's theory has none)\n",
               c->roll_damping_fraction);
    const double *lin = c->damping.linear, *q = c->damping.quadratic;
    if (lin[0] > 0 || lin[1] > 0 || lin[2] > 0)
        printf("  user linear damping: sway %.4g N s/m, heave %.4g N s/m, roll %.4g N m s/rad\n",
               lin[0], lin[1], lin[2]);
    if (q[0] > 0 || q[1] > 0 || q[2] > 0)
        printf("  user quadratic damping: sway %.4g N s^2/m^2, heave %.4g N s^2/m^2, roll %.4g "
               "N m s^2/rad^2\n", q[0], q[1], q[2]);
    if (r->has_viscous) {
        const lw_viscous_model *v = &r->viscous;
        printf("  viscous model 'separation': %d sharp corners (%s), B = %.4g m, d = %.4g m; "
               "quadratic sway %.4g (C_D %.3g), heave %.4g (C_D %.3g), roll %.4g (Ikeda 1993 "
               "eddy making); skin friction x sqrt(omega): %.3g, %.3g, %.3g\n",
               v->n_corners, v->corners_given ? "damping.corners" : "detected on the contour",
               v->breadth, v->draft, v->b2[0], v->cd_sway, v->b2[1], v->cd_heave, v->b2[2],
               v->friction_sqrt[0], v->friction_sqrt[1], v->friction_sqrt[2]);
        if (v->flags & LW_VISCOUS_NOT_RECTANGULAR)
            printf("  warning: the corners do not span the waterline breadth: Ikeda's barge "
                   "formula is applied to a section that is not a rectangular barge\n");
        if (v->flags & LW_VISCOUS_CD_EXTRAPOLATED)
            printf("  warning: the section's aspect ratio is outside the drag table "
                   "(l/D 0.1 to 6): C_D clamped to the table's end\n");
    }
    if (c->has_wave_height && !r->regular)
        printf("  note: waves.height = %.4g m changes nothing here: without quadratic damping the "
               "RAOs do not depend on the wave height\n", c->wave_height);
    if (r->regular)
        printf("  regular waves H = %.4g m: RAOs with the equivalent linear damping "
               "8/(3 pi) B2 |v| iterated per frequency (at most %d iterations)\n",
               c->wave_height, r->max_iterations_used);
    if (r->stochastic)
        printf("  stochastic linearisation sqrt(8/pi) B2 sigma_v: %d iterations (sigma_v change "
               "%.2g, quadrature grids agree to %.2g); B_eq sway %.4g, heave %.4g, roll %.4g; incident energy: reflected "
               "%.4f, transmitted %.4f, dissipated %.4f\n",
               r->lin.iterations, r->lin.change, r->lin.grid_change, r->lin.equivalent[0], r->lin.equivalent[1],
               r->lin.equivalent[2], r->lin.reflected_share, r->lin.transmitted_share,
               r->lin.dissipated_share);
    printf("  damping at the natural frequencies, fraction of critical (radiation / added):");
    for (int j = 0; j < 3; ++j)
        printf("  %s %.3g / %.3g", j == 0 ? "sway" : j == 1 ? "heave" : "roll",
               r->radiation_fraction[j], r->damping_fraction[j]);
    printf("\n");
    if (!(c->roll_damping_fraction > 0) && !r->has_viscous && !r->has_quadratic &&
        !(lin[0] > 0 || lin[1] > 0 || lin[2] > 0))
        printf("  no external damping (potential-flow radiation damping only, as in the seed)\n");
    printf("  free-floating natural frequencies (no mooring): heave %.4f Hz, roll %.4f Hz\n",
           r->free_modes.mode[1].f_hz, r->free_modes.mode[2].f_hz);
    printf("  coupled natural frequencies (undamped):");
    for (int m = 0; m < 3; ++m) {
        const lw_natural_mode *nm = &r->modes.mode[m];
        if (nm->f_hz > 0)
            printf("  %s %.4f Hz (T %.3f s)", nm->name, nm->f_hz, nm->period_s);
        else
            printf("  %s: no restoring", nm->name);
    }
    printf("\n");
    double peak_roll = 0, peak_f = 0;
    for (int i = 0; i < r->n; ++i)
        if (r->points[i].rao[2] > peak_roll) {
            peak_roll = r->points[i].rao[2];
            peak_f = r->points[i].f_hz;
        }
    printf("%9s %9s %10s %10s %10s %7s %7s %10s\n", "f_hz", "nondim", "sway m/m", "heave m/m",
           "roll rad/m", "Kr", "Kt", "energy");
    int step = r->n > 20 ? (r->n + 19) / 20 : 1;
    for (int i = 0; i < r->n; i += step) {
        const lw_motion_point *p = &r->points[i];
        printf("%9.4f %9.4f %10.4g %10.4g %10.4g %7.4f %7.4f %10.2e\n", p->f_hz, p->nondim_freq,
               p->rao[0], p->rao[1], p->rao[2], p->kr, p->kt, p->energy_residual);
    }
    printf("  largest roll RAO on the grid: %.4g rad/m at %.4g Hz\n", peak_roll, peak_f);
    if (r->response) {
        const lw_response_result *res = r->response;
        printf("  irregular sea: H_s %.4g m, f_p %.4g Hz (%s); m0 converged to %.0e relative with "
               "%ld evaluations\n",
               c->sea_state.hs, c->sea_state.fp_hz,
               c->sea_state.spectrum == LW_SEA_JONSWAP            ? "JONSWAP"
               : c->sea_state.spectrum == LW_SEA_PIERSON_MOSKOWITZ ? "Pierson-Moskowitz"
                                                                   : "Bretschneider",
               res->rel_tol, res->n_evaluations);
        printf("  %-24s %6s %12s %14s\n", "quantity", "unit", "significant", "peak period s");
        for (int q = 0; q < res->n_responses; ++q)
            printf("  %-24s %6s %12.4g %14.4g\n", res->name[q], res->unit[q], res->significant[q],
                   res->peak_period_s[q]);
        printf("  H_s transmitted / H_s incident = %.4f\n", res->hs_ratio);
    }
    lw_drift_run_print(c, r);
}

/* The summary a command fills: run's shared one, or its own (*own, written by
 * summary_finish). */
static lw_summary *summary_start(const lw_case *c, const lw_cli_options *o, const char *command,
                                 lw_summary *own)
{
    if (o->summary)
        return o->summary;
    lw_summary_init(own, command, c);
    return own;
}

static int summary_finish(const lw_cli_options *o, lw_summary *s, int st, lw_error *err)
{
    if (s == o->summary)
        return st;
    if (st == LW_OK)
        st = lw_summary_write(s, o->out_dir, err);
    lw_summary_free(s);
    return st;
}

int lw_cmd_motion(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    LW_TRY(lw_interop_check_request(c, o, err));
    lw_motion_run r;
    LW_TRY(lw_motion_run_compute(c, 1, &r, err));
    int st = lw_motion_run_write(&r, o->out_dir, err);
    if (st == LW_OK)
        st = lw_interop_write_motion(c, o, &r, 0, err);
    if (st == LW_OK)
        lw_motion_run_print_warnings(&r, 0); /* not hidden by -q */
    if (st == LW_OK && !o->quiet) {
        lw_motion_run_print(c, &r);
        printf("wrote %s/rao.csv, natural_frequencies.csv%s%s and the plots\n", LW_SHOWN_DIR(o),
               r.response ? ", statistics.csv, response_spectra.csv" : "",
               r.drift && r.drift->has_offset && r.drift->n_lines ? ", line_loads.csv" : "");
    }
    if (st == LW_OK) {
        lw_summary own, *s = summary_start(c, o, "motion", &own);
        lw_motion_run_summarise(&r, s);
        lw_motion_run_list_files(&r, o->out_dir, s);
        lw_interop_list_files(c, o, s);
        lw_motion_run_plots(&r, "motion", o->out_dir, s);
        st = summary_finish(o, s, st, err);
    }
    lw_motion_run_free(&r);
    return st;
}

static int run_all(const lw_case *c, const lw_cli_options *o, lw_error *err);

int lw_cmd_run(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    /* one summary.md for the whole run: each analysis below fills its parts */
    lw_summary summary;
    lw_summary_init(&summary, "run", c);
    lw_cli_options ro = *o;
    ro.summary = &summary;
    int st = lw_interop_check_request(c, o, err);
    if (st == LW_OK)
        st = run_all(c, &ro, err);
    if (st == LW_OK)
        st = lw_summary_write(&summary, o->out_dir, err);
    lw_summary_free(&summary);
    return st;
}

static int run_all(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    int ran = 0;
    /* Solve the lines first but write them last, after the hydrodynamics and motions
     * have succeeded: a failing run leaves no outputs of its own (each file is atomic,
     * but a half set from a failed run would look like a finished one). */
    if (c->n_lines > 0) {
        lw_mooring *m = NULL;
        LW_TRY(lw_mooring_from_case(c, &m, err));
        lw_mooring_free(&m);
    }
    int has_section = c->section.shape == LW_SHAPE_RECTANGLE || c->section.shape == LW_SHAPE_MESH;
    /* the offset state of the lines, kept from the motion run for mooring_lines.csv */
    lw_mooring *offset_lines = NULL;
    double min_expected[LW_MOTION_MAX_LINES];
    int have_min = 0;
    if (has_section && c->n_frequencies > 0) {
        if (c->has_body) {
            lw_motion_run r;
            LW_TRY(lw_motion_run_compute(c, 1, &r, err));
            int st = lw_write_coefficients(o->out_dir, r.hydro, r.n, lw_analysis_breadth(r.analysis),
                                           c->water.gravity, err);
            if (st == LW_OK)
                st = lw_motion_run_write(&r, o->out_dir, err);
            if (st == LW_OK)
                st = lw_interop_write_motion(c, o, &r, 1, err);
            if (st == LW_OK) /* not hidden by -q; the mooring step below prints static
                                tensions over the breaking load itself */
                lw_motion_run_print_warnings(&r, c->n_lines > 0);
            if (st == LW_OK && !o->quiet) {
                lw_motion_run_print(c, &r);
                printf("wrote %s/coefficients.csv, rao.csv, natural_frequencies.csv%s%s and the "
                       "plots\n",
                       LW_SHOWN_DIR(o), r.response ? ", statistics.csv, response_spectra.csv" : "",
                       r.drift && r.drift->has_offset && r.drift->n_lines ? ", line_loads.csv"
                                                                           : "");
            }
            if (st == LW_OK && r.drift && r.drift->has_offset) {
                offset_lines = r.drift->offset.mooring; /* ownership moves here */
                r.drift->offset.mooring = NULL;
                for (int l = 0; l < r.drift->n_lines; ++l)
                    min_expected[l] = r.drift->loads[l].min_expected;
                have_min = r.drift->n_lines > 0;
            }
            if (st == LW_OK) {
                lw_summary_file(o->summary, o->out_dir, "coefficients.csv");
                lw_motion_run_summarise(&r, o->summary);
                lw_motion_run_list_files(&r, o->out_dir, o->summary);
                lw_interop_list_files(c, o, o->summary);
                lw_motion_run_plots(&r, "run", o->out_dir, o->summary);
            }
            lw_motion_run_free(&r);
            LW_TRY(st);
        } else {
            LW_TRY(lw_cmd_hydro(c, o, err));
        }
        ran++;
    }
    if (c->n_lines > 0) {
        lw_mooring_offset_state os = {offset_lines, have_min ? min_expected : NULL};
        int st = lw_cmd_mooring_offset(c, o, offset_lines ? &os : NULL, err);
        lw_mooring_free(&offset_lines);
        LW_TRY(st);
        ran++;
    }
    if (c->has_breakwater && (c->n_probes > 0 || c->has_map)) {
        LW_TRY(lw_cmd_wavefield(c, o, err));
        ran++;
    }
    if (c->has_terminal) {
        LW_TRY(lw_cmd_terminal(c, o, err));
        ran++;
    }
    if (c->has_terminal && c->has_climate) {
        LW_TRY(lw_cmd_downtime(c, o, err));
        ran++;
    }
    if (!ran)
        return lw_fail(err, LW_EINVAL,
                       "%s: nothing to run: the case has no mooring lines, no section with "
                       "frequencies, no breakwater with probes or a map, and no terminal",
                       c->source);
    return LW_OK;
}
