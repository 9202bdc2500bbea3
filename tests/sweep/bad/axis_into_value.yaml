base: ../data/ideal.yaml
axes:
  task.distance.x: [1, 2]
