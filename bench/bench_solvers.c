/* bench_solvers.c: leeward-bench-solvers, sparse solvers on the FEM engine's own systems
 * (issue 7).  Systems: the flume pontoon (B 0.4, T 0.1, h 2.35 m) and the LNG carrier's
 * midship section as a rectangle (B 41.15, T 11, h 14 m), built-in mesher at refinement
 * levels giving ~2e3 .. 1.2e6 unknowns, plus mesh/ship_midsection.msh (rounded bilges);
 * each at a low, middle and high frequency.  The systems come from the engine itself
 * (lw_hydro_plan_system) and the added mass from its own post-processing
 * (lw_hydro_plan_postprocess), compared with the eigenfunction method (lw_eigen_solve).
 * Writes DIR/solvers.csv, DIR/sweep_speedup.csv, DIR/summary.txt and gnuplot PNGs.
 * Usage: leeward-bench-solvers [--quick] [-o DIR] [--matrix-market DIR] [--max-unknowns N]
 *        [--solvers a,b,...] [--list]        (see bench/README.md) */
#include <complex.h>
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "bench_backends.h"
#include "dense.h"
#include "dispersion.h"
#include "eigen.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "mesh_gen.h"
#include "mesh_gmsh.h"

#ifndef LW_SOURCE_DIR
#define LW_SOURCE_DIR "."
#endif

#define MAX_ROWS 4096
#define MAX_REPEATS 5
#define SWEEP_FREQS 24
#define SWEEP_COST_FREQS 200 /* the sweep length of the cost comparison (bench-hydro's) */
/* above this size (full mode) only the middle frequency and the solvers below are run:
 * one factorisation takes tens of seconds and the whole set would take over an hour */
#define LARGE_N 300000
static const char *large_solvers = "umfpack-reuse,umfpack-metis,mumps-sym";

typedef struct bench_case {
    const char *family; /* pontoon, ship, ship-msh */
    double breadth, draft, depth, x_c, z_c;
    double omega[3];    /* low, middle, high, rad/s */
    int refinement;
    double wavelength_factor; /* min_wavelength = factor * wavelength at omega[2] */
    const char *msh;    /* Gmsh mesh instead of the rectangle mesher */
} bench_case;

typedef struct row {
    char system[48], solver[24];
    long unknowns, nnz;
    int freq_index; /* 0 low, 1 middle, 2 high */
    double omega, analyse, factor, solve, nnz_factors, peak_mem, residual, mu_err, flops, maxrss;
    const char *mem_source;
} row;

static row rows[MAX_ROWS];
static int n_rows;
static char skipped[8192];

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double maxrss_mb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss * 1024.0 / 1e6;
}

static double heap_in_use(void)
{
    struct mallinfo2 mi = mallinfo2();
    return (double)mi.uordblks + (double)mi.hblkhd;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void note_skip(const char *system, const char *solver, const char *why)
{
    fprintf(stderr, "  skip %s on %s: %s\n", solver, system, why);
    size_t len = strlen(skipped);
    snprintf(skipped + len, sizeof skipped - len, "  %s on %s: %s\n", solver, system, why);
}

static row *new_row(const char *system, const char *solver, long n, long nnz, double omega)
{
    if (n_rows >= MAX_ROWS)
        return NULL;
    row *r = &rows[n_rows++];
    memset(r, 0, sizeof *r);
    snprintf(r->system, sizeof r->system, "%s", system);
    snprintf(r->solver, sizeof r->solver, "%s", solver);
    r->unknowns = n;
    r->nnz = nnz;
    r->omega = omega;
    r->freq_index = 1;
    r->flops = r->nnz_factors = r->peak_mem = r->residual = r->mu_err = NAN;
    return r;
}

/* Matrix Market: the lower triangle (complex symmetric) and the four loads (array). */
static int write_matrix_market(const char *dir, const char *system, double omega,
                               const bench_matrix *a, const double complex *b)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s_w%.4g.mtx", dir, system, omega);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    long nz = 0;
    for (long c = 0; c < a->n; ++c)
        for (long q = a->col_ptr[c]; q < a->col_ptr[c + 1]; ++q)
            nz += a->row_idx[q] >= c;
    fprintf(f, "%%%%MatrixMarket matrix coordinate complex symmetric\n"
               "%% leeward FEM system %s at omega = %.17g rad/s (e^{-i omega t}); lower triangle\n"
               "%ld %ld %ld\n", system, omega, a->n, a->n, nz);
    for (long c = 0; c < a->n; ++c)
        for (long q = a->col_ptr[c]; q < a->col_ptr[c + 1]; ++q)
            if (a->row_idx[q] >= c)
                fprintf(f, "%ld %ld %.17g %.17g\n", a->row_idx[q] + 1, c + 1, creal(a->values[q]),
                        cimag(a->values[q]));
    int bad = fclose(f) != 0;
    snprintf(path, sizeof path, "%s/%s_w%.4g_rhs.mtx", dir, system, omega);
    f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "%%%%MatrixMarket matrix array complex general\n"
               "%% columns: sway, heave, roll loads, diffraction load\n%ld 4\n", a->n);
    for (size_t i = 0; i < 4 * (size_t)a->n; ++i)
        fprintf(f, "%.17g %.17g\n", creal(b[i]), cimag(b[i]));
    bad |= fclose(f) != 0;
    return bad ? -1 : 0;
}

