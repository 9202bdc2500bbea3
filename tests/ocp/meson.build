# tests for src/ocp (known-optima suite, docs/ocp.md). Each program is one problem under both transcriptions.
ocp_test_support = static_library('ocp_test_support', 'toy_models.c', 'harness.c', 'problems.c',
  include_directories : test_inc, dependencies : [ocp_dep, solver_dep, m_dep])
foreach t : ['jump', 'block_move', 'interpolant', 'bryson_denham', 'min_time', 'two_phase', 'brachistochrone', 'ideal_push', 'mesh']
  test(t, executable('test_' + t, 'test_' + t + '.c', link_with : ocp_test_support,
    include_directories : test_inc, dependencies : [ocp_dep, solver_dep, m_dep]),
    protocol : 'tap', suite : 'ocp', timeout : 60)
endforeach
# --- lead: the NLP's exact derivatives vs finite differences (both transcriptions, linked phases) ---
test('nlp_derivatives', executable('test_nlp_derivatives', 'test_nlp_derivatives.c', link_with : ocp_test_support,
  include_directories : test_inc, dependencies : [ocp_dep]), protocol : 'tap', suite : 'ocp')
