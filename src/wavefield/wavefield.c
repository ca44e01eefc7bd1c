/* wavefield.c: parameters, validation and the combined wave field at a point (diffracted,
 * transmitted, coast-reflected parts; see wavefield.h for the model and its phase reference). */
#include "wavefield.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coast.h"
#include "dispersion.h"
#include "lw_alloc.h"
#include "sommerfeld.h"
#include "strip_bem.h"
#include "water.h"

/* Solved strip BEMs of one wave field, keyed by (k, theta), replaced round robin.  A handle is a
 * few kB; 256 slots hold every (frequency, direction, transmitted direction) of a sea state's
 * first-order components and its long-wave frequency lines, so loops that revisit frequencies
 * (the terminal's pair loop) solve each once.  The mutex makes a shared lw_wavefield safe to use
 * from several threads (it is held while a point is evaluated). */
#define BEM_CACHE_SLOTS 256
typedef struct bem_cache {
    pthread_mutex_t lock;
    lw_strip_bem *slot[BEM_CACHE_SLOTS];
    int next, last_hit;
} bem_cache;

struct lw_wavefield {
    lw_water water;
    lw_breakwater breakwater;
    lw_coast coast;
    bem_cache *cache; /* mutable behind the const handle */
    lw_progress_fn progress; /* may be NULL */
    void *progress_user;
};

void lw_wavefield_set_progress(lw_wavefield *wf, lw_progress_fn fn, void *user)
{
    wf->progress = fn;
    wf->progress_user = user;
}

void lw_wavefield_params_defaults(lw_wavefield_params *p)
{
    memset(p, 0, sizeof *p);
    p->water.density = LW_SEA_WATER_DENSITY;
    p->water.gravity = 9.81;
    p->breakwater.type = LW_BREAKWATER_RUBBLE_MOUND;
    p->breakwater.reflection = 1.0;
    p->coast.type = LW_COAST_BEACH;
    lw_sea_state_defaults(&p->sea_state);
}

/* defer_transmission: a floating breakwater's T(omega) is supplied later (the case's own
 * hydrodynamics, built by the command), so its absence is not an error yet */
static int check_breakwater(const lw_breakwater *b, double depth, int defer_transmission,
                            lw_error *err)
{
    if (!(b->length > 0 && b->length <= 1.0e5))
        return lw_fail_key(err, LW_EINVAL, "breakwater.length",
                           "breakwater.length = %g m: must be in (0, 100000]",
                           b->length);
    if (!(b->distance_from_coast > 0 && b->distance_from_coast <= 1.0e5))
        return lw_fail_key(err, LW_EINVAL, "breakwater.distance_from_coast",
                           "breakwater.distance_from_coast = %g m: must be in (0, 100000]",
                           b->distance_from_coast);
    if (b->type != LW_BREAKWATER_RUBBLE_MOUND && b->type != LW_BREAKWATER_IMPERMEABLE &&
        b->type != LW_BREAKWATER_FLOATING)
        return lw_fail_key(err, LW_EINVAL, "breakwater.type",
                           "breakwater.type = %d: must be rubble_mound, impermeable or floating",
                           (int)b->type);
    if (!(b->reflection >= 0 && b->reflection <= 1))
        return lw_fail_key(err, LW_EINVAL, "breakwater.reflection",
                           "breakwater.reflection = %g: must be in [0, 1]",
                           b->reflection);
    if (b->type == LW_BREAKWATER_FLOATING) {
        if (!b->floating_transmission && !defer_transmission)
            return lw_fail_key(err, LW_EINVAL, "breakwater.type",
                               "breakwater.type = floating: needs a transmission T(omega) "
                               "(hydrodynamic section and mooring, or a table)");
        return LW_OK;
    }
    if (!(b->crest_height > -depth && b->crest_height <= 100))
        return lw_fail_key(err, LW_EINVAL, "breakwater.crest_height",
                           "breakwater.crest_height = %g m: must be in (-depth, 100] = (%g, 100]",
                           b->crest_height, -depth);
    if (!(b->crest_width > 0 && b->crest_width <= 1000))
        return lw_fail_key(err, LW_EINVAL, "breakwater.crest_width",
                           "breakwater.crest_width = %g m: must be in (0, 1000]",
                           b->crest_width);
    if (!(b->seaward_slope > 0 && b->seaward_slope <= 10))
        return lw_fail_key(err, LW_EINVAL, "breakwater.seaward_slope",
                           "breakwater.seaward_slope = %g: must be tan(alpha) in (0, 10] "
                           "(a 1:1.5 slope is 0.6667)",
                           b->seaward_slope);
    return LW_OK;
}

static int check_coast(const lw_coast *c, lw_error *err)
{
    if (c->type == LW_COAST_GIVEN) {
        if (!(c->reflection >= 0 && c->reflection <= 1))
            return lw_fail_key(err, LW_EINVAL, "coast.reflection",
                               "coast.reflection = %g: must be in [0, 1]",
                               c->reflection);
        return LW_OK;
    }
    if (c->type != LW_COAST_BEACH && c->type != LW_COAST_ROCKY && c->type != LW_COAST_SMOOTH)
        return lw_fail_key(err, LW_EINVAL, "coast.type",
                           "coast.type = %d: must be beach, rocky, smooth or given",
                           (int)c->type);
    if (!(c->slope > 0 && c->slope <= 10))
        return lw_fail_key(err, LW_EINVAL, "coast.slope",
                           "coast.slope = %g: must be tan(beta) in (0, 10] (a 1:40 slope is 0.025)",
                           c->slope);
    return LW_OK;
}

static int check_direction(double deg, const char *key, int index, lw_error *err)
{
    if (!(deg > -180.0 && deg < 0.0)) {
        char entry[160];
        snprintf(entry, sizeof entry, "%s[%d]", key, index);
        return lw_fail_key(err, LW_EINVAL, entry,
                           "%s = %g deg: must be in (-180, 0) (travelling toward the coast; "
                           "-90 = normal to the breakwater)",
                           entry, deg);
    }
    return LW_OK;
}

int lw_wavefield_params_validate(const lw_wavefield_params *p, lw_error *err)
{
    return lw_wavefield_params_check(p, 0, err);
}

