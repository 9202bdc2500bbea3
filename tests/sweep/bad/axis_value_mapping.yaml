base: ../data/ideal.yaml
axes:
  robot.mass: [10, {a: 1}]
