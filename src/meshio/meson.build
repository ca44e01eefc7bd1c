# meshio module: mesh file readers (Gmsh MSH 2.2).  The mesh object itself (create,
# free, validate) is the fem module's.
lw_meshio_inc = [include_directories('.'), lw_public_inc]
lw_meshio = static_library('lw_meshio', 'mesh_gmsh.c',
  include_directories : [lw_meshio_inc, lw_fem_private_inc], # geom.h: lw_mesh_validate
  dependencies : [lw_core_dep, lw_fem_dep, m_dep])
lw_meshio_dep = declare_dependency(link_with : lw_meshio, include_directories : lw_meshio_inc,
  dependencies : [lw_core_dep, lw_fem_dep, m_dep])
