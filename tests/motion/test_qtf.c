/* test_qtf.c: the difference-frequency QTF's quadratic part (qtf.h) and the slow-drift force
 * spectrum it gives, on the FEM's body surface:
 *  - the diagonal T(w, w) = drift.c's near-field mean drift term by term (an exact reduction,
 *    1e-10 of the force scale) and = the far-field mean drift (momentum flux with R, T of the
 *    fixed and the C2-moored flume pontoon) within drift's own 1e-3 (test_drift.c's tolerance);
 *  - Hermitian symmetry T(w_j, w_i) = conj T(w_i, w_j) on every pair of 13 frequencies;
 *  - mu -> 0 continuity: |T(w, w + d) - T(w, w)| falls linearly with d (halves when d halves)
 *    and is a small fraction of T(w, w) at the smallest d;
 *  - a bichromatic wave on a (nearly) vertical wall, the deep-draft section T = 0.9 h at kh about
 *    3 that reflects almost everything: the quadratic part of the difference-frequency force
 *    against the closed form of the standing wave written here,
 *      T(i, j) = rho g e^{i (k_i - k_j) x_w}
 *                [1 - g k_i k_j I_ij / (w_i w_j cosh k_i h cosh k_j h)],
 *      I_ij = \int_{-d}^{0} sinh k_i(z + h) sinh k_j(z + h) dz,
 *    (the waterline term of the doubled elevation and the velocity term of the standing wave's
 *    vertical velocity on the wall at x_w = -B/2; at i = j it is the wall limit
 *    rho g / 2 (1 + 2kh / sinh 2kh)), within K_t + 3e-3 of rho g (the leak under the wall);
 *  - the full slow-drift force variance -> Newman's as the wave band narrows (the QTF's
 *    departure from Newman's mid-frequency diagonal is O(mu^2)): relative difference falls as
 *    the band halves;
 *  - the bilinear grid: exact for a bilinear T, 0 outside; with a constant T the slow drift
 *    with the QTF spectrum equals Newman's with the same constant D (1e-12);
 *  - bad input refused (no field, unset frequency, index out of range). */
#include <math.h>
#include <string.h>

#include "dispersion.h"
#include "drift.h"
#include "harness.h"
#include "hydro_fem.h"
#include "mesh_gen.h"
#include "mooring.h"
#include "motion.h"
#include "qtf.h"
#include "slow_drift.h"

typedef struct section_case {
    double B, T, h, x_c, z_c, f_max;
    lw_mesh *mesh;
    lw_hydro_plan *plan;
    lw_body_field *field;
    lw_water water;
} section_case;

static int build(section_case *c, lw_error *err)
{
    c->water = (lw_water){c->h, 1000.0, 9.81};
    double k_max = lw_wavenumber(2.0 * M_PI * c->f_max, c->h, 9.81);
    lw_rect_mesh_params mp = {.breadth = c->B, .draft = c->T, .depth = c->h,
                              .min_wavelength = 2.0 * M_PI / k_max};
    LW_TRY(lw_mesh_rectangle(&c->mesh, &mp, err));
    lw_fem_options o = {.threads = 1};
    LW_TRY(lw_hydro_plan_create(&c->plan, c->mesh, &c->water, c->x_c, c->z_c, &o, err));
    return lw_body_field_create(c->plan, &c->field, err);
}

static void release(section_case *c)
{
    lw_body_field_free(&c->field);
    lw_hydro_plan_free(&c->plan);
    lw_mesh_free(&c->mesh);
}

static void flume_lines(lw_line_spec lines[2])
{
    memset(lines, 0, 2 * sizeof lines[0]);
    for (int i = 0; i < 2; ++i) {
        double s = i ? 1.0 : -1.0;
        snprintf(lines[i].name, sizeof lines[i].name, "%s", i ? "lee" : "seaward");
        lines[i].count = 2;
        lines[i].fairlead_x = 0.15 * s;
        lines[i].fairlead_z = -0.10;
        lines[i].anchor_x = 4.26 * s;
        lines[i].anchor_z = -2.35;
        lines[i].length = 4.7;
        lines[i].weight_in_water = 1.09;
    }
}

