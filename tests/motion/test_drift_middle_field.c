/* test_drift_middle_field.c: a second, independent route to the mean drift force in heave and
 * the roll moment (issue 13), which have no far-field identity: the control-surface
 * ("middle-field") form of the velocity term (Chen 2007, J. Eng. Math.: in 2D the momentum
 * flux of the first-order field through the rest of the boundary of the fluid domain), which
 * never integrates |grad phi|^2 on the body, so the keel corners' r^{-2/3} does not enter it.
 *
 * The identity: for a harmonic first-order potential Phi the tensor
 *     T_ij = <Phi_i Phi_j> - delta_ij <|grad Phi|^2> / 2
 * is divergence-free (d_j T_ij = <Phi_j Phi_ij> + <Phi_i lap Phi> - <Phi_j Phi_ij> = 0) and
 * symmetric, so its moment (x - x_c) T_zj - (z - z_c) T_xj is divergence-free too.  Over the
 * mean fluid domain of the FEM (body S_B, free surface z = 0, bed z = -h and the two radiation
 * boundaries x = x_left, x_right) the outward fluxes sum to zero; on the body (n out of the body
 * into the fluid) T(-n) = -grad Phi Phi_n + <|grad Phi|^2> n / 2, hence the near field's
 * velocity term (drift.h)
 *     (rho/2) \int_{S_B} <|grad Phi|^2> n dS
 *        = rho \int_{S_B} <grad Phi Phi_n> dS - rho \int_{FS + bed + radiation} T n_out ds
 * (and the same with the moment arms).  On the free surface Phi_z = (omega^2/g) Phi, on the bed
 * Phi_z = 0, so they need only the potential and its derivative along the boundary; on the
 * radiation boundaries the normal derivative is the FEM's own Dirichlet-to-Neumann map (the
 * propagating and evanescent modes, projected from the boundary values).  The body integral
 * <grad Phi Phi_n> vanishes for the fixed body (Phi_n = 0) and for the moving body is only
 * r^{-1/3} singular at the corners.  Everything else of the near field (waterline, motion,
 * rotation and hydrostatic terms) is the same in both routes, so the totals differ exactly by
 * the velocity terms.
 *
 * The FEM's nodal solutions come from the exported sparse system (lw_hydro_plan_system,
 * solved here with UMFPACK through splu.h); they are the same four solutions the body field
 * (lw_hydro_plan_execute_field) is built from (checked at the waterline nodes).
 *
 * Checks (README "Heave and roll near field" and the verification table), the flume pontoon
 * of seed 001 fixed, C2-moored (0.2-2 Hz and through the roll resonance) and with 5 % roll
 * damping, the marina pontoon of issue 13 fixed and moored 0.05-0.5 Hz; scale rho g n (sway,
 * heave), rho g n B/2 (roll), or the largest term added when larger (moored):
 *  1. the route itself: in sway the middle field = the far field (momentum flux with K_r,
 *     K_t) within 2e-4 of the scale on the default and the half-size mesh (measured 6e-5);
 *  2. the target: the near field on the default mesh = the middle field on the
 *     half-size mesh within 1e-3 in heave and roll at every frequency, except the top of the
 *     marina's band (0.5 Hz, the shortest wave the mesh is sized for: 1.5e-3, measured
 *     1.06e-3) and the undamped roll resonance (0.62, 0.63 Hz, where the first-order roll
 *     itself changes with the mesh: 1.5e-3, measured 1.13e-3; there the two routes on the
 *     same default mesh agree within 1e-3, measured 2.7e-4);
 *  3. the reference: the middle field on the half-size mesh = on the quarter-size mesh
 *     within 4e-4 where it is least converged (measured 2.6e-4); argument "quick" skips it.
 * The near field's heave converges slowly to the middle field (it stays ~4e-4 off even on
 * the quarter mesh at 1 Hz); the middle field converges fast (half vs quarter 3e-5 there)
 * except at the top of each band, where on the default mesh its roll is 3.5e-3 off. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "body.h"
#include "dispersion.h"
#include "drift.h"
#include "harness.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "mesh_gen.h"
#include "mooring.h"
#include "motion.h"
#include "q8.h"
#include "quadrature.h"
#include "splu.h"

#define LEVELS 3
#define GAUSS 32 /* per edge: the radiation boundary's projection on up to ~30 vertical modes */
#define MAX_MODES 200

