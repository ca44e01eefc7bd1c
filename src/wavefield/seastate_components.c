/* seastate_components.c: offshore spectra, directional spreading and their discretisation
 * into first-order and bound long-wave components (see seastate_components.h). */
#include "seastate_components.h"

#include <math.h>
#include <stddef.h>

#include "dispersion.h"
#include "lw_alloc.h"
#include "spectrum.h"
#include "setdown.h"

void lw_sea_state_defaults(lw_sea_state *sea)
{
    sea->spectrum = LW_WF_SPECTRUM_PM;
    sea->hs = 0.0;
    sea->tp = 0.0;
    sea->gamma = 3.3;
    sea->direction_deg = -90.0;
    sea->s_max = 0.0;
    sea->n_frequencies = 40;
    sea->n_directions = 1;
    sea->f_min_over_fp = 0.5;
    sea->f_max_over_fp = 3.0;
    sea->spread_half_width_deg = 90.0;
    sea->long_wave_cutoff = 0.0;
}

double lw_spreading_s(double f, double fp, double s_max)
{
    return f <= fp ? s_max * pow(f / fp, 5.0) : s_max * pow(f / fp, -2.5);
}

int lw_sea_state_validate(const lw_sea_state *sea, lw_error *err)
{
    if (!(sea->hs > 0 && sea->hs < 30))
        return lw_fail_key(err, LW_EINVAL, "sea_state.hs",
                           "sea_state.hs = %g m: must be in (0, 30)", sea->hs);
    if (!(sea->tp > 0.5 && sea->tp < 60))
        return lw_fail_key(err, LW_EINVAL, "sea_state.tp",
                           "sea_state.tp = %g s: must be in (0.5, 60)", sea->tp);
    if (sea->spectrum != LW_WF_SPECTRUM_PM && sea->spectrum != LW_WF_SPECTRUM_JONSWAP)
        return lw_fail_key(err, LW_EINVAL, "sea_state.spectrum",
                           "sea_state.spectrum = %d: must be pm or jonswap",
                           (int)sea->spectrum);
    if (sea->spectrum == LW_WF_SPECTRUM_JONSWAP && !(sea->gamma >= 1.0 && sea->gamma <= 10.0))
        return lw_fail_key(err, LW_EINVAL, "sea_state.gamma",
                           "sea_state.gamma = %g: must be in [1, 10]", sea->gamma);
    if (!(sea->direction_deg > -180.0 && sea->direction_deg < 0.0))
        return lw_fail_key(err, LW_EINVAL, "sea_state.direction_deg",
                           "sea_state.direction_deg = %g: must be in (-180, 0) (waves travelling "
                           "toward the coast; -90 = normal incidence)",
                           sea->direction_deg);
    if (!(sea->s_max >= 0 && sea->s_max <= 200))
        return lw_fail_key(err, LW_EINVAL, "sea_state.s_max",
                           "sea_state.s_max = %g: must be in [0, 200] (0 = long-crested)",
                           sea->s_max);
    if (sea->n_frequencies < 1 || sea->n_frequencies > 2000)
        return lw_fail_key(err, LW_EINVAL, "sea_state.n_frequencies",
                           "sea_state.n_frequencies = %d: must be in [1, 2000]",
                           sea->n_frequencies);
    if (sea->n_directions < 1 || sea->n_directions > 361)
        return lw_fail_key(err, LW_EINVAL, "sea_state.n_directions",
                           "sea_state.n_directions = %d: must be in [1, 361]",
                           sea->n_directions);
    if (!(sea->f_min_over_fp > 0 && sea->f_min_over_fp < sea->f_max_over_fp &&
          sea->f_max_over_fp <= 20))
        return lw_fail_key(err, LW_EINVAL, "sea_state.f_min_over_fp",
                           "sea_state.f_min_over_fp = %g, f_max_over_fp = %g: need 0 < min < max <= 20",
                           sea->f_min_over_fp, sea->f_max_over_fp);
    if (!(sea->spread_half_width_deg > 0 && sea->spread_half_width_deg <= 180))
        return lw_fail_key(err, LW_EINVAL, "sea_state.spread_half_width_deg",
                           "sea_state.spread_half_width_deg = %g: must be in (0, 180]",
                           sea->spread_half_width_deg);
    if (!(sea->long_wave_cutoff >= 0 && sea->long_wave_cutoff < 1))
        return lw_fail_key(err, LW_EINVAL, "sea_state.long_wave_cutoff",
                           "sea_state.long_wave_cutoff = %g: must be in [0, 1)",
                           sea->long_wave_cutoff);
    return LW_OK;
}

