# tests for src/firmware: compiled as firmware compiles the player (C99, -pedantic, warnings are errors).
firmware_strict_args = ['-Werror', '-pedantic']
firmware_inc = include_directories('../../src/firmware')
test('firmware_player',
  executable('test_player', 'test_player.c', include_directories : [test_inc, firmware_inc],
    override_options : ['c_std=c99'], c_args : firmware_strict_args, dependencies : [m_dep]),
  protocol : 'tap', suite : 'export')
