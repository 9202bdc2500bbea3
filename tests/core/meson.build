# tests for src/core
test('json', executable('test_json', 'test_json.c', include_directories : test_inc, dependencies : [core_dep]), protocol : 'tap', suite : 'core')
# result sets: fault injection (full tmpfs, planted names, SIGKILL at each step), a writer race, path checks
test('result_set', executable('test_result_set', 'test_result_set.c', 'rs_fixture.c', include_directories : test_inc,
  dependencies : [core_dep]), protocol : 'tap', suite : 'core')
