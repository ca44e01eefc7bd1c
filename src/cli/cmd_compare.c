/* cmd_compare.c: `leeward compare`: computed flume results beside the seed paper's
 * published values (docs/reference-data.md §A: Table 1 natural frequencies, the stated
 * resonant roll RAOs, Table 3 significant responses, the K_t < 0.5 range), and a user's
 * own measured RAO/K_t table compared the same way.  Without a case it runs the seed's
 * three configurations C1, C2, C3 and both Table 3 sea states, and draws the plots. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "commands.h"
#include "csv.h"
#include "lw_alloc.h"
#include "measured_csv.h"
#include "motion_run.h"
#include "plot.h"
#include "plots.h"
#include "summary.h"

/* Published values of the seed (docs/reference-data.md §A). */
static const double seed_heave_hz = 1.012, seed_roll_hz = 0.592;
static const double seed_roll_rao[4] = {0, 32.0, 30.0, 72.0}; /* rad/m, C1..C3 */
static const double seed_kt_half_nondim = 0.9; /* K_t < 0.5 for omega^2 B/2g > 0.9 */
typedef struct table3_row {
    double fp_hz;
    double sway_measured, sway_theory, heave_measured, heave_theory, roll_measured, roll_theory;
} table3_row;
static const table3_row seed_table3[2] = {
    {0.72, 0.041, 0.035, 0.047, 0.046, 11.24, 17.5},
    {0.96, 0.028, 0.026, 0.045, 0.044, 3.85, 4.25},
};

static double pct(double computed, double published)
{
    return 100.0 * (computed - published) / published;
}

static const char *row_model = "potential"; /* the model column of the next rows */

/* Where the comparison rows go: comparison.csv always, the table on stdout unless -q. */
typedef struct compare_out {
    lw_csv *csv;
    int quiet;
    lw_summary *summary;
    const char *summary_dir; /* the top output folder (files are listed relative to it) */
    lw_analysis_pool *pool;  /* the runs' shared analyses (same section and mesh size) */
} compare_out;

static void row(compare_out *out, int config, const char *quantity, const char *unit,
                double published, const char *source, double computed)
{
    lw_csv *csv = out->csv;
    char cfg[8];
    snprintf(cfg, sizeof cfg, "C%d", config);
    lw_csv_str(csv, cfg);
    lw_csv_str(csv, quantity);
    lw_csv_str(csv, unit);
    lw_csv_num(csv, published);
    lw_csv_str(csv, source);
    lw_csv_num(csv, computed);
    lw_csv_num(csv, pct(computed, published));
    lw_csv_str(csv, row_model);
    lw_csv_end_row(csv);
    if (!out->quiet)
        printf("  C%d %-40s %5s %10.4g %-19s %11.4g %+9.1f %%  %s\n", config, quantity, unit,
               published, source, computed, pct(computed, published), row_model);
}

/* |roll RAO| at frequency f_hz from the solver (exact, not interpolated). */
static int roll_rao_at(lw_motion_run *r, double f_hz, double *rao, lw_error *err)
{
    lw_motion_point mp;
    LW_TRY(lw_motion_run_solve_at(r, 2 * M_PI * f_hz, &mp, err));
    *rao = mp.rao[2];
    return LW_OK;
}

/* The resonant roll RAO: a fine scan around the roll natural frequency, then golden
 * section on the best bracket (the resonance is ~1 % damped: far narrower than a grid). */
