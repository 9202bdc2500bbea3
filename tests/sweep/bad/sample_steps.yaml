base: ../data/ideal.yaml
combine: sample
samples: 4
axes:
  robot.mass: {from: 1, to: 2, steps: 3}
