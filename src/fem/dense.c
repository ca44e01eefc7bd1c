/* dense.c: LAPACKE wrappers for the complex symmetric kept system, and its real part with
 * the Woodbury update of the DtN condition's propagating modes (see dense.h). */
#include "dense.h"
#include "hydro_types.h" /* CMPLX for clang */

#include <math.h>
#include <string.h>

#include <cblas.h>
#include <lapacke.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "lapack_int must be int (LP64 LAPACK)");

int lw_dense_sym_lwork(int n)
{
    lapack_complex_double query = 0;
    lapack_int ipiv_dummy = 0;
    lapack_complex_double a_dummy = 0;
    lapack_int info = LAPACKE_zsytrf_work(LAPACK_COL_MAJOR, 'L', n, &a_dummy, n > 0 ? n : 1,
                                          &ipiv_dummy, &query, -1);
    int lw = info == 0 ? (int)creal(query) : 64 * n;
    return lw < n ? n : lw;
}

int lw_dense_sym_factor(int n, double complex *a, int *ipiv, double complex *work, int lwork,
                        lw_error *err)
{
    lapack_int info = LAPACKE_zsytrf_work(LAPACK_COL_MAJOR, 'L', n, a, n, ipiv, work, lwork);
    if (info > 0)
        return lw_fail(err, LW_ESINGULAR, "condensed FEM matrix (order %d) is singular: zsytrf "
                       "pivot %d is zero", n, (int)info);
    if (info < 0)
        return lw_fail(err, LW_ENUMERIC, "zsytrf: argument %d is invalid", (int)-info);
    return LW_OK;
}

int lw_dense_sym_solve(int n, const double complex *a, const int *ipiv, int n_rhs,
                       double complex *b, lw_error *err)
{
    lapack_int info = LAPACKE_zsytrs_work(LAPACK_COL_MAJOR, 'L', n, n_rhs, a, n, ipiv, b, n);
    if (info != 0)
        return lw_fail(err, LW_ENUMERIC, "zsytrs: info %d", (int)info);
    return LW_OK;
}

double lw_dense_sym_residual(int n, const double complex *a, int n_rhs, const double complex *x,
                             const double complex *b, double complex *scratch)
{
    const double complex one = 1.0, minus_one = -1.0;
    memcpy(scratch, b, (size_t)n * n_rhs * sizeof *scratch);
    cblas_zsymm(CblasColMajor, CblasLeft, CblasLower, n, n_rhs, &one, a, n, x, n, &minus_one,
                scratch, n);
    double worst = 0;
    for (int j = 0; j < n_rhs; ++j) {
        double rr = 0, bb = 0;
        for (int r = 0; r < n; ++r) {
            double complex v = scratch[(size_t)j * n + r], w = b[(size_t)j * n + r];
            rr += creal(v) * creal(v) + cimag(v) * cimag(v);
            bb += creal(w) * creal(w) + cimag(w) * cimag(w);
        }
        double res = bb > 0 ? sqrt(rr / bb) : 0.0;
        if (res > worst)
            worst = res;
    }
    return worst;
}

int lw_dense_real_sym_lwork(int n)
{
    double query = 0, a_dummy = 0;
    lapack_int ipiv_dummy = 0;
    lapack_int info = LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', n, &a_dummy, n > 0 ? n : 1,
                                          &ipiv_dummy, &query, -1);
    int lw = info == 0 ? (int)query : 64 * n;
    return lw < n ? n : lw;
}

int lw_dense_real_sym_factor(int n, double *a, int *ipiv, double *work, int lwork, lw_error *err)
{
    lapack_int info = LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', n, a, n, ipiv, work, lwork);
    if (info > 0)
        return lw_fail(err, LW_ESINGULAR, "real part of the condensed FEM matrix (order %d) is "
                       "singular: dsytrf pivot %d is zero", n, (int)info);
    if (info < 0)
        return lw_fail(err, LW_ENUMERIC, "dsytrf: argument %d is invalid", (int)-info);
    return LW_OK;
}