static int solver_selected(const char *list, const char *name)
{
    if (!list)
        return 1;
    size_t len = strlen(name);
    for (const char *p = list; (p = strstr(p, name)); p += len)
        if ((p == list || p[-1] == ',') && (p[len] == ',' || p[len] == 0))
            return 1;
    return 0;
}

static double mu22_error(const lw_hydro_point *got, const lw_hydro_point *ref, int have_ref)
{
    if (!have_ref)
        return NAN;
    return fabs(got->added_mass[1][1] - ref->added_mass[1][1]) / fabs(ref->added_mass[1][1]);
}

/* The engine's default (condensed) path on this mesh: setup as analyse_s. */
static void run_condensed(const char *system, const lw_mesh *mesh, const lw_water *water,
                          const bench_case *bc, const lw_hydro_point *ref, int have_ref, int repeats,
                          long nnz)
{
    lw_error err;
    lw_error_clear(&err);
    lw_fem_options opt = {.radiation = LW_RADIATION_DTN, .threads = 1,
                          .solver = LW_FEM_SOLVER_CONDENSED};
    lw_hydro_plan *plan = NULL;
    lw_hydro_ws *ws = NULL;
    double heap0 = heap_in_use(), t0 = now_s();
    if (lw_hydro_plan_create(&plan, mesh, water, bc->x_c, bc->z_c, &opt, &err) < 0 ||
        lw_hydro_ws_create(plan, &ws, &err) < 0) {
        note_skip(system, "condensed", err.message);
        lw_hydro_plan_free(&plan);
        return;
    }
    double setup = now_s() - t0, held = (heap_in_use() - heap0) / 1e6;
    lw_fem_plan_info info;
    lw_hydro_plan_info_get(plan, &info);
    for (int f = 0; f < 3; ++f) {
        double tf[MAX_REPEATS], ts[MAX_REPEATS];
        lw_hydro_point out;
        for (int r = 0; r < repeats; ++r) {
            lw_hydro_ws_reset_timing(ws);
            if (lw_hydro_execute(plan, ws, bc->omega[f], &out, &err) < 0) {
                note_skip(system, "condensed", err.message);
                lw_hydro_ws_free(&ws);
                lw_hydro_plan_free(&plan);
                return;
            }
            lw_fem_timing tm;
            lw_hydro_ws_timing(ws, &tm);
            tf[r] = tm.factor;
            ts[r] = tm.solve;
        }
        row *rw = new_row(system, "condensed", mesh->n_nodes, nnz, bc->omega[f]);
        if (!rw)
            break;
        rw->freq_index = f;
        rw->analyse = setup;
        rw->factor = median(tf, repeats);
        rw->solve = median(ts, repeats);
        rw->flops = out.flops;
        rw->nnz_factors = (double)info.kept * info.kept;
        rw->peak_mem = held;
        rw->mem_source = "mallinfo2 heap held by the plan";
        rw->residual = out.solver_residual; /* of the kept (condensed) system */
        rw->mu_err = mu22_error(&out, &ref[f], have_ref);
        rw->maxrss = maxrss_mb();
    }
    lw_hydro_ws_free(&ws);
    lw_hydro_plan_free(&plan);
}

/* Parallel speedup of the sweep: threads 1 vs 2 on the same plan type. */
static FILE *speedup_csv;
static char speedup_text[4096];

