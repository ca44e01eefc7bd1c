# Test programs, one folder per module; each prints "N passed, N failed".
test_inc = [include_directories('.'), lw_inc, lw_fem_private_inc]
subdir('core')
subdir('fem')
subdir('meshio')
subdir('eigen')
subdir('mooring')
subdir('motion')
subdir('wavefield')
subdir('terminal')
subdir('downtime')
subdir('cli')
subdir('contract')
subdir('embed')
