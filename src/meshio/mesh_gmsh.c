/* mesh_gmsh.c: Gmsh MSH 2.2 ASCII reader (see mesh_gmsh.h).
 *
 * Design notes (invariants kept below):
 *  1. The file is read whole into one NUL-terminated buffer; lines are cut in place.
 *     Every message is prefixed "name:line: " with the 1-based line it concerns.
 *  2. A section's entry count is trusted only up to the number of lines left in the
 *     file for allocation (each MSH 2.2 entry is one line), so a hostile count cannot
 *     make a huge allocation; counts are bounded by INT_MAX / 8 for the index arithmetic.
 *  3. Sections are stored raw first and resolved at the end (node tags through a sorted
 *     tag table, physical names through a sorted (dim, tag) table), so their order in
 *     the file does not matter and duplicates are found by sorting, in O(n log n).
 *  4. Geometry checks that need a file line (inverted elements, boundary lines not on
 *     an element side, boundaries off their line) are done here; lw_mesh_validate is the
 *     final, independent check. */
#include "mesh_gmsh.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "geom.h"
#include "input_file.h"
#include "lw_alloc.h"

#define MAX_TOKENS 64      /* fields per line; an element line has 3 + tags + nodes */
#define MAX_ELEM_TAGS 32   /* Gmsh writes 2 (physical, elementary) plus partitions */
#define NAME_KEEP 48       /* characters of a physical name kept for messages */
/* Relative tolerance for "the node is on the line x = x_left" etc.: Gmsh writes 16
 * significant digits, so 1e-9 of the mesh extent is far above round-off and far
 * below any element size. */
#define GEOM_TOL_REL 1e-9

enum { GMSH_LINE3 = 8, GMSH_POINT = 15, GMSH_QUAD8 = 16 };

typedef struct {
    long long tag;
    double x, y;
    int line;
    int used; /* bit 1: by a quadrangle, bit 2: by a boundary line */
    int new_index;
} gnode;

typedef struct {
    long long tag;
    long long nodes[8];
    int type, line, phys;
} gelem;

typedef struct {
    int dim, tag, line;
    int boundary; /* enum lw_boundary, 0 when the name is not a boundary name */
    char name[NAME_KEEP + 1];
} gphys;

typedef struct {
    const char *name; /* file name for messages */
    char *buf;
    size_t len, pos;
    int line_no;        /* line number of the current line */
    long lines_total;   /* number of lines in the file */
    char *cur;          /* current line, NUL-terminated, '\r' stripped */
    char *tok[MAX_TOKENS + 1];
    int ntok;           /* MAX_TOKENS + 1 means "too many" */
    lw_error *err;
} reader;

static const char *const boundary_names[] = {NULL, "free_surface", "body", "bed",
                                             "radiation_left", "radiation_right"};

static int perr(reader *r, int line, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static int perr(reader *r, int line, int code, const char *fmt, ...)
{
    char text[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    return lw_fail(r->err, code, "%s:%d: %s", r->name, line, text);
}

/* Advance to the next line; 0 at end of file. */
static int next_line(reader *r)
{
    if (r->pos >= r->len)
        return 0;
    char *start = r->buf + r->pos;
    char *nl = memchr(start, '\n', r->len - r->pos);
    size_t n = nl ? (size_t)(nl - start) : r->len - r->pos;
    start[n] = '\0'; /* the buffer has one spare byte for the last line */
    if (n > 0 && start[n - 1] == '\r')
        start[n - 1] = '\0';
    r->pos += n + 1;
    r->line_no++;
    r->cur = start;
    return 1;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

/* Split the current line into whitespace-separated tokens (in place). */
static void tokenize(reader *r)
{
    r->ntok = 0;
    char *p = r->cur;
    while (*p) {
        while (is_space(*p))
            p++;
        if (!*p)
            break;
        if (r->ntok == MAX_TOKENS) {
            r->ntok = MAX_TOKENS + 1;
            return;
        }
        r->tok[r->ntok++] = p;
        while (*p && !is_space(*p))
            p++;
        if (*p)
            *p++ = '\0';
    }
}

static int is_blank(const char *s)
{
    while (is_space(*s))
        s++;
    return *s == '\0';
}

/* Trim trailing blanks of a section header line in place. */
static void trim_right(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && is_space(s[n - 1]))
        s[--n] = '\0';
}

static int parse_ll(const char *s, long long *v)
{
    char *end;
    errno = 0;
    long long x = strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE)
        return 0;
    *v = x;
    return 1;
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(x))
        return 0;
    /* strtod also takes hexadecimal floats: Gmsh never writes them */
    for (const char *p = s; *p; ++p)
        if (*p == 'x' || *p == 'X')
            return 0;
    *v = x;
    return 1;
}

/* The count line after a section header: an integer >= 0.  *capacity is the number of
 * entries worth allocating: at most the lines left in the file, since each entry is one
 * line and a shorter file ends with "unexpected end of file" before that. */
static int read_count(reader *r, const char *section, const char *what, long *count, long *capacity)
{
    if (!next_line(r))
        return perr(r, r->line_no, LW_EPARSE, "unexpected end of file in %s: the number of %s is missing",
                    section, what);
    tokenize(r);
    long long v;
    if (r->ntok != 1 || !parse_ll(r->tok[0], &v))
        return perr(r, r->line_no, LW_EPARSE, "%s: expected the number of %s (one integer), found '%.40s'",
                    section, what, r->ntok > 0 ? r->tok[0] : "");
    if (v < 0 || v > INT_MAX / 8)
        return perr(r, r->line_no, LW_EPARSE, "%s: number of %s %lld out of range (0 to %d)", section, what, v,
                    INT_MAX / 8);
    long left = r->lines_total - r->line_no;
    *count = (long)v;
    *capacity = v < left ? (long)v : left;
    return LW_OK;
}

