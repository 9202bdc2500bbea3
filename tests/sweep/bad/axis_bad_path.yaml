base: ../data/ideal.yaml
axes:
  robot..mass: [1, 2]
