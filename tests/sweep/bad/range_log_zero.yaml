base: ../data/ideal.yaml
axes:
  robot.mass: {from: 0, to: 20, steps: 3, scale: log}
