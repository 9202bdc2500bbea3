name: t
robot:
  radius: 0.4
  mass: 25
task:
  type: roll
  distance: 1.0
limits:
  max_force: 10.0
solver:
  homotopy_tol: 0
