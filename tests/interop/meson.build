# tests of issue 18's exports (suite 'interop'): coefficients.nc / rao.nc read back with Debian's
# python3-xarray + python3-netcdf4 and compared with the CSVs, the WAMIT files read back.  Debian's
# /usr/bin/python3 on purpose (a pyenv python3 on PATH lacks these modules); the script exits 77
# (skipped, with the reason) when a module is missing.
debian_python3 = find_program('/usr/bin/python3', required : false)
if debian_python3.found()
  test('interop', debian_python3,
    args : [files('test_interop.py'), leeward_exe.full_path(), meson.project_source_root(),
      netcdf_dep.found() ? '1' : '0'],
    depends : leeward_exe, suite : 'interop', timeout : 300)
else
  message('/usr/bin/python3 not found: the interop test (NetCDF/WAMIT read-back) is not registered')
endif
