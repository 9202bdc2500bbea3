app_sources = files(
  'solve.c',
  'refine.c',
  'task_roll_ideal.c',
  'rod_phase.c',
  'task_roll_rods.c',
  'task_climb.c',
  'task_roll_paper.c',
  'results.c',
  'plots.c',
  'rod_plots.c',
  'rod_geometry.c',
  # --- paper reproduction (paper work; edit only this block) ---
  'paper.c',
  'paper_figures.c',
  # --- end paper block ---
  # --- scheduled ---
  'solve_scheduled.c',
  'task_roll_scheduled.c',
  # --- end scheduled ---
)
app_lib = static_library('tldr_app', app_sources, include_directories : inc,
  dependencies : [io_dep, model_dep, ocp_dep, solver_dep, plot_dep, sundials_dep])
app_dep = declare_dependency(link_with : app_lib, include_directories : inc,
  dependencies : [io_dep, model_dep, ocp_dep, solver_dep, plot_dep, sundials_dep])
