/* mesh_gen.c: structured mesher for a rectangular section (see mesh_gen.h).
 * A tensor grid of x lines (-x_r, -B/2, B/2, x_r) and z lines (-h, -T, 0), with the cells
 * inside the body removed.  Element sizes: s_fs = lambda_min/8 along the free surface (Q8
 * phase error ~ (k s)^4), s_c = min(B, T, s_fs)/1000 at the keel corners (the r^{2/3}
 * singularity of the 270-degree corner; /200 left the near-field heave drift 2.3e-3 of
 * rho g n off the control-surface route of tests/motion/test_drift_middle_field.c, /1000
 * brings it within 1e-3, README "Heave and roll near field"), growing geometrically by
 * GROWTH away from them up to B/4 under the keel and 0.3 h towards the bed.  The error of
 * the coefficients is governed mostly by GROWTH (the relative resolution around the
 * corners): 1.6 keeps every coefficient within ~0.2 % of the eigenfunction solution
 * (tests/fem).  Each refinement level halves every
 * size.  With the condensed solver only the lines reaching the free surface, body and
 * radiation boundaries cost time per frequency; the interior is eliminated once. */
#include "mesh_gen.h"

#include <math.h>
#include <string.h>

#include "lw_alloc.h"

#define GROWTH 1.6          /* size ratio of neighbouring elements */
#define PER_WAVELENGTH 8.0  /* elements per shortest wavelength on the free surface */
#define CORNER_FRACTION 0.001 /* corner element size / min(B, T, s_fs) */
#define UNDER_FRACTION 0.25 /* largest element under the keel / B */
#define DEEP_FRACTION 0.3   /* largest element towards the bed / h */
#define MAX_LINES 4000

double lw_rect_mesh_auto_xr(const lw_rect_mesh_params *p)
{
    double half = 0.5 * p->breadth;
    if (p->radiation == LW_RADIATION_DAMPER)
        return half + 3.0 * p->depth;
    double d = fmax(half, fmax(p->draft, 0.1 * p->depth));
    return half + d;
}

/* Nodes of a graded segment [a, b]: size s(t) = min(s_max, s_a + (G-1)(t-a), s_b + (G-1)(b-t)),
 * n = ceil(int dt/s) elements placed by equidistributing int dt/s.  Appends the n new
 * nodes after a (a itself is already in out) and returns n, or -1 when out would overflow. */
enum { SAMPLES = 4096 };

/* int dt/s over [a, b] at SAMPLES midpoints, cumulated in cum (may be NULL); the number of
 * elements of the segment as a double (never cast before it is known to fit). */
static double graded_count(double a, double b, double s_a, double s_b, double s_max, double *cum)
{
    double len = b - a, total = 0;
    if (cum)
        cum[0] = 0;
    for (int i = 0; i < SAMPLES; ++i) {
        double t = a + len * (i + 0.5) / SAMPLES;
        double s = fmin(s_max, fmin(s_a + (GROWTH - 1) * (t - a), s_b + (GROWTH - 1) * (b - t)));
        total += (len / SAMPLES) / s;
        if (cum)
            cum[i + 1] = total;
    }
    double n = ceil(total - 1e-9);
    return n < 1 || !(n == n) ? 1 : n;
}

static int graded_segment(double a, double b, double s_a, double s_b, double s_max, double *out,
                          int room)
{
    double len = b - a, cum[SAMPLES + 1];
    double count = graded_count(a, b, s_a, s_b, s_max, cum);
    if (!(count <= (double)room)) /* also catches counts above INT_MAX and NaN */
        return -1;
    int n = (int)count;
    int k = 0;
    for (int e = 1; e < n; ++e) {
        double target = cum[SAMPLES] * e / n;
        while (k < SAMPLES && cum[k + 1] < target)
            ++k;
        double frac = (target - cum[k]) / (cum[k + 1] - cum[k]);
        out[e - 1] = a + len * (k + frac) / SAMPLES;
    }
    out[n - 1] = b;
    return n;
}

/* The element sizes of the rule in the header comment. */
typedef struct rect_sizes {
    double xr, lambda, s_fs, s_under, s_c, s_side, s_deep;
} rect_sizes;

