# motion module: body (mass, hydrostatics), equations of motion (the only LAPACKE user),
# spectra, response statistics, output tables.
lw_motion_inc = [include_directories('.'), lw_public_inc]
lw_motion = static_library('lw_motion',
  'body.c', 'motion.c', 'response.c', 'motion_output.c', 'viscous.c', 'linearisation.c',
  'drift.c', 'slow_drift.c', 'qtf.c',
  include_directories : lw_motion_inc, dependencies : [lw_core_dep, lapacke_dep, openblas_dep, m_dep])
lw_motion_dep = declare_dependency(link_with : lw_motion, include_directories : lw_motion_inc,
  dependencies : [lw_core_dep, lapacke_dep, openblas_dep, m_dep])