/* Simpson integral of g over [a, b] with 8 panels. */
#define SIMPSON_PANELS 8

/* Variance of the frequency spectrum (the one spectrum module, src/core/spectrum.h) in
 * [f_lo, f_hi]. */
static double bin_variance(const lw_spectrum *spectrum, double f_lo, double f_hi)
{
    double h = (f_hi - f_lo) / SIMPSON_PANELS, sum = 0.0;
    for (int i = 0; i <= SIMPSON_PANELS; ++i) {
        double w = (i == 0 || i == SIMPSON_PANELS) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * lw_spectrum_density_hz(spectrum, f_lo + i * h);
    }
    return sum * h / 3.0;
}

/* Fraction of the cos^2s((theta - mean)/2) distribution in [d_lo, d_hi] (offsets from the mean,
 * rad); the distribution is normalised on the circle: \int_{-pi}^{pi} cos^2s(x/2) dx =
 * 2 sqrt(pi) Gamma(s + 1/2) / Gamma(s + 1). */
static double spreading_fraction(double s, double d_lo, double d_hi)
{
    double norm = 2.0 * sqrt(M_PI) * exp(lgamma(s + 0.5) - lgamma(s + 1.0));
    double h = (d_hi - d_lo) / SIMPSON_PANELS, sum = 0.0;
    for (int i = 0; i <= SIMPSON_PANELS; ++i) {
        double w = (i == 0 || i == SIMPSON_PANELS) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * pow(fabs(cos(0.5 * (d_lo + i * h))), 2.0 * s);
    }
    return sum * h / 3.0 / norm;
}

void lw_sea_components_free(lw_sea_components **comps)
{
    if (!comps || !*comps)
        return;
    lw_sea_components *c = *comps;
    lw_free(c->omega);
    lw_free(c->direction);
    lw_free(c->amplitude);
    lw_free(c->long_omega);
    lw_free(c->long_direction);
    lw_free(c->long_amplitude);
    lw_free(c->long_first);
    lw_free(c->long_second);
    lw_free(c);
    *comps = NULL;
}

