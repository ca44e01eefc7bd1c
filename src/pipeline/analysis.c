/* analysis.c: a case's section -> a ready hydrodynamic solver (see analysis.h). */
#include "analysis.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "dispersion.h"
#include "eigen.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "mesh.h"
#include "mesh_gen.h"
#include "mesh_gmsh.h"

/* One remembered evaluation: the hydrodynamics at omega and, once asked for, the body
 * field (offset into the pool, -1 without). */
typedef struct memo_entry {
    double omega;
    lw_hydro_point hp;
    long field;
} memo_entry;

#define MAX_FIELD_THREADS LW_RUNNER_MAX_THREADS

struct lw_analysis {
    int method;
    /* every evaluation of the run, by omega (exact): a frequency asked for again (the sweep's
     * frequencies by the drift analysis, the quadrature's first subintervals by each pass of
     * the linearisation, the runs of compare sharing this analysis) is not solved again */
    memo_entry *memo;
    int n_memo, memo_cap;
    int *memo_slot; /* open addressing: entry index + 1, 0 empty; memo_slots a power of 2 */
    int memo_slots;
    double complex *pool; /* body fields: field_len values each */
    long pool_n, pool_cap, field_len;
    lw_body_field *scratch[MAX_FIELD_THREADS]; /* one per sweep thread, made when first asked */
    int n_scratch;
    long solved; /* evaluations actually solved (not taken from the memo) */
    int sweep_fields; /* lw_analysis_sweep keeps the body fields */
    lw_mesh *mesh;
    lw_hydro_plan *plan;
    /* the FEM sweeps' threads (fem.threads, 0 = all cores) and their workspaces, made with
     * the plan: ws[0] also serves the single evaluations */
    int threads;
    lw_hydro_ws *ws[MAX_FIELD_THREADS];
    lw_eigen_ctx eigen;
    lw_eigen_workspace_ctx eigen_ws; /* one workspace for every evaluation of the run */
    lw_section_props section;
    int sparse; /* the FEM plan factorises the full sparse system per frequency */
    double valid_max_omega; /* highest omega the mesh resolves, rad/s; 0 = no limit */
    char description[320];
};

static void rectangle_props(double breadth, double draft, lw_section_props *p)
{
    memset(p, 0, sizeof *p);
    p->displaced_area = breadth * draft;
    p->centre_of_buoyancy_x = 0.0;
    p->centre_of_buoyancy_z = -0.5 * draft;
    p->waterline_left = -0.5 * breadth;
    p->waterline_right = 0.5 * breadth;
    p->waterplane_breadth = breadth;
    p->n_waterplane_segments = 1;
    p->waterplane_area = breadth;
    p->waterplane_centre_x = 0.0;
    p->waterplane_inertia = breadth * breadth * breadth / 12.0;
}

/* Peak memory of a FEM analysis per unknown (mesh, assembly, UMFPACK factors of the
 * interior and the condensed boundary system), measured with /usr/bin/time -v on
 * rectangle sections: 3.0 kB at 1.1e4 unknowns, 3.5 kB at 4.4e4, 4.7 kB at 5.7e5 (the
 * fill grows with the size); the larger figure, rounded up (README.md, fem.max_unknowns). */
#define BYTES_PER_UNKNOWN 5000.0
/* Above this the condensation alone takes minutes (4.4e4 unknowns: 40 s on the reference
 * machine, growing faster than linearly): a 2D section this fine is almost always a
 * frequency typed in rad/s or a wrong unit, so the default stops there too. */
#define DEFAULT_MAX_UNKNOWNS 200000L

long lw_analysis_default_max_unknowns(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    double memory = pages > 0 && page > 0 ? (double)pages * (double)page : 4.0e9;
    /* a quarter of the machine: the system, other programs, the estimate's own error */
    double n = 0.25 * memory / BYTES_PER_UNKNOWN;
    return n < (double)DEFAULT_MAX_UNKNOWNS ? (long)n : DEFAULT_MAX_UNKNOWNS;
}

