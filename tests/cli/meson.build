# CLI contract (exit codes, messages, atomic outputs): a TAP shell script around the built executable.
test('cli', find_program('test_cli.sh'), args : [tldropt_exe, meson.project_source_root()],
  protocol : 'tap', suite : 'cli', timeout : 120)
