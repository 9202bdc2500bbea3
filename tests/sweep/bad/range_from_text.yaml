base: ../data/ideal.yaml
axes:
  robot.mass: {from: ten, to: 20, steps: 3}
