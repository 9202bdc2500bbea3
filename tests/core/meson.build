# tests for src/core
test('json', executable('test_json', 'test_json.c', include_directories : test_inc, dependencies : [core_dep]), protocol : 'tap', suite : 'core')
