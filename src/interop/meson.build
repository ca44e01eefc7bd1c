# interop module (issue 18): NetCDF in Capytaine's layout (optional: NetCDF-C, -Dnetcdf) and
# WAMIT's .1/.3/.hst files.
netcdf_dep = dependency('netcdf', required : get_option('netcdf'))
interop_args = []
if netcdf_dep.found()
  interop_args += '-DLW_HAVE_NETCDF'
  message('NetCDF found: leeward --netcdf writes coefficients.nc and rao.nc')
else
  message('NetCDF not found or disabled: --netcdf and output.netcdf will be refused ' +
    '(apt-get install libnetcdf-dev, then meson setup --reconfigure -Dnetcdf=enabled)')
endif
lw_interop_inc = [include_directories('.'), lw_public_inc]
lw_interop = static_library('lw_interop', 'interop.c', 'netcdf_out.c', 'wamit_out.c',
  include_directories : lw_interop_inc, c_args : interop_args,
  dependencies : [lw_motion_dep, lw_core_dep, netcdf_dep, m_dep])
lw_interop_dep = declare_dependency(link_with : lw_interop, include_directories : lw_interop_inc,
  dependencies : [lw_motion_dep, lw_core_dep, netcdf_dep, m_dep])
