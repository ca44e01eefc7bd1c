/* hydro_fem.c: the FEM plan, its per-frequency execution and the threaded sweep (see
 * hydro_fem.h).  Per frequency (e^{-i omega t}, seed eqs. 24-28):
 *   A = K1 - (omega^2/g) M_fs + R(omega),
 *   R = -ik M_rad (plane damper, eqs. 8/15/27), or the DtN map
 *   R_rs = -sum_n kappa_n b_n[r] b_n[s] / ||Z_n||^2,  b_n[r] = \int N_r Z_n dz,
 *   kappa_0 = ik (Z_0 = cosh k(z+h)/cosh kh), kappa_n = -k_n (Z_n = cos k_n(z+h)),
 * from -\oint N d phi/d nu with d phi/d nu = sum_n kappa_n Z_n (\int phi Z_n)/||Z_n||^2.
 * Radiation loads P_j = -\int N n_j (body normal n), diffraction: the scattered potential
 * with d phi_S/d nu = d phi_I/dn on the body, phi_I = -(i g/omega) Z_0 e^{ikx}.
 * Post-processing: mu_kj + (i/omega) lambda_kj = -rho \int phi_j n_k = rho P_k . phi_j;
 * F_j = -i omega rho \int (phi_I + phi_S) n_j; far-field amplitude of a potential at x_r:
 * A = (b_0 . phi) e^{-ik x_r}/||Z_0||^2 on the right boundary, e^{+ik x_r} on the left;
 * R = (i omega/g) A_S^-, T = 1 + (i omega/g) A_S^+. */
#include "hydro_fem.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "assemble.h"
#include "condense.h"
#include "dense.h"
#include "dispersion.h"
#include "lw_alloc.h"
#include "splu.h"
#include "quadrature.h"

#define MAX_EVANESCENT 200
#define AUTO_DTN_DECAY 6.9 /* e^{-2 k_N d} = e^{-2 * 6.9} ~ 1e-6 */

struct lw_hydro_ws {
    const lw_hydro_plan *plan; /* the plan it was created for */
    double complex *values; /* nnz */
    lw_splu_numeric *lu;
    double complex *rhs;    /* n */
    double complex *sol;    /* 4 n: sway, heave, roll, scattered */
    double *kn;             /* N evanescent wavenumbers */
    double *coef;           /* N + 1 */
    double *zval;           /* N + 1 modal values at one point */
    double *bt[2];          /* per side: n_r x (N + 1), b_n[r] at bt[r (N + 1) + n] */
    /* condensed solver: dense kept system, its copy (residual), pivots, loads, solutions */
    double complex *da, *da_copy, *dwork, *dload, *dsol, *dbody;
    int *ipiv;
    int lwork;
    /* condensed DtN system A = A_r + i U diag(d) U^T: A_r (factorised in place) and its copy,
     * the propagating-mode columns U (n_kept x 2, one per side) and d, the Woodbury
     * workspace, the refinement's residual and correction */
    double *ra, *ra_copy, *rwork, *ulow, *lowwork;
    double dlow[2];
    int rlwork;
    /* split (real parts, then imaginary parts) loads, solutions, residual and correction
     * (n_kept x 8), body loads and body values (n_body x 8) */
    double *gs, *xs, *rs, *cs, *fbs, *vs, *vs0;
    int static_loads; /* gs, fbs, vs0 hold the radiation loads' columns */
    double *dtn_scaled, *dtn_block; /* c_m b_m[r] (N + 1 x n_r) and one side's R (n_r x n_r) */
    long n_fallback; /* frequencies solved with zsytrf after the real path's residual check */
    double t_system, t_factor, t_solve, t_post;
    long count;
};
typedef struct lw_hydro_ws fem_workspace;

struct lw_hydro_plan {
    const lw_mesh *mesh;
    lw_water water;
    double x_c, z_c;
    lw_fem_options opt;
    int n_modes; /* evanescent modes N (DtN) */
    lw_fem_system *sys;
    lw_splu_symbolic *symbolic; /* sparse solver */
    lw_condensed *cond;         /* condensed solver */
    int n_body_nodes;
    int *body_nodes;
    double t_setup;
};

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Z_0 = cosh k(z+h)/cosh kh and Z_0' written without overflow for large kh. */
static inline void mode0(double k, double z, double h, double *Z, double *dZ)
{
    double e = exp(k * z), a = exp(-2.0 * k * (z + h)), c = 1.0 / (1.0 + exp(-2.0 * k * h));
    *Z = e * (1.0 + a) * c;
    if (dZ)
        *dZ = k * e * (1.0 - a) * c;
}

/* ||Z_0||^2 = \int_{-h}^0 Z_0^2 dz = h/(2 cosh^2 kh) + tanh(kh)/(2k). */
static double mode0_norm2(double k, double h)
{
    double e = exp(-2.0 * k * h);
    return 2.0 * h * e / ((1.0 + e) * (1.0 + e)) + tanh(k * h) / (2.0 * k);
}

static void workspace_release(fem_workspace *w)
{
    lw_free(w->values);
    lw_splu_numeric_free(&w->lu);
    lw_free(w->rhs);
    lw_free(w->sol);
    lw_free(w->kn);
    lw_free(w->coef);
    lw_free(w->zval);
    lw_free(w->bt[0]);
    lw_free(w->bt[1]);
    lw_free(w->da);
    lw_free(w->da_copy);
    lw_free(w->dwork);
    lw_free(w->dload);
    lw_free(w->dsol);
    lw_free(w->dbody);
    lw_free(w->ipiv);
    lw_free(w->ra);
    lw_free(w->ra_copy);
    lw_free(w->rwork);
    lw_free(w->ulow);
    lw_free(w->lowwork);
    lw_free(w->dtn_scaled);
    lw_free(w->dtn_block);
    lw_free(w->gs);
    lw_free(w->xs);
    lw_free(w->rs);
    lw_free(w->cs);
    lw_free(w->fbs);
    lw_free(w->vs);
    lw_free(w->vs0);
    memset(w, 0, sizeof *w);
}

void lw_hydro_ws_free(lw_hydro_ws **ws)
{
    if (!ws || !*ws)
        return;
    workspace_release(*ws);
    lw_free(*ws);
    *ws = NULL;
}

void lw_hydro_plan_free(lw_hydro_plan **plan)
{
    if (!plan || !*plan)
        return;
    lw_hydro_plan *p = *plan;
    lw_splu_symbolic_free(&p->symbolic);
    lw_condensed_free(&p->cond);
    lw_fem_system_free(&p->sys);
    lw_free(p->body_nodes);
    lw_free(p);
    *plan = NULL;
}

/* solver == 0: only the DtN and modal scratch (kn, coef, zval, bt) of the export functions */
static int workspace_init(const lw_hydro_plan *p, fem_workspace *w, int solver, lw_error *err)
{
    w->plan = p;
    long n = p->sys->pattern->n, nnz = p->sys->pattern->nnz;
    int N = p->n_modes;
    w->values = lw_malloc((size_t)nnz * sizeof *w->values);
    w->rhs = lw_malloc((size_t)n * sizeof *w->rhs);
    w->sol = lw_malloc(4 * (size_t)n * sizeof *w->sol);
    w->kn = lw_malloc((size_t)(N + 1) * sizeof *w->kn);
    w->coef = lw_malloc((size_t)(N + 1) * sizeof *w->coef);
    w->zval = lw_malloc((size_t)(N + 1) * sizeof *w->zval);
    for (int s = 0; s < 2; ++s)
        w->bt[s] = lw_malloc((size_t)p->sys->side[s].n_nodes * (N + 1) * sizeof *w->bt[s]);
    if (!w->values || !w->rhs || !w->sol || !w->kn || !w->coef || !w->zval || !w->bt[0] || !w->bt[1])
        return lw_fail(err, LW_ENOMEM, "FEM plan workspace (n = %ld, nnz = %ld): out of memory", n, nnz);
    if (!solver)
        return LW_OK;
    if (!p->cond)
        return lw_splu_numeric_create(&w->lu, p->symbolic, err);
    size_t nk = (size_t)p->cond->n_kept;
    w->lwork = lw_dense_sym_lwork((int)nk);
    w->da = lw_malloc(nk * nk * sizeof *w->da);
    w->da_copy = lw_malloc(nk * nk * sizeof *w->da_copy);
    w->dwork = lw_malloc((size_t)w->lwork * sizeof *w->dwork);
    w->dload = lw_malloc(4 * nk * sizeof *w->dload);
    w->dsol = lw_malloc(4 * nk * sizeof *w->dsol);
    w->ipiv = lw_malloc(nk * sizeof *w->ipiv);
    w->dbody = lw_malloc(4 * (size_t)(p->cond->n_body ? p->cond->n_body : 1) * sizeof *w->dbody);
    if (!w->da || !w->da_copy || !w->dwork || !w->dload || !w->dsol || !w->ipiv || !w->dbody)
        return lw_fail(err, LW_ENOMEM, "FEM plan workspace (kept system %zu): out of memory", nk);
    if (p->opt.radiation != LW_RADIATION_DTN || p->opt.complex_factor)
        return LW_OK;
    w->rlwork = lw_dense_real_sym_lwork((int)nk);
    w->ra = lw_malloc(nk * nk * sizeof *w->ra);
    w->ra_copy = lw_malloc(nk * nk * sizeof *w->ra_copy);
    w->rwork = lw_malloc((size_t)w->rlwork * sizeof *w->rwork);
    w->ulow = lw_calloc(2 * nk, sizeof *w->ulow); /* the side nodes' entries set per frequency */
    w->lowwork = lw_malloc((size_t)lw_dense_lowrank_work_size((int)nk, 4, 2) * sizeof *w->lowwork);
    size_t nb = (size_t)(p->cond->n_body ? p->cond->n_body : 1);
    w->gs = lw_malloc(8 * nk * sizeof *w->gs);
    w->xs = lw_malloc(8 * nk * sizeof *w->xs);
    w->rs = lw_malloc(8 * nk * sizeof *w->rs);
    w->cs = lw_malloc(8 * nk * sizeof *w->cs);
    w->fbs = lw_malloc(8 * nb * sizeof *w->fbs);
    w->vs = lw_malloc(8 * nb * sizeof *w->vs);
    w->vs0 = lw_malloc(3 * nb * sizeof *w->vs0);
    size_t nr = (size_t)(p->sys->side[0].n_nodes > p->sys->side[1].n_nodes
                             ? p->sys->side[0].n_nodes : p->sys->side[1].n_nodes);
    w->dtn_scaled = lw_malloc((nr ? nr : 1) * (size_t)(N + 1) * sizeof *w->dtn_scaled);
    w->dtn_block = lw_malloc((nr ? nr * nr : 1) * sizeof *w->dtn_block);
    if (!w->ra || !w->ra_copy || !w->rwork || !w->ulow || !w->lowwork || !w->gs || !w->xs ||
        !w->rs || !w->cs || !w->fbs || !w->vs || !w->vs0 || !w->dtn_scaled || !w->dtn_block)
        return lw_fail(err, LW_ENOMEM, "FEM plan workspace (kept system %zu): out of memory", nk);
    return LW_OK;
}

