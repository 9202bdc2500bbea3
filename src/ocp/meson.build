ocp_sources = files('ocp.c', 'transcription.c', 'interpolant.c', 'check.c', 'duals.c', 'copy.c', 'violations.c')
ocp_lib = static_library('tldr_ocp', ocp_sources, include_directories : inc, dependencies : [model_dep])
ocp_dep = declare_dependency(link_with : ocp_lib, include_directories : inc, dependencies : [model_dep])
