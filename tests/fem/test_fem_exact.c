/* test_fem_exact.c: exact relations of linear 2D hydrodynamics (docs/verification.md section 1)
 * that the FEM must satisfy without any reference solution: energy conservation, damping
 * from the radiated waves, the Haskind relation, the symmetries of a symmetric section,
 * lambda_13^2 = lambda_11 lambda_33, the long-wave and high-frequency limits, Ursell's thin
 * barrier in deep water; and the solver paths: condensed = sparse UMFPACK, the threaded
 * sweep = one-by-one execution, and the plan's argument checks. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dense.h"
#include "fem_test_util.h"
#include "harness.h"

/* Modified Bessel functions for Ursell's formula: I1 by its power series, K1 by
 * Abramowitz & Stegun 9.8.7 (x <= 2) and 9.8.8 (x > 2), |error| < 2.2e-7 relative. */
static double bessel_i1(double x)
{
    double term = 0.5 * x, sum = term;
    for (int k = 1; k < 60; ++k) {
        term *= (0.25 * x * x) / (k * (k + 1.0));
        sum += term;
    }
    return sum;
}

static double bessel_k1(double x)
{
    if (x <= 2.0) {
        double y = x * x / 4.0;
        return log(x / 2.0) * bessel_i1(x) +
               (1.0 / x) * (1.0 + y * (0.15443144 + y * (-0.67278579 + y * (-0.18156897 +
               y * (-0.01919402 + y * (-0.00110404 + y * (-0.00004686)))))));
    }
    double y = 2.0 / x;
    return exp(-x) / sqrt(x) *
           (1.25331414 + y * (0.23498619 + y * (-0.03655620 + y * (0.01504268 +
           y * (-0.00780353 + y * (0.00325614 + y * (-0.00068245)))))));
}

static void test_relations(void)
{
    const double geo[][5] = {{1.0, 0.25, 1.0, 0.0, 0.0}, {0.4, 0.1, 2.35, 0.0, 0.026},
                             {2.0, 0.2, 1.0, 0.0, -0.05}};
    const double khs[] = {0.2, 0.6, 1.0, 2.0, 4.0};
    for (unsigned gi = 0; gi < sizeof geo / sizeof *geo; ++gi) {
        rect_case c = {.B = geo[gi][0], .T = geo[gi][1], .h = geo[gi][2], .x_c = geo[gi][3],
                       .z_c = geo[gi][4], .kh_max = 4.0};
        lw_error err;
        lw_error_clear(&err);
        if (rect_case_build(&c, &err) < 0) {
            CHECK("build", 0);
            continue;
        }
        const int nk = sizeof khs / sizeof *khs;
        lw_hydro_point r[5];
        for (int i = 0; i < nk; ++i)
            CHECK("execute", lw_hydro_plan_execute(c.plan, omega_of_kh(&c, khs[i]), &r[i], &err) == 0);
        hydro_scales s;
        hydro_scales_of(r, nk, &s);
        const double rho = c.water.density, g = c.water.gravity;
        for (int i = 0; i < nk; ++i) {
            const lw_hydro_point *p = &r[i];
            double om = p->omega, k = p->k0;
            double cg = lw_group_velocity(om, k, c.h);
            CHECK_CLOSE("energy |R|^2 + |T|^2 = 1", p->energy_residual, 0.0, 0, 1e-3);
            CHECK_CLOSE("solver residual", p->solver_residual, 0.0, 0, 1e-9);
            CHECK_CLOSE("Re(R T*) = 0 (symmetric fixed body)",
                        creal(p->reflection * conj(p->transmission)), 0.0, 0, 1e-3);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    /* damping from the radiated waves (docs/verification.md 1.2) */
                    double lam = rho * om * om * cg / g *
                                 creal(p->radiation_amp_plus[a] * conj(p->radiation_amp_plus[b]) +
                                       p->radiation_amp_minus[a] * conj(p->radiation_amp_minus[b]));
                    CHECK_CLOSE("lambda from radiated waves", p->radiation_damping[a][b], lam, 0,
                                2e-3 * s.lam[a][b]);
                    CHECK_CLOSE("mu symmetric", p->added_mass[a][b], p->added_mass[b][a], 0,
                                1e-6 * s.mu[a][b]);
                    CHECK_CLOSE("lambda symmetric", p->radiation_damping[a][b],
                                p->radiation_damping[b][a], 0, 1e-6 * s.lam[a][b]);
                }
            /* heave decoupled from sway and roll (symmetric section) */
            CHECK_CLOSE("mu_12 = 0", p->added_mass[0][1], 0.0, 0, 1e-8 * s.mu[0][1]);
            CHECK_CLOSE("mu_23 = 0", p->added_mass[1][2], 0.0, 0, 1e-8 * s.mu[1][2]);
            CHECK_CLOSE("lambda_12 = 0", p->radiation_damping[0][1], 0.0, 0, 1e-8 * s.lam[0][1]);
            CHECK_CLOSE("lambda_13^2 = lambda_11 lambda_33", p->radiation_damping[0][2] * p->radiation_damping[0][2],
                        p->radiation_damping[0][0] * p->radiation_damping[2][2], 0,
                        2e-3 * s.lam[0][0] * s.lam[2][2]);
            /* Haskind: F_j = -2 i omega rho c_g a R_j^- */
            for (int j = 0; j < 3; ++j) {
                double complex hk = -2.0 * I * om * rho * cg * p->radiation_amp_minus[j];
                CHECK_CLOSE("Haskind F_j", cabs(p->exciting_force[j] - hk), 0.0, 0, 3e-3 * s.force[j]);
            }
        }
        rect_case_free(&c);
    }
}