/* The case's limit on the FEM unknowns, and its description for the refusals. */
static long unknowns_limit(const lw_case *c, char *text, size_t size)
{
    long limit = c->fem.max_unknowns > 0 ? c->fem.max_unknowns : lw_analysis_default_max_unknowns();
    if (c->fem.max_unknowns > 0)
        snprintf(text, size, "fem.max_unknowns = %ld", limit);
    else
        snprintf(text, size,
                 "the default fem.max_unknowns = %ld (the smaller of %ld and a quarter of this "
                 "machine's memory at %.0f kB per unknown)",
                 limit, DEFAULT_MAX_UNKNOWNS, BYTES_PER_UNKNOWN / 1000.0);
    return limit;
}

/* Before reading a Gmsh mesh: the node count its $Nodes line declares (one unknown per node),
 * refused above fem.max_unknowns before the file is read into memory, as the generated mesh is
 * before meshing.  A count that cannot be read is left to the reader to report. */
static int check_gmsh_size(const lw_case *c, lw_error *err)
{
    long nodes = lw_mesh_gmsh_declared_nodes(c->section.mesh_file);
    char limit_text[160];
    long limit = unknowns_limit(c, limit_text, sizeof limit_text);
    if (nodes < 0 || nodes <= limit)
        return LW_OK;
    return lw_fail(err, LW_EINVAL,
                   "%s: the mesh declares %ld nodes, i.e. about %ld unknowns of the FEM system "
                   "and about %.3g GB; above %s. Use a coarser mesh%s",
                   c->section.mesh_file, nodes, nodes, (double)nodes * BYTES_PER_UNKNOWN / 1e9,
                   limit_text, " or raise fem.max_unknowns");
}

/* Before meshing: the size the mesher would build for this sweep, refused above
 * fem.max_unknowns (a sweep typed in rad/s meshed for 300 s up to 2.7 GB, silently). */
static int check_mesh_size(const lw_case *c, const lw_rect_mesh_params *p, double max_hz,
                           lw_error *err)
{
    lw_rect_mesh_size_info info;
    if (lw_rect_mesh_size(p, &info) < 0)
        return LW_OK; /* lw_mesh_rectangle says what is wrong */
    char limit_text[160];
    long limit = unknowns_limit(c, limit_text, sizeof limit_text);
    if (info.fits && info.nodes <= (double)limit)
        return LW_OK;
    return lw_fail_key(err, LW_EINVAL, "frequencies",
                       "frequencies: the top frequency %g Hz (shortest wavelength %.3g m, elements of "
                       "%.3g m on the free surface) needs a mesh of about %.3g unknowns (%.0f x %.0f "
                       "grid lines%s) and about %.3g GB; above %s. Lower the top frequency (were "
                       "they typed in rad/s? %g rad/s is %.4g Hz)%s",
                       max_hz, info.shortest_wavelength, info.free_surface_element, info.nodes,
                       info.x_lines, info.z_lines,
                       info.fits ? "" : ", beyond the mesher's 4000 per direction",
                       info.nodes * BYTES_PER_UNKNOWN / 1e9, limit_text, max_hz,
                       max_hz / (2.0 * M_PI), info.fits ? " or raise fem.max_unknowns" : "");
}
/* The highest frequency the mesh resolves: the mesher's rule (mesh_gen.c, PER_WAVELENGTH)
 * of 8 quadratic elements per wavelength along the free surface, applied to the longest
 * free-surface edge, then omega^2 = g k tanh kh. */
static double mesh_resolved_omega(const lw_mesh *m, const lw_water *w)
{
    double longest = 0;
    for (int b = 0; b < m->n_edges; ++b)
        if (m->edge_tag[b] == LW_BND_FREE_SURFACE)
            longest = fmax(longest, fabs(m->x[m->edge_nodes[3 * b + 1]] - m->x[m->edge_nodes[3 * b]]));
    if (!(longest > 0))
        return 0;
    double k = 2.0 * M_PI / (8.0 * longest) * (1.0 + 1e-9); /* the mesher's own size passes */
    return sqrt(w->gravity * k * tanh(k * m->depth));
}

