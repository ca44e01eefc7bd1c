# terminal module: the moored LNG carrier behind a detached breakwater (seed 000, issue 6):
# station mesher, FEM strip theory in the wave field, mooring, motion spectra, parametric study.
lw_terminal_inc = [include_directories('.'), lw_public_inc]
lw_terminal = static_library('lw_terminal',
  'station_mesh.c', 'terminal_hull.c', 'terminal_mooring.c', 'terminal.c', 'terminal_output.c',
  'roll_damping.c',
  include_directories : lw_terminal_inc, dependencies : [lw_wavefield_dep, lw_fem_dep, lw_motion_dep, lw_core_dep, m_dep, thread_dep])
lw_terminal_dep = declare_dependency(link_with : lw_terminal, include_directories : lw_terminal_inc,
  dependencies : [lw_wavefield_dep, lw_fem_dep, lw_motion_dep, lw_core_dep, m_dep, thread_dep])
