/* plots.c: motion/hydro plots and summary parts for any case (see plots.h).  Scripts hold
 * only numbers and fixed relative file names (plot.h); titles that come from the case (line
 * names) are read by gnuplot from the CSV headers (columnheader), never written into code. */
#include "plots.h"
#include "drift_run.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "lw_alloc.h"
#include "plot.h"

static int plot_outcome(const char *command, const char *dir, const char *png_name, int st,
                        const lw_error *e, lw_summary *s, int *no_gnuplot);

int lw_plot_one(const char *command, const char *dir, const char *png_name, const char *script,
                lw_summary *s, int *no_gnuplot)
{
    if (*no_gnuplot)
        return 0;
    lw_error e = {0};
    int st = lw_plot_png(dir, png_name, script, &e);
    return plot_outcome(command, dir, png_name, st, &e, s, no_gnuplot);
}

/* the summary entry or warning of one plot's outcome st (e), as lw_plot_one gives it */
static int plot_outcome(const char *command, const char *dir, const char *png_name, int st,
                        const lw_error *e, lw_summary *s, int *no_gnuplot)
{
    if (*no_gnuplot)
        return 0;
    if (st == LW_OK) {
        lw_summary_file(s, dir, png_name);
        return 1;
    }
    if (e->code == LW_ENOTSUP) {
        *no_gnuplot = 1;
        fprintf(stderr, "leeward %s: gnuplot is not installed: no PNG plots (the CSV data are "
                        "written; apt-get install gnuplot-nox draws them)\n",
                command);
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- gnuplot is not installed: no PNG plots were drawn (the CSV data are "
                       "written)");
        return 0;
    }
    lw_plot_warn(command, e);
    lw_summary_add(s, LW_SUMMARY_WARNINGS, "- plot: %s", e->message);
    return 0;
}

void lw_plot_batch_add(lw_plot_batch *b, const char *command, const char *dir,
                       const char *png_name, const char *script, lw_summary *s, int *no_gnuplot)
{
    char *copy = NULL;
    if (b->n < LW_PLOT_BATCH_MAX && strlen(png_name) < sizeof b->png[0]) {
        size_t len = strlen(script) + 1;
        copy = lw_malloc(len);
        if (copy)
            memcpy(copy, script, len);
    }
    if (!copy) { /* drawn now: nothing is lost */
        lw_plot_one(command, dir, png_name, script, s, no_gnuplot);
        return;
    }
    snprintf(b->png[b->n], sizeof b->png[0], "%s", png_name);
    b->script[b->n++] = copy;
}

typedef struct plot_job {
    const lw_plot_batch *b;
    const char *dir;
    int status[LW_PLOT_BATCH_MAX];
    lw_error err[LW_PLOT_BATCH_MAX];
    int next;
    pthread_mutex_t lock;
} plot_job;

static void *plot_worker(void *arg)
{
    plot_job *job = arg;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        int i = job->next++;
        pthread_mutex_unlock(&job->lock);
        if (i >= job->b->n)
            break;
        lw_error_clear(&job->err[i]);
        job->status[i] = lw_plot_png(job->dir, job->b->png[i], job->b->script[i], &job->err[i]);
    }
    return NULL;
}

