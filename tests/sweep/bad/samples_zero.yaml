base: ../data/ideal.yaml
combine: sample
samples: 0
axes:
  robot.mass: {from: 1, to: 2}
