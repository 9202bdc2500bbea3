base: ../data/list.yaml
axes:
  robot.mass: [1, 2]
