# tests for src/model
# --- core model tests (lead) ---
test('ideal_push', executable('test_ideal_push', 'test_ideal_push.c', include_directories : test_inc,
  dependencies : [model_dep]), protocol : 'tap', suite : 'model')
test('product_outputs', executable('test_product_outputs', 'test_product_outputs.c',
  include_directories : test_inc, dependencies : [model_dep]), protocol : 'tap', suite : 'model')
test('tip_approach', executable('test_tip_approach', 'test_tip_approach.c',
  include_directories : test_inc, dependencies : [model_dep]), protocol : 'tap', suite : 'model')
test('step_clearance', executable('test_step_clearance', 'test_step_clearance.c',
  include_directories : test_inc, dependencies : [model_dep]), protocol : 'tap', suite : 'model')
# --- end core block ---
# --- paper work tests (edit only this block) ---
test('geometry', executable('test_geometry', 'test_geometry.c', include_directories : test_inc,
  dependencies : [model_dep]), protocol : 'tap', suite : 'model-paper')
test('paper', executable('test_paper', 'test_paper.c', include_directories : test_inc,
  dependencies : [model_dep]), protocol : 'tap', suite : 'model-paper')
test('paper_model', executable('test_paper_model', 'test_paper_model.c', include_directories : test_inc,
  dependencies : [model_dep, m_dep]), protocol : 'tap', suite : 'model-papermodel')
# --- end paper block ---
# --- consistent-model tests (edit only this block) ---
foreach t : ['fd']
  test('consistent_' + t,
    executable('test_consistent_' + t, 'test_consistent_' + t + '.c',
      dependencies : [model_dep, m_dep], include_directories : test_inc),
    protocol : 'tap', suite : 'model-consistent', timeout : 60)
endforeach
foreach t : ['physics', 'relations']
  test('consistent_' + t,
    executable('test_consistent_' + t, 'test_consistent_' + t + '.c',
      dependencies : [model_dep, sundials_dep, m_dep], include_directories : test_inc),
    protocol : 'tap', suite : 'model-consistent', timeout : 60)
endforeach
test('consistent_implicit',
  executable('test_consistent_implicit', 'test_consistent_implicit.c',
    dependencies : [model_dep, m_dep], include_directories : test_inc),
  protocol : 'tap', suite : 'model-implicit', timeout : 60)
test('consistent_impact',
  executable('test_consistent_impact', 'test_consistent_impact.c',
    dependencies : [model_dep, m_dep], include_directories : test_inc),
  protocol : 'tap', suite : 'model-impact', timeout : 60)
# --- end consistent block ---
