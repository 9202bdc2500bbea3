base: ../data/ideal.yaml
samples: 10
axes:
  robot.mass: [1, 2]