double lw_analysis_max_omega(const lw_analysis *a) { return a->valid_max_omega; }

int lw_analysis_create(lw_analysis **out, const lw_case *c, double max_hz, long expected_solves,
                       lw_error *err)
{
    *out = NULL;
    if (c->section.shape != LW_SHAPE_RECTANGLE && c->section.shape != LW_SHAPE_MESH)
        return lw_fail(err, LW_EINVAL,
                       "%s: this analysis needs a 'section' (shape: rectangle or mesh)", c->source);
    lw_analysis *a = lw_calloc(1, sizeof *a);
    if (!a)
        return lw_fail(err, LW_ENOMEM, "out of memory creating the analysis");
    a->method = c->method;
    int st = LW_OK;
    if (c->section.shape == LW_SHAPE_RECTANGLE)
        rectangle_props(c->section.breadth, c->section.draft, &a->section);

    if (c->method == LW_METHOD_EIGENFUNCTION) {
        a->eigen.water = c->water;
        a->eigen.breadth = c->section.breadth;
        a->eigen.draft = c->section.draft;
        a->eigen.x_c = c->rotation_x;
        a->eigen.z_c = c->rotation_z;
        a->eigen.n_modes = c->eigen_modes;
        st = lw_eigen_workspace_create(&a->eigen_ws.workspace, &c->water, c->section.breadth,
                                       c->section.draft, c->rotation_x, c->rotation_z,
                                       c->eigen_modes, err);
        if (st < 0) {
            lw_free(a);
            return st;
        }
        /* the structured solve's BLAS calls are small (N x 9 triangular solves, N x 8
         * products): BLAS threads would only spin-wait between them (twice the CPU time of a
         * solve on the loaded 2-core machine, bench-eigen-motion), so hosts keep BLAS to one
         * thread (lw_dense_single_threaded_blas, hydro_fem.h; the CLI's main does) */
        a->eigen_ws.progress = lw_progress_count_tty;
        a->eigen_ws.progress_user = (void *)"matched eigenfunction solves";
        int m = c->eigen_modes ? c->eigen_modes
                               : lw_eigen_auto_modes(c->water.depth, c->section.breadth,
                                                     c->section.draft);
        snprintf(a->description, sizeof a->description,
                 "matched eigenfunction expansion, %d outer modes", m);
        *out = a;
        return LW_OK;
    }

    if (c->section.shape == LW_SHAPE_RECTANGLE) {
        double omega_max = 2.0 * M_PI * max_hz;
        double k_max = lw_wavenumber(omega_max, c->water.depth, c->water.gravity);
        lw_rect_mesh_params p = {
            .breadth = c->section.breadth,
            .draft = c->section.draft,
            .depth = c->water.depth,
            .x_r = c->fem.radiation_distance,
            .min_wavelength = 2.0 * M_PI / k_max,
            .refinement = c->fem.refinement,
            .radiation = c->fem.radiation == 1 ? LW_RADIATION_DAMPER : LW_RADIATION_DTN,
            .progress = lw_progress_tty,
            .progress_user = (void *)"FEM set-up: meshing",
        };
        st = check_mesh_size(c, &p, max_hz, err);
        if (st == LW_OK)
            st = lw_mesh_rectangle(&a->mesh, &p, err);
    } else {
        st = check_gmsh_size(c, err);
        if (st == LW_OK)
            st = lw_mesh_read_gmsh(&a->mesh, c->section.mesh_file, c->water.depth, err);
        if (st == LW_OK)
            st = lw_mesh_section_props(a->mesh, &a->section, err);
        if (st < 0) /* say which case key named the mesh */
            lw_error_prefix(err, "%s: key 'section.file': ", c->source);
    }
    if (st == LW_OK)
        a->valid_max_omega = mesh_resolved_omega(a->mesh, &c->water);
    if (st == LW_OK) {
        a->threads = c->fem.threads > 0 ? c->fem.threads : lw_runner_cores();
        if (a->threads > MAX_FIELD_THREADS)
            a->threads = MAX_FIELD_THREADS;
        lw_fem_options opt = {
            .radiation = c->fem.radiation == 1 ? LW_RADIATION_DAMPER : LW_RADIATION_DTN,
            .n_evanescent = c->fem.evanescent_modes,
            .threads = a->threads,
            .solver = LW_FEM_SOLVER_CONDENSED,
            .setup_progress = lw_progress_tty,
            .setup_progress_user = (void *)"FEM set-up: condensing the interior",
            .assembly_progress_user = (void *)"FEM set-up: assembling",
        };
        if (c->fem.solver == LW_FEM_SOLVER_SPARSE ||
            (c->fem.solver == LW_FEM_SOLVER_AUTO && expected_solves < LW_ANALYSIS_SPARSE_BELOW))
            opt.solver = LW_FEM_SOLVER_SPARSE;
        a->sparse = opt.solver == LW_FEM_SOLVER_SPARSE;
        st = lw_hydro_plan_create(&a->plan, a->mesh, &c->water, c->rotation_x, c->rotation_z,
                                  &opt, err);
        for (int t = 0; st == LW_OK && t < a->threads; ++t)
            st = lw_hydro_ws_create(a->plan, &a->ws[t], err);
    }
    if (st < 0) {
        lw_analysis_free(&a);
        return st;
    }
    snprintf(a->description, sizeof a->description,
             "FEM (8-node serendipity), %d nodes, %d elements, radiation boundaries at x = %.4g "
             "and %.4g m, %s, %s",
             a->mesh->n_nodes, a->mesh->n_elems, a->mesh->x_left, a->mesh->x_right,
             c->fem.radiation == 1 ? "plane damper" : "exact DtN radiation condition",
             a->sparse ? "sparse UMFPACK factorisation per frequency"
                       : "interior condensed once, dense solve per frequency");
    *out = a;
    return LW_OK;
}

