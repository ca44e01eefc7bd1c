# The leeward program: argument parsing, commands, tables for a person, plots; the
# computations are the library's (libleeward, src/meson.build).
# The modules' own headers (output writers, internals the commands print) come without their
# archives: the code is linked once, from libleeward.
lw_cli_deps = [leeward_static_dep, m_dep, thread_dep]
foreach d : [lw_pipeline_dep, lw_case_dep, lw_meshio_dep, lw_eigen_dep, lw_mooring_dep,
    lw_motion_dep, lw_wavefield_dep, lw_terminal_dep, lw_downtime_dep, lw_interop_dep, lw_core_dep]
  lw_cli_deps += d.partial_dependency(includes : true, compile_args : true)
endforeach
lw_cli = static_library('lw_cli', 'plots.c', 'summary.c', 'cmd_hydro.c', 'cmd_mooring.c', 'motion_commands.c', 'cmd_compare.c', 'cmd_wavefield.c', 'cmd_terminal.c', 'cmd_downtime.c', 'plot.c', 'output_set.c', 'interop_cli.c',
  include_directories : [include_directories('.'), lw_public_inc], dependencies : lw_cli_deps)
leeward_exe = executable('leeward', 'main.c', link_with : lw_cli,
  include_directories : [include_directories('.'), lw_public_inc], dependencies : lw_cli_deps,
  install : true)
