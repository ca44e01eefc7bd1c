/* wavefield_output.c: probes.csv, map_kd.csv, map_hs.csv and the gnuplot scripts of the maps
 * (see wavefield_output.h). */
#include "wavefield_output.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "csv.h"
#include "lw_alloc.h"

static double phase_deg(double complex z)
{
    return z == 0 ? 0.0 : carg(z) * 180.0 / M_PI;
}

/* 1 - |K_r|^2 - |K_t|^2 of the breakwater: the fraction of the incident energy the model assumes
 * dissipated in it (negative: the coefficients create energy, LW_WF_ENERGY_GAIN) */
static double breakwater_dissipation(const lw_wf_coefficients *c)
{
    return 1.0 - creal(c->face_reflection * conj(c->face_reflection)) -
           creal(c->transmission * conj(c->transmission));
}

/* keep the breakwater coefficients of the worst energy balance met, for the warning */
static void note_energy(lw_wavefield_output_report *report, const lw_wf_coefficients *c)
{
    double d = breakwater_dissipation(c);
    if (!report->energy_checked || d < report->worst_dissipation) {
        report->energy_checked = 1;
        report->worst_dissipation = d;
        report->worst_kr = cabs(c->face_reflection);
        report->worst_kt = cabs(c->transmission);
        report->worst_period_s = 2.0 * M_PI / c->omega;
    }
}

int lw_wavefield_write_probes(const lw_wavefield *wf, const lw_wavefield_params *p,
                              const char *dir, lw_wavefield_output_report *report,
                              lw_error *err)
{
    const lw_regular_waves *r = &p->regular;
    lw_csv *csv;
    LW_TRY(lw_csv_open(&csv, dir, "probes.csv",
                       "name,x,y,period_s,direction_deg,diffracted_abs,transmitted_abs,"
                       "reflected_abs,total_abs,total_phase_deg,diffracted_phase_deg,"
                       "transmitted_phase_deg,reflected_phase_deg,kt,kr,kr_breakwater,"
                       "dissipated_fraction",
                       err));
    int rows = 0;
    for (int ip = 0; ip < p->n_probes; ++ip)
        for (int it = 0; it < r->n_periods; ++it)
            for (int id = 0; id < r->n_directions; ++id) {
                double period = r->periods_s[it];
                double theta = r->directions_deg[id] * M_PI / 180.0;
                lw_wf_coefficients c;
                int st = lw_wavefield_coefficients(wf, 2.0 * M_PI / period, theta, r->height,
                                                   period, 0, &c, err);
                if (st < 0) {
                    lw_csv_abort(&csv);
                    return st;
                }
                report->flags |= c.flags;
                note_energy(report, &c);
                lw_wf_parts parts;
                const lw_probe *pr = &p->probes[ip];
                lw_wavefield_point(wf, &c, pr->x, pr->y, &parts);
                lw_csv_str(csv, pr->name);
                lw_csv_num(csv, pr->x);
                lw_csv_num(csv, pr->y);
                lw_csv_num(csv, period);
                lw_csv_num(csv, r->directions_deg[id]);
                lw_csv_num(csv, cabs(parts.diffracted));
                lw_csv_num(csv, cabs(parts.transmitted));
                lw_csv_num(csv, cabs(parts.reflected));
                lw_csv_num(csv, cabs(parts.total));
                lw_csv_num(csv, phase_deg(parts.total));
                lw_csv_num(csv, phase_deg(parts.diffracted));
                lw_csv_num(csv, phase_deg(parts.transmitted));
                lw_csv_num(csv, phase_deg(parts.reflected));
                lw_csv_num(csv, cabs(c.transmission));
                lw_csv_num(csv, c.coast_reflection);
                lw_csv_num(csv, cabs(c.face_reflection));
                lw_csv_num(csv, breakwater_dissipation(&c));
                lw_csv_end_row(csv);
                ++rows;
            }
    LW_TRY(lw_csv_commit(&csv, err));
    report->probe_rows = rows;
    return LW_OK;
}

