/* cmd_wavefield.c: `leeward wavefield`: the complex wave field between the coast and a
 * detached breakwater (diffraction, transmission, coast reflection, long waves) at the
 * case's probes and on its map grid.  A floating breakwater takes its transmission
 * T(omega) from this case's own section, body and mooring (hydro + motion modules). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"
#include "commands.h"
#include "csv.h"
#include "floating_breakwater.h"
#include "motion_run.h"
#include "plot.h"
#include "plots.h"
#include "summary.h"
#include "wavefield.h"
#include "wavefield_output.h"

/* The maps' PNGs from the scripts the library wrote (plot.h: no shell, run in DIR). */
static void draw_maps(const char *dir, lw_wavefield_output_report *report, lw_summary *s)
{
    int n = report->n_kd_scripts + 2 * report->hs_scripts;
    if (n == 0)
        return;
    if (!lw_plot_available()) {
        report->png_skipped = 1;
        fprintf(stderr, "leeward wavefield: gnuplot is not installed: no PNG maps (the CSV "
                        "maps and their map_*.gp scripts are written; apt-get install "
                        "gnuplot-nox draws them)\n");
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- gnuplot is not installed: no PNG maps were drawn (the CSV maps and "
                       "their map_*.gp scripts are written)");
        return;
    }
    for (int i = 0; i < n; ++i) {
        char base[64], gp[80], png[80];
        if (i < report->n_kd_scripts)
            snprintf(base, sizeof base, "map_kd_%d", i);
        else
            snprintf(base, sizeof base, "%s",
                     i == report->n_kd_scripts ? "map_hs_short" : "map_hs_long");
        snprintf(gp, sizeof gp, "%s.gp", base);
        snprintf(png, sizeof png, "%s.png", base);
        lw_error e = {0};
        if (lw_plot_script_file(dir, gp, png, &e) == LW_OK) {
            report->n_png++;
            lw_summary_file(s, dir, png);
        } else {
            lw_plot_warn("wavefield", &e);
            lw_summary_add(s, LW_SUMMARY_WARNINGS, "- plot: %s", e.message);
        }
    }
}

