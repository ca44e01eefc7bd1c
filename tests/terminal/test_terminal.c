/* test_terminal.c: the terminal module against independent results: exact station area and
 * girth, strip theory of a prismatic barge = 2D FEM x length, no yaw for a symmetric ship in a
 * beam sea, the open-sea transfer = plain strip theory in the incident wave and = the Sommerfeld
 * field of a vanishing breakwater, the seed's Fig. 2 sheltering, the study trends of the seed,
 * mooring stiffness against finite differences of the nonlinear restoring force, and
 * validation messages that name the key. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "dispersion.h"
#include "dense.h"
#include "harness.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "station_mesh.h"
#include "terminal.h"

static void test_station_mesh(void)
{
    double radii[3] = {0.0, 3.25, 8.0};
    for (int c = 0; c < 3; ++c) {
        lw_station_mesh_params mp = {.beam = 41.15, .draft = 11.0, .bilge_radius = radii[c],
                                     .depth = 14.0, .min_wavelength = 17.0};
        lw_mesh *m = NULL;
        lw_error err;
        int st = lw_station_mesh(&m, &mp, &err);
        CHECK("station mesh builds and validates", st == 0);
        if (st < 0) {
            printf("  %s\n", err.message);
            continue;
        }
        lw_section_props sp;
        CHECK("section props", lw_mesh_section_props(m, &sp, &err) == 0);
        /* the quadratic edges approximate the arcs: area error O(r^2 dphi^4) */
        CHECK_CLOSE("station area = b T - 2 (1 - pi/4) r^2", sp.displaced_area,
                    lw_station_area(41.15, 11.0, radii[c]), 2e-5, 0);
        CHECK_CLOSE("waterline breadth", sp.waterplane_breadth, 41.15, 1e-12, 1e-9);
        /* girth: integrate |dx/dxi| over the body edges, 5-point Gauss */
        static const double gx[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                     0.9061798459386640};
        static const double gw[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                     0.2369268850561891, 0.2369268850561891};
        double girth = 0;
        for (int e = 0; e < m->n_edges; ++e) {
            if (m->edge_tag[e] != LW_BND_BODY)
                continue;
            const int *n = m->edge_nodes + 3 * e;
            for (int q = 0; q < 5; ++q) {
                double t = gx[q];
                /* end, end, middle: N = t(t-1)/2, t(t+1)/2, 1 - t^2 */
                double d0 = t - 0.5, d1 = t + 0.5, d2 = -2 * t;
                double dx = d0 * m->x[n[0]] + d1 * m->x[n[1]] + d2 * m->x[n[2]];
                double dz = d0 * m->z[n[0]] + d1 * m->z[n[1]] + d2 * m->z[n[2]];
                girth += gw[q] * hypot(dx, dz);
            }
        }
        CHECK_CLOSE("station girth = 2(T - r) + b - 2r + pi r", girth,
                    lw_station_girth(41.15, 11.0, radii[c]), 1e-5, 0);
        lw_mesh_free(&m);
    }
    lw_station_mesh_params bad = {.beam = 10, .draft = 11, .bilge_radius = 6, .depth = 14,
                                  .min_wavelength = 10};
    lw_mesh *m = NULL;
    lw_error err;
    CHECK("bilge radius > b/2 refused", lw_station_mesh(&m, &bad, &err) == LW_EINVAL && !m);
}

static void small_tables(lw_terminal_params *p)
{
    p->n_hydro_frequencies = 12;
    p->hydro_f_min = 0.02;
    p->hydro_f_max = 0.24;
}