int lw_wavefield_params_check(const lw_wavefield_params *p, unsigned flags, lw_error *err)
{
    LW_TRY(lw_water_validate(&p->water, err));
    LW_TRY(check_breakwater(&p->breakwater, p->water.depth,
                           (flags & LW_WF_CHECK_DEFER_TRANSMISSION) != 0, err));
    LW_TRY(check_coast(&p->coast, err));
    const lw_regular_waves *r = &p->regular;
    if (r->n_periods < 0 || r->n_directions < 0)
        return lw_fail_key(err, LW_EINVAL, "regular",
                           "regular: negative list sizes (%d periods, %d directions)",
                           r->n_periods, r->n_directions);
    if (r->n_periods > 0) {
        if (!r->periods_s || !r->directions_deg || r->n_directions < 1)
            return lw_fail_key(err, LW_EINVAL, "regular.directions_deg",
                               "regular.directions_deg: at least one direction is needed with "
                               "%d periods",
                               r->n_periods);
        if (!(r->height > 0 && r->height < 30))
            return lw_fail_key(err, LW_EINVAL, "regular.height",
                               "regular.height = %g m: must be in (0, 30)",
                               r->height);
        for (int i = 0; i < r->n_periods; ++i)
            if (!(r->periods_s[i] >= 0.5 && r->periods_s[i] <= 1000)) {
                char entry[64];
                snprintf(entry, sizeof entry, "regular.periods_s[%d]", i);
                return lw_fail_key(err, LW_EINVAL, entry, "%s = %g s: must be in [0.5, 1000]",
                                   entry, r->periods_s[i]);
            }
        for (int i = 0; i < r->n_directions; ++i)
            LW_TRY(check_direction(r->directions_deg[i], "regular.directions_deg", i, err));
    }
    if (p->has_sea_state)
        LW_TRY(lw_sea_state_validate(&p->sea_state, err));
    if (p->n_probes < 0 || (p->n_probes > 0 && !p->probes))
        return lw_fail_key(err, LW_EINVAL, "probes",
                           "probes: %d probes given without data", p->n_probes);
    for (int i = 0; i < p->n_probes; ++i) {
        const lw_probe *pr = &p->probes[i];
        char key[64];
        int control = 0;
        for (const char *q = pr->name; *q; ++q)
            control |= (unsigned char)*q < 0x20 || *q == 0x7f;
        if (!pr->name[0] || strchr(pr->name, ',') || control) {
            snprintf(key, sizeof key, "probes[%d].name", i);
            return lw_fail_key(err, LW_EINVAL, key,
                               "%s = '%s': must be non-empty, without commas or "
                               "control characters",
                               key, pr->name);
        }
        if (!isfinite(pr->x) || !(fabs(pr->x) <= 1.0e6)) {
            snprintf(key, sizeof key, "probes[%d].x", i);
            return lw_fail_key(err, LW_EINVAL, key, "%s = %g m: must be in [-1e6, 1e6]", key,
                               pr->x);
        }
        if (!(pr->y >= 0 && pr->y <= 1.0e6)) {
            snprintf(key, sizeof key, "probes[%d].y", i);
            return lw_fail_key(err, LW_EINVAL, key,
                               "%s = %g m: must be in [0, 1e6] (coast y = 0, sea y > 0)", key,
                               pr->y);
        }
    }
    if (p->has_map) {
        const lw_map_grid *m = &p->map;
        if (m->nx < 1 || m->nx > 2000 || m->ny < 1 || m->ny > 2000)
            return lw_fail_key(err, LW_EINVAL, "map.nx",
                               "map.nx = %d, map.ny = %d: each must be in [1, 2000]",
                               m->nx, m->ny);
        if (!(m->x_min <= m->x_max) || !isfinite(m->x_min) || !isfinite(m->x_max) ||
            (m->nx > 1 && !(m->x_min < m->x_max)))
            return lw_fail_key(err, LW_EINVAL, "map.x_min",
                               "map.x_min = %g, map.x_max = %g m: need x_min < x_max (or equal with nx = 1)",
                               m->x_min, m->x_max);
        if (!(m->y_min >= 0 && m->y_min <= m->y_max && m->y_max <= 1.0e6) ||
            (m->ny > 1 && !(m->y_min < m->y_max)))
            return lw_fail_key(err, LW_EINVAL, "map.y_min",
                               "map.y_min = %g, map.y_max = %g m: need 0 <= y_min < y_max <= 1e6",
                               m->y_min, m->y_max);
    }
    return LW_OK;
}

int lw_wavefield_create(lw_wavefield **wf, const lw_water *water,
                        const lw_breakwater *breakwater, const lw_coast *coast, lw_error *err)
{
    *wf = NULL;
    LW_TRY(lw_water_validate(water, err));
    LW_TRY(check_breakwater(breakwater, water->depth, 0, err));
    LW_TRY(check_coast(coast, err));
    lw_wavefield *w = lw_calloc(1, sizeof *w);
    bem_cache *cache = lw_calloc(1, sizeof *cache);
    if (!w || !cache || pthread_mutex_init(&cache->lock, NULL) != 0) {
        lw_free(w);
        lw_free(cache);
        return lw_fail(err, LW_ENOMEM, "out of memory (wave field)");
    }
    w->cache = cache;
    w->water = *water;
    w->breakwater = *breakwater;
    w->coast = *coast;
    *wf = w;
    return LW_OK;
}

void lw_wavefield_free(lw_wavefield **wf)
{
    if (!wf || !*wf)
        return;
    bem_cache *cache = (*wf)->cache;
    for (int i = 0; i < BEM_CACHE_SLOTS; ++i)
        lw_strip_bem_free(&cache->slot[i]);
    pthread_mutex_destroy(&cache->lock);
    lw_free(cache);
    lw_free(*wf);
    *wf = NULL;
}

static int prepare_bem(const lw_wavefield *wf, double k, double theta, lw_error *err);

static int coefficients(const lw_wavefield *wf, double omega, double theta, double wave_height,
                        double coefficient_period, int long_wave, int prepare,
                        lw_wf_coefficients *c, lw_error *err);

int lw_wavefield_coefficients(const lw_wavefield *wf, double omega, double theta,
                              double wave_height, double coefficient_period, int long_wave,
                              lw_wf_coefficients *c, lw_error *err)
{
    return coefficients(wf, omega, theta, wave_height, coefficient_period, long_wave, 1, c, err);
}

