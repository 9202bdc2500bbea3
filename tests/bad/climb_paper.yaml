robot:
  radius: 0.4
  mass: 12
  rods:
    count: 10
    stroke: 0.1
    max_force: 50
model: paper
task:
  type: climb
  step_height: 0.06