int lw_plot_batch_draw(lw_plot_batch *b, const char *command, const char *dir, lw_summary *s,
                       int *no_gnuplot)
{
    int drawn = 0;
    if (b->n > 0 && !*no_gnuplot && !lw_plot_available()) {
        /* the "not installed" message, once, as the first plot would give it */
        drawn += lw_plot_one(command, dir, b->png[0], b->script[0], s, no_gnuplot);
    } else if (b->n > 0 && !*no_gnuplot) {
        plot_job *job = lw_calloc(1, sizeof *job);
        if (!job) { /* one by one */
            for (int i = 0; i < b->n; ++i)
                drawn += lw_plot_one(command, dir, b->png[i], b->script[i], s, no_gnuplot);
        } else {
            job->b = b;
            job->dir = dir;
            pthread_mutex_init(&job->lock, NULL);
            /* SIGPIPE ignored around the whole batch: run_gnuplot's own ignore-and-restore
             * on each thread then never restores the default while another thread writes */
            struct sigaction ignore, old;
            memset(&ignore, 0, sizeof ignore);
            ignore.sa_handler = SIG_IGN;
            sigaction(SIGPIPE, &ignore, &old);
            /* one thread (one gnuplot process) per plot: each gnuplot is short (~0.08 s
             * CPU, much of it start-up and waiting), so all of them at once keep both cores
             * busy to the end instead of leaving one idle in the last pair */
            pthread_t tid[LW_PLOT_BATCH_MAX];
            int started = 0;
            while (started + 1 < b->n &&
                   pthread_create(&tid[started], NULL, plot_worker, job) == 0)
                started++;
            plot_worker(job);
            for (int t = 0; t < started; ++t)
                pthread_join(tid[t], NULL);
            sigaction(SIGPIPE, &old, NULL);
            pthread_mutex_destroy(&job->lock);
            for (int i = 0; i < b->n; ++i)
                drawn += plot_outcome(command, dir, b->png[i], job->status[i], &job->err[i], s,
                                      no_gnuplot);
            lw_free(job);
        }
    }
    for (int i = 0; i < b->n; ++i)
        lw_free(b->script[i]);
    b->n = 0;
    return drawn;
}

/* Dotted vertical lines at the natural frequencies inside [lo, hi] (x = f or x = T). */
static int mode_marks(char *out, size_t size, const lw_natural_modes *m, double lo, double hi,
                      int as_period)
{
    int off = 0;
    for (int k = 0; k < 3; ++k) {
        double f = m->mode[k].f_hz;
        if (!(f > 0))
            continue;
        double x = as_period ? 1.0 / f : f;
        if (x < lo || x > hi)
            continue;
        off += snprintf(out + off, size - (size_t)off,
                        "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 3 lc rgb "
                        "'gray40'\nset label '%s f_n' at %.10g, graph 0.96 left offset 0.5,0 "
                        "tc rgb 'gray40'\n",
                        x, x, m->mode[k].name, x);
        if (off >= (int)size)
            return (int)size - 1;
    }
    return off;
}

static const char prelude[] = "set datafile separator ','\nset grid\nset key top right\n";

