robot:
  radius: 0.4
  mass: 12
task:
  type: climb
  step_height: 0.06
limits:
  max_force: 10
