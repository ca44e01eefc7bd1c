/* terminal_hull.c: the ship as strips, their FEM sectional hydrodynamics, and the strip-theory
 * first-order wave forces in a non-homogeneous wave field.
 * Modelling choices:
 *  - Parametric hull (no offsets table): constant draft T (flat keel everywhere), sectional
 *    area curve A(xi) = A_mid for |xi| <= p (parallel mid-body, xi = 2x/L_pp) and
 *    A_mid (1 - ((|xi| - p)/(1 - p))^n) towards both ends (fore-aft symmetric), with
 *    A_mid = C_m B T and n chosen so that the prismatic coefficient p + (1 - p) n/(n + 1)
 *    equals C_b / C_m.  Each station is a rectangle with two rounded bilges: bilge radius from
 *    C_m at midship, r^2 = (1 - C_m) B T / (2 - pi/2), and locally r = r_mid b / B with the
 *    local beam b solving b T - 2 (1 - pi/4) r^2 = A.  Strips of equal length, midpoint rule;
 *    the displacement reported is the strips' sum.
 *  - Sectional hydrodynamics: leeward's FEM (hydro_fem.h) on each distinct station
 *    (station_mesh.h) in the actual depth, once per hull and depth, on a frequency table of two
 *    uniform segments: hydro_f_low .. hydro_f_min (n_hydro_low points, the long waves: issue 14,
 *    the 0.02 Hz forces must not be held below 0.02 Hz) and hydro_f_min .. hydro_f_max.  Linear
 *    interpolation in omega; below the first point linear towards the exact omega -> 0 limits
 *    (sway and roll forces 0, heave force rho g b, R = 0, T = 1, docs/verification.md 1.5; added
 *    mass and damping of the first point); above the last point the last values.
 *  - Local wave at strip i (on the ship's axis, per unit offshore amplitude): eta and its
 *    gradient.  The transverse gradient splits the local wave into a part travelling to -y
 *    (from the sea, the 2D problem's +x direction) and one travelling to +y (the coast
 *    reflection): A_-/+ = (eta -/+ eta_y / (i k)) / 2 (exact for beam waves; for an oblique
 *    plane wave at angle beta to the ship's axis it gives A_- - A_+ = eta sin(beta), the
 *    Froude-Krylov sway scaling of strip theory in oblique seas).
 *  - Local wavenumber across the ship (issue 14): k_x^2 = -Re(eta_xx / eta) at the strip
 *    (exact for a plane wave and its coast image, and for waves from both breakwater heads
 *    arriving symmetrically, +-k_x), k_y = sqrt(k^2 - k_x^2) (>= 1e-3 k); the parts travelling to -y and +y are A_-/+ = (eta -/+ eta_y / (i k_y)) / 2.
 *  - Sectional sway/heave/roll forces in an oblique wave (strip theory, Journee & Massie,
 *    "Offshore Hydromechanics" ch. 8: each section sees the wave's ACROSS-section wavenumber
 *    k_y = k sin beta): the exact 2D problem of a section in an oblique wave is the modified
 *    Helmholtz equation (grad^2 - k_x^2) phi = 0, which the FEM does not solve.  leeward uses
 *      F(omega, k_y) = F_FEM(omega') + [FK(k, k_y) - FK(k_y, k_y)],
 *    omega' the frequency whose wavenumber is k_y (omega'^2 = g k_y tanh k_y h): the FEM's full
 *    sectional force (Froude-Krylov + diffraction) of the beam problem with the same pressure
 *    gradient across the section, plus the exact change of the Froude-Krylov part from the
 *    vertical profile of the actual wave, FK(k, k_y) = -\int_S p n dS of the incident pressure
 *    rho g cosh k(z+h)/cosh kh e^{i k_y x_2D} (closed form in the width w(z) of the station,
 *    lw_terminal_froude_krylov).  At beta = 90 deg it is the FEM force; for k B << 1 it is
 *    (rho A + mu_11) dv/dt of the across-section orbital acceleration (the diffraction part of
 *    the mapped problem has the same across-section acceleration g k_y).  Mirrored for the +y
 *    part (sway and roll change sign).  2D -> ship axes: x_2D = -y, so sway_ship = -F_sway_2D
 *    and roll_ship = -F_roll_2D for a wave from the sea.
 *  - Surge: Froude-Krylov only, -rho g eta_x \int cosh k(z+h)/cosh kh dA per unit length (the
 *    volume integral of -dp/dx), no longitudinal diffraction.
 *  - Moments about the ship centre on the waterline: pitch -sum x f_heave dx, yaw
 *    sum x f_sway dx; roll from the FEM sections about their waterline centre. */