static int resonant_roll(lw_motion_run *r, double *peak_rao, double *peak_hz, lw_error *err)
{
    double f0 = r->modes.mode[2].f_hz > 0 ? r->modes.mode[2].f_hz : seed_roll_hz;
    double lo = 0.85 * f0, hi = 1.15 * f0, best = -1, best_f = f0;
    const int n = 120;
    {
        /* the scan's frequencies solved together on both threads (then taken from the
         * analysis' memo one by one below) */
        double om[121];
        for (int i = 0; i <= n; ++i)
            om[i] = 2 * M_PI * (lo + (hi - lo) * i / n);
        LW_TRY(lw_analysis_eval_batch(r->analysis, om, n + 1, NULL, 0, NULL, NULL, err));
    }
    for (int i = 0; i <= n; ++i) {
        double f = lo + (hi - lo) * i / n, v;
        LW_TRY(roll_rao_at(r, f, &v, err));
        if (v > best) {
            best = v;
            best_f = f;
        }
    }
    double a = best_f - (hi - lo) / n, b = best_f + (hi - lo) / n;
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a), v1, v2;
    LW_TRY(roll_rao_at(r, x1, &v1, err));
    LW_TRY(roll_rao_at(r, x2, &v2, err));
    for (int it = 0; it < 60 && (b - a) > 1e-9 * f0; ++it) {
        if (v1 > v2) {
            b = x2, x2 = x1, v2 = v1, x1 = b - g * (b - a);
            LW_TRY(roll_rao_at(r, x1, &v1, err));
        } else {
            a = x1, x1 = x2, v1 = v2, x2 = a + g * (b - a);
            LW_TRY(roll_rao_at(r, x2, &v2, err));
        }
    }
    *peak_rao = fmax(best, fmax(v1, v2));
    *peak_hz = v1 > v2 ? x1 : x2;
    return LW_OK;
}

/* Lowest omega^2 B/2g above which K_t stays below 0.5 on the RAO grid (linear
 * interpolation at the last crossing); NAN if K_t never falls below 0.5. */
static double kt_half_nondim(const lw_motion_run *r)
{
    double crossing = NAN;
    for (int i = r->n - 1; i > 0; --i) {
        const lw_motion_point *p = &r->points[i], *q = &r->points[i - 1];
        if (p->kt < 0.5 && q->kt >= 0.5) {
            double t = (q->kt - 0.5) / (q->kt - p->kt);
            crossing = q->nondim_freq + t * (p->nondim_freq - q->nondim_freq);
            break;
        }
        if (p->kt >= 0.5)
            break;
    }
    return crossing;
}

static int compare_configuration(const lw_case *c, int config, compare_out *out,
                                  const char *dir, const char *label, lw_motion_run *keep,
                                  lw_error *err)
{
    /* these rows use the case as given: 'potential' unless it adds damping of its own */
    const double *dl = c->damping.linear, *dq = c->damping.quadratic;
    int own = c->roll_damping_fraction > 0 || c->damping.viscous != LW_VISCOUS_NONE ||
              dl[0] > 0 || dl[1] > 0 || dl[2] > 0 || dq[0] > 0 || dq[1] > 0 || dq[2] > 0;
    row_model = own ? "case" : "potential";
    lw_motion_run r;
    LW_TRY(lw_motion_run_compute_pooled(c, 0, out->pool, &r, err));
    int st = lw_motion_run_write(&r, dir, err);
    double peak = 0, peak_hz = 0;
    if (st == LW_OK)
        st = resonant_roll(&r, &peak, &peak_hz, err);
    if (st == LW_OK) {
        /* Table 1 lists them with the model's particulars: the free-floating model is the
         * like-for-like value; the moored system's follow for reference. */
        row(out, config, "heave_natural_frequency_free", "Hz", seed_heave_hz, "Table 1",
            r.free_modes.mode[1].f_hz);
        row(out, config, "roll_natural_frequency_free", "Hz", seed_roll_hz, "Table 1",
            r.free_modes.mode[2].f_hz);
        row(out, config, "heave_natural_frequency_moored", "Hz", seed_heave_hz, "Table 1",
            r.modes.mode[1].f_hz);
        row(out, config, "roll_natural_frequency_moored", "Hz", seed_roll_hz, "Table 1",
            r.modes.mode[2].f_hz);
        row(out, config, "resonant_roll_rao", "rad/m", seed_roll_rao[config], "text (theory)",
            peak);
        row(out, config, "kt_below_half_from_nondim", "-", seed_kt_half_nondim, "text (theory)",
            kt_half_nondim(&r));
    }
    row_model = "potential";
    if (st == LW_OK) {
        for (int m = 0; m < 3; ++m)
            if (r.modes.mode[m].f_hz > 0)
                lw_summary_add(out->summary, LW_SUMMARY_NATURAL_PERIODS,
                               "- C%d moored %s: %.4g s (%.4g Hz)", config, r.modes.mode[m].name,
                               r.modes.mode[m].period_s, r.modes.mode[m].f_hz);
        char what[64];
        snprintf(what, sizeof what, "C%d moored", config);
        if (r.n > 0)
            lw_summary_kt_ranges(out->summary, what, r.n, &r.points[0].f_hz, &r.points[0].kt,
                                 sizeof r.points[0]);
        lw_summary_add(out->summary, LW_SUMMARY_SIGNIFICANT,
                       "- C%d resonant roll RAO: %.4g rad/m = %.4g deg/m at %.4g Hz", config, peak,
                       peak * 180.0 / M_PI, peak_hz);
        char file[128];
        snprintf(file, sizeof file, "%s%srao.csv", label, label[0] ? "/" : "");
        lw_summary_file(out->summary, out->summary_dir, file);
        snprintf(file, sizeof file, "%s%snatural_frequencies.csv", label, label[0] ? "/" : "");
        lw_summary_file(out->summary, out->summary_dir, file);
    }
    if (st == LW_OK && keep)
        *keep = r;
    else
        lw_motion_run_free(&r);
    return st;
}

