base: ../data/ideal.yaml
axes:
  robot.mass: {from: 1, to: 2, steps: 100}
  limits.max_force: {from: 1, to: 2, steps: 100}
  horizon: {from: 1, to: 2, steps: 100}
