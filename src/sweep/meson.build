# Design sweeps: expansion of sweep files into problem files, worker processes, collection, plots.
sweep_lib = static_library('tldr_sweep',
  files('spec.c', 'expand.c', 'point.c', 'plan.c', 'prepare.c', 'run.c', 'outcome.c', 'json_read.c', 'files.c',
        'collect.c', 'plot.c', 'slurm.c'),
  include_directories : inc, dependencies : [io_dep, plot_dep, core_dep, m_dep])
sweep_dep = declare_dependency(link_with : sweep_lib, include_directories : inc,
  dependencies : [io_dep, plot_dep, core_dep, m_dep])