int lw_hydro_ws_create(const lw_hydro_plan *plan, lw_hydro_ws **ws, lw_error *err)
{
    if (!plan || !ws)
        return lw_fail(err, LW_EINVAL, "lw_hydro_ws_create: NULL argument");
    *ws = NULL;
    fem_workspace *w = lw_calloc(1, sizeof *w);
    if (!w)
        return lw_fail(err, LW_ENOMEM, "FEM plan workspace: out of memory");
    int st = workspace_init(plan, w, 1, err);
    if (st < 0) {
        lw_hydro_ws_free(&w);
        return st;
    }
    *ws = w;
    return LW_OK;
}

void lw_hydro_ws_timing(const lw_hydro_ws *w, lw_fem_timing *t)
{
    memset(t, 0, sizeof *t);
    if (!w)
        return;
    t->system = w->t_system;
    t->factor = w->t_factor;
    t->solve = w->t_solve;
    t->post = w->t_post;
    t->frequencies = w->count;
    t->complex_fallbacks = w->n_fallback;
}

void lw_hydro_ws_reset_timing(lw_hydro_ws *w)
{
    if (!w)
        return;
    w->t_system = w->t_factor = w->t_solve = w->t_post = 0;
    w->count = 0;
    w->n_fallback = 0;
}

int lw_hydro_plan_create(lw_hydro_plan **plan, const lw_mesh *mesh, const lw_water *water,
                         double x_c, double z_c, const lw_fem_options *opt, lw_error *err)
{
    double t0 = now_s();
    if (!plan || !mesh || !water)
        return lw_fail(err, LW_EINVAL, "lw_hydro_plan_create: NULL argument");
    *plan = NULL;
    lw_fem_options o = {.radiation = LW_RADIATION_DTN, .solver = LW_FEM_SOLVER_CONDENSED};
    if (opt)
        o = *opt;
    if (o.radiation != LW_RADIATION_DTN && o.radiation != LW_RADIATION_DAMPER)
        return lw_fail(err, LW_EINVAL, "FEM radiation condition %d (must be %d DtN or %d plane damper)",
                       o.radiation, LW_RADIATION_DTN, LW_RADIATION_DAMPER);
    if (o.solver != LW_FEM_SOLVER_CONDENSED && o.solver != LW_FEM_SOLVER_SPARSE)
        return lw_fail(err, LW_EINVAL, "FEM solver %d (must be %d condensed or %d sparse)", o.solver,
                       LW_FEM_SOLVER_CONDENSED, LW_FEM_SOLVER_SPARSE);
    if (o.n_evanescent < 0 || o.n_evanescent > MAX_EVANESCENT)
        return lw_fail(err, LW_EINVAL, "FEM evanescent modes %d (must be 0 = auto .. %d)",
                       o.n_evanescent, MAX_EVANESCENT);
    if (o.threads < 0 || o.threads > LW_RUNNER_MAX_THREADS)
        return lw_fail(err, LW_EINVAL, "FEM threads %d (must be 0 .. %d)", o.threads,
                       LW_RUNNER_MAX_THREADS);
    if (!(water->depth > 0) || !(water->density > 0) || !(water->gravity > 0))
        return lw_fail_key(err, LW_EINVAL, "water",
                           "water: depth %g m, density %g kg/m^3, gravity %g m/s^2 "
                           "(all must be > 0)", water->depth, water->density, water->gravity);
    if (fabs(water->depth - mesh->depth) > 1e-9 * water->depth)
        return lw_fail(err, LW_EINVAL, "water depth %.12g m differs from the mesh depth %.12g m",
                       water->depth, mesh->depth);
    if (!isfinite(x_c) || !isfinite(z_c))
        return lw_fail(err, LW_EINVAL, "rotation centre (%g, %g) is not finite", x_c, z_c);
    LW_TRY(lw_mesh_validate(mesh, err));

    lw_hydro_plan *p = lw_calloc(1, sizeof *p);
    if (!p)
        return lw_fail(err, LW_ENOMEM, "FEM plan: out of memory");
    p->mesh = mesh;
    p->water = *water;
    p->x_c = x_c;
    p->z_c = z_c;
    int status = LW_OK;
    double h = water->depth;
    /* gap d between the body and the nearer radiation boundary: the slowest evanescent
     * mode decays by e^{-k_1 d} across it, so N modes leave e^{-2 k_N d} */
    double body_min = INFINITY, body_max = -INFINITY;
    for (int k = 0; k < mesh->n_edges; ++k)
        if (mesh->edge_tag[k] == LW_BND_BODY)
            for (int a = 0; a < 3; ++a) {
                double x = mesh->x[mesh->edge_nodes[3 * k + a]];
                body_min = fmin(body_min, x);
                body_max = fmax(body_max, x);
            }
    double gap = fmin(body_min - mesh->x_left, mesh->x_right - body_max);
    if (!(gap > 0)) {
        status = lw_fail(err, LW_EINVAL, "the body (x = %g .. %g) touches a radiation boundary "
                         "(x = %g, %g)", body_min, body_max, mesh->x_left, mesh->x_right);
        goto fail;
    }
    if (o.radiation == LW_RADIATION_DTN) {
        if (!o.n_evanescent) {
            double nd = AUTO_DTN_DECAY * h / (M_PI * gap) + 1.5;
            o.n_evanescent = nd > MAX_EVANESCENT ? MAX_EVANESCENT : (nd < 4 ? 4 : (int)nd);
        }
        p->n_modes = o.n_evanescent;
    } else {
        p->n_modes = 0;
        o.n_evanescent = 0;
    }
    if (!o.threads)
        o.threads = 1; /* the library's default; the CLI passes its choice */
    p->opt = o;
    /* radiation-boundary quadrature: the fastest mode cos k_N (z+h), k_N < N pi/h, and Z_0 */
    double kappa = fmax((p->n_modes + 1) * M_PI / h, 8.0 * M_PI / h);
    int sparse = o.solver == LW_FEM_SOLVER_SPARSE;
    if ((status = lw_fem_system_create_progress(
             &p->sys, mesh, x_c, z_c, sparse && o.radiation == LW_RADIATION_DTN, kappa,
             o.assembly_progress_user ? o.setup_progress : NULL, o.assembly_progress_user, err)) < 0)
        goto fail;
    /* body nodes, for the dot products of the post-processing */
    {
        unsigned char *mark = lw_calloc((size_t)mesh->n_nodes, 1);
        p->body_nodes = lw_malloc((size_t)mesh->n_nodes * sizeof *p->body_nodes);
        if (!mark || !p->body_nodes) {
            lw_free(mark);
            status = lw_fail(err, LW_ENOMEM, "FEM plan: out of memory");
            goto fail;
        }
        for (int k = 0; k < mesh->n_edges; ++k)
            if (mesh->edge_tag[k] == LW_BND_BODY)
                for (int a = 0; a < 3; ++a)
                    mark[mesh->edge_nodes[3 * k + a]] = 1;
        for (int i = 0; i < mesh->n_nodes; ++i)
            if (mark[i])
                p->body_nodes[p->n_body_nodes++] = i;
        lw_free(mark);
    }
    if (sparse)
        status = lw_splu_analyze(&p->symbolic, p->sys->pattern->n, p->sys->pattern->col_ptr,
                                 p->sys->pattern->row_idx, err);
    else
        status = lw_condensed_create_threads(&p->cond, p->sys, o.threads, o.setup_progress,
                                             o.setup_progress_user, err);
    if (status < 0)
        goto fail;
    p->t_setup = now_s() - t0;
    *plan = p;
    return LW_OK;
fail:
    lw_hydro_plan_free(&p);
    return status;
}

/* b_n[r] for one side into w->bt[s] (modes 0..n_modes). */
static void modal_projections(const lw_rad_side *side, int n_modes, double k, const double *kn,
                              double h, double *bt, double *zval)
{
    int M = n_modes + 1;
    memset(bt, 0, (size_t)side->n_nodes * M * sizeof *bt);
    for (int q = 0; q < side->n_points; ++q) {
        double z = side->z[q], zh = z + h;
        mode0(k, z, h, &zval[0], NULL);
        for (int n = 1; n < M; ++n)
            zval[n] = cos(kn[n - 1] * zh);
        for (int a = 0; a < 3; ++a) {
            double nw = side->shape[3 * q + a] * side->weight[q];
            double *row = bt + (size_t)side->local[3 * q + a] * M;
            for (int n = 0; n < M; ++n)
                row[n] += nw * zval[n];
        }
    }
}