#include <math.h>
#include <string.h>

#include "dispersion.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "station_mesh.h"
#include "terminal.h"

void lw_terminal_hull_free(lw_terminal_hull **hull)
{
    if (!hull || !*hull)
        return;
    lw_terminal_hull *h = *hull;
    lw_free(h->x);
    lw_free(h->dx);
    lw_free(h->beam);
    lw_free(h->draft);
    lw_free(h->bilge);
    lw_free(h->area);
    lw_free(h->shape);
    lw_free(h->omega);
    lw_free(h->hydro);
    lw_free(h->A6);
    lw_free(h->B6_strip);
    lw_free(h->B6_3d);
    lw_free(h);
    *hull = NULL;
}

/* local beam of the rounded-bilge station of area A, draft T, bilge radius r = c b */
static double beam_for_area(double area, double draft, double radius_per_beam)
{
    double c2 = 2.0 * (1.0 - M_PI / 4.0) * radius_per_beam * radius_per_beam;
    if (c2 <= 0)
        return area / draft;
    return (draft - sqrt(draft * draft - 4.0 * c2 * area)) / (2.0 * c2);
}

static int hull_geometry(lw_terminal_hull *h, const lw_terminal_ship *s, lw_error *err)
{
    int n = s->n_offsets >= 2 ? s->n_offsets : s->n_strips;
    h->n_strips = n;
    h->x = lw_calloc((size_t)n, sizeof(double));
    h->dx = lw_calloc((size_t)n, sizeof(double));
    h->beam = lw_calloc((size_t)n, sizeof(double));
    h->draft = lw_calloc((size_t)n, sizeof(double));
    h->bilge = lw_calloc((size_t)n, sizeof(double));
    h->area = lw_calloc((size_t)n, sizeof(double));
    h->shape = lw_calloc((size_t)n, sizeof(int));
    if (!h->x || !h->dx || !h->beam || !h->draft || !h->bilge || !h->area || !h->shape)
        return lw_fail(err, LW_ENOMEM, "hull of %d strips: out of memory", n);
    if (s->n_offsets >= 2) {
        for (int i = 0; i < n; ++i) {
            h->x[i] = s->offsets[i][0];
            h->beam[i] = s->offsets[i][1];
            h->draft[i] = s->offsets[i][2];
            h->bilge[i] = s->offsets[i][3];
        }
        /* strip lengths: half-way to the neighbours (the end strips reach as far out as in) */
        for (int i = 0; i < n; ++i) {
            double lo = i > 0 ? 0.5 * (h->x[i - 1] + h->x[i]) : h->x[0] - 0.5 * (h->x[1] - h->x[0]);
            double hi = i < n - 1 ? 0.5 * (h->x[i] + h->x[i + 1])
                                  : h->x[n - 1] + 0.5 * (h->x[n - 1] - h->x[n - 2]);
            h->dx[i] = hi - lo;
        }
    } else {
        double L = s->length_pp, B = s->beam, T = s->draft;
        double r_mid = sqrt((1.0 - s->midship_coefficient) * B * T / (2.0 - M_PI / 2.0));
        double a_mid = lw_station_area(B, T, r_mid);
        double cp = s->block_coefficient / s->midship_coefficient, p = s->parallel_midbody;
        double q = (cp - p) / (1.0 - p), expo = q / (1.0 - q);
        for (int i = 0; i < n; ++i) {
            h->dx[i] = L / n;
            h->x[i] = -0.5 * L + (i + 0.5) * L / n;
            double xi = fabs(2.0 * h->x[i] / L);
            double area = xi <= p ? a_mid : a_mid * (1.0 - pow((xi - p) / (1.0 - p), expo));
            double b = xi <= p ? B : beam_for_area(area, T, r_mid / B);
            h->beam[i] = b;
            h->draft[i] = T;
            h->bilge[i] = r_mid * b / B;
        }
    }
    h->displacement = 0;
    for (int i = 0; i < n; ++i) {
        h->area[i] = lw_station_area(h->beam[i], h->draft[i], h->bilge[i]);
        h->displacement += h->area[i] * h->dx[i];
    }
    /* distinct stations */
    h->n_shapes = 0;
    for (int i = 0; i < n; ++i) {
        int found = -1;
        for (int j = 0; j < i && found < 0; ++j)
            if (fabs(h->beam[j] - h->beam[i]) <= 1e-9 * h->beam[i] &&
                fabs(h->draft[j] - h->draft[i]) <= 1e-9 * h->draft[i] &&
                fabs(h->bilge[j] - h->bilge[i]) <= 1e-9 * (h->bilge[i] + 1.0))
                found = h->shape[j];
        h->shape[i] = found >= 0 ? found : h->n_shapes++;
    }
    return LW_OK;
}

