name: t
robot:
  radius: 0.4
  mass: 25
  rods: {stroke: 0.1, max_force: 50}
task:
  type: roll
  distance: 1.0
limits:
  rest_preload: 0.2
  rest_preload_max: 0.1
