# wavefield module: diffraction, transmission, coast reflection and set-down waves behind a
# detached breakwater (seed 000).  sommerfeld.c is the only file that sees libcerf.
lw_wavefield_inc = [include_directories('.'), lw_public_inc]
lw_wavefield = static_library('lw_wavefield',
  'sommerfeld.c', 'strip_bem.c', 'transmission.c', 'coast.c', 'setdown.c', 'seastate_components.c',
  'wavefield.c', 'wavefield_output.c',
  include_directories : lw_wavefield_inc, dependencies : [lw_core_dep, cerf_dep, m_dep, thread_dep])
lw_wavefield_dep = declare_dependency(link_with : lw_wavefield, include_directories : lw_wavefield_inc,
  dependencies : [lw_core_dep, cerf_dep, m_dep, thread_dep])
