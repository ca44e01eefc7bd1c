/* downtime.c: berth downtime over a wave climate (see downtime.h for the model). */
#include "downtime.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lw_alloc.h"
#include "lw_runner.h"
#include "spectrum.h"

const char *const lw_dt_criterion_names[LW_DT_MAX_CRITERIA] = {
    "surge", "sway", "heave", "roll", "pitch", "yaw",
    "line_tension_tail", "line_tension_wire", "fender_reaction"};

/* ---- statistics ---- */
double lw_dt_rayleigh_exceedance(double x, double m0)
{
    if (!(m0 > 0))
        return x < 0 ? 1.0 : 0.0;
    return x <= 0 ? 1.0 : exp(-x * x / (2.0 * m0));
}

double lw_dt_max_exceedance(double x, double m0, double n)
{
    double q = lw_dt_rayleigh_exceedance(x, m0);
    /* 1 - (1 - q)^n without cancellation for small q */
    return -expm1(n * log1p(-fmin(q, 1.0 - 1e-300)));
}

double lw_dt_expected_max_factor(double n_crossings)
{
    double n = n_crossings < 2.0 ? 2.0 : n_crossings;
    double s = sqrt(2.0 * log(n));
    return s + LW_DT_EULER_GAMMA / s;
}

double lw_dt_normal_cdf(double z) { return 0.5 * erfc(-z / sqrt(2.0)); }

/* ---- parameters ---- */
void lw_downtime_params_defaults(lw_downtime_params *p)
{
    memset(p, 0, sizeof *p);
    p->duration_h = 3.0;
    p->has_target = 0;
    p->target_pct = NAN;
    p->reference_hs = 2.5;
    p->tp_nodes = 4;
    p->hs_nodes = 4;
    p->spectrum = LW_WF_SPECTRUM_PM;
    p->gamma = 3.3;
    p->s_max = 0;
    p->direction_bins = 1;
    p->tail_mbl_fraction = 0.50;
    p->wire_mbl = 0;
    p->wire_mbl_fraction = 0.55;
    p->fender_rated_reaction = 0;
}

#define RANGE(key, v, lo, hi)                                                                 \
    do {                                                                                      \
        if (!((v) >= (lo) && (v) <= (hi)))                                                    \
            return lw_fail_key(err, LW_EINVAL, key, "%s = %g: must be in [%g, %g]", key,      \
                               (double)(v), (double)(lo), (double)(hi));                      \
    } while (0)

int lw_downtime_params_validate(const lw_downtime_params *p, lw_error *err)
{
    RANGE("downtime.duration_h", p->duration_h, 0.01, 1000.0);
    if (p->has_target)
        RANGE("downtime.target_pct", p->target_pct, 0.0, 100.0);
    RANGE("downtime.reference_hs", p->reference_hs, 0.1, 20.0);
    RANGE("downtime.tp_nodes", p->tp_nodes, 1, LW_DT_MAX_NODES);
    RANGE("downtime.hs_nodes", p->hs_nodes, 1, LW_DT_MAX_NODES);
    RANGE("climate.gamma", p->gamma, 1.0, 10.0);
    RANGE("climate.spreading_s_max", p->s_max, 0.0, 200.0);
    RANGE("climate.direction_bins", p->direction_bins, 1, 36);
    RANGE("downtime.loads.tail_mbl_fraction", p->tail_mbl_fraction, 0.01, 1.0);
    RANGE("downtime.loads.wire_mbl_fraction", p->wire_mbl_fraction, 0.01, 1.0);
    RANGE("downtime.loads.wire_mbl", p->wire_mbl, 0.0, 1e9);
    RANGE("downtime.loads.fender_rated_reaction", p->fender_rated_reaction, 0.0, 1e9);
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
        if (p->motions.has[m] && !(p->motions.limit[m] > 0 && isfinite(p->motions.limit[m]))) {
            char key[64];
            snprintf(key, sizeof key, "downtime.limits.%s", lw_dt_motion_names[m]);
            return lw_fail_key(err, LW_EINVAL, key, "%s = %g: must be > 0", key,
                               p->motions.limit[m]);
        }
    return LW_OK;
}

/* ---- mooring loads, linear about the working point ---- */
int lw_dt_loads_create(lw_dt_loads *l, const lw_terminal_params *tp, lw_error *err)
{
    memset(l, 0, sizeof *l);
    lw_terminal_mooring m;
    LW_TRY(lw_terminal_mooring_create(&m, &tp->ship, &tp->mooring, err));
    l->n_lines = m.n_lines;
    l->tail_mbl = tp->mooring.tail_mbl;
    for (int i = 0; i < m.n_lines; ++i) {
        double d[3] = {m.bollard[i][0] - m.fairlead[i][0], m.bollard[i][1] - m.fairlead[i][1],
                       m.bollard[i][2] - m.fairlead[i][2]};
        double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), T, k;
        LW_TRY(lw_terminal_line_tension(&m, i, len, &T, &k, err));
        /* fairlead p = q_xy + R(psi) r: dp/dq = [[1, 0, -r_y], [0, 1, r_x]] at q = 0; the
         * line length |bollard - p| changes by -(d . dp) / len */
        double ux = d[0] / len, uy = d[1] / len, rx = m.fairlead[i][0], ry = m.fairlead[i][1];
        l->line_t0[i] = T;
        l->line_grad[i][0] = -k * ux;
        l->line_grad[i][1] = -k * uy;
        l->line_grad[i][2] = -k * (-ux * ry + uy * rx);
    }
    /* fender f: F = P - k_f (Y + x_f psi) (terminal_mooring.c: compression grows toward the
     * jetty, -y), with the fender's own stiffness: the linearisation about the mean contact;
     * the mooring's stiffness uses k_f times the contact fraction instead */
    l->n_fenders = m.n_fenders;
    l->fender_p0 = m.fender_preload;
    for (int f = 0; f < m.n_fenders; ++f) {
        l->fender_grad[f][0] = 0;
        l->fender_grad[f][1] = -tp->mooring.fender_stiffness;
        l->fender_grad[f][2] = -tp->mooring.fender_stiffness * m.fender_x[f];
    }
    return LW_OK;
}