static void run_sweep_speedup(const char *system, const lw_mesh *mesh, const lw_water *water,
                              const bench_case *bc, int solver)
{
    double omega[SWEEP_FREQS];
    for (int i = 0; i < SWEEP_FREQS; ++i)
        omega[i] = bc->omega[0] + (bc->omega[2] - bc->omega[0]) * i / (SWEEP_FREQS - 1);
    lw_hydro_point out[SWEEP_FREQS];
    double wall[2] = {NAN, NAN};
    lw_error err;
    lw_error_clear(&err);
    for (int t = 1; t <= 2; ++t) {
        lw_fem_options opt = {.radiation = LW_RADIATION_DTN, .threads = t, .solver = solver};
        lw_hydro_plan *plan = NULL;
        if (lw_hydro_plan_create(&plan, mesh, water, bc->x_c, bc->z_c, &opt, &err) < 0) {
            note_skip(system, "sweep", err.message);
            return;
        }
        double t0 = now_s();
        lw_hydro_sweep_options so = {.threads = t};
        int st = lw_hydro_sweep(plan, omega, SWEEP_FREQS, out, &so, &err);
        wall[t - 1] = now_s() - t0;
        lw_hydro_plan_free(&plan);
        if (st < 0) {
            note_skip(system, "sweep", err.message);
            return;
        }
    }
    const char *name = solver == LW_FEM_SOLVER_SPARSE ? "sparse" : "condensed";
    fprintf(speedup_csv, "%s,%d,%s,%d,%.6g,%.6g,%.4g\n", system, mesh->n_nodes, name, SWEEP_FREQS,
            wall[0], wall[1], wall[0] / wall[1]);
    fflush(speedup_csv);
    size_t len = strlen(speedup_text);
    snprintf(speedup_text + len, sizeof speedup_text - len,
             "  %-18s n %7d %-9s %d freqs: 1 thread %.3f s, 2 threads %.3f s, speedup %.2f\n",
             system, mesh->n_nodes, name, SWEEP_FREQS, wall[0], wall[1], wall[0] / wall[1]);
}

static int make_mesh(const bench_case *bc, lw_mesh **mesh, lw_error *err)
{
    if (bc->msh) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", LW_SOURCE_DIR, bc->msh);
        return lw_mesh_read_gmsh(mesh, path, bc->depth, err);
    }
    double k_max = lw_wavenumber(bc->omega[2], bc->depth, 9.81);
    lw_rect_mesh_params mp = {.breadth = bc->breadth, .draft = bc->draft, .depth = bc->depth,
                              .min_wavelength = bc->wavelength_factor * 2.0 * M_PI / k_max,
                              .refinement = bc->refinement, .radiation = LW_RADIATION_DTN};
    return lw_mesh_rectangle(mesh, &mp, err);
}

typedef struct run_opts {
    int quick, repeats;
    long max_unknowns, dense_limit, condensed_limit, sweep_limit;
    const char *solvers, *mm_dir;
} run_opts;