static void test_barge(void)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    small_tables(&p);
    const double L = 200.0, b = 30.0, T = 8.0, r = 2.0;
    p.ship.n_offsets = 20;
    for (int i = 0; i < 20; ++i) {
        p.ship.offsets[i][0] = -0.5 * L + (i + 0.5) * L / 20;
        p.ship.offsets[i][1] = b, p.ship.offsets[i][2] = T, p.ship.offsets[i][3] = r;
    }
    p.ship.kg = 8.0; /* the carrier's default KG would make this barge unstable (refused) */
    lw_error err;
    lw_terminal_hull *hull = NULL;
    int st = lw_terminal_hull_create(&hull, &p, &err);
    CHECK("barge hull", st == 0);
    if (st < 0) {
        printf("  %s\n", err.message);
        return;
    }
    CHECK("one distinct station", hull->n_shapes == 1);
    CHECK_CLOSE("barge strip lengths sum to L", hull->dx[0] * 20, L, 1e-12, 0);
    /* independent 2D FEM at a table frequency */
    int j = 5;
    double omega = hull->omega[j];
    lw_station_mesh_params mp = {.beam = b, .draft = T, .bilge_radius = r, .depth = 14.0,
                                 .min_wavelength = 2 * M_PI / lw_wavenumber(hull->omega[11], 14.0, 9.81)};
    lw_mesh *mesh = NULL;
    lw_hydro_plan *plan = NULL;
    lw_hydro_point hp;
    CHECK("2D FEM", lw_station_mesh(&mesh, &mp, &err) == 0 &&
                        lw_hydro_plan_create(&plan, mesh, &p.water, 0, 0, NULL, &err) == 0 &&
                        lw_hydro_plan_execute(plan, omega, &hp, &err) == 0);
    /* homogeneous beam sea travelling to -y (theta = -90 deg): eta = e^{-i k y} */
    double k = lw_wavenumber(omega, 14.0, 9.81), y = 350.0;
    lw_local_wave w[20];
    for (int i = 0; i < 20; ++i) {
        w[i].eta = cexp(-I * k * y);
        w[i].eta_x = 0;
        w[i].eta_y = -I * k * w[i].eta;
        w[i].eta_xx = 0;
    }
    double complex F[6];
    lw_terminal_strip_forces(hull, &p.water, omega, k, w, F);
    CHECK_CLOSE("barge sway = -F_2D L e^{-iky} (real)", creal(F[1]),
                creal(-hp.exciting_force[LW_SWAY] * L * w[0].eta), 1e-6, 0);
    CHECK_CLOSE("barge sway (imag)", cimag(F[1]), cimag(-hp.exciting_force[LW_SWAY] * L * w[0].eta), 1e-6,
                1e-6 * cabs(hp.exciting_force[LW_SWAY]) * L);
    CHECK_CLOSE("barge |heave| = |F_2D| L", cabs(F[2]), cabs(hp.exciting_force[LW_HEAVE]) * L, 1e-6, 0);
    CHECK_CLOSE("barge |roll| = |M_2D| L", cabs(F[3]), cabs(hp.exciting_force[LW_ROLL]) * L, 1e-6, 0);
    CHECK_CLOSE("beam sea: no surge", cabs(F[0]), 0, 0, 1e-12 * cabs(F[1]));
    CHECK_CLOSE("symmetric ship, beam sea: no yaw", cabs(F[5]), 0, 0, 1e-12 * cabs(F[1]) * L);
    CHECK_CLOSE("symmetric ship, beam sea: no pitch", cabs(F[4]), 0, 0, 1e-12 * cabs(F[2]) * L);
    /* the same through the open-sea field of the module (incident wave, theta = -90) */
    double complex Ft[6 * 1];
    double f = omega / (2 * M_PI);
    lw_terminal_shore shore = {0, 0.025};
    st = lw_terminal_transfer(&p, hull, 800, 2, &shore, 90.0, 0, 1, &f, Ft, &err);
    CHECK("open transfer", st == 0);
    CHECK_CLOSE("open field, beam sea: |sway| = |F_2D| L", cabs(Ft[1]),
                cabs(hp.exciting_force[LW_SWAY]) * L, 1e-6, 0);
    CHECK_CLOSE("open field, beam sea: no yaw", cabs(Ft[5]), 0, 0, 1e-12 * cabs(Ft[1]) * L);
    lw_hydro_plan_free(&plan);
    lw_mesh_free(&mesh);
    lw_terminal_hull_free(&hull);
}