void lw_motion_run_plots(const lw_motion_run *r, const char *command, const char *dir,
                         lw_summary *s)
{
    if (r->n < 2)
        return; /* one frequency is a point, not a curve */
    int no_gnuplot = 0;
    lw_plot_batch batch = {0}; /* drawn together at the end, all gnuplot processes at once */
    int n_lines = lw_motion_line_count(r->system);
    double f_lo = r->points[0].f_hz, f_hi = r->points[r->n - 1].f_hz;
    char marks_f[2048], marks_t[2048], script[8192];
    mode_marks(marks_f, sizeof marks_f, &r->modes, f_lo, f_hi, 0);
    mode_marks(marks_t, sizeof marks_t, &r->modes, 1.0 / f_hi, 1.0 / f_lo, 1);
    /* rao.csv columns (motion_output.c): 1 f_hz, 10-12 rao_sway/heave/roll, 13 Kr, 14 Kt,
     * 16.. tension_<line>, then 3 + n phases, Kr_fixed, Kt_fixed */
    static const struct { const char *png, *title, *ylabel; int col; } rao[2] = {
        {"rao_sway.png", "Sway RAO", "sway |xi_1| / A (m/m)", 10},
        {"rao_heave.png", "Heave RAO", "heave |xi_2| / A (m/m)", 11},
    };
    for (int k = 0; k < 2; ++k) {
        snprintf(script, sizeof script,
                 "%sset title '%s (dotted: moored natural frequencies)'\nset xlabel 'f (Hz)'\n"
                 "set ylabel '%s'\nset yrange [0:*]\n%s"
                 "plot 'rao.csv' using 1:%d with lines lw 2 title '%s'\n",
                 prelude, rao[k].title, rao[k].ylabel, marks_f, rao[k].col, rao[k].title);
        lw_plot_batch_add(&batch, command, dir, rao[k].png, script, s, &no_gnuplot);
    }
    snprintf(script, sizeof script,
             "%sset title 'Roll RAO (dotted: moored natural frequencies)'\nset xlabel 'f (Hz)'\n"
             "set ylabel 'roll |xi_3| / A (rad/m)'\nset y2label 'roll |xi_3| / A (deg/m)'\n"
             "set ytics nomirror\nset y2tics\nset yrange [0:*]\n"
             "set link y2 via y*180/pi inverse y*pi/180\n%s"
             "plot 'rao.csv' using 1:12 with lines lw 2 title 'roll RAO'\n",
             prelude, marks_f);
    lw_plot_batch_add(&batch, command, dir, "rao_roll.png", script, s, &no_gnuplot);
    int kr_fixed = 19 + 2 * n_lines, kt_fixed = 20 + 2 * n_lines;
    for (int as_period = 0; as_period < 2; ++as_period) {
        const char *x = as_period ? "(1/$1)" : "1";
        snprintf(script, sizeof script,
                 "%sset title 'Transmission K_t and reflection K_r against %s'\n"
                 "set xlabel '%s'\nset ylabel 'K_t, K_r (-)'\nset yrange [0:1.35]\nset ytics 0,0.2,1\n%s"
                 "plot 'rao.csv' using %s:14 with lines lw 2 title 'K_t moored', "
                 "'' using %s:13 with lines lw 2 title 'K_r moored', "
                 "'' using %s:%d with lines dt 2 title 'K_t fixed body', "
                 "'' using %s:%d with lines dt 2 title 'K_r fixed body'\n",
                 prelude, as_period ? "period" : "frequency", as_period ? "T (s)" : "f (Hz)",
                 as_period ? marks_t : marks_f, x, x, x, kt_fixed, x, kr_fixed);
        lw_plot_batch_add(&batch, command, dir,
                          as_period ? "kt_kr_period.png" : "kt_kr_frequency.png", script, s,
                          &no_gnuplot);
    }
    if (n_lines > 0) {
        snprintf(script, sizeof script,
                 "%sset title 'Line tension RAOs (per line group)'\nset xlabel 'f (Hz)'\n"
                 "set ylabel 'dynamic tension / A (N/m)'\nset yrange [0:*]\n%s"
                 "plot for [i=16:%d] 'rao.csv' using 1:i with lines lw 2 title columnheader(i)\n",
                 prelude, marks_f, 15 + n_lines);
        lw_plot_batch_add(&batch, command, dir, "tension_rao.png", script, s, &no_gnuplot);
    }
    if (r->response) {
        const lw_response_result *res = r->response;
        /* response_spectra.csv: 1 omega, 2 f_hz, 3 S_wave, 4 + q: S_<name[q]> */
        int n_q = res->n_responses;
        /* resonances of a lightly damped body are spikes many decades above the rest: the
         * response panels are logarithmic over six decades below their peak */
        double top[3] = {0, 0, 0}; /* sway+heave, roll, tensions */
        for (int q = 0; q < n_q; ++q) {
            if (q == LW_RESPONSE_TRANSMITTED)
                continue;
            int panel = q <= LW_RESPONSE_HEAVE ? 0 : q == LW_RESPONSE_ROLL ? 1 : 2;
            for (size_t k = 0; k < res->n_samples; ++k)
                top[panel] = fmax(top[panel], res->spectra[(size_t)q * res->n_samples + k]);
        }
        char range[3][96];
        for (int k = 0; k < 3; ++k) {
            if (top[k] > 0)
                snprintf(range[k], sizeof range[k], "set logscale y\nset yrange [%.6g:%.6g]\n",
                         top[k] * 1e-6, top[k] * 2);
            else
                snprintf(range[k], sizeof range[k], "unset logscale y\nset yrange [*:*]\n");
        }
        int off = snprintf(script, sizeof script,
                 "%sset multiplot layout 2,2 title 'Response spectra in the sea state "
                 "(unit^2 s/rad against f; responses on log scales)'\nset xlabel 'f (Hz)'\n"
                 "set ylabel 'waves (m^2 s/rad)'\n"
                 "plot 'response_spectra.csv' using 2:3 with lines lw 2 title 'incident', "
                 "'' using 2:%d with lines lw 2 title 'transmitted'\n"
                 "set ylabel 'sway, heave (m^2 s/rad)'\n%s"
                 "plot 'response_spectra.csv' using 2:%d with lines lw 2 title columnheader, "
                 "'' using 2:%d with lines lw 2 title columnheader\n"
                 "set ylabel 'roll (deg^2 s/rad)'\n%s"
                 "plot 'response_spectra.csv' using 2:%d with lines lw 2 title columnheader\n",
                 prelude, 4 + LW_RESPONSE_TRANSMITTED, range[0], 4 + LW_RESPONSE_SWAY,
                 4 + LW_RESPONSE_HEAVE, range[1], 4 + LW_RESPONSE_ROLL);
        if (n_q > 4 && off > 0 && off < (int)sizeof script)
            off += snprintf(script + off, sizeof script - (size_t)off,
                            "set ylabel 'tension (N^2 s/rad)'\n%s"
                            "plot for [i=8:%d] 'response_spectra.csv' using 2:i with lines lw 2 "
                            "title columnheader(i)\n",
                            range[2], 3 + n_q);
        if (off > 0 && off < (int)sizeof script)
            snprintf(script + off, sizeof script - (size_t)off, "unset multiplot\n");
        lw_plot_batch_add(&batch, command, dir, "response_spectra.png", script, s, &no_gnuplot);
    }
    lw_plot_batch_draw(&batch, command, dir, s, &no_gnuplot);
}

