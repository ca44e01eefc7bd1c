/* test_dense_lowrank.c: the condensed DtN system solved as its real part plus the
 * propagating mode's rank-2 imaginary term (Woodbury, dense.h) instead of the complex
 * factorisation.  Checks:
 *  - lw_dense_lowrank_solve against complex Gaussian elimination with partial pivoting
 *    written here (not LAPACK) on random complex symmetric systems A = A_r + i U d U^T,
 *    real and complex right-hand sides, to 1e-11; lw_dense_lowrank_residual against the
 *    residual computed here;
 *  - the guard: with A_r singular to round-off (an eigenvalue ~1e-15 of its scale) while A
 *    is well conditioned, the residual the function reports is large (so the engine's
 *    check sends such a frequency to the complex factorisation), and an exactly singular
 *    A_r is refused by the real factorisation;
 *  - the FEM plan: default (Woodbury) and complex_factor = 1 (zsytrf at every frequency)
 *    give the same added mass, damping, exciting forces, R and T to 1e-9 of their scale
 *    at 40 frequencies over kh = 0.1 .. 20, with solver residuals <= 1e-10 (the engine's
 *    bound) and no fallback on this mesh, one thread and two. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "dense.h"
#include "harness.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "mesh_gen.h"

/* a uniform number in [-0.5, 0.5) from a fixed linear congruential sequence */
static unsigned long long lcg_state = 12345;
static double uniform(void)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg_state >> 11) / 9007199254740992.0 - 0.5;
}

/* x = A^{-1} b, A n x n complex (destroyed), by Gaussian elimination with partial
 * pivoting; n_rhs columns of b (destroyed) into x. */
static void gauss_solve(int n, double complex *a, int n_rhs, double complex *b, double complex *x)
{
    for (int c = 0; c < n; ++c) {
        int best = c;
        for (int r = c + 1; r < n; ++r)
            if (cabs(a[r + (size_t)n * c]) > cabs(a[best + (size_t)n * c]))
                best = r;
        if (best != c) {
            for (int e = 0; e < n; ++e) {
                double complex t = a[c + (size_t)n * e];
                a[c + (size_t)n * e] = a[best + (size_t)n * e];
                a[best + (size_t)n * e] = t;
            }
            for (int j = 0; j < n_rhs; ++j) {
                double complex t = b[c + (size_t)n * j];
                b[c + (size_t)n * j] = b[best + (size_t)n * j];
                b[best + (size_t)n * j] = t;
            }
        }
        for (int r = c + 1; r < n; ++r) {
            double complex f = a[r + (size_t)n * c] / a[c + (size_t)n * c];
            for (int e = c; e < n; ++e)
                a[r + (size_t)n * e] -= f * a[c + (size_t)n * e];
            for (int j = 0; j < n_rhs; ++j)
                b[r + (size_t)n * j] -= f * b[c + (size_t)n * j];
        }
    }
    for (int j = 0; j < n_rhs; ++j)
        for (int r = n - 1; r >= 0; --r) {
            double complex v = b[r + (size_t)n * j];
            for (int e = r + 1; e < n; ++e)
                v -= a[r + (size_t)n * e] * x[e + (size_t)n * j];
            x[r + (size_t)n * j] = v / a[r + (size_t)n * r];
        }
}

#define N 48
#define P 2
#define NRHS 4

/* A_r (symmetric, whole), U (N x P), d; shift moves A_r's spectrum; null_vector != NULL makes
 * A_r singular along it (A_r v = 0 with v = null_vector, unit). */