/* Step 1 of a frequency: the matrix values into A (the dense kept system when cd is the
 * plan's condensation, else the sparse CSC values; A == NULL: no matrix), the DtN
 * coefficients and modal projections (w->kn, w->coef, w->bt), the diffraction load
 * rhs4[n] and the incident-wave force integrals incident[3].  With A_real (condensed DtN
 * plans; A is then unused) the kept system goes in as its real part A_r into A_real and
 * the propagating mode's imaginary rank-2 term as w->ulow, w->dlow: A = A_r + i U d U^T. */
static void frequency_terms(const lw_hydro_plan *p, fem_workspace *w, const lw_condensed *cd,
                            double omega, double complex *A, double *A_real,
                            double complex *rhs4, double complex incident[3])
{
    const lw_fem_system *sys = p->sys;
    const lw_pattern *pat = sys->pattern;
    const long n = pat->n, nnz = pat->nnz;
    const double g = p->water.gravity, h = p->water.depth;
    const double k = lw_wavenumber(omega, h, g), nu = omega * omega / g;
    const int M = p->n_modes + 1;
    const double norm0 = mode0_norm2(k, h);

    /* 1. matrix values: frequency-independent arrays combined (eqs. 24-27), into the
     * sparse values (CSC positions) or the dense kept system (column-major positions) */
    const int dtn = p->opt.radiation == LW_RADIATION_DTN;
    if (A_real) {
        const long nk2 = (long)cd->n_kept * cd->n_kept;
        memcpy(A_real, cd->schur, (size_t)nk2 * sizeof *A_real);
        for (long q = 0; q < cd->n_fs; ++q)
            A_real[cd->fs_pos[q]] -= nu * cd->fs_val[q];
    } else if (!A) {
        /* post-processing only (lw_hydro_plan_postprocess): no matrix wanted */
    } else if (cd) {
        const long nk2 = (long)cd->n_kept * cd->n_kept;
        for (long q = 0; q < nk2; ++q)
            A[q] = cd->schur[q];
        for (long q = 0; q < cd->n_fs; ++q)
            A[cd->fs_pos[q]] -= nu * cd->fs_val[q];
        if (!dtn)
            for (long q = 0; q < cd->n_rad; ++q)
                A[cd->rad_pos[q]] -= I * k * cd->rad_val[q];
    } else if (!dtn) {
        for (long q = 0; q < nnz; ++q)
            A[q] = CMPLX(sys->stiffness[q] - nu * sys->fs_mass[q], -k * sys->rad_mass[q]);
    } else {
        for (long q = 0; q < nnz; ++q)
            A[q] = sys->stiffness[q] - nu * sys->fs_mass[q];
    }
    if (dtn) {
        lw_evanescent_wavenumbers(omega, h, g, p->n_modes, w->kn);
        w->coef[0] = -k / norm0; /* the imaginary part -i k/||Z_0||^2 */
        for (int m = 1; m < M; ++m) {
            double km = w->kn[m - 1];
            w->coef[m] = km / (0.5 * h + sin(2.0 * km * h) / (4.0 * km));
        }
    }
    for (int s = 0; s < 2; ++s) {
        const lw_rad_side *side = &sys->side[s];
        modal_projections(side, dtn ? M - 1 : 0, k, w->kn, h, w->bt[s], w->zval);
        if (!dtn || (!A && !A_real))
            continue;
        /* R_rs = sum_n coef_n b_n[r] b_n[s]: symmetric, rank N + 1 */
        int nr = side->n_nodes;
        const long *pos = cd ? cd->side_pos[s] : side->block_map;
        const double *bt = w->bt[s], *c = w->coef;
        if (A_real) {
            /* real part: the evanescent modes, R = B^T diag(c) B over m >= 1 with bt the
             * column-major (N + 1) x n_r matrix B (one dgemm); imaginary part: c_0 b_0 b_0^T,
             * column s of U */
            const long nk = cd->n_kept;
            w->dlow[s] = c[0];
            for (int r = 0; r < nr; ++r) {
                const double *br = bt + (size_t)r * M;
                double *sr = w->dtn_scaled + (size_t)r * M;
                w->ulow[(size_t)nk * s + pos[(size_t)r * nr + r] % nk] = br[0];
                for (int m = 1; m < M; ++m)
                    sr[m] = c[m] * br[m];
            }
            if (M > 1 && nr > 0)
                lw_dense_real_gemm(1, nr, nr, M - 1, 1.0, bt + 1, M, w->dtn_scaled + 1, M, 0.0,
                                   w->dtn_block, nr);
            for (int q = 0; q < nr; ++q)
                for (int r = q; r < nr; ++r) { /* the lower triangle, both places */
                    double re = M > 1 ? w->dtn_block[r + (size_t)nr * q] : 0.0;
                    A_real[pos[(size_t)r * nr + q]] += re;
                    if (q != r)
                        A_real[pos[(size_t)q * nr + r]] += re;
                }
            continue;
        }
        for (int r = 0; r < nr; ++r) {
            const double *br = bt + (size_t)r * M;
            for (int q = r; q < nr; ++q) {
                const double *bq = bt + (size_t)q * M;
                double re = 0;
                for (int m = 1; m < M; ++m)
                    re += c[m] * br[m] * bq[m];
                double complex v = CMPLX(re, c[0] * br[0] * bq[0]);
                A[pos[(size_t)r * nr + q]] += v;
                if (q != r)
                    A[pos[(size_t)q * nr + r]] += v;
            }
        }
    }
    /* diffraction load P_4 = \int N d phi_I/dn and the incident-wave force integrals */
    memset(rhs4, 0, (size_t)n * sizeof *rhs4);
    incident[0] = incident[1] = incident[2] = 0;
    const lw_body_points *bp = &sys->body;
    const double complex amp = -I * g / omega; /* phi_I = amp Z_0 e^{ikx} for a = 1 m */
    for (int q = 0; q < bp->n_points; ++q) {
        double Z, dZ;
        mode0(k, bp->z[q], h, &Z, &dZ);
        double complex e = amp * cexp(I * k * bp->x[q]);
        double complex phi = e * Z, dphi_dn = e * (I * k * Z * bp->nx[q] + dZ * bp->nz[q]);
        double wq = bp->weight[q];
        double nj[3] = {bp->nx[q], bp->nz[q],
                        (bp->x[q] - p->x_c) * bp->nz[q] - (bp->z[q] - p->z_c) * bp->nx[q]};
        for (int j = 0; j < 3; ++j)
            incident[j] += wq * phi * nj[j];
        for (int a = 0; a < 3; ++a)
            rhs4[bp->node[3 * q + a]] += wq * bp->shape[3 * q + a] * dphi_dn;
    }
}

/* Step 4: every output of *out but solver_residual and flops from the four solutions
 * sol[4 n] (sway, heave, roll, scattered); w->bt and incident from frequency_terms. */
static void post_process(const lw_hydro_plan *p, const fem_workspace *w, double omega,
                         const double complex *sol, const double complex incident[3],
                         lw_hydro_point *out)
{
    const lw_fem_system *sys = p->sys;
    const long n = sys->pattern->n;
    const double g = p->water.gravity, h = p->water.depth, rho = p->water.density;
    const double k = lw_wavenumber(omega, h, g);
    const int M = p->n_modes + 1;
    const double norm0 = mode0_norm2(k, h);
    memset(out, 0, sizeof *out);
    out->omega = omega;
    out->f_hz = omega / (2.0 * M_PI);
    out->k0 = k;
    const double complex *phi_s = sol + 3 * n;
    for (int kk = 0; kk < 3; ++kk) {
        const double *Pk = sys->body_load + (size_t)kk * n;
        for (int j = 0; j < 3; ++j) {
            const double complex *phi = sol + (size_t)j * n;
            double complex dot = 0;
            for (int b = 0; b < p->n_body_nodes; ++b) {
                int r = p->body_nodes[b];
                dot += Pk[r] * phi[r];
            }
            out->added_mass[kk][j] = rho * creal(dot);
            out->radiation_damping[kk][j] = omega * rho * cimag(dot);
        }
        double complex dot_s = 0; /* \int phi_S n_k = -P_k . phi_S */
        for (int b = 0; b < p->n_body_nodes; ++b) {
            int r = p->body_nodes[b];
            dot_s -= Pk[r] * phi_s[r];
        }
        out->exciting_force[kk] = -I * omega * rho * (incident[kk] + dot_s);
    }
    /* far field: propagating-mode projection at each radiation boundary */
    double complex amp_side[2][4];
    for (int s = 0; s < 2; ++s) {
        const lw_rad_side *side = &sys->side[s];
        int stride = p->opt.radiation == LW_RADIATION_DTN ? M : 1;
        double complex phase = cexp((s == 0 ? I : -I) * k * side->x_r) / norm0;
        for (int j = 0; j < 4; ++j) {
            const double complex *phi = sol + (size_t)j * n;
            double complex c0 = 0;
            for (int r = 0; r < side->n_nodes; ++r)
                c0 += w->bt[s][(size_t)r * stride] * phi[side->nodes[r]];
            amp_side[s][j] = c0 * phase;
        }
    }
    for (int j = 0; j < 3; ++j) {
        out->radiation_amp_minus[j] = amp_side[0][j];
        out->radiation_amp_plus[j] = amp_side[1][j];
    }
    out->reflection = I * (omega / g) * amp_side[0][3];
    out->transmission = 1.0 + I * (omega / g) * amp_side[1][3];
    double R2 = creal(out->reflection) * creal(out->reflection) +
                cimag(out->reflection) * cimag(out->reflection);
    double T2 = creal(out->transmission) * creal(out->transmission) +
                cimag(out->transmission) * cimag(out->transmission);
    out->energy_residual = R2 + T2 - 1.0;
}

/* The residual check of the real factorisation with the Woodbury update (relative
 * residual ||A x - b|| / ||b||, the largest of the four condensed solves).  zsytrf leaves
 * 2.5e-13 .. 5e-12 on the meshes of the tests and the default run.  Above
 * LOWRANK_REFINE_ABOVE one step of iterative refinement; the solution is accepted at or
 * below LOWRANK_RESIDUAL_TOL (a residual r means x solves A x = b - r exactly: the error is
 * at most cond(A) times it, as for any solve that leaves that residual; the FEM health
 * check warns at 1e-8).  A_r (the kept system without the propagating mode's radiation)
 * can be near-singular at the frequencies of its own closed-basin modes, where A is not:
 * there the residual is large and the frequency is solved again with zsytrf
 * (w->n_fallback, lw_fem_timing.complex_fallbacks). */