/* prepare = 0: the batch evaluation (field_batch) solves the BEMs itself, per wavenumber */
static int coefficients(const lw_wavefield *wf, double omega, double theta, double wave_height,
                        double coefficient_period, int long_wave, int prepare,
                        lw_wf_coefficients *c, lw_error *err)
{
    memset(c, 0, sizeof *c);
    if (!(omega > 0) || !isfinite(omega))
        return lw_fail(err, LW_EINVAL, "wave frequency omega = %g rad/s: must be > 0", omega);
    if (!(sin(theta) < 0))
        return lw_fail(err, LW_EINVAL,
                       "wave direction %g deg: must be in (-180, 0) (toward the coast)",
                       theta * 180.0 / M_PI);
    const lw_breakwater *b = &wf->breakwater;
    const double g = wf->water.gravity;
    c->omega = omega;
    c->wavenumber = lw_wavenumber(omega, wf->water.depth, g);
    c->direction = theta;
    c->transmitted_direction = theta;
    if (b->type == LW_BREAKWATER_FLOATING) {
        double complex t = 0;
        int st = b->floating_transmission(b->floating_ctx, omega, &t, err);
        if (st < 0) {
            lw_error_prefix(err, "floating breakwater T(omega = %g rad/s): ", omega);
            return st;
        }
        if (!isfinite(creal(t)) || !isfinite(cimag(t)))
            return lw_fail(err, LW_ENUMERIC,
                           "floating breakwater T(omega = %g rad/s) is not finite", omega);
        c->transmission = t;
        c->face_reflection = b->reflection;
        if (b->floating_reflection) {
            double complex r = 0;
            st = b->floating_reflection(b->floating_ctx, omega, &r, err);
            if (st < 0) {
                lw_error_prefix(err, "floating breakwater R(omega = %g rad/s): ", omega);
                return st;
            }
            if (!isfinite(creal(r)) || !isfinite(cimag(r)))
                return lw_fail(err, LW_ENUMERIC,
                               "floating breakwater R(omega = %g rad/s) is not finite", omega);
            c->face_reflection = r;
        }
    } else {
        if (!(wave_height > 0 && coefficient_period > 0))
            return lw_fail(err, LW_EINVAL,
                           "transmission formula needs wave height (%g m) and period (%g s) > 0",
                           wave_height, coefficient_period);
        double beta = theta + 0.5 * M_PI; /* angle to the breakwater normal (-90 deg) */
        double beta_t = beta;
        c->transmission = lw_transmission_low_crested(
            b->crest_height, b->crest_width, b->seaward_slope, wave_height, coefficient_period, g,
            b->type == LW_BREAKWATER_RUBBLE_MOUND, beta, &beta_t, &c->flags);
        c->transmitted_direction = beta_t - 0.5 * M_PI;
        c->face_reflection = b->reflection;
    }
    /* energy of the breakwater's own coefficients: |K_r|^2 + |K_t|^2 <= 1, the rest dissipated
     * (wave breaking, porous flow, mooring damping).  The section's own R, T of a floating
     * breakwater carry the FEM's energy residual (health tolerance 1e-3); given values are
     * checked to round-off. */
    {
        double balance = creal(c->face_reflection * conj(c->face_reflection)) +
                         creal(c->transmission * conj(c->transmission));
        double tol = b->type == LW_BREAKWATER_FLOATING && b->floating_reflection ? 1e-3 : 1e-9;
        if (balance > 1.0 + tol)
            c->flags |= LW_WF_ENERGY_GAIN;
    }
    if (long_wave) {
        c->coast_reflection = 1.0;
    } else if (wf->coast.type == LW_COAST_GIVEN) {
        c->coast_reflection = wf->coast.reflection;
    } else {
        if (!(wave_height > 0 && coefficient_period > 0))
            return lw_fail(err, LW_EINVAL,
                           "coast reflection formula needs wave height (%g m) and period (%g s) > 0",
                           wave_height, coefficient_period);
        double xi = lw_iribarren(wf->coast.slope, wave_height, coefficient_period, g);
        if (wf->coast.type == LW_COAST_BEACH) {
            if (0.1 * xi * xi > 1.0)
                c->flags |= LW_WF_KR_CAPPED;
            c->coast_reflection = lw_reflection_battjes(xi);
        } else if (wf->coast.type == LW_COAST_ROCKY) {
            c->coast_reflection = lw_reflection_seelig_ahrens(xi, LW_SEELIG_AHRENS_RUBBLE_A,
                                                              LW_SEELIG_AHRENS_RUBBLE_B);
        } else {
            c->coast_reflection = lw_reflection_seelig_ahrens(xi, LW_SEELIG_AHRENS_SMOOTH_A,
                                                              LW_SEELIG_AHRENS_SMOOTH_B);
        }
    }
    /* solve the short-breakwater BEMs now, so that failures are reported here */
    if (!prepare)
        return LW_OK;
    LW_TRY(prepare_bem(wf, c->wavenumber, c->direction, err));
    if (c->transmission != 0 && c->transmitted_direction != c->direction)
        LW_TRY(prepare_bem(wf, c->wavenumber, c->transmitted_direction, err));
    return LW_OK;
}

int lw_wavefield_uses_bem(const lw_wavefield *wf, double k)
{
    return k * wf->breakwater.length < LW_WF_BEM_MAX_KL;
}

/* Face reflection the cached BEMs are solved with: the breakwater's real factor, or 1 (rigid)
 * when a floating breakwater's complex R(omega) is applied per component (face_diffraction). */
static double bem_reflection(const lw_wavefield *wf)
{
    const lw_breakwater *b = &wf->breakwater;
    return b->type == LW_BREAKWATER_FLOATING && b->floating_reflection ? 1.0 : b->reflection;
}

/* the cached BEM for (k, theta), solved on a miss; call with the cache lock held */
static int cached_bem(const lw_wavefield *wf, double k, double theta, lw_strip_bem **out,
                      lw_error *err)
{
    bem_cache *cache = wf->cache;
    for (int n = 0; n < BEM_CACHE_SLOTS; ++n) {
        int i = (cache->last_hit + n) % BEM_CACHE_SLOTS; /* most calls hit the last one */
        lw_strip_bem *b = cache->slot[i];
        if (!b)
            continue;
        /* component frequencies computed along different paths agree to rounding */
        if (fabs(lw_strip_bem_wavenumber(b) - k) <= 1e-12 * k &&
            fabs(lw_strip_bem_direction(b) - theta) <= 1e-12) {
            cache->last_hit = i;
            *out = b;
            return LW_OK;
        }
    }
    const lw_breakwater *bw = &wf->breakwater;
    lw_strip_bem *b = NULL;
    LW_TRY(lw_strip_bem_create(&b, k, bw->length, bw->distance_from_coast, theta,
                               bem_reflection(wf), 0, err));
    lw_strip_bem_free(&cache->slot[cache->next]);
    cache->slot[cache->next] = b;
    cache->last_hit = cache->next;
    cache->next = (cache->next + 1) % BEM_CACHE_SLOTS;
    *out = b;
    return LW_OK;
}

/* Solve (or find) the BEM of (k, theta) ahead of the point evaluations, reporting failures. */
static int prepare_bem(const lw_wavefield *wf, double k, double theta, lw_error *err)
{
    if (!lw_wavefield_uses_bem(wf, k))
        return LW_OK;
    lw_strip_bem *b;
    pthread_mutex_lock(&wf->cache->lock);
    int st = cached_bem(wf, k, theta, &b, err);
    pthread_mutex_unlock(&wf->cache->lock);
    if (st < 0)
        lw_error_prefix(err, "wave field diffraction (k L_b = %g): ", k * wf->breakwater.length);
    return st;
}