static void rect_sizes_of(const lw_rect_mesh_params *p, rect_sizes *z)
{
    double B = p->breadth, T = p->draft, h = p->depth;
    z->xr = p->x_r > 0 ? p->x_r : lw_rect_mesh_auto_xr(p);
    z->lambda = p->min_wavelength > 0 ? p->min_wavelength : 2.0 * M_PI * h / 5.0;
    double f = ldexp(1.0, -p->refinement);
    z->s_fs = f * fmin(fmin(z->lambda / PER_WAVELENGTH, 0.5 * h), 0.5 * fmax(B, T));
    z->s_under = f * UNDER_FRACTION * B;
    z->s_c = f * CORNER_FRACTION * fmin(fmin(B, T), z->s_fs / f);
    z->s_side = fmin(z->s_fs, f * 0.5 * T);
    z->s_deep = fmax(f * DEEP_FRACTION * h, z->s_c);
}

int lw_rect_mesh_size(const lw_rect_mesh_params *p, lw_rect_mesh_size_info *info)
{
    memset(info, 0, sizeof *info);
    double B = p->breadth, T = p->draft, h = p->depth;
    if (!(B > 0) || !(T > 0) || !(T < h) || p->refinement < 0 || p->refinement > 6 ||
        !(p->min_wavelength >= 0) || !isfinite(p->min_wavelength))
        return LW_EINVAL;
    rect_sizes z;
    rect_sizes_of(p, &z);
    if (!(z.xr > 0.5 * B) || !isfinite(z.xr))
        return LW_EINVAL;
    /* the same segments as lw_mesh_rectangle, counted in doubles */
    double side = graded_count(-z.xr, -0.5 * B, z.s_fs, z.s_c, z.s_fs, NULL);
    double under = graded_count(-0.5 * B, 0.5 * B, z.s_c, z.s_c, z.s_under, NULL);
    double below = graded_count(-h, -T, z.s_deep, z.s_c, z.s_deep, NULL);
    double beside = graded_count(-T, 0.0, z.s_c, z.s_side, z.s_side, NULL);
    double nx = 2 * side + under, nz = below + beside;
    /* Q8 nodes of the nx x nz tensor grid (corners and mid-sides, no centres), less those
     * inside the body block (under x beside cells touching z = 0); its sides and keel stay */
    double all = (2 * nx + 1) * (2 * nz + 1) - nx * nz;
    double inside = (2 * under - 1) * (2 * beside) - under * beside;
    info->x_lines = nx + 1;
    info->z_lines = nz + 1;
    info->elements = nx * nz - under * beside;
    info->nodes = all - inside;
    info->free_surface_element = z.s_fs;
    info->shortest_wavelength = z.lambda;
    info->fits = nx + 1 <= MAX_LINES && nz + 1 <= MAX_LINES;
    return LW_OK;
}

