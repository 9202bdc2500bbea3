name: t
robot:
  radius: 0.4
  mass: 25
task:
  type: roll
  distance: 1.0
  leverage_only: true
limits:
  max_force: 10
