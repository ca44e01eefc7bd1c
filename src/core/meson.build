# core module: errors, allocation, dispersion, CSV and input files, progress, spectra; its own
# headers are visible to every module (the shared base), the public ones are in include/leeward/.
lw_core_inc = [include_directories('.'), lw_public_inc]
lw_core = static_library('lw_core',
  'lw_error.c', 'lw_alloc.c', 'lw_runner.c', 'dispersion.c', 'csv.c', 'csv_field.c', 'text_buf.c', 'input_file.c', 'measured_csv.c', 'progress.c', 'health.c', 'spectrum.c', 'hydro_output.c', 'water.c',
  include_directories : lw_core_inc, dependencies : [m_dep, thread_dep])
lw_core_dep = declare_dependency(link_with : lw_core, include_directories : lw_core_inc,
  dependencies : [m_dep, thread_dep])
