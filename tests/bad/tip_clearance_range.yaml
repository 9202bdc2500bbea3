name: t
robot:
  radius: 0.4
  mass: 25
  rods: {stroke: 0.1, max_force: 50}
task:
  type: roll
  distance: 1.0
limits:
  tip_clearance: 0.2
