base: ../data/missing.yaml
axes:
  robot.mass: [1, 2]
