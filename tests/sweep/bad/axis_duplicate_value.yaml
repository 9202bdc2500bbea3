base: ../data/ideal.yaml
axes:
  robot.mass: [10, 20, 10]
