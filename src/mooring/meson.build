# mooring module: catenary line statics, body stiffness, mooring CSV tables
lw_mooring_inc = [include_directories('.'), lw_public_inc]
lw_mooring = static_library('lw_mooring',
  'catenary.c', 'mooring.c', 'mooring_output.c', 'offset.c', 'line_loads.c',
  include_directories : lw_mooring_inc, dependencies : [lw_core_dep, m_dep])
lw_mooring_dep = declare_dependency(link_with : lw_mooring, include_directories : lw_mooring_inc,
  dependencies : [lw_core_dep, m_dep])