#define LOWRANK_REFINE_ABOVE 1e-11
#define LOWRANK_RESIDUAL_TOL 1e-10

/* Step 3 of a condensed DtN frequency: the four loads w->gs solved into w->xs (split) with
 * the real factorisation of A_r (w->ra, copy in w->ra_copy) and the Woodbury update, one
 * step of iterative refinement when the residual is above the bound.  1 when accepted
 * (*residual set), 0 when the caller must solve with the complex factorisation. */
static int lowrank_solve(fem_workspace *w, int nk, double *residual, double *t_factored)
{
    const size_t nk2 = (size_t)nk * nk;
    memcpy(w->ra_copy, w->ra, nk2 * sizeof *w->ra);
    int factored = lw_dense_real_sym_factor(nk, w->ra, w->ipiv, w->rwork, w->rlwork, NULL) == 0;
    *t_factored = now_s();
    if (!factored ||
        lw_dense_lowrank_solve(nk, w->ra, w->ipiv, 2, w->ulow, w->dlow, 4, w->gs, w->xs,
                               w->lowwork, NULL) < 0)
        return 0;
    double res = lw_dense_lowrank_residual(nk, w->ra_copy, 2, w->ulow, w->dlow, 4, w->xs, w->gs,
                                           w->rs, w->lowwork);
    if (!(res <= LOWRANK_REFINE_ABOVE)) {
        if (lw_dense_lowrank_solve(nk, w->ra, w->ipiv, 2, w->ulow, w->dlow, 4, w->rs, w->cs,
                                   w->lowwork, NULL) < 0)
            return 0;
        for (size_t q = 0; q < 8 * (size_t)nk; ++q)
            w->xs[q] += w->cs[q];
        res = lw_dense_lowrank_residual(nk, w->ra_copy, 2, w->ulow, w->dlow, 4, w->xs, w->gs,
                                        NULL, w->lowwork);
    }
    *residual = res;
    return res <= LOWRANK_RESIDUAL_TOL;
}

static int execute_ws(const lw_hydro_plan *p, fem_workspace *w, double omega, lw_hydro_point *out,
                      lw_error *err)
{
    if (!(omega > 0) || !isfinite(omega))
        return lw_fail(err, LW_EINVAL, "frequency omega = %g rad/s (must be > 0)", omega);
    double t0 = now_s();
    const lw_fem_system *sys = p->sys;
    const long n = sys->pattern->n;
    const lw_condensed *cd = p->cond;
    double complex *A = cd ? w->da : w->values;
    double complex *rhs4 = w->rhs;
    double complex incident[3];
    /* condensed DtN: the real part and the rank-2 propagating-mode term (lowrank_solve) */
    const int low_rank = cd && p->opt.radiation == LW_RADIATION_DTN && !p->opt.complex_factor;
    frequency_terms(p, w, cd, omega, A, low_rank ? w->ra : NULL, rhs4, incident);
    double t1 = now_s();
    double t2, t3, residual = 0;
    int status;
    if (cd) {
        const int nk = cd->n_kept;
        const size_t nk2 = (size_t)nk * nk;
        const int nb = cd->n_body;
        int solved = 0;
        if (low_rank) {
            /* 2. the four loads, condensed (G = F_B - H F_b), split into real and imaginary
             * columns (the radiation loads are real) */
            double *G = w->gs, *Fb = w->fbs;
            /* the radiation loads' columns (0-2 real, 4-6 zero) do not depend on the
             * frequency: made at the workspace's first frequency, kept in w->gs, w->fbs, and
             * their Y_b f_b in w->vs0; each frequency makes the diffraction load's 3 and 7 */
            for (int j = w->static_loads ? 3 : 0; j < 4; ++j) {
                const double *real_load = j < 3 ? sys->body_load + (size_t)j * n : NULL;
                for (int kk = 0; kk < nk; ++kk) {
                    int r = cd->kept_nodes[kk];
                    G[(size_t)nk * j + kk] = real_load ? real_load[r] : creal(rhs4[r]);
                    G[(size_t)nk * (4 + j) + kk] = real_load ? 0.0 : cimag(rhs4[r]);
                }
                for (int q = 0; q < nb; ++q) {
                    int r = cd->body_nodes[q];
                    Fb[(size_t)nb * j + q] = real_load ? real_load[r] : creal(rhs4[r]);
                    Fb[(size_t)nb * (4 + j) + q] = real_load ? 0.0 : cimag(rhs4[r]);
                }
            }
            if (nb > 0 && !w->static_loads) {
                lw_dense_real_gemm(0, nk, 3, nb, -1.0, cd->H, nk, Fb, nb, 1.0, G, nk);
                lw_dense_real_gemm(0, nb, 3, nb, 1.0, cd->Yb, nb, Fb, nb, 0.0, w->vs0, nb);
            }
            w->static_loads = 1;
            for (int c = 3; c < 8 && nb > 0; c += 4)
                lw_dense_real_gemm(0, nk, 1, nb, -1.0, cd->H, nk, Fb + (size_t)nb * c, nb, 1.0,
                                   G + (size_t)nk * c, nk);
            /* 3. the real factorisation and the Woodbury solve, accepted on its residual */
            solved = lowrank_solve(w, nk, &residual, &t2);
            if (solved) {
                /* kept nodes from the solve, interior body nodes phi_b = Y_b f_b - H^T phi_B */
                const double *X = w->xs;
                double *V = w->vs;
                if (nb > 0) {
                    memcpy(V, w->vs0, 3 * (size_t)nb * sizeof *V);
                    memset(V + 3 * (size_t)nb, 0, 5 * (size_t)nb * sizeof *V);
                    for (int c = 3; c < 8; c += 4)
                        lw_dense_real_gemm(0, nb, 1, nb, 1.0, cd->Yb, nb, Fb + (size_t)nb * c,
                                           nb, 0.0, V + (size_t)nb * c, nb);
                    lw_dense_real_gemm(1, nb, 8, nk, -1.0, cd->H, nk, X, nk, 1.0, V, nb);
                }
                for (int j = 0; j < 4; ++j) {
                    double complex *phi = w->sol + (size_t)j * n;
                    for (int kk = 0; kk < nk; ++kk)
                        phi[cd->kept_nodes[kk]] =
                            CMPLX(X[(size_t)nk * j + kk], X[(size_t)nk * (4 + j) + kk]);
                    for (int q = 0; q < nb; ++q)
                        phi[cd->body_nodes[q]] =
                            CMPLX(V[(size_t)nb * j + q], V[(size_t)nb * (4 + j) + q]);
                }
            } else {
                /* the complex solve below takes the same condensed loads */
                for (int j = 0; j < 4; ++j) {
                    for (int kk = 0; kk < nk; ++kk)
                        w->dload[(size_t)nk * j + kk] =
                            CMPLX(G[(size_t)nk * j + kk], G[(size_t)nk * (4 + j) + kk]);
                    for (int q = 0; q < nb; ++q)
                        w->dbody[(size_t)nb * j + q] =
                            CMPLX(Fb[(size_t)nb * j + q], Fb[(size_t)nb * (4 + j) + q]);
                }
            }
        } else {
            /* 2. the four loads, condensed (g = f_B - H f_b) */
            for (int j = 0; j < 4; ++j) {
                const double *real_load = j < 3 ? sys->body_load + (size_t)j * n : NULL;
                double complex *g = w->dload + (size_t)j * nk, *fb = w->dbody + (size_t)j * nb;
                for (int kk = 0; kk < nk; ++kk) {
                    int r = cd->kept_nodes[kk];
                    g[kk] = real_load ? real_load[r] : rhs4[r];
                }
                for (int q = 0; q < nb; ++q) {
                    int r = cd->body_nodes[q];
                    fb[q] = real_load ? real_load[r] : rhs4[r];
                    const double *hq = cd->H + (size_t)nk * q;
                    for (int kk = 0; kk < nk; ++kk)
                        g[kk] -= hq[kk] * fb[q];
                }
            }
        }
        if (!solved) {
            t2 = now_s();
            if (low_rank) { /* A = A_r + i U d U^T, the same values frequency_terms made */
                for (size_t q = 0; q < nk2; ++q)
                    A[q] = w->ra_copy[q];
                for (int s = 0; s < 2; ++s) {
                    const lw_rad_side *side = &sys->side[s];
                    const int nr = side->n_nodes, M = p->n_modes + 1;
                    for (int r = 0; r < nr; ++r)
                        for (int q = r; q < nr; ++q) {
                            double im = w->coef[0] * w->bt[s][(size_t)r * M] * w->bt[s][(size_t)q * M];
                            A[cd->side_pos[s][(size_t)r * nr + q]] += CMPLX(0.0, im);
                            if (q != r)
                                A[cd->side_pos[s][(size_t)q * nr + r]] += CMPLX(0.0, im);
                        }
                }
                w->n_fallback++;
            }
            /* 3. dense complex factorisation of the kept system (a copy is kept for the
             * residual), one solve with 4 right-hand sides */
            memcpy(w->da_copy, A, nk2 * sizeof *A);
            if ((status = lw_dense_sym_factor(nk, A, w->ipiv, w->dwork, w->lwork, err)) < 0)
                return lw_error_prefix(err, "omega = %g rad/s: ", omega);
            memcpy(w->dsol, w->dload, 4 * (size_t)nk * sizeof *w->dsol);
            if ((status = lw_dense_sym_solve(nk, A, w->ipiv, 4, w->dsol, err)) < 0)
                return lw_error_prefix(err, "omega = %g rad/s: ", omega);
            /* residual with the unfactorised copy; the factors in da are no longer needed and
             * da (n_kept^2 >= 4 n_kept values) is the scratch */
            residual = lw_dense_sym_residual(nk, w->da_copy, 4, w->dsol, w->dload, w->da);
            for (int j = 0; j < 4; ++j) {
                /* kept nodes from the solve, interior body nodes phi_b = Y_b f_b - H^T phi_B */
                const double complex *x = w->dsol + (size_t)j * nk, *fb = w->dbody + (size_t)j * nb;
                double complex *phi = w->sol + (size_t)j * n;
                for (int kk = 0; kk < nk; ++kk)
                    phi[cd->kept_nodes[kk]] = x[kk];
                for (int q = 0; q < nb; ++q) {
                    const double *hq = cd->H + (size_t)nk * q, *yq = cd->Yb + (size_t)nb * q;
                    double complex v = 0;
                    for (int kk = 0; kk < nk; ++kk)
                        v -= hq[kk] * x[kk];
                    for (int pp = 0; pp < nb; ++pp)
                        v += yq[pp] * fb[pp]; /* Y_b symmetric: row q = column q */
                    phi[cd->body_nodes[q]] = v;
                }
            }
        }
        t3 = now_s();
    } else {
        /* 2. one sparse numeric factorisation */
        if ((status = lw_splu_factor(w->lu, A, err)) < 0)
            return lw_error_prefix(err, "omega = %g rad/s: ", omega);
        t2 = now_s();
        /* 3. four solves; the diffraction load is moved out of rhs first */
        memcpy(w->sol + 3 * n, rhs4, (size_t)n * sizeof *rhs4);
        for (int j = 0; j < 4; ++j) {
            double complex *x = w->sol + (size_t)j * n;
            if (j < 3)
                for (long r = 0; r < n; ++r)
                    w->rhs[r] = sys->body_load[(size_t)j * n + r];
            else
                memcpy(w->rhs, x, (size_t)n * sizeof *x);
            if ((status = lw_splu_solve(w->lu, A, x, w->rhs, err)) < 0)
                return lw_error_prefix(err, "omega = %g rad/s: ", omega);
            double res = lw_splu_residual(w->lu, A, x, w->rhs);
            if (res > residual)
                residual = res;
        }
        t3 = now_s();
    }

    /* 4. post-processing */
    post_process(p, w, omega, w->sol, incident, out);
    out->solver_residual = residual;
    if (cd) /* zsytrf: n^3/3 complex multiply-adds, 8 real flops each */
        out->flops = 8.0 / 3.0 * (double)cd->n_kept * cd->n_kept * cd->n_kept;
    else
        out->flops = lw_splu_flops(w->lu);
    double t4 = now_s();
    w->t_system += t1 - t0;
    w->t_factor += t2 - t1;
    w->t_solve += t3 - t2;
    w->t_post += t4 - t3;
    w->count++;
    return LW_OK;
}

