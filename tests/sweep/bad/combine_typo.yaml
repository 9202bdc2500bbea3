base: ../data/ideal.yaml
combine: product
axes:
  robot.mass: [1, 2]
