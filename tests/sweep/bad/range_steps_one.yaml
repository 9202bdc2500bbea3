base: ../data/ideal.yaml
axes:
  robot.mass: {from: 10, to: 20, steps: 1}
