# case module: typed case, validation, YAML reader (the only libcyaml/libyaml user).
lw_case_inc = [include_directories('.'), lw_public_inc]
lw_case = static_library('lw_case', 'case.c', 'case_schema.c', 'case_yaml.c',
  include_directories : lw_case_inc, dependencies : [lw_core_dep, lw_wavefield_dep, lw_terminal_dep, lw_downtime_dep, lw_mooring_dep, cyaml_dep, yaml_dep, m_dep])
lw_case_dep = declare_dependency(link_with : lw_case, include_directories : lw_case_inc,
  dependencies : [lw_core_dep, lw_wavefield_dep, lw_terminal_dep, lw_downtime_dep, lw_mooring_dep, cyaml_dep, yaml_dep, m_dep])
