/* qtf.c: the quadratic part of the difference-frequency QTF of a 2D section and the slow-drift
 * force spectrum it gives (see qtf.h for the terms and what is left out). */
#include "qtf.h"

#include <math.h>
#include <string.h>

#include "lw_alloc.h"

/* trapezoid nodes of the inner (omega) integral of S_F, as slow_drift.c */
#define INNER_POINTS 801

/* the state of one frequency */
typedef struct qtf_state {
    int set;
    double omega;
    double complex xi[3];
    double complex zr[2];   /* relative waterline elevation per m of amplitude */
    double complex F1[2];   /* first-order pressure force (x, z) per m of amplitude */
} qtf_state;

struct lw_qtf_body {
    int n_freq, np;
    double rho, g, x_c, z_c, area;
    double *x, *z, *nw;          /* point coordinates; nw[3 q + i] = N_i weight */
    double wl_x[2], wl_nx[2], wl_nz[2];
    qtf_state *st;
    /* [i * 4 np + c np + q], c = 0 gx, 1 gz (grad phi), 2 Xx, 3 Xz (point motion) */
    double complex *v;
};

void lw_qtf_body_free(lw_qtf_body **q)
{
    if (!q || !*q)
        return;
    lw_free((*q)->x);
    lw_free((*q)->z);
    lw_free((*q)->nw);
    lw_free((*q)->st);
    lw_free((*q)->v);
    lw_free(*q);
    *q = NULL;
}

int lw_qtf_body_create(lw_qtf_body **out, int n_freq, const lw_water *w, double x_c, double z_c,
                       double area, const lw_body_field *f, lw_error *err)
{
    *out = NULL;
    if (!f || f->n_waterline != 2)
        return lw_fail(err, LW_EINVAL, "difference-frequency QTF: the body must meet the free "
                       "surface at exactly two waterline points (has %d)", f ? f->n_waterline : 0);
    if (n_freq < 1 || f->n_points < 1)
        return lw_fail(err, LW_EINVAL, "difference-frequency QTF: %d frequencies and %d body "
                       "points (need >= 1 of each)", n_freq, f->n_points);
    for (int wl = 0; wl < 2; ++wl)
        if (!(fabs(f->waterline_nx[wl]) > 1e-6))
            return lw_fail(err, LW_EINVAL, "difference-frequency QTF: the body surface is "
                           "horizontal at its waterline x = %g m", f->waterline_x[wl]);
    lw_qtf_body *q = lw_calloc(1, sizeof *q);
    if (!q)
        return lw_fail(err, LW_ENOMEM, "difference-frequency QTF: out of memory");
    const size_t np = (size_t)f->n_points;
    q->n_freq = n_freq;
    q->np = f->n_points;
    q->rho = w->density;
    q->g = w->gravity;
    q->x_c = x_c;
    q->z_c = z_c;
    q->area = area;
    q->x = lw_malloc(np * sizeof *q->x);
    q->z = lw_malloc(np * sizeof *q->z);
    q->nw = lw_malloc(3 * np * sizeof *q->nw);
    q->st = lw_calloc((size_t)n_freq, sizeof *q->st);
    q->v = lw_malloc(4 * np * (size_t)n_freq * sizeof *q->v);
    if (!q->x || !q->z || !q->nw || !q->st || !q->v) {
        lw_qtf_body_free(&q);
        return lw_fail(err, LW_ENOMEM, "difference-frequency QTF: out of memory for %d "
                       "frequencies of %zu body points", n_freq, np);
    }
    for (size_t p = 0; p < np; ++p) {
        double x = f->x[p], z = f->z[p], nx = f->nx[p], nz = f->nz[p], wq = f->weight[p];
        q->x[p] = x;
        q->z[p] = z;
        q->nw[3 * p] = nx * wq;
        q->nw[3 * p + 1] = nz * wq;
        q->nw[3 * p + 2] = ((x - x_c) * nz - (z - z_c) * nx) * wq;
    }
    for (int wl = 0; wl < 2; ++wl) {
        q->wl_x[wl] = f->waterline_x[wl];
        q->wl_nx[wl] = f->waterline_nx[wl];
        q->wl_nz[wl] = f->waterline_nz[wl];
    }
    *out = q;
    return LW_OK;
}

int lw_qtf_body_count(const lw_qtf_body *q) { return q->n_freq; }
double lw_qtf_body_omega(const lw_qtf_body *q, int i) { return q->st[i].omega; }

