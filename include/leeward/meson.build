# The public headers of libleeward, installed to $includedir/leeward/ (#include
# <leeward/leeward.h>); they include each other by name, so the folder stays together.
lw_version_h = configure_file(input : 'version.h.in', output : 'version.h',
  configuration : {'version' : meson.project_version()},
  install : true, install_dir : get_option('includedir') / 'leeward')
install_headers(
  'leeward.h', 'error.h', 'lw_error.h', 'lw_alloc.h', 'hydro.h', 'hydro_types.h', 'hydro_fem.h',
  'hydro_output.h', 'water.h', 'mesh.h', 'mesh_gen.h', 'eigen.h', 'progress.h', 'spectrum.h', 'case.h',
  'case_yaml.h', 'lw_runner.h', 'mooring.h', 'catenary.h', 'motion.h', 'body.h', 'wavefield.h',
  'seastate_components.h', 'transmission.h', 'terminal.h', 'downtime.h', 'climate.h',
  'criteria.h', 'analysis.h', 'pipeline.h',
  subdir : 'leeward')
