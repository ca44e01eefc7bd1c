project('leeward', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'warning_level=2', 'werror=true', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE', language : 'c')

m_dep = cc.find_library('m')
thread_dep = dependency('threads')

# SuiteSparse 5.12 on Debian ships no pkg-config files: find the libraries and headers.
suitesparse_inc = include_directories('/usr/include/suitesparse')
umfpack_lib = cc.find_library('umfpack')
suitesparseconfig_lib = cc.find_library('suitesparseconfig')
amd_lib = cc.find_library('amd')
cholmod_lib = cc.find_library('cholmod') # the condensation's Cholesky factorisation (condense.c)
umfpack_dep = declare_dependency(dependencies : [umfpack_lib, cholmod_lib, amd_lib, suitesparseconfig_lib],
  include_directories : suitesparse_inc)
klu_lib = cc.find_library('klu', required : false)
btf_lib = cc.find_library('btf', required : false)
colamd_lib = cc.find_library('colamd', required : false)

openblas_dep = dependency('openblas')
lapacke_dep = dependency('lapacke')
cyaml_dep = dependency('libcyaml')
yaml_dep = dependency('yaml-0.1')
cerf_dep = dependency('libcerf')

# The public headers (include/leeward/, installed) are visible to every module; each module's
# own folder is visible to itself and to the modules that depend on it, except fem's internals
# (src/fem/meson.build).  lw_inc (every folder) is for the tests and benchmarks only.
lw_public_inc = include_directories('include/leeward')
lw_inc = include_directories('include/leeward', 'src/core', 'src/fem', 'src/eigen', 'src/mooring',
  'src/motion', 'src/wavefield', 'src/case', 'src/cli', 'src/meshio', 'src/terminal',
  'src/downtime', 'src/pipeline', 'src/interop')
# build-time generation of embedded data files (src/downtime/embed_text.py)
python3 = find_program('python3')

# libFuzzer is guided by the coverage of the code it reaches: the libraries a harness calls
# are instrumented too (without this the harnesses saw only their own file, cov ~ 15).
if get_option('fuzz') and cc.get_id() == 'clang'
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
  add_project_link_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif

subdir('include/leeward')
subdir('src')
subdir('tests')
subdir('bench')