static void test_limits(void)
{
    /* long waves: K_t -> 1, lambda_22 -> (rho B^2/2) sqrt(g/h), |F_2| -> rho g B; the
     * differences must also fall as kh halves (convergence to the limit, not a fit) */
    rect_case c = {.B = 1.0, .T = 0.25, .h = 1.0, .kh_max = 1.0};
    lw_error err;
    lw_error_clear(&err);
    if (rect_case_build(&c, &err) < 0) {
        CHECK("build", 0);
        return;
    }
    const double rho = 1000, g = 9.81, B = 1;
    double lam_limit = 0.5 * rho * B * B * sqrt(g / c.h), f_limit = rho * g * B;
    double prev[3] = {INFINITY, INFINITY, INFINITY};
    const double khs[3] = {0.04, 0.02, 0.01};
    for (int i = 0; i < 3; ++i) {
        lw_hydro_point p;
        CHECK("execute", lw_hydro_plan_execute(c.plan, omega_of_kh(&c, khs[i]), &p, &err) == 0);
        double d[3] = {1.0 - cabs(p.transmission), fabs(p.radiation_damping[1][1] / lam_limit - 1.0),
                       fabs(cabs(p.exciting_force[1]) / f_limit - 1.0)};
        printf("  kh %.2f: 1 - K_t %.2e, lambda_22/limit - 1 %.2e, |F_2|/(rho g B) - 1 %.2e\n", khs[i],
               d[0], d[1], d[2]);
        for (int q = 0; q < 3; ++q) {
            CHECK("long-wave limit approached as kh -> 0", d[q] < prev[q]);
            prev[q] = d[q];
        }
    }
    CHECK_CLOSE("K_t -> 1 at kh = 0.01", prev[0], 0.0, 0, 1e-3);
    CHECK_CLOSE("lambda_22 -> (rho B^2/2) sqrt(g/h) at kh = 0.01", prev[1], 0.0, 0, 0.05);
    CHECK_CLOSE("|F_2| -> rho g B at kh = 0.01", prev[2], 0.0, 0, 0.01);
    rect_case_free(&c);

    /* short waves: the body reflects everything, radiation and heave force vanish */
    rect_case d = {.B = 1.0, .T = 0.5, .h = 1.0, .kh_max = 12.0};
    if (rect_case_build(&d, &err) < 0) {
        CHECK("build", 0);
        return;
    }
    lw_hydro_point p;
    CHECK("execute", lw_hydro_plan_execute(d.plan, omega_of_kh(&d, 12.0), &p, &err) == 0);
    double om = p.omega;
    printf("  kh 12: K_r %.6f, lambda_22/(rho B T omega) %.2e, |F_2|/(rho g B) %.2e\n",
           cabs(p.reflection), p.radiation_damping[1][1] / (1000 * 0.5 * om),
           cabs(p.exciting_force[1]) / (1000 * 9.81));
    CHECK_CLOSE("K_r -> 1 (kT = 6)", cabs(p.reflection), 1.0, 0, 1e-3);
    CHECK_CLOSE("lambda_22 -> 0", p.radiation_damping[1][1] / (1000 * 0.5 * om), 0.0, 0, 1e-3);
    CHECK_CLOSE("|F_2| -> 0", cabs(p.exciting_force[1]) / (1000 * 9.81), 0.0, 0, 1e-2);
    rect_case_free(&d);
}