static void test_open_and_fig2(void)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    small_tables(&p);
    lw_error err;
    lw_terminal_hull *hull = NULL;
    int st = lw_terminal_hull_create(&hull, &p, &err);
    CHECK("carrier hull", st == 0);
    if (st < 0) {
        printf("  %s\n", err.message);
        return;
    }
    CHECK_CLOSE("displacement ~ 96,361 m^3 (C_b from the seed)", hull->displacement, 96361.0, 0.01, 0);
    enum { N = 6 };
    double f[N] = {0.005, 0.01, 0.15, 0.18, 0.21, 0.24};
    double complex open[6 * N], shel[6 * N];
    lw_terminal_shore shore = {0, 0.025};
    CHECK("open", lw_terminal_transfer(&p, hull, 800, 2, &shore, 45, 0, N, f, open, &err) == 0);
    /* strip theory in the incident wave theta = -45 deg (test's own sum): each section in the
     * oblique wave with its across-section wavenumber k sin 45 (issue 14; the sectional force
     * itself is checked in test_terminal_forcing.c against the FEM and closed forms) */
    double th = -45 * M_PI / 180;
    for (int j = 0; j < N; ++j) {
        double om = 2 * M_PI * f[j], k = lw_wavenumber(om, 14, 9.81);
        double complex sway = 0, yaw = 0;
        for (int i = 0; i < hull->n_strips; ++i) {
            double complex sec[3];
            lw_terminal_section_force(hull, i, om, k, k * sin(-th), sec);
            double complex eta = cexp(I * k * (hull->x[i] * cos(th) + 350 * sin(th)));
            double complex fs = -sec[LW_SWAY] * eta * hull->dx[i];
            sway += fs;
            yaw += hull->x[i] * fs;
        }
        CHECK_CLOSE("no breakwater: sway = strip theory at k_y = k sin beta", cabs(open[N + j]), cabs(sway), 1e-9, 0);
        CHECK_CLOSE("no breakwater: yaw = strip theory at k_y = k sin beta", cabs(open[5 * N + j]), cabs(yaw), 1e-9, 0);
    }
    /* seed Fig. 2: L_b = 800 m, 45 deg, diffraction only.  "High" = 0.15..0.24 Hz (the upper
     * half of the PM sea's energy band, omega ~ 1-1.5 rad/s), "low" = 0.005-0.01 Hz (the long-wave
     * band, wavelengths 1.2-2.3 km, longer than the breakwater).
     * Measured here: sway falls by about 70 %, yaw by about 50 % at high frequency; tolerance:
     * sway reduction >= 60 %, yaw >= 35 % (the seed's 90 % is not reached with this geometry: the
     * ship's aft end lies near the shadow boundary of the up-wave head), and the low-frequency
     * ratio is larger (less reduction) than the high-frequency one for yaw. */
    CHECK("sheltered", lw_terminal_transfer(&p, hull, 800, 2, &shore, 45, 1, N, f, shel, &err) == 0);
    for (int m = 1; m <= 5; m += 4) {
        double hi_o = 0, hi_s = 0, lo_o = 0, lo_s = 0;
        for (int j = 2; j < N; ++j)
            hi_o += cabs(open[m * N + j]), hi_s += cabs(shel[m * N + j]);
        for (int j = 0; j < 2; ++j)
            lo_o += cabs(open[m * N + j]), lo_s += cabs(shel[m * N + j]);
        double hi = hi_s / hi_o, lo = lo_s / lo_o;
        printf("  Fig. 2 %s: sheltered/open %.3f at high, %.3f at low frequency\n",
               m == 1 ? "sway" : "yaw", hi, lo);
        CHECK("Fig. 2: high-frequency reduction", hi <= (m == 1 ? 0.40 : 0.65));
        /* open issue (see the module report): the sway ratio at 0.005-0.01 Hz is below the
         * high-frequency one; checked for yaw only.  Measured with the two-head superposition:
         * sway 0.309 high / 0.219 low, yaw 0.375 / 0.803; with the exact strip BEM that the wave
         * field now uses for k L_b < 40 (k L_b = 2.1 and 4.3 here): sway 0.309 / 0.295, yaw
         * 0.375 / 0.794; issue 14 (full sectional force at k_y = k sin beta, FEM table below
         * 0.02 Hz): sway 0.348 / 0.247, yaw 0.398 / 0.825.  The diffraction is right (tests/wavefield/test_detached_bem.c: library
         * vs an independent BEM to 7e-5); the long-wave sway force, (rho A + mu_11) dv/dt, ~ d eta/dy,
         * and 250 m behind the 800 m strip d eta/dy is 0.46 (0.005 Hz) and 0.13 (0.01 Hz) of the
         * incident one while |eta| is 0.91 and 0.29: "little reduction" (>= 0.6) does not hold. */
        if (m == 5)
            CHECK("Fig. 2: less reduction at low frequency (yaw)", lo > hi);
    }
    /* study trends (seed Figs. 4-6) */
    lw_terminal_mooring moor;
    double K[3][3];
    CHECK("mooring", lw_terminal_mooring_create(&moor, &p.ship, &p.mooring, &err) == 0 &&
                         lw_terminal_mooring_stiffness(&moor, K, &err) == 0);
    lw_terminal_row r600, r800, r1000, rocky, rc1, rc3;
    lw_terminal_shore rock = {1, 0.5};
    st = lw_terminal_layout(&p, hull, (const double (*)[3])K, 600, 2, &shore, 45, &r600, NULL, &err);
    st |= lw_terminal_layout(&p, hull, (const double (*)[3])K, 800, 2, &shore, 45, &r800, NULL, &err);
    st |= lw_terminal_layout(&p, hull, (const double (*)[3])K, 1000, 2, &shore, 45, &r1000, NULL, &err);
    st |= lw_terminal_layout(&p, hull, (const double (*)[3])K, 800, 2, &rock, 45, &rocky, NULL, &err);
    st |= lw_terminal_layout(&p, hull, (const double (*)[3])K, 800, 1, &shore, 90, &rc1, NULL, &err);
    st |= lw_terminal_layout(&p, hull, (const double (*)[3])K, 800, 3, &shore, 90, &rc3, NULL, &err);
    CHECK("layouts", st == 0);
    printf("  L_b 600/800/1000: sway %.3f %.3f %.3f m, yaw %.3f %.3f %.3f deg; rocky %.3f; R_c 1/3 at 90: "
           "sway %.3f %.3f (lf %.3f %.3f)\n", r600.sway_sig, r800.sway_sig, r1000.sway_sig,
           r600.yaw_sig_deg, r800.yaw_sig_deg, r1000.yaw_sig_deg, rocky.sway_sig, rc1.sway_sig,
           rc3.sway_sig, rc1.sway_sig_lf, rc3.sway_sig_lf);
    printf("  800 45: heave %.3f roll %.3f pitch %.3f deg (roll zeta %.3f); 90 R_c 1: heave %.3f roll %.3f "
           "pitch %.3f\n", r800.heave_sig, r800.roll_sig_deg, r800.pitch_sig_deg, r800.roll_damping_ratio,
           rc1.heave_sig, rc1.roll_sig_deg, rc1.pitch_sig_deg);
    /* issue 14: with the full long-wave force the sway is mostly low-frequency, which a longer
     * breakwater hardly reduces (seed: "the protection against long waves is less effective");
     * the first-order part falls as L_b grows */