int lw_cmd_wavefield(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    if (!c->has_breakwater)
        return lw_fail(err, LW_EINVAL,
                       "%s: the wave-field analysis needs 'breakwater', 'coast', waves "
                       "('regular' and/or a pierson_moskowitz or jonswap 'sea_state') and "
                       "'probes' or a 'map'",
                       c->source);
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    lw_wavefield_params p;
    lw_case_wavefield_params(c, &p);
    lw_floating_breakwater floating;
    memset(&floating, 0, sizeof floating);
    if (c->breakwater.type == LW_BREAKWATER_FLOATING)
        LW_TRY(lw_floating_breakwater_attach(c, &floating, &p, err));
    p.progress = lw_progress_tty;
    p.progress_user = (void *)"leeward wavefield: sea-state components x points";
    lw_wavefield_output_report report;
    memset(&report, 0, sizeof report);
    int st = lw_wavefield_write_all(&p, o->out_dir, &report, err);
    lw_summary own, *s = o->summary;
    if (!s) {
        lw_summary_init(&own, "wavefield", c);
        s = &own;
    }
    if (st == LW_OK) {
        /* only what this run wrote (an older run's files may be beside them) */
        if (report.probe_rows)
            lw_summary_file(s, o->out_dir, "probes.csv");
        if (report.map_points && p.regular.n_periods > 0 && p.regular.n_directions > 0)
            lw_summary_file(s, o->out_dir, "map_kd.csv");
        if (report.map_points && p.has_sea_state)
            lw_summary_file(s, o->out_dir, "map_hs.csv");
        for (int i = 0; i < report.n_kd_scripts; ++i) {
            char name[64];
            snprintf(name, sizeof name, "map_kd_%d.gp", i);
            lw_summary_file(s, o->out_dir, name);
        }
        if (report.hs_scripts) {
            lw_summary_file(s, o->out_dir, "map_hs_short.gp");
            lw_summary_file(s, o->out_dir, "map_hs_long.gp");
        }
        draw_maps(o->out_dir, &report, s);
    }
    if (st == LW_OK && !o->quiet) {
        printf("leeward wavefield: %s\n", c->source);
        printf("  breakwater L_b %.6g m at %.6g m from the coast, %s; coast %s\n",
               c->breakwater.length, c->breakwater.distance_from_coast,
               c->breakwater.type == LW_BREAKWATER_FLOATING ? "floating (this case's section)"
               : c->breakwater.type == LW_BREAKWATER_IMPERMEABLE ? "impermeable"
                                                                : "rubble mound",
               c->coast.type == LW_COAST_ROCKY ? "rocky" : c->coast.type == LW_COAST_GIVEN ? "given K_r"
               : c->coast.type == LW_COAST_SMOOTH ? "smooth slope" : "beach");
        if (report.probe_rows)
            printf("  %d probe rows in %s/probes.csv\n", report.probe_rows, LW_SHOWN_DIR(o));
        if (report.probe_hs_rows)
            printf("  sea state H_s at %d probes in %s/probes_hs.csv\n", report.probe_hs_rows,
                   LW_SHOWN_DIR(o));
        if (report.map_points)
            printf("  map of %d points in %s/map_kd.csv%s\n", report.map_points, LW_SHOWN_DIR(o),
                   p.has_sea_state ? " and map_hs.csv" : "");
        if (report.png_skipped)
            printf("  PNG maps not drawn: gnuplot is not installed (apt-get install "
                   "gnuplot-nox); the CSV maps were written\n");
        else if (report.n_png)
            printf("  %d PNG maps written\n", report.n_png);
        if (report.flags)
            printf("  note: some empirical formulas were used outside their validity range "
                   "(flags 0x%x; see README.md, 'Wave field')\n",
                   report.flags);
    }
    if (st == LW_OK) {
        /* the floating section's own periods and K_t (run lists them once, from motion) */
        if (c->breakwater.type == LW_BREAKWATER_FLOATING && !o->summary)
            lw_motion_run_summarise(&floating.run, s);
        if (report.probe_rows)
            lw_summary_add(s, LW_SUMMARY_SIGNIFICANT, "- %d probe rows (probes.csv)",
                           report.probe_rows);
        if (report.map_points)
            lw_summary_add(s, LW_SUMMARY_SIGNIFICANT, "- map of %d points%s",
                           report.map_points, p.has_sea_state ? " (K and H_s)" : " (K)");
        if (report.flags)
            lw_summary_add(s, LW_SUMMARY_WARNINGS,
                           "- some empirical formulas were used outside their validity range "
                           "(flags 0x%x; README.md, 'Wave field')",
                           report.flags);
    }
    if (s == &own) {
        if (st == LW_OK)
            st = lw_summary_write(s, o->out_dir, err);
        lw_summary_free(s);
    }
    if (st == LW_OK && (report.flags & LW_WF_ENERGY_GAIN) &&
        c->breakwater.type == LW_BREAKWATER_FLOATING)
        fprintf(stderr,
                "leeward wavefield: warning: the floating section's moored K_r = %.4g and "
                "K_t = %.4g at T = %.4g s give K_r^2 + K_t^2 = %.4g > 1 + 1e-3 (flag 0x%x): the "
                "hydrodynamics are not converged there; refine the mesh (fem.refinement)\n",
                report.worst_kr, report.worst_kt, report.worst_period_s,
                1.0 - report.worst_dissipation, (unsigned)LW_WF_ENERGY_GAIN);
    else if (st == LW_OK && (report.flags & LW_WF_ENERGY_GAIN))
        /* a warning, not a note: -q does not hide it */
        fprintf(stderr,
                "leeward wavefield: warning: the breakwater creates energy: face reflection "
                "K_r = %.4g (breakwater.reflection) with transmission K_t = %.4g at T = %.4g s: "
                "K_r^2 + K_t^2 = %.4g > 1 (flag 0x%x); the field seaward is too high.  Set "
                "breakwater.reflection <= sqrt(1 - K_t^2) = %.4g for the wave field to conserve "
                "energy (README.md, 'Wave field')\n",
                report.worst_kr, report.worst_kt, report.worst_period_s,
                1.0 - report.worst_dissipation, (unsigned)LW_WF_ENERGY_GAIN,
                sqrt(fmax(0.0, 1.0 - report.worst_kt * report.worst_kt)));
    lw_floating_breakwater_free(&floating);
    return st;
}