typedef struct mesh_level {
    lw_mesh *mesh;
    lw_hydro_plan *plan;
    lw_body_field *field;
    long n, nnz;
    const long *cp, *ri;
    lw_splu_symbolic *sym;
    lw_splu_numeric *num;
    double complex *values, *rhs, *sol;
    int n_evanescent;
} mesh_level;

typedef struct section {
    const char *name;
    double B, T, h, x_c, z_c, f_max;
    lw_water water;
    mesh_level lv[LEVELS];
    lw_section_props sec;
} section;

static double gx[GAUSS], gw[GAUSS];

static int build(section *s, int levels, lw_error *err)
{
    s->water = (lw_water){s->h, 1000.0, 9.81};
    double k_max = lw_wavenumber(2.0 * M_PI * s->f_max, s->h, 9.81);
    LW_TRY(lw_section_props_rectangle(s->B, s->T, 0.0, &s->sec, err));
    for (int l = 0; l < levels; ++l) {
        mesh_level *v = &s->lv[l];
        lw_rect_mesh_params mp = {.breadth = s->B, .draft = s->T, .depth = s->h,
                                  .min_wavelength = 2.0 * M_PI / k_max, .refinement = l};
        LW_TRY(lw_mesh_rectangle(&v->mesh, &mp, err));
        lw_fem_options o = {.threads = 1, .solver = LW_FEM_SOLVER_SPARSE};
        LW_TRY(lw_hydro_plan_create(&v->plan, v->mesh, &s->water, s->x_c, s->z_c, &o, err));
        LW_TRY(lw_body_field_create(v->plan, &v->field, err));
        LW_TRY(lw_hydro_plan_pattern(v->plan, &v->n, &v->nnz, &v->cp, &v->ri, err));
        LW_TRY(lw_splu_analyze(&v->sym, v->n, v->cp, v->ri, err));
        LW_TRY(lw_splu_numeric_create(&v->num, v->sym, err));
        v->values = lw_malloc((size_t)v->nnz * sizeof *v->values);
        v->rhs = lw_malloc(4 * (size_t)v->n * sizeof *v->rhs);
        v->sol = lw_malloc(4 * (size_t)v->n * sizeof *v->sol);
        if (!v->values || !v->rhs || !v->sol)
            return lw_fail(err, LW_ENOMEM, "out of memory");
        lw_fem_plan_info info;
        lw_hydro_plan_info_get(v->plan, &info);
        v->n_evanescent = info.n_evanescent;
        if (v->n_evanescent > MAX_MODES)
            return lw_fail(err, LW_EINVAL, "%d evanescent modes (test room %d)", v->n_evanescent,
                           MAX_MODES);
    }
    return LW_OK;
}

static void release(section *s)
{
    for (int l = 0; l < LEVELS; ++l) {
        mesh_level *v = &s->lv[l];
        lw_free(v->values);
        lw_free(v->rhs);
        lw_free(v->sol);
        lw_splu_numeric_free(&v->num);
        lw_splu_symbolic_free(&v->sym);
        lw_body_field_free(&v->field);
        lw_hydro_plan_free(&v->plan);
        lw_mesh_free(&v->mesh);
    }
}

static inline double mp(double complex a, double complex b) { return 0.5 * creal(a * conj(b)); }