static int check_ws(const lw_hydro_plan *plan, const lw_hydro_ws *ws, const char *what,
                    lw_error *err)
{
    if (ws->plan != plan)
        return lw_fail(err, LW_EINVAL, "%s: the workspace was created for another plan", what);
    return LW_OK;
}

int lw_hydro_execute(const lw_hydro_plan *plan, lw_hydro_ws *ws, double omega,
                     lw_hydro_point *out, lw_error *err)
{
    if (!plan || !ws || !out)
        return lw_fail(err, LW_EINVAL, "lw_hydro_execute: NULL argument");
    LW_TRY(check_ws(plan, ws, "lw_hydro_execute", err));
    return execute_ws(plan, ws, omega, out, err);
}

int lw_hydro_plan_execute(const lw_hydro_plan *plan, double omega, lw_hydro_point *out,
                          lw_error *err)
{
    if (!plan || !out)
        return lw_fail(err, LW_EINVAL, "lw_hydro_plan_execute: NULL argument");
    lw_hydro_ws *ws = NULL;
    LW_TRY(lw_hydro_ws_create(plan, &ws, err));
    int st = execute_ws(plan, ws, omega, out, err);
    lw_hydro_ws_free(&ws);
    return st;
}

int lw_hydro_plan_eval(void *plan, double omega, lw_hydro_point *out, lw_error *err)
{
    return lw_hydro_plan_execute((const lw_hydro_plan *)plan, omega, out, err);
}

static void field_from_ws(const lw_hydro_plan *plan, const fem_workspace *w, double omega,
                          const lw_hydro_point *out, lw_body_field *f);

typedef struct sweep_job {
    const lw_hydro_plan *plan;
    const double *omega;
    lw_hydro_point *out;
    lw_hydro_ws *const *ws;       /* one per worker */
    lw_body_field *const *fields; /* one per worker, or NULL: no body field */
    lw_hydro_field_fn done_fn;    /* with fields: called after each frequency */
    void *done_user;
} sweep_job;

/* one frequency of the sweep on worker t (lw_runner_item_fn) */
static int sweep_item(void *user, int t, long i, lw_error *err)
{
    const sweep_job *job = user;
    fem_workspace *w = job->ws[t];
    int status = execute_ws(job->plan, w, job->omega[i], &job->out[i], err);
    if (status == LW_OK && job->fields) {
        lw_body_field *f = job->fields[t];
        field_from_ws(job->plan, w, job->omega[i], &job->out[i], f);
        if (job->done_fn)
            status = job->done_fn(job->done_user, (int)i, &job->out[i], f, err);
    }
    return status;
}

int lw_hydro_sweep_workers(int n, const lw_hydro_sweep_options *opt)
{
    lw_runner_options ro = {.threads = opt ? opt->threads : 1};
    return lw_runner_workers(n, &ro);
}

static int sweep_run(const lw_hydro_plan *plan, const double *omega, int n, lw_hydro_point *out,
                     lw_body_field *const *fields, lw_hydro_field_fn done, void *user,
                     const lw_hydro_sweep_options *opt, lw_error *err)
{
    if (!plan || (n > 0 && (!omega || !out)) || n < 0)
        return lw_fail(err, LW_EINVAL, "lw_hydro_sweep: bad argument (n = %d)", n);
    if (opt && (opt->threads < 0 || opt->threads > LW_RUNNER_MAX_THREADS))
        return lw_fail(err, LW_EINVAL, "lw_hydro_sweep: threads %d (must be 0 .. %d)",
                       opt->threads, LW_RUNNER_MAX_THREADS);
    for (int i = 0; i < n; ++i)
        if (!(omega[i] > 0) || !isfinite(omega[i]))
            return lw_fail(err, LW_EINVAL, "sweep frequency %d: omega = %g rad/s (must be > 0)", i,
                           omega[i]);
    if (n == 0)
        return LW_OK;
    const int nw = lw_hydro_sweep_workers(n, opt);
    /* the caller's workspaces, or the sweep's own (allocated here, outside the loop) */
    lw_hydro_ws *own[LW_RUNNER_MAX_THREADS] = {0};
    lw_hydro_ws *const *ws = opt && opt->ws ? opt->ws : own;
    int status = LW_OK;
    for (int t = 0; t < nw; ++t) {
        if (ws == own)
            status = lw_hydro_ws_create(plan, &own[t], err);
        else if (!ws[t])
            status = lw_fail(err, LW_EINVAL, "lw_hydro_sweep: workspace %d missing", t);
        else
            status = check_ws(plan, ws[t], "lw_hydro_sweep", err);
        if (status < 0)
            break;
    }
    lw_fem_timing before[LW_RUNNER_MAX_THREADS];
    for (int t = 0; status == LW_OK && t < nw; ++t)
        lw_hydro_ws_timing(ws[t], &before[t]);
    if (status == LW_OK) {
        sweep_job job = {.plan = plan, .omega = omega, .out = out, .ws = ws, .fields = fields,
                         .done_fn = done, .done_user = user};
        lw_runner_options ro = {.threads = nw};
        if (opt) {
            ro.progress = opt->progress;
            ro.progress_user = opt->progress_user;
            ro.spawn = opt->spawn;
            ro.spawn_user = opt->spawn_user;
        }
        long failed = -1;
        status = lw_runner_for(n, sweep_item, &job, &ro, &failed, err);
        if (status < 0 && failed >= 0)
            lw_error_prefix(err, "sweep frequency %ld of %d: ", failed, n);
        if (opt && opt->timing)
            for (int t = 0; t < nw; ++t) {
                lw_fem_timing now;
                lw_hydro_ws_timing(ws[t], &now);
                opt->timing->system += now.system - before[t].system;
                opt->timing->factor += now.factor - before[t].factor;
                opt->timing->solve += now.solve - before[t].solve;
                opt->timing->post += now.post - before[t].post;
                opt->timing->frequencies += now.frequencies - before[t].frequencies;
                opt->timing->complex_fallbacks +=
                    now.complex_fallbacks - before[t].complex_fallbacks;
            }
    }
    for (int t = 0; t < nw; ++t)
        lw_hydro_ws_free(&own[t]);
    return status;
}

int lw_hydro_sweep(const lw_hydro_plan *plan, const double *omega, int n, lw_hydro_point *out,
                   const lw_hydro_sweep_options *opt, lw_error *err)
{
    return sweep_run(plan, omega, n, out, NULL, NULL, NULL, opt, err);
}

int lw_hydro_plan_threads(const lw_hydro_plan *plan) { return plan ? plan->opt.threads : 0; }

void lw_hydro_plan_info_get(const lw_hydro_plan *p, lw_fem_plan_info *info)
{
    memset(info, 0, sizeof *info);
    info->unknowns = p->sys->pattern->n;
    info->nnz = p->sys->pattern->nnz;
    info->n_evanescent = p->n_modes;
    info->threads = p->opt.threads;
    info->radiation = p->opt.radiation;
    info->solver = p->opt.solver;
    info->kept = p->cond ? p->cond->n_kept : 0;
    info->x_left = p->mesh->x_left;
    info->x_right = p->mesh->x_right;
    info->timing.setup = p->t_setup;
}