/* One Table 3 sea state on a copy of the case, with an assumed roll damping fraction
 * (0 = none, the seed's theory); the run's outputs go to sub. */
static int table3_run(const lw_case *base, double fp_hz, double zeta, int viscous,
                      const char *sub, lw_analysis_pool *pool, lw_motion_run *r, lw_error *err)
{
    lw_case c = *base;
    c.frequencies_hz = NULL;
    c.probes = NULL;
    c.n_probes = 0;
    LW_TRY(lw_case_set_frequencies(&c, base->frequencies_hz, base->n_frequencies, err));
    c.sea_state.spectrum = LW_SEA_BRETSCHNEIDER;
    c.sea_state.hs = 0.045;
    c.sea_state.fp_hz = fp_hz;
    /* each row's model alone: potential (+ a stated roll fraction) or separation, without
     * any damping the case itself gives */
    c.roll_damping_fraction = zeta;
    memset(c.damping.linear, 0, sizeof c.damping.linear);
    memset(c.damping.quadratic, 0, sizeof c.damping.quadratic);
    c.damping.viscous = viscous;
    if (viscous != LW_VISCOUS_SEPARATION)
        c.damping.n_corners = 0;
    /* the seed's theory linearises the mooring at rest: its rows are compared like with like
     * (the offset linearisation of the mean drift is `run`'s and `motion`'s default) */
    c.drift.linearise_about = LW_LINEARISE_REST;
    int st = lw_output_dir_prepare(sub, err);
    if (st == LW_OK)
        st = lw_motion_run_compute_pooled(&c, 1, pool, r, err);
    lw_case_free(&c);
    if (st == LW_OK) {
        st = lw_motion_run_write(r, sub, err);
        if (st < 0)
            lw_motion_run_free(r);
    }
    return st;
}

