# Task objects: builders (one file per task type and model, one row in registry.c), objectives as data.
task_sources = files('task.c', 'builder.c', 'registry.c', 'objective.c', 'rod_phase.c', 'energy_report.c', 'idle_tip_report.c', 'climb_guess.c', 'climb_parts.c', 'roll_schedule.c',
  'build_roll_ideal.c', 'build_roll_paper.c', 'build_roll_rods.c', 'build_roll_scheduled.c', 'build_climb.c',
  'build_climb_scheduled.c')
task_lib = static_library('tldr_task', task_sources, include_directories : inc,
  dependencies : [io_dep, ocp_dep, model_dep])
task_dep = declare_dependency(link_with : task_lib, include_directories : inc,
  dependencies : [io_dep, ocp_dep, model_dep])