void lw_analysis_free(lw_analysis **a)
{
    if (!a || !*a)
        return;
    lw_free((*a)->memo);
    lw_free((*a)->memo_slot);
    lw_free((*a)->pool);
    for (int t = 0; t < (*a)->n_scratch; ++t)
        lw_body_field_free(&(*a)->scratch[t]);
    for (int t = 0; t < MAX_FIELD_THREADS; ++t)
        lw_hydro_ws_free(&(*a)->ws[t]);
    lw_hydro_plan_free(&(*a)->plan);
    lw_mesh_free(&(*a)->mesh);
    if ((*a)->eigen_ws.workspace && (*a)->eigen_ws.evaluations > 0)
        lw_progress_count_tty((*a)->eigen_ws.progress_user, -1, 0); /* end the count line */
    lw_eigen_workspace_free(&(*a)->eigen_ws.workspace);
    lw_free(*a);
    *a = NULL;
}

/* ---- the memo of evaluations ---- */

static unsigned long memo_hash(double omega)
{
    uint64_t x;
    memcpy(&x, &omega, sizeof x);
    x ^= x >> 33; /* the finaliser of MurmurHash3 */
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return (unsigned long)x;
}

static int memo_find(const lw_analysis *a, double omega)
{
    if (!a->memo_slots)
        return -1;
    unsigned long mask = (unsigned long)a->memo_slots - 1, s = memo_hash(omega) & mask;
    for (;; s = (s + 1) & mask) {
        int e = a->memo_slot[s];
        if (!e)
            return -1;
        if (a->memo[e - 1].omega == omega)
            return e - 1;
    }
}

static void memo_place(lw_analysis *a, int index)
{
    unsigned long mask = (unsigned long)a->memo_slots - 1;
    unsigned long s = memo_hash(a->memo[index].omega) & mask;
    while (a->memo_slot[s])
        s = (s + 1) & mask;
    a->memo_slot[s] = index + 1;
}

