# Verification plant: replays schedules through an independent compliant-contact model with SUNDIALS CVODES.
# Depends on model (parameters and geometry conventions only), plot (verify.svg) and core.
sim_sources = files(
  'plant.c',
  'plant_forces.c',
  'sim.c',
  'sim_init.c',
  'sim_settings.c',
  'sim_keys.c',
  'sim_output.c',
  'sim_plot.c',
  'verify.c',
  'spread.c',
)
sim_lib = static_library('tldr_sim', sim_sources, include_directories : inc,
  dependencies : [model_dep, plot_dep, sundials_dep])
sim_dep = declare_dependency(link_with : sim_lib, include_directories : inc,
  dependencies : [model_dep, plot_dep, sundials_dep])
