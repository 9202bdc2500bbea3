base: ../data/ideal.yaml
axes:
  robot.mass: [1, 2]
  robot.mass: [3, 4]
