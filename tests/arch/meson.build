# The layer rules of src/ as tests: check_layers.py reads every #include under src/ against layers.txt;
# test_fixtures.py checks the checker on fixture trees (and on src/ with one added upward include).
arch_python = import('python').find_installation()
test('layers', arch_python,
  args : [files('check_layers.py'), '--src', meson.project_source_root() / 'src', '--rules', files('layers.txt')],
  protocol : 'tap', suite : 'arch')
test('layers_fixtures', arch_python, args : [files('test_fixtures.py')], protocol : 'tap', suite : 'arch')