static double grid_x(const lw_map_grid *m, int i)
{
    return m->nx > 1 ? m->x_min + (m->x_max - m->x_min) * i / (m->nx - 1) : m->x_min;
}

static double grid_y(const lw_map_grid *m, int j)
{
    return m->ny > 1 ? m->y_min + (m->y_max - m->y_min) * j / (m->ny - 1) : m->y_min;
}

/* Write DIR/NAME.gp (gnuplot script with the grid values inline, the PNG on its standard
 * output).  The program draws it (src/cli/plot.h: gnuplot started without a shell, in DIR);
 * the library starts no process. */
static int plot_map(const lw_wavefield_params *p, const char *dir, const char *name,
                    const char *title, const char *label, const double *values, lw_error *err)
{
    char script_path[4096], script_tmp[4200];
    if (snprintf(script_path, sizeof script_path, "%s/%s.gp", dir, name) >=
        (int)sizeof script_path)
        return lw_fail(err, LW_EINVAL, "output path too long for '%s'", name);
    FILE *gp;
    LW_TRY(lw_atomic_open(&gp, script_path, script_tmp, sizeof script_tmp, err));
    const lw_map_grid *m = &p->map;
    const lw_breakwater *b = &p->breakwater;
    fprintf(gp, "# %s: %s (leeward wavefield); run: gnuplot %s.gp > %s.png\n", name, title,
            name, name);
    fprintf(gp, "set terminal pngcairo size 1000,800\nset output\n");
    fprintf(gp, "set title '%s'\nset xlabel 'x (m)'\nset ylabel 'y (m), coast at y = 0'\n",
            title);
    fprintf(gp, "set size ratio -1\nset cblabel '%s'\nset palette rgbformulae 33,13,10\n", label);
    fprintf(gp, "set xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n",
            m->x_min, m->x_max, m->y_min, m->y_max);
    fprintf(gp, "set arrow from %.10g,%.10g to %.10g,%.10g nohead front lw 4 lc rgb 'black'\n",
            -0.5 * b->length, b->distance_from_coast, 0.5 * b->length, b->distance_from_coast);
    fprintf(gp, "$map << EOD\n");
    for (int j = 0; j < m->ny; ++j) {
        for (int i = 0; i < m->nx; ++i)
            fprintf(gp, "%.8g %.8g %.6g\n", grid_x(m, i), grid_y(m, j),
                    values[(size_t)j * m->nx + i]);
        fprintf(gp, "\n");
    }
    fprintf(gp, "EOD\nplot $map using 1:2:3 with image notitle\n");
    return lw_atomic_commit(gp, script_tmp, script_path, err);
}