void lw_dt_criteria_init(lw_dt_criteria *c, const lw_downtime_params *p, const lw_dt_loads *l)
{
    memset(c, 0, sizeof *c);
    char dur[32];
    snprintf(dur, sizeof dur, "%g h", p->duration_h);
    for (int k = 0; k < LW_DT_MAX_CRITERIA; ++k)
        c->limit[k] = NAN;
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m) {
        c->peak_to_peak[m] = !p->motions.has[m] || p->motions.peak_to_peak[m];
        snprintf(c->unit[m], sizeof c->unit[m], "%s", m >= LW_DT_ROLL ? "deg" : "m");
        snprintf(c->quantity[m], sizeof c->quantity[m], "expected maximum %s %s in %s",
                 lw_dt_motion_names[m],
                 !p->motions.has[m] || p->motions.peak_to_peak[m] ? "peak-to-peak" : "amplitude",
                 dur);
        if (!p->motions.has[m])
            continue;
        c->used[m] = 1;
        c->limit[m] = p->motions.limit[m];
        snprintf(c->source[m], sizeof c->source[m], "%s",
                 p->motions.user[m] ? "user (downtime.limits)" : p->motions.source);
    }
    int k = LW_DT_CRIT_TAIL;
    c->used[k] = 1;
    c->limit[k] = p->tail_mbl_fraction * l->tail_mbl;
    snprintf(c->unit[k], sizeof c->unit[k], "N");
    snprintf(c->quantity[k], sizeof c->quantity[k], "expected maximum line tension in %s", dur);
    snprintf(c->source[k], sizeof c->source[k], "OCIMF MEG4 %g %% of the tail MBL",
             100 * p->tail_mbl_fraction);
    k = LW_DT_CRIT_WIRE;
    snprintf(c->unit[k], sizeof c->unit[k], "N");
    snprintf(c->quantity[k], sizeof c->quantity[k], "expected maximum line tension in %s", dur);
    if (p->wire_mbl > 0) {
        c->used[k] = 1;
        c->limit[k] = p->wire_mbl_fraction * p->wire_mbl;
        snprintf(c->source[k], sizeof c->source[k], "OCIMF MEG4 %g %% of the wire MBL",
                 100 * p->wire_mbl_fraction);
    } else
        snprintf(c->source[k], sizeof c->source[k], "not evaluated: downtime.loads.wire_mbl not given");
    k = LW_DT_CRIT_FENDER;
    snprintf(c->unit[k], sizeof c->unit[k], "N");
    snprintf(c->quantity[k], sizeof c->quantity[k], "expected maximum fender reaction in %s", dur);
    if (p->fender_rated_reaction > 0) {
        c->used[k] = 1;
        c->limit[k] = p->fender_rated_reaction;
        snprintf(c->source[k], sizeof c->source[k], "the fender's rated reaction");
    } else
        snprintf(c->source[k], sizeof c->source[k],
                 "not evaluated: downtime.loads.fender_rated_reaction not given");
}

/* ---- one row ---- */
void lw_dt_response_covariances(lw_dt_response *r, const lw_terminal_moments *m)
{
    /* q index -> terminal mode: surge 0, sway 1, yaw 5; the moments' yaw is in deg */
    static const int mode[3] = {0, 1, 5};
    static const int pair[3][3] = {{-1, 0, 1}, {0, -1, 2}, {1, 2, -1}};
    const double rad = M_PI / 180.0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            if (a == b) {
                double sc = a == 2 ? rad * rad : 1.0;
                r->cov1[a][a] = m->var1[mode[a]] * sc;
                r->cov2_1[a][a] = m->m2_1[mode[a]] * sc;
                r->covlf[a][a] = m->varlf[mode[a]] * sc;
                r->cov2lf[a][a] = m->m2lf[mode[a]] * sc;
            } else {
                int c = pair[a][b];
                r->cov1[a][b] = m->cross1[c];
                r->cov2_1[a][b] = m->cross2_1[c];
                r->covlf[a][b] = m->crosslf[c];
                r->cov2lf[a][b] = m->cross2lf[c];
            }
        }
    r->has_cov = 1;
}

void lw_dt_load_statistics(const lw_dt_response *r, const double g[3], double *sd, double *tz)
{
    double v = 0, m2 = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            v += g[a] * g[b] * (r->cov1[a][b] + r->covlf[a][b]);
            m2 += g[a] * g[b] * (r->cov2_1[a][b] + r->cov2lf[a][b]);
        }
    /* a quadratic form of covariance matrices: >= 0 up to round-off */
    v = fmax(v, 0.0);
    m2 = fmax(m2, 0.0);
    *sd = sqrt(v);
    *tz = v > 0 && m2 > 0 ? 2 * M_PI * sqrt(v / m2) : 0.0;
}

/* A load's standard deviation for the row, and its expected-maximum factor in *fac: from the
 * motions' covariances when the row has them (its own T_z), else the bound
 * sum_j |g_j| sigma_j (sq[j] the motions' sigma) with the wave spectrum's factor fac_bound. */
static double load_sigma(const lw_dt_response *r, const double g[3], const double sq[3],
                         double fac_bound, double duration_s, double *fac)
{
    double s = 0;
    *fac = fac_bound;
    if (r->has_cov) {
        double tz;
        lw_dt_load_statistics(r, g, &s, &tz);
        *fac = lw_dt_expected_max_factor(tz > 0 ? duration_s / tz : 2.0);
    } else
        for (int j = 0; j < 3; ++j)
            s += fabs(g[j]) * sq[j];
    return s;
}

