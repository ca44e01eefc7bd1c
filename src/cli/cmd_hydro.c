/* cmd_hydro.c: `leeward hydro`: the section's hydrodynamic coefficients per frequency,
 * DIR/coefficients.csv and a short table for a person. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"
#include "commands.h"
#include "csv.h"
#include "health.h"
#include "interop_cli.h"
#include "lw_alloc.h"
#include "pipeline.h"
#include "plots.h"
#include "summary.h"

static void print_table(const lw_case *c, const lw_analysis *a, const lw_hydro_point *p, int n)
{
    printf("leeward hydro: %s\n  %s\n", c->source, lw_analysis_describe(a));
    printf("  per unit length; rotation centre (%.4g, %.4g) m; rho %.6g kg/m^3\n", c->rotation_x,
           c->rotation_z, c->water.density);
    printf("%9s %9s %11s %11s %11s %11s %11s %11s %7s %7s %9s\n", "f_hz", "nondim", "mu_11",
           "mu_22", "mu_33", "lambda_11", "lambda_22", "lambda_33", "Kr", "Kt", "energy");
    double breadth = lw_analysis_breadth(a);
    int step = n > 24 ? (n + 23) / 24 : 1;
    for (int i = 0; i < n; i += step) {
        const lw_hydro_point *q = &p[i];
        printf("%9.4f %9.4f %11.4g %11.4g %11.4g %11.4g %11.4g %11.4g %7.4f %7.4f %9.1e\n",
               q->f_hz, q->omega * q->omega * breadth / (2 * c->water.gravity),
               q->added_mass[0][0], q->added_mass[1][1], q->added_mass[2][2],
               q->radiation_damping[0][0], q->radiation_damping[1][1],
               q->radiation_damping[2][2], cabs(q->reflection), cabs(q->transmission),
               q->energy_residual);
    }
    if (step > 1)
        printf("  (every %d-th of %d frequencies shown; all are in coefficients.csv)\n", step, n);
}

/* One line per unhealthy frequency (at most 10), so a person sees a mesh too coarse
 * for the top of the sweep or a near-singular system. */
static void print_health(const lw_hydro_point *p, int n)
{
    int bad = 0;
    for (int i = 0; i < n; ++i) {
        lw_hydro_health h;
        lw_hydro_health_check(&p[i], &h);
        if (h.ok)
            continue;
        if (bad++ < 10)
            printf("  warning: f = %.4g Hz: %s (energy residual %.2e, solver residual %.2e, "
                   "symmetry %.2e)\n",
                   p[i].f_hz, h.flags, p[i].energy_residual, p[i].solver_residual,
                   h.symmetry_residual);
    }
    if (bad)
        printf("  %d of %d frequencies outside the health tolerances (energy %.0e, residual "
               "%.0e, symmetry %.0e): refine the mesh (fem: {refinement: 1}) or check the "
               "geometry\n",
               bad, n, LW_HEALTH_ENERGY_TOL, LW_HEALTH_RESIDUAL_TOL, LW_HEALTH_SYMMETRY_TOL);
}

/* The hydro analysis' parts of summary.md and its plots (fixed-body K_t, K_r). */
static void summarise_hydro(const lw_hydro_point *p, int n, const char *dir, lw_summary *s)
{
    double *kt = lw_malloc((size_t)(n > 0 ? n : 1) * sizeof *kt);
    if (kt) {
        for (int i = 0; i < n; ++i)
            kt[i] = cabs(p[i].transmission);
        lw_summary_kt_ranges(s, "fixed body (no motions)", n, &p[0].f_hz, kt, sizeof *kt);
        lw_free(kt);
    } else {
        s->out_of_memory = 1;
    }
    int bad = 0;
    for (int i = 0; i < n; ++i) {
        lw_hydro_health h;
        lw_hydro_health_check(&p[i], &h);
        if (!h.ok && bad++ < 10)
            lw_summary_add(s, LW_SUMMARY_WARNINGS,
                           "- f = %.4g Hz: %s (energy residual %.2e, solver residual %.2e)",
                           p[i].f_hz, h.flags, p[i].energy_residual, p[i].solver_residual);
    }
    if (bad > 10)
        lw_summary_add(s, LW_SUMMARY_WARNINGS, "- ... %d frequencies outside the health "
                       "tolerances in all (column health of coefficients.csv)", bad);
    lw_summary_file(s, dir, "coefficients.csv");
    if (n < 2)
        return;
    /* coefficients.csv: 1 f_hz, 34 Kr, 35 Kt (coefficients_header) */
    int no_gnuplot = 0;
    for (int as_period = 0; as_period < 2; ++as_period) {
        char script[2048];
        const char *x = as_period ? "(1/$1)" : "1";
        snprintf(script, sizeof script,
                 "set datafile separator ','\nset grid\nset key top right\n"
                 "set title 'Fixed-body transmission K_t and reflection K_r against %s'\n"
                 "set xlabel '%s'\nset ylabel 'K_t, K_r (-)'\nset yrange [0:1.35]\nset ytics 0,0.2,1\n"
                 "plot 'coefficients.csv' using %s:35 with lines lw 2 title 'K_t', "
                 "'' using %s:34 with lines lw 2 title 'K_r'\n",
                 as_period ? "period" : "frequency", as_period ? "T (s)" : "f (Hz)", x, x);
        lw_plot_one("hydro", dir, as_period ? "kt_kr_period.png" : "kt_kr_frequency.png",
                    script, s, &no_gnuplot);
    }
}

int lw_cmd_hydro(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    lw_analysis *a = NULL;
    lw_hydro_point *p = NULL;
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    LW_TRY(lw_interop_check_request(c, o, err));
    LW_TRY(lw_hydro_compute(c, c->n_frequencies, &a, &p, err));
    int st = lw_write_coefficients(o->out_dir, p, c->n_frequencies, lw_analysis_breadth(a),
                                   c->water.gravity, err);
    if (st == LW_OK && !o->quiet) {
        print_table(c, a, p, c->n_frequencies);
        print_health(p, c->n_frequencies);
        printf("wrote %s/coefficients.csv and summary.md\n", LW_SHOWN_DIR(o));
    }
    if (st == LW_OK)
        st = lw_interop_write_hydro(c, o, a, p, c->n_frequencies, err);
    if (st == LW_OK) {
        lw_summary own, *s = o->summary;
        if (!s) {
            lw_summary_init(&own, "hydro", c);
            s = &own;
        }
        summarise_hydro(p, c->n_frequencies, o->out_dir, s);
        lw_interop_list_files(c, o, s);
        if (s == &own) {
            st = lw_summary_write(s, o->out_dir, err);
            lw_summary_free(s);
        }
    }
    lw_free(p);
    lw_analysis_free(&a);
    return st;
}
