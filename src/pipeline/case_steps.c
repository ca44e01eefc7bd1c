/* case_steps.c: the pipeline's first steps from a validated case (pipeline.h): the solver
 * and the case's frequency sweep, the mooring lines at rest, the sea state's spectrum. */
#include "pipeline.h"

#include <math.h>

#include "lw_alloc.h"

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

int lw_mooring_from_case(const lw_case *c, lw_mooring **m, lw_error *err)
{
    *m = NULL;
    if (c->n_lines == 0)
        return lw_fail(err, LW_EINVAL,
                       "%s: this analysis needs 'mooring: {lines: [...]}' (at least one line)",
                       c->source);
    int st = lw_mooring_create(m, c->lines, c->n_lines, c->rotation_x, c->rotation_z, err);
    if (st < 0)
        lw_error_prefix(err, "%s: mooring: ", c->source);
    return st;
}

int lw_case_spectrum(const lw_case *c, lw_spectrum *sp, lw_error *err)
{
    switch (c->sea_state.spectrum) {
    case LW_SEA_BRETSCHNEIDER:
        return lw_spectrum_bretschneider(sp, c->sea_state.hs, c->sea_state.fp_hz, err);
    case LW_SEA_PIERSON_MOSKOWITZ:
        return lw_spectrum_pierson_moskowitz(sp, c->sea_state.hs, 1.0 / c->sea_state.fp_hz, err);
    case LW_SEA_JONSWAP:
        return lw_spectrum_jonswap(sp, c->sea_state.hs, 1.0 / c->sea_state.fp_hz,
                                   c->sea_state.gamma, err);
    default:
        return lw_fail(err, LW_EINVAL, "%s: the case has no sea_state", c->source);
    }
}
