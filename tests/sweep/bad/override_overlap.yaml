base: ../data/ideal.yaml
overrides:
  robot.mass: 10
axes:
  robot.mass: [1, 2]
