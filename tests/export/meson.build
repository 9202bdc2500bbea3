# tests for src/export: synthetic plans and the shipped obstacle climb's reference schedule, replayed through the
# player compiled as firmware compiles it (player_c99.c: C99, -pedantic, warnings are errors).
export_player_c99 = static_library('export_player_c99', 'player_c99.c', include_directories : firmware_inc,
  override_options : ['c_std=c99'], c_args : firmware_strict_args)
export_sources_lib = static_library('export_test_sources', 'sources.c', dependencies : [export_dep])
export_test_deps = [export_dep, m_dep]
obstacle_schedule = meson.project_source_root() / 'results' / 'obstacle' / 'schedule.csv'

test('export_replay',
  executable('test_export_replay', 'test_export_replay.c', include_directories : [test_inc, firmware_inc],
    link_with : [export_player_c99, export_sources_lib], dependencies : export_test_deps),
  args : [obstacle_schedule], protocol : 'tap', suite : 'export')

test('export_files',
  executable('test_export_files', 'test_export_files.c', include_directories : test_inc,
    link_with : [export_sources_lib], dependencies : export_test_deps),
  protocol : 'tap', suite : 'export')

# compiles the generated headers with the host compiler and, when installed, Debian's gcc-arm-none-eabi
test('export_compile',
  executable('test_export_compile', 'test_export_compile.c', include_directories : test_inc,
    link_with : [export_sources_lib], dependencies : export_test_deps),
  args : [' '.join(cc.cmd_array()), meson.project_source_root() / 'src' / 'firmware', obstacle_schedule,
    'arm-none-eabi-gcc'],
  protocol : 'tap', suite : 'export', timeout : 120)