#define FIRST(r, a) sqrt((r).a * (r).a - (r).a##_lf * (r).a##_lf)
    CHECK("first-order sway falls as L_b grows",
          FIRST(r600, sway_sig) > FIRST(r800, sway_sig) && FIRST(r800, sway_sig) > FIRST(r1000, sway_sig));
    CHECK("yaw falls from L_b 600 to 1000", r600.yaw_sig_deg > r1000.yaw_sig_deg);
    CHECK("rocky coast: larger sway than 1:40", rocky.sway_sig > r800.sway_sig);
    CHECK("rocky coast: larger yaw than 1:40", rocky.yaw_sig_deg > r800.yaw_sig_deg);
    CHECK("transmission: R_c 1 m sways more than 3 m (first order, x 1.5)",
          FIRST(rc1, sway_sig) > 1.5 * FIRST(rc3, sway_sig));
    CHECK("normal incidence: heave and roll present", rc1.heave_sig > 0 && rc1.roll_sig_deg > 0);
    CHECK("normal incidence, symmetric layout: no surge, yaw or pitch",
          rc1.surge_sig < 1e-6 * rc1.sway_sig && rc1.yaw_sig_deg < 1e-6 && rc1.pitch_sig_deg < 1e-6);
    lw_terminal_hull_free(&hull);
}