void lw_dt_evaluate(const lw_dt_criteria *crit, const lw_dt_loads *loads, double duration_s,
                    const lw_dt_response *r, lw_dt_row_result *out)
{
    memset(out, 0, sizeof *out);
    double sd[LW_DT_N_MOTIONS], n_cross[LW_DT_N_MOTIONS];
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m) {
        double m0 = r->var1[m] + r->varlf[m];
        /* m2 per part: m0 (2 pi / T_z)^2 (Rice), the parts independent */
        double w1 = r->tz1[m] > 0 ? 2 * M_PI / r->tz1[m] : 0, wl = r->tzlf[m] > 0 ? 2 * M_PI / r->tzlf[m] : 0;
        double m2 = r->var1[m] * w1 * w1 + r->varlf[m] * wl * wl;
        double tz = m0 > 0 && m2 > 0 ? 2 * M_PI * sqrt(m0 / m2) : 0;
        n_cross[m] = tz > 0 ? duration_s / tz : 2.0;
        sd[m] = sqrt(fmax(m0, 0));
        out->sig[m] = 4.0 * sd[m];
        double amax = sd[m] * lw_dt_expected_max_factor(n_cross[m]);
        out->max[m] = crit->peak_to_peak[m] ? 2.0 * amax : amax;
        out->ratio[m] = crit->used[m] ? out->max[m] / crit->limit[m] : NAN;
    }
    /* loads: q = (surge, sway, yaw in rad).  With the covariances (transfer functions) a
     * load's transfer function is g . X(omega) per part, its variance g^T C g and its T_z its
     * own (Rice); without them (node scheme) the standard deviation of the linear combination
     * is bounded by the sum of its parts (fully correlated, worst sign: conservative, by
     * Cauchy-Schwarz), with N of the fastest of surge, sway, yaw */
    double sq[3] = {sd[LW_DT_SURGE], sd[LW_DT_SWAY], sd[LW_DT_YAW] * M_PI / 180.0};
    double n_load = fmax(n_cross[LW_DT_SURGE], fmax(n_cross[LW_DT_SWAY], n_cross[LW_DT_YAW]));
    double fac_bound = lw_dt_expected_max_factor(n_load);
    out->loads_bound = !r->has_cov;
    out->tension_max = 0;
    for (int i = 0; i < loads->n_lines; ++i) {
        double fac, s = load_sigma(r, loads->line_grad[i], sq, fac_bound, duration_s, &fac);
        out->line_sigma[i] = s;
        double tmax = loads->line_t0[i] + fac * s;
        if (tmax > out->tension_max) {
            out->tension_max = tmax;
            out->tension_sig = loads->line_t0[i] + 2.0 * s;
            out->tension_sd = s;
        }
    }
    out->fender_max = 0;
    out->contact_loss = 0;
    for (int f = 0; f < loads->n_fenders; ++f) {
        double fac, s = load_sigma(r, loads->fender_grad[f], sq, fac_bound, duration_s, &fac);
        out->fender_sigma[f] = s;
        double fmaxv = loads->fender_p0 + fac * s;
        if (fmaxv > out->fender_max) {
            out->fender_max = fmaxv;
            out->fender_sig = loads->fender_p0 + 2.0 * s;
            out->fender_sd = s;
        }
        /* one-sided fender: the linear model's force is Gaussian about the preload; the
         * fraction of the time it would pull (F < 0) is the contact-loss probability */
        double loss = s > 0 ? lw_dt_normal_cdf(-loads->fender_p0 / s) : 0.0;
        if (loss > out->contact_loss)
            out->contact_loss = loss;
    }
    out->ratio[LW_DT_CRIT_TAIL] = crit->used[LW_DT_CRIT_TAIL] ? out->tension_max / crit->limit[LW_DT_CRIT_TAIL] : NAN;
    out->ratio[LW_DT_CRIT_WIRE] = crit->used[LW_DT_CRIT_WIRE] ? out->tension_max / crit->limit[LW_DT_CRIT_WIRE] : NAN;
    out->ratio[LW_DT_CRIT_FENDER] = crit->used[LW_DT_CRIT_FENDER] ? out->fender_max / crit->limit[LW_DT_CRIT_FENDER] : NAN;
    out->governing = -1;
    double best = -1;
    for (int k = 0; k < LW_DT_MAX_CRITERIA; ++k)
        if (crit->used[k] && out->ratio[k] > best) {
            best = out->ratio[k];
            out->governing = k;
        }
    out->exceeded = best > 1.0;
}

/* ---- response surfaces: per layout x direction x node ---- */
typedef struct surface_node {
    double var1[LW_DT_N_MOTIONS], varlf[LW_DT_N_MOTIONS]; /* per H_ref^2, H_ref^4 */
    double tzlf[LW_DT_N_MOTIONS];
    unsigned flags;
} surface_node;

/* T_z / T_p of the first-order spectrum over the components' band (f_min..f_max x f_p) */
static int wave_tz_ratio(const lw_terminal_params *tp, double *ratio, lw_error *err)
{
    lw_spectrum s;
    if (tp->sea.spectrum == LW_WF_SPECTRUM_JONSWAP)
        LW_TRY(lw_spectrum_jonswap(&s, 1.0, 10.0, tp->sea.gamma, err));
    else
        LW_TRY(lw_spectrum_pierson_moskowitz(&s, 1.0, 10.0, err));
    double fp = 0.1, a = tp->sea.f_min_over_fp * fp, b = tp->sea.f_max_over_fp * fp;
    double m0 = 0, m2 = 0;
    int n = 4000;
    for (int i = 0; i < n; ++i) {
        double f = a + (b - a) * (i + 0.5) / n, S = lw_spectrum_density_hz(&s, f);
        m0 += S;
        m2 += S * f * f;
    }
    *ratio = sqrt(m0 / m2) / 10.0;
    return LW_OK;
}

typedef struct run_job {
    const lw_terminal_params *tp;
    const lw_downtime_params *dp;
    const lw_terminal_hull *hull;
    double K[3][3];
    lw_downtime_result *r;
    surface_node *nodes; /* [((layout * n_dir + dir) * n_hs_nodes + hs) * n_nodes + tp] */
    lw_terminal_params *params; /* one per runner worker (its own copy to set the sea in) */
    pthread_mutex_t lock;       /* guards the run count */
    int total;
} run_job;