/* room for extra more entries (the table at most half full) */
static int memo_reserve(lw_analysis *a, int extra, lw_error *err)
{
    int need = a->n_memo + extra;
    if (need > a->memo_cap) {
        int cap = a->memo_cap ? a->memo_cap : 1024;
        while (cap < need)
            cap *= 2;
        memo_entry *e = lw_realloc(a->memo, (size_t)cap * sizeof *e);
        if (!e)
            return lw_fail(err, LW_ENOMEM, "out of memory for %d remembered evaluations", cap);
        a->memo = e;
        a->memo_cap = cap;
    }
    if (2 * need > a->memo_slots) {
        int slots = a->memo_slots ? a->memo_slots : 2048;
        while (slots < 2 * need)
            slots *= 2;
        int *t = lw_calloc((size_t)slots, sizeof *t);
        if (!t)
            return lw_fail(err, LW_ENOMEM, "out of memory for %d remembered evaluations", need);
        lw_free(a->memo_slot);
        a->memo_slot = t;
        a->memo_slots = slots;
        for (int i = 0; i < a->n_memo; ++i)
            memo_place(a, i);
    }
    return LW_OK;
}

/* room for extra more body fields in the pool */
static int pool_reserve(lw_analysis *a, long extra, lw_error *err)
{
    long need = a->pool_n + extra * a->field_len;
    if (need <= a->pool_cap)
        return LW_OK;
    long cap = a->pool_cap ? a->pool_cap : 64 * a->field_len;
    while (cap < need)
        cap *= 2;
    double complex *p = lw_realloc(a->pool, (size_t)cap * sizeof *p);
    if (!p)
        return lw_fail(err, LW_ENOMEM, "out of memory for the remembered body fields");
    a->pool = p;
    a->pool_cap = cap;
    return LW_OK;
}

/* after memo_reserve: the entry of omega, new or updated */
static int memo_put(lw_analysis *a, double omega, const lw_hydro_point *hp)
{
    int e = memo_find(a, omega);
    if (e < 0) {
        e = a->n_memo++;
        a->memo[e].omega = omega;
        a->memo[e].field = -1;
        memo_place(a, e);
    }
    a->memo[e].hp = *hp;
    return e;
}

static void field_save(lw_analysis *a, long at, const lw_body_field *f)
{
    long np = f->n_points;
    double complex *d = a->pool + at;
    memcpy(d, f->phi, 4 * (size_t)np * sizeof *d);
    memcpy(d + 4 * np, f->dphi_ds, 4 * (size_t)np * sizeof *d);
    memcpy(d + 8 * np, f->waterline_phi, sizeof f->waterline_phi);
}

static void field_load(const lw_analysis *a, long at, lw_body_field *f)
{
    long np = f->n_points;
    const double complex *d = a->pool + at;
    memcpy(f->phi, d, 4 * (size_t)np * sizeof *d);
    memcpy(f->dphi_ds, d + 4 * np, 4 * (size_t)np * sizeof *d);
    memcpy(f->waterline_phi, d + 8 * np, sizeof f->waterline_phi);
}

/* the scratch fields of the sweep threads, made once; the pool's field length */
static int scratch_fields(lw_analysis *a, lw_error *err)
{
    if (a->n_scratch)
        return LW_OK;
    if (!a->plan)
        return lw_fail(err, LW_ENOTSUP, "body field: the eigenfunction method has none");
    int nt = a->threads;
    for (int t = 0; t < nt; ++t) {
        int st = lw_body_field_create(a->plan, &a->scratch[t], err);
        if (st < 0) {
            for (int u = 0; u < t; ++u)
                lw_body_field_free(&a->scratch[u]);
            return st;
        }
    }
    a->n_scratch = nt;
    a->field_len = 8L * a->scratch[0]->n_points + 8; /* phi, dphi_ds, waterline_phi[2][4] */
    return LW_OK;
}

static int solve_one(lw_analysis *a, double omega, lw_hydro_point *out, lw_error *err)
{
    a->solved++;
    if (a->method == LW_METHOD_EIGENFUNCTION)
        return lw_eigen_workspace_eval(&a->eigen_ws, omega, out, err);
    return lw_hydro_execute(a->plan, a->ws[0], omega, out, err);
}

