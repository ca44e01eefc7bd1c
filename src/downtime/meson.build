# downtime module (issue 17): wave climate, motion criteria, line and fender loads, berth
# downtime per breakwater layout, on the terminal module's public API.
pianc_table_c = custom_target('pianc_table',
  input : meson.project_source_root() / 'data' / 'pianc_1995_motion_criteria.csv',
  output : 'pianc_table.c',
  command : [python3, files('embed_text.py'), '@INPUT@', '@OUTPUT@', 'lw_pianc_1995_table'])
lw_downtime_inc = [include_directories('.'), lw_public_inc]
lw_downtime = static_library('lw_downtime',
  'climate.c', 'criteria.c', 'downtime.c', 'downtime_output.c', pianc_table_c,
  include_directories : lw_downtime_inc, dependencies : [lw_terminal_dep, lw_core_dep, m_dep, thread_dep])
lw_downtime_dep = declare_dependency(link_with : lw_downtime, include_directories : lw_downtime_inc,
  dependencies : [lw_terminal_dep, lw_core_dep, m_dep, thread_dep])
