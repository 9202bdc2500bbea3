# The climb gallery (cases.txt): 21 climbs solved from scratch by the CLI, each checked against its outcome.
# Slow: about 15 min of wall time on a 2-core machine (890 s in a fresh-clone CI run; 1489 and 1505 s before the
# SCOTCH ordering, docs/ocp.md 5c). Like the solve tests (tests/app/meson.build) it runs without meson's
# MALLOC_PERTURB_: with it glibc fills every MUMPS workspace allocation (38 MB each on the 16-rod cases) and the
# gallery took 56 min in CI (earth-16-s20-h75-f300 alone 32 min against 7), with the same outcome for every case.
# The timeout leaves room for a slower host within CI's 90 min.
test('climb_gallery', find_program('run_gallery.sh'), args : [tldropt_exe, meson.project_source_root()],
  protocol : 'tap', suite : 'slow', timeout : 4500, env : {'MALLOC_PERTURB_' : '0'})