static int memo_eval(void *ctx, double omega, lw_hydro_point *out, lw_error *err)
{
    lw_analysis *a = ctx;
    int e = memo_find(a, omega);
    if (e >= 0) {
        *out = a->memo[e].hp;
        return LW_OK;
    }
    LW_TRY(memo_reserve(a, 1, err));
    LW_TRY(solve_one(a, omega, out, err));
    memo_put(a, omega, out);
    return LW_OK;
}

typedef struct field_job {
    lw_analysis *a;
    const long *at; /* pool offset of each frequency of the sweep */
} field_job;

static int keep_field(void *user, int i, const lw_hydro_point *out, const lw_body_field *f,
                      lw_error *err)
{
    (void)out;
    (void)err;
    field_job *job = user;
    field_save(job->a, job->at[i], f); /* disjoint parts of the pool, reserved before */
    return LW_OK;
}

int lw_analysis_eval_batch(lw_analysis *a, const double *omega, int n, lw_hydro_point *out,
                           int with_field, lw_progress_fn progress, void *progress_user,
                           lw_error *err)
{
    if (n <= 0)
        return LW_OK;
    if (with_field)
        LW_TRY(scratch_fields(a, err));
    /* the frequencies not yet known (each once), solved together on the analysis' sweep threads (fem.threads) */
    double *todo = lw_malloc((size_t)n * sizeof *todo);
    lw_hydro_point *hp = lw_malloc((size_t)n * sizeof *hp);
    long *at = lw_malloc((size_t)n * sizeof *at);
    int st = LW_OK, m = 0;
    if (!todo || !hp || !at)
        st = lw_fail(err, LW_ENOMEM, "out of memory for %d evaluations", n);
    if (st == LW_OK)
        st = memo_reserve(a, n, err);
    for (int i = 0; st == LW_OK && i < n; ++i) {
        if (!(omega[i] > 0) || !isfinite(omega[i])) {
            st = lw_fail(err, LW_EINVAL, "frequency %d: omega = %g rad/s (must be > 0)", i,
                         omega[i]);
            break;
        }
        int e = memo_find(a, omega[i]);
        if (e >= 0 && (!with_field || a->memo[e].field >= 0))
            continue;
        int dup = 0;
        for (int j = m - 1; j >= 0 && j >= m - 4; --j) /* repeats are adjacent when any */
            dup |= todo[j] == omega[i];
        if (!dup)
            todo[m++] = omega[i];
    }
    if (st == LW_OK && with_field)
        st = pool_reserve(a, m, err);
    if (st == LW_OK && m > 0) {
        a->solved += m;
        if (a->method == LW_METHOD_EIGENFUNCTION) {
            for (int i = 0; i < m && st == LW_OK; ++i) {
                if (progress) {
                    st = lw_eigen_workspace_solve(a->eigen_ws.workspace, todo[i], &hp[i], err);
                    progress(progress_user, i + 1, m);
                } else {
                    st = lw_eigen_workspace_eval(&a->eigen_ws, todo[i], &hp[i], err);
                }
            }
        } else if (with_field) {
            for (int i = 0; i < m; ++i)
                at[i] = a->pool_n + (long)i * a->field_len;
            field_job job = {a, at};
            lw_hydro_sweep_options so = {.threads = a->threads, .progress = progress,
                                         .progress_user = progress_user, .ws = a->ws};
            st = lw_hydro_sweep_fields(a->plan, todo, m, hp, a->scratch, keep_field, &job, &so,
                                       err);
            if (st == LW_OK)
                a->pool_n += (long)m * a->field_len;
        } else {
            lw_hydro_sweep_options so = {.threads = a->threads, .progress = progress,
                                         .progress_user = progress_user, .ws = a->ws};
            st = lw_hydro_sweep(a->plan, todo, m, hp, &so, err);
        }
        for (int i = 0; i < m && st == LW_OK; ++i) {
            int e = memo_put(a, todo[i], &hp[i]);
            if (with_field)
                a->memo[e].field = at[i];
        }
    }
    for (int i = 0; out && st == LW_OK && i < n; ++i)
        out[i] = a->memo[memo_find(a, omega[i])].hp;
    lw_free(todo);
    lw_free(hp);
    lw_free(at);
    return st;
}