static void make_system(double *ar, double *u, double *d, double shift, const double *null_vector)
{
    for (int r = 0; r < N; ++r)
        for (int c = 0; c <= r; ++c) {
            double v = uniform() + (r == c ? shift : 0.0);
            ar[r + N * c] = ar[c + N * r] = v;
        }
    if (null_vector) { /* A_r <- (I - v v^T) A_r (I - v v^T): A_r v = 0, still symmetric */
        double av[N], vav = 0;
        for (int r = 0; r < N; ++r) {
            av[r] = 0;
            for (int c = 0; c < N; ++c)
                av[r] += ar[r + N * c] * null_vector[c];
            vav += null_vector[r] * av[r];
        }
        for (int r = 0; r < N; ++r)
            for (int c = 0; c < N; ++c)
                ar[r + N * c] += -null_vector[r] * av[c] - av[r] * null_vector[c] +
                                 vav * null_vector[r] * null_vector[c];
    }
    for (int q = 0; q < N * P; ++q)
        u[q] = (q % N) < 8 || (q % N) > N - 9 ? uniform() : 0.0; /* boundary rows only */
    d[0] = -0.7;
    d[1] = -1.3;
}

static void full_matrix(const double *ar, const double *u, const double *d, double complex *a)
{
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) {
            double im = 0;
            for (int e = 0; e < P; ++e)
                im += d[e] * u[r + N * e] * u[c + N * e];
            a[r + N * c] = CMPLX(ar[r + N * c], im);
        }
}

/* loads: columns 0..2 real (the radiation loads), column 3 complex (the diffraction load) */
static void make_loads(double complex *b, double *bs)
{
    for (int j = 0; j < NRHS; ++j)
        for (int r = 0; r < N; ++r) {
            double complex v = j < 3 ? uniform() : CMPLX(uniform(), uniform());
            b[r + N * j] = v;
            bs[r + N * j] = creal(v);
            bs[r + N * (NRHS + j)] = cimag(v);
        }
}

