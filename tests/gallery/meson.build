# The climb gallery (cases.txt): 21 climbs solved from scratch by the CLI, each checked against its outcome.
# Slow: about 10 min of CPU on a 2-core machine (15 min of wall time with the other suites running).
test('climb_gallery', find_program('run_gallery.sh'), args : [tldropt_exe, meson.project_source_root()],
  protocol : 'tap', suite : 'slow', timeout : 3600)
