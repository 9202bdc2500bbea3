# The solve pipeline: one solve stage, and the homotopy, refinement and warm start as loops over it.
pipeline_sources = files('stage.c', 'homotopy.c', 'refine.c', 'warm.c', 'pipeline.c')
pipeline_lib = static_library('tldr_pipeline', pipeline_sources, include_directories : inc,
  dependencies : [task_dep, solver_dep])
pipeline_dep = declare_dependency(link_with : pipeline_lib, include_directories : inc,
  dependencies : [task_dep, solver_dep])