static void test_dense(void)
{
    lw_error err;
    lw_error_clear(&err);
    double ar[N * N], af[N * N], u[N * P], d[P], bs[2 * N * NRHS], xs[2 * N * NRHS];
    double rs[2 * N * NRHS];
    double complex a[N * N], b[N * NRHS], bcopy[N * NRHS], xref[N * NRHS];
    int ipiv[N];
    int lwork = lw_dense_real_sym_lwork(N);
    double *work = lw_malloc((size_t)lwork * sizeof *work);
    double *lw = lw_malloc((size_t)lw_dense_lowrank_work_size(N, NRHS, P) * sizeof *lw);
    CHECK("work", work && lw);
    if (!work || !lw)
        return;
    for (int trial = 0; trial < 5; ++trial) {
        /* indefinite A_r for the shifts 0, 1, ...: the FEM's A_r = S - nu M_fs is indefinite */
        make_system(ar, u, d, 1.5 * trial, NULL);
        make_loads(b, bs);
        memcpy(af, ar, sizeof af);
        CHECK("dsytrf", lw_dense_real_sym_factor(N, af, ipiv, work, lwork, &err) == 0);
        CHECK("Woodbury solve", lw_dense_lowrank_solve(N, af, ipiv, P, u, d, NRHS, bs, xs, lw,
                                                       &err) == 0);
        full_matrix(ar, u, d, a);
        memcpy(bcopy, b, sizeof b);
        gauss_solve(N, a, NRHS, bcopy, xref);
        double worst = 0, scale = 0;
        for (int j = 0; j < NRHS; ++j)
            for (int r = 0; r < N; ++r) {
                double complex x = CMPLX(xs[r + N * j], xs[r + N * (NRHS + j)]);
                worst = fmax(worst, cabs(x - xref[r + N * j]));
                scale = fmax(scale, cabs(xref[r + N * j]));
            }
        CHECK_CLOSE("Woodbury = Gaussian elimination", worst / scale, 0.0, 0.0, 1e-11);
        /* the residual here: b - (A_r + i U d U^T) x, per column relative to ||b|| */
        full_matrix(ar, u, d, a);
        double mine = 0;
        for (int j = 0; j < NRHS; ++j) {
            double rr = 0, bb = 0;
            for (int r = 0; r < N; ++r) {
                double complex v = b[r + N * j];
                for (int c = 0; c < N; ++c)
                    v -= a[r + N * c] * CMPLX(xs[c + N * j], xs[c + N * (NRHS + j)]);
                rr += creal(v) * creal(v) + cimag(v) * cimag(v);
                bb += creal(b[r + N * j]) * creal(b[r + N * j]) +
                      cimag(b[r + N * j]) * cimag(b[r + N * j]);
            }
            mine = fmax(mine, sqrt(rr / bb));
        }
        double got = lw_dense_lowrank_residual(N, ar, P, u, d, NRHS, xs, bs, rs, lw);
        CHECK("residual at round-off", got < 1e-12 && mine < 1e-12);
        /* a residual well above round-off (x perturbed), computed both ways */
        for (int q = 0; q < 2 * N * NRHS; ++q)
            xs[q] *= 1.0 + 1e-5 * uniform();
        mine = 0;
        for (int j = 0; j < NRHS; ++j) {
            double rr = 0, bb = 0;
            for (int r = 0; r < N; ++r) {
                double complex v = b[r + N * j];
                for (int c = 0; c < N; ++c)
                    v -= a[r + N * c] * CMPLX(xs[c + N * j], xs[c + N * (NRHS + j)]);
                rr += creal(v) * creal(v) + cimag(v) * cimag(v);
                bb += creal(b[r + N * j]) * creal(b[r + N * j]) +
                      cimag(b[r + N * j]) * cimag(b[r + N * j]);
            }
            mine = fmax(mine, sqrt(rr / bb));
        }
        got = lw_dense_lowrank_residual(N, ar, P, u, d, NRHS, xs, bs, rs, lw);
        CHECK_CLOSE("residual as computed here", got, mine, 1e-8, 0.0);
        {
            double complex v = b[N / 2 + N * (NRHS - 1)];
            for (int c = 0; c < N; ++c)
                v -= a[N / 2 + N * c] * CMPLX(xs[c + N * (NRHS - 1)], xs[c + N * (2 * NRHS - 1)]);
            double complex r_out = CMPLX(rs[N / 2 + N * (NRHS - 1)], rs[N / 2 + N * (2 * NRHS - 1)]);
            CHECK_CLOSE("residual vector b - A x (one entry)", cabs(r_out - v), 0.0, 0.0,
                        1e-8 * cabs(v));
        }
    }

    /* A_r singular to round-off along v, v touching the boundary rows so that A is not */
    double v[N], norm = 0;
    for (int r = 0; r < N; ++r) {
        v[r] = r < 8 ? 1.0 + 0.1 * r : 0.02 * uniform();
        norm += v[r] * v[r];
    }
    for (int r = 0; r < N; ++r)
        v[r] /= sqrt(norm);
    make_system(ar, u, d, 0.3, v);
    for (int r = 0; r < N; ++r)
        ar[r + N * r] += 1e-15; /* not exactly singular: dsytrf goes through */
    make_loads(b, bs);
    full_matrix(ar, u, d, a);
    memcpy(bcopy, b, sizeof b);
    gauss_solve(N, a, NRHS, bcopy, xref); /* A itself is fine */
    double xmax = 0;
    for (int q = 0; q < N * NRHS; ++q)
        xmax = fmax(xmax, cabs(xref[q]));
    CHECK("A well conditioned although A_r is not", xmax < 1e4);
    memcpy(af, ar, sizeof af);
    int st = lw_dense_real_sym_factor(N, af, ipiv, work, lwork, &err);
    if (st == 0)
        st = lw_dense_lowrank_solve(N, af, ipiv, P, u, d, NRHS, bs, xs, lw, &err);
    double res = st == 0 ? lw_dense_lowrank_residual(N, ar, P, u, d, NRHS, xs, bs, NULL, lw)
                         : INFINITY;
    printf("near-singular A_r: Woodbury residual %.3g (status %d)\n", res, st);
    CHECK("near-singular A_r: the residual shows it (> 1e-9)", !(res <= 1e-9));

    /* an exactly singular A_r (a zero row and column) is refused by the factorisation */
    memset(ar, 0, sizeof ar);
    for (int r = 1; r < N; ++r)
        ar[r + N * r] = 1.0 + r;
    memcpy(af, ar, sizeof af);
    CHECK("singular A_r refused", lw_dense_real_sym_factor(N, af, ipiv, work, lwork, &err) ==
                                      LW_ESINGULAR);
    lw_free(work);
    lw_free(lw);
}