int lw_mesh_rectangle(lw_mesh **mesh, const lw_rect_mesh_params *p, lw_error *err)
{
    if (!mesh || !p)
        return lw_fail(err, LW_EINVAL, "lw_mesh_rectangle: NULL argument");
    *mesh = NULL;
    double B = p->breadth, T = p->draft, h = p->depth;
    if (!(B > 0) || !(T > 0) || !(h > 0))
        return lw_fail(err, LW_EINVAL, "rectangle: breadth %g, draft %g, depth %g m (all must be > 0)",
                       B, T, h);
    if (!(T < h))
        return lw_fail(err, LW_EPHYSICS, "rectangle: draft %g m >= depth %g m (the body must float)",
                       T, h);
    if (p->refinement < 0 || p->refinement > 6)
        return lw_fail(err, LW_EINVAL, "rectangle: refinement level %d (must be 0..6)", p->refinement);
    if (p->min_wavelength < 0 || !isfinite(p->min_wavelength))
        return lw_fail(err, LW_EINVAL, "rectangle: shortest wavelength %g m (must be > 0, or 0 = auto)",
                       p->min_wavelength);
    if (p->radiation != LW_RADIATION_DTN && p->radiation != LW_RADIATION_DAMPER)
        return lw_fail(err, LW_EINVAL, "rectangle: radiation kind %d (must be %d DtN or %d damper)",
                       p->radiation, LW_RADIATION_DTN, LW_RADIATION_DAMPER);
    double xr = p->x_r > 0 ? p->x_r : lw_rect_mesh_auto_xr(p);
    if (!(xr > 0.5 * B) || !isfinite(xr))
        return lw_fail(err, LW_EINVAL, "rectangle: radiation boundary x_r = %g m (must be > B/2 = %g m)",
                       xr, 0.5 * B);
    /* the sizing rule (at most max(B, T)/2 on the free surface: the body's near field
     * varies on that scale) */
    rect_sizes z;
    rect_sizes_of(p, &z);
    double lambda = z.lambda, s_fs = z.s_fs, s_under = z.s_under, s_c = z.s_c;
    double s_side = z.s_side, s_deep = z.s_deep;

    double *xs = lw_malloc(MAX_LINES * sizeof *xs), *zs = lw_malloc(MAX_LINES * sizeof *zs);
    int status = LW_OK;
    lw_mesh *m = NULL;
    if (!xs || !zs) {
        status = lw_fail(err, LW_ENOMEM, "rectangle mesher: out of memory");
        goto done;
    }
    int nx = 0, nz = 0, n;
    xs[0] = -xr;
    n = graded_segment(-xr, -0.5 * B, s_fs, s_c, s_fs, xs + 1, MAX_LINES - 1);
    if (n < 0)
        goto too_many;
    nx += n;
    int ib0 = nx;
    n = graded_segment(-0.5 * B, 0.5 * B, s_c, s_c, s_under, xs + nx + 1, MAX_LINES - 1 - nx);
    if (n < 0)
        goto too_many;
    nx += n;
    int ib1 = nx;
    n = graded_segment(0.5 * B, xr, s_c, s_fs, s_fs, xs + nx + 1, MAX_LINES - 1 - nx);
    if (n < 0)
        goto too_many;
    nx += n;
    /* make the grid exactly symmetric about x = 0 (mirror the left half) */
    for (int i = 0; i <= nx / 2; ++i)
        xs[nx - i] = -xs[i];
    zs[0] = -h;
    n = graded_segment(-h, -T, s_deep, s_c, s_deep, zs + 1, MAX_LINES - 1);
    if (n < 0)
        goto too_many;
    nz += n;
    int jT = nz;
    n = graded_segment(-T, 0.0, s_c, s_side, s_side, zs + nz + 1, MAX_LINES - 1 - nz);
    if (n < 0)
        goto too_many;
    nz += n;

    /* fine-grid node numbering: (Ix, Jz), Ix in 0..2nx, Jz in 0..2nz; -1 = unused */
    int NI = 2 * nx + 1, NJ = 2 * nz + 1;
    int *id = lw_malloc((size_t)NI * NJ * sizeof *id);
    if (!id) {
        status = lw_fail(err, LW_ENOMEM, "rectangle mesher: out of memory");
        goto done;
    }
    for (int q = 0; q < NI * NJ; ++q)
        id[q] = -1;
#define FLUID(i, j) (!((i) >= ib0 && (i) < ib1 && (j) >= jT))
    int n_elems = 0;
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i)
            if (FLUID(i, j)) {
                n_elems++;
                static const int di[8] = {0, 2, 2, 0, 1, 2, 1, 0}, dj[8] = {0, 0, 2, 2, 0, 1, 2, 1};
                for (int a = 0; a < 8; ++a)
                    id[(2 * i + di[a]) + NI * (2 * j + dj[a])] = 0;
            }
    int n_nodes = 0;
    for (int q = 0; q < NI * NJ; ++q)
        if (id[q] == 0)
            id[q] = n_nodes++;
    /* edges: free surface (2 outer columns' tops), keel, 2 sides, bed, 2 radiation */
    int n_edges = (ib0 + (nx - ib1)) + (ib1 - ib0) + 2 * (nz - jT) + nx + 2 * nz;
    status = lw_mesh_create(&m, n_nodes, n_elems, n_edges, err);
    if (status < 0) {
        lw_free(id);
        goto done;
    }
    m->x_left = -xr;
    m->x_right = xr;
    m->depth = h;
    for (int Jz = 0; Jz < NJ; ++Jz)
        for (int Ix = 0; Ix < NI; ++Ix) {
            int k = id[Ix + NI * Jz];
            if (k < 0)
                continue;
            m->x[k] = (Ix % 2 == 0) ? xs[Ix / 2] : 0.5 * (xs[Ix / 2] + xs[Ix / 2 + 1]);
            m->z[k] = (Jz % 2 == 0) ? zs[Jz / 2] : 0.5 * (zs[Jz / 2] + zs[Jz / 2 + 1]);
        }
    int e = 0, b = 0;
