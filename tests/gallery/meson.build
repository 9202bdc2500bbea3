# The climb gallery (cases.txt): 21 climbs solved from scratch by the CLI, each checked against its outcome.
# Slow: 25 min of wall time on a 2-core machine in a fresh-clone CI run (earth-16-s20-h75-f300 alone about 10 min).
test('climb_gallery', find_program('run_gallery.sh'), args : [tldropt_exe, meson.project_source_root()],
  protocol : 'tap', suite : 'slow', timeout : 3600)
