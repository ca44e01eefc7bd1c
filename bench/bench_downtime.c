/* bench_downtime.c: wall and CPU time of `leeward downtime` on a 2,000-row synthetic scatter
 * table (2 directions x 20 H_s x 50 T_p, PM) over the seed's 36 layouts (3 L_b x 3 R_c x 4
 * shores): the transfer functions once per layout x direction (terminal.h, lw_terminal_tf),
 * then every row by quadratures; target < 60 s in all (issue 17).  Then the error of the row
 * evaluation against direct terminal runs (lw_terminal_layout) at rows between the H_s nodes
 * and away from the nodes' T_p, for the seed's default layout.
 * Usage: bench-downtime [hs_nodes (the default, 2)] [threads (2)] [quick|full] [bins]
 * ("quick": one breakwater length and one direction, 12 layouts x 1,000 rows; bins: the
 * direct runs' sea-state components, default the case's 40, to check their convergence) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "downtime.h"
#include "lw_alloc.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    p.threads = argc > 2 ? atoi(argv[2]) : 2;
    int quick = argc > 3 && !strcmp(argv[3], "quick");
    if (quick) {
        p.n_lengths = 1;
        p.lengths[0] = 800;
    }
    lw_downtime_params dp;
    lw_downtime_params_defaults(&dp);
    if (argc > 1)
        dp.hs_nodes = atoi(argv[1]);
    dp.reference_hs = 2.5;
    lw_error err;
    lw_error_clear(&err);
    if (lw_motion_criteria_from_table(lw_pianc_1995_table, "pianc", "gas_carrier", &dp.motions,
                                      &err) < 0) {
        fprintf(stderr, "bench-downtime: %s\n", err.message);
        return 1;
    }
    /* the synthetic table: a joint distribution with more mass at low H_s */
    size_t cap = 200000;
    char *text = lw_malloc(cap);
    size_t n = (size_t)snprintf(text, cap, "hs_m,tp_s,direction_deg,occurrence_hours\n");
    for (int d = 0; d < (quick ? 1 : 2); ++d)
        for (int h = 0; h < 20; ++h)
            for (int t = 0; t < 50; ++t) {
                double hs = 0.25 * (h + 1), tp = 5.0 + 0.25 * t;
                double w = exp(-hs / 0.8) * exp(-0.5 * pow((tp - 4.0 * sqrt(hs) - 6.0) / 2.0, 2));
                n += (size_t)snprintf(text + n, cap - n, "%g,%g,%g,%.6g\n", hs, tp,
                                      d ? -90.0 : -45.0, 1000.0 * w + 1e-3);
            }
    lw_climate cl;
    if (lw_climate_parse(&cl, text, n, "synthetic.csv", &err) < 0) {
        fprintf(stderr, "bench-downtime: %s\n", err.message);
        return 1;
    }
    lw_free(text);
    double t0 = now_s(), total = 0;
    clock_t cpu0 = clock();
    lw_downtime_result *r = NULL;
    if (lw_downtime_run(&p, &dp, &cl, &r, &err) < 0) {
        fprintf(stderr, "bench-downtime: %s\n", err.message);
        return 1;
    }
    total = now_s() - t0;
    double cpu = (double)(clock() - cpu0) / CLOCKS_PER_SEC;
    printf("downtime: %d climate rows x %d layouts (%d directions, %d H_s nodes, grid %d bins of "
           "%.5f Hz from %.5f Hz, %d threads)\n", cl.n_rows, r->n_layouts, r->n_directions,
           r->n_hs_nodes, r->grid_n, r->grid_df, r->grid_f_lo, p.threads);
    printf("  transfer functions: %d sets (layout x direction), %.2f s CPU (their wave "
           "fields included, hull FEM not); rows: %.2f s CPU (%.2f us per row and layout)\n",
           r->terminal_runs, r->cpu_transfer, r->cpu_rows,
           1e6 * r->cpu_rows / ((double)cl.n_rows * r->n_layouts));
    printf("  total %.2f s wall, %.2f s CPU (target < 60 s wall): %s\n", total, cpu,
           total < 60.0 ? "ok" : "SLOW");
    for (int l = 0; l < r->n_layouts; l += 4) {
        char id[96];
        lw_dt_layout_id(&r->layouts[l], id, sizeof id);
        printf("  %-18s downtime %6.2f %%\n", id, r->layouts[l].downtime_pct);
    }
    int grid_n = r->grid_n, n_hs = r->n_hs_nodes;
    double grid_f_lo = r->grid_f_lo, grid_df = r->grid_df, node_tp[LW_DT_MAX_NODES];
    memcpy(node_tp, r->node_tp[0], sizeof node_tp);
    double node_hs[LW_DT_MAX_NODES];
    memcpy(node_hs, r->nodes_hs, sizeof node_hs);
    double dir_deg = r->directions_deg[0];
    lw_downtime_result_free(&r);
    lw_climate_free(&cl);

    /* rows between the nodes against direct terminal runs, default layout L_b 800, R_c 2,
     * 1:40, the table's first direction, the same grid and H_s nodes */
    lw_terminal_params q = p;
    q.sea.spectrum = dp.spectrum;
    int direct_bins = argc > 4 ? atoi(argv[4]) : 0;
    q.sea.hs = dp.reference_hs;
    lw_terminal_hull *hull = NULL;
    lw_terminal_mooring moor;
    double K[3][3];
    lw_terminal_group *g = NULL;
    lw_terminal_tf *tf = NULL;
    if (lw_terminal_hull_create(&hull, &q, &err) < 0 ||
        lw_terminal_mooring_create(&moor, &q.ship, &q.mooring, &err) < 0 ||
        lw_terminal_mooring_stiffness(&moor, K, &err) < 0 ||
        lw_terminal_group_create(&q, hull, 800, 2, -dir_deg, grid_n, grid_f_lo, grid_df, &g, &err) < 0 ||
        lw_terminal_transfer_create(g, (const double (*)[3])K, 2, &q.shores[0], n_hs, node_hs,
                                    node_tp, &tf, &err) < 0) {
        fprintf(stderr, "bench-downtime: %s\n", err.message);
        return 1;
    }
    if (direct_bins > 0)
        q.sea.n_frequencies = direct_bins; /* the direct runs' quadrature (convergence check) */
    printf("  rows vs direct terminal runs (L_b 800 m, R_c 2 m, 1:40, direction %g deg; H_s nodes",
           dir_deg);
    for (int k = 0; k < n_hs; ++k)
        printf(" (%.3g m, %.3g s)", node_hs[k], node_tp[k]);
    printf("): 4 sqrt(m0) row / direct - 1\n  %-22s %8s %8s %8s %8s %8s %8s\n",
           "H_s m, T_p s", "surge", "sway", "heave", "roll", "pitch", "yaw");
    const double cases[][2] = {{node_hs[0], node_tp[0]}, {1.0, 7.3}, {1.6, 9.1}, {2.3, 10.6},
                               {2.6, 12.4}, {3.1, 13.7}, {3.9, 15.6}, {4.4, 11.1}};
    double *amp = lw_malloc((size_t)grid_n * sizeof *amp);
    double worst1[6] = {0}, worst[6] = {0};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        lw_sea_state sea = q.sea;
        sea.hs = cases[c][0];
        sea.tp = cases[c][1];
        int first, last;
        lw_terminal_moments m;
        lw_terminal_row w;
        q.sea.hs = sea.hs;
        q.sea.tp = sea.tp;
        if (lw_terminal_grid_amplitudes(&sea, grid_n, grid_f_lo, grid_df, amp, &first, &last, &err) < 0 ||
            lw_terminal_transfer_eval(tf, amp, first, last, sea.hs, sea.tp, &m, &err) < 0 ||
            lw_terminal_layout(&q, hull, (const double (*)[3])K, 800, 2, &q.shores[0], -dir_deg, &w,
                               NULL, &err) < 0) {
            fprintf(stderr, "bench-downtime: %s\n", err.message);
            return 1;
        }
        const double tot[6] = {w.surge_sig, w.sway_sig, w.heave_sig, w.roll_sig_deg, w.pitch_sig_deg, w.yaw_sig_deg};
        const double lf[6] = {w.surge_sig_lf, w.sway_sig_lf, w.heave_sig_lf, w.roll_sig_lf_deg, w.pitch_sig_lf_deg, w.yaw_sig_lf_deg};
        for (int part = 0; part < 3; ++part) {
            printf("  %-9s %5.2f %5.2f", part == 0 ? "total" : part == 1 ? "1st order" : "low freq",
                   sea.hs, sea.tp);
            for (int d = 0; d < 6; ++d) {
                double direct = part == 0 ? tot[d] : part == 1 ? sqrt(fmax(tot[d] * tot[d] - lf[d] * lf[d], 0)) : lf[d];
                double row = 4 * sqrt(part == 0 ? m.var1[d] + m.varlf[d] : part == 1 ? m.var1[d] : m.varlf[d]);
                double e = direct > 0 ? row / direct - 1.0 : 0.0;
                printf(" %+8.4f", e);
                if (c > 0 && part == 0)
                    worst[d] = fmax(worst[d], fabs(e));
                if (c > 0 && part == 1)
                    worst1[d] = fmax(worst1[d], fabs(e));
            }
            printf("\n");
        }
    }
    printf("  largest |error| off the nodes, total:    ");
    for (int d = 0; d < 6; ++d)
        printf(" %8.4f", worst[d]);
    printf("\n  largest |error| off the nodes, 1st order:");
    for (int d = 0; d < 6; ++d)
        printf(" %8.4f", worst1[d]);
    printf("\n");
    lw_free(amp);
    lw_terminal_transfer_free(&tf);
    lw_terminal_group_free(&g);
    lw_terminal_hull_free(&hull);
    return total < 60.0 ? 0 : 2;
}
