robot:
  radius: 1e308
  mass: 25
task:
  type: roll
  distance: 1.0
limits:
  max_force: 10
