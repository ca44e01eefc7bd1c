# tests of the fem module (suite 'fem')
test('fem_basics', executable('test_fem_basics', 'test_fem_basics.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem')
test('fem_eigen', executable('test_fem_eigen', 'test_fem_eigen.c',
  include_directories : test_inc, dependencies : [lw_fem_dep, lw_eigen_dep]), suite : 'fem',
  timeout : 120)
test('fem_exact', executable('test_fem_exact', 'test_fem_exact.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem', timeout : 120)
# the exported full sparse system (bench/bench_solvers.c) against lw_hydro_plan_execute
test('fem_system', executable('test_fem_system', 'test_fem_system.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem', timeout : 120)
# the mesh size predicted before meshing (fem.max_unknowns) against the built meshes
test('mesh_size', executable('test_mesh_size', 'test_mesh_size.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem')
# two hulls with a gap: waterplane from the actual waterline segments (issue 11, point 1)
test('twin_hull', executable('test_twin_hull', 'test_twin_hull.c',
  include_directories : test_inc, dependencies : [lw_fem_dep, lw_motion_dep, lw_meshio_dep]),
  suite : 'fem', timeout : 120)
# the read-only plan: two workspaces at once on one plan, the sweep's options, the runner
test('hydro_ws', executable('test_hydro_ws', 'test_hydro_ws.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem', timeout : 120)
# the condensed DtN system solved as its real part with the Woodbury update (dense.h) against
# Gaussian elimination and against the complex factorisation of the plan (complex_factor)
test('dense_lowrank', executable('test_dense_lowrank', 'test_dense_lowrank.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem', timeout : 120)
# the condensation with CHOLMOD's block Cholesky against UMFPACK's LU; S 1 = 0
test('condense_cholesky', executable('test_condense_cholesky', 'test_condense_cholesky.c',
  include_directories : test_inc, dependencies : [lw_fem_dep]), suite : 'fem', timeout : 120)
