/* condense.c: Schur complement of the interior of the Laplacian (see condense.h).
 * S is built column by column: for each kept node b, solve K_II x = K_Ib (one sparse
 * solve with the factors of K_II) and subtract K_BI x from K_Bb.  Done once per plan.
 * K_II is symmetric positive definite (the Laplacian's stiffness with the kept nodes
 * removed): CHOLMOD's supernodal Cholesky factorisation solves the columns in blocks of
 * CONDENSE_BLOCK with dense (BLAS-3) kernels; UMFPACK's LU, one column at a time, is the
 * fallback if CHOLMOD finds it not positive definite (never seen; kept so that a mesh the
 * Cholesky refuses still runs). */
#include "condense.h"

#include <pthread.h>
#include <string.h>

#include <cholmod.h>

#include "lw_alloc.h"
#include "splu.h"

#define CONDENSE_MAX_THREADS 64
/* columns solved together with the Cholesky factors: fixed, so that each column's value does
 * not depend on the number of threads (the block kernels' rounding depends on the block) */
#define CONDENSE_BLOCK 16

typedef struct condense_job {
    lw_condensed *c;
    const lw_fem_system *sys;
    const int *interior_index;
    const lw_splu_real *num;
    cholmod_factor *chol; /* the Cholesky factors (num unused), or NULL */
    int ni;
    long total, next, done;
    lw_progress_fn progress;
    void *progress_user;
    pthread_mutex_t lock;
    int status;
    lw_error err;
} condense_job;

typedef struct condense_worker_arg {
    condense_job *job;
    int main_thread; /* reports the progress */
} condense_worker_arg;

/* Column item of the condensation: item < n_kept is kept column kb (S[:, kb] -= K_BI x with
 * K_II x = K_Ib), else the body response pb = item - n_kept (Y e_p, its rows on the body and
 * H[:, pb] = K_BI Y e_p).  item_rhs writes its right-hand side (0 when it is zero: nothing to
 * do), item_apply uses the solution x; each writes only that item's column. */
static int item_rhs(const condense_job *job, long item, double *rhs)
{
    const lw_condensed *c = job->c;
    const lw_pattern *pat = job->sys->pattern;
    const double *stiffness = job->sys->stiffness;
    const int *interior_index = job->interior_index;
    const int nk = c->n_kept;
    memset(rhs, 0, (size_t)job->ni * sizeof *rhs);
    if (item < nk) {
        long col = c->kept_nodes[item];
        int any = 0;
        for (long p = pat->col_ptr[col]; p < pat->col_ptr[col + 1]; ++p) {
            int ir = interior_index[pat->row_idx[p]];
            if (ir >= 0) {
                rhs[ir] = stiffness[p];
                any = 1;
            }
        }
        return any;
    }
    /* body responses: Y e_p = K_II^{-1} e_p for each interior body node p */
    rhs[interior_index[c->body_nodes[item - nk]]] = 1.0;
    return 1;
}

static void item_apply(const condense_job *job, long item, const double *x)
{
    lw_condensed *c = job->c;
    const lw_pattern *pat = job->sys->pattern;
    const double *stiffness = job->sys->stiffness;
    const int *interior_index = job->interior_index;
    const long n = pat->n;
    const int nk = c->n_kept;
    if (item < nk) {
        /* S[:, kb] -= K_BI x, with K_BI[r, i] read from column i (K1 is symmetric) */
        double *scol = c->schur + (size_t)nk * item;
        for (long gi = 0; gi < n; ++gi) {
            int ii = interior_index[gi];
            if (ii < 0)
                continue;
            double xi = x[ii];
            if (xi == 0.0)
                continue;
            for (long p = pat->col_ptr[gi]; p < pat->col_ptr[gi + 1]; ++p) {
                int kr = c->kept_index[pat->row_idx[p]];
                if (kr >= 0)
                    scol[kr] -= stiffness[p] * xi;
            }
        }
        return;
    }
    int pb = (int)(item - nk);
    for (int q = 0; q < c->n_body; ++q)
        c->Yb[q + (size_t)c->n_body * pb] = x[interior_index[c->body_nodes[q]]];
    double *hcol = c->H + (size_t)nk * pb;
    for (long gi = 0; gi < n; ++gi) {
        int ii = interior_index[gi];
        if (ii < 0 || x[ii] == 0.0)
            continue;
        for (long p = pat->col_ptr[gi]; p < pat->col_ptr[gi + 1]; ++p) {
            int kr = c->kept_index[pat->row_idx[p]];
            if (kr >= 0)
                hcol[kr] += stiffness[p] * x[ii];
        }
    }
}