/* 8-point Gauss-Legendre on [-1, 1] */
static const double gl_x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                               0.9602898564975363};
static const double gl_w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                               0.1012285362903763};

/* width at height z of a rounded-bilge station in its bilge part (z below z_top = -T + r) */
static double bilge_width(double beam, double bilge, double z_top, double z)
{
    double dz = z_top - z;
    return beam - 2.0 * (bilge - sqrt(fmax(0.0, bilge * bilge - dz * dz)));
}

/* vertical centroid (below the waterline, < 0) of a rounded-bilge station, 8-point Gauss */
static double station_centroid_z(double beam, double draft, double bilge)
{
    double z_top = -draft + bilge, m0 = 0, m1 = 0;
    for (int part = 0; part < 2; ++part) {
        double lo = part == 0 ? z_top : -draft, hi = part == 0 ? 0.0 : z_top;
        double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
        if (!(half > 0))
            continue;
        for (int q = 0; q < 8; ++q) {
            double z = mid + (q < 4 ? -1 : 1) * half * gl_x[q % 4], wq = half * gl_w[q % 4];
            double wz = part == 1 ? bilge_width(beam, bilge, z_top, z) : beam;
            m0 += wq * wz;
            m1 += wq * wz * z;
        }
    }
    return m1 / m0;
}

/* strip 6x6 added mass and damping at table frequency j (ship axes, about the ship centre on
 * the waterline): sum dx G^T T a_2D T G with T = diag(-1, 1, -1) (x_2D = -y, roll_2D = -roll)
 * and G the section motions (sway xi2 + x xi6, heave xi3 - x xi5, roll xi4) */
static void strip_matrices_at(const lw_terminal_hull *h, double omega, double A[36], double B[36])
{
    memset(A, 0, 36 * sizeof(double));
    memset(B, 0, 36 * sizeof(double));
    static const double tsign[3] = {-1.0, 1.0, -1.0};
    for (int i = 0; i < h->n_strips; ++i) {
        lw_strip_section s;
        lw_terminal_strip_section(h, i, omega, &s);
        double x = h->x[i], dx = h->dx[i];
        /* G: 3 x 6 */
        double G[3][6] = {{0, 1, 0, 0, 0, x}, {0, 0, 1, 0, -x, 0}, {0, 0, 0, 1, 0, 0}};
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) {
                double a = 0, b = 0;
                for (int p = 0; p < 3; ++p)
                    for (int q = 0; q < 3; ++q) {
                        double g = G[p][r] * G[q][c];
                        if (g == 0)
                            continue;
                        a += g * tsign[p] * tsign[q] * s.added_mass[p][q];
                        b += g * tsign[p] * tsign[q] * s.damping[p][q];
                    }
                A[6 * r + c] += a * dx;
                B[6 * r + c] += b * dx;
            }
    }
}

#define HASKIND_HEADINGS 360

/* Radiation damping of the whole ship from the 3D Haskind relation (Newman 1962, J. Ship Res.
 * 6(1); Newman 1977 "Marine Hydrodynamics" sec. 6.18, finite depth):
 *   B_jk = k / (8 pi rho g c_g) Re \int_0^{2 pi} X_j(beta) X_k(beta)^* d beta,
 * X_j the strip-theory exciting force of a plane wave of heading beta (open sea).  For k L >> 1
 * it tends to the strip sum of the 2D damping (2D Haskind, docs/verification.md 1.3); at wavelengths
 * comparable with the ship it accounts for the interference of the strips' waves that the
 * 2D strips (each radiating as an infinitely long cylinder) miss. */
