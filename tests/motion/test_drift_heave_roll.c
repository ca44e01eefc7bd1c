/* test_drift_heave_roll.c: the near-field mean drift in heave and roll (drift.h), for which
 * there is no far-field momentum identity, checked by independent means (issue 13):
 *  1. convergence under mesh refinement: the flume pontoon of seed 001 (B 0.4 m, T 0.1 m,
 *     h 2.35 m) fixed, moored with the C2 catenaries (rest linearisation) and moored with 5 %
 *     of critical roll damping, and the marina pontoon of issue 13 (B 12 m, T 2.5 m, h 10 m,
 *     50 m module, spring mooring) fixed and moored: the heave force and roll moment on the
 *     default mesh, on the mesh of half the element size and on that of a quarter agree at
 *     every frequency within 1e-3 (roll) and 2e-3 (heave: it converges slowly, see tolerance
 *     below) of the force scale (rho g n in heave, rho g n B/2 in roll;
 *     for the moving body 1e-3 of the largest of that scale and the terms being added, which
 *     near a motion resonance are many times it and cancel); where the differences do not
 *     shrink with the element size the frequency is listed (a note, not a check: the roll's
 *     differences are ~1e-6 of its scale there);
 *     At every frequency the near field's quadratic form in the motions (lw_drift_near_field_form,
 *     used to re-solve the motions at the offset without the field) equals the direct
 *     evaluation to 1e-10 of its largest term, at the computed motions and at arbitrary ones;
 *  2. the wall limit: a deep-draft section (T = 0.9 h) at kh = 6 reflects almost everything
 *     (K_t ~ 2e-3 .. 2e-5) and the wave hardly reaches its keel (sinh^2(0.6) / sinh^2(6) ~
 *     1e-5: at kh = 3 the gap flow under the keel gives 4.5e-3 of rho g n in heave, so that
 *     is no wall); on its weather face the field is the standing wave of amplitude 2a, whose
 *     mean second-order pressure -rho <|grad Phi|^2> / 2 with the waterline term rho g a^2
 *     gives, about (x_c, z_c), the roll moment
 *        M = rho g a^2 z_c + rho a^2 omega^2 / sinh^2 kh \int_{-T}^{0} (z - z_c) sinh^2 k(z + h) dz
 *     (the same terms give the wall force (rho g / 2)(1 + 2kh / sinh 2kh), test_drift), about
 *     (0, 0) and (0.2, -0.4) m; the heave force, from the keel's gap flow alone, vanishes:
 *     all within 1e-3 of their scales (rho g n B/2, rho g n) plus K_t^2.
 *     1e-3 of their scales (rho g n B/2, rho g n) plus K_t^2. */
#include <math.h>
#include <string.h>

#include "body.h"
#include "dispersion.h"
#include "drift.h"
#include "harness.h"
#include "hydro_fem.h"
#include "mesh_gen.h"
#include "mooring.h"
#include "motion.h"

#define LEVELS 3 /* refinement 0, 1, 2 */

typedef struct mesh_level {
    lw_mesh *mesh;
    lw_hydro_plan *plan;
    lw_body_field *field;
} mesh_level;

typedef struct section {
    const char *name;
    double B, T, h, x_c, z_c, f_max;
    lw_water water;
    mesh_level lv[LEVELS];
    lw_section_props sec;
} section;

static int build(section *s, lw_error *err)
{
    s->water = (lw_water){s->h, 1000.0, 9.81};
    double k_max = lw_wavenumber(2.0 * M_PI * s->f_max, s->h, 9.81);
    LW_TRY(lw_section_props_rectangle(s->B, s->T, 0.0, &s->sec, err));
    for (int l = 0; l < LEVELS; ++l) {
        lw_rect_mesh_params mp = {.breadth = s->B, .draft = s->T, .depth = s->h,
                                  .min_wavelength = 2.0 * M_PI / k_max, .refinement = l};
        LW_TRY(lw_mesh_rectangle(&s->lv[l].mesh, &mp, err));
        lw_fem_options o = {.threads = 1};
        LW_TRY(lw_hydro_plan_create(&s->lv[l].plan, s->lv[l].mesh, &s->water, s->x_c, s->z_c, &o,
                                    err));
        LW_TRY(lw_body_field_create(s->lv[l].plan, &s->lv[l].field, err));
    }
    return LW_OK;
}

static void release(section *s)
{
    for (int l = 0; l < LEVELS; ++l) {
        lw_body_field_free(&s->lv[l].field);
        lw_hydro_plan_free(&s->lv[l].plan);
        lw_mesh_free(&s->lv[l].mesh);
    }
}

