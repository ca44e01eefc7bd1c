# fem module: eight-node FEM hydrodynamic engine of a 2D section.
lw_fem_sources = ['q8.c', 'quadrature.c', 'geom.c', 'mesh.c', 'mesh_gen.c', 'pattern.c', 'integrators.c', 'assemble.c', 'splu.c', 'condense.c', 'dense.c', 'hydro_fem.c']
# fem's own headers (q8, assemble, splu, ...) are its internals: only the mesh file reader
# and the tests see them (lw_fem_private_inc); the others get include/leeward/ (lw_fem_dep).
lw_fem_private_inc = include_directories('.')
lw_fem_inc = [lw_fem_private_inc, lw_public_inc]
lw_fem = static_library('lw_fem', lw_fem_sources,
  include_directories : lw_fem_inc, dependencies : [lw_core_dep, umfpack_dep, lapacke_dep, openblas_dep, m_dep, thread_dep])
lw_fem_dep = declare_dependency(link_with : lw_fem, include_directories : lw_public_inc,
  dependencies : [lw_core_dep, umfpack_dep, lapacke_dep, openblas_dep, m_dep, thread_dep])