static void haskind_matrix_at(const lw_terminal_hull *h, double omega, double B[36],
                              lw_local_wave *waves)
{
    memset(B, 0, 36 * sizeof(double));
    double k = lw_wavenumber(omega, h->depth, h->gravity);
    double cg = lw_group_velocity(omega, k, h->depth);
    lw_water water = {.depth = h->depth, .density = h->density, .gravity = h->gravity};
    double dbeta = 2.0 * M_PI / HASKIND_HEADINGS;
    for (int b = 0; b < HASKIND_HEADINGS; ++b) {
        double beta = (b + 0.5) * dbeta, cb = cos(beta), sb = sin(beta);
        for (int i = 0; i < h->n_strips; ++i) {
            double complex e = cexp(I * k * h->x[i] * cb);
            waves[i].eta = e;
            waves[i].eta_x = I * k * cb * e;
            waves[i].eta_y = I * k * sb * e;
            waves[i].eta_xx = -k * k * cb * cb * e;
        }
        double complex X[6];
        lw_terminal_strip_forces(h, &water, omega, k, waves, X);
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c)
                B[6 * r + c] += creal(X[r] * conj(X[c])) * dbeta;
    }
    double scale = k / (8.0 * M_PI * h->density * h->gravity * cg);
    for (int q = 0; q < 36; ++q)
        B[q] *= scale;
}

static int hull_tables(lw_terminal_hull *h, const lw_terminal_params *p, lw_error *err)
{
    int nf = h->n_freq;
    h->A6 = lw_malloc((size_t)nf * 36 * sizeof(double));
    h->B6_strip = lw_malloc((size_t)nf * 36 * sizeof(double));
    h->B6_3d = lw_malloc((size_t)nf * 36 * sizeof(double));
    lw_local_wave *waves = lw_malloc((size_t)h->n_strips * sizeof *waves);
    if (!h->A6 || !h->B6_strip || !h->B6_3d || !waves) {
        lw_free(waves);
        return lw_fail(err, LW_ENOMEM, "hull: out of memory (6 x 6 tables)");
    }
    for (int j = 0; j < nf; ++j) {
        strip_matrices_at(h, h->omega[j], h->A6 + 36 * j, h->B6_strip + 36 * j);
        haskind_matrix_at(h, h->omega[j], h->B6_3d + 36 * j, waves);
    }
    lw_free(waves);
    /* hydrostatics (about the ship centre on the waterline, G at z_G = KG - T above it):
     * C33 = rho g A_wp, C35 = C53 = -rho g \int x b dx, C55 = rho g (\int x^2 b dx + V (z_B - z_G)),
     * C44 = rho g (\int b^3/12 dx + V (z_B - z_G)) */
    double awp = 0, sx = 0, sxx = 0, it = 0, vzb = 0;
    for (int i = 0; i < h->n_strips; ++i) {
        double b = h->beam[i], dx = h->dx[i], x = h->x[i];
        awp += b * dx;
        sx += x * b * dx;
        sxx += x * x * b * dx;
        it += b * b * b / 12.0 * dx;
        vzb += h->area[i] * dx * station_centroid_z(b, h->draft[i], h->bilge[i]);
    }
    h->z_b = vzb / h->displacement;
    double keel = 0; /* KG is measured from the deepest keel point */
    for (int i = 0; i < h->n_strips; ++i)
        keel = fmax(keel, h->draft[i]);
    h->z_g = p->ship.kg - keel;
    memset(h->C6, 0, sizeof h->C6);
    double rg = h->rho_g, V = h->displacement;
    h->C6[2][2] = rg * awp;
    h->C6[2][4] = h->C6[4][2] = -rg * sx;
    h->C6[3][3] = rg * (it + V * (h->z_b - h->z_g));
    h->C6[4][4] = rg * (sxx + V * (h->z_b - h->z_g));
    h->gm_t = h->C6[3][3] / (rg * V);
    h->gm_l = h->C6[4][4] / (rg * V);
    if (!(h->gm_t > 0))
        return lw_fail_key(err, LW_EPHYSICS, "terminal.ship.kg",
                           "terminal.ship.kg = %g m: the ship is unstable in roll (GM_T = %.3g m "
                           "with KB %.3g m, BM %.3g m); KG must be below %.4g m",
                           p->ship.kg, h->gm_t, keel + h->z_b, it / V, keel + h->z_b + it / V);
    return LW_OK;
}