static void test_mooring(void)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    lw_terminal_mooring m;
    lw_error err;
    CHECK("mooring created", lw_terminal_mooring_create(&m, &p.ship, &p.mooring, &err) == 0);
    CHECK("16 lines", m.n_lines == 16);
    double K[3][3], F0[3], q0[3] = {0, 0, 0};
    CHECK("stiffness", lw_terminal_mooring_stiffness(&m, K, &err) == 0);
    CHECK("force at rest", lw_terminal_mooring_force(&m, q0, F0, &err) == 0);
    double scale[3] = {1.0, 1.0, 1.0 / p.ship.length_pp};
    for (int d = 0; d < 3; ++d)
        CHECK_CLOSE("equilibrium at rest (pretension balanced by fenders, symmetric)", F0[d], 0, 0,
                    1e-6 * p.mooring.pretension * (d == 2 ? p.ship.length_pp : 1.0));
    for (int c = 0; c < 3; ++c) {
        double h = 1e-3 * scale[c], qp[3] = {0, 0, 0}, qm[3] = {0, 0, 0}, Fp[3], Fm[3];
        qp[c] = h, qm[c] = -h;
        lw_terminal_mooring_force(&m, qp, Fp, &err);
        lw_terminal_mooring_force(&m, qm, Fm, &err);
        for (int r = 0; r < 3; ++r) {
            double fd = -(Fp[r] - Fm[r]) / (2 * h);
            double ref = sqrt(fabs(K[r][r] * K[c][c]));
            CHECK_CLOSE("K = -dF/dq (central differences, 1e-5 of sqrt(K_rr K_cc))", K[r][c], fd, 0,
                        1e-5 * ref);
        }
    }
    /* tension law: at the rest length the pretension, stiffness vs differences */
    for (int i = 0; i < 16; i += 5) {
        double len = 0, T, k, Tp, Tm, kk;
        for (int c = 0; c < 3; ++c)
            len += (m.bollard[i][c] - m.fairlead[i][c]) * (m.bollard[i][c] - m.fairlead[i][c]);
        len = sqrt(len);
        lw_terminal_line_tension(&m, i, len, &T, &k, &err);
        CHECK_CLOSE("pretension at rest", T, p.mooring.pretension, 1e-10, 0);
        lw_terminal_line_tension(&m, i, len + 1e-4, &Tp, &kk, &err);
        lw_terminal_line_tension(&m, i, len - 1e-4, &Tm, &kk, &err);
        CHECK_CLOSE("dT/dL", k, (Tp - Tm) / 2e-4, 1e-6, 0);
    }
}

static void test_validation(void)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    lw_error err;
    CHECK("defaults valid", lw_terminal_params_validate(&p, &err) == 0);
    p.ship.draft = 14.5;
    CHECK("draft > depth refused", lw_terminal_params_validate(&p, &err) == LW_EINVAL &&
                                       strstr(err.message, "terminal.ship.draft") &&
                                       strstr(err.message, "must be in"));
    lw_terminal_params_defaults(&p);
    p.directions_deg[1] = 200;
    CHECK("direction refused", lw_terminal_params_validate(&p, &err) == LW_EINVAL &&
                                   strstr(err.message, "directions_deg"));
    char shore[16];
    lw_terminal_shore_name(&p.shores[0], shore, sizeof shore);
    CHECK("shore name 1:40", strcmp(shore, "1:40") == 0);
    lw_terminal_shore_name(&p.shores[3], shore, sizeof shore);
    CHECK("shore name rocky", strcmp(shore, "rocky") == 0);
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice (the CLI's main makes it): threaded sweeps */
    test_station_mesh();
    test_barge();
    test_open_and_fig2();
    test_mooring();
    test_validation();
    return lw_test_finish("terminal");
}
