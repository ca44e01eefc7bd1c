/* splu.c: the only file that includes umfpack.h (see splu.h).  UMFPACK status
 * (0 ok, < 0 error, > 0 warning) is mapped to lw statuses with a message. */
#include "splu.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

#include <umfpack.h>

#include "lw_alloc.h"

_Static_assert(sizeof(long) == sizeof(SuiteSparse_long), "pattern indices must be SuiteSparse_long");
_Static_assert(sizeof(double complex) == 2 * sizeof(double), "packed complex layout");

struct lw_splu_symbolic {
    long n;
    const long *col_ptr, *row_idx;
    void *symbolic;
    double control[UMFPACK_CONTROL];
};

struct lw_splu_numeric {
    const lw_splu_symbolic *sym;
    void *numeric;
    double info[UMFPACK_INFO];
    SuiteSparse_long *wi; /* n */
    double *w;            /* 10 n (complex, with iterative refinement) */
    double *ax;           /* n complex: A x scratch for the residual */
};

/* SuiteSparse's allocations (UMFPACK's symbolic and numeric objects and work arrays) go
 * through leeward's allocator, so the allocation-failure sweep reaches them too
 * (tests/cli/test_alloc_failure.c).  SuiteSparse_config is process-wide and must be set
 * before any SuiteSparse call runs on another thread: once, from every entry point that
 * leads to UMFPACK (the plan's set-up runs them before any sweep thread exists). */
static void route_allocations(void)
{
    SuiteSparse_config.malloc_func = lw_malloc;
    SuiteSparse_config.calloc_func = lw_calloc;
    SuiteSparse_config.realloc_func = lw_realloc;
    SuiteSparse_config.free_func = lw_free;
}

static pthread_once_t route_once = PTHREAD_ONCE_INIT;

static void use_lw_alloc(void) { pthread_once(&route_once, route_allocations); }

static int map_status(long status, const char *what, lw_error *err)
{
    if (status == UMFPACK_OK)
        return LW_OK;
    switch (status) {
    case UMFPACK_WARNING_singular_matrix:
        return lw_fail(err, LW_ESINGULAR, "%s: the FEM matrix is singular (UMFPACK status %ld): "
                       "is the frequency at an eigenvalue of the closed basin?", what, status);
    case UMFPACK_ERROR_out_of_memory:
        return lw_fail(err, LW_ENOMEM, "%s: UMFPACK out of memory", what);
    default:
        return lw_fail(err, LW_ENUMERIC, "%s: UMFPACK status %ld", what, status);
    }
}

int lw_splu_analyze(lw_splu_symbolic **symbolic, long n, const long *col_ptr, const long *row_idx,
                    lw_error *err)
{
    if (!symbolic || n < 1 || !col_ptr || !row_idx)
        return lw_fail(err, LW_EINVAL, "lw_splu_analyze: bad argument (n = %ld)", n);
    *symbolic = NULL;
    use_lw_alloc();
    lw_splu_symbolic *s = lw_calloc(1, sizeof *s);
    if (!s)
        return lw_fail(err, LW_ENOMEM, "sparse LU: out of memory");
    s->n = n;
    s->col_ptr = col_ptr;
    s->row_idx = row_idx;
    umfpack_zl_defaults(s->control);
    s->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    s->control[UMFPACK_IRSTEP] = 0; /* the residual is measured instead (see lw_splu_residual) */
    double info[UMFPACK_INFO];
    long status = umfpack_zl_symbolic(n, n, col_ptr, row_idx, NULL, NULL, &s->symbolic, s->control,
                                      info);
    if (status != UMFPACK_OK) {
        lw_splu_symbolic_free(&s);
        return map_status(status, "symbolic analysis", err);
    }
    *symbolic = s;
    return LW_OK;
}

void lw_splu_symbolic_free(lw_splu_symbolic **symbolic)
{
    if (!symbolic || !*symbolic)
        return;
    if ((*symbolic)->symbolic)
        umfpack_zl_free_symbolic(&(*symbolic)->symbolic);
    lw_free(*symbolic);
    *symbolic = NULL;
}

int lw_splu_numeric_create(lw_splu_numeric **numeric, const lw_splu_symbolic *sym, lw_error *err)
{
    if (!numeric || !sym)
        return lw_fail(err, LW_EINVAL, "lw_splu_numeric_create: NULL argument");
    *numeric = NULL;
    lw_splu_numeric *h = lw_calloc(1, sizeof *h);
    if (!h)
        return lw_fail(err, LW_ENOMEM, "sparse LU: out of memory");
    h->sym = sym;
    h->wi = lw_malloc((size_t)sym->n * sizeof *h->wi);
    h->w = lw_malloc(10 * (size_t)sym->n * sizeof *h->w);
    h->ax = lw_malloc(2 * (size_t)sym->n * sizeof *h->ax);
    if (!h->wi || !h->w || !h->ax) {
        lw_splu_numeric_free(&h);
        return lw_fail(err, LW_ENOMEM, "sparse LU workspace (n = %ld): out of memory", sym->n);
    }
    *numeric = h;
    return LW_OK;
}

void lw_splu_numeric_free(lw_splu_numeric **numeric)
{
    if (!numeric || !*numeric)
        return;
    lw_splu_numeric *h = *numeric;
    if (h->numeric)
        umfpack_zl_free_numeric(&h->numeric);
    lw_free(h->wi);
    lw_free(h->w);
    lw_free(h->ax);
    lw_free(h);
    *numeric = NULL;
}

