# SVG writers (canvas primitives + line chart); depends on core only.
plot_sources = files('svg.c', 'svg_chart.c')
plot_lib = static_library('tldr_plot', plot_sources, include_directories : inc, dependencies : [core_dep])
plot_dep = declare_dependency(link_with : plot_lib, include_directories : inc, dependencies : [core_dep])
