# tests for src/solver (Ipopt glue on hand-written NLPs)
test('solver', executable('test_solver', 'test_solver.c', include_directories : test_inc,
  dependencies : [solver_dep]), protocol : 'tap', suite : 'solver')