static void run_case(const bench_case *bc, const run_opts *ro)
{
    lw_error err;
    lw_error_clear(&err);
    char system[48];
    if (bc->msh)
        snprintf(system, sizeof system, "%s", bc->family);
    else if (bc->wavelength_factor != 1.0)
        snprintf(system, sizeof system, "%s-r%dw%.2g", bc->family, bc->refinement, bc->wavelength_factor);
    else
        snprintf(system, sizeof system, "%s-r%d", bc->family, bc->refinement);
    lw_mesh *mesh = NULL;
    if (make_mesh(bc, &mesh, &err) < 0) {
        note_skip(system, "all", err.message);
        return;
    }
    if (mesh->n_nodes > ro->max_unknowns) {
        char why[96];
        snprintf(why, sizeof why, "%d unknowns > --max-unknowns %ld", mesh->n_nodes, ro->max_unknowns);
        note_skip(system, "all", why);
        lw_mesh_free(&mesh);
        return;
    }
    lw_water water = {bc->depth, 1025.0, 9.81};
    if (!strcmp(bc->family, "pontoon"))
        water.density = 1000.0;
    lw_fem_options opt = {.radiation = LW_RADIATION_DTN, .threads = 1, .solver = LW_FEM_SOLVER_SPARSE};
    lw_hydro_plan *plan = NULL;
    if (lw_hydro_plan_create(&plan, mesh, &water, bc->x_c, bc->z_c, &opt, &err) < 0) {
        note_skip(system, "all", err.message);
        lw_mesh_free(&mesh);
        return;
    }
    bench_matrix a;
    lw_hydro_plan_pattern(plan, &a.n, &a.nnz, &a.col_ptr, &a.row_idx, &err);
    fprintf(stderr, "%s: %ld unknowns, %ld stored entries (rss %.0f MB)\n", system, a.n, a.nnz,
            maxrss_mb());
    double complex *values = lw_malloc((size_t)a.nnz * 3 * sizeof *values);
    double complex *rhs = lw_malloc(12 * (size_t)a.n * sizeof *rhs);
    double complex *x = lw_malloc(4 * (size_t)a.n * sizeof *x);
    lw_hydro_point ref[3];
    int have_ref = !bc->msh;
    if (!values || !rhs || !x) {
        note_skip(system, "all", "out of memory for the system arrays");
        goto done;
    }
    for (int f = 0; f < 3; ++f) {
        if (lw_hydro_plan_system(plan, bc->omega[f], values + (size_t)f * a.nnz, rhs + 4 * (size_t)f * a.n,
                                 &err) < 0) {
            note_skip(system, "all", err.message);
            goto done;
        }
        if (have_ref && lw_eigen_solve(&water, bc->breadth, bc->draft, bc->x_c, bc->z_c, bc->omega[f], 0,
                                       &ref[f], &err) < 0) {
            fprintf(stderr, "  eigen reference failed (%s): no added-mass error\n", err.message);
            have_ref = 0;
        }
        if (ro->mm_dir) {
            a.values = values + (size_t)f * a.nnz;
            if (write_matrix_market(ro->mm_dir, system, bc->omega[f], &a, rhs + 4 * (size_t)f * a.n) < 0)
                fprintf(stderr, "  cannot write Matrix Market files in %s\n", ro->mm_dir);
        }
    }
    const int repeats = a.n > 200000 ? 1 : ro->repeats;
    const int large = a.n > LARGE_N, f_first = large ? 1 : 0, f_last = large ? 1 : 2;

    if (solver_selected(ro->solvers, "condensed")) {
        if (a.n <= ro->condensed_limit)
            run_condensed(system, mesh, &water, bc, ref, have_ref, repeats, a.nnz);
        else {
            char why[128];
            snprintf(why, sizeof why, "n = %ld > %ld (setup condenses with one sparse solve per kept node)",
                     a.n, ro->condensed_limit);
            note_skip(system, "condensed", why);
        }
    }
    for (int s = 0; s < bench_n_backends; ++s) {
        const bench_backend *be = &bench_backends[s];
        if (!solver_selected(ro->solvers, be->name))
            continue;
        a.values = values;
        const char *why = be->refuse(&a, ro->dense_limit);
        if (!why && large && !solver_selected(large_solvers, be->name))
            why = "n > 300000: only umfpack-reuse, umfpack-metis, mumps-sym at the middle frequency "
                  "(the full set would take over an hour)";
        if (why) {
            note_skip(system, be->name, why);
            continue;
        }
        void *ctx = NULL;
        char msg[256] = "";
        double t_analyse = NAN;
        int failed = 0;
        for (int f = f_first; f <= f_last && !failed; ++f) {
            a.values = values + (size_t)f * a.nnz;
            const double complex *b = rhs + 4 * (size_t)f * a.n;
            if (f == f_first || be->reanalyse) {
                double ta[MAX_REPEATS];
                int na = be->reanalyse ? repeats : 1;
                for (int r = 0; r < na && !failed; ++r) {
                    if (ctx)
                        be->destroy(&ctx);
                    double t0 = now_s();
                    failed = be->analyse(&ctx, &a, msg, sizeof msg) < 0;
                    ta[r] = now_s() - t0;
                }
                if (!failed)
                    t_analyse = median(ta, na);
            }
            double tf[MAX_REPEATS], ts[MAX_REPEATS];
            for (int r = 0; r < repeats && !failed; ++r) {
                double t0 = now_s();
                failed = be->factor(ctx, &a, msg, sizeof msg) < 0;
                double t1 = now_s();
                failed = failed || be->solve(ctx, &a, b, x, msg, sizeof msg) < 0;
                tf[r] = t1 - t0;
                ts[r] = now_s() - t1;
            }
            if (failed)
                break;
            row *rw = new_row(system, be->name, a.n, a.nnz, bc->omega[f]);
            if (!rw)
                break;
            rw->freq_index = f;
            rw->analyse = t_analyse;
            rw->factor = median(tf, repeats);
            rw->solve = median(ts, repeats);
            bench_stats st = {NAN, NAN, NAN, "", ""};
            be->stats(ctx, &st);
            rw->flops = st.flops;
            rw->nnz_factors = st.nnz_factors;
            rw->peak_mem = st.peak_mem_mb;
            rw->mem_source = st.mem_source;
            rw->residual = bench_residual(&a, x, b);
            lw_hydro_point got;
            if (lw_hydro_plan_postprocess(plan, bc->omega[f], x, &got, &err) == 0)
                rw->mu_err = mu22_error(&got, &ref[f], have_ref);
            rw->maxrss = maxrss_mb();
        }
        if (failed)
            note_skip(system, be->name, msg);
        if (ctx)
            be->destroy(&ctx);
    }
    /* progress line: the engine's path per frequency */
    for (int i = n_rows - 1; i >= 0 && !strcmp(rows[i].system, system); --i)
        if (!strcmp(rows[i].solver, "umfpack-reuse") || !strcmp(rows[i].solver, "condensed"))
            if (rows[i].omega == bc->omega[1])
                fprintf(stderr, "  %-16s factor %.4f s solve %.4f s mu22 err %.2e\n", rows[i].solver,
                        rows[i].factor, rows[i].solve, rows[i].mu_err);
    if (a.n <= ro->sweep_limit) {
        run_sweep_speedup(system, mesh, &water, bc, LW_FEM_SOLVER_SPARSE);
        if (a.n <= ro->condensed_limit / 2)
            run_sweep_speedup(system, mesh, &water, bc, LW_FEM_SOLVER_CONDENSED);
    }
done:
    lw_free(values);
    lw_free(rhs);
    lw_free(x);
    lw_hydro_plan_free(&plan);
    lw_mesh_free(&mesh);
}

