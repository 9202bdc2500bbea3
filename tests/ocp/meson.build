# tests for src/ocp (known-optima suite)
toy_models_lib = static_library('toy_models', 'toy_models.c', dependencies : [model_dep])
test('block_move', executable('test_block_move', 'test_block_move.c', link_with : toy_models_lib,
  include_directories : test_inc, dependencies : [ocp_dep, solver_dep]), protocol : 'tap', suite : 'ocp')