double complex lw_wavefield_diffraction(const lw_wavefield *wf, double k, double theta, double x,
                                        double y)
{
    const lw_breakwater *b = &wf->breakwater;
    const double ybw = b->distance_from_coast;
    if (lw_wavefield_uses_bem(wf, k)) {
        lw_strip_bem *bem = NULL;
        lw_error err;
        double complex u = 0;
        pthread_mutex_lock(&wf->cache->lock);
        int st = cached_bem(wf, k, theta, &bem, &err);
        if (st == LW_OK)
            u = lw_strip_bem_field(bem, x, y);
        pthread_mutex_unlock(&wf->cache->lock);
        if (st == LW_OK)
            return u;
        /* only reachable when a solve that lw_wavefield_coefficients made has been evicted and
         * fails again (out of memory): fall back to the superposition */
    }
    return lw_detached_breakwater_field(k, b->length, ybw, theta, b->reflection, x, y);
}

/* The diffracted field with the component's face reflection K (possibly complex): every model
 * of U is linear in K (sommerfeld.h: K multiplies the reflected terms; strip_bem.h: U_BEM -
 * (1 - K)(U_sup(1) - U_sup(0))), so U(K) = U(K_0) + (K - K_0)(U_sup(1) - U_sup(0)) from the
 * field U(K_0) that lw_wavefield_diffraction returns (K_0 = bem_reflection for the BEM,
 * breakwater.reflection for the superposition). */
static double complex face_diffraction(const lw_wavefield *wf, double k, double theta,
                                       double complex K, double x, double y)
{
    const lw_breakwater *b = &wf->breakwater;
    int bem = lw_wavefield_uses_bem(wf, k);
    double complex base = K;
    if (bem)
        base = bem_reflection(wf);
    else if (cimag(K) == 0)
        return lw_detached_breakwater_field(k, b->length, b->distance_from_coast, theta, creal(K),
                                            x, y);
    else
        base = b->reflection;
    if (!bem) {
        double complex s0 = lw_detached_breakwater_field(k, b->length, b->distance_from_coast,
                                                         theta, 0.0, x, y);
        double complex s1 = lw_detached_breakwater_field(k, b->length, b->distance_from_coast,
                                                         theta, 1.0, x, y);
        return s0 + K * (s1 - s0);
    }
    double complex u = lw_wavefield_diffraction(wf, k, theta, x, y);
    if (K != base) {
        double complex s0 = lw_detached_breakwater_field(k, b->length, b->distance_from_coast,
                                                         theta, 0.0, x, y);
        double complex s1 = lw_detached_breakwater_field(k, b->length, b->distance_from_coast,
                                                         theta, 1.0, x, y);
        u += (K - base) * (s1 - s0);
    }
    return u;
}

/* 1 when the transmitted part needs U(theta_t) at (x, y) (in the lee, T != 0), and whether that
 * is another direction than the diffracted field's */
static int needs_transmitted(const lw_wavefield *wf, const lw_wf_coefficients *c, double y)
{
    return y < wf->breakwater.distance_from_coast && c->transmission != 0;
}

/* the transmitted part from U(theta_t) at (x, y) (see top of wavefield.h) */
static double complex transmitted_part(const lw_wavefield *wf, const lw_wf_coefficients *c,
                                       double x, double y, double complex u_t)
{
    const double k = c->wavenumber, ybw = wf->breakwater.distance_from_coast;
    double tt = c->transmitted_direction;
    double complex plane = cexp(I * k * (x * cos(tt) + (y - ybw) * sin(tt)));
    double complex blocked = plane - u_t * cexp(-I * k * ybw * sin(tt));
    return c->transmission * cexp(I * k * ybw * sin(c->direction)) * blocked;
}

/* diffracted + transmitted (no coast) at (x, y) */
static void field_without_coast(const lw_wavefield *wf, const lw_wf_coefficients *c, double x,
                                double y, double complex *diffracted,
                                double complex *transmitted)
{
    const double k = c->wavenumber;
    *diffracted = face_diffraction(wf, k, c->direction, c->face_reflection, x, y);
    *transmitted = 0;
    if (needs_transmitted(wf, c, y)) {
        double tt = c->transmitted_direction;
        /* U(theta_t) is the diffracted field itself when the direction is unchanged */
        double complex u_t =
            tt == c->direction ? *diffracted
                               : face_diffraction(wf, k, tt, c->face_reflection, x, y);
        *transmitted = transmitted_part(wf, c, x, y, u_t);
    }
}

void lw_wavefield_point(const lw_wavefield *wf, const lw_wf_coefficients *c, double x, double y,
                        lw_wf_parts *parts)
{
    double complex d, t, d_image = 0, t_image = 0;
    field_without_coast(wf, c, x, y, &d, &t);
    if (c->coast_reflection != 0)
        field_without_coast(wf, c, x, -y, &d_image, &t_image);
    parts->diffracted = d;
    parts->transmitted = t;
    parts->reflected = c->coast_reflection * (d_image + t_image);
    parts->total = d + t + parts->reflected;
}

int lw_wavefield_probe_transfer(const lw_wavefield *wf, int n_probes, const lw_probe *probes,
                                int n_omega, const double *omegas, double theta,
                                double wave_height, double coefficient_period, int long_wave,
                                lw_wf_parts *out, unsigned *flags, lw_error *err)
{
    for (int j = 0; j < n_omega; ++j) {
        lw_wf_coefficients c;
        LW_TRY(lw_wavefield_coefficients(wf, omegas[j], theta, wave_height, coefficient_period,
                                         long_wave, &c, err));
        if (flags)
            *flags |= c.flags;
        for (int p = 0; p < n_probes; ++p)
            lw_wavefield_point(wf, &c, probes[p].x, probes[p].y, &out[(size_t)p * n_omega + j]);
    }
    return LW_OK;
}

/* ---- Batch evaluation: many components at many points ----------------------------------
 * The per-point path (lw_wavefield_point) solves one strip BEM per (k, theta) and evaluates the
 * scattered field per point with its own density: a spread sea's ~60,000 long-wave components at
 * 2,500 map points took half an hour.  Here the components are grouped by wavenumber (the
 * difference frequencies of evenly spaced components repeat); per group the Galerkin matrix is
 * factored once (lw_strip_operator), each direction is one O(M^2) solve, and at each point the
 * scattered fields of the M unit densities are computed once for the whole group, so that a
 * component costs an M-term sum per point.  The same model and formulas as lw_wavefield_point:
 * the results agree to round-off (tests/wavefield/test_wavefield_batch.c). */
typedef void (*parts_sink)(void *ctx, size_t comp, size_t point, const lw_wf_parts *parts);

#define BATCH_POINTS 64

typedef struct keyed_component {
    double k;
    size_t index;
} keyed_component;

static int compare_keyed(const void *pa, const void *pb)
{
    const keyed_component *a = pa, *b = pb;
    if (a->k != b->k)
        return a->k < b->k ? -1 : 1;
    return a->index < b->index ? -1 : a->index > b->index;
}

