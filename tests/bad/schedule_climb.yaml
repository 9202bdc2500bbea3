name: t
robot:
  radius: 0.4
  mass: 25
  rods: {stroke: 0.1, max_force: 50}
task:
  type: climb
  step_height: 0.06
contact:
  sequencing: scheduled
  schedule: [9, 8]