/* Z_0 = cosh k(z+h) / cosh kh and its z-derivative, without overflow */
static void mode0(double k, double z, double h, double *Z, double *dZ)
{
    double e = exp(k * z), a = exp(-2.0 * k * (z + h)), c = 1.0 / (1.0 + exp(-2.0 * k * h));
    *Z = e * (1.0 + a) * c;
    *dZ = k * e * (1.0 - a) * c;
}

typedef struct flux_context {
    const lw_water *w;
    double omega, k0, x_c, z_c;
    double complex amp; /* incident phi_I = amp Z_0(z) e^{i k x} for a = 1 m */
    double acc[3];      /* \int T n_out ds: x, z, moment */
} flux_context;

static void incident(const flux_context *c, double x, double z, double complex *p,
                     double complex *px, double complex *pz)
{
    double Z, dZ;
    mode0(c->k0, z, c->w->depth, &Z, &dZ);
    double complex e = c->amp * cexp(I * c->k0 * x);
    *p = e * Z;
    *px = I * c->k0 * e * Z;
    *pz = e * dZ;
}

/* T n_out at (x, z) times the weight wq into the accumulators */
static void add_flux(flux_context *c, double x, double z, double complex Px, double complex Pz,
                     double nx, double nz, double wq)
{
    double xx = mp(Px, Px), zz = mp(Pz, Pz), xz = mp(Px, Pz), half = 0.5 * (xx + zz);
    double tx = xx * nx + xz * nz - half * nx, tz = xz * nx + zz * nz - half * nz;
    c->acc[0] += tx * wq;
    c->acc[1] += tz * wq;
    c->acc[2] += ((x - c->x_c) * tz - (z - c->z_c) * tx) * wq;
}

/* scattered + radiated nodal values of the edge e, its Gauss point q: position, value and
 * derivative along the edge (per unit reference coordinate), d(x, z)/dxi */
typedef struct edge_point {
    double x, z, dx, dz;
    double complex u, du;
} edge_point;

static edge_point at_edge(const mesh_level *v, int e, int q, const double complex vel[3])
{
    const lw_mesh *m = v->mesh;
    const long n = v->n;
    const int *en = m->edge_nodes + 3 * e;
    double N[3], dN[3];
    lw_line3_shape(gx[q], N, dN);
    edge_point p = {0};
    for (int a = 0; a < 3; ++a) {
        double complex u = v->sol[3 * n + en[a]];
        for (int j = 0; j < 3; ++j)
            u += vel[j] * v->sol[j * n + en[a]];
        p.x += N[a] * m->x[en[a]];
        p.z += N[a] * m->z[en[a]];
        p.dx += dN[a] * m->x[en[a]];
        p.dz += dN[a] * m->z[en[a]];
        p.u += N[a] * u;
        p.du += dN[a] * u;
    }
    return p;
}

/* The velocity term (rho/2) \int <|grad Phi|^2> N dS by the control-surface identity (header),
 * from the nodal solutions (radiation per unit velocity, scattered) of level v with the body
 * velocities vel[3] and the body field (for the body integral of the moving body). */
