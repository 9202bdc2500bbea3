# tests for src/app
# --- lead: skeleton end to end ---
test('solve_roll', executable('test_solve_roll', 'test_solve_roll.c', include_directories : test_inc,
  dependencies : [app_dep]), args : [meson.project_source_root() / 'problems'], protocol : 'tap', suite : 'app',
  timeout : 120)
# --- end lead block ---