/* ---------------------------------------------------------------- reporting */

static const char *family_of(const char *system, char *buf, size_t size)
{
    size_t k = 0;
    for (; k + 1 < size && system[k]; ++k)
        buf[k] = system[k];
    buf[k] = 0;
    char *dash = strstr(buf, "-r");
    if (dash)
        *dash = 0;
    return buf;
}

/* per-frequency cost of a row: factor + solve (+ analyse when it is redone per frequency) */
static double per_frequency(const row *r)
{
    return r->factor + r->solve + (!strcmp(r->solver, "umfpack-reanalyse") ? r->analyse : 0);
}

/* cost of a sweep of SWEEP_COST_FREQS frequencies: one analysis/setup + per frequency */
static double sweep_cost(const row *r)
{
    double once = !strcmp(r->solver, "umfpack-reanalyse") ? 0 : r->analyse;
    return once + SWEEP_COST_FREQS * per_frequency(r);
}

/* least-squares slope of log y against log x */
static double fit_exponent(const double *xs, const double *ys, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int i = 0; i < n; ++i) {
        if (!(xs[i] > 0) || !(ys[i] > 0))
            continue;
        double lx = log(xs[i]), ly = log(ys[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++m;
    }
    if (m < 2)
        return NAN;
    double d = m * sxx - sx * sx;
    return d > 0 ? (m * sxy - sx * sy) / d : NAN;
}

/* the middle frequency's rows of one family and solver, by size */
static int series(const char *family, const char *solver, double *n, double *t, double *mem,
                  double *sweep, int cap)
{
    int k = 0;
    char fb[48];
    for (int i = 0; i < n_rows && k < cap; ++i) {
        const row *r = &rows[i];
        if (strcmp(family_of(r->system, fb, sizeof fb), family) || strcmp(r->solver, solver))
            continue;
        if (r->freq_index != 1) /* the middle frequency */
            continue;
        n[k] = (double)r->unknowns;
        t[k] = per_frequency(r);
        mem[k] = r->peak_mem;
        sweep[k] = sweep_cost(r);
        ++k;
    }
    return k;
}

static const char *solver_names[] = {"condensed", "umfpack-reuse", "umfpack-reanalyse", "umfpack-amd",
                                     "umfpack-colamd", "umfpack-metis", "umfpack-norefine", "klu",
                                     "lapack-banded", "lapack-dense", "mumps-sym"};
#define N_SOLVER_NAMES ((int)(sizeof solver_names / sizeof solver_names[0]))

static void write_plots(const char *dir, FILE *summary)
{
    static const char *families[] = {"pontoon", "ship"};
    char path[1024];
    snprintf(path, sizeof path, "%s/plot_data", dir);
    mkdir(path, 0755);
    snprintf(path, sizeof path, "%s/solvers.gp", dir);
    FILE *gp = fopen(path, "w");
    if (!gp)
        return;
    fprintf(gp, "# gnuplot script written by leeward-bench-solvers\nset terminal pngcairo size 1000,700\n"
                "set logscale xy\nset grid\nset key outside right\nset xlabel 'unknowns n'\n");
    fprintf(summary, "\nFitted exponents (least squares of log y on log n, middle frequency):\n");
    for (int fam = 0; fam < 2; ++fam) {
        for (int what = 0; what < 2; ++what) {
            fprintf(gp, "set output '%s/%s_%s.png'\n", dir, what ? "memory" : "time", families[fam]);
            fprintf(gp, "set title '%s: %s against unknowns (middle frequency)'\n", families[fam],
                    what ? "peak memory of the factorisation" : "time per frequency (factor + 4 solves)");
            fprintf(gp, "set ylabel '%s'\n", what ? "MB" : "s");
            int first = 1;
            for (int s = 0; s < N_SOLVER_NAMES; ++s) {
                double n[64], t[64], mem[64], sw[64];
                int k = series(families[fam], solver_names[s], n, t, mem, sw, 64);
                if (k < 1)
                    continue;
                double e = fit_exponent(n, what ? mem : t, k);
                if (what == 0) {
                    char dat[1024];
                    snprintf(dat, sizeof dat, "%s/plot_data/%s__%s.dat", dir, families[fam], solver_names[s]);
                    FILE *d = fopen(dat, "w");
                    if (!d)
                        continue;
                    fprintf(d, "# unknowns per_frequency_s peak_mem_mb sweep%d_s\n", SWEEP_COST_FREQS);
                    for (int i = 0; i < k; ++i)
                        fprintf(d, "%g %g %g %g\n", n[i], t[i], mem[i], sw[i]);
                    fclose(d);
                    fprintf(summary, "  %-8s %-18s time ~ n^%.2f, memory ~ n^%.2f (%d sizes, n %.0f..%.0f)\n",
                            families[fam], solver_names[s], e, fit_exponent(n, mem, k), k, n[0], n[k - 1]);
                }
                char title[64];
                if (isfinite(e))
                    snprintf(title, sizeof title, "%s (n^{%.2f})", solver_names[s], e);
                else /* one size: no exponent */
                    snprintf(title, sizeof title, "%s", solver_names[s]);
                fprintf(gp, "%s '%s/plot_data/%s__%s.dat' using 1:%d with linespoints lc %d pt %d "
                        "title '%s'", first ? "plot" : ", \\\n    ", dir, families[fam],
                        solver_names[s], what ? 3 : 2, s + 1, s + 1, title);
                first = 0;
            }
            fprintf(gp, first ? "\n" : "\n");
            if (first) /* nothing to plot */
                fprintf(gp, "unset output\n");
        }
    }
    fclose(gp);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "gnuplot '%s/solvers.gp' 2>'%s/gnuplot.log'", dir, dir);
    if (system(cmd) != 0)
        fprintf(stderr, "gnuplot failed or is missing (see %s/gnuplot.log): no PNG plots\n", dir);
}

