base: ../data/ideal.yaml
axes:
  robot.mass: &m [1, 2]
