/* dense.h: the dense complex symmetric (not Hermitian) factorisation of the condensed
 * FEM system: LAPACK zsytrf (Bunch-Kaufman, lower triangle) and zsytrs, through the
 * LAPACKE *_work interface so that no memory is allocated per call. */
#ifndef LW_DENSE_H
#define LW_DENSE_H

#include "hydro_fem.h" /* lw_dense_single_threaded_blas (dense.c) is declared there: public */
#include <complex.h>

#include "lw_error.h"

/* Workspace length zsytrf wants for order n (a workspace query, done once). */
int lw_dense_sym_lwork(int n);

/* Factorise the n x n column-major matrix a in place (lower triangle used).
 * LW_ESINGULAR when a diagonal block is exactly singular. */
int lw_dense_sym_factor(int n, double complex *a, int *ipiv, double complex *work, int lwork,
                        lw_error *err);

/* Solve with n_rhs right-hand sides b (n x n_rhs column-major), overwritten by x. */
int lw_dense_sym_solve(int n, const double complex *a, const int *ipiv, int n_rhs,
                       double complex *b, lw_error *err);

/* max over the columns of ||A x - b|| / ||b|| for the symmetric n x n matrix a (lower
 * triangle read, not factorised), x and b n x n_rhs; scratch holds n * n_rhs values. */
double lw_dense_sym_residual(int n, const double complex *a, int n_rhs, const double complex *x,
                             const double complex *b, double complex *scratch);

/* The real symmetric part of the kept system (the DtN condition makes the kept matrix
 * A = A_r + i U diag(d) U^T with A_r real and U one propagating-mode column per radiation
 * side): dsytrf/dsytrs, half the storage and a quarter of the arithmetic of zsytrf. */
int lw_dense_real_sym_lwork(int n);
int lw_dense_real_sym_factor(int n, double *a, int *ipiv, double *work, int lwork, lw_error *err);

/* Largest rank p of the imaginary update the Woodbury solve below takes. */
#define LW_DENSE_LOWRANK_MAX 4

/* Real workspace (doubles) lw_dense_lowrank_solve and lw_dense_lowrank_residual need. */
long lw_dense_lowrank_work_size(int n, int n_rhs, int p);

/* Solve (A_r + i U diag(d) U^T) x = b for n_rhs complex columns by the Woodbury identity
 * (Golub & Van Loan, Matrix Computations, 4th ed., eq. 2.1.4): x = y - Z C^{-1} U^T y with
 * y = A_r^{-1} b, Z = A_r^{-1} U, C = diag(1/(i d)) + U^T Z, with the factors af, ipiv of
 * A_r from lw_dense_real_sym_factor; U is real n x p (column-major), p <=
 * LW_DENSE_LOWRANK_MAX, d real and non-zero.  b and x are split: n x 2 n_rhs real,
 * columns 0 .. n_rhs - 1 the real parts, n_rhs .. 2 n_rhs - 1 the imaginary parts (a zero
 * column is not solved for); n_rhs <= 32; x may not alias b.  LW_ESINGULAR when C is
 * singular.  Its accuracy depends on the conditioning of A_r, not only that of A: the
 * caller checks the residual (lw_dense_lowrank_residual). */
int lw_dense_lowrank_solve(int n, const double *af, const int *ipiv, int p, const double *u,
                           const double *d, int n_rhs, const double *b, double *x, double *work,
                           lw_error *err);

/* max over the columns of ||A x - b|| / ||b|| for A = A_r + i U diag(d) U^T, a the
 * unfactorised A_r stored whole (both triangles); the same measure as
 * lw_dense_sym_residual; x, b split as above.  r (split, or NULL) receives b - A x, for a
 * step of iterative refinement. */
double lw_dense_lowrank_residual(int n, const double *a, int p, const double *u,
                                 const double *d, int n_rhs, const double *x, const double *b,
                                 double *r, double *work);

/* C = alpha op(A) B + beta C (cblas_dgemm, column-major; op(A) = A or A^T, m x k). */
void lw_dense_real_gemm(int transpose_a, int m, int n, int k, double alpha, const double *a,
                        int lda, const double *b, int ldb, double beta, double *c, int ldc);


#endif
