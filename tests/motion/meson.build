# tests of the motion module (suite 'motion')
foreach t : ['test_spectrum', 'test_body', 'test_motion', 'test_response', 'test_slow_drift']
  test(t, executable(t, t + '.c', include_directories : test_inc,
    dependencies : [lw_motion_dep]), suite : 'motion')
endforeach
# with the eigenfunction solver (and the catenary mooring for the flume model)
test('test_motion_eigen', executable('test_motion_eigen', 'test_motion_eigen.c',
  include_directories : test_inc, dependencies : [lw_motion_dep, lw_eigen_dep]),
  suite : 'motion', timeout : 300)
test('test_flume', executable('test_flume', 'test_flume.c',
  include_directories : test_inc, dependencies : [lw_motion_dep, lw_eigen_dep, lw_mooring_dep]),
  suite : 'motion', timeout : 300)
test('test_linearisation', executable('test_linearisation', 'test_linearisation.c',
  include_directories : test_inc, dependencies : [lw_motion_dep]), suite : 'motion', timeout : 300)
# mean wave drift, far field vs near field on the FEM's body surface (issue 13)
test('test_drift', executable('test_drift', 'test_drift.c',
  include_directories : test_inc,
  dependencies : [lw_motion_dep, lw_fem_dep, lw_mooring_dep, lw_meshio_dep]),
  args : [meson.project_source_root()], suite : 'motion', timeout : 120)
# heave and roll near-field drift: mesh convergence and the wall limit (issue 13)
test('test_drift_heave_roll', executable('test_drift_heave_roll', 'test_drift_heave_roll.c',
  include_directories : test_inc, dependencies : [lw_motion_dep, lw_fem_dep, lw_mooring_dep]),
  suite : 'motion', timeout : 600)
test('test_damping', executable('test_damping', 'test_damping.c',
  include_directories : test_inc, dependencies : [lw_motion_dep, lw_eigen_dep]),
  suite : 'motion', timeout : 300)
# difference-frequency QTF (quadratic part) and its slow-drift spectrum (issue 13 point 2)
test('test_qtf', executable('test_qtf', 'test_qtf.c',
  include_directories : test_inc, dependencies : [lw_motion_dep, lw_fem_dep, lw_mooring_dep]),
  suite : 'motion', timeout : 300)
# heave and roll drift: near field vs the control-surface (middle-field) route (issue 13)
test('test_drift_middle_field', executable('test_drift_middle_field',
  'test_drift_middle_field.c', include_directories : test_inc,
  dependencies : [lw_motion_dep, lw_fem_dep, lw_mooring_dep]),
  suite : 'motion', timeout : 600)