int lw_qtf_body_set(lw_qtf_body *q, int i, double omega, const lw_body_field *f,
                    const double complex xi[3], lw_error *err)
{
    if (i < 0 || i >= q->n_freq)
        return lw_fail(err, LW_EINVAL, "difference-frequency QTF: frequency index %d outside "
                       "0..%d", i, q->n_freq - 1);
    if (!f || f->n_points != q->np || f->n_waterline != 2)
        return lw_fail(err, LW_EINVAL, "difference-frequency QTF: the field at %g rad/s is not "
                       "of the body's mesh (%d points, %d waterline points; want %d, 2)", omega,
                       f ? f->n_points : 0, f ? f->n_waterline : 0, q->np);
    const int np = q->np;
    qtf_state *s = &q->st[i];
    double complex *gx = q->v + (size_t)i * 4 * np, *gz = gx + np, *Xx = gz + np, *Xz = Xx + np;
    const double complex theta = xi[2];
    double complex vel[3];
    for (int j = 0; j < 3; ++j) {
        vel[j] = -I * omega * xi[j];
        s->xi[j] = xi[j];
    }
    s->omega = omega;
    s->F1[0] = s->F1[1] = 0;
    /* the same first-order quantities as drift.c's lw_drift_near_field */
    for (int p = 0; p < np; ++p) {
        double x = f->x[p], z = f->z[p], nx = f->nx[p], nz = f->nz[p];
        double N[3] = {nx, nz, (x - q->x_c) * nz - (z - q->z_c) * nx};
        double complex phi = f->phi[3 * (size_t)np + p], phs = f->dphi_ds[3 * (size_t)np + p];
        double complex phn = 0;
        for (int j = 0; j < 3; ++j) {
            phi += vel[j] * f->phi[(size_t)j * np + p];
            phs += vel[j] * f->dphi_ds[(size_t)j * np + p];
            phn += vel[j] * N[j];
        }
        gx[p] = phn * nx + phs * f->tx[p];
        gz[p] = phn * nz + phs * f->tz[p];
        Xx[p] = xi[0] - theta * (z - q->z_c);
        Xz[p] = xi[1] + theta * (x - q->x_c);
        double complex p1 = I * omega * q->rho * phi - q->rho * q->g * Xz[p];
        s->F1[0] -= p1 * nx * f->weight[p];
        s->F1[1] -= p1 * nz * f->weight[p];
    }
    for (int wl = 0; wl < 2; ++wl) {
        double x = f->waterline_x[wl];
        double complex phi = f->waterline_phi[wl][3];
        for (int j = 0; j < 3; ++j)
            phi += vel[j] * f->waterline_phi[wl][j];
        s->zr[wl] = I * omega / q->g * phi - (xi[1] + theta * (x - q->x_c));
    }
    s->set = 1;
    return LW_OK;
}

/* difference-frequency amplitude of the product a b: (a_i conj b_j + conj a_j b_i) / 4 */
static inline double complex pair_product(double complex ai, double complex bi, double complex aj,
                                          double complex bj)
{
    return 0.25 * (ai * conj(bj) + conj(aj) * bi);
}

