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
#include "plots.h"
#include "summary.h"

static const char coefficients_header[] =
    "f_hz,omega,k0,mu_11,mu_12,mu_13,mu_21,mu_22,mu_23,mu_31,mu_32,mu_33,"
    "lambda_11,lambda_12,lambda_13,lambda_21,lambda_22,lambda_23,lambda_31,lambda_32,lambda_33,"
    "F1_re,F1_im,F2_re,F2_im,F3_re,F3_im,R_re,R_im,T_re,T_im,energy_residual,"
    "nondim_freq,Kr,Kt,F1_abs,F2_abs,F3_abs,solver_residual,symmetry_residual,health";

int lw_write_coefficients(const char *dir, const lw_hydro_point *points, int n, double breadth,
                          double gravity, lw_error *err)
{
    lw_csv *csv = NULL;
    LW_TRY(lw_csv_open(&csv, dir, "coefficients.csv", coefficients_header, err));
    for (int i = 0; i < n; ++i) {
        const lw_hydro_point *p = &points[i];
        lw_csv_num(csv, p->f_hz);
        lw_csv_num(csv, p->omega);
        lw_csv_num(csv, p->k0);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                lw_csv_num(csv, p->added_mass[k][j]);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                lw_csv_num(csv, p->radiation_damping[k][j]);
        for (int j = 0; j < 3; ++j) {
            lw_csv_num(csv, creal(p->exciting_force[j]));
            lw_csv_num(csv, cimag(p->exciting_force[j]));
        }
        lw_csv_num(csv, creal(p->reflection));
        lw_csv_num(csv, cimag(p->reflection));
        lw_csv_num(csv, creal(p->transmission));
        lw_csv_num(csv, cimag(p->transmission));
        lw_csv_num(csv, p->energy_residual);
        lw_csv_num(csv, p->omega * p->omega * breadth / (2.0 * gravity));
        lw_csv_num(csv, cabs(p->reflection));
        lw_csv_num(csv, cabs(p->transmission));
        for (int j = 0; j < 3; ++j)
            lw_csv_num(csv, cabs(p->exciting_force[j]));
        lw_csv_num(csv, p->solver_residual);
        lw_hydro_health h;
        lw_hydro_health_check(p, &h);
        lw_csv_num(csv, h.symmetry_residual);
        lw_csv_str(csv, h.flags[0] ? h.flags : "ok");
        lw_csv_end_row(csv);
    }
    return lw_csv_commit(&csv, err);
}

/* The frequencies of the case in rad/s (caller frees). */
static int case_omegas(const lw_case *c, double **omega, lw_error *err)
{
    if (c->n_frequencies <= 0)
        return lw_fail(err, LW_EINVAL,
                       "%s: this analysis needs 'frequencies' (hz: [...] or from_hz/to_hz/count)",
                       c->source);
    *omega = lw_malloc((size_t)c->n_frequencies * sizeof **omega);
    if (!*omega)
        return lw_fail(err, LW_ENOMEM, "out of memory for %d frequencies", c->n_frequencies);
    for (int i = 0; i < c->n_frequencies; ++i)
        (*omega)[i] = 2.0 * M_PI * c->frequencies_hz[i];
    return LW_OK;
}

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

int lw_hydro_prepare(const lw_case *c, long expected_solves, double mesh_max_hz,
                     lw_analysis **analysis, lw_error *err)
{
    *analysis = NULL;
    if (c->n_frequencies <= 0)
        return lw_fail(err, LW_EINVAL,
                       "%s: this analysis needs 'frequencies' (hz: [...] or from_hz/to_hz/count)",
                       c->source);
    double max_hz = fmax(c->frequencies_hz[c->n_frequencies - 1], mesh_max_hz);
    return lw_analysis_create(analysis, c, max_hz, expected_solves, err);
}

int lw_hydro_sweep_case(const lw_case *c, lw_analysis *analysis, lw_hydro_point **points,
                        lw_error *err)
{
    *points = NULL;
    double *omega = NULL;
    LW_TRY(case_omegas(c, &omega, err));
    int st = LW_OK;
    *points = lw_calloc((size_t)c->n_frequencies, sizeof **points);
    if (!*points)
        st = lw_fail(err, LW_ENOMEM, "out of memory for %d frequencies", c->n_frequencies);
    if (st == LW_OK)
        st = lw_analysis_sweep(analysis, omega, c->n_frequencies, *points, lw_progress_tty,
                               (void *)"hydro", err);
    lw_free(omega);
    if (st < 0) {
        lw_free(*points);
        *points = NULL;
    }
    return st;
}

int lw_hydro_compute(const lw_case *c, long expected_solves, lw_analysis **analysis,
                     lw_hydro_point **points, lw_error *err)
{
    *analysis = NULL;
    *points = NULL;
    LW_TRY(lw_hydro_prepare(c, expected_solves, 0.0, analysis, err));
    int st = lw_hydro_sweep_case(c, *analysis, points, err);
    if (st < 0)
        lw_analysis_free(analysis);
    return st;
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