static void middle_field(const mesh_level *v, const lw_water *w, double omega, double k0,
                         double x_c, double z_c, const double complex vel[3], double out[3])
{
    const lw_mesh *m = v->mesh;
    const double g = w->gravity, h = w->depth, rho = w->density;
    flux_context c = {.w = w, .omega = omega, .k0 = k0, .x_c = x_c, .z_c = z_c,
                      .amp = -I * g / omega};
    double kn[MAX_MODES];
    const int ne = v->n_evanescent;
    lw_evanescent_wavenumbers(omega, h, g, ne, kn);
    for (int side = 0; side < 2; ++side) {
        /* radiation boundary: project the outgoing boundary values on the vertical modes,
         * which the FEM's DtN map differentiates exactly */
        int tag = side ? LW_BND_RADIATION_RIGHT : LW_BND_RADIATION_LEFT;
        double complex coef[MAX_MODES + 1] = {0};
        double norm[MAX_MODES + 1] = {0};
        for (int e = 0; e < m->n_edges; ++e) {
            if (m->edge_tag[e] != tag)
                continue;
            for (int q = 0; q < GAUSS; ++q) {
                edge_point p = at_edge(v, e, q, vel);
                double wq = gw[q] * fabs(p.dz), Z0, dZ0;
                mode0(k0, p.z, h, &Z0, &dZ0);
                coef[0] += p.u * Z0 * wq;
                norm[0] += Z0 * Z0 * wq;
                for (int i = 0; i < ne; ++i) {
                    double Zi = cos(kn[i] * (p.z + h));
                    coef[i + 1] += p.u * Zi * wq;
                    norm[i + 1] += Zi * Zi * wq;
                }
            }
        }
        for (int i = 0; i <= ne; ++i)
            coef[i] /= norm[i];
        double sx = side ? 1.0 : -1.0;
        for (int e = 0; e < m->n_edges; ++e) {
            if (m->edge_tag[e] != tag)
                continue;
            for (int q = 0; q < GAUSS; ++q) {
                edge_point p = at_edge(v, e, q, vel);
                double wq = gw[q] * fabs(p.dz), Z0, dZ0;
                mode0(k0, p.z, h, &Z0, &dZ0);
                double complex un = I * k0 * coef[0] * Z0;
                for (int i = 0; i < ne; ++i)
                    un -= kn[i] * coef[i + 1] * cos(kn[i] * (p.z + h));
                double complex pI, pIx, pIz;
                incident(&c, p.x, p.z, &pI, &pIx, &pIz);
                add_flux(&c, p.x, p.z, sx * un + pIx, p.du / p.dz + pIz, sx, 0.0, wq);
            }
        }
    }
    /* the free surface (Phi_z = (omega^2 / g) Phi) and the bed (Phi_z = 0): the potential and
     * its derivative along the edge from the edge's quadratic interpolation */
    for (int e = 0; e < m->n_edges; ++e) {
        int tag = m->edge_tag[e];
        if (tag != LW_BND_FREE_SURFACE && tag != LW_BND_BED)
            continue;
        for (int q = 0; q < GAUSS; ++q) {
            edge_point p = at_edge(v, e, q, vel);
            double wq = gw[q] * fabs(p.dx);
            double complex pI, pIx, pIz;
            incident(&c, p.x, p.z, &pI, &pIx, &pIz);
            double complex Px = p.du / p.dx + pIx;
            if (tag == LW_BND_FREE_SURFACE)
                add_flux(&c, p.x, p.z, Px, omega * omega / g * (p.u + pI), 0.0, 1.0, wq);
            else
                add_flux(&c, p.x, p.z, Px, 0.0, 0.0, -1.0, wq);
        }
    }
    /* the body: \int <grad Phi Phi_n> dS, Phi_n the body's normal velocity (0 when fixed) */
    const lw_body_field *f = v->field;
    const int np = f->n_points;
    double body[3] = {0, 0, 0};
    for (int q = 0; q < np; ++q) {
        double x = f->x[q], z = f->z[q], nx = f->nx[q], nz = f->nz[q];
        double N[3] = {nx, nz, (x - x_c) * nz - (z - z_c) * nx};
        double complex phs = f->dphi_ds[3 * (size_t)np + q], phn = 0;
        for (int j = 0; j < 3; ++j) {
            phs += vel[j] * f->dphi_ds[(size_t)j * np + q];
            phn += vel[j] * N[j];
        }
        double complex Px = phn * nx + phs * f->tx[q], Pz = phn * nz + phs * f->tz[q];
        body[0] += mp(Px, phn) * f->weight[q];
        body[1] += mp(Pz, phn) * f->weight[q];
        body[2] += mp((x - x_c) * Pz - (z - z_c) * Px, phn) * f->weight[q];
    }
    for (int i = 0; i < 3; ++i)
        out[i] = rho * (body[i] - c.acc[i]);
}