/* The exported full system (bench/, tests): a condensed DtN plan has no DtN blocks in
 * its pattern (the DtN terms live in the dense kept system), so it cannot export. */
static int check_exportable(const lw_hydro_plan *p, const char *what, lw_error *err)
{
    if (!p)
        return lw_fail(err, LW_EINVAL, "%s: NULL plan", what);
    if (p->cond && p->opt.radiation == LW_RADIATION_DTN)
        return lw_fail(err, LW_ENOTSUP, "%s: the plan uses the condensed solver with the DtN "
                       "condition, whose sparse pattern lacks the DtN blocks (create the plan "
                       "with solver = %d, LW_FEM_SOLVER_SPARSE)", what, LW_FEM_SOLVER_SPARSE);
    return LW_OK;
}

int lw_hydro_plan_pattern(const lw_hydro_plan *plan, long *n, long *nnz, const long **col_ptr,
                          const long **row_idx, lw_error *err)
{
    LW_TRY(check_exportable(plan, "lw_hydro_plan_pattern", err));
    const lw_pattern *pat = plan->sys->pattern;
    if (n)
        *n = pat->n;
    if (nnz)
        *nnz = pat->nnz;
    if (col_ptr)
        *col_ptr = pat->col_ptr;
    if (row_idx)
        *row_idx = pat->row_idx;
    return LW_OK;
}

int lw_hydro_plan_system(const lw_hydro_plan *plan, double omega, double complex *values,
                         double complex *rhs, lw_error *err)
{
    LW_TRY(check_exportable(plan, "lw_hydro_plan_system", err));
    if (!(omega > 0) || !isfinite(omega))
        return lw_fail(err, LW_EINVAL, "frequency omega = %g rad/s (must be > 0)", omega);
    if (!values || !rhs)
        return lw_fail(err, LW_EINVAL, "lw_hydro_plan_system: NULL output buffer");
    const long n = plan->sys->pattern->n;
    double complex incident[3];
    fem_workspace w = {0};
    int st = workspace_init(plan, &w, 0, err); /* the DtN scratch only */
    if (st == LW_OK) {
        frequency_terms(plan, &w, NULL, omega, values, NULL, rhs + 3 * n, incident);
        for (int j = 0; j < 3; ++j)
            for (long r = 0; r < n; ++r)
                rhs[(size_t)j * n + r] = plan->sys->body_load[(size_t)j * n + r];
    }
    workspace_release(&w);
    return st;
}

int lw_hydro_plan_postprocess(const lw_hydro_plan *plan, double omega,
                              const double complex *solutions, lw_hydro_point *out, lw_error *err)
{
    if (!plan || !solutions || !out)
        return lw_fail(err, LW_EINVAL, "lw_hydro_plan_postprocess: NULL argument");
    if (!(omega > 0) || !isfinite(omega))
        return lw_fail(err, LW_EINVAL, "frequency omega = %g rad/s (must be > 0)", omega);
    fem_workspace w = {0};
    LW_TRY(workspace_init(plan, &w, 0, err)); /* the DtN and modal scratch only */
    double complex incident[3];
    frequency_terms(plan, &w, NULL, omega, NULL, NULL, w.rhs, incident); /* w.bt, incident */
    post_process(plan, &w, omega, solutions, incident, out);
    workspace_release(&w);
    return LW_OK;
}


/* ---- body-surface field (near-field drift force) ----
 * The velocity on the body is singular at a sharp corner: with a fluid angle Omega the
 * potential behaves like r^{pi/Omega} (r^{2/3} at the keel corners of a rectangle, Omega =
 * 3 pi/2), so |grad phi|^2 ~ r^{-2/3}, which the quadratic interpolation of the FEM along
 * the surface cannot follow: the near-field drift force would converge like h^{1/2} only
 * (measured 2e-2 -> 8e-3 of rho g n over three refinements on the flume pontoon).  Near each
 * corner the field therefore uses the corner's own expansion (Williams 1952; e.g. Grisvard
 * 1985, ch. 5): phi = a_0 + a_1 r^{l1} cos(l1 theta) + a_2 r^{l2} cos(l2 theta) + the
 * harmonic polynomials x', z', x'^2 - z'^2, x' z' (the non-zero Neumann data), l_m = m pi /
 * Omega, theta from one face through the fluid, fitted by least squares to the FEM nodal
 * values on both faces within R_c of the corner (0.4 of the shorter straight face: the measured optimum,
 * 0.25 and 0.6 are worse),
 * and integrated with r = R u^3 (dr = 3 R u^2 du), which makes r^{-2/3} smooth in u.
 * The fit's pseudo-inverse and the basis at the new points are set up once here. */

#define CORNER_TERMS 7
#define CORNER_POINTS 16 /* Gauss points in u per face */
#define CORNER_MAX_NODES 256
#define CORNER_MAX 16

typedef struct corner_fit {
    int n_nodes;
    int node[CORNER_MAX_NODES];
    double pinv[CORNER_TERMS * CORNER_MAX_NODES]; /* [t n_nodes + i] */
    int first_point;                              /* its 2 CORNER_POINTS field points */
    double basis[2 * CORNER_POINTS][CORNER_TERMS], dbasis[2 * CORNER_POINTS][CORNER_TERMS];
} corner_fit;

struct lw_body_field_private {
    int n_regular;
    int *regular; /* plan body point of each regular field point */
    double *geometry; /* 7 n_points: x, z, nx, nz, tx, tz, weight */
    int n_corners;
    corner_fit corner[CORNER_MAX];
};

/* The corner basis at r (in units of R) and theta (0 on face 1, Omega on face 2; local
 * x' = r cos theta, z' = r sin theta); lam = pi / Omega; db (may be NULL): d/dr (physical r)
 * along the face through the point. */
static void corner_basis(double u_r, double th, double lam, double R, double *b, double *db)
{
    double r = u_r; /* r / R */
    double xl = r * cos(th), zl = r * sin(th);
    double l1 = lam, l2 = 2.0 * lam;
    double r1 = r > 0 ? pow(r, l1) : 0.0, r2 = r > 0 ? pow(r, l2) : 0.0;
    b[0] = 1.0;
    b[1] = r1 * cos(l1 * th);
    b[2] = r2 * cos(l2 * th);
    b[3] = xl;
    b[4] = zl;
    b[5] = xl * xl - zl * zl;
    b[6] = xl * zl;
    if (db) {
        /* along the face the point is on: d/dr at fixed theta, then / R for physical r */
        double d1 = r > 0 ? l1 * pow(r, l1 - 1.0) : 0.0, d2 = r > 0 ? l2 * pow(r, l2 - 1.0) : 0.0;
        db[0] = 0;
        db[1] = d1 * cos(l1 * th) / R;
        db[2] = d2 * cos(l2 * th) / R;
        db[3] = cos(th) / R;
        db[4] = sin(th) / R;
        db[5] = 2.0 * r * (cos(th) * cos(th) - sin(th) * sin(th)) / R;
        db[6] = 2.0 * r * sin(th) * cos(th) / R;
    }
}

/* Solve the small dense system a x = b in place (Gaussian elimination, partial pivoting);
 * a n x n row-major, b n x m row-major.  Returns 0, or -1 when singular. */
static int small_solve(int n, double *a, int m, double *b)
{
    for (int c = 0; c < n; ++c) {
        int piv = c;
        for (int r = c + 1; r < n; ++r)
            if (fabs(a[r * n + c]) > fabs(a[piv * n + c]))
                piv = r;
        if (!(fabs(a[piv * n + c]) > 1e-300))
            return -1;
        if (piv != c) {
            for (int k = 0; k < n; ++k) {
                double t = a[c * n + k];
                a[c * n + k] = a[piv * n + k];
                a[piv * n + k] = t;
            }
            for (int k = 0; k < m; ++k) {
                double t = b[c * m + k];
                b[c * m + k] = b[piv * m + k];
                b[piv * m + k] = t;
            }
        }
        for (int r = 0; r < n; ++r) {
            if (r == c)
                continue;
            double f = a[r * n + c] / a[c * n + c];
            if (f == 0)
                continue;
            for (int k = c; k < n; ++k)
                a[r * n + k] -= f * a[c * n + k];
            for (int k = 0; k < m; ++k)
                b[r * m + k] -= f * b[c * m + k];
        }
    }
    for (int c = 0; c < n; ++c)
        for (int k = 0; k < m; ++k)
            b[c * m + k] /= a[c * n + c];
    return 0;
}

/* the other end node of body edge k from node `node` */
static int edge_other_end(const lw_mesh *m, int k, int node)
{
    const int *en = m->edge_nodes + 3 * k;
    return en[0] == node ? en[1] : en[0];
}

