name: t
robot:
  radius: 0.4
  mass: 25
  rods:
    count: 10
    max_force: 50
task:
  type: roll
  target_roll: 1.0