/* Solve the exported system of level v at omega into v->sol (4 columns). */
static int nodal_solutions(mesh_level *v, double omega, lw_error *err)
{
    LW_TRY(lw_hydro_plan_system(v->plan, omega, v->values, v->rhs, err));
    LW_TRY(lw_splu_factor(v->num, v->values, err));
    for (int j = 0; j < 4; ++j)
        LW_TRY(lw_splu_solve(v->num, v->values, v->sol + j * v->n, v->rhs + j * v->n, err));
    return LW_OK;
}

/* measured worst values (printed at the end; README) */
static double worst_route[2], worst_target[3], worst_top[3], worst_same[3], worst_ref[3];

/* Tolerances (fractions of the scale, see the header and main).  The target of issue 13 is
 * 1e-3; the reference (the middle field on the half-size mesh) is itself within 2.6e-4 of
 * the quarter-size mesh (checked in main at the frequencies where it is least converged). */
#define TOL_ROUTE 2e-4    /* sway: middle field = far field (measured 6e-5) */
#define TOL_TARGET 1e-3   /* heave, roll: near field, default mesh = middle field, half mesh */
#define TOL_RESONANCE 1.5e-3 /* the same at the undamped C2 roll resonance (measured 1.13e-3) */
#define TOL_TOP 1.5e-3    /* the same at the top of the marina's band (measured 1.06e-3) */
#define TOL_SAME 1e-3     /* there: near = middle on the same (default) mesh (measured 2.7e-4) */
#define TOL_REFERENCE 4e-4 /* middle field: half = quarter mesh (measured 2.6e-4) */

/* The drift at f_hz on levels first..last-1: fixed (sys NULL) or moored with sys.  flags:
 * RESONANCE (motions that change with the mesh: target with TOL_RESONANCE and the same-mesh
 * check), REFERENCE (levels 1 and 2: the reference's own convergence only), TOP (the shortest
 * wave the mesh is sized for, lambda_min / 8 on the free surface: TOL_TOP). */
enum { PLAIN = 0, RESONANCE = 1, REFERENCE = 2, TOP = 4 };

