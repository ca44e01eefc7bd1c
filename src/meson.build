# Each module is a static library; the leeward library (libleeward, shared and static) is
# their union, and the leeward program links it.
subdir('core')
subdir('fem')
subdir('meshio')
subdir('eigen')
subdir('mooring')
subdir('motion')
subdir('wavefield')
subdir('terminal')
subdir('downtime')
subdir('interop')
subdir('case')
subdir('pipeline')
leeward_lib = both_libraries('leeward',
  link_whole : [lw_core, lw_fem, lw_meshio, lw_eigen, lw_mooring, lw_motion, lw_wavefield,
    lw_terminal, lw_downtime, lw_interop, lw_case, lw_pipeline],
  dependencies : [umfpack_dep, lapacke_dep, openblas_dep, cyaml_dep, yaml_dep, cerf_dep, netcdf_dep,
    m_dep, thread_dep],
  version : meson.project_version(), install : true)
leeward_static_dep = declare_dependency(link_with : leeward_lib.get_static_lib(),
  include_directories : lw_public_inc,
  dependencies : [umfpack_dep, lapacke_dep, openblas_dep, cyaml_dep, yaml_dep, cerf_dep, netcdf_dep,
    m_dep, thread_dep])
pkg = import('pkgconfig')
pkg.generate(leeward_lib, name : 'leeward', filebase : 'leeward',
  description : 'leeward: frequency-domain analysis of floating breakwaters and moored ships',
  subdirs : [])
subdir('cli')