/* sum_m coef[m] modes[m] in real arithmetic (the hot loop of the batch) */
static double complex dot_modes(const double complex *coef, const double complex *modes, int n)
{
    /* two partial sums (even and odd m): independent chains for the pipeline */
    double re0 = 0, im0 = 0, re1 = 0, im1 = 0;
    int m = 0;
    for (; m + 1 < n; m += 2) {
        double a = creal(coef[m]), b = cimag(coef[m]), c = creal(modes[m]), d = cimag(modes[m]);
        re0 += a * c - b * d;
        im0 += a * d + b * c;
        a = creal(coef[m + 1]), b = cimag(coef[m + 1]), c = creal(modes[m + 1]),
        d = cimag(modes[m + 1]);
        re1 += a * c - b * d;
        im1 += a * d + b * c;
    }
    if (m < n) {
        double a = creal(coef[m]), b = cimag(coef[m]), c = creal(modes[m]), d = cimag(modes[m]);
        re0 += a * c - b * d;
        im0 += a * d + b * c;
    }
    return CMPLX(re0 + re1, im0 + im1);
}

/* U_sup(1) - U_sup(0) of direction theta at (x, y): the part of the field the face reflection
 * K multiplies (strip_bem.h, face_diffraction) */
static double complex face_reflected_part(const lw_wavefield *wf, double k, double theta,
                                          double x, double y)
{
    const lw_breakwater *b = &wf->breakwater;
    return lw_detached_breakwater_field(k, b->length, b->distance_from_coast, theta, 1.0, x, y) -
           lw_detached_breakwater_field(k, b->length, b->distance_from_coast, theta, 0.0, x, y);
}

/* per component of a group: what does not depend on the point */
typedef struct batch_component {
    double cos_d, sin_d;            /* direction theta */
    double complex lee_factor;      /* -T e^{i k y_bw sin theta} e^{-i k y_bw sin theta_t} */
    int other_t;                    /* theta_t != theta (its own density) */
    int with_t;                     /* T != 0 */
} batch_component;

/* diffracted + transmitted of component c at (x, y) from the mode fields there (cd, ct: the
 * densities of theta and theta_t; inc: the incident wave of theta at the point).  The
 * transmitted part T e^{i k y_bw sin theta} [I_t - U(theta_t) e^{-i k y_bw sin theta_t}]
 * (wavefield.h) is written with U(theta_t) = e^{i k (x cos theta_t + y sin theta_t)} +
 * scattered + correction, so that I_t cancels exactly: transmitted = lee_factor x (scattered +
 * correction of theta_t). */
static void batch_without_coast(const lw_wavefield *wf, const lw_wf_coefficients *c,
                                const batch_component *bc, double k, const double complex *modes,
                                const double complex *cd, const double complex *ct, int n_modes,
                                double complex inc, double x, double y, double complex *d,
                                double complex *t)
{
    double complex K = c->face_reflection;
    double complex sc = dot_modes(cd, modes, n_modes);
    if (K != 1.0)
        sc -= (1.0 - K) * face_reflected_part(wf, k, c->direction, x, y);
    *d = inc + sc;
    *t = 0;
    if (bc->with_t && y < wf->breakwater.distance_from_coast) {
        double complex sc_t = sc;
        if (bc->other_t) {
            sc_t = dot_modes(ct, modes, n_modes);
            if (K != 1.0)
                sc_t -= (1.0 - K) * face_reflected_part(wf, k, c->transmitted_direction, x, y);
        }
        *t = bc->lee_factor * sc_t;
    }
}

static void report_progress(const lw_wavefield *wf, long done, long total)
{
    if (wf->progress)
        wf->progress(wf->progress_user, done, total);
}

/* One wavenumber group (order[g0..g1), all with k L_b < LW_WF_BEM_MAX_KL) at every point. */
static int batch_bem_group(const lw_wavefield *wf, const lw_wf_coefficients *c,
                           const keyed_component *order, size_t g0, size_t g1, size_t n_pts,
                           const double *xs, const double *ys, parts_sink sink, void *ctx,
                           long *done, long total, lw_error *err)
{
    const lw_breakwater *bw = &wf->breakwater;
    const double k = order[g0].k;
    lw_strip_operator *op = NULL;
    int st = lw_strip_operator_create(&op, k, bw->length, bw->distance_from_coast, 0, err);
    if (st < 0) {
        lw_error_prefix(err, "wave field diffraction (k L_b = %g): ", k * bw->length);
        return st;
    }
    const int M = lw_strip_operator_modes(op);
    const size_t ng = g1 - g0;
    double complex *coef = lw_malloc(ng * 2 * (size_t)M * sizeof *coef);
    double complex *modes = lw_malloc((size_t)BATCH_POINTS * M * sizeof *modes);
    double complex *image = lw_malloc((size_t)BATCH_POINTS * M * sizeof *image);
    batch_component *bcs = lw_malloc((ng ? ng : 1) * sizeof *bcs);
    if (!coef || !modes || !image || !bcs) {
        st = lw_fail(err, LW_ENOMEM, "out of memory (wave-field batch, %zu components x %d modes)",
                     ng, M);
        goto done;
    }
    int any_image = 0;
    const double ybw = bw->distance_from_coast;
    for (size_t g = 0; g < ng && st == LW_OK; ++g) {
        const lw_wf_coefficients *cj = &c[order[g0 + g].index];
        double complex *cd = coef + g * 2 * (size_t)M;
        batch_component *b = &bcs[g];
        b->cos_d = cos(cj->direction);
        b->sin_d = sin(cj->direction);
        b->with_t = cj->transmission != 0;
        b->other_t = b->with_t && cj->transmitted_direction != cj->direction;
        b->lee_factor = -cj->transmission * cexp(I * k * ybw * b->sin_d) *
                        cexp(-I * k * ybw * sin(cj->transmitted_direction));
        st = lw_strip_operator_density(op, cj->direction, cd, err);
        if (st == LW_OK && b->other_t)
            st = lw_strip_operator_density(op, cj->transmitted_direction, cd + M, err);
        any_image |= cj->coast_reflection != 0;
    }
    if (st < 0)
        goto done;
    for (size_t p0 = 0; p0 < n_pts; p0 += BATCH_POINTS) {
        size_t np = n_pts - p0 < BATCH_POINTS ? n_pts - p0 : BATCH_POINTS;
        for (size_t p = 0; p < np; ++p) {
            lw_strip_operator_mode_fields(op, xs[p0 + p], ys[p0 + p], modes + p * M);
            if (any_image)
                lw_strip_operator_mode_fields(op, xs[p0 + p], -ys[p0 + p], image + p * M);
        }
        for (size_t g = 0; g < ng; ++g) {
            size_t j = order[g0 + g].index;
            const lw_wf_coefficients *cj = &c[j];
            const batch_component *b = &bcs[g];
            const double complex *cd = coef + g * 2 * (size_t)M, *ct = cd + M;
            double y_last = NAN;
            double complex ey = 0;
            for (size_t p = 0; p < np; ++p) {
                double x = xs[p0 + p], y = ys[p0 + p];
                /* incident e^{i k (x cos + y sin)} at (x, y) and at the image (x, -y); a map's
                 * rows share y */
                double complex ex = cexp(I * k * x * b->cos_d);
                if (y != y_last) {
                    ey = cexp(I * k * y * b->sin_d);
                    y_last = y;
                }
                double complex d, t, d_image = 0, t_image = 0;
                batch_without_coast(wf, cj, b, k, modes + p * M, cd, ct, M, ex * ey, x, y, &d,
                                    &t);
                if (cj->coast_reflection != 0)
                    batch_without_coast(wf, cj, b, k, image + p * M, cd, ct, M, ex * conj(ey), x,
                                        -y, &d_image, &t_image);
                lw_wf_parts parts = {.diffracted = d, .transmitted = t,
                                     .reflected = cj->coast_reflection * (d_image + t_image)};
                parts.total = d + t + parts.reflected;
                sink(ctx, j, p0 + p, &parts);
            }
        }
        *done += (long)(ng * np);
        report_progress(wf, *done, total);
    }
done:
    lw_free(bcs);
    lw_free(coef);
    lw_free(modes);
    lw_free(image);
    lw_strip_operator_free(&op);
    return st;
}