/* One item with UMFPACK's factors. */
static int condense_item(const condense_job *job, long item, double *rhs, double *x, long *wi,
                         double *w, lw_error *err)
{
    if (!item_rhs(job, item, rhs))
        return LW_OK;
    LW_TRY(lw_splu_real_solve_work(job->num, x, rhs, wi, w, err));
    item_apply(job, item, x);
    return LW_OK;
}

/* Items first .. first + count - 1 with the Cholesky factors, one block solve; rhs holds
 * ni x CONDENSE_BLOCK values; cm is this thread's CHOLMOD workspace. */
static int condense_block(const condense_job *job, long first, int count, double *rhs,
                          cholmod_common *cm, lw_error *err)
{
    const size_t ni = (size_t)job->ni;
    for (int j = 0; j < count; ++j)
        item_rhs(job, first + j, rhs + ni * j);
    cholmod_dense b = {.nrow = ni, .ncol = (size_t)count, .nzmax = ni * (size_t)count, .d = ni,
                       .x = rhs, .z = NULL, .xtype = CHOLMOD_REAL, .dtype = CHOLMOD_DOUBLE};
    cholmod_dense *x = cholmod_l_solve(CHOLMOD_A, job->chol, &b, cm);
    if (!x || cm->status < CHOLMOD_OK) {
        if (x)
            cholmod_l_free_dense(&x, cm);
        if (cm->status == CHOLMOD_OUT_OF_MEMORY)
            return lw_fail(err, LW_ENOMEM, "condensation: out of memory (CHOLMOD solve, %zu "
                           "interior nodes)", ni);
        return lw_fail(err, LW_ENUMERIC, "condensation: CHOLMOD solve failed (status %d)",
                       cm->status);
    }
    for (int j = 0; j < count; ++j)
        item_apply(job, first + j, (const double *)x->x + ni * j);
    cholmod_l_free_dense(&x, cm);
    return LW_OK;
}

static void *condense_worker(void *arg_)
{
    condense_worker_arg *arg = arg_;
    condense_job *job = arg->job;
    size_t ni = (size_t)job->ni;
    const int block = job->chol ? CONDENSE_BLOCK : 1;
    double *rhs = lw_malloc(ni * block * sizeof *rhs), *x = NULL, *w = NULL;
    long *wi = NULL;
    cholmod_common cm;
    if (job->chol) {
        cholmod_l_start(&cm);
        cm.print = 0;
    } else {
        x = lw_malloc(ni * sizeof *x);
        wi = lw_malloc(ni * sizeof *wi);
        w = lw_malloc(5 * ni * sizeof *w);
    }
    lw_error err;
    lw_error_clear(&err);
    int status = (!rhs || (!job->chol && (!x || !wi || !w)))
                     ? lw_fail(&err, LW_ENOMEM, "condensation: out of memory (%zu nodes)", ni)
                     : LW_OK;
    /* about 100 reports over the columns and body responses */
    long step = job->total / 100 + 1;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        if (status < 0 && job->status == 0) {
            job->status = status;
            job->err = err;
        }
        /* items in fixed blocks: block k is items k*block .. (k+1)*block - 1 */
        long item = job->status < 0 ? job->total : job->next;
        if (item < job->total)
            job->next += block;
        long done = job->done;
        pthread_mutex_unlock(&job->lock);
        if (item >= job->total)
            break;
        int count = job->total - item < block ? (int)(job->total - item) : block;
        if (arg->main_thread && job->progress && item / step != (item + count) / step)
            job->progress(job->progress_user, done, job->total);
        status = job->chol ? condense_block(job, item, count, rhs, &cm, &err)
                           : condense_item(job, item, rhs, x, wi, w, &err);
        pthread_mutex_lock(&job->lock);
        job->done += count;
        if (status < 0 && job->status == 0) {
            job->status = status;
            job->err = err;
        }
        pthread_mutex_unlock(&job->lock);
    }
    if (job->chol)
        cholmod_l_finish(&cm);
    lw_free(rhs);
    lw_free(x);
    lw_free(wi);
    lw_free(w);
    return NULL;
}

/* The Cholesky factors of the interior matrix (CSC, both triangles stored), or NULL when
 * CHOLMOD cannot factorise it: not positive definite (the caller uses UMFPACK then) or out
 * of memory (cm->status CHOLMOD_OUT_OF_MEMORY: the caller fails with LW_ENOMEM).  cm is started by the caller. */
