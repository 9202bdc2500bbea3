# tests for src/solver (Ipopt glue on hand-written NLPs)
test('homotopy', executable('test_homotopy', 'test_homotopy.c', include_directories : test_inc,
  dependencies : [solver_dep]), protocol : 'tap', suite : 'solver')