long lw_dense_lowrank_work_size(int n, int n_rhs, int p)
{
    /* solve: the 2 n_rhs columns and the p columns of Z; residual: A_r x */
    long solve = (long)n * (2 * n_rhs + p), residual = 2L * n * n_rhs;
    return solve > residual ? solve : residual;
}

static int column_is_zero(size_t n, const double *v)
{
    for (size_t r = 0; r < n; ++r)
        if (v[r] != 0.0)
            return 0;
    return 1;
}

int lw_dense_lowrank_solve(int n, const double *af, const int *ipiv, int p, const double *u,
                           const double *d, int n_rhs, const double *b, double *x, double *work,
                           lw_error *err)
{
    if (p < 0 || p > LW_DENSE_LOWRANK_MAX)
        return lw_fail(err, LW_EINVAL, "lw_dense_lowrank_solve: rank %d (must be 0 .. %d)", p,
                       LW_DENSE_LOWRANK_MAX);
    const size_t nn = (size_t)n;
    const int m = 2 * n_rhs;
    /* y = A_r^{-1} b for the non-zero columns (real loads have a zero imaginary column),
     * Z = A_r^{-1} U: one real solve for all of them, packed in work */
    int map[64]; /* packed column of each column of b, -1 when zero */
    if (m > 64)
        return lw_fail(err, LW_EINVAL, "lw_dense_lowrank_solve: %d right-hand sides (at most 32)",
                       n_rhs);
    int packed = 0;
    for (int j = 0; j < m; ++j) {
        if (column_is_zero(nn, b + nn * j)) {
            map[j] = -1;
            continue;
        }
        memcpy(work + nn * packed, b + nn * j, nn * sizeof *work);
        map[j] = packed++;
    }
    double *z = work + nn * packed;
    memcpy(z, u, nn * p * sizeof *z);
    lapack_int info = LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'L', n, packed + p, af, n, ipiv,
                                          work, n);
    if (info != 0)
        return lw_fail(err, LW_ENUMERIC, "dsytrs: info %d", (int)info);
    /* capacitance C = diag(1/(i d)) + U^T Z (p x p, complex symmetric), LU with partial
     * pivoting in place */
    double complex c[LW_DENSE_LOWRANK_MAX * LW_DENSE_LOWRANK_MAX];
    int piv[LW_DENSE_LOWRANK_MAX];
    for (int a = 0; a < p; ++a)
        for (int e = 0; e < p; ++e)
            c[a + p * e] = cblas_ddot(n, u + nn * a, 1, z + nn * e, 1) +
                           (a == e ? -I / d[a] : 0.0);
    for (int col = 0; col < p; ++col) {
        int best = col;
        for (int r = col + 1; r < p; ++r)
            if (cabs(c[r + p * col]) > cabs(c[best + p * col]))
                best = r;
        piv[col] = best;
        if (best != col)
            for (int e = 0; e < p; ++e) {
                double complex t = c[col + p * e];
                c[col + p * e] = c[best + p * e];
                c[best + p * e] = t;
            }
        double complex pv = c[col + p * col];
        if (!(cabs(pv) > 0) || !isfinite(cabs(pv)))
            return lw_fail(err, LW_ESINGULAR, "Woodbury capacitance matrix (order %d) is "
                           "singular", p);
        for (int r = col + 1; r < p; ++r) {
            double complex f = c[r + p * col] / pv;
            c[r + p * col] = f;
            for (int e = col + 1; e < p; ++e)
                c[r + p * e] -= f * c[col + p * e];
        }
    }
    for (int j = 0; j < n_rhs; ++j) {
        const double *yr = map[j] < 0 ? NULL : work + nn * map[j];
        const double *yi = map[n_rhs + j] < 0 ? NULL : work + nn * map[n_rhs + j];
        double *xr = x + nn * j, *xi = x + nn * (n_rhs + j);
        double complex s[LW_DENSE_LOWRANK_MAX];
        for (int a = 0; a < p; ++a)
            s[a] = CMPLX(yr ? cblas_ddot(n, u + nn * a, 1, yr, 1) : 0.0,
                         yi ? cblas_ddot(n, u + nn * a, 1, yi, 1) : 0.0);
        for (int a = 0; a < p; ++a) { /* s = C^{-1} (U^T y) */
            if (piv[a] != a) {
                double complex t = s[a];
                s[a] = s[piv[a]];
                s[piv[a]] = t;
            }
            for (int r = a + 1; r < p; ++r)
                s[r] -= c[r + p * a] * s[a];
        }
        for (int a = p - 1; a >= 0; --a) {
            for (int e = a + 1; e < p; ++e)
                s[a] -= c[a + p * e] * s[e];
            s[a] /= c[a + p * a];
        }
        /* x = y - Z s */
        if (yr)
            memcpy(xr, yr, nn * sizeof *xr);
        else
            memset(xr, 0, nn * sizeof *xr);
        if (yi)
            memcpy(xi, yi, nn * sizeof *xi);
        else
            memset(xi, 0, nn * sizeof *xi);
        for (int a = 0; a < p; ++a) {
            cblas_daxpy(n, -creal(s[a]), z + nn * a, 1, xr, 1);
            cblas_daxpy(n, -cimag(s[a]), z + nn * a, 1, xi, 1);
        }
    }
    return LW_OK;
}