static cholmod_factor *cholesky(long ni, long *ptr, long *row, double *val, cholmod_common *cm)
{
    cm->print = 0;
    cm->nmethods = 1; /* AMD, as UMFPACK's symmetric strategy: no METIS trials */
    cm->method[0].ordering = CHOLMOD_AMD;
    cm->postorder = 1;
    cm->supernodal = CHOLMOD_SUPERNODAL;
    int sorted = 1;
    for (long c = 0; c < ni && sorted; ++c)
        for (long q = ptr[c] + 1; q < ptr[c + 1]; ++q)
            if (row[q] <= row[q - 1])
                sorted = 0;
    cholmod_sparse a = {.nrow = (size_t)ni, .ncol = (size_t)ni, .nzmax = (size_t)ptr[ni],
                        .p = ptr, .i = row, .x = val, .stype = -1, .itype = CHOLMOD_LONG,
                        .xtype = CHOLMOD_REAL, .dtype = CHOLMOD_DOUBLE, .sorted = sorted,
                        .packed = 1};
    cholmod_factor *l = cholmod_l_analyze(&a, cm);
    if (!l)
        return NULL;
    if (!cholmod_l_factorize(&a, l, cm) || cm->status != CHOLMOD_OK || l->minor != (size_t)ni) {
        cholmod_l_free_factor(&l, cm);
        return NULL;
    }
    return l;
}

void lw_condensed_free(lw_condensed **cond)
{
    if (!cond || !*cond)
        return;
    lw_condensed *c = *cond;
    lw_free(c->kept_nodes);
    lw_free(c->kept_index);
    lw_free(c->schur);
    lw_free(c->fs_pos);
    lw_free(c->fs_val);
    lw_free(c->rad_pos);
    lw_free(c->rad_val);
    lw_free(c->side_pos[0]);
    lw_free(c->side_pos[1]);
    lw_free(c->body_nodes);
    lw_free(c->H);
    lw_free(c->Yb);
    lw_free(c);
    *cond = NULL;
}

int lw_condensed_create(lw_condensed **cond, const lw_fem_system *sys, lw_error *err)
{
    return lw_condensed_create_threads(cond, sys, 1, NULL, NULL, err);
}

int lw_condensed_create_progress(lw_condensed **cond, const lw_fem_system *sys,
                                 lw_progress_fn progress, void *progress_user, lw_error *err)
{
    return lw_condensed_create_threads(cond, sys, 1, progress, progress_user, err);
}

static int condensed_create(lw_condensed **cond, const lw_fem_system *sys, int threads,
                            int use_lu, lw_progress_fn progress, void *progress_user,
                            lw_error *err);

int lw_condensed_create_threads(lw_condensed **cond, const lw_fem_system *sys, int threads,
                                lw_progress_fn progress, void *progress_user, lw_error *err)
{
    return condensed_create(cond, sys, threads, 0, progress, progress_user, err);
}

int lw_condensed_create_lu(lw_condensed **cond, const lw_fem_system *sys, int threads,
                           lw_error *err)
{
    return condensed_create(cond, sys, threads, 1, NULL, NULL, err);
}