int lw_qtf_pair(const lw_qtf_body *q, int i, int j, lw_qtf_terms *out, lw_error *err)
{
    memset(out, 0, sizeof *out);
    if (i < 0 || j < 0 || i >= q->n_freq || j >= q->n_freq || !q->st[i].set || !q->st[j].set)
        return lw_fail(err, LW_EINVAL, "difference-frequency QTF: pair (%d, %d) of frequencies "
                       "not set (0..%d)", i, j, q->n_freq - 1);
    const int np = q->np;
    const double rho = q->rho, g = q->g;
    const qtf_state *si = &q->st[i], *sj = &q->st[j];
    const double complex *gxi = q->v + (size_t)i * 4 * np, *gzi = gxi + np, *Xxi = gzi + np,
                         *Xzi = Xxi + np;
    const double complex *gxj = q->v + (size_t)j * 4 * np, *gzj = gxj + np, *Xxj = gzj + np,
                         *Xzj = Xxj + np;
    const double complex mwi = -I * si->omega, mwj = -I * sj->omega; /* grad Phi_t = -i w grad */
    const double complex thth = 0.5 * si->xi[2] * conj(sj->xi[2]);  /* theta theta */
    double complex vel_s = 0, mot_s[3] = {0, 0, 0}, vel[3] = {0, 0, 0}, hyd[3] = {0, 0, 0};
    for (int p = 0; p < np; ++p) {
        /* (rho / 2) grad_i . conj grad_j / 2 */
        vel_s = 0.25 * rho * (gxi[p] * conj(gxj[p]) + gzi[p] * conj(gzj[p]));
        double complex xg = pair_product(Xxi[p], mwi * gxi[p], Xxj[p], mwj * gxj[p]) +
                            pair_product(Xzi[p], mwi * gzi[p], Xzj[p], mwj * gzj[p]);
        double complex xz2 = -0.5 * thth * (q->z[p] - q->z_c);
        for (int c = 0; c < 3; ++c) {
            double nw = q->nw[3 * p + c];
            vel[c] += vel_s * nw;
            mot_s[c] += rho * xg * nw;
            hyd[c] += rho * g * xz2 * nw;
        }
    }
    for (int c = 0; c < 3; ++c) {
        out->velocity[c] = vel[c];
        out->motion[c] = mot_s[c];
        out->hydrostatic[c] = hyd[c];
    }
    for (int wl = 0; wl < 2; ++wl) {
        double x = q->wl_x[wl], nx = q->wl_nx[wl], nz = q->wl_nz[wl];
        double complex s = -0.5 * rho * g * 0.5 * si->zr[wl] * conj(sj->zr[wl]) / fabs(nx);
        double N[3] = {nx, nz, (x - q->x_c) * nz - (0.0 - q->z_c) * nx};
        for (int c = 0; c < 3; ++c)
            out->waterline[c] += s * N[c];
    }
    out->rotation[0] = -pair_product(si->xi[2], si->F1[1], sj->xi[2], sj->F1[1]);
    out->rotation[1] = pair_product(si->xi[2], si->F1[0], sj->xi[2], sj->F1[0]);
    out->hydrostatic[1] -= 0.5 * thth * rho * g * q->area;
    for (int c = 0; c < 3; ++c)
        out->total[c] = out->waterline[c] + out->velocity[c] + out->motion[c] +
                        out->rotation[c] + out->hydrostatic[c];
    return LW_OK;
}

/* cell lo and fraction t of w on the ascending grid; 0 outside */
static int locate(const lw_qtf_grid *g, double w, int *lo, double *t)
{
    const double *om = g->omega;
    if (!(w >= om[0] && w <= om[g->n - 1]))
        return 0;
    int a = 0, b = g->n - 1;
    while (b - a > 1) {
        int m = (a + b) / 2;
        if (om[m] <= w)
            a = m;
        else
            b = m;
    }
    *lo = a;
    *t = (w - om[a]) / (om[b] - om[a]);
    return 1;
}

double complex lw_qtf_grid_eval(const lw_qtf_grid *g, double w1, double w2)
{
    int i, j;
    double s, t;
    if (!locate(g, w1, &i, &s) || !locate(g, w2, &j, &t))
        return 0;
    const int n = g->n;
    const double complex *T = g->T;
    return (1 - s) * ((1 - t) * T[(size_t)i * n + j] + t * T[(size_t)i * n + j + 1]) +
           s * ((1 - t) * T[(size_t)(i + 1) * n + j] + t * T[(size_t)(i + 1) * n + j + 1]);
}

double lw_qtf_force_spectrum(const lw_spectrum *sp, const lw_qtf_grid *g, double mu)
{
    double a = g->omega[0], b = g->omega[g->n - 1] - mu;
    if (!(b > a))
        return 0.0;
    double h = (b - a) / (INNER_POINTS - 1), sum = 0;
    for (int i = 0; i < INNER_POINTS; ++i) {
        /* clamped: the last node's w + mu may round past the grid */
        double w = fmax(a + i * h, a), w2 = fmin(w + mu, g->omega[g->n - 1]);
        double complex T = lw_qtf_grid_eval(g, w, w2);
        double v = lw_spectrum_density_omega(sp, w) * lw_spectrum_density_omega(sp, w + mu) *
                   creal(T * conj(T));
        sum += (i == 0 || i == INNER_POINTS - 1) ? 0.5 * v : v;
    }
    return 8.0 * sum * h;
}

double lw_qtf_force_spectrum_fn(const void *ctx, const lw_spectrum *sp, double mu)
{
    return lw_qtf_force_spectrum(sp, (const lw_qtf_grid *)ctx, mu);
}
