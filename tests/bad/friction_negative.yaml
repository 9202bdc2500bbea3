name: t
robot:
  radius: 0.4
  mass: 25
  rods: {stroke: 0.1, max_force: 50}
world:
  friction:
    tip: -0.2
task:
  type: roll
  target_roll: 2.5
