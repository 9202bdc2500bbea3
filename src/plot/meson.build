plot_sources = files('svg.c')
plot_lib = static_library('tldr_plot', plot_sources, include_directories : inc, dependencies : [core_dep])
plot_dep = declare_dependency(link_with : plot_lib, include_directories : inc, dependencies : [core_dep])