static int condensed_create(lw_condensed **cond, const lw_fem_system *sys, int threads,
                            int use_lu, lw_progress_fn progress, void *progress_user,
                            lw_error *err)
{
    if (!cond || !sys)
        return lw_fail(err, LW_EINVAL, "lw_condensed_create: NULL argument");
    *cond = NULL;
    const lw_mesh *m = sys->mesh;
    const lw_pattern *pat = sys->pattern;
    const long n = pat->n;
    int status = LW_OK;
    int *interior_index = NULL;
    long *ii_ptr = NULL, *ii_row = NULL;
    double *ii_val = NULL;
    lw_splu_real *num = NULL;
    cholmod_common cm;
    cholmod_l_start(&cm);
    cholmod_factor *chol = NULL;
    lw_condensed *c = lw_calloc(1, sizeof *c);
    if (!c)
        return lw_fail(err, LW_ENOMEM, "condensation: out of memory");
    c->kept_index = lw_malloc((size_t)n * sizeof *c->kept_index);
    interior_index = lw_malloc((size_t)n * sizeof *interior_index);
    c->kept_nodes = lw_malloc((size_t)n * sizeof *c->kept_nodes);
    if (!c->kept_index || !interior_index || !c->kept_nodes)
        goto nomem;
    for (long i = 0; i < n; ++i)
        c->kept_index[i] = -1;
    for (int k = 0; k < m->n_edges; ++k)
        if (m->edge_tag[k] != LW_BND_BODY && m->edge_tag[k] != LW_BND_BED)
            for (int a = 0; a < 3; ++a)
                c->kept_index[m->edge_nodes[3 * k + a]] = 0; /* free surface, radiation */
    int nk = 0, ni = 0;
    for (long i = 0; i < n; ++i) {
        if (c->kept_index[i] == 0) {
            c->kept_nodes[nk] = (int)i;
            c->kept_index[i] = nk++;
            interior_index[i] = -1;
        } else {
            interior_index[i] = ni++;
        }
    }
    c->n_kept = nk;
    c->n_interior = ni;
    c->body_nodes = lw_malloc((size_t)n * sizeof *c->body_nodes);
    if (!c->body_nodes)
        goto nomem;
    {
        /* interior body nodes, each once (interior_index < 0 marks kept nodes) */
        unsigned char *seen = lw_calloc((size_t)n, 1);
        if (!seen)
            goto nomem;
        for (int k = 0; k < m->n_edges; ++k)
            if (m->edge_tag[k] == LW_BND_BODY)
                for (int a = 0; a < 3; ++a) {
                    int g = m->edge_nodes[3 * k + a];
                    if (interior_index[g] >= 0 && !seen[g]) {
                        seen[g] = 1;
                        c->body_nodes[c->n_body++] = g;
                    }
                }
        lw_free(seen);
    }
    c->H = lw_calloc((size_t)nk * (c->n_body ? c->n_body : 1), sizeof *c->H);
    c->Yb = lw_calloc((size_t)(c->n_body ? c->n_body : 1) * (c->n_body ? c->n_body : 1), sizeof *c->Yb);
    if (!c->H || !c->Yb)
        goto nomem;
    c->schur = lw_calloc((size_t)nk * nk, sizeof *c->schur);
    if (!c->schur)
        goto nomem;
    /* K_BB */
    for (int kb = 0; kb < nk; ++kb) {
        long col = c->kept_nodes[kb];
        for (long p = pat->col_ptr[col]; p < pat->col_ptr[col + 1]; ++p) {
            int kr = c->kept_index[pat->row_idx[p]];
            if (kr >= 0)
                c->schur[kr + (size_t)nk * kb] += sys->stiffness[p];
        }
    }
    if (ni > 0) {
        /* K_II in CSC (interior numbering), real (factorised with UMFPACK's real routines) */
        long nnz_ii = 0;
        for (long col = 0; col < n; ++col)
            if (interior_index[col] >= 0)
                for (long p = pat->col_ptr[col]; p < pat->col_ptr[col + 1]; ++p)
                    nnz_ii += interior_index[pat->row_idx[p]] >= 0;
        ii_ptr = lw_calloc((size_t)ni + 1, sizeof *ii_ptr);
        ii_row = lw_malloc((size_t)nnz_ii * sizeof *ii_row);
        ii_val = lw_malloc((size_t)nnz_ii * sizeof *ii_val);
        if (!ii_ptr || !ii_row || !ii_val)
            goto nomem;
        long q = 0;
        for (long col = 0; col < n; ++col) {
            int ic = interior_index[col];
            if (ic < 0)
                continue;
            for (long p = pat->col_ptr[col]; p < pat->col_ptr[col + 1]; ++p) {
                int ir = interior_index[pat->row_idx[p]];
                if (ir >= 0) {
                    ii_row[q] = ir;
                    ii_val[q++] = sys->stiffness[p];
                }
            }
            ii_ptr[ic + 1] = q;
        }
        chol = use_lu ? NULL : cholesky(ni, ii_ptr, ii_row, ii_val, &cm);
        if (!chol && cm.status == CHOLMOD_OUT_OF_MEMORY) {
            /* out of memory is an error, not a reason to try UMFPACK (which needs more) */
            status = lw_fail(err, LW_ENOMEM, "condensation: out of memory (Cholesky factors of "
                             "the interior Laplacian, %d nodes)", ni);
            goto fail;
        }
        if (!chol && (status = lw_splu_real_factor(&num, ni, ii_ptr, ii_row, ii_val, err)) < 0) {
            lw_error_prefix(err, "interior Laplacian (%d nodes): ", ni);
            goto fail;
        }
    }
    if (ni > 0 && (long)nk + c->n_body > 0) {
        /* the nk kept columns and the n_body body responses, independent solves with the
         * one factorisation: shared over the threads, each writing its own columns */
        condense_job job = {.c = c, .sys = sys, .interior_index = interior_index,
                            .num = num, .chol = chol, .ni = ni,
                            .total = (long)nk + c->n_body, .progress = progress,
                            .progress_user = progress_user};
        pthread_mutex_init(&job.lock, NULL);
        lw_error_clear(&job.err);
        int nt = threads < 1 ? 1 : (threads > CONDENSE_MAX_THREADS ? CONDENSE_MAX_THREADS : threads);
        long blocks = chol ? (job.total + CONDENSE_BLOCK - 1) / CONDENSE_BLOCK : job.total;
        if (nt > blocks)
            nt = (int)blocks;
        condense_worker_arg args[CONDENSE_MAX_THREADS];
        pthread_t tid[CONDENSE_MAX_THREADS];
        int started = 1;
        for (int t = 0; t < nt; ++t) {
            args[t].job = &job;
            args[t].main_thread = t == 0;
        }
        for (int t = 1; t < nt; ++t) {
            if (pthread_create(&tid[t], NULL, condense_worker, &args[t]) != 0)
                break; /* fewer threads: the ones started share the work */
            started = t + 1;
        }
        condense_worker(&args[0]);
        for (int t = 1; t < started; ++t)
            pthread_join(tid[t], NULL);
        pthread_mutex_destroy(&job.lock);
        if (job.status < 0) {
            status = job.status;
            if (err)
                *err = job.err;
            goto fail;
        }
    }
    if (progress)
        progress(progress_user, (long)nk + c->n_body, (long)nk + c->n_body);
    /* exact symmetry (round-off of the column-wise construction) */
    for (int a = 0; a < nk; ++a)
        for (int b = a + 1; b < nk; ++b) {
            double v = 0.5 * (c->schur[a + (size_t)nk * b] + c->schur[b + (size_t)nk * a]);
            c->schur[a + (size_t)nk * b] = c->schur[b + (size_t)nk * a] = v;
        }
    /* free-surface and radiation masses in dense positions */
    long n_fs = 0, n_rad = 0;
    for (long p = 0; p < pat->nnz; ++p) {
        n_fs += sys->fs_mass[p] != 0.0;
        n_rad += sys->rad_mass[p] != 0.0;
    }
    c->fs_pos = lw_malloc((size_t)(n_fs ? n_fs : 1) * sizeof *c->fs_pos);
    c->fs_val = lw_malloc((size_t)(n_fs ? n_fs : 1) * sizeof *c->fs_val);
    c->rad_pos = lw_malloc((size_t)(n_rad ? n_rad : 1) * sizeof *c->rad_pos);
    c->rad_val = lw_malloc((size_t)(n_rad ? n_rad : 1) * sizeof *c->rad_val);
    if (!c->fs_pos || !c->fs_val || !c->rad_pos || !c->rad_val)
        goto nomem;
    for (long col = 0; col < n; ++col)
        for (long p = pat->col_ptr[col]; p < pat->col_ptr[col + 1]; ++p) {
            long kr = c->kept_index[pat->row_idx[p]], kc = c->kept_index[col];
            if (sys->fs_mass[p] != 0.0) {
                c->fs_pos[c->n_fs] = kr + (long)nk * kc;
                c->fs_val[c->n_fs++] = sys->fs_mass[p];
            }
            if (sys->rad_mass[p] != 0.0) {
                c->rad_pos[c->n_rad] = kr + (long)nk * kc;
                c->rad_val[c->n_rad++] = sys->rad_mass[p];
            }
        }
    for (int s = 0; s < 2; ++s) {
        const lw_rad_side *side = &sys->side[s];
        int nr = side->n_nodes;
        c->side_pos[s] = lw_malloc((size_t)nr * nr * sizeof *c->side_pos[s]);
        if (!c->side_pos[s])
            goto nomem;
        for (int r = 0; r < nr; ++r)
            for (int q = 0; q < nr; ++q)
                c->side_pos[s][(size_t)r * nr + q] =
                    c->kept_index[side->nodes[r]] + (long)nk * c->kept_index[side->nodes[q]];
    }
    goto done;
nomem:
    status = lw_fail(err, LW_ENOMEM, "condensation (%ld nodes): out of memory", n);
fail:
    lw_condensed_free(&c);
done:
    if (chol)
        cholmod_l_free_factor(&chol, &cm);
    cholmod_l_finish(&cm);
    lw_splu_real_free(&num);
    lw_free(interior_index);
    lw_free(ii_ptr);
    lw_free(ii_row);
    lw_free(ii_val);
    if (c)
        *cond = c;
    return status;
}