/* Expect the line closing a section (e.g. "$EndNodes"). */
static int expect_end(reader *r, const char *section, const char *end_name, int open_line)
{
    if (!next_line(r))
        return perr(r, r->line_no, LW_EPARSE, "unexpected end of file: %s missing for %s opened at line %d",
                    end_name, section, open_line);
    trim_right(r->cur);
    if (strcmp(r->cur, end_name) != 0)
        return perr(r, r->line_no, LW_EPARSE, "expected %s (closing %s of line %d), found '%.40s'",
                    end_name, section, open_line, r->cur);
    return LW_OK;
}

static int read_mesh_format(reader *r)
{
    int open = r->line_no;
    if (!next_line(r))
        return perr(r, r->line_no, LW_EPARSE, "unexpected end of file in $MeshFormat");
    tokenize(r);
    if (r->ntok != 3)
        return perr(r, r->line_no, LW_EPARSE,
                    "$MeshFormat: expected 'version file-type data-size' (e.g. '2.2 0 8'), found %d fields",
                    r->ntok > MAX_TOKENS ? MAX_TOKENS : r->ntok);
    double version;
    long long file_type, data_size;
    if (!parse_double(r->tok[0], &version) || !parse_ll(r->tok[1], &file_type) ||
        !parse_ll(r->tok[2], &data_size))
        return perr(r, r->line_no, LW_EPARSE, "$MeshFormat: bad numbers '%.20s %.20s %.20s'", r->tok[0],
                    r->tok[1], r->tok[2]);
    if (fabs(version - 2.2) > 1e-9)
        return perr(r, r->line_no, LW_ENOTSUP,
                    "MSH version %.20s is not supported: only MSH 2.2 ASCII is read "
                    "(export with Mesh.MshFileVersion = 2.2;)", r->tok[0]);
    if (file_type != 0)
        return perr(r, r->line_no, LW_ENOTSUP,
                    "binary MSH (file-type %lld) is not supported: only ASCII (file-type 0) is read "
                    "(export with Mesh.Binary = 0;)", file_type);
    if (data_size != 8)
        return perr(r, r->line_no, LW_EPARSE, "$MeshFormat: data-size %lld (must be 8)", data_size);
    return expect_end(r, "$MeshFormat", "$EndMeshFormat", open);
}

/* One entry of a counted section: line i (of n) is r->cur, its place entries[i]. */
typedef int (*section_entry_fn)(reader *r, void *entries, long i, long n);

/* A counted section ($PhysicalNames, $Nodes, $Elements) after its header line: the count,
 * a zeroed array of cap entries of size bytes (*mem, note 2), entry() per line, *n_out the
 * entries read so far, then the end line.  what names the entries in the count and memory
 * messages ("physical names"), read in the end-of-file one ("names"). */
static int read_section(reader *r, const char *section, const char *end_tag, const char *what,
                        const char *read, size_t size, section_entry_fn entry, void **mem,
                        long *n_out)
{
    int open = r->line_no;
    long n = 0, cap = 0;
    LW_TRY(read_count(r, section, what, &n, &cap));
    *mem = lw_calloc((size_t)cap, size);
    if (!*mem)
        return lw_fail(r->err, LW_ENOMEM, "%s: out of memory for %ld %s", r->name, n, what);
    *n_out = 0;
    for (long i = 0; i < n; ++i) {
        if (!next_line(r))
            return perr(r, r->line_no, LW_EPARSE, "unexpected end of file in %s, %ld of %ld %s read",
                        section, i, n, read);
        if (i >= cap) /* cannot happen: cap = min(count, lines left) (note 2) */
            return perr(r, r->line_no, LW_EPARSE, "unexpected end of file (%ld entries expected)", n);
        LW_TRY(entry(r, *mem, i, n));
        *n_out = i + 1;
    }
    return expect_end(r, section, end_tag, open);
}

static int cmp_phys(const void *a, const void *b)
{
    const gphys *p = a, *q = b;
    if (p->dim != q->dim)
        return p->dim < q->dim ? -1 : 1;
    if (p->tag != q->tag)
        return p->tag < q->tag ? -1 : 1;
    return p->line < q->line ? -1 : (p->line > q->line);
}

static int physical_name_entry(reader *r, void *entries, long i, long n)
{
    gphys *ph = entries;
    /* dim tag "name": the name may hold blanks, so this line is parsed by hand */
    char *p = r->cur, *end;
    long long dim, tag;
    errno = 0;
    dim = strtoll(p, &end, 10);
    int ok = end != p && is_space(*end) && errno != ERANGE;
    p = end;
    if (ok) {
        errno = 0;
        tag = strtoll(p, &end, 10);
        ok = end != p && is_space(*end) && errno != ERANGE;
        p = end;
    }
    if (!ok)
        return perr(r, r->line_no, LW_EPARSE,
                    "$PhysicalNames: expected 'dim tag \"name\"' (%ld of %ld), found '%.40s'", i + 1, n,
                    r->cur);
    if (dim < 0 || dim > 3 || tag < 1 || tag > INT_MAX)
        return perr(r, r->line_no, LW_EPARSE,
                    "$PhysicalNames: dimension %lld (must be 0..3) or tag %lld (must be >= 1) out of range",
                    dim, tag);
    while (is_space(*p))
        p++;
    char *q = p + strlen(p);
    while (q > p && is_space(q[-1]))
        q--;
    if (q - p < 2 || *p != '"' || q[-1] != '"')
        return perr(r, r->line_no, LW_EPARSE, "$PhysicalNames: the name must be in double quotes, found '%.40s'",
                    p);
    p++;
    q--;
    size_t len = (size_t)(q - p);
    gphys *g = &ph[i];
    g->dim = (int)dim;
    g->tag = (int)tag;
    g->line = r->line_no;
    memcpy(g->name, p, len < NAME_KEEP ? len : NAME_KEEP);
    g->name[len < NAME_KEEP ? len : NAME_KEEP] = '\0';
    g->boundary = 0;
    for (int b = LW_BND_FREE_SURFACE; b <= LW_BND_RADIATION_RIGHT; ++b)
        if (len == strlen(boundary_names[b]) && memcmp(p, boundary_names[b], len) == 0)
            g->boundary = b;
    return LW_OK;
}

