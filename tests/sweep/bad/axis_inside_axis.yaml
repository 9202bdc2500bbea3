base: ../data/ideal.yaml
axes:
  limits: [1, 2]
  limits.max_force: [1, 2]