/* the largest |a - b| over every output of a hydro point, relative to each quantity's scale */
static double point_difference(const lw_hydro_point *a, const lw_hydro_point *b, double *mu_scale,
                               double *lambda_scale, double *force_scale)
{
    double dm = 0, dl = 0, df = 0, dr = 0;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            dm = fmax(dm, fabs(a->added_mass[i][j] - b->added_mass[i][j]));
            dl = fmax(dl, fabs(a->radiation_damping[i][j] - b->radiation_damping[i][j]));
        }
        df = fmax(df, cabs(a->exciting_force[i] - b->exciting_force[i]));
        *mu_scale = fmax(*mu_scale, fabs(a->added_mass[i][i]));
        *lambda_scale = fmax(*lambda_scale, fabs(a->radiation_damping[i][i]));
        *force_scale = fmax(*force_scale, cabs(a->exciting_force[i]));
    }
    dr = fmax(cabs(a->reflection - b->reflection), cabs(a->transmission - b->transmission));
    return fmax(fmax(dm / *mu_scale, dl / fmax(*lambda_scale, 1e-300)),
                fmax(df / *force_scale, dr));
}

static void test_plan(int threads)
{
    lw_error err;
    lw_error_clear(&err);
    const double h = 1.0;
    lw_water water = {h, 1000.0, 9.81};
    lw_mesh *mesh = NULL;
    lw_rect_mesh_params mp = {.breadth = 1.0, .draft = 0.25, .depth = h,
                              .radiation = LW_RADIATION_DTN};
    CHECK("mesh", lw_mesh_rectangle(&mesh, &mp, &err) == 0);
    if (!mesh)
        return;
    lw_fem_options opt = {.radiation = LW_RADIATION_DTN, .threads = threads};
    lw_hydro_plan *woodbury = NULL, *complex_lu = NULL;
    CHECK("Woodbury plan", lw_hydro_plan_create(&woodbury, mesh, &water, 0, 0, &opt, &err) == 0);
    opt.complex_factor = 1;
    CHECK("complex plan", lw_hydro_plan_create(&complex_lu, mesh, &water, 0, 0, &opt, &err) == 0);
    enum { NF = 40 };
    double omega[NF];
    for (int i = 0; i < NF; ++i) { /* kh = 0.1 .. 20, geometric */
        double kh = 0.1 * pow(200.0, i / (NF - 1.0));
        omega[i] = sqrt(water.gravity * kh / h * tanh(kh));
    }
    lw_hydro_point pw[NF], pc[NF];
    if (woodbury && complex_lu) {
        lw_fem_timing timing = {0};
        lw_hydro_sweep_options so = {.threads = threads, .timing = &timing};
        CHECK("Woodbury sweep", lw_hydro_sweep(woodbury, omega, NF, pw, &so, &err) == 0);
        so.timing = NULL;
        CHECK("complex sweep", lw_hydro_sweep(complex_lu, omega, NF, pc, &so, &err) == 0);
        double worst = 0, worst_res = 0, mu = 0, lambda = 0, force = 0;
        for (int i = 0; i < NF; ++i) {
            worst = fmax(worst, point_difference(&pc[i], &pw[i], &mu, &lambda, &force));
            worst_res = fmax(worst_res, pw[i].solver_residual);
        }
        printf("threads %d: Woodbury vs zsytrf, largest difference %.3g of the scale, largest "
               "residual %.3g\n", threads, worst, worst_res);
        CHECK_CLOSE("Woodbury = complex factorisation", worst, 0.0, 0.0, 1e-9);
        CHECK("Woodbury residuals <= 1e-10 (the engine's bound)", worst_res <= 1e-10);
        CHECK("no fallback on this mesh", timing.complex_fallbacks == 0);
        CHECK("every frequency solved", timing.frequencies == NF);
    }
    lw_hydro_plan_free(&woodbury);
    lw_hydro_plan_free(&complex_lu);
    lw_mesh_free(&mesh);
}

int main(void)
{
    test_dense();
    test_plan(1);
    test_plan(2);
    return lw_test_finish("dense_lowrank");
}
