model_sources = files(
  'model.c',
  'fdcheck.c',
  'ideal_push.c',
  # --- geometry and paper-faithful models (paper work; edit only this block) ---
  'geometry.c',
  'paper.c',
  # --- end paper block ---
  # --- consistent rigid-body model (consistent-model work; edit only this block) ---
  'consistent.c',
  # --- end consistent block ---
)
model_lib = static_library('tldr_model', model_sources, include_directories : inc, dependencies : [core_dep])
model_dep = declare_dependency(link_with : model_lib, include_directories : inc, dependencies : [core_dep])