static int read_physical_names(reader *r, gphys **out, long *n_out)
{
    void *mem = NULL;
    int st = read_section(r, "$PhysicalNames", "$EndPhysicalNames", "physical names", "names",
                          sizeof(gphys), physical_name_entry, &mem, n_out);
    if (mem)
        *out = mem;
    return st;
}

static int node_entry(reader *r, void *entries, long i, long n)
{
    gnode *nd = entries;
    tokenize(r);
    if (r->ntok != 4)
        return perr(r, r->line_no, LW_EPARSE,
                    "$Nodes: expected 'tag x y z' (node %ld of %ld), found %d fields", i + 1, n,
                    r->ntok > MAX_TOKENS ? MAX_TOKENS : r->ntok);
    long long tag;
    double x, y, z;
    if (!parse_ll(r->tok[0], &tag) || tag < 1)
        return perr(r, r->line_no, LW_EPARSE, "$Nodes: bad node tag '%.40s' (must be an integer >= 1)",
                    r->tok[0]);
    for (int k = 1; k <= 3; ++k) {
        double *dst = k == 1 ? &x : k == 2 ? &y : &z;
        if (!parse_double(r->tok[k], dst))
            return perr(r, r->line_no, LW_EPARSE, "$Nodes: node %lld: bad coordinate '%.40s' (must be a finite number)",
                        tag, r->tok[k]);
    }
    if (fabs(z) > GEOM_TOL_REL * (1.0 + fabs(x) + fabs(y)))
        return perr(r, r->line_no, LW_EPARSE,
                    "$Nodes: node %lld has Gmsh z = %g: the section must lie in the plane z = 0 "
                    "(its vertical coordinate is Gmsh y)", tag, z);
    nd[i].tag = tag;
    nd[i].x = x;
    nd[i].y = y;
    nd[i].line = r->line_no;
    nd[i].new_index = -1;
    return LW_OK;
}

static int read_nodes(reader *r, gnode **out, long *n_out)
{
    void *mem = NULL;
    int st = read_section(r, "$Nodes", "$EndNodes", "nodes", "nodes",
                          sizeof(gnode), node_entry, &mem, n_out);
    if (mem)
        *out = mem;
    return st;
}

static const char *element_type_name(long long type)
{
    switch (type) {
    case 1: return "2-node line";
    case 2: return "3-node triangle";
    case 3: return "4-node quadrangle";
    case 4: return "4-node tetrahedron";
    case 5: return "8-node hexahedron";
    case 8: return "3-node line";
    case 9: return "6-node triangle";
    case 10: return "9-node quadrangle";
    case 15: return "point";
    case 16: return "8-node quadrangle";
    case 21: return "10-node triangle";
    case 26: return "4-node line";
    default: return "element";
    }
}

static int element_entry(reader *r, void *entries, long i, long n)
{
    gelem *el = entries;
    tokenize(r);
    long long tag, type, ntags;
    if (r->ntok < 3 || r->ntok > MAX_TOKENS || !parse_ll(r->tok[0], &tag) ||
        !parse_ll(r->tok[1], &type) || !parse_ll(r->tok[2], &ntags))
        return perr(r, r->line_no, LW_EPARSE,
                    "$Elements: expected 'tag type ntags tags... nodes...' (element %ld of %ld), found '%.40s'",
                    i + 1, n, r->ntok > 0 ? r->tok[0] : "");
    if (tag < 1)
        return perr(r, r->line_no, LW_EPARSE, "$Elements: element tag %lld (must be >= 1)", tag);
    int nn = type == GMSH_QUAD8 ? 8 : type == GMSH_LINE3 ? 3 : type == GMSH_POINT ? 1 : 0;
    if (nn == 0)
        return perr(r, r->line_no, LW_ENOTSUP,
                    "element %lld has type %lld (%s), which is not supported: leeward reads 8-node "
                    "quadrangles (type 16), 3-node lines (type 8) and points (type 15, ignored); "
                    "mesh with Mesh.ElementOrder = 2; Mesh.SecondOrderIncomplete = 1; and recombined quads",
                    tag, type, element_type_name(type));
    if (ntags < 0 || ntags > MAX_ELEM_TAGS)
        return perr(r, r->line_no, LW_EPARSE, "$Elements: element %lld has %lld tags (allowed 0..%d)", tag,
                    ntags, MAX_ELEM_TAGS);
    int want = 3 + (int)ntags + nn;
    if (r->ntok != want)
        return perr(r, r->line_no, LW_EPARSE,
                    "$Elements: element %lld (%s, %lld tags) needs %d fields, found %d", tag,
                    element_type_name(type), ntags, want, r->ntok);
    long long phys = 0;
    for (int k = 0; k < ntags; ++k) {
        long long v;
        if (!parse_ll(r->tok[3 + k], &v))
            return perr(r, r->line_no, LW_EPARSE, "$Elements: element %lld: bad tag '%.40s'", tag,
                        r->tok[3 + k]);
        if (k == 0)
            phys = v;
    }
    if (phys < 0 || phys > INT_MAX)
        return perr(r, r->line_no, LW_EPARSE, "$Elements: element %lld: physical tag %lld (must be >= 0)",
                    tag, phys);
    gelem *e = &el[i];
    e->tag = tag;
    e->type = (int)type;
    e->line = r->line_no;
    e->phys = (int)phys;
    for (int k = 0; k < nn; ++k) {
        long long v;
        if (!parse_ll(r->tok[3 + ntags + k], &v) || v < 1)
            return perr(r, r->line_no, LW_EPARSE, "$Elements: element %lld: bad node tag '%.40s'", tag,
                        r->tok[3 + ntags + k]);
        e->nodes[k] = v;
    }
    return LW_OK;
}

