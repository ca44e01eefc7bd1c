/* bench_hydro.c: speed and accuracy of the FEM sweep on the wave-flume pontoon of the
 * seed paper (B = 0.4 m, T = 0.1 m, h = 2.35 m, rho 1000, g 9.81, roll about
 * (0, 0.026) m), 200 frequencies 0.2..2.0 Hz, default mesh, all cores.  Prints the time
 * split, the system size, UMFPACK's flop count per frequency and the differences from
 * the matched eigenfunction solution at a few frequencies.
 * Usage: bench-hydro [refinement level] [repeats] [solver: 0 condensed, 1 sparse UMFPACK] */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "dense.h"
#include "dispersion.h"
#include "eigen.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "mesh_gen.h"

#define N_FREQ 200

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const double B = 0.4, T = 0.1, h = 2.35, x_c = 0.0, z_c = 0.026;
    const double f_lo = 0.2, f_hi = 2.0;
    int level = argc > 1 ? atoi(argv[1]) : 0;
    int repeats = argc > 2 ? atoi(argv[2]) : 5;
    if (repeats < 1)
        repeats = 1;
    lw_dense_single_threaded_blas(); /* as the CLI: the sweep's threads are the parallelism */
    const int threads = lw_runner_cores();
    lw_fem_options opt = {.radiation = LW_RADIATION_DTN, .n_evanescent = 0, .threads = threads,
                          .solver = argc > 3 ? atoi(argv[3]) : LW_FEM_SOLVER_CONDENSED};
    lw_water water = {h, 1000.0, 9.81};
    double omega[N_FREQ];
    for (int i = 0; i < N_FREQ; ++i)
        omega[i] = 2.0 * M_PI * (f_lo + (f_hi - f_lo) * i / (N_FREQ - 1));
    lw_hydro_point *out = lw_malloc(N_FREQ * sizeof *out);
    if (!out)
        return 1;
    lw_error err;
    lw_error_clear(&err);

    double best_total = INFINITY, best_setup = 0, best_sweep = 0;
    lw_fem_plan_info best_info = {0};
    lw_fem_timing best_timing = {0};
    lw_mesh *mesh = NULL;
    lw_hydro_plan *plan = NULL;
    lw_hydro_ws *ws[LW_RUNNER_MAX_THREADS] = {0};
    for (int rep = 0; rep < repeats; ++rep) {
        double t0 = now_s();
        double k_max = lw_wavenumber(omega[N_FREQ - 1], h, water.gravity);
        lw_rect_mesh_params mp = {.breadth = B, .draft = T, .depth = h, .x_r = 0,
                                  .min_wavelength = 2.0 * M_PI / k_max, .refinement = level,
                                  .radiation = LW_RADIATION_DTN};
        if (lw_mesh_rectangle(&mesh, &mp, &err) < 0 ||
            lw_hydro_plan_create(&plan, mesh, &water, x_c, z_c, &opt, &err) < 0) {
            fprintf(stderr, "bench-hydro: %s\n", err.message);
            return 1;
        }
        /* the workspaces belong to the set-up (made once per plan, as the CLI's analysis) */
        for (int t = 0; t < threads; ++t)
            if (lw_hydro_ws_create(plan, &ws[t], &err) < 0) {
                fprintf(stderr, "bench-hydro: %s\n", err.message);
                return 1;
            }
        double t1 = now_s();
        lw_fem_timing timing = {0};
        lw_hydro_sweep_options so = {.threads = threads, .ws = ws, .timing = &timing};
        if (lw_hydro_sweep(plan, omega, N_FREQ, out, &so, &err) < 0) {
            fprintf(stderr, "bench-hydro: %s\n", err.message);
            return 1;
        }
        double t2 = now_s();
        if (t2 - t0 < best_total) {
            best_total = t2 - t0;
            best_setup = t1 - t0;
            best_sweep = t2 - t1;
            lw_hydro_plan_info_get(plan, &best_info);
            best_timing = timing;
        }
        for (int t = 0; t < threads; ++t)
            lw_hydro_ws_free(&ws[t]);
        if (rep + 1 < repeats) {
            lw_hydro_plan_free(&plan);
            lw_mesh_free(&mesh);
        }
    }
    const lw_fem_plan_info *in = &best_info;
    double flops = 0;
    for (int i = 0; i < N_FREQ; ++i)
        flops += out[i].flops;
    printf("bench-hydro: flume pontoon B %.2f m, T %.2f m, h %.2f m, %d frequencies %.1f..%.1f Hz, "
           "refinement %d, best of %d\n", B, T, h, N_FREQ, f_lo, f_hi, level, repeats);
    printf("  mesh: %d elements, unknowns %ld, nnz %ld, radiation x = %.3f .. %.3f m, "
           "DtN evanescent modes %d, threads %d\n",
           mesh->n_elems, in->unknowns, in->nnz, in->x_left, in->x_right, in->n_evanescent,
           threads);
    if (in->solver == LW_FEM_SOLVER_CONDENSED)
        printf("  solver: condensed, kept system of order %d (free-surface and radiation-boundary "
               "nodes); dense zsytrf %.3g Mflop per frequency\n", in->kept, 1e-6 * flops / N_FREQ);
    else
        printf("  solver: sparse, UMFPACK factorisation %.3g Mflop per frequency\n",
               1e-6 * flops / N_FREQ);
    printf("  wall: total %.1f ms = setup %.1f ms (meshing, assembly, symbolic) + sweep %.1f ms\n",
           1e3 * best_total, 1e3 * best_setup, 1e3 * best_sweep);
    double busy = best_timing.system + best_timing.factor + best_timing.solve + best_timing.post;
    printf("  thread time (summed over threads): system values %.1f ms, numeric factorisation %.1f ms, "
           "solves %.1f ms, post-processing %.1f ms (%.3f ms per frequency)\n",
           1e3 * best_timing.system, 1e3 * best_timing.factor, 1e3 * best_timing.solve,
           1e3 * best_timing.post, 1e3 * busy / N_FREQ);
    printf("  %s: %.1f ms %s 500 ms\n", best_total < 0.5 ? "PASS" : "FAIL", 1e3 * best_total,
           best_total < 0.5 ? "<" : ">=");

    /* accuracy against the matched eigenfunction solution at N_CHECK frequencies; each
     * quantity's error is relative to its scale, the largest |value| over the check points
     * (for mu_13, lambda_13: sqrt of the product of the diagonal scales); K_r, K_t absolute */
    enum { N_CHECK = 10 };
    lw_hydro_point ref[N_CHECK];
    int idx[N_CHECK];
    for (int c = 0; c < N_CHECK; ++c) {
        idx[c] = c * (N_FREQ - 1) / (N_CHECK - 1);
        if (lw_eigen_solve(&water, B, T, x_c, z_c, omega[idx[c]], 0, &ref[c], &err) < 0) {
            fprintf(stderr, "bench-hydro: eigen: %s\n", err.message);
            return 1;
        }
    }
    double s_mu[3] = {0}, s_la[3] = {0}, s_f[3] = {0};
    for (int c = 0; c < N_CHECK; ++c)
        for (int j = 0; j < 3; ++j) {
            s_mu[j] = fmax(s_mu[j], fabs(ref[c].added_mass[j][j]));
            s_la[j] = fmax(s_la[j], fabs(ref[c].radiation_damping[j][j]));
            s_f[j] = fmax(s_f[j], cabs(ref[c].exciting_force[j]));
        }
    printf("  vs eigen (error / scale of the quantity over the check points; Kr, Kt absolute):\n");
    printf("  %6s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n", "f_Hz", "mu11", "mu22",
           "mu33", "mu13", "lam11", "lam22", "lam33", "lam13", "F1", "F2", "F3", "Kr", "Kt");
    double worst = 0;
    for (int c = 0; c < N_CHECK; ++c) {
        const lw_hydro_point *f = &out[idx[c]], *e = &ref[c];
        double d[13];
        for (int j = 0; j < 3; ++j) {
            d[j] = fabs(f->added_mass[j][j] - e->added_mass[j][j]) / s_mu[j];
            d[4 + j] = fabs(f->radiation_damping[j][j] - e->radiation_damping[j][j]) / s_la[j];
            d[8 + j] = cabs(f->exciting_force[j] - e->exciting_force[j]) / s_f[j];
        }
        d[3] = fabs(f->added_mass[0][2] - e->added_mass[0][2]) / sqrt(s_mu[0] * s_mu[2]);
        d[7] = fabs(f->radiation_damping[0][2] - e->radiation_damping[0][2]) / sqrt(s_la[0] * s_la[2]);
        d[11] = fabs(cabs(f->reflection) - cabs(e->reflection));
        d[12] = fabs(cabs(f->transmission) - cabs(e->transmission));
        printf("  %6.3f", f->f_hz);
        for (int q = 0; q < 13; ++q) {
            printf(" %8.1e", d[q]);
            worst = fmax(worst, d[q]);
        }
        printf("\n");
    }
    printf("  largest difference %.2e\n", worst);
    lw_hydro_plan_free(&plan);
    lw_mesh_free(&mesh);
    lw_free(out);
    return 0;
}
