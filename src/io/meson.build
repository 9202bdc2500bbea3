io_sources = files('problem_load.c', 'problem_export.c', 'problem_ipopt.c', 'problem_options.c', 'problem_print.c',
  'problem_names.c', 'problem_values.c', 'scalar.c', 'yaml_tree.c', 'yaml_doc.c', 'yaml_emit.c', 'problem_keys.c')
io_lib = static_library('tldr_io', io_sources, include_directories : inc, dependencies : [core_dep, yaml_dep])
io_dep = declare_dependency(link_with : io_lib, include_directories : inc, dependencies : [core_dep, yaml_dep])
