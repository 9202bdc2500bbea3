# tldropt — trajectory optimiser for telescopic-rod spherical robots.
# Layers are static libraries with one-way dependencies (see docs/architecture.md):
#   core <- model <- ocp <- app <- cli ;  solver <- app ;  io <- app ;  plot <- app
project('tldropt', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', language : 'c')
add_project_arguments('-DTLDR_VERSION="' + meson.project_version() + '"', language : 'c')

m_dep = cc.find_library('m', required : true)
ipopt_dep = dependency('ipopt')
# SCOTCH orders the KKT systems inside Ipopt's MUMPS; the solver resets its random generator before every solve
# (src/solver/ipopt_solve.c). Debian ships no pkg-config file for it.
scotch_dep = cc.find_library('scotch', has_headers : ['scotch/scotch.h'], required : true)
yaml_dep = dependency('yaml-0.1')

# Debian ships no pkg-config files for SUNDIALS (see shared toolchain notes): find the libraries directly.
sundials_dep = declare_dependency(dependencies : [
  cc.find_library('sundials_cvodes', has_headers : ['cvodes/cvodes.h']),
  cc.find_library('sundials_nvecserial', has_headers : ['nvector/nvector_serial.h']),
  cc.find_library('sundials_sunmatrixdense', has_headers : ['sunmatrix/sunmatrix_dense.h']),
  cc.find_library('sundials_sunlinsoldense', has_headers : ['sunlinsol/sunlinsol_dense.h']),
])

inc = include_directories('src')

# `meson test -C build` runs the fast suite; the long regression solves are in suite `slow`
# (`meson test -C build --suite slow`), which CI runs too.
add_test_setup('default', exclude_suites : ['slow'], is_default : true)

subdir('src')
# The executable is built at the top of the build directory (build/tldropt), the path README.md names.
tldropt_exe = executable('tldropt', 'src/cli/main.c', dependencies : [app_dep], install : true)
subdir('tests')
