base: ../data/ideal.yaml
axes:
  limits.max_forse: [10, 20]