/* Find the corners of the body and set up their fits; marks replaced[edge] = 1. */
static int setup_corners(const lw_hydro_plan *plan, struct lw_body_field_private *pv,
                         unsigned char *replaced, lw_error *err)
{
    const lw_mesh *m = plan->mesh;
    const double tol = 1e-9 * plan->water.depth;
    for (int k = 0; k < m->n_edges; ++k) {
        if (m->edge_tag[k] != LW_BND_BODY)
            continue;
        for (int a = 0; a < 2; ++a) {
            int node = m->edge_nodes[3 * k + a];
            if (fabs(m->z[node]) <= tol)
                continue; /* the waterline: a regular 90-degree fluid corner */
            /* the other body edge at this node (process each corner from its lower edge) */
            int k2 = -1;
            for (int q = 0; q < m->n_edges; ++q)
                if (q != k && m->edge_tag[q] == LW_BND_BODY &&
                    (m->edge_nodes[3 * q] == node || m->edge_nodes[3 * q + 1] == node))
                    k2 = q;
            if (k2 < 0 || k2 < k)
                continue;
            int o1 = edge_other_end(m, k, node), o2 = edge_other_end(m, k2, node);
            double e1x = m->x[o1] - m->x[node], e1z = m->z[o1] - m->z[node];
            double e2x = m->x[o2] - m->x[node], e2z = m->z[o2] - m->z[node];
            double l1 = hypot(e1x, e1z), l2 = hypot(e2x, e2z);
            e1x /= l1, e1z /= l1, e2x /= l2, e2z /= l2;
            /* a corner where the faces turn by more than 30 degrees (fluid angle outside
             * 150..210 degrees: lambda = pi/Omega far from 1); gentler bends of a polygonal
             * round bilge are smooth enough for the plain interpolation */
            if (e1x * e2x + e1z * e2z < -0.866)
                continue;
            if (pv->n_corners == CORNER_MAX)
                return lw_fail(err, LW_ENOTSUP, "body field: more than %d corners", CORNER_MAX);
            /* the fluid side of face 1: the body normal there (nearest body point) */
            const lw_body_points *bp = &plan->sys->body;
            int best = 0;
            double dbest = INFINITY;
            double mx = m->x[node] + 0.5 * l1 * e1x, mz = m->z[node] + 0.5 * l1 * e1z;
            for (int q = 0; q < bp->n_points; ++q) {
                double d = hypot(bp->x[q] - mx, bp->z[q] - mz);
                if (d < dbest) {
                    dbest = d;
                    best = q;
                }
            }
            double sense = e1x * bp->nz[best] - e1z * bp->nx[best] > 0 ? 1.0 : -1.0;
            /* Omega: angle from e1 to e2 in the sense of the fluid */
            double ang = atan2(sense * (e1x * e2z - e1z * e2x), e1x * e2x + e1z * e2z);
            if (ang <= 0)
                ang += 2.0 * M_PI;
            double lam = M_PI / ang;
            /* walk each face along straight edges: run length and the edges used */
            int face_edges[2][CORNER_MAX_NODES];
            int n_face[2] = {0, 0};
            double run[2] = {0, 0}, ex[2] = {e1x, e2x}, ez[2] = {e1z, e2z};
            double dist_end[2][CORNER_MAX_NODES];
            for (int f = 0; f < 2; ++f) {
                int cur = f ? k2 : k, at = node;
                while (cur >= 0 && n_face[f] < CORNER_MAX_NODES) {
                    int nxt = edge_other_end(m, cur, at);
                    double dx = m->x[nxt] - m->x[node], dz = m->z[nxt] - m->z[node];
                    double along = dx * ex[f] + dz * ez[f];
                    if (fabs(dx * ez[f] - dz * ex[f]) > 1e-9 * (1.0 + along))
                        break; /* the face bends */
                    face_edges[f][n_face[f]] = cur;
                    dist_end[f][n_face[f]] = along;
                    n_face[f]++;
                    run[f] = along;
                    int cand = -1;
                    for (int q = 0; q < m->n_edges; ++q)
                        if (q != cur && m->edge_tag[q] == LW_BND_BODY &&
                            (m->edge_nodes[3 * q] == nxt || m->edge_nodes[3 * q + 1] == nxt))
                            cand = q;
                    at = nxt;
                    cur = cand;
                    if (fabs(m->z[nxt]) <= tol)
                        break;
                }
            }
            double Rc = 0.4 * fmin(run[0], run[1]);
            corner_fit *cf = &pv->corner[pv->n_corners];
            memset(cf, 0, sizeof *cf);
            double Rf[2];
            int use[2] = {0, 0};
            for (int f = 0; f < 2; ++f) {
                while (use[f] < n_face[f] && dist_end[f][use[f]] <= Rc * (1.0 + 1e-12))
                    use[f]++;
                if (use[f] == 0)
                    use[f] = 1;
                Rf[f] = dist_end[f][use[f] - 1];
            }
            double R = fmax(Rf[0], Rf[1]);
            /* fit nodes: the corner and every node of the edges used */
            cf->node[cf->n_nodes++] = node;
            for (int f = 0; f < 2; ++f)
                for (int e = 0; e < use[f]; ++e) {
                    int kk = face_edges[f][e];
                    replaced[kk] = 1;
                    for (int b = 0; b < 3; ++b) {
                        int nd = m->edge_nodes[3 * kk + b], seen = 0;
                        for (int i = 0; i < cf->n_nodes; ++i)
                            seen |= cf->node[i] == nd;
                        if (!seen && cf->n_nodes < CORNER_MAX_NODES)
                            cf->node[cf->n_nodes++] = nd;
                    }
                }
            if (cf->n_nodes < 2 * CORNER_TERMS)
                return lw_fail(err, LW_ENOTSUP, "body field: corner at (%g, %g) has %d nodes "
                               "within %g m (at least %d needed for its fit)", m->x[node],
                               m->z[node], cf->n_nodes, Rc, 2 * CORNER_TERMS);
            /* least squares: pinv = (A^T A)^{-1} A^T with A the basis at the nodes */
            int nn = cf->n_nodes;
            double *A = lw_malloc((size_t)nn * CORNER_TERMS * sizeof *A);
            double ata[CORNER_TERMS * CORNER_TERMS];
            double *rhs = lw_malloc((size_t)CORNER_TERMS * nn * sizeof *rhs);
            if (!A || !rhs) {
                lw_free(A);
                lw_free(rhs);
                return lw_fail(err, LW_ENOMEM, "body field: out of memory");
            }
            for (int i = 0; i < nn; ++i) {
                int nd = cf->node[i];
                double dx = m->x[nd] - m->x[node], dz = m->z[nd] - m->z[node];
                double r = hypot(dx, dz);
                /* theta: 0 on face 1, Omega on face 2 (nodes lie on the faces) */
                double th = (r > 0 && fabs(dx * e1x + dz * e1z - r) > 1e-9 * r) ? ang : 0.0;
                corner_basis(r / R, th, lam, R, A + (size_t)i * CORNER_TERMS, NULL);
            }
            for (int s1 = 0; s1 < CORNER_TERMS; ++s1)
                for (int s2 = 0; s2 < CORNER_TERMS; ++s2) {
                    double v = 0;
                    for (int i = 0; i < nn; ++i)
                        v += A[i * CORNER_TERMS + s1] * A[i * CORNER_TERMS + s2];
                    ata[s1 * CORNER_TERMS + s2] = v;
                }
            for (int s1 = 0; s1 < CORNER_TERMS; ++s1)
                for (int i = 0; i < nn; ++i)
                    rhs[s1 * nn + i] = A[i * CORNER_TERMS + s1];
            int sst = small_solve(CORNER_TERMS, ata, nn, rhs);
            if (sst == 0)
                memcpy(cf->pinv, rhs, (size_t)CORNER_TERMS * nn * sizeof *rhs);
            lw_free(A);
            lw_free(rhs);
            if (sst < 0)
                return lw_fail(err, LW_ENUMERIC, "body field: singular corner fit at (%g, %g)",
                               m->x[node], m->z[node]);
            /* the new points: r = R_f u^3 on each face */
            double gx[CORNER_POINTS], gw[CORNER_POINTS];
            lw_gauss_legendre(CORNER_POINTS, gx, gw);
            for (int f = 0; f < 2; ++f)
                for (int q = 0; q < CORNER_POINTS; ++q) {
                    double u = 0.5 * (gx[q] + 1.0), r = Rf[f] * u * u * u;
                    corner_basis(r / R, f ? ang : 0.0, lam, R,
                                 cf->basis[f * CORNER_POINTS + q], cf->dbasis[f * CORNER_POINTS + q]);
                }
            cf->first_point = -1; /* set by the caller */
            pv->n_corners++;
            {
                /* geometry of the new points, 7 values each, into the caller's scratch */
                double *gs = pv->geometry;
                int base = (pv->n_corners - 1) * 2 * CORNER_POINTS;
                for (int f = 0; f < 2; ++f) {
                    /* normal of face f: nearest body point to its middle */
                    double fmx = m->x[node] + 0.5 * Rf[f] * ex[f], fmz = m->z[node] + 0.5 * Rf[f] * ez[f];
                    int bq = 0;
                    double db2 = INFINITY;
                    for (int q = 0; q < bp->n_points; ++q) {
                        double d = hypot(bp->x[q] - fmx, bp->z[q] - fmz);
                        if (d < db2) {
                            db2 = d;
                            bq = q;
                        }
                    }
                    for (int q = 0; q < CORNER_POINTS; ++q) {
                        double u = 0.5 * (gx[q] + 1.0), r = Rf[f] * u * u * u;
                        int pnt = base + f * CORNER_POINTS + q;
                        gs[7 * pnt + 0] = m->x[node] + r * ex[f];
                        gs[7 * pnt + 1] = m->z[node] + r * ez[f];
                        gs[7 * pnt + 2] = bp->nx[bq];
                        gs[7 * pnt + 3] = bp->nz[bq];
                        gs[7 * pnt + 4] = ex[f];
                        gs[7 * pnt + 5] = ez[f];
                        gs[7 * pnt + 6] = 0.5 * gw[q] * 3.0 * Rf[f] * u * u;
                    }
                }
            }
        }
    }
    return LW_OK;
}