double lw_dense_lowrank_residual(int n, const double *a, int p, const double *u,
                                 const double *d, int n_rhs, const double *x, const double *b,
                                 double *r_out, double *work)
{
    const size_t nn = (size_t)n;
    const int m = 2 * n_rhs; /* Re x_j, then Im x_j */
    double *ax = work;
    /* a is the whole symmetric matrix: dgemm reads it as it is stored, without the
     * triangle-to-full packing dsymm does on each call */
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, m, n, 1.0, a, n, x, n, 0.0, ax, n);
    double worst = 0;
    for (int j = 0; j < n_rhs; ++j) {
        const double *xr = x + nn * j, *xi = x + nn * (n_rhs + j);
        double *axr = ax + nn * j, *axi = ax + nn * (n_rhs + j);
        /* A x = A_r x + i sum_e d_e u_e (u_e^T x) */
        for (int e = 0; e < p; ++e) {
            double tr = cblas_ddot(n, u + nn * e, 1, xr, 1), ti = cblas_ddot(n, u + nn * e, 1, xi, 1);
            cblas_daxpy(n, -d[e] * ti, u + nn * e, 1, axr, 1);
            cblas_daxpy(n, d[e] * tr, u + nn * e, 1, axi, 1);
        }
        const double *br = b + nn * j, *bi = b + nn * (n_rhs + j);
        double rr = 0, bb = 0;
        for (size_t r = 0; r < nn; ++r) {
            double vr = br[r] - axr[r], vi = bi[r] - axi[r];
            if (r_out) {
                r_out[nn * j + r] = vr;
                r_out[nn * (n_rhs + j) + r] = vi;
            }
            rr += vr * vr + vi * vi;
            bb += br[r] * br[r] + bi[r] * bi[r];
        }
        double res = bb > 0 ? sqrt(rr / bb) : 0.0;
        if (res > worst)
            worst = res;
    }
    return worst;
}

void lw_dense_real_gemm(int transpose_a, int m, int n, int k, double alpha, const double *a,
                        int lda, const double *b, int ldb, double beta, double *c, int ldc)
{
    cblas_dgemm(CblasColMajor, transpose_a ? CblasTrans : CblasNoTrans, CblasNoTrans, m, n, k,
                alpha, a, lda, b, ldb, beta, c, ldc);
}

void lw_dense_single_threaded_blas(void)
{
    openblas_set_num_threads(1);
}