static void test_ursell(void)
{
    /* thin vertical barrier of draft d in deep water (Ursell 1947), kh = 10.  The FEM body
     * has a thickness B; its effect on R, T is linear in B/d (observed: halving B halves
     * the difference), so the zero-thickness value is extrapolated from B = d/100 and
     * d/200: X(0) = 2 X(d/200) - X(d/100). */
    const double kds[] = {0.25, 0.5, 1.0, 1.5};
    for (unsigned i = 0; i < sizeof kds / sizeof *kds; ++i) {
        double kd = kds[i], t[2] = {0, 0}, r[2] = {0, 0};
        for (int q = 0; q < 2; ++q) {
            rect_case c = {.B = q == 0 ? 0.01 : 0.005, .T = 1.0, .h = 10.0 / kd, .kh_max = 10.0};
            lw_error err;
            lw_error_clear(&err);
            if (rect_case_build(&c, &err) < 0) {
                CHECK("build", 0);
                printf("  %s\n", err.message);
                return;
            }
            lw_hydro_point p;
            CHECK("execute", lw_hydro_plan_execute(c.plan, omega_of_kh(&c, 10.0), &p, &err) == 0);
            t[q] = cabs(p.transmission);
            r[q] = cabs(p.reflection);
            rect_case_free(&c);
        }
        double t0 = 2 * t[1] - t[0], r0 = 2 * r[1] - r[0];
        double i1 = bessel_i1(kd), k1 = bessel_k1(kd), den = sqrt(M_PI * M_PI * i1 * i1 + k1 * k1);
        printf("  Ursell kd %.2f: |T| %.5f (B = d/200: %.5f; exact %.5f), |R| %.5f (%.5f; exact %.5f)\n",
               kd, t0, t[1], k1 / den, r0, r[1], M_PI * i1 / den);
        CHECK_CLOSE("Ursell |T| (B -> 0)", t0, k1 / den, 0, 2e-3);
        CHECK_CLOSE("Ursell |R| (B -> 0)", r0, M_PI * i1 / den, 0, 2e-3);
    }
}

static int same_point(const lw_hydro_point *a, const lw_hydro_point *b, double tol)
{
    double worst = 0, scale = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            worst = fmax(worst, fabs(a->added_mass[i][j] - b->added_mass[i][j]));
            worst = fmax(worst, fabs(a->radiation_damping[i][j] - b->radiation_damping[i][j]));
            scale = fmax(scale, fmax(fabs(b->added_mass[i][j]), fabs(b->radiation_damping[i][j])));
        }
    double fw = 0, fs = 0;
    for (int j = 0; j < 3; ++j) {
        fw = fmax(fw, cabs(a->exciting_force[j] - b->exciting_force[j]));
        fs = fmax(fs, cabs(b->exciting_force[j]));
    }
    double rt = fmax(cabs(a->reflection - b->reflection), cabs(a->transmission - b->transmission));
    return worst <= tol * scale && fw <= tol * fs && rt <= tol;
}

