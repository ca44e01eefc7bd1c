# Tests of the whole leeward program (suite 'cli', issue 8): the catalogue of bad inputs
# run through the real binary, Ctrl-C during a long run, allocation failures through
# the commands, and (with -Dfuzz=true and clang) the libFuzzer harness of the case reader.
test('bad_inputs', executable('test_bad_inputs', 'test_bad_inputs.c',
  include_directories : test_inc),
  args : [leeward_exe.full_path(), meson.project_source_root()], depends : leeward_exe,
  suite : 'cli', timeout : 300)
# vertical imbalance, breaking loads, raised anchors, statistics vs sweep end (issue 11)
test('physical_checks', executable('test_physical_checks', 'test_physical_checks.c',
  include_directories : test_inc),
  args : [leeward_exe.full_path(), meson.project_source_root()], depends : leeward_exe,
  suite : 'cli', timeout : 600)
test('sigint', executable('test_sigint', 'test_sigint.c', include_directories : test_inc),
  args : [leeward_exe.full_path()], depends : leeward_exe, suite : 'cli', timeout : 120)
test('alloc_failure', executable('test_alloc_failure', 'test_alloc_failure.c',
  link_with : lw_cli, include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps),
  suite : 'cli', timeout : 600)
test('plot', executable('test_plot', 'test_plot.c', link_with : lw_cli,
  include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps),
  suite : 'cli', timeout : 120)
# issue 15's hostile inputs through the binary and the output set (needs the library too)
test('hardening', executable('test_hardening', 'test_hardening.c',
  link_with : lw_cli, include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps),
  args : [leeward_exe.full_path(), meson.project_source_root()], depends : leeward_exe,
  suite : 'cli', timeout : 600)

# issue 13 point 3: the motions linearised at the offset equilibrium (needs the library)
test('offset_linearisation', executable('test_offset_linearisation',
  'test_offset_linearisation.c', link_with : lw_cli, include_directories : [lw_inc, test_inc],
  dependencies : lw_cli_deps), suite : 'cli', timeout : 600)

# issue 13 point 2: drift.qtf (newman | full) of a motion run (needs the library)
test('qtf_cli', executable('test_qtf_cli', 'test_qtf_cli.c', link_with : lw_cli,
  include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps), suite : 'cli',
  timeout : 600)

# libFuzzer harness of the case reader: only with -Dfuzz=true and clang; run it with
# tests/cli/fuzz_short.sh BUILD_DIR SECONDS (seed corpus: tests/cli/corpus/).
if get_option('fuzz') and cc.get_id() == 'clang'
  executable('fuzz_case', 'fuzz_case.c',
    include_directories : lw_inc, dependencies : [lw_case_dep, lw_core_dep],
    c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
elif get_option('fuzz')
  warning('-Dfuzz=true: the libFuzzer harnesses need clang (CC=clang meson setup ...); skipped')
endif
# the FEM set-up's progress line: on a terminal only
test('progress', executable('test_progress', 'test_progress.c', include_directories : test_inc),
  args : [leeward_exe.full_path()], depends : leeward_exe, suite : 'cli', timeout : 240)
# the parallel and remembered evaluations give the same results bit for bit (perf work)
test('shared_evaluations', executable('test_shared_evaluations', 'test_shared_evaluations.c',
  link_with : lw_cli, include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps),
  suite : 'cli', timeout : 300)
# the default run's statistics against the refined integration and a direct peak search
test('default_run_accuracy', executable('test_default_run_accuracy',
  'test_default_run_accuracy.c', link_with : lw_cli,
  include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps),
  suite : 'cli', timeout : 600)
# issue 16 point 4: the error record's key and function, located without re-parsing messages
test('error_keys', executable('test_error_keys', 'test_error_keys.c', link_with : lw_cli,
  include_directories : [lw_inc, test_inc], dependencies : lw_cli_deps), suite : 'cli')
