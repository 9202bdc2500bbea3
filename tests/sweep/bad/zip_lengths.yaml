base: ../data/ideal.yaml
combine: zip
axes:
  robot.mass: [1, 2]
  limits.max_force: [1, 2, 3]
