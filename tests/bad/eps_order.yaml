name: t
robot:
  radius: 0.4
  mass: 25
  rods: {stroke: 0.1, max_force: 50}
task:
  type: roll
  target_roll: 2.5
contact:
  eps_start: 1e-4
  eps_final: 1e-2
