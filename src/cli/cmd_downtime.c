/* cmd_downtime.c: `leeward downtime` (issue 17): berth downtime of the terminal's moored
 * ship over the site's wave climate, per breakwater layout of the terminal study, against
 * motion criteria (PIANC 1995 / the user's) and the line and fender working limits; the
 * layout that meets downtime.target_pct; DIR/downtime.csv, downtime_by_sea_state.csv,
 * downtime_layouts.csv, downtime_target.csv and the plots. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "climate.h"
#include "commands.h"
#include "csv.h"
#include "downtime.h"
#include "plot.h"
#include "plots.h"
#include "progress.h"
#include "summary.h"

static void summarise(const lw_case *c, const lw_climate *cl, const lw_downtime_result *r,
                      const char *dir, lw_summary *s)
{
    const lw_downtime_params *d = &c->downtime;
    lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                   "- downtime over %d climate rows (%s) for %d layouts: expected maxima in %g h "
                   "against %s, line tensions against %s%s",
                   cl->n_rows, cl->source, r->n_layouts, d->duration_h, d->motions.source,
                   r->criteria.source[LW_DT_CRIT_TAIL],
                   r->criteria.used[LW_DT_CRIT_FENDER] ? ", fender reactions against the rating" : "");
    for (int l = 0; l < r->n_layouts; ++l) {
        char id[96];
        lw_dt_layout_id(&r->layouts[l], id, sizeof id);
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT, "  - %s: downtime %.4g %%", id,
                       r->layouts[l].downtime_pct);
    }
    if (d->has_target)
        for (int l = 0; l < r->n_layouts; ++l) {
            if (!lw_dt_first_of_shore(r, l))
                continue;
            char shore[32];
            lw_terminal_shore_name(&r->layouts[l].shore, shore, sizeof shore);
            int b = lw_dt_target_layout(r, d->target_pct, &r->layouts[l].shore);
            if (b >= 0)
                lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                               "- target %.4g %%, shore %s: shortest breakwater L_b %g m with "
                               "R_c %g m (downtime %.4g %%)",
                               d->target_pct, shore, r->layouts[b].length, r->layouts[b].crest,
                               r->layouts[b].downtime_pct);
            else
                lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                               "- target %.4g %%, shore %s: no studied layout meets it",
                               d->target_pct, shore);
        }
    if (r->scheme == LW_DT_SCHEME_TRANSFER) {
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: transfer functions once per layout and direction on %d "
                       "frequency bins of %.4g Hz from %.4g Hz; every row by quadratures with its "
                       "own spectrum, K_t, K_r and roll-damping linearisation; the low-frequency "
                       "pair responses and the strips' across-ship wavenumbers at %d H_s node%s "
                       "(%g .. %g m%s, each at the mean T_p of its rows), interpolated between the "
                       "two nodes bracketing a row's K_t (README.md, 'Downtime', gives the measured "
                       "errors against direct terminal runs)",
                       r->grid_n, r->grid_df, r->grid_f_lo, r->n_hs_nodes,
                       r->n_hs_nodes > 1 ? "s" : "", r->nodes_hs[0], r->nodes_hs[r->n_hs_nodes - 1],
                       r->hs_nodes_exact ? ", the table's own" : r->n_hs_nodes == 1 ? ", H_ref" : "");
    } else {
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: the terminal ran at %d H_s node%s (%g .. %g m%s) x %d T_p node%s "
                       "(%g .. %g s%s) per layout and direction; the rows' variances are interpolated "
                       "between them per H^2 (first order) and H^4 (low frequency) (README.md, "
                       "'Downtime', gives the measured interpolation errors)",
                       r->n_hs_nodes, r->n_hs_nodes > 1 ? "s" : "", r->nodes_hs[0],
                       r->nodes_hs[r->n_hs_nodes - 1],
                       r->hs_nodes_exact ? ", the table's own" : r->n_hs_nodes == 1 ? ", H_ref" : "",
                       r->n_nodes, r->n_nodes > 1 ? "s" : "", r->nodes_tp[0], r->nodes_tp[r->n_nodes - 1],
                       r->nodes_exact ? ", the table's own" : "");
    }
    if (r->scheme == LW_DT_SCHEME_NODES && !r->nodes_exact && r->n_nodes > 1 &&
        r->nodes_tp[1] - r->nodes_tp[0] > 2.0 + 1e-9)
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: the %d T_p nodes are %.3g s apart (the table has more distinct "
                       "peak periods): across a 4 s gap the interpolation overstated roll and pitch "
                       "by up to 15-27 %% in the measured case (README.md, 'Downtime'); raise "
                       "downtime.tp_nodes for nodes <= 2 s apart",
                       r->n_nodes, r->nodes_tp[1] - r->nodes_tp[0]);
    if (r->scheme == LW_DT_SCHEME_NODES)
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: spread climate (node scheme, no transfer functions): line and "
                       "fender load spreads are bounded by the sum of the surge, sway and yaw "
                       "parts (their covariances are not computed): conservative; no mean drift "
                       "offset");
    else
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: line and fender loads are response statistics of their own "
                       "transfer functions (dT/dq . X, first order and low frequency, covariances "
                       "of surge, sway, yaw included), linearised about the pretension; no mean "
                       "drift offset (the terminal computes none)");
    if (!r->criteria.used[LW_DT_CRIT_WIRE])
        lw_summary_add(s, LW_SUMMARY_WARNINGS, "- downtime: steel wire limit %s",
                       r->criteria.source[LW_DT_CRIT_WIRE]);
    if (!r->criteria.used[LW_DT_CRIT_FENDER])
        lw_summary_add(s, LW_SUMMARY_WARNINGS, "- downtime: fender limit %s",
                       r->criteria.source[LW_DT_CRIT_FENDER]);
    int flagged = 0;
    for (int l = 0; l < r->n_layouts; ++l)
        flagged += r->layouts[l].flags != 0;
    if (flagged)
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- downtime: %d of %d layouts used empirical wave-field formulas outside "
                       "their validity range (column flags of downtime.csv)",
                       flagged, r->n_layouts);
    static const char *const files[4] = {"downtime.csv", "downtime_by_sea_state.csv",
                                         "downtime_layouts.csv", "downtime_target.csv"};
    for (int k = 0; k < 4; ++k)
        lw_summary_file(s, dir, files[k]);
}

int lw_cmd_downtime(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    if (!c->has_terminal)
        return lw_fail(err, LW_EINVAL,
                       "%s: the downtime analysis needs a 'terminal' section (the ship, mooring "
                       "and the study's layouts; 'terminal: {}' takes the seed's)",
                       c->source);
    if (!c->has_climate || !c->climate_file[0])
        return lw_fail(err, LW_EINVAL,
                       "%s: the downtime analysis needs 'climate: {file: TABLE.csv}' (columns "
                       "hs_m,tp_s,direction_deg,probability or occurrence_hours)",
                       c->source);
    lw_climate climate;
    LW_TRY(lw_climate_read(&climate, c->climate_file, err));
    lw_downtime_params dp = c->downtime;
    dp.progress = lw_progress_tty;
    dp.progress_user = (void *)"downtime: layouts x directions";
    lw_downtime_result *r = NULL;
    int st = lw_output_dir_prepare(o->out_dir, err);
    if (st >= 0)
        st = lw_downtime_run(&c->terminal, &dp, &climate, &r, err);
    if (st >= 0)
        st = lw_downtime_write(o->out_dir, &c->terminal, &dp, &climate, r, err);
    if (st == LW_OK && !o->quiet) {
        printf("leeward downtime: %s\n", c->source);
        if (r->scheme == LW_DT_SCHEME_TRANSFER)
            printf("  climate %s: %d rows, %d directions; %d layouts; transfer functions %d "
                   "(layout x direction, %d bins, %d H_s nodes): %.2f s wall (%.2f s CPU); rows "
                   "%.3f s CPU\n",
                   climate.source, climate.n_rows, r->n_directions, r->n_layouts,
                   r->terminal_runs, r->grid_n, r->n_hs_nodes, r->time_terminal, r->cpu_transfer,
                   r->cpu_rows);
        else
            printf("  climate %s: %d rows, %d directions; %d layouts; terminal runs %d (%d T_p x "
                   "%d H_s nodes): %.2f s; rows %.3f s\n",
                   climate.source, climate.n_rows, r->n_directions, r->n_layouts,
                   r->terminal_runs, r->n_nodes, r->n_hs_nodes, r->time_terminal, r->time_rows);
        printf("  criteria: %s; line tension limit %.4g N (%s)\n", dp.motions.source,
               r->criteria.limit[LW_DT_CRIT_TAIL], r->criteria.source[LW_DT_CRIT_TAIL]);
        printf("  %8s %6s %6s %10s\n", "L_b m", "R_c m", "shore", "downtime %");
        for (int l = 0; l < r->n_layouts; ++l) {
            char shore[32];
            lw_terminal_shore_name(&r->layouts[l].shore, shore, sizeof shore);
            printf("  %8.0f %6.2f %6s %10.4g\n", r->layouts[l].length, r->layouts[l].crest, shore,
                   r->layouts[l].downtime_pct);
        }
        if (dp.has_target)
            for (int l = 0; l < r->n_layouts; ++l) {
                if (!lw_dt_first_of_shore(r, l))
                    continue;
                char shore[32];
                lw_terminal_shore_name(&r->layouts[l].shore, shore, sizeof shore);
                int b = lw_dt_target_layout(r, dp.target_pct, &r->layouts[l].shore);
                if (b >= 0)
                    printf("  target %.4g %%, shore %s: L_b %g m, R_c %g m (downtime %.4g %%)\n",
                           dp.target_pct, shore, r->layouts[b].length, r->layouts[b].crest,
                           r->layouts[b].downtime_pct);
                else
                    printf("  target %.4g %%, shore %s: no studied layout meets it\n",
                           dp.target_pct, shore);
            }
    }
    if (st == LW_OK) {
        lw_summary own, *s = o->summary;
        if (!s) {
            lw_summary_init(&own, "downtime", c);
            s = &own;
        }
        summarise(c, &climate, r, o->out_dir, s);
        int drawn = 0, no_gnuplot = 0;
        for (int k = 0; k < LW_DT_N_PLOTS; ++k) {
            char name[128], script[16384], png[160];
            lw_error perr = {0};
            int made = lw_downtime_plot_script(k, &c->terminal, &dp, name, sizeof name, script,
                                               sizeof script, &perr);
            if (made < 0) {
                lw_plot_warn("downtime", &perr);
                lw_summary_add(s, LW_SUMMARY_WARNINGS, "- plot: %s", perr.message);
                continue;
            }
            if (made > 0)
                continue;
            snprintf(png, sizeof png, "%s.png", name);
            drawn += lw_plot_one("downtime", o->out_dir, png, script, s, &no_gnuplot);
        }
        if (!o->quiet)
            printf("wrote %s/downtime.csv, downtime_by_sea_state.csv, downtime_layouts.csv%s, "
                   "summary.md%s\n",
                   LW_SHOWN_DIR(o), dp.has_target ? ", downtime_target.csv" : "",
                   drawn ? " and the plots" : "");
        if (s == &own) {
            st = lw_summary_write(s, o->out_dir, err);
            lw_summary_free(s);
        }
    }
    lw_downtime_result_free(&r);
    lw_climate_free(&climate);
    return st;
}