/* ---- Batched two-head superposition (k L_b >= LW_WF_BEM_MAX_KL) ---------------------------
 * lw_detached_breakwater_field (sommerfeld.h) per component and point costs four complex erfc
 * and a dozen trigonometric functions, most of which depend on the point or the direction alone.
 * Written with f(s) = e^{i pi s^2/2} A(-s) (s <= 0; 1 - that of -s for s > 0, sommerfeld.h) and
 * pi s_1^2/2 = k r (1 - cos(phi - alpha)), pi s_2^2/2 = k r (1 - cos(phi + alpha)), each head's
 * incident term f(s_1) e^{i k r cos(phi - alpha)} x head phase is
 *     s_1 <= 0:  P A(|s_1|),     s_1 > 0:  I - P A(|s_1|),     P = head phase x e^{i k r},
 * with I = e^{i k (x cos theta + y sin theta)} the incident wave at the point, and the reflected
 * term the same with s_2 and the reflected plane wave R = e^{i k (x cos theta + (2 y_bw - y)
 * sin theta)}.  So per point: the heads' polar geometry (once), e^{i k r} (once per wavenumber);
 * per direction: the head phases and half-angles (once per component); per component and point:
 * e^{i k x cos theta}, e^{i k y sin theta} and four reads of the table of A.  U = A_I + K B_R is
 * linear in the face reflection K, as the per-point path's face_diffraction.  Agreement with
 * lw_wavefield_point: the table's error (5.5e-13) times the eight terms, ~1e-12
 * (tests/wavefield/test_wavefield_batch.c). */

/* per point and side (the point, or its coast image (x, -y)): the polar geometry of both heads
 * (head 0: left, (-L/2, y_bw), breakwater toward +x; head 1: right, (L/2, y_bw), toward -x) */
typedef struct sup_point {
    double y; /* the y the superposition sees: a point on y = y_bw is taken from the lee */
    double r[2], cos_half[2], sin_half[2];
} sup_point;

static void sup_point_init(const lw_breakwater *b, double x, double y, sup_point *sp)
{
    const double half = 0.5 * b->length, ybw = b->distance_from_coast;
    if (y == ybw) /* as lw_detached_breakwater_field */
        y = nextafter(ybw, -INFINITY);
    sp->y = y;
    for (int h = 0; h < 2; ++h) {
        double dx = x - (h ? half : -half), dy = y - ybw;
        sp->r[h] = hypot(dx, dy);
        double phi = fmod(atan2(dy, dx) - (h ? M_PI : 0.0), 2.0 * M_PI);
        if (phi < 0)
            phi += 2.0 * M_PI;
        sp->cos_half[h] = cos(0.5 * phi);
        sp->sin_half[h] = sin(0.5 * phi);
    }
}

/* per direction theta at wavenumber k */
typedef struct sup_direction {
    double cos_d, sin_d;
    double cos_from[2], sin_from[2]; /* half the angle the wave comes from, in each head's frame */
    double complex head_phase[2];    /* e^{i k (x_h cos theta + y_bw sin theta)} */
    double complex mirror;           /* e^{2 i k y_bw sin theta} */
} sup_direction;

static void sup_direction_init(const lw_breakwater *b, double k, double theta, sup_direction *d)
{
    const double half = 0.5 * b->length, ybw = b->distance_from_coast;
    d->cos_d = cos(theta);
    d->sin_d = sin(theta);
    for (int h = 0; h < 2; ++h) {
        double x_head = h ? half : -half;
        double from = fmod(theta - (h ? M_PI : 0.0) + M_PI, 2.0 * M_PI);
        if (from < 0)
            from += 2.0 * M_PI;
        d->cos_from[h] = cos(0.5 * from);
        d->sin_from[h] = sin(0.5 * from);
        d->head_phase[h] = cexp(I * k * (x_head * d->cos_d + ybw * d->sin_d));
    }
    d->mirror = cexp(2.0 * I * k * ybw * d->sin_d);
}

/* per point and side at wavenumber k: 2 sqrt(k r / pi) and e^{i k r} of each head */
typedef struct sup_wave {
    double root[2];
    double complex ekr[2];
    const double complex *table; /* lw_sommerfeld_aux_table() */
} sup_wave;

static void sup_wave_init(double k, const sup_point *sp, sup_wave *w)
{
    w->table = lw_sommerfeld_aux_table();
    for (int h = 0; h < 2; ++h) {
        w->root[h] = 2.0 * sqrt(k * sp->r[h] / M_PI);
        w->ekr[h] = cexp(I * k * sp->r[h]);
    }
}

/* the incident (*a) and reflected (*b) parts of the superposition, U = a + K b; ex, ey the
 * factors e^{i k x cos theta}, e^{i k sp->y sin theta} */
static void sup_field(const sup_direction *d, const sup_point *sp, const sup_wave *w,
                      double complex ex, double complex ey, double ybw, double complex *a,
                      double complex *b)
{
    const double complex *table = w->table;
    const double complex inc = ex * ey, ref = ex * d->mirror * conj(ey);
    double complex sa = 0, sb = 0;
    for (int h = 0; h < 2; ++h) {
        double cc = sp->cos_half[h] * d->cos_from[h], ss = sp->sin_half[h] * d->sin_from[h];
        double s1 = w->root[h] * (cc + ss), s2 = w->root[h] * (cc - ss);
        double complex p = d->head_phase[h] * w->ekr[h];
        double complex t1 = p * lw_sommerfeld_aux_from(table, fabs(s1));
        double complex t2 = p * lw_sommerfeld_aux_from(table, fabs(s2));
        sa += s1 > 0 ? inc - t1 : t1;
        sb += s2 > 0 ? ref - t2 : t2;
    }
    if (sp->y > ybw) { /* the infinite wall's field, counted by both heads */
        sa -= inc;
        sb -= ref;
    }
    *a = sa;
    *b = sb;
}

