robot:
  radius: 0.4
  mass: 12
  rods: [1, 2]
task:
  type: roll
  target_roll: 0.5