static void write_summary(const char *dir, const run_opts *ro, double elapsed)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/summary.txt", dir);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        return;
    }
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    double mem_gb = (double)sysconf(_SC_PHYS_PAGES) * sysconf(_SC_PAGESIZE) / 1073741824.0;
    fprintf(f, "leeward-bench-solvers %s mode: %ld cores, %.1f GiB, %.0f s, repeats %d (median)\n",
            ro->quick ? "quick" : "full", ncpu, mem_gb, elapsed, ro->repeats);
    fprintf(f, "\nFastest solver per system (middle frequency): per frequency (factor + 4 solves), "
               "and for a %d-frequency sweep (analysis/setup once + per frequency)\n", SWEEP_COST_FREQS);
    for (int i = 0; i < n_rows;) {
        int j = i;
        const row *best = NULL, *best_sweep = NULL;
        const char *sys = rows[i].system;
        /* rows of one system are contiguous; pick the middle frequency of each solver */
        for (; j < n_rows && !strcmp(rows[j].system, sys); ++j) {
            if (rows[j].freq_index != 1)
                continue;
            if (!best || per_frequency(&rows[j]) < per_frequency(best))
                best = &rows[j];
            if (!best_sweep || sweep_cost(&rows[j]) < sweep_cost(best_sweep))
                best_sweep = &rows[j];
        }
        if (best)
            fprintf(f, "  %-18s n %8ld: per frequency %-17s %.4g s; sweep %-17s %.4g s\n", sys,
                    rows[i].unknowns, best->solver, per_frequency(best), best_sweep->solver,
                    sweep_cost(best_sweep));
        i = j;
    }
    /* crossover of the engine's two paths */
    fprintf(f, "\nCrossover condensed (engine default) vs umfpack-reuse (engine's sparse path), "
               "%d-frequency sweep cost:\n", SWEEP_COST_FREQS);
    static const char *families[] = {"pontoon", "ship"};
    for (int fam = 0; fam < 2; ++fam) {
        double nc[64], tc[64], mc[64], sc[64], nu[64], tu[64], mu[64], su[64];
        int kc = series(families[fam], "condensed", nc, tc, mc, sc, 64);
        int ku = series(families[fam], "umfpack-reuse", nu, tu, mu, su, 64);
        int found = 0;
        double prev_ratio = NAN, prev_n = NAN;
        for (int i = 0; i < kc; ++i)
            for (int j = 0; j < ku; ++j)
                if (nc[i] == nu[j]) {
                    double ratio = sc[i] / su[j];
                    fprintf(f, "  %-8s n %8.0f: condensed %.4g s (setup %s), sparse %.4g s -> %s\n",
                            families[fam], nc[i], sc[i], "included", su[j],
                            ratio < 1 ? "condensed" : "sparse");
                    if (isfinite(prev_ratio) && (prev_ratio - 1) * (ratio - 1) < 0) {
                        double t = log(prev_ratio) / (log(prev_ratio) - log(ratio));
                        fprintf(f, "  %-8s crossover at n ~ %.0f\n", families[fam],
                                exp(log(prev_n) + t * (log(nc[i]) - log(prev_n))));
                        found = 1;
                    }
                    prev_ratio = ratio;
                    prev_n = nc[i];
                }
        if (!found)
            fprintf(f, "  %-8s no crossover in the sizes measured\n", families[fam]);
    }
    write_plots(dir, f);
    fprintf(f, "\nSweep parallel speedup (lw_hydro_sweep, threads 1 vs 2, %d frequencies):\n%s",
            SWEEP_FREQS, speedup_text[0] ? speedup_text : "  (none measured)\n");
    fprintf(f, "\nSkipped:\n%s", skipped[0] ? skipped : "  nothing\n");
    fclose(f);
}

