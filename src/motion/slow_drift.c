/* slow_drift.c: mean drift and Newman's slow-drift sway in irregular seas (slow_drift.h). */
#include "slow_drift.h"

#include <math.h>
#include <string.h>

#define INNER_POINTS 801 /* trapezoid nodes of the inner (omega) integral of S_F */

/* linear interpolation of the sway column, 0 outside the table */
static double d_sway(int n, const double *omega, const double *D, double w)
{
    if (w < omega[0] || w > omega[n - 1])
        return 0.0;
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (omega[mid] <= w)
            lo = mid;
        else
            hi = mid;
    }
    double t = (w - omega[lo]) / (omega[hi] - omega[lo]);
    return (1 - t) * D[3 * lo] + t * D[3 * hi];
}

double lw_slow_drift_force_spectrum(const lw_spectrum *sp, int n, const double *omega,
                                    const double *D, double mu)
{
    double a = omega[0], b = omega[n - 1] - mu;
    if (!(b > a))
        return 0.0;
    double h = (b - a) / (INNER_POINTS - 1), sum = 0;
    for (int i = 0; i < INNER_POINTS; ++i) {
        double w = a + i * h;
        double d = d_sway(n, omega, D, w + 0.5 * mu);
        double v = lw_spectrum_density_omega(sp, w) * lw_spectrum_density_omega(sp, w + mu) * d * d;
        sum += (i == 0 || i == INNER_POINTS - 1) ? 0.5 * v : v;
    }
    return 8.0 * sum * h;
}

/* Newman's S_F of the table as a force-spectrum callback */
typedef struct newman_ctx {
    int n;
    const double *omega, *D;
} newman_ctx;

static double newman_fn(const void *ctx, const lw_spectrum *sp, double mu)
{
    const newman_ctx *c = ctx;
    return lw_slow_drift_force_spectrum(sp, c->n, c->omega, c->D, mu);
}

typedef struct lf_ctx {
    const lw_spectrum *sp;
    lw_force_spectrum_fn sf;
    const void *sf_ctx;
    double K, M, B;
} lf_ctx;

/* |H|^2 S_F at mu, and times mu^2 */
static void lf_integrand(const lf_ctx *c, double mu, double v[2])
{
    double re = c->K - c->M * mu * mu, im = mu * c->B;
    double h2 = 1.0 / (re * re + im * im);
    double s = c->sf(c->sf_ctx, c->sp, mu);
    v[0] = h2 * s;
    v[1] = mu * mu * h2 * s;
}

/* adaptive Simpson on both integrands (relative to the running scale) */
static void simpson(const lf_ctx *c, double a, double b, const double fa[2], const double fm[2],
                    const double fb[2], const double whole[2], const double tol[2], int depth,
                    double out[2])
{
    double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm[2], frm[2], left[2], right[2];
    lf_integrand(c, lm, flm);
    lf_integrand(c, rm, frm);
    int done = depth <= 0;
    for (int k = 0; k < 2; ++k) {
        left[k] = (m - a) / 6.0 * (fa[k] + 4 * flm[k] + fm[k]);
        right[k] = (b - m) / 6.0 * (fm[k] + 4 * frm[k] + fb[k]);
    }
    if (!done) {
        done = 1;
        for (int k = 0; k < 2; ++k)
            if (fabs(left[k] + right[k] - whole[k]) > 15.0 * tol[k])
                done = 0;
    }
    if (done) {
        for (int k = 0; k < 2; ++k)
            out[k] = left[k] + right[k] + (left[k] + right[k] - whole[k]) / 15.0;
        return;
    }
    double o1[2], o2[2], half[2] = {0.5 * tol[0], 0.5 * tol[1]};
    simpson(c, a, m, fa, flm, fm, left, half, depth - 1, o1);
    simpson(c, m, b, fm, frm, fb, right, half, depth - 1, o2);
    out[0] = o1[0] + o2[0];
    out[1] = o1[1] + o2[1];
}