/* solve at omega and store frequency i in the moored (motions of sys) and fixed states;
 * the moored R, T for the far field into *mp, the fixed body's hp */
static int set_frequency(section_case *c, const lw_motion *sys, lw_qtf_body *moored,
                         lw_qtf_body *fixed, int i, double omega, lw_hydro_point *hp,
                         lw_motion_point *mp, lw_error *err)
{
    static const double complex zero[3] = {0, 0, 0};
    LW_TRY(lw_hydro_plan_execute_field(c->plan, omega, hp, c->field, err));
    if (sys) {
        LW_TRY(lw_motion_solve(sys, hp, mp, err));
        LW_TRY(lw_qtf_body_set(moored, i, omega, c->field, mp->xi, err));
    }
    return fixed ? lw_qtf_body_set(fixed, i, omega, c->field, zero, err) : LW_OK;
}

static double cmax(double a, double complex b) { return fmax(a, cabs(b)); }

/* each term of the diagonal against drift.c's near field */
static void check_diagonal(const lw_qtf_terms *t, const lw_drift_terms *d, double scale,
                           const char *label)
{
    for (int c = 0; c < 3; ++c) {
        const double complex q[6] = {t->waterline[c], t->velocity[c], t->motion[c],
                                     t->rotation[c], t->hydrostatic[c], t->total[c]};
        const double m[6] = {d->waterline[c], d->velocity[c], d->motion[c], d->rotation[c],
                             d->hydrostatic[c], d->total[c]};
        double big = scale;
        for (int k = 0; k < 6; ++k)
            big = fmax(big, fabs(m[k]));
        for (int k = 0; k < 6; ++k) {
            char what[96];
            snprintf(what, sizeof what, "%s: diagonal term %d mode %d = drift.c", label, k, c);
            CHECK_CLOSE(what, creal(q[k]), m[k], 0, 1e-10 * big);
            snprintf(what, sizeof what, "%s: diagonal term %d mode %d real", label, k, c);
            CHECK_CLOSE(what, cimag(q[k]), 0.0, 0, 1e-10 * big);
        }
    }
}

#define NF 13