int lw_wavefield_write_maps(const lw_wavefield *wf, const lw_wavefield_params *p,
                            const char *dir, lw_wavefield_output_report *report, lw_error *err)
{
    if (!p->has_map)
        return lw_fail_key(err, LW_EINVAL, "map", "map: no map grid given");
    const lw_map_grid *m = &p->map;
    const lw_regular_waves *r = &p->regular;
    size_t npts = (size_t)m->nx * (size_t)m->ny;
    size_t ncombo = (size_t)r->n_periods * (size_t)r->n_directions;
    double *xs = lw_malloc(npts * sizeof *xs), *ys = lw_malloc(npts * sizeof *ys);
    double *kd = lw_malloc((npts * ncombo > 0 ? npts * ncombo : 1) * sizeof *kd);
    double *hs_short = lw_malloc(npts * sizeof *hs_short), *hs_long = lw_malloc(npts * sizeof *hs_long);
    lw_sea_components *comps = NULL;
    lw_csv *csv = NULL;
    int st = LW_OK;
    if (!xs || !ys || !kd || !hs_short || !hs_long) {
        st = lw_fail(err, LW_ENOMEM, "out of memory (map of %zu points)", npts);
        goto done;
    }
    for (int j = 0; j < m->ny; ++j)
        for (int i = 0; i < m->nx; ++i) {
            xs[(size_t)j * m->nx + i] = grid_x(m, i);
            ys[(size_t)j * m->nx + i] = grid_y(m, j);
        }
    report->map_points = (int)npts;
    if (ncombo > 0) {
        st = lw_csv_open(&csv, dir, "map_kd.csv",
                         "x,y,period_s,direction_deg,kd_diffracted,kd_total", err);
        if (st < 0)
            goto done;
        size_t combo = 0;
        for (int it = 0; it < r->n_periods; ++it)
            for (int id = 0; id < r->n_directions; ++id, ++combo) {
                double period = r->periods_s[it];
                lw_wf_coefficients c;
                st = lw_wavefield_coefficients(wf, 2.0 * M_PI / period,
                                               r->directions_deg[id] * M_PI / 180.0, r->height,
                                               period, 0, &c, err);
                if (st < 0)
                    goto done;
                report->flags |= c.flags;
                note_energy(report, &c);
                for (size_t q = 0; q < npts; ++q) {
                    lw_wf_parts parts;
                    lw_wavefield_point(wf, &c, xs[q], ys[q], &parts);
                    kd[combo * npts + q] = cabs(parts.total);
                    lw_csv_num(csv, xs[q]);
                    lw_csv_num(csv, ys[q]);
                    lw_csv_num(csv, period);
                    lw_csv_num(csv, r->directions_deg[id]);
                    lw_csv_num(csv, cabs(parts.diffracted));
                    lw_csv_num(csv, cabs(parts.total));
                    lw_csv_end_row(csv);
                }
            }
        st = lw_csv_commit(&csv, err);
        if (st < 0)
            goto done;
    }
    if (p->has_sea_state) {
        st = lw_sea_components_create(&comps, &p->sea_state, p->water.depth, p->water.gravity,
                                      err);
        if (st < 0)
            goto done;
        report->n_long_waves = comps->n_long;
        st = lw_wavefield_hs(wf, comps, &p->sea_state, (int)npts, xs, ys, hs_short, hs_long,
                             &report->flags, err);
        if (st < 0)
            goto done;
        st = lw_csv_open(&csv, dir, "map_hs.csv", "x,y,hs_short,hs_long", err);
        if (st < 0)
            goto done;
        for (size_t q = 0; q < npts; ++q) {
            lw_csv_num(csv, xs[q]);
            lw_csv_num(csv, ys[q]);
            lw_csv_num(csv, hs_short[q]);
            lw_csv_num(csv, hs_long[q]);
            lw_csv_end_row(csv);
        }
        st = lw_csv_commit(&csv, err);
        if (st < 0)
            goto done;
    }
    if (m->nx < 2 || m->ny < 2)
        goto done; /* a line or a point is not an image */
    size_t combo = 0;
    for (int it = 0; it < r->n_periods; ++it)
        for (int id = 0; id < r->n_directions; ++id, ++combo) {
            char name[64], title[160];
            snprintf(name, sizeof name, "map_kd_%zu", combo);
            snprintf(title, sizeof title, "K = |total| / offshore amplitude, T = %g s, direction %g deg",
                     r->periods_s[it], r->directions_deg[id]);
            st = plot_map(p, dir, name, title, "K", kd + combo * npts, err);
            if (st < 0)
                goto done;
            report->n_kd_scripts++;
        }
    if (p->has_sea_state) {
        st = plot_map(p, dir, "map_hs_short", "H_s of the short waves (m)", "H_s (m)", hs_short,
                      err);
        if (st < 0)
            goto done;
        st = plot_map(p, dir, "map_hs_long", "H_s of the second-order long waves (m)", "H_s (m)",
                      hs_long, err);
        if (st < 0)
            goto done;
        report->hs_scripts = 1;
    }
done:
    lw_csv_abort(&csv);
    lw_sea_components_free(&comps);
    lw_free(xs);
    lw_free(ys);
    lw_free(kd);
    lw_free(hs_short);
    lw_free(hs_long);
    return st;
}

