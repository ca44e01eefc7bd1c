/* mesh.h: the finite-element mesh of the fluid region of a 2D section.
 * Eight-node serendipity quadrilaterals, node order as Gmsh type 16: corners 0..3
 * counter-clockwise, then mid-side nodes 4 (0-1), 5 (1-2), 6 (2-3), 7 (3-0).
 * Boundary edges are three-node lines (Gmsh type 8): end, end, middle, tagged
 * with the boundary they lie on. */
#ifndef LW_MESH_H
#define LW_MESH_H

#include "lw_error.h"
#include "hydro_types.h"

enum lw_boundary {
    LW_BND_FREE_SURFACE = 1,
    LW_BND_BODY = 2,
    LW_BND_BED = 3,
    LW_BND_RADIATION_LEFT = 4,
    LW_BND_RADIATION_RIGHT = 5
};

/* Radiation condition at x = x_left, x_right (the FEM plan's option; the mesher's
 * automatic radiation distance depends on it). */
enum lw_radiation_kind {
    LW_RADIATION_DTN = 0,   /* exact eigenfunction-expansion Dirichlet-to-Neumann map */
    LW_RADIATION_DAMPER = 1 /* plane damper d phi/dn = i k phi (seed eq. 8/15) */
};

typedef struct lw_mesh {
    int n_nodes;
    double *x, *z;   /* node coordinates, m */
    int n_elems;
    int *elem_nodes; /* 8 per element */
    int n_edges;
    int *edge_nodes; /* 3 per boundary edge: end, end, middle */
    int *edge_tag;   /* enum lw_boundary per edge */
    double x_left, x_right; /* radiation boundaries x = -X_R, +X_R (the mesh's extreme x) */
    double depth;           /* h: the bed is z = -depth */
} lw_mesh;

/* Allocate an empty mesh with room for the given counts (arrays zeroed). */
int lw_mesh_create(lw_mesh **mesh, int n_nodes, int n_elems, int n_edges, lw_error *err);
void lw_mesh_free(lw_mesh **mesh);

/* Check a mesh: positive Jacobian at every element's Gauss points (refuses inverted or
 * degenerate elements with element number, point and det J), every node used, every
 * boundary edge on its boundary, all five boundary kinds present, every element side of one
 * element only a tagged edge (refuses holes and cracks: interior free edges, named by
 * element and nodes), the tagged edges closed loops (the outer one with free surface, bed
 * and both radiation boundaries, any other body only). */
int lw_mesh_validate(const lw_mesh *mesh, lw_error *err);

/* Orientation of each boundary edge relative to its element: sign[e] = +1 when the edge
 * runs counter-clockwise around the fluid (node 0 -> node 1 as in the element), -1 when
 * reversed; owner[e] = the element (either may be NULL).  LW_EINVAL when an edge is not
 * a side of exactly one element (an interior or dangling edge). */
int lw_mesh_edge_orientation(const lw_mesh *mesh, int *sign, int *owner, lw_error *err);

/* Displaced area, centre of buoyancy and waterline of the body, from the body edges
 * (divergence theorem over the wetted surface closed by the waterline z = 0).  The
 * waterplane (area, centroid, second moment) is the sum over the actual waterline
 * segments: parts of z = 0 between body waterline points not covered by free-surface
 * edges, so each hull of a twin hull counts separately and the gap does not. */
int lw_mesh_section_props(const lw_mesh *mesh, lw_section_props *props, lw_error *err);

/* Element numbers in messages count from 0 (the index into elem_nodes / 8). */

#endif