/* one terminal run of the surface (lw_runner_item_fn) on worker t */
static int run_item(void *user, int t, long item, lw_error *err)
{
    run_job *job = user;
    lw_terminal_params *p = &job->params[t];
    const lw_downtime_result *r = job->r;
    double spec[3 * LW_TERMINAL_N_SPECTRUM];
    const int idx = (int)item;
    {
        int node = idx % r->n_nodes, hs_node = (idx / r->n_nodes) % r->n_hs_nodes;
        int dir = (idx / (r->n_nodes * r->n_hs_nodes)) % r->n_directions;
        int lay = idx / (r->n_nodes * r->n_hs_nodes * r->n_directions);
        *p = *job->tp;
        p->sea.hs = r->nodes_hs[hs_node];
        p->sea.tp = r->nodes_tp[node];
        const lw_dt_layout *L = &r->layouts[lay];
        double alpha = -r->directions_deg[dir]; /* the seed's angle (terminal.h) */
        lw_terminal_row row;
        int st = lw_terminal_layout(p, job->hull, (const double (*)[3])job->K, L->length,
                                    L->crest, &L->shore, alpha, &row, spec, err);
        surface_node sn;
        memset(&sn, 0, sizeof sn);
        if (st >= 0) {
            double h2 = p->sea.hs * p->sea.hs, h4 = h2 * h2;
            const double tot[6] = {row.surge_sig, row.sway_sig, row.heave_sig, row.roll_sig_deg,
                                   row.pitch_sig_deg, row.yaw_sig_deg};
            const double lf[6] = {row.surge_sig_lf, row.sway_sig_lf, row.heave_sig_lf,
                                  row.roll_sig_lf_deg, row.pitch_sig_lf_deg, row.yaw_sig_lf_deg};
            for (int m = 0; m < 6; ++m) {
                double vt = tot[m] * tot[m] / 16.0, vl = lf[m] * lf[m] / 16.0;
                sn.var1[m] = fmax(vt - vl, 0.0) / h2;
                sn.varlf[m] = vl / h4;
            }
            /* low-frequency T_z of surge, sway, yaw from the spectrum bins below the
             * first-order band (f < f_min f_p); heave, roll, pitch: that of sway (their
             * low-frequency part is the sway-coupled drift, and negligible) */
            double f_split = p->sea.f_min_over_fp / p->sea.tp;
            static const int mode_of[3] = {LW_DT_SURGE, LW_DT_SWAY, LW_DT_YAW};
            for (int e = 0; e < 3; ++e) {
                double m0 = 0, m2 = 0;
                for (int j = 0; j < LW_TERMINAL_N_SPECTRUM; ++j) {
                    double f = (j + 0.5) * LW_TERMINAL_SPECTRUM_DF;
                    if (f >= f_split)
                        break;
                    m0 += spec[e * LW_TERMINAL_N_SPECTRUM + j];
                    m2 += spec[e * LW_TERMINAL_N_SPECTRUM + j] * f * f;
                }
                sn.tzlf[mode_of[e]] = m0 > 0 && m2 > 0 ? sqrt(m0 / m2) : p->sea.tp;
            }
            sn.tzlf[LW_DT_HEAVE] = sn.tzlf[LW_DT_ROLL] = sn.tzlf[LW_DT_PITCH] = sn.tzlf[LW_DT_SWAY];
            sn.flags = row.flags;
        }
        if (st < 0) {
            lw_error_prefix(err, "downtime: terminal run for L_b %g m, R_c %g m, direction "
                            "%g deg, H_s %g m, T_p %g s: ", L->length, L->crest,
                            r->directions_deg[dir], r->nodes_hs[hs_node], r->nodes_tp[node]);
            lw_error_set_key(err, "downtime");
        } else
            job->nodes[idx] = sn; /* its own entry */
        pthread_mutex_lock(&job->lock);
        ++job->r->terminal_runs;
        pthread_mutex_unlock(&job->lock);
        return st;
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* nodes over sorted values v[0..n): the distinct values when there are at most `wanted`,
 * else `wanted` evenly spaced from the first to the last; returns the count, *exact 1 for
 * the table's own values */
static int pick_nodes(const double *v, int n, int wanted, double *nodes, int *exact)
{
    int n_distinct = 0;
    for (int i = 0; i < n; ++i)
        if (i == 0 || v[i] != v[i - 1]) {
            if (n_distinct < LW_DT_MAX_NODES)
                nodes[n_distinct] = v[i];
            n_distinct++;
        }
    if (n_distinct <= wanted) {
        *exact = 1;
        return n_distinct;
    }
    *exact = 0;
    for (int k = 0; k < wanted; ++k)
        nodes[k] = wanted > 1 ? v[0] + (v[n - 1] - v[0]) * k / (wanted - 1) : v[0];
    return wanted;
}

/* (downtime.h) interior slopes the weighted harmonic mean of the neighbouring secants (0 at
 * a local extremum), end slopes the end secants */
double lw_dt_pchip_at(const double *x, const double *y, int n, int k0, double t)
{
    if (n < 2)
        return y[0];
    double d[2];
    for (int e = 0; e < 2; ++e) {
        int k = k0 + e;
        double hl = k > 0 ? x[k] - x[k - 1] : 0, hr = k < n - 1 ? x[k + 1] - x[k] : 0;
        double sl = k > 0 ? (y[k] - y[k - 1]) / hl : 0, sr = k < n - 1 ? (y[k + 1] - y[k]) / hr : 0;
        if (k == 0)
            d[e] = sr;
        else if (k == n - 1)
            d[e] = sl;
        else if (sl * sr <= 0)
            d[e] = 0;
        else {
            double w1 = 2 * hr + hl, w2 = hr + 2 * hl;
            d[e] = (w1 + w2) / (w1 / sl + w2 / sr);
        }
    }
    double h = x[k0 + 1] - x[k0], t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y[k0] + (t3 - 2 * t2 + t) * h * d[0] +
           (-2 * t3 + 3 * t2) * y[k0 + 1] + (t3 - t2) * h * d[1];
}

/* bracket of x among increasing nodes: index k0 and weight w of k0 + 1 (held at the ends) */
static void bracket(const double *nodes, int n, double x, int *k0, double *w)
{
    *k0 = 0;
    *w = 0;
    if (n < 2)
        return;
    while (*k0 < n - 2 && x > nodes[*k0 + 1])
        (*k0)++;
    *w = (x - nodes[*k0]) / (nodes[*k0 + 1] - nodes[*k0]);
    *w = fmin(fmax(*w, 0.0), 1.0);
}

/* ---- the transfer-function scheme (long-crested climates) ---- */
typedef struct tf_job {
    const lw_terminal_params *tp;
    const lw_downtime_params *dp;
    const lw_climate *climate;
    const lw_terminal_hull *hull;
    double K[3][3];
    lw_downtime_result *r;
    const double *amp;     /* [row * grid_n + bin] */
    const int *first, *last, *row_dir;
    unsigned *flags;       /* [layout * n_directions + direction] */
    double duration_s;
    pthread_mutex_t lock;
    int next, total, status, done, layouts_total;
    lw_error err;
    double cpu_transfer, cpu_rows;
} tf_job;

static double thread_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* one (length, direction) group: its wave field once, then per crest x shore the transfer
 * functions and every climate row of that direction */
static int tf_item(tf_job *job, int item, double *cpu_tf, double *cpu_rows, lw_error *err)
{
    const lw_terminal_params *tp = job->tp;
    lw_downtime_result *r = job->r;
    int il = item / r->n_directions, dir = item % r->n_directions;
    double alpha = -r->directions_deg[dir]; /* the seed's angle (terminal.h) */
    double crest_min = tp->crests[0];
    for (int c = 1; c < tp->n_crests; ++c)
        crest_min = fmin(crest_min, tp->crests[c]);
    double c0 = thread_cpu_s();
    lw_terminal_group *g = NULL;
    int st = lw_terminal_group_create(tp, job->hull, tp->lengths[il], crest_min, alpha, r->grid_n,
                                      r->grid_f_lo, r->grid_df, &g, err);
    *cpu_tf += thread_cpu_s() - c0;
    if (st < 0) {
        lw_error_prefix(err, "downtime: wave field of L_b %g m, direction %g deg: ", tp->lengths[il],
                        r->directions_deg[dir]);
        return st;
    }
    for (int ic = 0; ic < tp->n_crests && st >= 0; ++ic)
        for (int is = 0; is < tp->n_shores && st >= 0; ++is) {
            int l = (il * tp->n_crests + ic) * tp->n_shores + is;
            const lw_dt_layout *L = &r->layouts[l];
            lw_terminal_tf *t = NULL;
            c0 = thread_cpu_s();
            st = lw_terminal_transfer_create(g, (const double (*)[3])job->K, L->crest, &L->shore,
                                             r->n_hs_nodes, r->nodes_hs, r->node_tp[dir], &t, err);
            double c1 = thread_cpu_s();
            *cpu_tf += c1 - c0;
            if (st < 0) {
                lw_error_prefix(err, "downtime: transfer functions of L_b %g m, R_c %g m, "
                                "direction %g deg: ", L->length, L->crest, r->directions_deg[dir]);
                break;
            }
            unsigned flags = lw_terminal_transfer_flags(t);
            for (int i = 0; i < r->n_rows && st >= 0; ++i) {
                if (job->row_dir[i] != dir)
                    continue;
                const lw_climate_row *row = &job->climate->rows[i];
                lw_terminal_moments m;
                st = lw_terminal_transfer_eval(t, job->amp + (size_t)i * r->grid_n, job->first[i],
                                               job->last[i], row->hs, row->tp, &m, err);
                if (st < 0) {
                    lw_error_prefix(err, "%s:%d: ", job->climate->source, row->line);
                    break;
                }
                flags |= m.flags;
                lw_dt_response resp;
                memset(&resp, 0, sizeof resp);
                lw_dt_response_covariances(&resp, &m);
                for (int d = 0; d < LW_DT_N_MOTIONS; ++d) {
                    resp.var1[d] = m.var1[d];
                    resp.varlf[d] = m.varlf[d];
                    resp.tz1[d] = m.var1[d] > 0 && m.m2_1[d] > 0 ? 2 * M_PI * sqrt(m.var1[d] / m.m2_1[d]) : 0;
                    resp.tzlf[d] = m.varlf[d] > 0 && m.m2lf[d] > 0 ? 2 * M_PI * sqrt(m.varlf[d] / m.m2lf[d]) : 0;
                }
                lw_dt_evaluate(&r->criteria, &r->loads, job->duration_s, &resp,
                               &r->rows[(size_t)l * r->n_rows + i]);
            }
            *cpu_rows += thread_cpu_s() - c1;
            job->flags[(size_t)l * r->n_directions + dir] = flags;
            lw_terminal_transfer_free(&t);
            if (st >= 0) {
                pthread_mutex_lock(&job->lock);
                int done = ++job->done;
                ++r->terminal_runs;
                pthread_mutex_unlock(&job->lock);
                if (job->dp->progress)
                    job->dp->progress(job->dp->progress_user, done, job->layouts_total);
            }
        }
    lw_terminal_group_free(&g);
    return st;
}

static void *tf_worker(void *arg)
{
    tf_job *job = arg;
    double cpu_tf = 0, cpu_rows = 0;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        int item = job->status < 0 ? job->total : job->next++;
        pthread_mutex_unlock(&job->lock);
        if (item >= job->total)
            break;
        lw_error err;
        lw_error_clear(&err);
        int st = tf_item(job, item, &cpu_tf, &cpu_rows, &err);
        if (st < 0) {
            pthread_mutex_lock(&job->lock);
            if (job->status >= 0) {
                job->status = st;
                job->err = err;
            }
            pthread_mutex_unlock(&job->lock);
        }
    }
    pthread_mutex_lock(&job->lock);
    job->cpu_transfer += cpu_tf;
    job->cpu_rows += cpu_rows;
    pthread_mutex_unlock(&job->lock);
    return NULL;
}

/* the grid: the terminal's bin width at the table's longest peak period, from its lowest
 * band edge to the highest (at most LW_DT_MAX_GRID bins, widened beyond) */
static void tf_grid(const lw_sea_state *sea, double tp_lo, double tp_hi, int *n, double *f_lo,
                    double *df)
{
    double fp = 1.0 / tp_hi;
    *f_lo = sea->f_min_over_fp * fp;
    *df = (sea->f_max_over_fp - sea->f_min_over_fp) * fp / sea->n_frequencies;
    double f_hi = sea->f_max_over_fp / tp_lo;
    *n = (int)ceil((f_hi - *f_lo) / *df - 1e-6);
    if (*n < 2)
        *n = 2;
    if (*n > LW_DT_MAX_GRID) {
        *n = LW_DT_MAX_GRID;
        *df = (f_hi - *f_lo) / *n;
    }
}

static int run_transfer_scheme(const lw_terminal_params *tp, const lw_downtime_params *dp,
                               const lw_climate *climate, const lw_terminal_hull *hull,
                               lw_downtime_result *r, lw_error *err)
{
    int n_rows = r->n_rows, status = LW_OK;
    double tp_lo = INFINITY, tp_hi = -INFINITY;
    double wsum[LW_DT_MAX_DIRECTIONS][LW_DT_MAX_NODES], tsum[LW_DT_MAX_DIRECTIONS][LW_DT_MAX_NODES];
    int count[LW_DT_MAX_DIRECTIONS][LW_DT_MAX_NODES];
    double tall[LW_DT_MAX_DIRECTIONS] = {0};
    int nall[LW_DT_MAX_DIRECTIONS] = {0};
    memset(wsum, 0, sizeof wsum);
    memset(tsum, 0, sizeof tsum);
    memset(count, 0, sizeof count);
    int *row_dir = lw_malloc((size_t)n_rows * 3 * sizeof *row_dir);
    double *amp = NULL;
    unsigned *flags = NULL;
    if (!row_dir)
        return lw_fail(err, LW_ENOMEM, "downtime: out of memory");
    int *first = row_dir + n_rows, *last = row_dir + 2 * n_rows;
    for (int i = 0; i < n_rows; ++i) {
        const lw_climate_row *row = &climate->rows[i];
        int d = 0;
        while (r->directions_deg[d] != row->direction_deg)
            d++;
        row_dir[i] = d;
        tp_lo = fmin(tp_lo, row->tp);
        tp_hi = fmax(tp_hi, row->tp);
        /* a H_s node's peak period: the mean over the direction's rows nearest to it in H_s,
         * weighted by probability (the climate's own H_s-T_p ridge, so that the nodes' K_t
         * span the rows'); without such rows the direction's mean */
        int k = 0;
        for (int q = 1; q < r->n_hs_nodes; ++q)
            if (fabs(row->hs - r->nodes_hs[q]) < fabs(row->hs - r->nodes_hs[k]))
                k = q;
        wsum[d][k] += row->probability;
        tsum[d][k] += row->probability * row->tp;
        count[d][k]++;
        tall[d] += row->tp;
        nall[d]++;
    }
    for (int d = 0; d < r->n_directions; ++d)
        for (int k = 0; k < r->n_hs_nodes; ++k)
            r->node_tp[d][k] = wsum[d][k] > 0 ? tsum[d][k] / wsum[d][k] : tall[d] / nall[d];
    tf_grid(&tp->sea, tp_lo, tp_hi, &r->grid_n, &r->grid_f_lo, &r->grid_df);
    amp = lw_malloc((size_t)n_rows * r->grid_n * sizeof *amp);
    flags = lw_calloc((size_t)r->n_layouts * r->n_directions, sizeof *flags);
    if (!amp || !flags) {
        status = lw_fail(err, LW_ENOMEM, "downtime: out of memory (%d rows x %d bins)", n_rows,
                         r->grid_n);
        goto done;
    }
    /* the rows' spectra on the grid, once for every layout */
    for (int i = 0; i < n_rows; ++i) {
        lw_sea_state sea = tp->sea;
        sea.hs = climate->rows[i].hs;
        sea.tp = climate->rows[i].tp;
        if (!(sea.hs > 0)) {
            memset(amp + (size_t)i * r->grid_n, 0, (size_t)r->grid_n * sizeof *amp);
            first[i] = last[i] = 0;
            continue;
        }
        status = lw_terminal_grid_amplitudes(&sea, r->grid_n, r->grid_f_lo, r->grid_df,
                                             amp + (size_t)i * r->grid_n, &first[i], &last[i], err);
        if (status < 0) {
            lw_error_prefix(err, "%s:%d: ", climate->source, climate->rows[i].line);
            goto done;
        }
    }
    tf_job job;
    memset(&job, 0, sizeof job);
    job.tp = tp;
    job.dp = dp;
    job.climate = climate;
    job.hull = hull;
    job.r = r;
    job.amp = amp;
    job.first = first;
    job.last = last;
    job.row_dir = row_dir;
    job.flags = flags;
    job.duration_s = dp->duration_h * 3600.0;
    job.total = tp->n_lengths * r->n_directions;
    job.layouts_total = r->n_layouts * r->n_directions;
    {
        lw_terminal_mooring moor;
        status = lw_terminal_mooring_create(&moor, &tp->ship, &tp->mooring, err);
        if (status >= 0)
            status = lw_terminal_mooring_stiffness(&moor, job.K, err);
        if (status < 0)
            goto done;
    }
    lw_error_clear(&job.err);
    pthread_mutex_init(&job.lock, NULL);
    int nt = tp->threads > 0 ? tp->threads : 2;
    if (nt > job.total)
        nt = job.total;
    pthread_t th[64];
    int started = 0;
    for (int t = 1; t < nt; ++t)
        if (pthread_create(&th[started], NULL, tf_worker, &job) == 0)
            ++started;
    tf_worker(&job);
    for (int t = 0; t < started; ++t)
        pthread_join(th[t], NULL);
    pthread_mutex_destroy(&job.lock);
    r->cpu_transfer = job.cpu_transfer;
    r->cpu_rows = job.cpu_rows;
    if (job.status < 0) {
        if (err)
            *err = job.err;
        status = job.status;
        goto done;
    }
    for (int l = 0; l < r->n_layouts; ++l) {
        lw_dt_layout *L = &r->layouts[l];
        for (int d = 0; d < r->n_directions; ++d)
            L->flags |= flags[(size_t)l * r->n_directions + d];
        for (int i = 0; i < n_rows; ++i) {
            const lw_dt_row_result *out = &r->rows[(size_t)l * n_rows + i];
            double pr = climate->rows[i].probability;
            if (out->exceeded)
                L->downtime_pct += 100.0 * pr;
            for (int c = 0; c < LW_DT_MAX_CRITERIA; ++c)
                if (r->criteria.used[c] && out->ratio[c] > 1.0)
                    L->exceedance_pct[c] += 100.0 * pr;
        }
    }
done:
    lw_free(row_dir);
    lw_free(amp);
    lw_free(flags);
    return status;
}

int lw_downtime_run(const lw_terminal_params *tp_in, const lw_downtime_params *dp,
                    const lw_climate *climate, lw_downtime_result **result, lw_error *err)
{
    if (!tp_in || !dp || !climate || !result)
        return lw_fail(err, LW_EINVAL, "lw_downtime_run: NULL argument");
    *result = NULL;
    LW_TRY(lw_downtime_params_validate(dp, err));
    if (climate->n_rows < 1)
        return lw_fail(err, LW_EINVAL, "%s: no climate rows", climate->source);
    lw_terminal_params *tp = lw_malloc(sizeof *tp);
    if (!tp)
        return lw_fail_key(err, LW_ENOMEM, "downtime", "downtime: out of memory");
    *tp = *tp_in;
    tp->sea.spectrum = dp->spectrum;
    tp->sea.gamma = dp->spectrum == LW_WF_SPECTRUM_JONSWAP ? dp->gamma : 1.0;
    tp->sea.s_max = dp->s_max;
    tp->sea.n_directions = dp->s_max > 0 ? dp->direction_bins : 1;
    tp->sea.hs = dp->reference_hs;
    int status = lw_terminal_params_validate(tp, err);
    lw_downtime_result *r = NULL;
    lw_terminal_hull *hull = NULL;
    surface_node *nodes = NULL;
    if (status < 0)
        goto done;
    r = lw_calloc(1, sizeof *r);
    if (!r) {
        status = lw_fail_key(err, LW_ENOMEM, "downtime", "downtime: out of memory");
        goto done;
    }
    /* directions: the terminal takes waves toward the coast (seed angle 1..179 deg) */
    double tp_lo = INFINITY, tp_hi = -INFINITY;
    double *tps = lw_malloc((size_t)climate->n_rows * sizeof *tps);
    if (!tps) {
        status = lw_fail_key(err, LW_ENOMEM, "downtime", "downtime: out of memory");
        goto done;
    }
    for (int i = 0; i < climate->n_rows; ++i) {
        const lw_climate_row *row = &climate->rows[i];
        if (!(row->direction_deg >= -179.0 && row->direction_deg <= -1.0)) {
            lw_free(tps);
            status = lw_fail(err, LW_EINVAL,
                             "%s:%d: direction_deg = %g: the terminal model takes waves "
                             "travelling toward the coast, -179 to -1 deg (plan-view direction of "
                             "travel, -90 = straight at the coast); waves travelling offshore do "
                             "not reach the berth from the sea: leave such rows out",
                             climate->source, row->line, row->direction_deg);
            goto done;
        }
        int found = 0;
        for (int d = 0; d < r->n_directions; ++d)
            found |= r->directions_deg[d] == row->direction_deg;
        if (!found) {
            if (r->n_directions == LW_DT_MAX_DIRECTIONS) {
                lw_free(tps);
                status = lw_fail(err, LW_EINVAL, "%s:%d: more than %d distinct directions",
                                 climate->source, row->line, LW_DT_MAX_DIRECTIONS);
                goto done;
            }
            r->directions_deg[r->n_directions++] = row->direction_deg;
        }
        tps[i] = row->tp;
        tp_lo = fmin(tp_lo, row->tp);
        tp_hi = fmax(tp_hi, row->tp);
    }
    /* peak-period nodes, then wave-height nodes (rows of H_s > 0; one node: H_ref) */
    qsort(tps, (size_t)climate->n_rows, sizeof *tps, cmp_double);
    r->n_nodes = pick_nodes(tps, climate->n_rows, dp->tp_nodes, r->nodes_tp, &r->nodes_exact);
    (void)tp_lo;
    (void)tp_hi;
    if (dp->hs_nodes == 1) {
        r->n_hs_nodes = 1;
        r->nodes_hs[0] = dp->reference_hs;
        r->hs_nodes_exact = 0;
    } else {
        int n_pos = 0;
        for (int i = 0; i < climate->n_rows; ++i)
            if (climate->rows[i].hs > 0)
                tps[n_pos++] = climate->rows[i].hs;
        if (n_pos == 0)
            tps[n_pos++] = dp->reference_hs;
        qsort(tps, (size_t)n_pos, sizeof *tps, cmp_double);
        r->n_hs_nodes = pick_nodes(tps, n_pos, dp->hs_nodes, r->nodes_hs, &r->hs_nodes_exact);
    }
    lw_free(tps);
    r->n_layouts = tp->n_lengths * tp->n_crests * tp->n_shores;
    r->n_rows = climate->n_rows;
    r->layouts = lw_calloc((size_t)r->n_layouts, sizeof *r->layouts);
    r->rows = lw_calloc((size_t)r->n_layouts * r->n_rows, sizeof *r->rows);
    size_t n_surface = (size_t)r->n_layouts * r->n_directions * r->n_hs_nodes * r->n_nodes;
    nodes = lw_calloc(n_surface, sizeof *nodes);
    if (!r->layouts || !r->rows || !nodes) {
        status = lw_fail_key(err, LW_ENOMEM, "downtime",
                             "downtime: out of memory (%d layouts x %d rows)",
                             r->n_layouts, r->n_rows);
        goto done;
    }
    for (int l = 0, idx = 0; l < tp->n_lengths; ++l)
        for (int c = 0; c < tp->n_crests; ++c)
            for (int s = 0; s < tp->n_shores; ++s, ++idx) {
                r->layouts[idx].length = tp->lengths[l];
                r->layouts[idx].crest = tp->crests[c];
                r->layouts[idx].shore = tp->shores[s];
            }
    status = lw_dt_loads_create(&r->loads, tp, err);
    if (status < 0)
        goto done;
    lw_dt_criteria_init(&r->criteria, dp, &r->loads);
    double t0 = now_s();
    status = lw_terminal_hull_create(&hull, tp, err);
    if (status < 0)
        goto done;
    if (!(dp->s_max > 0)) {
        /* long-crested: the transfer functions once per layout and direction */
        r->scheme = LW_DT_SCHEME_TRANSFER;
        status = run_transfer_scheme(tp, dp, climate, hull, r, err);
        r->time_terminal = now_s() - t0;
        r->time_rows = r->cpu_rows;
        goto done;
    }
    r->scheme = LW_DT_SCHEME_NODES;
    run_job job;
    memset(&job, 0, sizeof job);
    job.tp = tp;
    job.dp = dp;
    job.hull = hull;
    job.r = r;
    job.nodes = nodes;
    job.total = (int)n_surface;
    {
        lw_terminal_mooring moor;
        status = lw_terminal_mooring_create(&moor, &tp->ship, &tp->mooring, err);
        if (status >= 0)
            status = lw_terminal_mooring_stiffness(&moor, job.K, err);
        if (status < 0)
            goto done;
    }
    pthread_mutex_init(&job.lock, NULL);
    lw_runner_options ro = {.threads = tp->threads > 0 ? tp->threads : 2,
                            .progress = dp->progress, .progress_user = dp->progress_user};
    const int nw = lw_runner_workers(job.total, &ro);
    job.params = lw_malloc((size_t)nw * sizeof *job.params);
    if (!job.params)
        status = lw_fail_key(err, LW_ENOMEM, "downtime", "downtime: out of memory");
    else
        status = lw_runner_for(job.total, run_item, &job, &ro, NULL, err);
    lw_free(job.params);
    pthread_mutex_destroy(&job.lock);
    r->time_terminal = now_s() - t0;
    if (status < 0)
        goto done;
    /* every row of every layout */
    double t1 = now_s(), tz_ratio;
    status = wave_tz_ratio(tp, &tz_ratio, err);
    if (status < 0)
        goto done;
    double duration_s = dp->duration_h * 3600.0;
    const int per_dir = r->n_hs_nodes * r->n_nodes;
    for (int l = 0; l < r->n_layouts; ++l) {
        lw_dt_layout *L = &r->layouts[l];
        for (int k = 0; k < r->n_directions * per_dir; ++k)
            L->flags |= nodes[(size_t)l * r->n_directions * per_dir + k].flags;
        for (int i = 0; i < r->n_rows; ++i) {
            const lw_climate_row *row = &climate->rows[i];
            int d = 0;
            while (r->directions_deg[d] != row->direction_deg)
                d++;
            const surface_node *sn = nodes + ((size_t)l * r->n_directions + d) * per_dir;
            int t0, h0;
            double wt, wh;
            bracket(r->nodes_tp, r->n_nodes, row->tp, &t0, &wt);
            bracket(r->nodes_hs, r->n_hs_nodes, row->hs, &h0, &wh);
            int h1 = r->n_hs_nodes > 1 ? h0 + 1 : h0;
            double h2 = row->hs * row->hs, h4 = h2 * h2;
            lw_dt_response resp;
            memset(&resp, 0, sizeof resp); /* has_cov 0: the loads' bound */
            for (int m = 0; m < LW_DT_N_MOTIONS; ++m) {
                /* in T_p: monotone cubic over the T_p nodes at each of the two H_s nodes;
                 * in H_s: linear between them */
                double at[2][3];
                for (int e = 0; e < 2; ++e) {
                    const surface_node *row_h = sn + (e ? h1 : h0) * r->n_nodes;
                    double y1[LW_DT_MAX_NODES], yl[LW_DT_MAX_NODES], yt[LW_DT_MAX_NODES];
                    for (int k = 0; k < r->n_nodes; ++k) {
                        y1[k] = row_h[k].var1[m];
                        yl[k] = row_h[k].varlf[m];
                        yt[k] = row_h[k].tzlf[m];
                    }
                    at[e][0] = lw_dt_pchip_at(r->nodes_tp, y1, r->n_nodes, t0, wt);
                    at[e][1] = lw_dt_pchip_at(r->nodes_tp, yl, r->n_nodes, t0, wt);
                    at[e][2] = lw_dt_pchip_at(r->nodes_tp, yt, r->n_nodes, t0, wt);
                }
                resp.var1[m] = h2 * fmax((1 - wh) * at[0][0] + wh * at[1][0], 0.0);
                resp.varlf[m] = h4 * fmax((1 - wh) * at[0][1] + wh * at[1][1], 0.0);
                resp.tz1[m] = tz_ratio * row->tp;
                resp.tzlf[m] = (1 - wh) * at[0][2] + wh * at[1][2];
            }
            lw_dt_row_result *out = &r->rows[(size_t)l * r->n_rows + i];
            lw_dt_evaluate(&r->criteria, &r->loads, duration_s, &resp, out);
            if (out->exceeded)
                L->downtime_pct += 100.0 * row->probability;
            for (int c = 0; c < LW_DT_MAX_CRITERIA; ++c)
                if (r->criteria.used[c] && out->ratio[c] > 1.0)
                    L->exceedance_pct[c] += 100.0 * row->probability;
        }
    }
    r->time_rows = now_s() - t1;
    status = LW_OK;
done:
    lw_terminal_hull_free(&hull);
    lw_free(nodes);
    lw_free(tp);
    if (status < 0)
        lw_downtime_result_free(&r);
    *result = r;
    return status;
}

void lw_downtime_result_free(lw_downtime_result **result)
{
    if (!result || !*result)
        return;
    lw_free((*result)->layouts);
    lw_free((*result)->rows);
    lw_free(*result);
    *result = NULL;
}

int lw_dt_first_of_shore(const lw_downtime_result *r, int l)
{
    for (int k = 0; k < l; ++k)
        if (r->layouts[k].shore.rocky == r->layouts[l].shore.rocky &&
            r->layouts[k].shore.slope == r->layouts[l].shore.slope)
            return 0;
    return 1;
}

int lw_dt_target_layout(const lw_downtime_result *r, double target_pct,
                        const lw_terminal_shore *shore)
{
    int best = -1;
    for (int i = 0; i < r->n_layouts; ++i) {
        const lw_dt_layout *L = &r->layouts[i];
        if (L->shore.rocky != shore->rocky || (!shore->rocky && L->shore.slope != shore->slope))
            continue;
        if (!(L->downtime_pct <= target_pct))
            continue;
        if (best < 0 || L->length < r->layouts[best].length ||
            (L->length == r->layouts[best].length && L->crest < r->layouts[best].crest))
            best = i;
    }
    return best;
}

void lw_dt_layout_id(const lw_dt_layout *l, char *buf, int size)
{
    char shore[32];
    lw_terminal_shore_name(&l->shore, shore, sizeof shore);
    snprintf(buf, (size_t)size, "L%g_R%g_%s", l->length, l->crest, shore);
}
