# tests for src/io: the good YAML fixtures live in data/good/, the bad-input catalogue in tests/bad/, the shipped
# examples in problems/.
io_test_data = meson.current_source_dir() / 'data'
io_tests_dir = meson.project_source_root() / 'tests'
io_problems_dir = meson.project_source_root() / 'problems'

test('io_problem_good',
  executable('test_problem_good', 'test_problem_good.c', include_directories : test_inc, dependencies : io_dep),
  args : [io_test_data, io_problems_dir], protocol : 'tap', suite : 'io')
test('io_problem_bad',
  executable('test_problem_bad', 'test_problem_bad.c', include_directories : test_inc, dependencies : io_dep),
  args : [io_tests_dir], protocol : 'tap', suite : 'io')
test('io_problem_robust',
  executable('test_problem_robust', 'test_problem_robust.c', include_directories : test_inc, dependencies : io_dep),
  args : [io_problems_dir], protocol : 'tap', suite : 'io')
test('io_yaml_emit',
  executable('test_yaml_emit', 'test_yaml_emit.c', include_directories : test_inc, dependencies : io_dep),
  args : [io_problems_dir], protocol : 'tap', suite : 'io')
