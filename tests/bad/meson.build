# The bad-input catalogue (expected.txt) through the built CLI: one TAP test for every input.
test('bad_inputs', find_program('test_catalogue.sh'), args : [tldropt_exe], protocol : 'tap', suite : 'io',
  timeout : 120)