int lw_terminal_hull_create(lw_terminal_hull **hull, const lw_terminal_params *p, lw_error *err)
{
    if (!hull || !p)
        return lw_fail(err, LW_EINVAL, "lw_terminal_hull_create: NULL argument");
    *hull = NULL;
    lw_terminal_hull *h = lw_calloc(1, sizeof *h);
    if (!h)
        return lw_fail(err, LW_ENOMEM, "hull: out of memory");
    int status = hull_geometry(h, &p->ship, err);
    if (status < 0)
        goto fail;
    h->mass = p->water.density * h->displacement;
    h->density = p->water.density;
    h->gravity = p->water.gravity;
    h->depth = p->water.depth;
    h->rho_g = p->water.density * p->water.gravity;
    double kzz = p->ship.yaw_gyradius * p->ship.length_pp;
    h->yaw_inertia = h->mass * kzz * kzz;
    int nlow = p->n_hydro_low, nf = nlow + p->n_hydro_frequencies;
    h->n_freq = nf;
    h->omega = lw_malloc((size_t)nf * sizeof *h->omega);
    h->hydro = lw_calloc((size_t)nf * h->n_shapes, sizeof *h->hydro);
    if (!h->omega || !h->hydro) {
        status = lw_fail(err, LW_ENOMEM, "hull: out of memory (%d frequencies)", nf);
        goto fail;
    }
    for (int j = 0; j < nlow; ++j) /* the long-wave segment, f_low .. below f_min */
        h->omega[j] = 2.0 * M_PI * (p->hydro_f_low + (p->hydro_f_min - p->hydro_f_low) * j / nlow);
    for (int j = 0; j < p->n_hydro_frequencies; ++j)
        h->omega[nlow + j] =
            2.0 * M_PI *
            (p->hydro_f_min + (p->hydro_f_max - p->hydro_f_min) * j /
                                  (p->n_hydro_frequencies > 1 ? p->n_hydro_frequencies - 1 : 1));
    double k_max = lw_wavenumber(h->omega[nf - 1], p->water.depth, p->water.gravity);
    for (int s = 0; s < h->n_shapes; ++s) {
        int i = 0;
        while (h->shape[i] != s)
            ++i;
        lw_station_mesh_params mp = {.beam = h->beam[i], .draft = h->draft[i],
                                     .bilge_radius = h->bilge[i], .depth = p->water.depth,
                                     .x_r = 0, .min_wavelength = 2.0 * M_PI / k_max,
                                     .refinement = p->mesh_refinement};
        lw_mesh *mesh = NULL;
        lw_hydro_plan *plan = NULL;
        /* the terminal's threads (0: every core, as the plan's default used to be) for the
         * condensation and the sweep; the default radiation condition and solver */
        const int nt = p->threads > 0 ? p->threads : lw_runner_cores();
        const lw_fem_options fo = {.threads = nt};
        const lw_hydro_sweep_options so = {.threads = nt};
        status = lw_station_mesh(&mesh, &mp, err);
        if (status >= 0)
            status = lw_hydro_plan_create(&plan, mesh, &p->water, 0.0, 0.0, &fo, err);
        if (status >= 0)
            status = lw_hydro_sweep(plan, h->omega, nf, h->hydro + (size_t)s * nf, &so, err);
        lw_hydro_plan_free(&plan);
        lw_mesh_free(&mesh);
        if (status < 0) {
            lw_error_prefix(err, "hull station %d (x = %g m, b = %g m): ", i, h->x[i], h->beam[i]);
            goto fail;
        }
    }
    status = hull_tables(h, p, err);
    if (status < 0)
        goto fail;
    *hull = h;
    return LW_OK;
fail:
    lw_terminal_hull_free(&h);
    return status;
}

