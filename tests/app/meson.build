# tests for the solve path (task builders, pipeline, report writers). The long solves are in suite `slow`, which
# `meson test -C build` leaves out (the default setup, meson.build) and `meson test -C build --suite slow` runs;
# each timeout is at least 3x the test's measured time on the 2-core reference machine.
# The solve tests run without meson's MALLOC_PERTURB_ (it makes glibc fill every allocation, and MUMPS allocates its
# large workspaces at every factorisation: the refined obstacle took 536 s instead of 117 s, with the same result to
# the last digit). The unit tests of the lower layers keep it; ASan/UBSan cover memory errors here.
solve_env = ['MALLOC_PERTURB_=0']
solve_deps = [app_dep]
test('solve_roll', executable('test_solve_roll', 'test_solve_roll.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root() / 'problems'], protocol : 'tap', suite : 'app',
  env : solve_env, timeout : 120)
test('paper_cmd', executable('test_paper_cmd', 'test_paper_cmd.c', include_directories : test_inc,
  dependencies : solve_deps), protocol : 'tap', suite : 'report')
test('rod_tasks', executable('test_rod_tasks', 'test_rod_tasks.c', include_directories : test_inc,
  dependencies : solve_deps), protocol : 'tap', suite : ['app', 'slow'], env : solve_env, timeout : 600)
test('paper_roll', executable('test_paper_roll', 'test_paper_roll.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root() / 'problems'], protocol : 'tap',
  suite : ['app', 'slow'], env : solve_env, timeout : 300)
test('climb', executable('test_climb', 'test_climb.c', include_directories : test_inc,
  dependencies : solve_deps), protocol : 'tap', suite : ['app', 'slow'], env : solve_env, timeout : 300)
test('shipped', executable('test_shipped', 'test_shipped.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : ['app', 'slow'], env : solve_env,
  timeout : 1200)
test('scheduled', executable('test_scheduled', 'test_scheduled.c', include_directories : test_inc,
  dependencies : solve_deps), protocol : 'tap', suite : ['app', 'slow'], env : solve_env, timeout : 900)
test('touchdown_hold', executable('test_touchdown_hold', 'test_touchdown_hold.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : 'app', timeout : 60)
test('rod_usage', executable('test_rod_usage', 'test_rod_usage.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : 'app', timeout : 60)
test('verification_plan', executable('test_verification_plan', 'test_verification_plan.c',
  include_directories : test_inc, dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap',
  suite : 'app', timeout : 60)
test('shipped_verdicts', executable('test_shipped_verdicts', 'test_shipped_verdicts.c',
  include_directories : test_inc, dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap',
  suite : 'app', timeout : 60)
test('shipped_spread', executable('test_shipped_spread', 'test_shipped_spread.c',
  include_directories : test_inc, dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap',
  suite : ['app', 'slow'], timeout : 600)
test('reproducible', executable('test_reproducible', 'test_reproducible.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : 'app',
  env : solve_env, timeout : 60)
test('homotopy_tol', executable('test_homotopy_tol', 'test_homotopy_tol.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : 'app',
  env : solve_env, timeout : 60)
test('backoff_rungs', executable('test_backoff_rungs', 'test_backoff_rungs.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root()], protocol : 'tap', suite : 'app',
  env : solve_env, timeout : 60)
test('climb_schedule', executable('test_climb_schedule', 'test_climb_schedule.c', include_directories : test_inc,
  dependencies : solve_deps), args : [meson.project_source_root() / 'problems'], protocol : 'tap', suite : 'app',
  env : solve_env, timeout : 120)
