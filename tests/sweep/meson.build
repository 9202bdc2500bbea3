# tests for src/sweep (suite `sweep`): expansion and folders without solving, then small sweeps of the ideal pusher
# (milliseconds per point) through the built tldropt: closed forms, outcomes, resume after a kill, shards, the CLI,
# bad sweep files, and a one-node Slurm cluster (tests/sweep/slurm/). The solves run without MALLOC_PERTURB_ (see
# tests/app/meson.build).
sweep_env = ['MALLOC_PERTURB_=0']
sweep_root = meson.project_source_root()
test('sweep_points', executable('test_sweep_points', 'test_sweep_points.c', include_directories : test_inc,
  dependencies : [sweep_dep]), args : [sweep_root], protocol : 'tap', suite : 'sweep')
test('sweep_ideal', executable('test_sweep_ideal', 'test_sweep_ideal.c', include_directories : test_inc,
  dependencies : [sweep_dep]), args : [tldropt_exe, sweep_root], protocol : 'tap', suite : 'sweep',
  env : sweep_env, timeout : 120)
test('sweep_resume', executable('test_sweep_resume', 'test_sweep_resume.c', include_directories : test_inc,
  dependencies : [sweep_dep]), args : [tldropt_exe, sweep_root], protocol : 'tap', suite : 'sweep',
  env : sweep_env, timeout : 120)
test('sweep_cli', find_program('test_sweep_cli.sh'), args : [tldropt_exe, sweep_root], protocol : 'tap',
  suite : 'sweep', env : sweep_env, timeout : 120)
test('sweep_bad', find_program('test_bad_sweeps.sh'), args : [tldropt_exe], protocol : 'tap', suite : 'sweep',
  timeout : 120)
# about 10 s of wall time on the real daemons, well under a second of CPU
test('sweep_slurm', find_program('test_slurm.sh'), args : [tldropt_exe, sweep_root], protocol : 'tap',
  suite : 'sweep', env : sweep_env, timeout : 300)