int lw_body_field_create(const lw_hydro_plan *plan, lw_body_field **field, lw_error *err)
{
    if (!plan || !field)
        return lw_fail(err, LW_EINVAL, "lw_body_field_create: NULL argument");
    *field = NULL;
    const lw_body_points *bp = &plan->sys->body;
    const lw_mesh *m = plan->mesh;
    lw_body_field *f = lw_calloc(1, sizeof *f);
    struct lw_body_field_private *pv = lw_calloc(1, sizeof *pv);
    unsigned char *replaced = lw_calloc((size_t)m->n_edges + 1, 1);
    /* scratch geometry: corner points first (CORNER_MAX * 2 * CORNER_POINTS), then regular */
    int max_pts = CORNER_MAX * 2 * CORNER_POINTS + bp->n_points;
    if (pv)
        pv->geometry = lw_malloc(7 * (size_t)max_pts * sizeof *pv->geometry);
    if (pv)
        pv->regular = lw_malloc((size_t)(bp->n_points + 1) * sizeof *pv->regular);
    if (f)
        f->priv = pv;
    if (!f || !pv || !replaced || !pv->geometry || !pv->regular) {
        lw_free(replaced);
        if (f)
            lw_body_field_free(&f);
        else if (pv) {
            lw_free(pv->geometry);
            lw_free(pv->regular);
            lw_free(pv);
        }
        return lw_fail(err, LW_ENOMEM, "body field: out of memory");
    }
    int st = setup_corners(plan, pv, replaced, err);
    if (st < 0) {
        lw_free(replaced);
        lw_body_field_free(&f);
        return st;
    }
    int n_corner_pts = pv->n_corners * 2 * CORNER_POINTS;
    for (int c = 0; c < pv->n_corners; ++c)
        pv->corner[c].first_point = c * 2 * CORNER_POINTS;
    /* regular points: the plan's body points on edges not replaced (points are stored edge
     * by edge, the same count per edge) */
    int n_body_edges = 0;
    for (int k = 0; k < m->n_edges; ++k)
        n_body_edges += m->edge_tag[k] == LW_BND_BODY;
    int per_edge = n_body_edges ? bp->n_points / n_body_edges : 0;
    int be = 0, np = n_corner_pts;
    for (int k = 0; k < m->n_edges; ++k) {
        if (m->edge_tag[k] != LW_BND_BODY)
            continue;
        for (int q = 0; q < per_edge; ++q) {
            int src = be * per_edge + q;
            if (replaced[k])
                continue;
            pv->regular[pv->n_regular++] = src;
            double *g = pv->geometry + 7 * (size_t)np++;
            g[0] = bp->x[src];
            g[1] = bp->z[src];
            g[2] = bp->nx[src];
            g[3] = bp->nz[src];
            g[4] = bp->tx[src];
            g[5] = bp->tz[src];
            g[6] = bp->weight[src];
        }
        be++;
    }
    lw_free(replaced);
    /* geometry into separate arrays (struct of arrays for the drift module) */
    double *soa = lw_malloc(7 * (size_t)np * sizeof *soa);
    f->phi = lw_calloc(4 * (size_t)np, sizeof *f->phi);
    f->dphi_ds = lw_calloc(4 * (size_t)np, sizeof *f->dphi_ds);
    if (!soa || !f->phi || !f->dphi_ds) {
        lw_free(soa);
        lw_body_field_free(&f);
        return lw_fail(err, LW_ENOMEM, "body field (%d points): out of memory", np);
    }
    for (int q = 0; q < np; ++q)
        for (int c = 0; c < 7; ++c)
            soa[(size_t)c * np + q] = pv->geometry[7 * (size_t)q + c];
    lw_free(pv->geometry);
    pv->geometry = soa;
    f->n_points = np;
    f->x = soa;
    f->z = soa + np;
    f->nx = soa + 2 * (size_t)np;
    f->nz = soa + 3 * (size_t)np;
    f->tx = soa + 4 * (size_t)np;
    f->tz = soa + 5 * (size_t)np;
    f->weight = soa + 6 * (size_t)np;
    /* waterline: end nodes of body edges at z = 0; the normal of the nearest body point */
    const double tol = 1e-9 * plan->water.depth;
    for (int k = 0; k < m->n_edges; ++k) {
        if (m->edge_tag[k] != LW_BND_BODY)
            continue;
        for (int a = 0; a < 2; ++a) {
            int node = m->edge_nodes[3 * k + a];
            if (fabs(m->z[node]) > tol)
                continue;
            int seen = 0;
            for (int w = 0; w < f->n_waterline; ++w)
                seen |= f->waterline_node[w] == node;
            if (seen)
                continue;
            if (f->n_waterline == 2) {
                lw_body_field_free(&f);
                return lw_fail(err, LW_ENOTSUP, "the body meets the free surface at more than two "
                               "points: the near-field drift force handles one surface-piercing "
                               "section");
            }
            int best = 0;
            double d_best = INFINITY;
            for (int q = 0; q < bp->n_points; ++q) {
                double d = hypot(bp->x[q] - m->x[node], bp->z[q] - m->z[node]);
                if (d < d_best) {
                    d_best = d;
                    best = q;
                }
            }
            int w = f->n_waterline++;
            f->waterline_node[w] = node;
            f->waterline_x[w] = m->x[node];
            f->waterline_nx[w] = bp->nx[best];
            f->waterline_nz[w] = bp->nz[best];
        }
    }
    *field = f;
    return LW_OK;
}

void lw_body_field_free(lw_body_field **field)
{
    if (!field || !*field)
        return;
    if ((*field)->priv) {
        lw_free((*field)->priv->geometry);
        lw_free((*field)->priv->regular);
        lw_free((*field)->priv);
    }
    lw_free((*field)->phi);
    lw_free((*field)->dphi_ds);
    lw_free(*field);
    *field = NULL;
}

/* The body field of the four solutions in workspace w (after execute_ws at omega). */
static void field_from_ws(const lw_hydro_plan *plan, const fem_workspace *w, double omega,
                          const lw_hydro_point *out, lw_body_field *f)
{
    const lw_body_points *bp = &plan->sys->body;
    const struct lw_body_field_private *pv = f->priv;
    const long n = plan->sys->pattern->n;
    const int np = f->n_points;
    const double g = plan->water.gravity, h = plan->water.depth, k = out->k0;
    const double complex amp = -I * g / omega; /* phi_I = amp Z_0 e^{ikx}, a = 1 m */
    const int n_corner_pts = pv->n_corners * 2 * CORNER_POINTS;
    for (int c = 0; c < pv->n_corners; ++c) {
        const corner_fit *cf = &pv->corner[c];
        for (int j = 0; j < 4; ++j) {
            const double complex *phi = w->sol + (size_t)j * n;
            double complex coef[CORNER_TERMS];
            for (int t = 0; t < CORNER_TERMS; ++t) {
                double complex v = 0;
                for (int i = 0; i < cf->n_nodes; ++i)
                    v += cf->pinv[t * cf->n_nodes + i] * phi[cf->node[i]];
                coef[t] = v;
            }
            for (int q = 0; q < 2 * CORNER_POINTS; ++q) {
                double complex v = 0, d = 0;
                for (int t = 0; t < CORNER_TERMS; ++t) {
                    v += cf->basis[q][t] * coef[t];
                    d += cf->dbasis[q][t] * coef[t];
                }
                int pnt = cf->first_point + q;
                f->phi[(size_t)j * np + pnt] = v;
                f->dphi_ds[(size_t)j * np + pnt] = d;
            }
        }
    }
    for (int q = 0; q < np; ++q) {
        double Z, dZ;
        mode0(k, f->z[q], h, &Z, &dZ);
        double complex e = amp * cexp(I * k * f->x[q]);
        double complex inc = e * Z, inc_s = e * (I * k * Z * f->tx[q] + dZ * f->tz[q]);
        if (q >= n_corner_pts) {
            int src = pv->regular[q - n_corner_pts];
            for (int j = 0; j < 4; ++j) {
                const double complex *phi = w->sol + (size_t)j * n;
                double complex v = 0, d = 0;
                for (int a = 0; a < 3; ++a) {
                    int r = bp->node[3 * src + a];
                    v += bp->shape[3 * src + a] * phi[r];
                    d += bp->dshape_ds[3 * src + a] * phi[r];
                }
                f->phi[(size_t)j * np + q] = v;
                f->dphi_ds[(size_t)j * np + q] = d;
            }
        }
        f->phi[3 * (size_t)np + q] += inc;
        f->dphi_ds[3 * (size_t)np + q] += inc_s;
    }
    for (int wl = 0; wl < f->n_waterline; ++wl) {
        int r = f->waterline_node[wl];
        for (int j = 0; j < 4; ++j)
            f->waterline_phi[wl][j] = w->sol[(size_t)j * n + r];
        double Z;
        mode0(k, 0.0, h, &Z, NULL);
        f->waterline_phi[wl][3] += amp * Z * cexp(I * k * f->waterline_x[wl]);
    }
}

int lw_hydro_execute_field(const lw_hydro_plan *plan, lw_hydro_ws *ws, double omega,
                           lw_hydro_point *out, lw_body_field *f, lw_error *err)
{
    if (!plan || !ws || !out || !f || !f->priv)
        return lw_fail(err, LW_EINVAL, "lw_hydro_execute_field: NULL argument");
    LW_TRY(check_ws(plan, ws, "lw_hydro_execute_field", err));
    LW_TRY(execute_ws(plan, ws, omega, out, err));
    field_from_ws(plan, ws, omega, out, f);
    return LW_OK;
}

int lw_hydro_plan_execute_field(const lw_hydro_plan *plan, double omega, lw_hydro_point *out,
                                lw_body_field *f, lw_error *err)
{
    if (!plan || !out || !f || !f->priv)
        return lw_fail(err, LW_EINVAL, "lw_hydro_plan_execute_field: NULL argument");
    lw_hydro_ws *ws = NULL;
    LW_TRY(lw_hydro_ws_create(plan, &ws, err));
    int st = lw_hydro_execute_field(plan, ws, omega, out, f, err);
    lw_hydro_ws_free(&ws);
    return st;
}

int lw_hydro_sweep_fields(const lw_hydro_plan *plan, const double *omega, int n,
                          lw_hydro_point *out, lw_body_field *const *fields,
                          lw_hydro_field_fn done, void *user, const lw_hydro_sweep_options *opt,
                          lw_error *err)
{
    if (!plan || !fields)
        return lw_fail(err, LW_EINVAL, "lw_hydro_sweep_fields: NULL argument");
    int nw = n > 0 ? lw_hydro_sweep_workers(n, opt) : 0;
    for (int t = 0; t < nw; ++t)
        if (!fields[t] || !fields[t]->priv)
            return lw_fail(err, LW_EINVAL, "lw_hydro_sweep_fields: field %d missing", t);
    return sweep_run(plan, omega, n, out, fields, done, user, opt, err);
}