static int read_elements(reader *r, gelem **out, long *n_out)
{
    void *mem = NULL;
    int st = read_section(r, "$Elements", "$EndElements", "elements", "elements",
                          sizeof(gelem), element_entry, &mem, n_out);
    if (mem)
        *out = mem;
    return st;
}

/* Skip an unknown section up to its $End line. */
static int skip_section(reader *r, const char *header)
{
    int open = r->line_no;
    char end_name[80];
    snprintf(end_name, sizeof end_name, "$End%.60s", header + 1);
    while (next_line(r)) {
        trim_right(r->cur);
        if (strcmp(r->cur, end_name) == 0)
            return LW_OK;
    }
    return perr(r, r->line_no, LW_EPARSE, "unexpected end of file: %s missing for %.60s opened at line %d",
                end_name, header, open);
}

typedef struct {
    long long tag;
    long index;
} tag_index;

static int cmp_tag_index(const void *a, const void *b)
{
    const tag_index *p = a, *q = b;
    if (p->tag != q->tag)
        return p->tag < q->tag ? -1 : 1;
    return p->index < q->index ? -1 : (p->index > q->index);
}

static long find_tag(const tag_index *t, long n, long long tag)
{
    long lo = 0, hi = n - 1;
    while (lo <= hi) {
        long mid = lo + (hi - lo) / 2;
        if (t[mid].tag == tag)
            return t[mid].index;
        if (t[mid].tag < tag)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

static const gphys *find_phys(const gphys *ph, long n, int dim, int tag)
{
    long lo = 0, hi = n - 1;
    while (lo <= hi) {
        long mid = lo + (hi - lo) / 2;
        if (ph[mid].dim == dim && ph[mid].tag == tag) {
            while (mid > 0 && ph[mid - 1].dim == dim && ph[mid - 1].tag == tag)
                mid--;
            return &ph[mid];
        }
        if (ph[mid].dim < dim || (ph[mid].dim == dim && ph[mid].tag < tag))
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return NULL;
}

/* Refuse inverted or degenerate quadrangles with the file line: the same check as
 * lw_mesh_validate (geom.h), which runs again on the whole mesh at the end. */
static int check_element_jacobian(reader *r, const gelem *e, const double *xe, const double *ze)
{
    double det, xi, eta;
    int q = lw_geom_q8_check(xe, ze, &det, &xi, &eta);
    if (q < 0)
        return LW_OK;
    if (det < 0 && q == 4)
        return perr(r, e->line, LW_EINVAL,
                    "element %lld is inverted: det J = %.6g < 0 at its centre (corners must be "
                    "counter-clockwise in (x, z = Gmsh y); leeward does not flip elements)",
                    e->tag, det);
    return perr(r, e->line, LW_EINVAL,
                "element %lld is %s: det J = %.6g at Gauss point (%.3f, %.3f) (must be > 0)",
                e->tag, det < 0 ? "inverted or distorted" : "degenerate", det, xi, eta);
}

typedef struct {
    int lo, hi, mid; /* corner node indices sorted, then the mid-side node */
    int first;       /* the corner the side leaves from counter-clockwise */
    long elem;
    long gelem;      /* index of the quadrangle in the parsed elements (its tag, line) */
    int has_line;    /* a boundary line lies on this side */
} side_key;

static int cmp_side(const void *a, const void *b)
{
    const side_key *p = a, *q = b;
    if (p->lo != q->lo)
        return p->lo < q->lo ? -1 : 1;
    if (p->hi != q->hi)
        return p->hi < q->hi ? -1 : 1;
    return p->elem < q->elem ? -1 : (p->elem > q->elem);
}

/* First side with corners (lo, hi) in the sorted list, or -1. */
static long find_side(const side_key *s, long n, int lo, int hi)
{
    long a = 0, b = n;
    while (a < b) {
        long m = a + (b - a) / 2;
        if (s[m].lo < lo || (s[m].lo == lo && s[m].hi < hi))
            a = m + 1;
        else
            b = m;
    }
    return a < n && s[a].lo == lo && s[a].hi == hi ? a : -1;
}

typedef struct {
    gnode *nodes;
    gelem *elems;
    gphys *phys;
    tag_index *node_tags, *elem_tags;
    side_key *sides;
    long n_nodes, n_elems, n_phys;
} parsed;

static void parsed_free(parsed *p)
{
    lw_free(p->nodes);
    lw_free(p->elems);
    lw_free(p->phys);
    lw_free(p->node_tags);
    lw_free(p->elem_tags);
    lw_free(p->sides);
}

/* Read all sections into p (raw: tags are resolved by build_mesh). */
static int parse_sections(reader *r, parsed *p)
{
    int have_format = 0, line_nodes = 0, line_elems = 0, line_phys = 0;
    while (next_line(r)) {
        if (is_blank(r->cur))
            continue;
        trim_right(r->cur);
        char *h = r->cur;
        while (is_space(*h))
            h++;
        if (!have_format) {
            if (strcmp(h, "$MeshFormat") != 0)
                /* nothing of a file that is not a mesh is quoted (it may be any file) */
                return perr(r, r->line_no, LW_EPARSE,
                            "not a Gmsh MSH file: expected $MeshFormat as the first line that "
                            "is not blank");
            have_format = 1;
            LW_TRY(read_mesh_format(r));
            continue;
        }
        if (h[0] != '$')
            return perr(r, r->line_no, LW_EPARSE, "expected a section header ($Name), found '%.40s'", h);
        int *seen = strcmp(h, "$Nodes") == 0           ? &line_nodes
                    : strcmp(h, "$Elements") == 0      ? &line_elems
                    : strcmp(h, "$PhysicalNames") == 0 ? &line_phys
                                                       : NULL;
        if (strcmp(h, "$MeshFormat") == 0)
            return perr(r, r->line_no, LW_EPARSE, "second $MeshFormat section");
        if (!seen) {
            if (strncmp(h, "$End", 4) == 0)
                return perr(r, r->line_no, LW_EPARSE, "%.40s without its section", h);
            LW_TRY(skip_section(r, h));
            continue;
        }
        if (*seen)
            return perr(r, r->line_no, LW_EPARSE, "second %s section (the first is at line %d)", h, *seen);
        *seen = r->line_no;
        if (seen == &line_nodes)
            LW_TRY(read_nodes(r, &p->nodes, &p->n_nodes));
        else if (seen == &line_elems)
            LW_TRY(read_elements(r, &p->elems, &p->n_elems));
        else
            LW_TRY(read_physical_names(r, &p->phys, &p->n_phys));
    }
    if (!have_format)
        return perr(r, r->line_no, LW_EPARSE, "empty file: not a Gmsh MSH file (no $MeshFormat)");
    const char *missing = !line_nodes ? "$Nodes" : !line_elems ? "$Elements" : !line_phys ? "$PhysicalNames" : NULL;
    if (missing)
        return perr(r, r->line_no, LW_EPARSE, "end of file: missing section %s", missing);
    return LW_OK;
}

/* Resolve tags, renumber nodes, build and check the mesh. */
static int build_mesh(reader *r, parsed *p, double depth_hint, lw_mesh **out)
{
    /* node tags: sorted table, duplicates refused */
    p->node_tags = lw_malloc((size_t)(p->n_nodes ? p->n_nodes : 1) * sizeof *p->node_tags);
    p->elem_tags = lw_malloc((size_t)(p->n_elems ? p->n_elems : 1) * sizeof *p->elem_tags);
    if (!p->node_tags || !p->elem_tags)
        return lw_fail(r->err, LW_ENOMEM, "%s: out of memory for the tag tables", r->name);
    for (long i = 0; i < p->n_nodes; ++i)
        p->node_tags[i] = (tag_index){p->nodes[i].tag, i};
    qsort(p->node_tags, (size_t)p->n_nodes, sizeof *p->node_tags, cmp_tag_index);
    for (long i = 1; i < p->n_nodes; ++i)
        if (p->node_tags[i].tag == p->node_tags[i - 1].tag)
            return perr(r, p->nodes[p->node_tags[i].index].line, LW_EPARSE,
                        "duplicate node tag %lld (first defined at line %d)", p->node_tags[i].tag,
                        p->nodes[p->node_tags[i - 1].index].line);
    for (long i = 0; i < p->n_elems; ++i)
        p->elem_tags[i] = (tag_index){p->elems[i].tag, i};
    qsort(p->elem_tags, (size_t)p->n_elems, sizeof *p->elem_tags, cmp_tag_index);
    for (long i = 1; i < p->n_elems; ++i)
        if (p->elem_tags[i].tag == p->elem_tags[i - 1].tag)
            return perr(r, p->elems[p->elem_tags[i].index].line, LW_EPARSE,
                        "duplicate element tag %lld (first defined at line %d)", p->elem_tags[i].tag,
                        p->elems[p->elem_tags[i - 1].index].line);
    qsort(p->phys, (size_t)p->n_phys, sizeof *p->phys, cmp_phys);
    for (long i = 1; i < p->n_phys; ++i)
        if (p->phys[i].dim == p->phys[i - 1].dim && p->phys[i].tag == p->phys[i - 1].tag)
            return perr(r, p->phys[i].line, LW_EPARSE,
                        "duplicate physical tag %d of dimension %d (first defined at line %d)", p->phys[i].tag,
                        p->phys[i].dim, p->phys[i - 1].line);

    /* element nodes: resolve and mark; boundary lines get their group */
    long n_quads = 0, n_lines = 0;
    int lines_in[LW_BND_RADIATION_RIGHT + 1] = {0};
    for (long i = 0; i < p->n_elems; ++i) {
        gelem *e = &p->elems[i];
        if (e->type == GMSH_POINT)
            continue;
        int nn = e->type == GMSH_QUAD8 ? 8 : 3;
        for (int k = 0; k < nn; ++k) {
            long idx = find_tag(p->node_tags, p->n_nodes, e->nodes[k]);
            if (idx < 0)
                return perr(r, e->line, LW_EPARSE, "element %lld refers to node tag %lld, which is not in $Nodes",
                            e->tag, e->nodes[k]);
            e->nodes[k] = idx; /* from here on: index into p->nodes */
            for (int m = 0; m < k; ++m)
                if (e->nodes[m] == idx)
                    return perr(r, e->line, LW_EINVAL, "element %lld uses node %lld twice (degenerate)", e->tag,
                                p->nodes[idx].tag);
            p->nodes[idx].used |= e->type == GMSH_QUAD8 ? 1 : 2;
        }
        if (e->type == GMSH_QUAD8) {
            n_quads++;
            continue;
        }
        n_lines++;
        const gphys *g = e->phys > 0 ? find_phys(p->phys, p->n_phys, 1, e->phys) : NULL;
        if (e->phys == 0)
            return perr(r, e->line, LW_EPARSE,
                        "boundary line element %lld has no physical group (it must be in free_surface, body, "
                        "bed, radiation_left or radiation_right)", e->tag);
        if (!g)
            return perr(r, e->line, LW_EPARSE,
                        "boundary line element %lld has physical tag %d, which has no name of dimension 1 in "
                        "$PhysicalNames", e->tag, e->phys);
        if (!g->boundary)
            return perr(r, e->line, LW_EPARSE,
                        "boundary line element %lld is in physical group '%s' (tag %d, line %d); allowed: "
                        "free_surface, body, bed, radiation_left, radiation_right", e->tag, g->name, g->tag,
                        g->line);
        e->phys = -g->boundary; /* from here on: minus the boundary kind */
        lines_in[g->boundary]++;
    }
    if (n_quads == 0)
        return perr(r, r->line_no, LW_EPARSE, "no 8-node quadrangles (type 16) in $Elements: nothing to solve on");
    for (int b = LW_BND_FREE_SURFACE; b <= LW_BND_RADIATION_RIGHT; ++b)
        if (!lines_in[b])
            return perr(r, r->line_no, LW_EPARSE, "no boundary lines in group '%s'", boundary_names[b]);

    /* renumber: $Nodes order, used nodes only; a node on boundary lines only is refused */
    int n_used = 0;
    double extent = 0.0;
    for (long i = 0; i < p->n_nodes; ++i) {
        gnode *nd = &p->nodes[i];
        if (nd->used == 2)
            return perr(r, nd->line, LW_EINVAL,
                        "node %lld is on a boundary line but in no quadrangle (not connected to the fluid)",
                        nd->tag);
        if (nd->used) {
            nd->new_index = n_used++;
            extent = fmax(extent, fmax(fabs(nd->x), fabs(nd->y)));
        }
    }
    const double tol = GEOM_TOL_REL * extent;

    lw_mesh *mesh = NULL;
    LW_TRY(lw_mesh_create(&mesh, n_used, (int)n_quads, (int)n_lines, r->err));
    *out = mesh;
    for (long i = 0; i < p->n_nodes; ++i)
        if (p->nodes[i].new_index >= 0) {
            mesh->x[p->nodes[i].new_index] = p->nodes[i].x;
            mesh->z[p->nodes[i].new_index] = p->nodes[i].y; /* z = Gmsh y */
        }
    p->sides = lw_malloc((size_t)n_quads * 4 * sizeof *p->sides);
    if (!p->sides)
        return lw_fail(r->err, LW_ENOMEM, "%s: out of memory for %ld element sides", r->name, n_quads * 4);
    long q = 0, l = 0;
    for (long i = 0; i < p->n_elems; ++i) {
        const gelem *e = &p->elems[i];
        if (e->type == GMSH_QUAD8) {
            double xe[8], ze[8];
            int *en = &mesh->elem_nodes[8 * q];
            for (int k = 0; k < 8; ++k) {
                en[k] = p->nodes[e->nodes[k]].new_index;
                xe[k] = mesh->x[en[k]];
                ze[k] = mesh->z[en[k]];
            }
            LW_TRY(check_element_jacobian(r, e, xe, ze));
            for (int s = 0; s < 4; ++s) {
                int a = en[s], b = en[(s + 1) % 4];
                p->sides[4 * q + s] = (side_key){a < b ? a : b, a < b ? b : a, en[4 + s], a, q, i, 0};
            }
            q++;
        } else if (e->type == GMSH_LINE3) {
            for (int k = 0; k < 3; ++k)
                mesh->edge_nodes[3 * l + k] = p->nodes[e->nodes[k]].new_index;
            mesh->edge_tag[l] = -e->phys;
            l++;
        }
    }
    qsort(p->sides, (size_t)(4 * n_quads), sizeof *p->sides, cmp_side);

    /* boundary lines lie on exactly one element side, with the same mid-side node */
    double xl = HUGE_VAL, xr = -HUGE_VAL, bed = HUGE_VAL, xmin = HUGE_VAL, xmax = -HUGE_VAL, zmin = HUGE_VAL;
    for (int i = 0; i < mesh->n_nodes; ++i) {
        xmin = fmin(xmin, mesh->x[i]);
        xmax = fmax(xmax, mesh->x[i]);
        zmin = fmin(zmin, mesh->z[i]);
    }
    l = 0;
    for (long i = 0; i < p->n_elems; ++i) {
        const gelem *e = &p->elems[i];
        if (e->type != GMSH_LINE3)
            continue;
        const int *ed = &mesh->edge_nodes[3 * l];
        int kind = mesh->edge_tag[l];
        l++;
        int lo = ed[0] < ed[1] ? ed[0] : ed[1], hi = ed[0] < ed[1] ? ed[1] : ed[0];
        long s = find_side(p->sides, 4 * n_quads, lo, hi);
        if (s < 0)
            return perr(r, e->line, LW_EINVAL,
                        "boundary line element %lld (%s): its end nodes %lld, %lld are not the corners of "
                        "one quadrangle side", e->tag, boundary_names[kind], p->nodes[e->nodes[0]].tag,
                        p->nodes[e->nodes[1]].tag);
        if (s + 1 < 4 * n_quads && p->sides[s + 1].lo == lo && p->sides[s + 1].hi == hi)
            return perr(r, e->line, LW_EINVAL,
                        "boundary line element %lld (%s) lies on a side shared by two quadrangles (an "
                        "interior line, not a boundary)", e->tag, boundary_names[kind]);
        if (p->sides[s].mid != ed[2])
            return perr(r, e->line, LW_EINVAL,
                        "boundary line element %lld (%s): middle node %lld is not the mid-side node of "
                        "its quadrangle side", e->tag, boundary_names[kind], p->nodes[e->nodes[2]].tag);
        p->sides[s].has_line = 1;
        /* orient the edge counter-clockwise around the fluid (fluid on its left), as its
         * element side runs, whatever the direction of the Gmsh curve */
        if (p->sides[s].first != ed[0]) {
            int *edw = &mesh->edge_nodes[3 * (l - 1)];
            edw[1] = edw[0];
            edw[0] = p->sides[s].first;
        }
        for (int k = 0; k < 3; ++k) {
            double x = mesh->x[ed[k]], z = mesh->z[ed[k]];
            if (kind == LW_BND_RADIATION_LEFT)
                xl = fmin(xl, x);
            else if (kind == LW_BND_RADIATION_RIGHT)
                xr = fmax(xr, x);
            else if (kind == LW_BND_BED)
                bed = fmin(bed, z);
            else if (kind == LW_BND_FREE_SURFACE && fabs(z) > tol)
                return perr(r, e->line, LW_EINVAL,
                            "free_surface line element %lld: node %lld at z = %.10g (the still water line "
                            "is z = Gmsh y = 0)", e->tag, p->nodes[e->nodes[k]].tag, z);
        }
    }
    /* a side of one quadrangle only is on the boundary of the fluid: it must carry a
     * boundary line.  One without is an interior free edge: a hole (a missing quadrangle)
     * or a crack (sides split with no boundary line), which the solver would otherwise
     * treat as a rigid wall without saying so. */
    for (long a = 0; a < 4 * n_quads;) {
        long b = a + 1;
        while (b < 4 * n_quads && p->sides[b].lo == p->sides[a].lo && p->sides[b].hi == p->sides[a].hi)
            b++;
        if (b - a == 1 && !p->sides[a].has_line) {
            const side_key *sk = &p->sides[a];
            const gelem *qe = &p->elems[sk->gelem];
            int n0 = sk->first, n1 = sk->first == sk->lo ? sk->hi : sk->lo;
            long long t0 = 0, t1 = 0;
            for (long k = 0; k < p->n_nodes; ++k) {
                if (p->nodes[k].new_index == n0)
                    t0 = p->nodes[k].tag;
                if (p->nodes[k].new_index == n1)
                    t1 = p->nodes[k].tag;
            }
            return perr(r, qe->line, LW_EINVAL,
                        "quadrangle element %lld: its side from node %lld (%.10g, %.10g) to node %lld "
                        "(%.10g, %.10g) belongs to this quadrangle only but no boundary line lies on it: an "
                        "interior free edge (a hole or a crack in the mesh).  Every free side must be a "
                        "free_surface, body, bed, radiation_left or radiation_right line; merge the "
                        "duplicated nodes or fill the hole", qe->tag, t0, mesh->x[n0], mesh->z[n0], t1,
                        mesh->x[n1], mesh->z[n1]);
        }
        a = b;
    }
    /* radiation boundaries are the vertical lines x = x_left, x_right at the mesh's
     * extreme x; the bed is the horizontal line z = -depth at its lowest z */
    l = 0;
    for (long i = 0; i < p->n_elems; ++i) {
        const gelem *e = &p->elems[i];
        if (e->type != GMSH_LINE3)
            continue;
        const int *ed = &mesh->edge_nodes[3 * l];
        int kind = mesh->edge_tag[l];
        l++;
        for (int k = 0; k < 3; ++k) {
            double x = mesh->x[ed[k]], z = mesh->z[ed[k]];
            double off = kind == LW_BND_RADIATION_LEFT    ? x - xl
                         : kind == LW_BND_RADIATION_RIGHT ? xr - x
                         : kind == LW_BND_BED             ? z - bed
                                                          : 0.0;
            if (off > tol)
                return perr(r, e->line, LW_EINVAL,
                            "%s line element %lld: node %lld at (x, z) = (%.10g, %.10g) is %.3g off the "
                            "straight %s line", boundary_names[kind], e->tag, p->nodes[e->nodes[k]].tag, x, z,
                            off, kind == LW_BND_BED ? "horizontal" : "vertical");
        }
    }
    if (xl > xmin + tol || xr < xmax - tol || bed > zmin + tol)
        return perr(r, r->line_no, LW_EINVAL,
                    "the mesh extends beyond its boundaries: x in [%.10g, %.10g], z >= %.10g, but "
                    "radiation_left is at x = %.10g, radiation_right at x = %.10g, bed at z = %.10g",
                    xmin, xmax, zmin, xl, xr, bed);
    if (!(bed < -tol) || !(xl < xr))
        return perr(r, r->line_no, LW_EINVAL, "bed at z = %.10g (must be below z = 0) or x_left %.10g >= x_right %.10g",
                    bed, xl, xr);
    mesh->x_left = xl;
    mesh->x_right = xr;
    mesh->depth = -bed;
    if (depth_hint > 0 && fabs(mesh->depth - depth_hint) > 1e-6 * depth_hint)
        return lw_fail(r->err, LW_EINVAL, "%s:%d: the mesh's bed is at depth %.10g m but the case's depth is %.10g m "
                       "(they must agree within 1e-6 relative)", r->name, r->line_no, mesh->depth, depth_hint);
    int st = lw_mesh_validate(mesh, r->err);
    if (st < 0)
        return lw_error_prefix(r->err, "%s: ", r->name);
    return LW_OK;
}

int lw_mesh_read_gmsh_buffer(lw_mesh **mesh, const char *name, const char *data, size_t size,
                             double depth_hint, lw_error *err)
{
    if (!mesh)
        return lw_fail(err, LW_EINVAL, "lw_mesh_read_gmsh: mesh pointer is NULL");
    *mesh = NULL;
    if (!name)
        name = "(mesh)";
    if (!data && size > 0)
        return lw_fail(err, LW_EINVAL, "%s: data pointer is NULL", name);
    if (size >= (size_t)LONG_MAX - 1)
        return lw_fail(err, LW_EINVAL, "%s: file too large (%zu bytes)", name, size);
    reader r = {.name = name, .err = err};
    r.buf = lw_malloc(size + 1);
    if (!r.buf)
        return lw_fail(err, LW_ENOMEM, "%s: out of memory for %zu bytes", name, size);
    if (size)
        memcpy(r.buf, data, size);
    r.buf[size] = '\0';
    r.len = size;
    long lines = 0;
    for (size_t i = 0; i < size; ++i) {
        if (r.buf[i] == '\0') {
            lw_free(r.buf);
            return lw_fail(err, LW_EPARSE, "%s:%ld: NUL byte: not a text (ASCII MSH) file", name, lines + 1);
        }
        lines += r.buf[i] == '\n';
    }
    r.lines_total = lines + (size > 0 && r.buf[size - 1] != '\n');
    parsed p = {0};
    lw_mesh *m = NULL;
    int st = parse_sections(&r, &p);
    if (st >= 0)
        st = build_mesh(&r, &p, depth_hint, &m);
    parsed_free(&p);
    lw_free(r.buf);
    if (st < 0) {
        lw_mesh_free(&m);
        return st;
    }
    *mesh = m;
    return LW_OK;
}

int lw_mesh_read_gmsh(lw_mesh **mesh, const char *path, double depth_hint, lw_error *err)
{
    if (!mesh)
        return lw_fail(err, LW_EINVAL, "lw_mesh_read_gmsh: mesh pointer is NULL");
    *mesh = NULL;
    if (!path)
        return lw_fail(err, LW_EINVAL, "lw_mesh_read_gmsh: path is NULL");
    char *buf = NULL;
    size_t len = 0;
    int rs = lw_input_read(path, LW_MESH_FILE_MAX_BYTES, "mesh", &buf, &len, err);
    if (rs < 0)
        return rs;
    int st = lw_mesh_read_gmsh_buffer(mesh, path, buf, len, depth_hint, err);
    lw_free(buf);
    return st;
}

/* one line into buf (at most size - 1 characters kept; the rest of a longer line is skipped,
 * *whole = 0); 0 at the end of the file */
static int stream_line(FILE *f, char *buf, size_t size, int *whole)
{
    if (!fgets(buf, (int)size, f))
        return 0;
    size_t n = strlen(buf);
    *whole = 1;
    if (n > 0 && buf[n - 1] == '\n') {
        buf[--n] = '\0';
    } else if (!feof(f)) {
        *whole = 0;
        int ch;
        while ((ch = fgetc(f)) != EOF && ch != '\n')
            ;
    }
    while (n > 0 && (is_space(buf[n - 1]) || buf[n - 1] == '\r'))
        buf[--n] = '\0';
    return 1;
}

long lw_mesh_gmsh_declared_nodes(const char *path)
{
    if (!path)
        return -1;
    /* as lw_input_read: O_NONBLOCK so that a FIFO does not block the open, and only a regular
     * file within the mesh size limit is scanned (/dev/zero is an endless line); everything
     * else is left to the reader to refuse */
    int fd = open(path, O_RDONLY | O_NONBLOCK);
    if (fd < 0)
        return -1;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size < 0 ||
        (unsigned long long)st.st_size > (unsigned long long)LW_MESH_FILE_MAX_BYTES) {
        close(fd);
        return -1;
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        return -1;
    }
    char line[256];
    int whole;
    long count = -1;
    while (stream_line(f, line, sizeof line, &whole)) {
        if (!whole || strcmp(line, "$Nodes") != 0)
            continue;
        if (stream_line(f, line, sizeof line, &whole) && whole) {
            char *p = line, *end;
            while (is_space(*p))
                p++;
            errno = 0;
            long long v = strtoll(p, &end, 10);
            if (end != p && *end == '\0' && errno == 0 && v >= 0 && v <= LONG_MAX)
                count = (long)v;
        }
        break;
    }
    fclose(f);
    return count;
}
