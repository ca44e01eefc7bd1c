lw_core = static_library('lw_core',
  'lw_error.c', 'lw_alloc.c', 'lw_runner.c', 'dispersion.c', 'csv.c', 'csv_field.c', 'text_buf.c', 'input_file.c', 'measured_csv.c', 'progress.c', 'health.c', 'spectrum.c',
  include_directories : lw_inc, dependencies : [m_dep, thread_dep])
lw_core_dep = declare_dependency(link_with : lw_core, include_directories : lw_inc,
  dependencies : [m_dep, thread_dep])