void lw_terminal_strip_section(const lw_terminal_hull *hull, int strip, double omega,
                               lw_strip_section *out)
{
    const lw_hydro_point *tab = hull->hydro + (size_t)hull->shape[strip] * hull->n_freq;
    int n = hull->n_freq;
    if (n == 1 || omega <= hull->omega[0]) {
        /* below the table: linear from the exact omega -> 0 limits to the first point */
        const lw_hydro_point *a = &tab[0];
        double w = omega > 0 ? omega / hull->omega[0] : 0.0;
        if (n == 1 && omega > hull->omega[0])
            w = 1.0;
        out->force[LW_SWAY] = w * a->exciting_force[LW_SWAY];
        out->force[LW_ROLL] = w * a->exciting_force[LW_ROLL];
        out->force[LW_HEAVE] = (1 - w) * hull->rho_g * hull->beam[strip] + w * a->exciting_force[LW_HEAVE];
        memcpy(out->added_mass, a->added_mass, sizeof out->added_mass);
        memcpy(out->damping, a->radiation_damping, sizeof out->damping);
        out->reflection = w * a->reflection;
        out->transmission = (1 - w) + w * a->transmission;
    } else {
        int j = 0;
        double w = 1.0;
        if (omega < hull->omega[n - 1]) {
            int lo = 0, hi = n - 1; /* omega[lo] < omega <= omega[hi] */
            while (hi - lo > 1) {
                int mid = (lo + hi) / 2;
                if (hull->omega[mid] < omega)
                    lo = mid;
                else
                    hi = mid;
            }
            j = lo;
            w = (omega - hull->omega[j]) / (hull->omega[j + 1] - hull->omega[j]);
        } else {
            j = n - 2;
        }
        const lw_hydro_point *a = &tab[j], *b = &tab[j + 1];
        for (int m = 0; m < 3; ++m)
            out->force[m] = (1 - w) * a->exciting_force[m] + w * b->exciting_force[m];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                out->added_mass[r][c] = (1 - w) * a->added_mass[r][c] + w * b->added_mass[r][c];
                out->damping[r][c] =
                    (1 - w) * a->radiation_damping[r][c] + w * b->radiation_damping[r][c];
            }
        out->reflection = (1 - w) * a->reflection + w * b->reflection;
        out->transmission = (1 - w) * a->transmission + w * b->transmission;
    }
    out->added_mass_sway = out->added_mass[LW_SWAY][LW_SWAY];
    out->damping_sway = out->damping[LW_SWAY][LW_SWAY];
}

/* \int_section cosh k(z+h) / cosh kh dA of a rounded-bilge station */

double lw_terminal_depth_integral(double beam, double draft, double bilge, double depth, double k)
{
    double ch = cosh(k * depth), z_top = -draft + bilge, sum = 0.0;
    /* upper, rectangular part */
    if (k * depth < 1e-8)
        sum = beam * (-z_top);
    else
        sum = beam * (sinh(k * depth) - sinh(k * (depth + z_top))) / (k * ch);
    /* bilge part z in [-T, -T + r] */
    double half = 0.5 * bilge, mid = -draft + half;
    for (int q = 0; q < 8; ++q) {
        double z = mid + (q < 4 ? -1 : 1) * half * gl_x[q % 4];
        sum += half * gl_w[q % 4] * bilge_width(beam, bilge, z_top, z) * cosh(k * (z + depth)) / ch;
    }
    return sum;
}

/* \int_{-w/2}^{w/2} e^{i ky x} dx and \int x e^{i ky x} dx (series for small ky w) */
static double complex width_s(double w, double ky)
{
    double u = 0.5 * ky * w;
    return fabs(u) < 1e-4 ? w * (1.0 - u * u / 6.0) : 2.0 * sin(u) / ky;
}
static double complex width_x(double w, double ky)
{
    double u = 0.5 * ky * w;
    if (fabs(u) < 1e-3)
        return I * ky * w * w * w / 12.0 * (1.0 - u * u / 10.0);
    return -I * (w * cos(u) / ky - 2.0 * sin(u) / (ky * ky));
}

void lw_terminal_froude_krylov(double beam, double draft, double bilge, double depth, double k,
                               double ky, double rho_g, double complex force[3])
{
    double ch = cosh(k * depth);
    double complex fs = 0, fh = 0, fr = 0; /* sway: \int Z S; heave: \int Z' S; roll parts */
    double z_top = -draft + bilge;
    for (int part = 0; part < 2; ++part) {
        double lo = part == 0 ? z_top : -draft, hi = part == 0 ? 0.0 : z_top;
        double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
        if (!(half > 0))
            continue;
        for (int q = 0; q < 8; ++q) {
            double z = mid + (q < 4 ? -1 : 1) * half * gl_x[q % 4], wq = half * gl_w[q % 4];
            double wz = part == 1 ? bilge_width(beam, bilge, z_top, z) : beam;
            double Z = cosh(k * (z + depth)) / ch, Zp = k * sinh(k * (z + depth)) / ch;
            double complex S = width_s(wz, ky), X = width_x(wz, ky);
            fs += wq * Z * S;
            fh += wq * Zp * S;
            fr += wq * (Zp * X - z * I * ky * Z * S);
        }
    }
    force[LW_SWAY] = -I * ky * rho_g * fs;
    force[LW_HEAVE] = rho_g * (width_s(beam, ky) - fh);
    force[LW_ROLL] = rho_g * (width_x(beam, ky) - fr);
}