#define NODE(Ix, Jz) id[(Ix) + NI * (Jz)]
#define ADD_EDGE(tag, I0, J0, I1, J1)                                                          \
    do {                                                                                       \
        m->edge_nodes[3 * b] = NODE(I0, J0);                                                   \
        m->edge_nodes[3 * b + 1] = NODE(I1, J1);                                               \
        m->edge_nodes[3 * b + 2] = NODE(((I0) + (I1)) / 2, ((J0) + (J1)) / 2);                 \
        m->edge_tag[b++] = (tag);                                                              \
    } while (0)
    const int row_step = nz / 50 > 0 ? nz / 50 : 1;
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            if (i == 0 && p->progress && j % row_step == 0)
                p->progress(p->progress_user, j, nz);
            if (!FLUID(i, j))
                continue;
            int Ix = 2 * i, Jz = 2 * j;
            int *en = m->elem_nodes + 8 * e++;
            en[0] = NODE(Ix, Jz);
            en[1] = NODE(Ix + 2, Jz);
            en[2] = NODE(Ix + 2, Jz + 2);
            en[3] = NODE(Ix, Jz + 2);
            en[4] = NODE(Ix + 1, Jz);
            en[5] = NODE(Ix + 2, Jz + 1);
            en[6] = NODE(Ix + 1, Jz + 2);
            en[7] = NODE(Ix, Jz + 1);
            /* boundary sides, written counter-clockwise around the fluid */
            if (j == 0)
                ADD_EDGE(LW_BND_BED, Ix, Jz, Ix + 2, Jz);
            if (i == nx - 1)
                ADD_EDGE(LW_BND_RADIATION_RIGHT, Ix + 2, Jz, Ix + 2, Jz + 2);
            if (i == 0)
                ADD_EDGE(LW_BND_RADIATION_LEFT, Ix, Jz + 2, Ix, Jz);
            if (j == nz - 1)
                ADD_EDGE(LW_BND_FREE_SURFACE, Ix + 2, Jz + 2, Ix, Jz + 2);
            if (j == jT - 1 && i >= ib0 && i < ib1)
                ADD_EDGE(LW_BND_BODY, Ix + 2, Jz + 2, Ix, Jz + 2);
            if (i == ib0 - 1 && j >= jT)
                ADD_EDGE(LW_BND_BODY, Ix + 2, Jz, Ix + 2, Jz + 2);
            if (i == ib1 && j >= jT)
                ADD_EDGE(LW_BND_BODY, Ix, Jz + 2, Ix, Jz);
        }
#undef ADD_EDGE
#undef NODE
#undef FLUID
    lw_free(id);
    if (b != n_edges || e != n_elems) {
        status = lw_fail(err, LW_ENUMERIC, "rectangle mesher: counted %d edges, %d elements, made %d, %d",
                         n_edges, n_elems, b, e);
        goto done;
    }
    if (p->progress)
        p->progress(p->progress_user, nz, nz);
    *mesh = m;
    m = NULL;
    goto done;
too_many:
    status = lw_fail(err, LW_EINVAL, "rectangle mesher: more than %d grid lines (B %g, T %g, h %g, "
                     "x_r %g, shortest wavelength %g m, level %d)",
                     MAX_LINES, B, T, h, xr, lambda, p->refinement);
done:
    lw_mesh_free(&m);
    lw_free(xs);
    lw_free(zs);
    return status;
}
