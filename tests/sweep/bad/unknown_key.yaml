base: ../data/ideal.yaml
axis:
  robot.mass: [1, 2]