static int compare_table3(const lw_case *base, compare_out *out, const char *dir, lw_error *err)
{
    /* docs/reference-data.md §C: the seed's theory states no roll damping; show what a stated
     * assumption changes instead of tuning anything */
    /* z = 3: the separation model (issue 12), with the potential rows' quantity names and
     * model 'separation' */
    static const double zetas[4] = {0.0, 0.02, 0.05, 0.0};
    for (int k = 0; k < 2; ++k) {
        const table3_row *t = &seed_table3[k];
        for (int z = 0; z < 4; ++z) {
            char sub[4200], q[64], src[64], model[40];
            int separation = z == 3;
            if (z == 0)
                snprintf(sub, sizeof sub, "%s/C2_fp%.2f", dir, t->fp_hz);
            else if (separation)
                snprintf(sub, sizeof sub, "%s/C2_fp%.2f_separation", dir, t->fp_hz);
            else
                snprintf(sub, sizeof sub, "%s/C2_fp%.2f_roll_damping_%.2f", dir, t->fp_hz,
                         zetas[z]);
            if (separation)
                snprintf(model, sizeof model, "separation");
            else if (z > 0)
                snprintf(model, sizeof model, "roll_fraction_%.2f", zetas[z]);
            else
                snprintf(model, sizeof model, "potential");
            lw_motion_run r;
            LW_TRY(table3_run(base, t->fp_hz, zetas[z],
                              separation ? LW_VISCOUS_SEPARATION : LW_VISCOUS_NONE, sub,
                              out->pool, &r, err));
            const char *rel = sub + strlen(dir) + 1;
            char file[256];
            snprintf(file, sizeof file, "%s/statistics.csv", rel);
            lw_summary_file(out->summary, out->summary_dir, file);
            snprintf(file, sizeof file, "%s/response_spectra.csv", rel);
            lw_summary_file(out->summary, out->summary_dir, file);
            const lw_response_result *res = r.response;
            for (int q = 0; q < 3; ++q)
                lw_summary_add(out->summary, LW_SUMMARY_SIGNIFICANT,
                               "- C2, f_p %.2f Hz, model %s: significant %s %.4g %s",
                               t->fp_hz, model, res->name[q], res->significant[q],
                               res->unit[q]);
            row_model = model;
            char suffix[32] = "";
            if (z > 0 && !separation)
                snprintf(suffix, sizeof suffix, "_roll_damping_%.2f", zetas[z]);
            for (int pass = 0; pass < (z == 0 || separation ? 2 : 1); ++pass) {
                snprintf(src, sizeof src, "Table 3 (%s)", pass == 0 ? "theory" : "measured");
                snprintf(q, sizeof q, "sway_sig_fp%.2f%s", t->fp_hz, suffix);
                row(out, 2, q, "m", pass == 0 ? t->sway_theory : t->sway_measured, src,
                    res->significant[0]);
                snprintf(q, sizeof q, "heave_sig_fp%.2f%s", t->fp_hz, suffix);
                row(out, 2, q, "m", pass == 0 ? t->heave_theory : t->heave_measured, src,
                    res->significant[1]);
                snprintf(q, sizeof q, "roll_sig_fp%.2f%s", t->fp_hz, suffix);
                row(out, 2, q, "deg", pass == 0 ? t->roll_theory : t->roll_measured, src,
                    res->significant[2]);
            }
            row_model = "potential";
            lw_motion_run_free(&r);
        }
    }
    return LW_OK;
}

/* ---- a user's measured table: f_hz or nondim_freq, then any of the known columns */

/* the reader's quantity order (measured_csv.h: lw_measured_names) */
#define measured_columns lw_measured_names
#define N_MEASURED_COLUMNS 5

/* The measured table, read and checked whole before anything is computed. */
typedef struct measured_table {
    int n_rows;
    double *freq;                      /* the frequency column as given */
    double *value[N_MEASURED_COLUMNS]; /* NAN where a row has no value */
    int has[N_MEASURED_COLUMNS];
    int freq_is_nondim;
} measured_table;

static void measured_free(measured_table *t)
{
    lw_free(t->freq);
    for (int i = 0; i < N_MEASURED_COLUMNS; ++i)
        lw_free(t->value[i]);
    memset(t, 0, sizeof *t);
}

/* The table as columns, from the one reader of measured files (measured_csv.h: a regular
 * file of bounded size, read before anything is computed, no file content in messages). */
static int measured_read(const char *path, measured_table *t, lw_error *err)
{
    memset(t, 0, sizeof *t);
    _Static_assert(N_MEASURED_COLUMNS == LW_MEASURED_N_QUANTITIES,
                   "compare's measured columns are the reader's quantities");
    lw_measured_table rows = {0};
    LW_TRY(lw_measured_read(&rows, path, err));
    int n = rows.n_rows;
    t->freq_is_nondim = rows.freq_is_nondim;
    t->freq = lw_malloc((size_t)n * sizeof *t->freq);
    int ok = t->freq != NULL;
    for (int i = 0; i < N_MEASURED_COLUMNS; ++i) {
        t->has[i] = rows.has[i];
        t->value[i] = lw_malloc((size_t)n * sizeof *t->value[i]);
        ok = ok && t->value[i];
    }
    if (!ok) {
        lw_measured_free(&rows);
        measured_free(t);
        return lw_fail(err, LW_ENOMEM, "out of memory reading the measured table");
    }
    for (int k = 0; k < n; ++k) {
        t->freq[k] = rows.rows[k].freq;
        for (int i = 0; i < N_MEASURED_COLUMNS; ++i)
            t->value[i][k] = rows.has[i] ? rows.rows[k].value[i] : NAN;
    }
    t->n_rows = n;
    lw_measured_free(&rows);
    return LW_OK;
}

