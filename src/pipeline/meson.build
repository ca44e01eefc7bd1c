# pipeline module (issue 16): a case turned into results without the command line: case ->
# mesh -> plan -> sweep (analysis.c), mooring, motion, statistics and drift (motion_run.c,
# drift_run.c), the floating breakwater's T(omega) for the wave field.
lw_pipeline_inc = [include_directories('.'), lw_public_inc]
lw_pipeline_deps = [lw_case_dep, lw_fem_dep, lw_meshio_dep, lw_eigen_dep, lw_mooring_dep,
  lw_motion_dep, lw_wavefield_dep, lw_core_dep, m_dep, thread_dep]
lw_pipeline = static_library('lw_pipeline',
  'analysis.c', 'case_steps.c', 'motion_run.c', 'drift_run.c', 'floating_breakwater.c',
  include_directories : lw_pipeline_inc, dependencies : lw_pipeline_deps)
lw_pipeline_dep = declare_dependency(link_with : lw_pipeline, include_directories : lw_pipeline_inc,
  dependencies : lw_pipeline_deps)