static void flume_checks(void)
{
    lw_error err = {0};
    section_case fl = {0.4, 0.1, 2.35, 0.0, 0.026, 2.0, NULL, NULL, NULL, {0, 0, 0}};
    if (build(&fl, &err) != 0) {
        printf("flume: %s\n", err.message);
        CHECK("flume plan", 0);
        return;
    }
    lw_line_spec lines[2];
    flume_lines(lines);
    lw_mooring *moor = NULL;
    CHECK("C2 mooring", lw_mooring_create(&moor, lines, 2, fl.x_c, fl.z_c, &err) == 0);
    lw_mooring_matrices mm;
    memset(&mm, 0, sizeof mm);
    lw_mooring_stiffness(moor, mm.stiffness);
    lw_body body = {150.5, 0.0, 0.026, 5.33, 3.78};
    lw_section_props sec;
    lw_section_props_rectangle(fl.B, fl.T, 0.0, &sec, &err);
    lw_motion *sys = NULL;
    CHECK("flume motion",
          lw_motion_create(&sys, &body, &sec, &fl.water, fl.x_c, fl.z_c, &mm, &err) == 0);
    const lw_water *w = &fl.water;
    const double A = fl.B * fl.T;
    lw_qtf_body *moored = NULL, *fixed = NULL;
    int made = lw_qtf_body_create(&moored, NF, w, fl.x_c, fl.z_c, A, fl.field, &err) == 0 &&
               lw_qtf_body_create(&fixed, NF, w, fl.x_c, fl.z_c, A, fl.field, &err) == 0;
    CHECK("qtf bodies", made);
    if (!moored || !fixed || !sys)
        goto out;

    /* 1. diagonal: drift.c term by term, and the far field */
    double scale_max = 0;
    for (int i = 0; i < NF; ++i) {
        double omega = 2 * M_PI * (0.3 + 0.1 * i);
        lw_hydro_point hp;
        lw_motion_point mp;
        if (set_frequency(&fl, sys, moored, fixed, i, omega, &hp, &mp, &err) != 0) {
            printf("f %d: %s\n", i, err.message);
            CHECK("set frequency", 0);
            goto out;
        }
        double scale = w->density * w->gravity * lw_drift_group_factor(hp.k0, fl.h);
        scale_max = fmax(scale_max, scale);
        double complex zero[3] = {0, 0, 0};
        lw_drift_terms dm, df;
        lw_qtf_terms tm, tf;
        CHECK("near field", lw_drift_near_field(w, omega, fl.x_c, fl.z_c, A, fl.field, mp.xi, &dm,
                                                &err) == 0 &&
                                lw_drift_near_field(w, omega, fl.x_c, fl.z_c, A, fl.field, zero,
                                                    &df, &err) == 0);
        CHECK("pairs", lw_qtf_pair(moored, i, i, &tm, &err) == 0 &&
                           lw_qtf_pair(fixed, i, i, &tf, &err) == 0);
        check_diagonal(&tm, &dm, scale, "moored");
        check_diagonal(&tf, &df, scale, "fixed");
        /* the far field (independent route); test_drift's tolerance for the moving body */
        double far_m = lw_drift_far_field(w, hp.k0, mp.reflection, mp.transmission);
        double far_f = lw_drift_far_field(w, hp.k0, hp.reflection, hp.transmission);
        double big = scale;
        const double complex terms[4] = {tm.waterline[0], tm.velocity[0], tm.motion[0],
                                         tm.rotation[0]};
        for (int k = 0; k < 4; ++k)
            big = cmax(big, terms[k]);
        CHECK_CLOSE("moored diagonal = far field", creal(tm.total[0]), far_m, 0, 1e-3 * big);
        CHECK_CLOSE("fixed diagonal = far field", creal(tf.total[0]), far_f, 0, 1e-3 * scale);
        printf("  f %.1f Hz: diagonal moored %.6g (far %.6g), fixed %.6g (far %.6g) N/m/m^2\n",
               omega / (2 * M_PI), creal(tm.total[0]), far_m, creal(tf.total[0]), far_f);
    }
    /* 2. Hermitian symmetry on every pair */
    {
        double worst = 0;
        for (int i = 0; i < NF; ++i)
            for (int j = 0; j < NF; ++j) {
                lw_qtf_terms a, b;
                lw_qtf_pair(moored, i, j, &a, &err);
                lw_qtf_pair(moored, j, i, &b, &err);
                for (int c = 0; c < 3; ++c) {
                    const double complex pa[6] = {a.waterline[c], a.velocity[c], a.motion[c],
                                                  a.rotation[c], a.hydrostatic[c], a.total[c]};
                    const double complex pb[6] = {b.waterline[c], b.velocity[c], b.motion[c],
                                                  b.rotation[c], b.hydrostatic[c], b.total[c]};
                    for (int k = 0; k < 6; ++k)
                        worst = fmax(worst, cabs(pa[k] - conj(pb[k])));
                }
            }
        printf("  Hermitian symmetry: worst |T_ji - conj T_ij| %.3g N/m/m^2 (scale %.4g)\n",
               worst, scale_max);
        CHECK_CLOSE("T(w_j, w_i) = conj T(w_i, w_j)", worst, 0.0, 0, 1e-12 * scale_max);
        /* an off-diagonal pair is not real (the check above is not vacuous) */
        lw_qtf_terms a;
        lw_qtf_pair(moored, 3, 5, &a, &err);
        CHECK("off-diagonal pair complex", fabs(cimag(a.total[0])) > 1e-3 * cabs(a.total[0]));
    }
    /* 3. mu -> 0 continuity at 0.7 Hz (moored) */
    {
        const double w0 = 2 * M_PI * 0.7, dw[4] = {0.04, 0.02, 0.01, 0.005};
        lw_qtf_body *q = NULL;
        CHECK("continuity body",
              lw_qtf_body_create(&q, 5, w, fl.x_c, fl.z_c, A, fl.field, &err) == 0);
        lw_hydro_point hp;
        lw_motion_point mp;
        int ok = q && set_frequency(&fl, sys, q, NULL, 0, w0, &hp, &mp, &err) == 0;
        for (int k = 0; ok && k < 4; ++k)
            ok = set_frequency(&fl, sys, q, NULL, k + 1, w0 + dw[k], &hp, &mp, &err) == 0;
        CHECK("continuity frequencies", ok);
        if (ok) {
            lw_qtf_terms t0, t;
            lw_qtf_pair(q, 0, 0, &t0, &err);
            double diff[4];
            for (int k = 0; k < 4; ++k) {
                lw_qtf_pair(q, 0, k + 1, &t, &err);
                diff[k] = cabs(t.total[0] - t0.total[0]);
                printf("  mu %.3f rad/s: |T(w, w + mu) - T(w, w)| = %.4g N/m/m^2 (T(w, w) %.4g)\n",
                       dw[k], diff[k], creal(t0.total[0]));
            }
            for (int k = 0; k + 1 < 4; ++k) {
                double ratio = diff[k + 1] / diff[k];
                CHECK_CLOSE("difference halves with mu (linear)", ratio, 0.5, 0.1, 0);
            }
            CHECK("small at the smallest mu", diff[3] < 0.05 * fabs(creal(t0.total[0])));
        }
        lw_qtf_body_free(&q);
    }
    /* 4. full S_F -> Newman's as the band narrows (JONSWAP at 0.8 Hz, between the roll and
     * heave resonances): the table covers w_p (1 +- beta), so mu <= 2 beta w_p */
    {
        enum { NB = 21, NBETA = 4 };
        const double wp = 2 * M_PI * 0.8, beta[NBETA] = {0.08, 0.04, 0.02, 0.01};
        lw_spectrum sp;
        CHECK("spectrum", lw_spectrum_jonswap(&sp, 0.045, 1 / 0.8, 3.3, &err) == 0);
        double rel[2][NBETA];
        int ok = 1;
        for (int b = 0; ok && b < NBETA; ++b) {
            lw_qtf_body *qm = NULL, *qf = NULL;
            ok = lw_qtf_body_create(&qm, NB, w, fl.x_c, fl.z_c, A, fl.field, &err) == 0 &&
                 lw_qtf_body_create(&qf, NB, w, fl.x_c, fl.z_c, A, fl.field, &err) == 0;
            double om[NB];
            for (int i = 0; ok && i < NB; ++i) {
                lw_hydro_point hp;
                lw_motion_point mp;
                om[i] = wp * (1 - beta[b] + 2 * beta[b] * i / (NB - 1));
                ok = set_frequency(&fl, sys, qm, qf, i, om[i], &hp, &mp, &err) == 0;
            }
            for (int body = 0; ok && body < 2; ++body) {
                static double complex T[NB * NB];
                double Dn[3 * NB];
                for (int i = 0; i < NB; ++i) {
                    for (int j = 0; j < NB; ++j) {
                        lw_qtf_terms t;
                        lw_qtf_pair(body ? qf : qm, i, j, &t, &err);
                        T[i * NB + j] = t.total[0];
                    }
                    Dn[3 * i] = creal(T[i * NB + i]);
                    Dn[3 * i + 1] = Dn[3 * i + 2] = 0;
                }
                lw_qtf_grid g = {NB, om, T};
                double mu_max = om[NB - 1] - om[0], vf = 0, vn = 0;
                const int steps = 200;
                for (int k = 0; k <= steps; ++k) {
                    double mu = mu_max * k / steps, wt = (k == 0 || k == steps) ? 0.5 : 1.0;
                    vf += wt * lw_qtf_force_spectrum(&sp, &g, mu);
                    vn += wt * lw_slow_drift_force_spectrum(&sp, NB, om, Dn, mu);
                }
                rel[body][b] = fabs(vf - vn) / vn;
                printf("  %s, band w_p (1 +- %.3g): force variance full %.5g, Newman %.5g "
                       "N^2/m^2 (relative difference %.3g)\n", body ? "fixed" : "moored",
                       beta[b], vf * mu_max / steps, vn * mu_max / steps, rel[body][b]);
            }
            lw_qtf_body_free(&qm);
            lw_qtf_body_free(&qf);
        }
        CHECK("band frequencies", ok);
        for (int body = 0; ok && body < 2; ++body) {
            for (int b = 0; b + 1 < NBETA; ++b)
                CHECK(body ? "fixed: full -> Newman as the band halves"
                           : "moored: full -> Newman as the band halves",
                      rel[body][b + 1] < 0.4 * rel[body][b]);
            CHECK(body ? "fixed: full ~ Newman in the narrowest band"
                       : "moored: full ~ Newman in the narrowest band",
                  rel[body][NBETA - 1] < (body ? 1e-3 : 0.05));
        }
    }
    /* 5. bad input */
    {
        lw_qtf_body *q = NULL;
        lw_qtf_terms t;
        CHECK("no field refused", lw_qtf_body_create(&q, 3, w, 0, 0, A, NULL, &err) == LW_EINVAL &&
                                      q == NULL);
        CHECK("no frequencies refused",
              lw_qtf_body_create(&q, 0, w, 0, 0, A, fl.field, &err) == LW_EINVAL);
        CHECK("body", lw_qtf_body_create(&q, 2, w, 0, 0, A, fl.field, &err) == 0);
        CHECK("unset pair refused", q && lw_qtf_pair(q, 0, 1, &t, &err) == LW_EINVAL);
        double complex zero[3] = {0, 0, 0};
        CHECK("index refused", q && lw_qtf_body_set(q, 2, 1.0, fl.field, zero, &err) == LW_EINVAL);
        CHECK("pair index refused", q && lw_qtf_pair(q, -1, 0, &t, &err) == LW_EINVAL);
        lw_qtf_body_free(&q);
        CHECK("freed", q == NULL);
    }
out:
    lw_qtf_body_free(&moored);
    lw_qtf_body_free(&fixed);
    lw_motion_free(&sys);
    lw_mooring_free(&moor);
    release(&fl);
}