int lw_splu_factor(lw_splu_numeric *h, const double complex *values, lw_error *err)
{
    if (h->numeric)
        umfpack_zl_free_numeric(&h->numeric);
    const lw_splu_symbolic *s = h->sym;
    long status = umfpack_zl_numeric(s->col_ptr, s->row_idx, (const double *)values, NULL,
                                     s->symbolic, &h->numeric, s->control, h->info);
    if (status != UMFPACK_OK) {
        if (h->numeric)
            umfpack_zl_free_numeric(&h->numeric);
        h->numeric = NULL;
        return map_status(status, "numeric factorisation", err);
    }
    return LW_OK;
}

int lw_splu_solve(lw_splu_numeric *h, const double complex *values, double complex *x,
                  const double complex *b, lw_error *err)
{
    if (!h->numeric)
        return lw_fail(err, LW_EINVAL, "sparse LU solve: no factorisation");
    const lw_splu_symbolic *s = h->sym;
    double info[UMFPACK_INFO];
    long status = umfpack_zl_wsolve(UMFPACK_A, s->col_ptr, s->row_idx, (const double *)values, NULL,
                                    (double *)x, NULL, (const double *)b, NULL, h->numeric,
                                    s->control, info, h->wi, h->w);
    return map_status(status, "solve", err);
}

int lw_splu_solve_work(const lw_splu_numeric *h, const double complex *values, double complex *x,
                       const double complex *b, long *wi, double *w, lw_error *err)
{
    if (!h->numeric)
        return lw_fail(err, LW_EINVAL, "sparse LU solve: no factorisation");
    _Static_assert(sizeof(SuiteSparse_long) == sizeof(long), "UMFPACK's long is long");
    const lw_splu_symbolic *s = h->sym;
    double info[UMFPACK_INFO];
    long status = umfpack_zl_wsolve(UMFPACK_A, s->col_ptr, s->row_idx, (const double *)values, NULL,
                                    (double *)x, NULL, (const double *)b, NULL, h->numeric,
                                    s->control, info, (SuiteSparse_long *)wi, w);
    return map_status(status, "solve", err);
}

double lw_splu_flops(const lw_splu_numeric *h)
{
    return h->info[UMFPACK_FLOPS];
}

double lw_splu_lu_nnz(const lw_splu_numeric *h)
{
    return h->info[UMFPACK_LNZ] + h->info[UMFPACK_UNZ];
}

double lw_splu_residual(const lw_splu_numeric *h, const double complex *values,
                        const double complex *x, const double complex *b)
{
    const lw_splu_symbolic *s = h->sym;
    double complex *ax = (double complex *)h->ax;
    memset(ax, 0, (size_t)s->n * sizeof *ax);
    for (long c = 0; c < s->n; ++c) {
        double complex xc = x[c];
        for (long p = s->col_ptr[c]; p < s->col_ptr[c + 1]; ++p)
            ax[s->row_idx[p]] += values[p] * xc;
    }
    double rr = 0, bb = 0;
    for (long i = 0; i < s->n; ++i) {
        double complex r = ax[i] - b[i];
        rr += creal(r) * creal(r) + cimag(r) * cimag(r);
        bb += creal(b[i]) * creal(b[i]) + cimag(b[i]) * cimag(b[i]);
    }
    return bb > 0 ? sqrt(rr / bb) : 0.0;
}

struct lw_splu_real {
    long n;
    const long *col_ptr, *row_idx;
    const double *values;
    void *symbolic, *numeric;
    double control[UMFPACK_CONTROL];
};

void lw_splu_real_free(lw_splu_real **lu)
{
    if (!lu || !*lu)
        return;
    if ((*lu)->numeric)
        umfpack_dl_free_numeric(&(*lu)->numeric);
    if ((*lu)->symbolic)
        umfpack_dl_free_symbolic(&(*lu)->symbolic);
    lw_free(*lu);
    *lu = NULL;
}

int lw_splu_real_factor(lw_splu_real **out, long n, const long *col_ptr, const long *row_idx,
                        const double *values, lw_error *err)
{
    if (!out || n < 1 || !col_ptr || !row_idx || !values)
        return lw_fail(err, LW_EINVAL, "lw_splu_real_factor: bad argument (n = %ld)", n);
    *out = NULL;
    use_lw_alloc();
    lw_splu_real *h = lw_calloc(1, sizeof *h);
    if (!h)
        return lw_fail(err, LW_ENOMEM, "sparse LU: out of memory");
    h->n = n;
    h->col_ptr = col_ptr;
    h->row_idx = row_idx;
    h->values = values;
    umfpack_dl_defaults(h->control); /* the settings of lw_splu_analyze */
    h->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    h->control[UMFPACK_IRSTEP] = 0;
    double info[UMFPACK_INFO];
    long status = umfpack_dl_symbolic(n, n, col_ptr, row_idx, values, &h->symbolic, h->control,
                                      info);
    if (status == UMFPACK_OK)
        status = umfpack_dl_numeric(col_ptr, row_idx, values, h->symbolic, &h->numeric,
                                    h->control, info);
    if (status != UMFPACK_OK) {
        lw_splu_real_free(&h);
        return map_status(status, "real factorisation", err);
    }
    *out = h;
    return LW_OK;
}

int lw_splu_real_solve_work(const lw_splu_real *h, double *x, const double *b, long *wi,
                            double *w, lw_error *err)
{
    double info[UMFPACK_INFO];
    long status = umfpack_dl_wsolve(UMFPACK_A, h->col_ptr, h->row_idx, h->values, x, b,
                                    h->numeric, h->control, info, (SuiteSparse_long *)wi, w);
    return map_status(status, "solve", err);
}