int lw_wavefield_write_probes_hs(const lw_wavefield *wf, const lw_wavefield_params *p,
                                 const char *dir, lw_wavefield_output_report *report,
                                 lw_error *err)
{
    if (!p->has_sea_state || p->n_probes < 1)
        return lw_fail(err, LW_EINVAL, "probes_hs.csv: needs a sea_state and probes");
    size_t n = (size_t)p->n_probes;
    double *xs = lw_malloc(n * sizeof *xs), *ys = lw_malloc(n * sizeof *ys);
    double *hs_short = lw_malloc(n * sizeof *hs_short), *hs_long = lw_malloc(n * sizeof *hs_long);
    lw_sea_components *comps = NULL;
    lw_csv *csv = NULL;
    int st = LW_OK;
    if (!xs || !ys || !hs_short || !hs_long) {
        st = lw_fail(err, LW_ENOMEM, "out of memory (%zu probes)", n);
        goto done;
    }
    for (size_t i = 0; i < n; ++i) {
        xs[i] = p->probes[i].x;
        ys[i] = p->probes[i].y;
    }
    st = lw_sea_components_create(&comps, &p->sea_state, p->water.depth, p->water.gravity, err);
    if (st < 0)
        goto done;
    report->n_long_waves = comps->n_long;
    st = lw_wavefield_hs(wf, comps, &p->sea_state, (int)n, xs, ys, hs_short, hs_long,
                         &report->flags, err);
    if (st < 0)
        goto done;
    st = lw_csv_open(&csv, dir, "probes_hs.csv", "name,x,y,hs_short,hs_long,hs_total", err);
    if (st < 0)
        goto done;
    for (size_t i = 0; i < n; ++i) {
        lw_csv_str(csv, p->probes[i].name);
        lw_csv_num(csv, xs[i]);
        lw_csv_num(csv, ys[i]);
        lw_csv_num(csv, hs_short[i]);
        lw_csv_num(csv, hs_long[i]);
        /* random phases: the short and long waves add in variance */
        lw_csv_num(csv, hypot(hs_short[i], hs_long[i]));
        lw_csv_end_row(csv);
    }
    st = lw_csv_commit(&csv, err);
    if (st == LW_OK)
        report->probe_hs_rows = (int)n;
done:
    lw_csv_abort(&csv);
    lw_sea_components_free(&comps);
    lw_free(xs);
    lw_free(ys);
    lw_free(hs_short);
    lw_free(hs_long);
    return st;
}

/* the breakwater's coefficients of the sea state at its peak and mean direction, for the energy
 * check (the empirical formulas use H_s, T_p for every component) */
static int note_sea_state_energy(const lw_wavefield *wf, const lw_wavefield_params *p,
                                 lw_wavefield_output_report *report, lw_error *err)
{
    lw_wf_coefficients c;
    LW_TRY(lw_wavefield_coefficients(wf, 2.0 * M_PI / p->sea_state.tp,
                                     p->sea_state.direction_deg * M_PI / 180.0, p->sea_state.hs,
                                     p->sea_state.tp, 0, &c, err));
    report->flags |= c.flags;
    note_energy(report, &c);
    return LW_OK;
}

int lw_wavefield_write_all(const lw_wavefield_params *p, const char *dir,
                           lw_wavefield_output_report *report, lw_error *err)
{
    memset(report, 0, sizeof *report);
    LW_TRY(lw_wavefield_params_validate(p, err));
    LW_TRY(lw_output_dir_prepare(dir, err));
    lw_wavefield *wf;
    LW_TRY(lw_wavefield_create(&wf, &p->water, &p->breakwater, &p->coast, err));
    lw_wavefield_set_progress(wf, p->progress, p->progress_user);
    int st = LW_OK;
    if (p->has_sea_state)
        st = note_sea_state_energy(wf, p, report, err);
    if (st == LW_OK && p->regular.n_periods > 0 && p->n_probes > 0)
        st = lw_wavefield_write_probes(wf, p, dir, report, err);
    if (st == LW_OK && p->has_sea_state && p->n_probes > 0)
        st = lw_wavefield_write_probes_hs(wf, p, dir, report, err);
    if (st == LW_OK && p->has_map)
        st = lw_wavefield_write_maps(wf, p, dir, report, err);
    lw_wavefield_free(&wf);
    return st;
}