/* \int_{s0}^{s1} sinh(a s) sinh(b s) ds */
static double sinh_sinh(double a, double b, double s0, double s1)
{
    if (fabs(a - b) < 1e-12 * a) {
        return (sinh(2 * a * s1) - sinh(2 * a * s0)) / (4 * a) - (s1 - s0) / 2;
    }
    double d = a * a - b * b;
    double p1 = (a * cosh(a * s1) * sinh(b * s1) - b * sinh(a * s1) * cosh(b * s1)) / d;
    double p0 = (a * cosh(a * s0) * sinh(b * s0) - b * sinh(a * s0) * cosh(b * s0)) / d;
    return p1 - p0;
}

static void wall_checks(void)
{
    lw_error err = {0};
    const double h = 1.0, B = 1.0, d = 0.9, g = 9.81, rho = 1000.0;
    const double kh[4] = {3.0, 2.8, 3.2, 3.5};
    double om[4];
    for (int i = 0; i < 4; ++i)
        om[i] = lw_omega_from_k(kh[i] / h, h, g);
    section_case dd = {B, d, h, 0.0, 0.0, om[3] / (2 * M_PI), NULL, NULL, NULL, {0, 0, 0}};
    if (build(&dd, &err) != 0) {
        printf("deep draft: %s\n", err.message);
        CHECK("deep draft plan", 0);
        return;
    }
    lw_qtf_body *q = NULL;
    CHECK("wall body", lw_qtf_body_create(&q, 4, &dd.water, 0, 0, B * d, dd.field, &err) == 0);
    double Kt = 0;
    int ok = q != NULL;
    for (int i = 0; ok && i < 4; ++i) {
        lw_hydro_point hp;
        ok = set_frequency(&dd, NULL, NULL, q, i, om[i], &hp, NULL, &err) == 0;
        Kt = fmax(Kt, cabs(hp.transmission));
    }
    CHECK("wall frequencies", ok);
    if (ok) {
        const double xw = -B / 2;
        printf("  wall: K_t up to %.3g\n", Kt);
        for (int i = 0; i < 4; ++i)
            for (int j = i; j < 4; ++j) {
                double ki = kh[i] / h, kj = kh[j] / h;
                double I_ij = sinh_sinh(ki, kj, h - d, h);
                double complex want =
                    rho * g * cexp(I * (ki - kj) * xw) *
                    (1 - g * ki * kj * I_ij / (om[i] * om[j] * cosh(ki * h) * cosh(kj * h)));
                lw_qtf_terms t;
                lw_qtf_pair(q, i, j, &t, &err);
                double e = cabs(t.total[0] - want) / (rho * g);
                printf("  wall kh %.1f, %.1f: QTF %.6g%+.6gi, closed form %.6g%+.6gi N/m/m^2 "
                       "(diff %.2e of rho g)\n", kh[i], kh[j], creal(t.total[0]),
                       cimag(t.total[0]), creal(want), cimag(want), e);
                CHECK_CLOSE("wall: quadratic QTF = standing-wave closed form", e, 0.0, 0,
                            Kt + 3e-3);
            }
    }
    lw_qtf_body_free(&q);
    release(&dd);
}