/* The motion run for the measured rows, its mesh sized for the table's highest frequency
 * (issue 15, point 11: a mesh sized for 0.5 Hz gave K_t 0.216 instead of 0.072 at 3 Hz).
 * With nondimensional frequencies the breadth comes from the section itself, so a first
 * run may be needed to learn it. */
static int measured_run(const lw_case *c, const measured_table *t, lw_motion_run *r,
                        double *top_hz, lw_error *err)
{
    double top = 0;
    for (int k = 0; k < t->n_rows; ++k)
        top = fmax(top, t->freq[k]);
    double sized_for = t->freq_is_nondim ? 0.5 : top;
    for (int pass = 0; pass < 2; ++pass) {
        lw_case one = *c;
        one.frequencies_hz = NULL;
        LW_TRY(lw_case_set_frequencies(&one, &sized_for, 1, err));
        one.sea_state.spectrum = LW_SEA_NONE;
        int st = lw_motion_run_compute(&one, 0, r, err);
        lw_case_free(&one);
        LW_TRY(st);
        if (!t->freq_is_nondim)
            break;
        double top_f = sqrt(top * 2 * c->water.gravity / lw_analysis_breadth(r->analysis)) /
                       (2 * M_PI);
        if (top_f <= sized_for)
            break;
        lw_motion_run_free(r);
        sized_for = top_f;
    }
    *top_hz = sized_for;
    return LW_OK;
}

static int compare_measured(const lw_case *c, const char *path, const char *dir,
                            lw_summary *summary, lw_error *err)
{
    measured_table t;
    LW_TRY(measured_read(path, &t, err));
    lw_motion_run r;
    double top_hz = 0;
    int st = measured_run(c, &t, &r, &top_hz, err);
    if (st < 0) {
        measured_free(&t);
        return st;
    }
    lw_csv *csv = NULL;
    st = lw_csv_open(&csv, dir, "measured_comparison.csv",
                     "f_hz,nondim_freq,quantity,measured,computed,difference_pct", err);
    double breadth = lw_analysis_breadth(r.analysis), g = c->water.gravity;
    double *kt_f = lw_malloc((size_t)t.n_rows * sizeof *kt_f);
    double *kt_v = lw_malloc((size_t)t.n_rows * sizeof *kt_v);
    if (st == LW_OK && (!kt_f || !kt_v))
        st = lw_fail(err, LW_ENOMEM, "out of memory comparing the measured table");
    int ascending = 1;
    for (int k = 0; st == LW_OK && k < t.n_rows; ++k) {
        double omega = t.freq_is_nondim ? sqrt(t.freq[k] * 2 * g / breadth)
                                        : 2 * M_PI * t.freq[k];
        lw_motion_point mp;
        st = lw_motion_run_solve_at(&r, omega, &mp, err);
        if (st < 0)
            break;
        kt_f[k] = omega / (2 * M_PI);
        kt_v[k] = mp.kt;
        if (k > 0 && !(kt_f[k] > kt_f[k - 1]))
            ascending = 0;
        double computed[N_MEASURED_COLUMNS] = {mp.rao[0], mp.rao[1], mp.rao[2], mp.kt, mp.kr};
        for (int i = 0; i < N_MEASURED_COLUMNS; ++i) {
            double m = t.value[i][k];
            if (!isfinite(m))
                continue;
            lw_csv_num(csv, omega / (2 * M_PI));
            lw_csv_num(csv, omega * omega * breadth / (2 * g));
            lw_csv_str(csv, measured_columns[i]);
            lw_csv_num(csv, m);
            lw_csv_num(csv, computed[i]);
            lw_csv_num(csv, m != 0 ? pct(computed[i], m) : NAN);
            lw_csv_end_row(csv);
        }
    }
    if (st == LW_OK) {
        lw_summary_add(summary, LW_SUMMARY_CASE,
                       "- measured table: `%s`, %d rows, computed on a mesh sized for %.4g Hz "
                       "(its highest frequency)",
                       path, t.n_rows, top_hz);
        for (int m = 0; m < 3; ++m)
            if (r.modes.mode[m].f_hz > 0)
                lw_summary_add(summary, LW_SUMMARY_NATURAL_PERIODS,
                               "- moored %s: %.4g s (%.4g Hz)", r.modes.mode[m].name,
                               r.modes.mode[m].period_s, r.modes.mode[m].f_hz);
        if (ascending && t.n_rows > 1)
            lw_summary_kt_ranges(summary, "computed at the measured frequencies", t.n_rows, kt_f,
                                 kt_v, sizeof *kt_v);
    }
    lw_free(kt_f);
    lw_free(kt_v);
    measured_free(&t);
    lw_motion_run_free(&r);
    if (st == LW_OK)
        st = lw_csv_commit(&csv, err);
    else
        lw_csv_abort(&csv);
    if (st == LW_OK)
        lw_summary_file(summary, dir, "measured_comparison.csv");
    return st;
}

