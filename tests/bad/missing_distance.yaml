name: t
robot:
  radius: 0.4
  mass: 25
task:
  type: roll
limits:
  max_force: 10.0