/* per component of a superposition group */
typedef struct sup_component {
    sup_direction dir, dir_t; /* theta, theta_t */
    int with_t, other_t;      /* T != 0; theta_t != theta */
    double complex lee;       /* T e^{i k y_bw sin theta} */
    double complex back_t;    /* e^{-i k y_bw sin theta_t} */
} sup_component;

/* diffracted + transmitted of one component on one side (y: the side's own y), as
 * field_without_coast; ex, ey the factors e^{i k x cos theta}, e^{i k sp->y sin theta} and
 * ex_t, ey_t those of theta_t (used when other_t; the caller shares them between the point and
 * its image) */
static void sup_side(const lw_wf_coefficients *c, const sup_component *sc, double ybw, double y,
                     const sup_point *sp, const sup_wave *w, double complex ex, double complex ey,
                     double complex ex_t, double complex ey_t, double complex *d, double complex *t)
{
    const double complex K = c->face_reflection;
    double complex a, b;
    sup_field(&sc->dir, sp, w, ex, ey, ybw, &a, &b);
    *d = a + K * b;
    *t = 0;
    if (sc->with_t && y < ybw) {
        /* transmitted_part: T e^{i k y_bw sin theta} [I_t - U(theta_t) e^{-i k y_bw sin theta_t}],
         * I_t = e^{i k (x cos theta_t + y sin theta_t)} e^{-i k y_bw sin theta_t} */
        double complex plane = ex * ey, u_t = *d;
        if (sc->other_t) {
            sup_field(&sc->dir_t, sp, w, ex_t, ey_t, ybw, &a, &b);
            u_t = a + K * b;
            plane = ex_t * ey_t;
        }
        *t = sc->lee * sc->back_t * (plane - u_t);
    }
}

/* One wavenumber group (order[g0..g1), all with k L_b >= LW_WF_BEM_MAX_KL) at every point;
 * geom[2 p + side] the points' head geometry. */
static int batch_sup_group(const lw_wavefield *wf, const lw_wf_coefficients *c,
                           const keyed_component *order, size_t g0, size_t g1, size_t n_pts,
                           const double *xs, const double *ys, const sup_point *geom,
                           parts_sink sink, void *ctx, long *done, long total, lw_error *err)
{
    const lw_breakwater *bw = &wf->breakwater;
    const double k = order[g0].k, ybw = bw->distance_from_coast;
    const size_t ng = g1 - g0;
    sup_component *scs = lw_malloc((ng ? ng : 1) * sizeof *scs);
    if (!scs)
        return lw_fail(err, LW_ENOMEM, "out of memory (wave-field batch, %zu components)", ng);
    for (size_t g = 0; g < ng; ++g) {
        const lw_wf_coefficients *cj = &c[order[g0 + g].index];
        sup_component *sc = &scs[g];
        sup_direction_init(bw, k, cj->direction, &sc->dir);
        sc->with_t = cj->transmission != 0;
        sc->other_t = sc->with_t && cj->transmitted_direction != cj->direction;
        if (sc->other_t)
            sup_direction_init(bw, k, cj->transmitted_direction, &sc->dir_t);
        sc->lee = cj->transmission * cexp(I * k * ybw * sin(cj->direction));
        sc->back_t = cexp(-I * k * ybw * sin(cj->transmitted_direction));
    }
    sup_wave w[BATCH_POINTS], wi[BATCH_POINTS];
    for (size_t p0 = 0; p0 < n_pts; p0 += BATCH_POINTS) {
        size_t np = n_pts - p0 < BATCH_POINTS ? n_pts - p0 : BATCH_POINTS;
        for (size_t q = 0; q < np; ++q) {
            sup_wave_init(k, &geom[2 * (p0 + q)], &w[q]);
            sup_wave_init(k, &geom[2 * (p0 + q) + 1], &wi[q]);
        }
        for (size_t g = 0; g < ng; ++g) {
            size_t j = order[g0 + g].index;
            const lw_wf_coefficients *cj = &c[j];
            const sup_component *sc = &scs[g];
            double y_last = NAN;
            double complex ey = 0, ey_t = 0, ex_t = 0;
            for (size_t q = 0; q < np; ++q) {
                const size_t p = p0 + q;
                const double x = xs[p], y = ys[p];
                const sup_point *sp = &geom[2 * p], *si = &geom[2 * p + 1];
                double complex ex = cexp(I * k * x * sc->dir.cos_d);
                if (sc->other_t)
                    ex_t = cexp(I * k * x * sc->dir_t.cos_d);
                if (sp->y != y_last) { /* a map's rows share y */
                    ey = cexp(I * k * sp->y * sc->dir.sin_d);
                    if (sc->other_t)
                        ey_t = cexp(I * k * sp->y * sc->dir_t.sin_d);
                    y_last = sp->y;
                }
                double complex d, t, d_image = 0, t_image = 0;
                sup_side(cj, sc, ybw, y, sp, &w[q], ex, ey, ex_t, ey_t, &d, &t);
                if (cj->coast_reflection != 0) {
                    /* the image (x, -y) never lies on y = y_bw: e^{-i k y sin theta}, the
                     * conjugate unless the point's y was moved off the line */
                    double complex ey_image =
                        sp->y == y ? conj(ey) : cexp(I * k * si->y * sc->dir.sin_d);
                    double complex ey_t_image = 0;
                    if (sc->other_t)
                        ey_t_image = sp->y == y ? conj(ey_t) : cexp(I * k * si->y * sc->dir_t.sin_d);
                    sup_side(cj, sc, ybw, -y, si, &wi[q], ex, ey_image, ex_t, ey_t_image, &d_image,
                             &t_image);
                }
                lw_wf_parts parts = {.diffracted = d, .transmitted = t,
                                     .reflected = cj->coast_reflection * (d_image + t_image)};
                parts.total = d + t + parts.reflected;
                sink(ctx, j, p, &parts);
            }
        }
        *done += (long)(ng * np);
        report_progress(wf, *done, total);
    }
    lw_free(scs);
    return LW_OK;
}

