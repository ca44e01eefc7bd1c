/* hydro.h: section hydrodynamics for programs embedding leeward: the per-frequency results
 * (hydro_types.h), the FEM plan and sweep on a mesh (hydro_fem.h, mesh.h, mesh_gen.h), the
 * matched-eigenfunction solver of a rectangle (eigen.h) and the coefficients.csv writer. */
#ifndef LW_PUBLIC_HYDRO_H
#define LW_PUBLIC_HYDRO_H

#include "lw_error.h"
#include "hydro_types.h"
#include "mesh.h"
#include "mesh_gen.h"
#include "hydro_fem.h"
#include "eigen.h"
#include "hydro_output.h"

#endif
