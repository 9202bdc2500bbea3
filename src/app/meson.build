# Orchestration of the commands (what the CLI calls).
app_lib = static_library('tldr_app', files('solve.c', 'monitor.c', 'solver_options.c', 'results.c', 'paper.c', 'stored.c', 'export.c', 'simulate.c', 'sweep.c'), include_directories : inc,
  dependencies : [report_dep, pipeline_dep, io_dep, sweep_dep])
app_dep = declare_dependency(link_with : app_lib, include_directories : inc,
  dependencies : [report_dep, pipeline_dep, io_dep, sweep_dep])