static void check_frequency(section *s, const lw_motion *sys, double f_hz, const char *label,
                            int flags)
{
    lw_error err = {0};
    double omega = 2.0 * M_PI * f_hz;
    int first = flags & REFERENCE ? 1 : 0, last = flags & REFERENCE ? 3 : 2;
    double NF[LEVELS][3], MF[LEVELS][3], far[LEVELS], big[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
    for (int l = first; l < last; ++l) {
        mesh_level *v = &s->lv[l];
        lw_hydro_point hp;
        if (lw_hydro_plan_execute_field(v->plan, omega, &hp, v->field, &err) != 0 ||
            nodal_solutions(v, omega, &err) != 0) {
            printf("%s: %s\n", label, err.message);
            CHECK("solve", 0);
            return;
        }
        /* the nodal solutions are those the body field was built from */
        for (int wl = 0; wl < 2; ++wl)
            for (int j = 0; j < 3; ++j)
                CHECK_CLOSE("nodal solution = body field at the waterline",
                            cabs(v->sol[j * v->n + v->field->waterline_node[wl]] -
                                 v->field->waterline_phi[wl][j]), 0, 0,
                            1e-9 * cabs(v->field->waterline_phi[wl][j]));
        double complex xi[3] = {0, 0, 0}, vel[3];
        far[l] = lw_drift_far_field(&s->water, hp.k0, hp.reflection, hp.transmission);
        if (sys) {
            lw_motion_point mpt;
            if (lw_motion_solve(sys, &hp, &mpt, &err) != 0) {
                CHECK("motion solve", 0);
                return;
            }
            memcpy(xi, mpt.xi, sizeof xi);
            far[l] = lw_drift_far_field(&s->water, hp.k0, mpt.reflection, mpt.transmission);
        }
        for (int j = 0; j < 3; ++j)
            vel[j] = -I * omega * xi[j];
        lw_drift_terms t;
        if (lw_drift_near_field(&s->water, omega, s->x_c, s->z_c, s->B * s->T, v->field, xi, &t,
                                &err) != 0) {
            CHECK("near field", 0);
            return;
        }
        double vmf[3];
        middle_field(v, &s->water, omega, hp.k0, s->x_c, s->z_c, vel, vmf);
        for (int i = 0; i < 3; ++i) {
            NF[l][i] = t.total[i];
            MF[l][i] = t.total[i] - t.velocity[i] + vmf[i];
        }
        /* scale: rho g n (rho g n B/2 in roll), or the largest term added when larger
         * (near a motion resonance they are many times it and cancel) */
        double n = lw_drift_group_factor(hp.k0, s->h);
        scale[0] = scale[1] = s->water.density * s->water.gravity * n;
        scale[2] = scale[0] * 0.5 * s->B;
        for (int i = 0; i < 3; ++i) {
            double terms[6] = {t.waterline[i], t.velocity[i], t.motion[i], t.rotation[i],
                               t.hydrostatic[i], vmf[i]};
            big[i] = fmax(big[i], scale[i]);
            for (int k = 0; k < 6; ++k)
                big[i] = fmax(big[i], fabs(terms[k]));
        }
    }
    char name[200];
    if (flags & REFERENCE) {
        for (int i = 1; i < 3; ++i) {
            snprintf(name, sizeof name, "%s %.3f Hz %s: middle field, half = quarter mesh",
                     label, f_hz, i == 1 ? "heave" : "roll");
            CHECK_CLOSE(name, MF[1][i], MF[2][i], 0, TOL_REFERENCE * big[i]);
            worst_ref[i] = fmax(worst_ref[i], fabs(MF[1][i] - MF[2][i]) / big[i]);
        }
        printf("  %s %.3f Hz: middle field half - quarter: heave %.2e roll %.2e of the scale\n",
               label, f_hz, (MF[1][1] - MF[2][1]) / big[1], (MF[1][2] - MF[2][2]) / big[2]);
        return;
    }
    for (int l = 0; l < 2; ++l) {
        snprintf(name, sizeof name, "%s %.3f Hz level %d: sway middle field = far field", label,
                 f_hz, l);
        CHECK_CLOSE(name, MF[l][0], far[l], 0, TOL_ROUTE * big[0]);
        worst_route[l] = fmax(worst_route[l], fabs(MF[l][0] - far[l]) / big[0]);
    }
    for (int i = 1; i < 3; ++i) {
        const char *what = i == 1 ? "heave" : "roll";
        double tol = flags & RESONANCE ? TOL_RESONANCE : flags & TOP ? TOL_TOP : TOL_TARGET;
        snprintf(name, sizeof name, "%s %.3f Hz %s: near field (default mesh) = middle field "
                 "(half mesh)", label, f_hz, what);
        CHECK_CLOSE(name, NF[0][i], MF[1][i], 0, tol * big[i]);
        if (flags & RESONANCE) {
            snprintf(name, sizeof name, "%s %.3f Hz %s: near = middle field on the default mesh",
                     label, f_hz, what);
            CHECK_CLOSE(name, NF[0][i], MF[0][i], 0, TOL_SAME * big[i]);
            worst_same[i] = fmax(worst_same[i], fabs(NF[0][i] - MF[0][i]) / big[i]);
        } else if (flags & TOP) {
            worst_top[i] = fmax(worst_top[i], fabs(NF[0][i] - MF[1][i]) / big[i]);
        } else {
            worst_target[i] = fmax(worst_target[i], fabs(NF[0][i] - MF[1][i]) / big[i]);
        }
    }
    printf("  %s %.3f Hz: heave near %.6g middle %.6g (half mesh %.6g), roll near %.6g middle "
           "%.6g (%.6g); sway middle - far %.2e; near - middle(half) / scale: heave %+.2e roll "
           "%+.2e\n", label, f_hz, NF[0][1], MF[0][1], MF[1][1], NF[0][2], MF[0][2], MF[1][2],
           (MF[0][0] - far[0]) / big[0], (NF[0][1] - MF[1][1]) / big[1],
           (NF[0][2] - MF[1][2]) / big[2]);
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

int main(int argc, char **argv)
{
    lw_gauss_legendre(GAUSS, gx, gw);
    /* "quick": default and half mesh only (no check of the reference's own convergence) */
    int levels = argc > 1 && !strcmp(argv[1], "quick") ? 2 : 3;
    lw_error err = {0};
    section fl = {.name = "flume", .B = 0.4, .T = 0.1, .h = 2.35, .z_c = 0.026, .f_max = 2.0};
    if (build(&fl, levels, &err) != 0) {
        printf("flume: %s\n", err.message);
        CHECK("flume plans", 0);
        release(&fl);
        return lw_test_finish("test_drift_middle_field");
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
        check_frequency(&fl, NULL, f, "flume fixed", PLAIN);
    printf("flume pontoon, C2 mooring:\n");
    for (double f = 0.2; f <= 2.0001; f += 0.1)
        check_frequency(&fl, sys, f, "C2", PLAIN);
    /* through the undamped roll resonance (0.62-0.63 Hz: roll 50 rad/m and more) the motions
     * themselves change with the mesh, both routes with them */
    for (double f = 0.60; f <= 0.66; f += 0.01)
        check_frequency(&fl, sys, f, "C2 roll", fabs(f - 0.625) < 0.01 ? RESONANCE : PLAIN);
    printf("flume pontoon, C2 with 5 %% roll damping:\n");
    for (double f = 0.3; f <= 1.5001; f += 0.3)
        check_frequency(&fl, damped, f, "C2 damped", PLAIN);
    if (levels > 2) {
        printf("the reference's own convergence (middle field, half vs quarter mesh):\n");
        check_frequency(&fl, NULL, 1.0, "flume fixed", REFERENCE);
        check_frequency(&fl, NULL, 2.0, "flume fixed", REFERENCE);
        check_frequency(&fl, sys, 0.63, "C2 roll", REFERENCE);
    }
    lw_motion_free(&damped);
    lw_motion_free(&sys);
    release(&fl);

    section ma = {.name = "marina", .B = 12.0, .T = 2.5, .h = 10.0, .f_max = 0.5};
    if (build(&ma, levels, &err) != 0) {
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
            int top = f > 0.4999 ? TOP : PLAIN;
            check_frequency(&ma, NULL, f, "marina fixed", top);
            check_frequency(&ma, msys, f, "marina", top);
        }
        if (levels > 2) {
            printf("the reference's own convergence (middle field, half vs quarter mesh):\n");
            check_frequency(&ma, NULL, 0.5, "marina fixed", REFERENCE);
            check_frequency(&ma, msys, 0.5, "marina", REFERENCE);
        }
        lw_motion_free(&msys);
    }
    release(&ma);
    printf("worst, of the scale: sway middle - far field %.2e (default mesh), %.2e (half); "
           "near field (default mesh) - middle field (half): heave %.2e, roll %.2e (at the top of "
           "the marina's band %.2e, %.2e); at the roll "
           "resonance near - middle on the default mesh: heave %.2e, roll %.2e; middle field "
           "half - quarter: heave %.2e, roll %.2e\n", worst_route[0], worst_route[1],
           worst_target[1], worst_target[2], worst_top[1], worst_top[2], worst_same[1], worst_same[2], worst_ref[1],
           worst_ref[2]);
    return lw_test_finish("test_drift_middle_field");
}
