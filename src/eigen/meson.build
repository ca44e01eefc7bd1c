# eigen module: matched eigenfunction expansion solver for a floating rectangle.
lw_eigen_inc = [include_directories('.'), lw_public_inc]
lw_eigen = static_library('lw_eigen', 'eigen.c',
  include_directories : lw_eigen_inc, dependencies : [lw_core_dep, lapacke_dep, openblas_dep, m_dep])
lw_eigen_dep = declare_dependency(link_with : lw_eigen, include_directories : lw_eigen_inc,
  dependencies : [lw_core_dep, lapacke_dep, openblas_dep, m_dep])
