robot:
  radius: 0.4
  mass: 12
  rods: {stroke: 0.1, max_force: 50}
world:
  gravity: 1.62
task:
  type: climb
  step_height: 0.06
  margin: 20