static int write_csv(const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/solvers.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "system,unknowns,solver,analyse_s,factor_s,solve_s,nnz_factors,peak_mem_mb,residual,"
               "added_mass_rel_err,omega,f_hz,nnz,flops,per_frequency_s,sweep%d_s,maxrss_mb,mem_source\n",
            SWEEP_COST_FREQS);
    for (int i = 0; i < n_rows; ++i) {
        const row *r = &rows[i];
        fprintf(f, "%s,%ld,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.3e,%.3e,%.6g,%.6g,%ld,%.6g,%.6g,%.6g,%.1f,%s\n",
                r->system, r->unknowns, r->solver, r->analyse, r->factor, r->solve, r->nnz_factors,
                r->peak_mem, r->residual, r->mu_err, r->omega, r->omega / (2 * M_PI), r->nnz, r->flops,
                per_frequency(r), sweep_cost(r), r->maxrss, r->mem_source ? r->mem_source : "");
    }
    return fclose(f) != 0 ? -1 : 0;
}

static int mkdir_p(const char *dir)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; ++p)
        if (*p == '/') {
            *p = 0;
            mkdir(buf, 0755);
            *p = '/';
        }
    mkdir(buf, 0755);
    struct stat sb;
    return stat(buf, &sb) == 0 && S_ISDIR(sb.st_mode) ? 0 : -1;
}

static void usage(FILE *to)
{
    fprintf(to, "usage: leeward-bench-solvers [--quick] [-o DIR] [--matrix-market DIR] "
                "[--max-unknowns N] [--solvers a,b,...] [--repeats R] [--list]\n"
                "  --quick  ~1e3..1e4 unknowns, under one minute; default: the full range up to "
                "~1.2e6 unknowns (many minutes)\n");
}