static int batch_eval(void *ctx, const double *omega, int n, lw_hydro_point *out, lw_error *err)
{
    return lw_analysis_eval_batch(ctx, omega, n, out, 0, NULL, NULL, err);
}

int lw_analysis_eval_field(lw_analysis *a, double omega, lw_hydro_point *out, lw_body_field *f,
                           lw_error *err)
{
    LW_TRY(lw_analysis_eval_batch(a, &omega, 1, out, 1, NULL, NULL, err));
    int e = memo_find(a, omega);
    if (f->n_points * 8L + 8 != a->field_len)
        return lw_fail(err, LW_EINVAL, "body field of %d points is not this analysis' field",
                       f->n_points);
    field_load(a, a->memo[e].field, f);
    return LW_OK;
}

long lw_analysis_solved(const lw_analysis *a) { return a->solved; }

int lw_analysis_sweep(lw_analysis *a, const double *omega, int n, lw_hydro_point *out,
                      lw_progress_fn progress, void *progress_user, lw_error *err)
{
    return lw_analysis_eval_batch(a, omega, n, out, a->sweep_fields, progress, progress_user,
                                  err);
}

void lw_analysis_sweep_keeps_fields(lw_analysis *a)
{
    lw_error ignored;
    a->sweep_fields = a->plan && scratch_fields(a, &ignored) == LW_OK;
}

lw_hydro_eval_fn lw_analysis_eval_fn(const lw_analysis *a)
{
    (void)a;
    return memo_eval;
}

void *lw_analysis_eval_ctx(lw_analysis *a) { return a; }

lw_hydro_batch_fn lw_analysis_batch_fn(const lw_analysis *a)
{
    (void)a;
    return batch_eval;
}

const lw_section_props *lw_analysis_section(const lw_analysis *a) { return &a->section; }

const char *lw_analysis_describe(const lw_analysis *a) { return a->description; }

double lw_analysis_breadth(const lw_analysis *a) { return a->section.waterplane_breadth; }

int lw_analysis_body_contour(const lw_analysis *a, const lw_case *c, double **segments,
                             int *n_segments, lw_error *err)
{
    *segments = NULL;
    *n_segments = 0;
    if (c->section.shape == LW_SHAPE_RECTANGLE) {
        double hb = 0.5 * c->section.breadth, d = c->section.draft;
        double *s = lw_malloc(12 * sizeof *s);
        if (!s)
            return lw_fail(err, LW_ENOMEM, "out of memory for the body contour");
        const double v[12] = {-hb, 0, -hb, -d, -hb, -d, hb, -d, hb, -d, hb, 0};
        memcpy(s, v, sizeof v);
        *segments = s;
        *n_segments = 3;
        return LW_OK;
    }
    if (!a->mesh)
        return lw_fail(err, LW_EINVAL, "body contour: the section has no mesh");
    int n_body = 0;
    for (int e = 0; e < a->mesh->n_edges; ++e)
        n_body += a->mesh->edge_tag[e] == LW_BND_BODY;
    double *s = lw_malloc((size_t)(8 * n_body + 1) * sizeof *s);
    if (!s)
        return lw_fail(err, LW_ENOMEM, "out of memory for the body contour");
    int k = 0;
    for (int e = 0; e < a->mesh->n_edges; ++e) {
        if (a->mesh->edge_tag[e] != LW_BND_BODY)
            continue;
        const int *nd = a->mesh->edge_nodes + 3 * e; /* end, end, middle */
        const int order[3] = {nd[0], nd[2], nd[1]};
        for (int h = 0; h < 2; ++h) {
            s[4 * k] = a->mesh->x[order[h]];
            s[4 * k + 1] = a->mesh->z[order[h]];
            s[4 * k + 2] = a->mesh->x[order[h + 1]];
            s[4 * k + 3] = a->mesh->z[order[h + 1]];
            k++;
        }
    }
    *segments = s;
    *n_segments = k;
    return LW_OK;
}

lw_hydro_plan *lw_analysis_plan(lw_analysis *a) { return a->method == LW_METHOD_EIGENFUNCTION ? NULL : a->plan; }
