# The climb gallery (cases.txt): 21 climbs solved from scratch by the CLI, each checked against its outcome.
# Slow: 25 to 49 min of wall time on a 2-core machine in fresh-clone CI runs, as the host's load varies
# (earth-16-s20-h75-f300 alone 10 to 20 min); the timeout leaves room for a slower host within CI's 90 min.
test('climb_gallery', find_program('run_gallery.sh'), args : [tldropt_exe, meson.project_source_root()],
  protocol : 'tap', suite : 'slow', timeout : 4500)
