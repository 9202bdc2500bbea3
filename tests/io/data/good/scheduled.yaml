# Scheduled contact mode: a coast, then rod 0 pushes, then rod 9 brakes in front of the centre.
name: scheduled
robot:
  radius: 0.4
  mass: 25
  rods: {count: 10, stroke: 0.1, max_force: 50}
task:
  type: roll
  target_roll: 0.5
contact:
  sequencing: scheduled
  schedule: [none, 0, 9]
