base: ../data/ideal.yaml
combine: sample
samples: 4
seed: -1
axes:
  robot.mass: {from: 1, to: 2}
