# Climb feasibility on the Moon: which rod stroke and actuator force let the sphere of problems/obstacle.yaml climb
# its 6 cm step, and how long the climb takes. `tldropt sweep run problems/sweep-climb.yaml -j 2` solves the 16
# points into results/sweep-climb/ (docs/sweeps.md); the committed sweep.csv and map.svg there come from that run.
name: sweep-climb
base: obstacle.yaml          # relative to this file
overrides:
  transcription.refine_passes: 0   # the 40-interval optimum, unrefined: seconds per point instead of minutes
  solver.max_cpu_time: 240         # s: a point that has not converged by then counts as not converged
axes:
  robot.rods.stroke: [0.05, 0.08, 0.1, 0.12]        # m; a stroke below the 0.06 m step is refused before solving
  robot.rods.max_force: {from: 30, to: 60, steps: 4}  # N