int lw_sea_components_create(lw_sea_components **out, const lw_sea_state *sea, double depth,
                             double gravity, lw_error *err)
{
    *out = NULL;
    LW_TRY(lw_sea_state_validate(sea, err));
    if (!(depth > 0))
        return lw_fail_key(err, LW_EINVAL, "water.depth", "water.depth = %g m: must be > 0", depth);
    lw_sea_components *c = lw_calloc(1, sizeof *c);
    if (!c)
        return lw_fail(err, LW_ENOMEM, "out of memory (sea-state components)");
    int nf = sea->n_frequencies, nd = sea->n_directions;
    int long_crested = nd == 1 || sea->s_max <= 0;
    if (long_crested)
        nd = 1;
    size_t nmax = (size_t)nf * (size_t)nd;
    c->omega = lw_malloc(nmax * sizeof *c->omega);
    c->direction = lw_malloc(nmax * sizeof *c->direction);
    c->amplitude = lw_malloc(nmax * sizeof *c->amplitude);
    if (!c->omega || !c->direction || !c->amplitude) {
        lw_sea_components_free(&c);
        return lw_fail(err, LW_ENOMEM, "out of memory (%zu sea-state components)", nmax);
    }
    lw_spectrum spectrum;
    int st = sea->spectrum == LW_WF_SPECTRUM_JONSWAP
                 ? lw_spectrum_jonswap(&spectrum, sea->hs, sea->tp, sea->gamma, err)
                 : lw_spectrum_pierson_moskowitz(&spectrum, sea->hs, sea->tp, err);
    if (st < 0) {
        lw_sea_components_free(&c);
        return st;
    }
    double fp = 1.0 / sea->tp;
    double f_lo = sea->f_min_over_fp * fp, df = (sea->f_max_over_fp - sea->f_min_over_fp) * fp / nf;
    double mean = sea->direction_deg * M_PI / 180.0;
    double half = sea->spread_half_width_deg * M_PI / 180.0, dtheta = 2.0 * half / nd;
    c->m0_spectrum = sea->hs * sea->hs / 16.0;
    int n = 0;
    for (int i = 0; i < nf; ++i) {
        double f = f_lo + (i + 0.5) * df;
        double variance = bin_variance(&spectrum, f - 0.5 * df, f + 0.5 * df);
        double s = lw_spreading_s(f, fp, sea->s_max);
        for (int j = 0; j < nd; ++j) {
            double theta = mean, fraction = 1.0;
            if (!long_crested) {
                double d_lo = -half + j * dtheta;
                theta = mean + d_lo + 0.5 * dtheta;
                fraction = spreading_fraction(s, d_lo, d_lo + dtheta);
            }
            if (sin(theta) >= -1e-12)
                continue; /* travels away from (or along) the coast: never reaches the lee */
            double var = variance * fraction;
            if (!(var > 0))
                continue;
            c->omega[n] = 2.0 * M_PI * f;
            c->direction[n] = theta;
            c->amplitude[n] = sqrt(2.0 * var);
            c->m0_components += var;
            ++n;
        }
    }
    c->n_first = n;
    /* long waves: every pair with omega_p > omega_q (components are in increasing frequency) */
    size_t npairs = (size_t)n * (size_t)(n > 0 ? n - 1 : 0) / 2;
    if (npairs > 0) {
        c->long_omega = lw_malloc(npairs * sizeof *c->long_omega);
        c->long_direction = lw_malloc(npairs * sizeof *c->long_direction);
        c->long_amplitude = lw_malloc(npairs * sizeof *c->long_amplitude);
        c->long_first = lw_malloc(npairs * sizeof *c->long_first);
        c->long_second = lw_malloc(npairs * sizeof *c->long_second);
        if (!c->long_omega || !c->long_direction || !c->long_amplitude || !c->long_first ||
            !c->long_second) {
            lw_sea_components_free(&c);
            return lw_fail(err, LW_ENOMEM, "out of memory (%zu long-wave pairs)", npairs);
        }
    }
    double largest = 0.0;
    size_t m = 0;
    for (int p = 0; p < n; ++p)
        for (int q = 0; q < n; ++q) {
            if (!(c->omega[p] > c->omega[q]))
                continue;
            double g_transfer = lw_setdown_transfer(c->omega[p], c->direction[p], c->omega[q],
                                                    c->direction[q], depth, gravity);
            double kp = lw_wavenumber(c->omega[p], depth, gravity);
            double kq = lw_wavenumber(c->omega[q], depth, gravity);
            double kx = kp * cos(c->direction[p]) - kq * cos(c->direction[q]);
            double ky = kp * sin(c->direction[p]) - kq * sin(c->direction[q]);
            if (ky >= -1e-12 * (kp + kq))
                continue; /* the difference wave does not travel toward the coast */
            c->long_omega[m] = c->omega[p] - c->omega[q];
            c->long_direction[m] = atan2(ky, kx);
            c->long_amplitude[m] = g_transfer * c->amplitude[p] * c->amplitude[q];
            c->long_first[m] = p;
            c->long_second[m] = q;
            if (fabs(c->long_amplitude[m]) > largest)
                largest = fabs(c->long_amplitude[m]);
            ++m;
        }
    /* drop pairs below the cutoff (in place, order kept) */
    size_t kept = 0;
    double var_long = 0.0;
    for (size_t i = 0; i < m; ++i) {
        if (fabs(c->long_amplitude[i]) < sea->long_wave_cutoff * largest)
            continue;
        c->long_omega[kept] = c->long_omega[i];
        c->long_direction[kept] = c->long_direction[i];
        c->long_amplitude[kept] = c->long_amplitude[i];
        c->long_first[kept] = c->long_first[i];
        c->long_second[kept] = c->long_second[i];
        var_long += 0.5 * c->long_amplitude[i] * c->long_amplitude[i];
        ++kept;
    }
    c->n_long = (int)kept;
    c->hs_long_offshore = 4.0 * sqrt(var_long);
    *out = c;
    return LW_OK;
}