static double worst[2] = {0, 0}; /* heave, roll: |level 0 - level 2| / scale */
/* Roll: 1e-3 (measured 3.7e-4).  Heave: 2e-3 (measured 1.27e-3 with the keel-corner elements of
 * min(B, T, s_fs)/1000; 2.1e-3 with /200): the near field's heave converges slowly (the keel
 * corners' singular |grad phi|^2 ~ r^{-2/3} on the bottom adds at both corners in heave), so
 * mesh agreement is no proof of accuracy for it; test_drift_middle_field checks it against an
 * independent route (within 1e-3 on the default mesh) -- README "Heave and roll near field". */
static const double tolerance[2] = {2e-3, 1e-3};
static int not_converging = 0;

/* heave and roll drift at f_hz on every level, fixed (sys NULL) or moored with sys */
static void check_frequency(section *s, const lw_motion *sys, double f_hz, const char *label)
{
    lw_error err = {0};
    double omega = 2.0 * M_PI * f_hz;
    double D[LEVELS][3], big[2] = {0, 0}, scale[2] = {0, 0}, far[LEVELS];
    for (int l = 0; l < LEVELS; ++l) {
        lw_hydro_point hp;
        if (lw_hydro_plan_execute_field(s->lv[l].plan, omega, &hp, s->lv[l].field, &err) != 0) {
            printf("%s: %s\n", label, err.message);
            CHECK("execute field", 0);
            return;
        }
        double complex xi[3] = {0, 0, 0};
        far[l] = lw_drift_far_field(&s->water, hp.k0, hp.reflection, hp.transmission);
        if (sys) {
            lw_motion_point mp;
            if (lw_motion_solve(sys, &hp, &mp, &err) != 0) {
                CHECK("motion solve", 0);
                return;
            }
            memcpy(xi, mp.xi, sizeof xi);
            far[l] = lw_drift_far_field(&s->water, hp.k0, mp.reflection, mp.transmission);
        }
        lw_drift_terms t;
        if (lw_drift_near_field(&s->water, omega, s->x_c, s->z_c, s->B * s->T, s->lv[l].field, xi,
                                &t, &err) != 0) {
            CHECK("near field", 0);
            return;
        }
        memcpy(D[l], t.total, sizeof D[l]);
        if (l == 0) {
            /* the quadratic form (drift.h) = the direct near field, at these motions and at
             * motions of every phase and size (it is exact, not a fit) */
            lw_drift_form q;
            CHECK("drift form", lw_drift_near_field_form(&s->water, omega, s->x_c, s->z_c,
                                                         s->B * s->T, s->lv[l].field, &q,
                                                         &err) == 0);
            double complex tries[3][3] = {{xi[0], xi[1], xi[2]},
                                          {0.7 - 2.1 * I, -1.3 + 0.4 * I, 3.0 + 1.1 * I},
                                          {-5.0 * I, 2.5, -0.02 + 0.3 * I}};
            for (int k = 0; k < 3; ++k) {
                lw_drift_terms direct;
                double viaform[3];
                lw_drift_near_field(&s->water, omega, s->x_c, s->z_c, s->B * s->T,
                                    s->lv[l].field, tries[k], &direct, &err);
                lw_drift_form_eval(&q, tries[k], viaform);
                double tsc = 0;
                double parts[5][3];
                memcpy(parts[0], direct.waterline, sizeof parts[0]);
                memcpy(parts[1], direct.velocity, sizeof parts[1]);
                memcpy(parts[2], direct.motion, sizeof parts[2]);
                memcpy(parts[3], direct.rotation, sizeof parts[3]);
                memcpy(parts[4], direct.hydrostatic, sizeof parts[4]);
                for (int pp = 0; pp < 5; ++pp)
                    for (int cc = 0; cc < 3; ++cc)
                        tsc = fmax(tsc, fabs(parts[pp][cc]));
                for (int cc = 0; cc < 3; ++cc)
                    CHECK_CLOSE("drift form = direct near field", viaform[cc], direct.total[cc], 0,
                                1e-10 * tsc + 1e-300);
            }
        }
        if (l == 0) {
            double n = lw_drift_group_factor(hp.k0, s->h);
            scale[0] = s->water.density * s->water.gravity * n;
            scale[1] = scale[0] * 0.5 * s->B;
            big[0] = scale[0];
            big[1] = scale[1];
        }
        double terms[2][5] = {
            {t.waterline[1], t.velocity[1], t.motion[1], t.rotation[1], t.hydrostatic[1]},
            {t.waterline[2], t.velocity[2], t.motion[2], t.rotation[2], t.hydrostatic[2]}};
        for (int c = 0; c < 2; ++c)
            for (int k = 0; k < 5; ++k)
                big[c] = fmax(big[c], fabs(terms[c][k]));
    }
    static const char *const what[2] = {"heave", "roll"};
    for (int c = 0; c < 2; ++c) {
        double d01 = fabs(D[0][c + 1] - D[1][c + 1]), d12 = fabs(D[1][c + 1] - D[2][c + 1]);
        double d02 = fabs(D[0][c + 1] - D[2][c + 1]);
        char name[160];
        snprintf(name, sizeof name, "%s %s %.3f Hz: default mesh = quarter elements", label,
                 what[c], f_hz);
        CHECK_CLOSE(name, D[0][c + 1], D[2][c + 1], 0, tolerance[c] * big[c]);
        snprintf(name, sizeof name, "%s %s %.3f Hz: half = quarter elements", label, what[c], f_hz);
        CHECK_CLOSE(name, D[1][c + 1], D[2][c + 1], 0, tolerance[c] * big[c]);
        /* converging: the finer pair closer than the coarser (beyond round-off) */
        if (!(d12 <= d01 + 1e-9 * big[c])) {
            not_converging++;
            printf("  note %s %s %.3f Hz: |h - h/2| %.3g < |h/2 - h/4| %.3g\n", label, what[c],
                   f_hz, d01, d12);
        }
        worst[c] = fmax(worst[c], d02 / big[c]);
    }
    printf("  %s f %.3f Hz: heave %.6g %.6g %.6g (scale %.4g)  roll %.6g %.6g %.6g (scale %.4g)"
           "  sway near - far %.3g %.3g %.3g\n",
           label, f_hz, D[0][1], D[1][1], D[2][1], big[0], D[0][2], D[1][2], D[2][2], big[1],
           D[0][0] - far[0], D[1][0] - far[1], D[2][0] - far[2]);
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

/* the wall limit (2 above): roll moment and heave force of the deep-draft section */
static void wall_limit(void)
{
    lw_error err = {0};
    section dd = {.name = "deep draft", .B = 1.0, .T = 0.9, .h = 1.0, .f_max = 2.0};
    const double kh = 6.0, h = 1.0, T = 0.9, k = kh / h;
    double omega = lw_omega_from_k(k, h, 9.81);
    dd.f_max = omega / (2.0 * M_PI);
    if (build(&dd, &err) != 0) {
        printf("deep draft: %s\n", err.message);
        CHECK("deep draft plan", 0);
        release(&dd);
        return;
    }
    const double rho = 1000.0, g = 9.81;
    /* the closed-form integral by Simpson's rule on 2000 panels */
    int m = 2000;
    double sum = 0, dz = T / m;
    for (int i = 0; i <= m; ++i) {
        double z = -T + i * dz, sh = sinh(k * (z + h));
        double v = z * sh * sh;
        sum += (i == 0 || i == m) ? v : (i % 2 ? 4 * v : 2 * v);
    }
    double M_wall = rho * omega * omega / (sinh(kh) * sinh(kh)) * sum * dz / 3.0;
    double n = lw_drift_group_factor(k, h), rgn = rho * g * n;
    for (int l = 0; l < LEVELS; ++l) {
        lw_hydro_point hp;
        CHECK("deep draft", lw_hydro_plan_execute_field(dd.lv[l].plan, omega, &hp, dd.lv[l].field,
                                                        &err) == 0);
        double complex zero[3] = {0, 0, 0};
        lw_drift_terms t;
        CHECK("deep draft near field", lw_drift_near_field(&dd.water, omega, 0, 0, dd.B * T,
                                                           dd.lv[l].field, zero, &t, &err) == 0);
        double Kt = cabs(hp.transmission);
        printf("wall limit, refinement %d: roll %.6g N m/m (closed form %.6g), heave %.4g N/m "
               "(rho g n %.4g), K_t %.3g\n", l, t.total[2], M_wall, t.total[1], rgn, Kt);
        CHECK("K_t small", Kt < 0.05);
        CHECK_CLOSE("wall limit: roll moment = standing-wave closed form", t.total[2], M_wall, 0,
                    (1e-3 + Kt * Kt) * rgn * 0.5 * dd.B);
        CHECK_CLOSE("wall limit: heave force -> 0", t.total[1], 0.0, 0, (1e-3 + Kt * Kt) * rgn);
        /* about another point (x_c, z_c) = (0.2, -0.4) m: the waterline force rho g a^2 now has
         * the lever -z_c, the face suction the lever z - z_c (and the heave force, ~0, x_c) */
        const double xr = 0.2, zr = -0.4;
        lw_drift_terms t2;
        CHECK("near field about another point",
              lw_drift_near_field(&dd.water, omega, xr, zr, dd.B * T, dd.lv[l].field, zero, &t2,
                                  &err) == 0);
        double M2 = rho * g * zr + M_wall - zr * rho * omega * omega / (sinh(kh) * sinh(kh)) *
                                               (sinh(2 * kh) / (4 * k) - sinh(2 * k * (h - T)) /
                                                                          (4 * k) - T / 2);
        printf("  about (%.1f, %.1f) m: roll %.6g N m/m (closed form %.6g)\n", xr, zr,
               t2.total[2], M2);
        CHECK_CLOSE("wall limit: roll moment about another point", t2.total[2], M2, 0,
                    (1e-3 + Kt * Kt) * rgn * 0.5 * dd.B);
    }
    release(&dd);
}

int main(int argc, char **argv)
{
    lw_error err = {0};
    if (argc > 1 && !strcmp(argv[1], "wall")) { /* the wall limit alone */
        wall_limit();
        return lw_test_finish("test_drift_heave_roll");
    }
    /* 1. flume pontoon */
    section fl = {.name = "flume", .B = 0.4, .T = 0.1, .h = 2.35, .z_c = 0.026, .f_max = 2.0};
    if (build(&fl, &err) != 0) {
        printf("flume: %s\n", err.message);
        CHECK("flume plans", 0);
        release(&fl);
        return lw_test_finish("test_drift_heave_roll");
    }
    lw_line_spec lines[2];
    flume_lines(lines);
    lw_mooring *moor = NULL;
    CHECK("C2 mooring", lw_mooring_create(&moor, lines, 2, fl.x_c, fl.z_c, &err) == 0);
    lw_mooring_matrices mm;
    memset(&mm, 0, sizeof mm);
    lw_mooring_stiffness(moor, mm.stiffness);
    lw_mooring_free(&moor);
    lw_body body = {150.5, 0.0, 0.026, 5.33, 3.78};
    lw_motion *sys = NULL, *damped = NULL;
    CHECK("flume motion", lw_motion_create(&sys, &body, &fl.sec, &fl.water, fl.x_c, fl.z_c, &mm,
                                           &err) == 0);
    CHECK("flume damped", lw_motion_create(&damped, &body, &fl.sec, &fl.water, fl.x_c, fl.z_c,
                                           &mm, &err) == 0);
    CHECK("roll damping", lw_motion_set_roll_damping_fraction(damped, 0.05, lw_hydro_plan_eval,
                                                              fl.lv[0].plan, &err) == 0);
    printf("flume pontoon fixed:\n");
    for (double f = 0.2; f <= 2.0001; f += 0.1)
        check_frequency(&fl, NULL, f, "flume fixed");
    printf("flume pontoon, C2 mooring:\n");
    for (double f = 0.2; f <= 2.0001; f += 0.1)
        check_frequency(&fl, sys, f, "C2");
    for (double f = 0.60; f <= 0.66; f += 0.01)
        check_frequency(&fl, sys, f, "C2 roll");
    printf("flume pontoon, C2 with 5 %% roll damping:\n");
    for (double f = 0.3; f <= 1.5001; f += 0.3)
        check_frequency(&fl, damped, f, "C2 damped");
    lw_motion_free(&damped);
    lw_motion_free(&sys);
    release(&fl);

    /* 2. marina pontoon */
    section ma = {.name = "marina", .B = 12.0, .T = 2.5, .h = 10.0, .f_max = 0.5};
    if (build(&ma, &err) != 0) {
        printf("marina: %s\n", err.message);
        CHECK("marina plans", 0);
    } else {
        double L = 50.0, mass = 1000.0 * 12.0 * 2.5 * L;
        lw_body mb = {mass, 0.0, -0.5, mass * (12.0 * 12.0 + 2.5 * 2.5) / 12.0, L};
        lw_mooring_matrices ms;
        memset(&ms, 0, sizeof ms);
        ms.stiffness[0][0] = 1851.0;
        ms.stiffness[1][1] = 1.0e4;
        ms.stiffness[2][2] = 1.0e5;
        lw_motion *msys = NULL;
        CHECK("marina motion", lw_motion_create(&msys, &mb, &ma.sec, &ma.water, 0.0, 0.0, &ms,
                                                &err) == 0);
        printf("marina pontoon fixed and moored:\n");
        for (double f = 0.05; f <= 0.5001; f += 0.05) {
            check_frequency(&ma, NULL, f, "marina fixed");
            check_frequency(&ma, msys, f, "marina");
        }
        lw_motion_free(&msys);
    }
    release(&ma);

    wall_limit();
    printf("worst |default - quarter elements|: heave %.2e, roll %.2e of the scale; %d "
           "frequencies where the finer pair differs more\n", worst[0], worst[1], not_converging);
    return lw_test_finish("test_drift_heave_roll");
}
