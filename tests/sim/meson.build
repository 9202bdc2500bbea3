# tests for src/sim (the verification plant); longer replays are in suite 'slow'
foreach t : ['jacobian', 'model_agreement', 'closed_forms', 'invariants']
  test('sim_' + t, executable('test_sim_' + t, 'test_sim_' + t + '.c', include_directories : test_inc,
    dependencies : [sim_dep, m_dep]), protocol : 'tap', suite : 'sim', timeout : 60)
endforeach
sim_synthetic = files('synthetic.c')
foreach t : ['referee', 'spread']
  test('sim_' + t, executable('test_sim_' + t, 'test_sim_' + t + '.c', sim_synthetic, include_directories : test_inc,
    dependencies : [sim_dep, m_dep]), protocol : 'tap', suite : 'sim', timeout : 60)
endforeach
sim_replay_helper = files('schedule_replay.c')
test('sim_shipped', executable('test_sim_shipped', 'test_sim_shipped.c', sim_replay_helper,
  include_directories : test_inc, dependencies : [sim_dep, io_dep, m_dep]),
  args : [meson.project_source_root()], protocol : 'tap', suite : 'slow', timeout : 300)