static void integrate_lf(const lf_ctx *c, double a, double b, const double tol[2], double out[2])
{
    double fa[2], fm[2], fb[2], whole[2];
    lf_integrand(c, a, fa);
    lf_integrand(c, 0.5 * (a + b), fm);
    lf_integrand(c, b, fb);
    for (int k = 0; k < 2; ++k)
        whole[k] = (b - a) / 6.0 * (fa[k] + 4 * fm[k] + fb[k]);
    simpson(c, a, b, fa, fm, fb, whole, tol, 30, out);
}

int lw_slow_drift_compute(const lw_spectrum *sp, int n, const double *omega, const double *D,
                          double K, double M, double zeta, lw_slow_drift *out, lw_error *err)
{
    newman_ctx nc = {n, omega, D};
    return lw_slow_drift_compute_with(sp, n, omega, D, newman_fn, &nc, K, M, zeta, out, err);
}

int lw_slow_drift_compute_with(const lw_spectrum *sp, int n, const double *omega,
                               const double *D, lw_force_spectrum_fn sf, const void *sf_ctx,
                               double K, double M, double zeta, lw_slow_drift *out,
                               lw_error *err)
{
    memset(out, 0, sizeof *out);
    if (!sp || n < 2 || !omega || !D || !sf)
        return lw_fail(err, LW_EINVAL, "slow drift: need a spectrum and >= 2 drift samples");
    for (int i = 1; i < n; ++i)
        if (!(omega[i] > omega[i - 1]))
            return lw_fail(err, LW_EINVAL, "slow drift: drift table not ascending at %d", i);
    if (!(K > 0) || !(M > 0) || !(zeta > 0) || !(zeta < 1))
        return lw_fail(err, LW_EINVAL, "slow drift: sway stiffness %g N/m and mass %g kg must "
                       "be > 0 and the damping fraction %g in (0, 1)", K, M, zeta);
    for (int i = 0; i + 1 < n; ++i) {
        double h = omega[i + 1] - omega[i];
        double s0 = lw_spectrum_density_omega(sp, omega[i]);
        double s1 = lw_spectrum_density_omega(sp, omega[i + 1]);
        for (int j = 0; j < 3; ++j)
            out->mean_force[j] += 2.0 * 0.5 * h * (s0 * D[3 * i + j] + s1 * D[3 * (i + 1) + j]);
    }
    out->stiffness = K;
    out->mass = M;
    out->damping_fraction = zeta;
    out->damping = 2.0 * zeta * sqrt(K * M);
    out->omega_n = sqrt(K / M);
    out->in_band = out->omega_n > 0.4 * 2.0 * M_PI * sp->fp_hz; /* inside the wave band */
    lf_ctx c = {sp, sf, sf_ctx, K, M, out->damping};
    double mu_max = omega[n - 1] - omega[0], wn = out->omega_n;
    /* split at the resonance and its half-power band, so the narrow peak is always sampled */
    double brk[5] = {0.0, wn * (1 - 5 * zeta), wn, wn * (1 + 5 * zeta), mu_max};
    /* absolute tolerances: 1e-6 of the quasi-static estimate and of the resonant peak area */
    double sf_n = sf(sf_ctx, sp, fmin(wn, mu_max));
    double sf_0 = sf(sf_ctx, sp, 0.0);
    double scale0 = fmax(sf_n * M_PI / (2 * K * out->damping), sf_0 * mu_max / (K * K));
    double tol[2] = {1e-6 * scale0 + 1e-300, 1e-6 * scale0 * fmax(wn * wn, 1e-12) + 1e-300};
    double tot[2] = {0, 0};
    for (int k = 0; k + 1 < 5; ++k) {
        double a = fmax(brk[k], 0.0), b = fmin(brk[k + 1], mu_max);
        if (!(b > a))
            continue;
        double part[2];
        integrate_lf(&c, a, b, tol, part);
        tot[0] += part[0];
        tot[1] += part[1];
    }
    out->m0 = tot[0];
    out->m2 = tot[1];
    out->significant = 4.0 * sqrt(tot[0]);
    /* the force variance (for the screen) on a plain grid */
    double h = mu_max / 400, fs = 0;
    for (int i = 0; i <= 400; ++i) {
        double v = sf(sf_ctx, sp, i * h);
        fs += (i == 0 || i == 400) ? 0.5 * v : v;
    }
    out->force_m0 = fs * h;
    return LW_OK;
}
