solver_sources = files('ipopt_solve.c', 'ipopt_options.c')
solver_lib = static_library('tldr_solver', solver_sources, include_directories : inc,
  dependencies : [core_dep, ipopt_dep, scotch_dep])
solver_dep = declare_dependency(link_with : solver_lib, include_directories : inc,
  dependencies : [core_dep, ipopt_dep])
