# tests for src/solver (Ipopt glue on hand-written NLPs)
test('solver', executable('test_solver', 'test_solver.c', include_directories : test_inc,
  dependencies : [solver_dep]), protocol : 'tap', suite : 'solver')
test('ipopt_options', executable('test_ipopt_options', 'test_ipopt_options.c', include_directories : test_inc,
  dependencies : [io_dep, solver_dep]), protocol : 'tap', suite : 'solver')
test('solver_timing', executable('test_timing', 'test_timing.c', include_directories : test_inc,
  dependencies : [solver_dep]), protocol : 'tap', suite : 'solver')
