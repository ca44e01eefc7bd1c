/* mesh_gen.h: built-in structured Q8 mesher for a rectangular section (breadth B,
 * draft T, centred at x = 0) in water of depth h: blocks up-wave, beneath the keel and in
 * the lee, graded towards the keel corners and the free surface. */
#ifndef LW_MESH_GEN_H
#define LW_MESH_GEN_H

#include "mesh.h"
#include "progress.h"

typedef struct lw_rect_mesh_params {
    double breadth, draft, depth; /* B, T, h, m (0 < T < h) */
    double x_r;            /* radiation boundaries at x = -x_r, +x_r; 0 = automatic */
    double min_wavelength; /* shortest wavelength of the sweep, m; 0 = that of kh = 5 */
    int refinement;        /* 0 = default mesh, each level about halves the element size (0..6) */
    int radiation;         /* LW_RADIATION_DTN or LW_RADIATION_DAMPER: picks the automatic x_r */
    /* may be NULL: called with (progress_user, done, total) over the element rows while the
     * mesh is built (seconds for a fine mesh; total reached at the end) */
    lw_progress_fn progress;
    void *progress_user;
} lw_rect_mesh_params;

/* Automatic radiation distance x_r for the given parameters (what x_r = 0 means):
 * DtN: B/2 + max(B/2, T, h/10) (the exact map lets the boundary sit close);
 * damper: B/2 + 3h (evanescent modes decay to e^{-3 pi} ~ 1e-4). */
double lw_rect_mesh_auto_xr(const lw_rect_mesh_params *p);

/* The size lw_mesh_rectangle would build, computed from the sizing rule alone (no
 * allocation, no conversion of huge counts to int): nodes = unknowns of the FEM system. */
typedef struct lw_rect_mesh_size_info {
    double nodes, elements;     /* exact when fits, else what the rule would need */
    double x_lines, z_lines;    /* grid lines in x and z (the mesher takes at most 4000 each) */
    double free_surface_element; /* m */
    double shortest_wavelength;  /* m */
    int fits;                    /* within the mesher's 4000 lines per direction */
} lw_rect_mesh_size_info;
/* LW_EINVAL (no message) for parameters lw_mesh_rectangle refuses. */
int lw_rect_mesh_size(const lw_rect_mesh_params *p, lw_rect_mesh_size_info *info);

/* Build the mesh; *mesh is NULL on failure.  Refuses T >= h, x_r <= B/2, etc. */
int lw_mesh_rectangle(lw_mesh **mesh, const lw_rect_mesh_params *p, lw_error *err);

#endif
