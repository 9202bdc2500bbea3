# The climb galleries: climbs solved from scratch by the CLI, each checked against its outcome. Slow.
# cases.txt (21 climbs, contact-implicit, the default limits): about 15 min of wall time on a 2-core machine (890 s
# in a fresh-clone CI run; 1489 and 1505 s before the SCOTCH ordering, docs/ocp.md 5c). scheduled.txt (the same
# climbs with problems/climb-scheduled.yaml's choices): about 10 min. Like the solve tests (tests/app/meson.build)
# they run without meson's MALLOC_PERTURB_: with it glibc fills every MUMPS workspace allocation (38 MB each on the
# 16-rod cases) and the gallery took 56 min in CI (earth-16-s20-h75-f300 alone 32 min against 7), with the same
# outcome for every case. The timeouts leave room for a slower host within CI's 90 min.
gallery = find_program('run_gallery.sh')
test('climb_gallery', gallery, args : [tldropt_exe, meson.project_source_root(), 'cases.txt'],
  protocol : 'tap', suite : 'slow', timeout : 4500, env : {'MALLOC_PERTURB_' : '0'})
test('climb_gallery_scheduled', gallery, args : [tldropt_exe, meson.project_source_root(), 'scheduled.txt'],
  protocol : 'tap', suite : 'slow', timeout : 3000, env : {'MALLOC_PERTURB_' : '0'})
