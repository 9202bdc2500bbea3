robot:
  radius: 0.4
  mass: 25
task:
  type: roll
  distance: 1e5
limits:
  max_force: 10
