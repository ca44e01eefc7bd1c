# The leeward program: argument parsing, commands, tables for a person.
lw_cli_deps = [lw_case_dep, lw_fem_dep, lw_meshio_dep, lw_eigen_dep, lw_mooring_dep,
  lw_motion_dep, lw_wavefield_dep, lw_terminal_dep, lw_downtime_dep, lw_interop_dep, lw_core_dep, m_dep, thread_dep]
lw_cli = static_library('lw_cli', 'analysis.c', 'plots.c', 'summary.c', 'cmd_hydro.c', 'cmd_mooring.c', 'cmd_motion.c', 'cmd_compare.c', 'cmd_wavefield.c', 'cmd_terminal.c', 'cmd_downtime.c', 'plot.c', 'drift_cli.c', 'output_set.c', 'interop_cli.c',
  include_directories : lw_inc, dependencies : lw_cli_deps)
leeward_exe = executable('leeward', 'main.c', link_with : lw_cli,
  include_directories : lw_inc, dependencies : lw_cli_deps, install : true)