void lw_summary_kt_ranges(lw_summary *s, const char *what, int n, const double *f_hz,
                          const double *kt, size_t stride)
{
#define AT(p, i) (*(const double *)((const char *)(p) + (size_t)(i) * stride))
    if (n <= 0)
        return;
    int any = 0;
    for (int i = 0; i < n; ++i) {
        if (!(AT(kt, i) < 0.5))
            continue;
        int j = i;
        while (j + 1 < n && AT(kt, j + 1) < 0.5)
            j++;
        /* crossings by linear interpolation between the grid points either side */
        double lo = AT(f_hz, i), hi = AT(f_hz, j);
        int open_lo = i == 0, open_hi = j == n - 1;
        if (!open_lo) {
            double k0 = AT(kt, i - 1), k1 = AT(kt, i), f0 = AT(f_hz, i - 1), f1 = AT(f_hz, i);
            lo = f0 + (k0 - 0.5) / (k0 - k1) * (f1 - f0);
        }
        if (!open_hi) {
            double k0 = AT(kt, j), k1 = AT(kt, j + 1), f0 = AT(f_hz, j), f1 = AT(f_hz, j + 1);
            hi = f0 + (0.5 - k0) / (k1 - k0) * (f1 - f0);
        }
        lw_summary_add(s, LW_SUMMARY_KT_BELOW_HALF,
                       "- %s: K_t < 0.5 from %s%.4g Hz to %.4g Hz%s (periods %.4g s to %.4g s)",
                       what, open_lo ? "the first frequency computed, " : "", lo, hi,
                       open_hi ? ", the last frequency computed" : "", 1.0 / hi, 1.0 / lo);
        any = 1;
        i = j;
    }
    if (!any)
        lw_summary_add(s, LW_SUMMARY_KT_BELOW_HALF,
                       "- %s: K_t >= 0.5 at every frequency computed, %.4g Hz to %.4g Hz (periods "
                       "%.4g s to %.4g s)",
                       what, AT(f_hz, 0), AT(f_hz, n - 1), 1.0 / AT(f_hz, n - 1), 1.0 / AT(f_hz, 0));
#undef AT
}

