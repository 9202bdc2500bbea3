robot:
  radius: 0.4
  mass: 12
  rods:
    count: 10
    stroke: 0.1
    max_force: 50
    stroke: 0.2
task:
  type: roll
  target_roll: 0.5