static void draw_measured_plot(const char *dir, lw_summary *s, int *no_gnuplot)
{
    /* computed against measured for every quantity of the table: on the line y = x when
     * they agree; quantity names are the fixed column names of measured_comparison.csv */
    static const char script[] =
        "set datafile separator ','\nset grid\nset key top left\n"
        "set title 'Computed against measured (measured_comparison.csv); on the line = agree'\n"
        "set xlabel 'measured'\nset ylabel 'computed'\nset size ratio -1\n"
        "q(name)=(strcol(3) eq name) ? $5 : 1/0\n"
        "plot for [name in 'rao_sway rao_heave rao_roll Kt Kr'] 'measured_comparison.csv' "
        "using 4:(q(name)) with points pt 7 ps 1.2 title name, x with lines dt 2 lc rgb "
        "'gray40' title 'computed = measured'\n";
    lw_plot_one("compare", dir, "measured_comparison.png", script, s, no_gnuplot);
}

static void draw_plots(const char *dir, lw_summary *s, int *no_gnuplot)
{
    static const struct { const char *png, *column, *label; } raos[] = {
        {"rao_sway.png", "rao_sway", "sway RAO (m/m)"},
        {"rao_heave.png", "rao_heave", "heave RAO (m/m)"},
        {"rao_roll.png", "rao_roll", "roll RAO (rad/m)"},
        {"kt.png", "Kt", "K_t"},
    };
    char script[4096], png[64];
    lw_plot_batch batch = {0}; /* drawn together, all gnuplot processes at once */
    for (int i = 0; i < 4; ++i) {
        snprintf(script, sizeof script,
                 "set datafile separator ','\nset key autotitle columnhead\n"
                 "set xlabel 'omega^2 B / 2g'\nset ylabel '%s'\nset grid\n%s"
                 "plot 'C1/rao.csv' using 'nondim_freq':'%s' with lines title 'C1', "
                 "'C2/rao.csv' using 'nondim_freq':'%s' with lines title 'C2', "
                 "'C3/rao.csv' using 'nondim_freq':'%s' with lines title 'C3'\n",
                 raos[i].label, i == 2 ? "set logscale y\n" : "", raos[i].column,
                 raos[i].column, raos[i].column);
        lw_plot_batch_add(&batch, "compare", dir, raos[i].png, script, s, no_gnuplot);
    }
    for (int k = 0; k < 2; ++k) {
        snprintf(script, sizeof script,
                 "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
                 "set xlabel 'f (Hz)'\nset ylabel 'S (unit^2 s/rad)'\nset logscale y\n"
                 "plot for [c=3:6] 'C2_fp%.2f/response_spectra.csv' using 2:c with lines\n",
                 seed_table3[k].fp_hz);
        snprintf(png, sizeof png, "spectra_fp%.2f.png", seed_table3[k].fp_hz);
        lw_plot_batch_add(&batch, "compare", dir, png, script, s, no_gnuplot);
    }
    lw_plot_batch_draw(&batch, "compare", dir, s, no_gnuplot);
}

