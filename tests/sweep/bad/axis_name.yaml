base: ../data/ideal.yaml
axes:
  name: [a, b]
