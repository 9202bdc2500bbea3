base: ../data/ideal.yaml
axes:
  robot.mass: {from: 1, to: 1.000000000001, steps: 3}