int lw_cmd_compare(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    const char *measured = o->measured ? o->measured : (c->measured_file[0] ? c->measured_file : NULL);
    int all_three = o->case_path == NULL;
    int config = all_three ? 0 : c->flume_configuration;
    if (!all_three && (config < 1 || config > 3) && !measured)
        return lw_fail(err, LW_EINVAL,
                       "%s: nothing to compare: give a measured table (--measured FILE.csv or "
                       "compare: {measured: FILE.csv}) or, for the seed's flume pontoon, the "
                       "configuration (compare: {configuration: C1 | C2 | C3})",
                       c->source);
    if (measured) {
        /* read and check the measured table before computing anything */
        measured_table t;
        LW_TRY(measured_read(measured, &t, err));
        measured_free(&t);
    }
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    lw_summary summary;
    lw_summary_init(&summary, "compare", all_three ? NULL : c);
    if (all_three)
        lw_summary_add(&summary, LW_SUMMARY_CASE,
                       "- the built-in flume pontoon (Sannasiraj et al. 1998), configurations "
                       "C1, C2, C3, and the Table 3 sea states");
    lw_analysis_pool pool;
    memset(&pool, 0, sizeof pool);
    compare_out out = {NULL, o->quiet, &summary, o->out_dir, &pool};
    int st = LW_OK;
    int with_seed = all_three || (config >= 1 && config <= 3);
    if (with_seed) {
        st = lw_csv_open(&out.csv, o->out_dir, "comparison.csv",
                         "configuration,quantity,unit,published,source,computed,difference_pct,"
                         "model",
                         err);
        if (st == LW_OK && !o->quiet) {
            printf("leeward compare: computed beside the seed's published values "
                   "(Sannasiraj et al. 1998)\n");
            printf("  %-43s %5s %10s %-19s %11s %11s\n", "quantity", "unit", "published",
                   "source", "computed", "difference");
        }
    } else if (!o->quiet) {
        printf("leeward compare: %s beside the measured table %s (no compare.configuration: "
               "the seed's published values are not used)\n",
               c->source, measured);
    }
    char sub[4200];
    if (st == LW_OK && all_three) {
        for (int k = 1; k <= 3 && st == LW_OK; ++k) {
            lw_case cc;
            st = lw_case_builtin_flume_config(&cc, k, 0.72, err);
            snprintf(sub, sizeof sub, "%s/C%d", o->out_dir, k);
            char label[8];
            snprintf(label, sizeof label, "C%d", k);
            if (st == LW_OK)
                st = lw_output_dir_prepare(sub, err);
            if (st == LW_OK)
                st = compare_configuration(&cc, k, &out, sub, label, NULL, err);
            if (st == LW_OK && k == 2)
                st = compare_table3(&cc, &out, o->out_dir, err);
            lw_case_free(&cc);
        }
    } else if (st == LW_OK && with_seed) {
        st = compare_configuration(c, config, &out, o->out_dir, "", NULL, err);
        if (st == LW_OK && config == 2)
            st = compare_table3(c, &out, o->out_dir, err);
    }
    if (with_seed) {
        if (st < 0)
            lw_csv_abort(&out.csv);
        else
            st = lw_csv_commit(&out.csv, err);
        if (st == LW_OK)
            lw_summary_file(&summary, o->out_dir, "comparison.csv");
    }
    lw_analysis_pool_free(&pool);
    if (st == LW_OK && measured) {
        st = compare_measured(c, measured, o->out_dir, &summary, err);
        if (st == LW_OK && !o->quiet)
            printf("  measured data %s compared: %s/measured_comparison.csv\n", measured,
                   LW_SHOWN_DIR(o));
    }
    if (st == LW_OK) {
        int no_gnuplot = 0;
        if (all_three)
            draw_plots(o->out_dir, &summary, &no_gnuplot);
        if (measured)
            draw_measured_plot(o->out_dir, &summary, &no_gnuplot);
        st = lw_summary_write(&summary, o->out_dir, err);
    }
    if (st == LW_OK && !o->quiet)
        printf("wrote %s/%s and summary.md%s\n", LW_SHOWN_DIR(o),
               with_seed ? "comparison.csv" : "measured_comparison.csv",
               with_seed ? " (differences explained in README.md, 'Flume comparison')" : "");
    lw_summary_free(&summary);
    return st;
}