static void test_solver_paths(void)
{
    lw_error err;
    lw_error_clear(&err);
    for (int rad = 0; rad < 2; ++rad) {
        rect_case c = {.B = 1.0, .T = 0.4, .h = 1.5, .kh_max = 3.0, .radiation = rad,
                       .x_r = rad == LW_RADIATION_DAMPER ? 3.0 : 0.0};
        if (rect_case_build(&c, &err) < 0) {
            CHECK("build", 0);
            return;
        }
        lw_hydro_plan *sparse = NULL, *threaded = NULL;
        lw_fem_options os = {.radiation = rad, .threads = 1, .solver = LW_FEM_SOLVER_SPARSE};
        lw_fem_options ot = {.radiation = rad, .threads = 2};
        CHECK("sparse plan", lw_hydro_plan_create(&sparse, c.mesh, &c.water, 0, 0, &os, &err) == 0);
        CHECK("threaded plan", lw_hydro_plan_create(&threaded, c.mesh, &c.water, 0, 0, &ot, &err) == 0);
        enum { NW = 9 };
        double om[NW];
        lw_hydro_point one[NW], many[NW];
        for (int i = 0; i < NW; ++i)
            om[i] = omega_of_kh(&c, 0.1 + 0.35 * i);
        lw_hydro_sweep_options two = {.threads = 2};
        CHECK("sweep", lw_hydro_sweep(threaded, om, NW, many, &two, &err) == 0);
        for (int i = 0; i < NW; ++i) {
            lw_hydro_point sp;
            CHECK("execute", lw_hydro_plan_execute(c.plan, om[i], &one[i], &err) == 0);
            CHECK("sparse execute", lw_hydro_plan_execute(sparse, om[i], &sp, &err) == 0);
            CHECK("condensed = sparse UMFPACK (1e-8)", same_point(&one[i], &sp, 1e-8));
            CHECK("threaded sweep = execute", same_point(&many[i], &one[i], 1e-12));
            CHECK_CLOSE("sweep keeps the frequency", many[i].omega, om[i], 0, 0);
        }
        lw_hydro_plan_free(&sparse);
        lw_hydro_plan_free(&threaded);
        rect_case_free(&c);
    }
}

static long progress_calls, progress_last;
static void count_progress(void *user, long done, long total)
{
    (void)user;
    progress_calls++;
    progress_last = done == total ? done : progress_last;
}

static void test_errors(void)
{
    rect_case c = {.B = 1.0, .T = 0.25, .h = 1.0, .kh_max = 2.0};
    lw_error err;
    lw_error_clear(&err);
    if (rect_case_build(&c, &err) < 0) {
        CHECK("build", 0);
        return;
    }
    lw_hydro_point p;
    CHECK("omega = 0 refused", lw_hydro_plan_execute(c.plan, 0.0, &p, &err) == LW_EINVAL &&
                                   strstr(err.message, "omega = 0"));
    double om[3] = {1.0, -2.0, 3.0};
    lw_hydro_point out[3];
    CHECK("sweep with a negative omega refused",
          lw_hydro_sweep(c.plan, om, 3, out, NULL, &err) == LW_EINVAL &&
              strstr(err.message, "frequency 1"));
    om[1] = 2.0;
    lw_hydro_sweep_options counted = {.progress = count_progress};
    CHECK("sweep with progress", lw_hydro_sweep(c.plan, om, 3, out, &counted, &err) == 0);
    CHECK("progress called per frequency", progress_calls == 3 && progress_last == 3);
    lw_water wrong = c.water;
    wrong.depth = 2.0;
    lw_hydro_plan *plan = NULL;
    CHECK("water depth != mesh depth refused",
          lw_hydro_plan_create(&plan, c.mesh, &wrong, 0, 0, NULL, &err) == LW_EINVAL && !plan);
    lw_fem_options bad = {.radiation = 7};
    CHECK("unknown radiation condition refused",
          lw_hydro_plan_create(&plan, c.mesh, &c.water, 0, 0, &bad, &err) == LW_EINVAL);
    bad = (lw_fem_options){.solver = 5};
    CHECK("unknown solver refused",
          lw_hydro_plan_create(&plan, c.mesh, &c.water, 0, 0, &bad, &err) == LW_EINVAL);
    lw_hydro_plan_free(&plan);
    rect_case_free(&c);
    CHECK("plan free NULLs", c.plan == NULL);
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice: threaded sweeps below */
    test_relations();
    test_limits();
    test_ursell();
    test_solver_paths();
    test_errors();
    return lw_test_finish("test_fem_exact");
}