void lw_motion_run_summarise(const lw_motion_run *r, lw_summary *s)
{
    for (int m = 0; m < 3; ++m) {
        const lw_natural_mode *nm = &r->modes.mode[m];
        if (nm->f_hz > 0)
            lw_summary_add(s, LW_SUMMARY_NATURAL_PERIODS,
                           "- moored %s: %.4g s (%.4g Hz)", nm->name, nm->period_s, nm->f_hz);
        else
            lw_summary_add(s, LW_SUMMARY_NATURAL_PERIODS, "- moored %s: no restoring (no natural "
                           "period)", nm->name);
    }
    for (int m = 1; m < 3; ++m) {
        const lw_natural_mode *nm = &r->free_modes.mode[m];
        if (nm->f_hz > 0)
            lw_summary_add(s, LW_SUMMARY_NATURAL_PERIODS,
                           "- free-floating %s (no mooring): %.4g s (%.4g Hz)", nm->name,
                           nm->period_s, nm->f_hz);
    }
    if (r->n > 0) {
        lw_summary_kt_ranges(s, "moored", r->n, &r->points[0].f_hz, &r->points[0].kt,
                             sizeof r->points[0]);
        double peak[3] = {0, 0, 0}, at[3] = {0, 0, 0};
        for (int i = 0; i < r->n; ++i)
            for (int j = 0; j < 3; ++j)
                if (r->points[i].rao[j] > peak[j]) {
                    peak[j] = r->points[i].rao[j];
                    at[j] = r->points[i].f_hz;
                }
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                       "- largest RAOs on the grid: sway %.4g m/m at %.4g Hz, heave %.4g m/m at "
                       "%.4g Hz, roll %.4g rad/m = %.4g deg/m at %.4g Hz",
                       peak[0], at[0], peak[1], at[1], peak[2], peak[2] * 180.0 / M_PI, at[2]);
    }
    if (r->response) {
        const lw_response_result *res = r->response;
        for (int q = 0; q < res->n_responses; ++q)
            lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                           "- significant %s: %.4g %s (peak period %.4g s)", res->name[q],
                           res->significant[q], res->unit[q], res->peak_period_s[q]);
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                       "- H_s transmitted / H_s incident: %.4g", res->hs_ratio);
    }
    /* the drift analysis' validity warnings (the Newman in-band warning, an unsettled offset,
     * hydrostatics beyond their range, ...) in summary.md too, not on the screen alone */
    for (int k = 0; r->drift && k < r->drift->n_notes; ++k)
        lw_summary_add(s, LW_SUMMARY_WARNINGS, "- %s", r->drift->notes[k]);
    /* which static state the first-order results are linearised about (issue 13) */
    if (r->drift && r->drift->linearised_at_offset) {
        double k[3][3];
        lw_motion_mooring_stiffness(r->system, k);
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                       "- motions, tensions and K_t linearised about the offset equilibrium: sway "
                       "%.4g m, heave %.4g m, roll %.4g deg (mooring sway stiffness there %.5g "
                       "N/m)", r->drift->linearised_xi[0], r->drift->linearised_xi[1],
                       r->drift->linearised_xi[2] * 180.0 / M_PI, k[0][0]);
    } else if (r->mooring) {
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                       "- motions, tensions and K_t linearised about the rest position (%s)",
                       r->drift && r->drift->has_offset
                           ? "drift.linearise_about: rest; the offset equilibrium is solved with "
                             "the rest motions' drift"
                           : "no offset equilibrium solved: it needs a sea state");
    }
    if (fabs(r->vertical_imbalance) > 0.005)
        lw_summary_add(s, LW_SUMMARY_WARNINGS,
                       "- weight + mooring pull differ from the buoyancy at the stated draft by "
                       "%+.2f %%: motions are linearised about the stated draft",
                       100.0 * r->vertical_imbalance);
    for (int m = 0; m < 3; ++m)
        if (!(r->modes.mode[m].f_hz > 0))
            lw_summary_add(s, LW_SUMMARY_WARNINGS,
                           "- %s has no restoring: its RAO grows without bound at low frequency",
                           r->modes.mode[m].name);
}

void lw_motion_run_list_files(const lw_motion_run *r, const char *dir, lw_summary *s)
{
    lw_summary_file(s, dir, "rao.csv");
    lw_summary_file(s, dir, "natural_frequencies.csv");
    if (r->response) {
        lw_summary_file(s, dir, "statistics.csv");
        lw_summary_file(s, dir, "response_spectra.csv");
    }
}