/* Every component c[0..n_comp) at every point; sink receives each (component, point). */
static int field_batch(const lw_wavefield *wf, const lw_wf_coefficients *c, size_t n_comp,
                       size_t n_pts, const double *xs, const double *ys, parts_sink sink,
                       void *ctx, lw_error *err)
{
    keyed_component *order = lw_malloc((n_comp ? n_comp : 1) * sizeof *order);
    if (!order)
        return lw_fail(err, LW_ENOMEM, "out of memory (%zu wave components)", n_comp);
    for (size_t j = 0; j < n_comp; ++j)
        order[j] = (keyed_component){c[j].wavenumber, j};
    qsort(order, n_comp, sizeof *order, compare_keyed);
    long done = 0, total = (long)(n_comp * n_pts);
    int st = LW_OK;
    sup_point *geom = NULL; /* the points' head geometry, made at the first superposition group */
    for (size_t g0 = 0, g1; g0 < n_comp && st == LW_OK; g0 = g1) {
        /* component frequencies computed along different paths agree to rounding (as the
         * BEM cache) */
        double k0 = order[g0].k;
        for (g1 = g0 + 1; g1 < n_comp && order[g1].k - k0 <= 1e-12 * k0; ++g1)
            ;
        if (lw_wavefield_uses_bem(wf, k0)) {
            st = batch_bem_group(wf, c, order, g0, g1, n_pts, xs, ys, sink, ctx, &done, total,
                                 err);
            continue;
        }
        /* the superposition, batched per wavenumber on the points' head geometry */
        if (!geom) {
            geom = lw_malloc((n_pts ? 2 * n_pts : 1) * sizeof *geom);
            if (!geom) {
                st = lw_fail(err, LW_ENOMEM, "out of memory (wave-field batch, %zu points)", n_pts);
                break;
            }
            for (size_t p = 0; p < n_pts; ++p) {
                sup_point_init(&wf->breakwater, xs[p], ys[p], &geom[2 * p]);
                sup_point_init(&wf->breakwater, xs[p], -ys[p], &geom[2 * p + 1]);
            }
        }
        st = batch_sup_group(wf, c, order, g0, g1, n_pts, xs, ys, geom, sink, ctx, &done, total,
                             err);
    }
    lw_free(geom);
    lw_free(order);
    return st;
}

/* Coefficients of all components of a sea (first-order then long waves), allocated once. */
static int component_coefficients(const lw_wavefield *wf, const lw_sea_components *comps,
                                  const lw_sea_state *sea, lw_wf_coefficients **out,
                                  unsigned *flags, lw_error *err)
{
    size_t n = (size_t)comps->n_first + (size_t)comps->n_long;
    *out = NULL;
    lw_wf_coefficients *c = lw_malloc((n ? n : 1) * sizeof *c);
    if (!c)
        return lw_fail(err, LW_ENOMEM, "out of memory (%zu component coefficients)", n);
    for (size_t i = 0; i < n; ++i) {
        int is_long = i >= (size_t)comps->n_first;
        size_t m = i - (size_t)comps->n_first;
        double omega = is_long ? comps->long_omega[m] : comps->omega[i];
        double theta = is_long ? comps->long_direction[m] : comps->direction[i];
        int st = coefficients(wf, omega, theta, sea->hs, sea->tp, is_long, 0, &c[i], err);
        if (st < 0) {
            lw_free(c);
            return st;
        }
        if (flags)
            *flags |= c[i].flags;
    }
    *out = c;
    return LW_OK;
}

typedef struct transfer_sink {
    int n_first, n_long;
    lw_wf_parts *first, *longw;
} transfer_sink;

static void store_transfer(void *ctx, size_t comp, size_t point, const lw_wf_parts *parts)
{
    transfer_sink *t = ctx;
    if (comp < (size_t)t->n_first) {
        if (t->first)
            t->first[point * t->n_first + comp] = *parts;
    } else if (t->longw) {
        t->longw[point * t->n_long + (comp - t->n_first)] = *parts;
    }
}

/* the points of the probes, for the batch */
static int probe_points(int n_probes, const lw_probe *probes, double **xs, double **ys,
                        lw_error *err)
{
    size_t n = n_probes > 0 ? (size_t)n_probes : 1;
    *xs = lw_malloc(n * sizeof **xs);
    *ys = lw_malloc(n * sizeof **ys);
    if (!*xs || !*ys) {
        lw_free(*xs);
        lw_free(*ys);
        *xs = *ys = NULL;
        return lw_fail(err, LW_ENOMEM, "out of memory (%d probes)", n_probes);
    }
    for (int p = 0; p < n_probes; ++p) {
        (*xs)[p] = probes[p].x;
        (*ys)[p] = probes[p].y;
    }
    return LW_OK;
}

int lw_wavefield_component_transfer(const lw_wavefield *wf, const lw_sea_components *comps,
                                    const lw_sea_state *sea, int n_probes,
                                    const lw_probe *probes, lw_wf_parts *first,
                                    lw_wf_parts *longw, unsigned *flags, lw_error *err)
{
    lw_wf_coefficients *c;
    LW_TRY(component_coefficients(wf, comps, sea, &c, flags, err));
    double *xs, *ys;
    int st = probe_points(n_probes, probes, &xs, &ys, err);
    if (st == LW_OK) {
        transfer_sink t = {comps->n_first, comps->n_long, first, longw};
        /* only the components asked for */
        size_t off = first ? 0 : (size_t)comps->n_first;
        size_t n = (longw ? (size_t)comps->n_first + comps->n_long : (size_t)comps->n_first) - off;
        if (first || longw) {
            if (off) {
                /* store_transfer indexes components from the first-order ones: shift back */
                t.n_first = 0;
                t.first = NULL;
            }
            st = field_batch(wf, c + off, n, (size_t)n_probes, xs, ys, store_transfer, &t, err);
        }
        lw_free(xs);
        lw_free(ys);
    }
    lw_free(c);
    return st;
}

typedef struct hs_sink {
    const lw_sea_components *comps;
    double *var_short, *var_long;
} hs_sink;

static void add_variance(void *ctx, size_t comp, size_t point, const lw_wf_parts *parts)
{
    hs_sink *h = ctx;
    const lw_sea_components *cs = h->comps;
    /* a^2 |total|^2 / 2 without the square root of cabs */
    double re = creal(parts->total), im = cimag(parts->total), mod2 = re * re + im * im;
    if (comp < (size_t)cs->n_first) {
        double a = cs->amplitude[comp];
        h->var_short[point] += 0.5 * a * a * mod2;
    } else {
        double a = cs->long_amplitude[comp - cs->n_first];
        h->var_long[point] += 0.5 * a * a * mod2;
    }
}

int lw_wavefield_hs(const lw_wavefield *wf, const lw_sea_components *comps,
                    const lw_sea_state *sea, int n_points, const double *xs, const double *ys,
                    double *hs_short, double *hs_long, unsigned *flags, lw_error *err)
{
    lw_wf_coefficients *c;
    LW_TRY(component_coefficients(wf, comps, sea, &c, flags, err));
    /* random phases: the components add in variance */
    for (int i = 0; i < n_points; ++i)
        hs_short[i] = hs_long[i] = 0.0;
    hs_sink h = {comps, hs_short, hs_long};
    int st = field_batch(wf, c, (size_t)comps->n_first + (size_t)comps->n_long,
                         n_points > 0 ? (size_t)n_points : 0, xs, ys, add_variance, &h, err);
    for (int i = 0; i < n_points; ++i) {
        hs_short[i] = 4.0 * sqrt(hs_short[i]);
        hs_long[i] = 4.0 * sqrt(hs_long[i]);
    }
    lw_free(c);
    return st;
}