/* across-section wavenumber of a local wave (see the header comment) */
double lw_terminal_across_wavenumber(const lw_local_wave *w, double k)
{
    double a2 = creal(w->eta * conj(w->eta));
    double kx2 = a2 > 0 ? -creal(w->eta_xx * conj(w->eta)) / a2 : 0.0;
    if (!(kx2 > 0))
        kx2 = 0;
    double ky = k * k > kx2 ? sqrt(k * k - kx2) : 0.0;
    return ky > 1e-3 * k ? ky : 1e-3 * k;
}

void lw_terminal_section_force(const lw_terminal_hull *hull, int strip, double omega, double k,
                               double ky, double complex force[3])
{
    (void)omega;
    double h = hull->depth;
    double omega_y = lw_omega_from_k(ky, h, hull->gravity);
    lw_strip_section sec;
    lw_terminal_strip_section(hull, strip, omega_y, &sec);
    double complex fk_true[3], fk_map[3];
    lw_terminal_froude_krylov(hull->beam[strip], hull->draft[strip], hull->bilge[strip], h, k, ky,
                              hull->rho_g, fk_true);
    lw_terminal_froude_krylov(hull->beam[strip], hull->draft[strip], hull->bilge[strip], h, ky, ky,
                              hull->rho_g, fk_map);
    for (int m = 0; m < 3; ++m)
        force[m] = sec.force[m] + (fk_true[m] - fk_map[m]);
}

double lw_terminal_drift_coefficient(const lw_terminal_hull *hull, int strip, double omega,
                                     double k, double ky)
{
    double h = hull->depth;
    double omega_y = fabs(ky - k) <= 1e-12 * k ? omega : lw_omega_from_k(ky, h, hull->gravity);
    lw_strip_section sec;
    lw_terminal_strip_section(hull, strip, omega_y, &sec);
    double R2 = creal(sec.reflection * conj(sec.reflection));
    double T2 = creal(sec.transmission * conj(sec.transmission));
    double n = 0.5 * (1.0 + (k * h < 350 ? 2.0 * k * h / sinh(2.0 * k * h) : 0.0));
    double s = ky / k;
    return 0.5 * hull->rho_g * n * (1.0 + R2 - T2) * s * s;
}

void lw_terminal_strip_forces(const lw_terminal_hull *hull, const lw_water *water, double omega,
                              double k, const lw_local_wave *waves, double complex force[6])
{
    lw_terminal_strip_forces_ky(hull, water, omega, k, 1, waves, NULL, force);
}

void lw_terminal_strip_forces_ky(const lw_terminal_hull *hull, const lw_water *water,
                                 double omega, double k, int n_sets, const lw_local_wave *waves,
                                 const double *ky_given, double complex *force)
{
    int ns = hull->n_strips;
    for (int m = 0; m < 6 * n_sets; ++m)
        force[m] = 0;
    for (int i = 0; i < ns; ++i) {
        double ky = ky_given ? ky_given[i] : lw_terminal_across_wavenumber(&waves[i], k);
        double complex sec[3];
        lw_terminal_section_force(hull, i, omega, k, ky, sec);
        double fk = lw_terminal_depth_integral(hull->beam[i], hull->draft[i], hull->bilge[i],
                                               water->depth, k);
        double dx = hull->dx[i], x = hull->x[i];
        for (int set = 0; set < n_sets; ++set) {
            const lw_local_wave *w = &waves[(size_t)set * ns + i];
            double complex *f = force + 6 * set;
            double complex to_coast = 0.5 * (w->eta - w->eta_y / (I * ky));
            double complex to_sea = 0.5 * (w->eta + w->eta_y / (I * ky));
            double complex f_sway = -sec[LW_SWAY] * to_coast + sec[LW_SWAY] * to_sea;
            double complex f_heave = sec[LW_HEAVE] * (to_coast + to_sea);
            double complex f_roll = -sec[LW_ROLL] * to_coast + sec[LW_ROLL] * to_sea;
            double complex f_surge = -water->density * water->gravity * fk * w->eta_x;
            f[0] += f_surge * dx;
            f[1] += f_sway * dx;
            f[2] += f_heave * dx;
            f[3] += f_roll * dx;
            f[4] += -x * f_heave * dx;
            f[5] += x * f_sway * dx;
        }
    }
}
