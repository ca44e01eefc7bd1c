/* test_default_run_accuracy.c: the statistics of the default run (the built-in flume C2 case,
 * Bretschneider H_s 0.045 m, f_p 0.72 Hz) after the perf work, against independent references:
 *  - the significant values against the same integration refined to rel_tol 1e-9 (the
 *    quadrature now starts from at most LW_RESPONSE_MAX_START = 16 points of the 200-point
 *    grid instead of all of them): within 1e-6;
 *  - each response's peak period against a direct search of the response spectrum written
 *    here (|H_r|^2 S scanned over +-1 % of the reported peak, then golden section to 1e-8,
 *    with the run's own hydrodynamics): within 1e-4 (the estimate is the parabola through the
 *    quadrature's samples: 9e-5 for the broad heave peak, 5e-6 with the old 200 seeds);
 *  - the spectrum integration takes fewer than 1500 hydrodynamic evaluations (3148 when it
 *    started from every grid point), so the speed-up is checked by its count, not a clock. */
#include <string.h>

#include "analysis.h"
#include "case.h"
#include "dense.h"
#include "harness.h"
#include "lw_alloc.h"
#include "motion_run.h"
#include "response.h"

/* |H_r|^2 S of response q at omega, as the integrator defines it (response.h) */
static double response_density(lw_motion_run *r, const lw_spectrum *sp, int q, double omega)
{
    lw_error err = {0};
    lw_hydro_point hp;
    lw_motion_point mp;
    if (lw_analysis_eval_fn(r->analysis)(lw_analysis_eval_ctx(r->analysis), omega, &hp, &err) ||
        lw_motion_solve(r->system, &hp, &mp, &err))
        return NAN;
    double s = lw_spectrum_density_omega(sp, omega), h;
    switch (q) {
    case LW_RESPONSE_SWAY: h = mp.rao[0]; break;
    case LW_RESPONSE_HEAVE: h = mp.rao[1]; break;
    case LW_RESPONSE_ROLL: h = cabs(mp.xi[2]) * 180.0 / M_PI; break;
    case LW_RESPONSE_TRANSMITTED: h = mp.kt; break;
    default: h = cabs(mp.tension[q - LW_RESPONSE_FIRST_LINE]); break;
    }
    return h * h * s;
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice (the CLI's main makes it): threaded sweeps */
    lw_error err = {0};
    lw_case c;
    memset(&c, 0, sizeof c);
    if (lw_case_builtin_flume(&c, &err) != 0) {
        printf("builtin case: %s\n", err.message);
        return 1;
    }
    lw_motion_run r;
    int st = lw_motion_run_compute(&c, 1, &r, &err);
    CHECK("default run", st == LW_OK && r.response);
    if (st != LW_OK || !r.response) {
        printf("%s\n", err.message);
        return lw_test_finish("test_default_run_accuracy");
    }
    const lw_response_result *got = r.response;
    printf("spectrum integration: %ld evaluations, %d subintervals\n", got->n_evaluations,
           got->n_intervals);
    CHECK("fewer than 1500 evaluations (3148 from every grid point)",
          got->n_evaluations < 1500);
    /* the offset pass starts its integration from the rest pass's partition (src/pipeline/motion_run.c,
     * warm_breaks): 1,557 solves in all, 1,887 from a cold start; the refined reference below
     * is a cold start, so it also checks that the warm start changes nothing beyond 1e-6 */
    printf("hydrodynamic solves in the whole run: %ld\n", lw_analysis_solved(r.analysis));
    CHECK("the offset pass starts from the rest pass's partition (fewer than 1700 solves)",
          r.warm_breaks != NULL && lw_analysis_solved(r.analysis) < 1700);

    /* the refined reference: the run's own options, rel_tol 1e-9 */
    lw_spectrum sp;
    lw_spectrum_bretschneider(&sp, c.sea_state.hs, c.sea_state.fp_hz, &err);
    double *grid = lw_malloc((size_t)r.n * sizeof *grid), breaks[3];
    int n_break = 0;
    for (int i = 0; i < r.n; ++i)
        grid[i] = r.hydro[i].omega;
    for (int m = 0; m < 3; ++m)
        if (r.modes.mode[m].omega > 0)
            breaks[n_break++] = r.modes.mode[m].omega;
    lw_response_options opt;
    lw_response_options_default(&opt);
    opt.start_omegas = grid;
    opt.n_start = r.n;
    opt.break_omegas = breaks;
    opt.n_break = n_break;
    opt.omega_valid_max = lw_analysis_max_omega(r.analysis);
    opt.batch = lw_analysis_batch_fn(r.analysis);
    opt.batch_ctx = lw_analysis_eval_ctx(r.analysis);
    opt.rel_tol = 1e-9;
    lw_response_result *ref = NULL;
    st = lw_response_compute(&ref, r.system, &sp, lw_analysis_eval_fn(r.analysis),
                             lw_analysis_eval_ctx(r.analysis), &opt, &err);
    CHECK("refined reference", st == LW_OK);
    for (int q = 0; st == LW_OK && q < got->n_responses; ++q) {
        printf("%-18s significant %.10g (refined %.10g, %.1e)  peak period %.8g s\n",
               got->name[q], got->significant[q], ref->significant[q],
               got->significant[q] / ref->significant[q] - 1, got->peak_period_s[q]);
        char what[96];
        snprintf(what, sizeof what, "%s significant = refined within 1e-6", got->name[q]);
        CHECK_CLOSE(what, got->significant[q], ref->significant[q], 1e-6, 0);
        /* the peak by direct search around the reported one */
        double w0 = 2 * M_PI / got->peak_period_s[q], best = -1, best_w = w0;
        for (int k = -20; k <= 20; ++k) { /* a scan of +-1 %, then golden section */
            double w = w0 * (1 + 5e-4 * k), v = response_density(&r, &sp, q, w);
            if (v > best) {
                best = v;
                best_w = w;
            }
        }
        CHECK("the peak is inside the search", fabs(best_w / w0 - 1) < 0.0099);
        double a = best_w - 5e-4 * w0, b = best_w + 5e-4 * w0, g = 0.5 * (sqrt(5.0) - 1);
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        double f1 = response_density(&r, &sp, q, x1), f2 = response_density(&r, &sp, q, x2);
        while (b - a > 1e-8 * w0) {
            if (f1 > f2) {
                b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a);
                f1 = response_density(&r, &sp, q, x1);
            } else {
                a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a);
                f2 = response_density(&r, &sp, q, x2);
            }
        }
        best_w = 0.5 * (a + b);
        snprintf(what, sizeof what, "%s peak period = direct search within 1e-4", got->name[q]);
        CHECK_CLOSE(what, got->peak_period_s[q], 2 * M_PI / best_w, 1e-4, 0);
        printf("%-18s peak period by direct search %.8g s (%.1e)\n", got->name[q],
               2 * M_PI / best_w, got->peak_period_s[q] * best_w / (2 * M_PI) - 1);
    }
    lw_response_free(&ref);
    lw_free(grid);
    lw_motion_run_free(&r);
    lw_case_free(&c);
    return lw_test_finish("test_default_run_accuracy");
}
