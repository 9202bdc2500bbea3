core_lib = static_library('tldr_core', ['status.c', 'atomic_file.c', 'json.c', 'text.c', 'result_set.c', 'result_set_path.c'], include_directories : inc)
core_dep = declare_dependency(link_with : core_lib, include_directories : inc, dependencies : [m_dep])