/* the grid and the slow-drift plumbing against exact cases */
static void grid_checks(void)
{
    lw_error err = {0};
    enum { N = 30 };
    double om[N], D[3 * N];
    static double complex T[N * N], Tc[N * N];
    for (int i = 0; i < N; ++i)
        om[i] = 0.5 + 0.1 * i + 0.002 * i * i; /* not uniform */
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            T[i * N + j] = (1.0 + 2.0 * I) + 3.0 * om[i] - 1.5 * I * om[j] + 0.7 * om[i] * om[j];
            Tc[i * N + j] = 1234.0;
        }
    lw_qtf_grid g = {N, om, T};
    double worst = 0;
    for (double w1 = 0.5; w1 <= om[N - 1]; w1 += 0.0371)
        for (double w2 = 0.5; w2 <= om[N - 1]; w2 += 0.0533) {
            double complex want = (1.0 + 2.0 * I) + 3.0 * w1 - 1.5 * I * w2 + 0.7 * w1 * w2;
            worst = fmax(worst, cabs(lw_qtf_grid_eval(&g, w1, w2) - want));
        }
    CHECK_CLOSE("bilinear T exact on the grid", worst, 0.0, 0, 1e-12);
    CHECK("0 outside the grid", lw_qtf_grid_eval(&g, 0.4, 1.0) == 0 &&
                                    lw_qtf_grid_eval(&g, 1.0, om[N - 1] + 1e-9) == 0);
    /* a constant QTF: the QTF spectrum is Newman's with the same constant D */
    for (int i = 0; i < N; ++i) {
        D[3 * i] = 1234.0;
        D[3 * i + 1] = D[3 * i + 2] = 0;
    }
    lw_qtf_grid gc = {N, om, Tc};
    lw_spectrum sp;
    lw_spectrum_bretschneider(&sp, 1.2, 0.25, &err);
    lw_slow_drift a, b;
    CHECK("newman", lw_slow_drift_compute(&sp, N, om, D, 1851.0, 2.0e6, 0.05, &a, &err) == 0);
    CHECK("qtf", lw_slow_drift_compute_with(&sp, N, om, D, lw_qtf_force_spectrum_fn, &gc, 1851.0,
                                            2.0e6, 0.05, &b, &err) == 0);
    CHECK_CLOSE("constant QTF: m0 = Newman's", b.m0, a.m0, 1e-12, 0);
    CHECK_CLOSE("constant QTF: m2 = Newman's", b.m2, a.m2, 1e-12, 0);
    CHECK_CLOSE("constant QTF: force variance = Newman's", b.force_m0, a.force_m0, 1e-12, 0);
    CHECK("no force spectrum refused",
          lw_slow_drift_compute_with(&sp, N, om, D, NULL, &gc, 1851.0, 2.0e6, 0.05, &b, &err) ==
              LW_EINVAL);
}

int main(void)
{
    printf("grid and slow-drift plumbing:\n");
    grid_checks();
    printf("flume pontoon, fixed and C2-moored:\n");
    flume_checks();
    printf("bichromatic wave on a wall (T = 0.9 h):\n");
    wall_checks();
    return lw_test_finish("test_qtf");
}