int main(int argc, char **argv)
{
    lw_dense_single_threaded_blas(); /* as the CLI (the plan no longer sets it) */
    bench_backends_init(&argc, &argv);
    run_opts ro = {.quick = 0, .repeats = 3, .max_unknowns = 2000000, .solvers = NULL, .mm_dir = NULL};
    const char *out_dir = "bench-solvers-out";
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--quick"))
            ro.quick = 1;
        else if (!strcmp(argv[i], "-o") && i + 1 < argc)
            out_dir = argv[++i];
        else if (!strcmp(argv[i], "--matrix-market") && i + 1 < argc)
            ro.mm_dir = argv[++i];
        else if (!strcmp(argv[i], "--max-unknowns") && i + 1 < argc)
            ro.max_unknowns = atol(argv[++i]);
        else if (!strcmp(argv[i], "--solvers") && i + 1 < argc)
            ro.solvers = argv[++i];
        else if (!strcmp(argv[i], "--repeats") && i + 1 < argc)
            ro.repeats = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--list")) {
            printf("%-18s %s\n", "condensed", "the engine's default path: interior condensed once "
                   "(setup = analyse_s), dense zsytrf per frequency");
            bench_matrix none = {0, 0, NULL, NULL, NULL};
            for (int s = 0; s < bench_n_backends; ++s) {
                const char *why = bench_backends[s].refuse(&none, 1);
                printf("%-18s %s%s%s\n", bench_backends[s].name, bench_backends[s].about,
                       why ? "  [" : "", why ? why : "");
            }
            bench_backends_finish();
            return 0;
        } else {
            usage(!strcmp(argv[i], "--help") ? stdout : stderr);
            bench_backends_finish();
            return strcmp(argv[i], "--help") ? 2 : 0;
        }
    }
    if (ro.repeats < 1 || ro.repeats > MAX_REPEATS) {
        fprintf(stderr, "leeward-bench-solvers: --repeats %d (must be 1..%d)\n", ro.repeats, MAX_REPEATS);
        return 2;
    }
    if (mkdir_p(out_dir) < 0 || (ro.mm_dir && mkdir_p(ro.mm_dir) < 0)) {
        fprintf(stderr, "leeward-bench-solvers: cannot create the output directory\n");
        return 1;
    }
    ro.dense_limit = ro.quick ? 2000 : 4000;
    ro.condensed_limit = ro.quick ? 10000 : 250000;
    ro.sweep_limit = ro.quick ? 5000 : 70000;
    /* pontoon: 0.25 / 0.8 / 2.0 Hz (bench-hydro's band); ship: 0.2 / 0.6 / 1.2 rad/s
     * (kh 0.24 / 0.8 / 2.5 in 14 m: swell to wind sea for the 41 m beam) */
    const bench_case pontoon = {"pontoon", 0.4, 0.1, 2.35, 0.0, 0.026,
                                {2 * M_PI * 0.25, 2 * M_PI * 0.8, 2 * M_PI * 2.0}, 0, 1.0, NULL};
    const bench_case ship = {"ship", 41.15, 11.0, 14.0, 0.0, 0.0, {0.2, 0.6, 1.2}, 0, 1.0, NULL};
    bench_case cases[24];
    int nc = 0;
    int max_level = ro.quick ? 2 : 6;
    for (int level = 0; level <= max_level; ++level) {
        cases[nc] = pontoon;
        cases[nc++].refinement = level;
        cases[nc] = ship;
        cases[nc++].refinement = level;
    }
    if (!ro.quick) {
        cases[nc] = pontoon; /* past 1e6 unknowns: level 6 with a shorter design wavelength */
        cases[nc].refinement = 6;
        cases[nc++].wavelength_factor = 0.75;
        cases[nc] = ship;
        cases[nc].family = "ship-msh";
        cases[nc++].msh = "mesh/ship_midsection.msh";
    }
    double t0 = now_s();
    char path[1024];
    snprintf(path, sizeof path, "%s/sweep_speedup.csv", out_dir);
    speedup_csv = fopen(path, "w");
    if (!speedup_csv) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    fprintf(speedup_csv, "system,unknowns,solver,frequencies,threads1_s,threads2_s,speedup\n");
    for (int c = 0; c < nc; ++c) {
        run_case(&cases[c], &ro);
        write_csv(out_dir); /* after every system: a long run leaves usable partial output */
    }
    fclose(speedup_csv);
    if (write_csv(out_dir) < 0) {
        fprintf(stderr, "cannot write %s/solvers.csv\n", out_dir);
        return 1;
    }
    write_summary(out_dir, &ro, now_s() - t0);
    fprintf(stderr, "wrote %s/solvers.csv (%d rows), summary.txt, sweep_speedup.csv, plots in %.1f s\n",
            out_dir, n_rows, now_s() - t0);
    bench_backends_finish();
    return 0;
}
