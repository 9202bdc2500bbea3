base: ../data/ideal.yaml
combine: sample
axes:
  robot.mass: {from: 1, to: 2}
