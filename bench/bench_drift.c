/* bench_drift.c: bench-drift, the cost of issue 13's drift analysis in the default run (the
 * built-in flume C2 case, f_p = 0.72 Hz): the whole motion run (hydrodynamics, mooring, motions,
 * natural frequencies, adaptive spectra, drift, offset, line loads) and the drift analysis
 * alone (repeated on the finished run), wall time.  Target: `leeward run` under 3 s. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "analysis.h"
#include "case.h"
#include "drift_run.h"
#include "motion_run.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(void)
{
    lw_error err = {0};
    lw_case c;
    memset(&c, 0, sizeof c);
    if (lw_case_builtin_flume(&c, &err) != 0) {
        fprintf(stderr, "bench-drift: %s\n", err.message);
        return 1;
    }
    lw_motion_run r;
    double t0 = now_s();
    if (lw_motion_run_compute(&c, 1, &r, &err) != 0) {
        fprintf(stderr, "bench-drift: %s\n", err.message);
        lw_case_free(&c);
        return 1;
    }
    double t1 = now_s();
    /* the drift analysis again on the same run (its statistics rows are appended twice: this
     * run is not written) */
    lw_drift_run_free(&r.drift);
    r.response->n_extra = 0;
    long solved_before = lw_analysis_solved(r.analysis);
    double t2 = now_s();
    int st = lw_drift_run_compute(&c, &r, &err);
    double t3 = now_s();
    /* the analysis remembers its evaluations: the repeat solves nothing new, so it measures
     * the drift analysis' own arithmetic, not its FEM solves (those are in the run's figure) */
    printf("bench-drift: the repeated drift analysis solved %ld new frequencies (run: %ld in "
           "all)\n", lw_analysis_solved(r.analysis) - solved_before, solved_before);
    if (st != 0)
        fprintf(stderr, "bench-drift: %s\n", err.message);
    else
        printf("bench-drift: default run's motion analysis %.3f s wall, of which the drift "
               "analysis %.3f s (%d table frequencies, %d RAO frequencies); mean drift %.4g N, "
               "offset sway %.4g m\n", t1 - t0, t3 - t2, r.drift->n_table, r.n,
               r.drift->slow.mean_force[0], r.drift->offset.xi[0]);
    lw_motion_run_free(&r);
    lw_case_free(&c);
    return st != 0;
}
